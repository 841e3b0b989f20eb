//! The coupled OC3-Hywind model (issue 4): still-water equilibrium, free-decay periods against the
//! published OC3 natural frequencies, the rotor's gyroscopic yaw, and the LC2 mean offset against
//! the static equilibrium under the same thrust. All on the CPU mooring backend.

mod common;
use common::*;
use nalgebra::{Matrix3, Vector3, Vector6};
use vfmoor::backend::BackendChoice;
use vfmoor::case::Case;
use vfmoor::drive::{run, RunOptions};
use vfmoor::motion::Pose;
use vfmoor::platform::kinematics::t_gb;

/// Runs a case and returns (header, rows) of its time series.
fn series(case: &Case) -> (Vec<String>, Vec<Vec<f64>>) {
    let dir = tempfile::tempdir().unwrap();
    let rep = run(
        case,
        &RunOptions {
            backend: Some(BackendChoice::Cpu),
            ..RunOptions::new(dir.path(), 0.0)
        },
    )
    .unwrap();
    let text = std::fs::read_to_string(rep.timeseries).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    (
        header,
        lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect(),
    )
}

fn column(h: &[String], rows: &[Vec<f64>], name: &str) -> (Vec<f64>, Vec<f64>) {
    let i = h.iter().position(|c| c == name).unwrap();
    (rows.iter().map(|r| r[0]).collect(), rows.iter().map(|r| r[i]).collect())
}

/// Periods between upward crossings of the signal's final mean, and the peak of each cycle.
fn cycles(t: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = y.len();
    let m = y[4 * n / 5..].iter().sum::<f64>() / (n - 4 * n / 5) as f64;
    let mut ups = vec![];
    for k in 1..n {
        let (a, b) = (y[k - 1] - m, y[k] - m);
        if a < 0.0 && b >= 0.0 {
            ups.push(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
        }
    }
    let periods = ups.windows(2).map(|w| w[1] - w[0]).collect();
    let peaks = ups
        .windows(2)
        .map(|w| {
            t.iter()
                .zip(y)
                .filter(|(ti, _)| **ti >= w[0] && **ti < w[1])
                .map(|(_, v)| (v - m).abs())
                .fold(0.0, f64::max)
        })
        .collect();
    (periods, peaks)
}

#[test]
fn mass_properties_match_the_published_system() {
    let c = case("oc3_hywind.toml", &[]);
    let mp = &c.coupled.as_ref().unwrap().model.mass;
    // method.md section 4: about 8,066,048 kg with the centre of mass near 78 m below the SWL.
    assert!((mp.mass - 8_066_048.0).abs() < 1.0);
    assert!((mp.cm.z + 78.0).abs() < 0.5, "{}", mp.cm.z);
}

#[test]
fn still_water_equilibrium() {
    let c = case("oc3_hywind.toml", &["simulation.duration=300"]);
    let (h, rows) = series(&c);
    let late: Vec<Vec<f64>> = rows.into_iter().filter(|r| r[0] >= 200.0).collect();
    let heave = stats(&column(&h, &late, "PtfmHeave").1)[2];
    let pitch = stats(&column(&h, &late, "PtfmPitch").1)[2];
    println!("still water: mean heave {heave:.4} m, mean pitch {pitch:.4} deg");
    // Buoyancy 1025 * 9.80665 * 8029.21 N balances the weight plus the 1.607 MN mooring pull.
    assert!(heave.abs() < 0.05);
    // The rotor-nacelle centre of mass lies upwind of the axis (rotor 110 t at -5 m, nacelle
    // 240 t at +1.9 m): the top leans upwind, a negative pitch.
    assert!(pitch < 0.0);
}

#[test]
fn free_decay_periods_match_oc3() {
    // method.md section 4 (FAST eigenanalysis, OC3 phase IV): surge 0.008 Hz (125 s), heave
    // 0.0324 Hz (30.9 s), pitch 0.034 Hz (29.2 s), yaw 0.121 Hz (8.26 s).
    for (dof, col, period, tol) in [
        ("surge", "PtfmSurge", 125.0, 0.08),
        ("heave", "PtfmHeave", 30.9, 0.05),
        ("pitch", "PtfmPitch", 29.2, 0.08),
        ("yaw", "PtfmYaw", 8.26, 0.10),
    ] {
        let c = case(&format!("oc3_decay_{dof}.toml"), &[]);
        let (h, rows) = series(&c);
        let (t, y) = column(&h, &rows, col);
        let (periods, peaks) = cycles(&t, &y);
        let n = periods.len().min(3);
        let mean = periods[..n].iter().sum::<f64>() / n as f64;
        println!(
            "{dof}: period {mean:.2} s over {n} cycles (OC3 {period} s), peaks {:?}",
            &peaks[..n]
        );
        assert!(n >= 2, "{dof}: too few cycles");
        assert!((mean - period).abs() < tol * period, "{dof}: {mean} s");
        for w in peaks[..n].windows(2) {
            assert!(w[1] < w[0], "{dof}: the motion must decay ({peaks:?})");
        }
    }
}

fn amplitude(h: &[String], rows: &[Vec<f64>], name: &str, from: f64) -> f64 {
    let (t, y) = column(h, rows, name);
    let v: Vec<f64> = t
        .iter()
        .zip(&y)
        .filter(|(ti, _)| **ti >= from)
        .map(|(_, v)| *v)
        .collect();
    (v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)) / 2.0
}

#[test]
fn gyroscopic_yaw_from_the_spinning_rotor() {
    let parked = case("oc3_gyro_parked.toml", &[]);
    let (hp, rp) = series(&parked);
    let yaw_parked = amplitude(&hp, &rp, "PtfmYaw", 150.0);
    println!("parked: yaw amplitude {yaw_parked:.3e} deg");
    assert!(yaw_parked < 1e-6, "waves along x give no yaw without spin");
    let (surge_p, pitch_p) = (
        amplitude(&hp, &rp, "PtfmSurge", 150.0),
        amplitude(&hp, &rp, "PtfmPitch", 150.0),
    );
    let mut last = 0.0;
    for rpm in [3.0, 6.0, 9.0, 12.0] {
        let c = case("oc3_gyro_idling.toml", &[&format!("rotor.rpm={rpm}")]);
        let (h, r) = series(&c);
        let yaw = amplitude(&h, &r, "PtfmYaw", 150.0);
        let (surge, pitch) = (
            amplitude(&h, &r, "PtfmSurge", 150.0),
            amplitude(&h, &r, "PtfmPitch", 150.0),
        );
        // Linear one-degree-of-freedom estimate at the wave frequency: the gyroscopic yaw moment
        // J_rxx phi_dot |pitch rate| against K66 - Izz w^2 + i B66 w.
        let cp = c.coupled.as_ref().unwrap();
        let m = &cp.model;
        let w = 2.0 * std::f64::consts::PI / 10.0;
        let spin = rpm * std::f64::consts::PI / 30.0;
        let pitch_rate = pitch.to_radians() * w;
        // Mooring yaw stiffness 1.1567e7 N m/rad (moorpy_static.json) plus the 9.834e7 yaw spring.
        let k66 = 1.1567e7 + m.k_extra[(5, 5)];
        let izz = m.mass.inertia[(2, 2)] + m.added_mass[(5, 5)];
        let b66 = m.b_damp[(5, 5)];
        let j = m.rotor.as_ref().unwrap().spin_inertia;
        let est = (j * spin * pitch_rate / ((k66 - izz * w * w).powi(2) + (b66 * w).powi(2)).sqrt()).to_degrees();
        println!("{rpm} rpm: yaw amplitude {yaw:.4} deg, 1-DOF estimate {est:.4} deg; surge {surge:.4} m, pitch {pitch:.4} deg");
        assert!((yaw - est).abs() < 0.10 * est);
        assert!(yaw > last, "yaw grows with rotor speed");
        last = yaw;
        // Surge and pitch barely change (the paper's Fig. 19).
        assert!((surge - surge_p).abs() < 0.05 * surge_p && (pitch - pitch_p).abs() < 0.05 * pitch_p);
    }
}

/// Mean surge [m] and pitch [deg] over t >= 800 s of a 1500 s run, and the static equilibrium
/// under the run's mean thrust. (The wind starts at full strength at t = 0 and rings the 125 s
/// surge mode; by 800 s under 0.1 m of that transient is left.)
fn mean_and_static(c: &Case) -> (f64, f64, f64, f64) {
    let (h, rows) = series(c);
    let late: Vec<Vec<f64>> = rows.into_iter().filter(|r| r[0] >= 800.0).collect();
    let mean = |n: &str| stats(&column(&h, &late, n).1)[2];
    let (surge, pitch, thrust) = (mean("PtfmSurge"), mean("PtfmPitch"), mean("RotThrust"));
    // Static equilibrium in surge, heave and pitch under that thrust at the hub, along the
    // shaft: Newton on the body-frame balance of gravity, buoyancy and hydrostatic restoring,
    // the yaw spring, the thrust, and the mooring (the line statics at that pose).
    let cp = c.coupled.as_ref().unwrap();
    let m = &cp.model;
    let hub = m.rotor.as_ref().unwrap().hub;
    let residual = |x: [f64; 3]| -> [f64; 3] {
        let dofs = [x[0], 0.0, x[1], 0.0, x[2].to_degrees(), 0.0];
        let pose = Pose::from_dofs_deg(dofs);
        let st = vfmoor::statics::solve(&c.system, &pose, &c.water, &c.statics).unwrap();
        let t: Matrix3<f64> = t_gb(0.0, x[2], 0.0);
        let mut moor = Vector6::zeros();
        for (l, p) in st.lines.iter().zip(&c.system.lines) {
            let f = Vector3::from(l.fairlead_force);
            let arm = t.transpose() * Vector3::new(p.fairlead_body.x, p.fairlead_body.y, p.fairlead_body.z);
            let mm = arm.cross(&f);
            moor += Vector6::new(f.x, f.y, f.z, mm.x, mm.y, mm.z);
        }
        let xv = Vector6::new(x[0], 0.0, x[1], 0.0, x[2], 0.0);
        let mut tb = nalgebra::Matrix6::zeros();
        tb.fixed_view_mut::<3, 3>(0, 0).copy_from(&t);
        tb.fixed_view_mut::<3, 3>(3, 3).copy_from(&t);
        let fth = Vector3::new(thrust, 0.0, 0.0);
        let mth = hub.cross(&fth);
        let mf = t * Vector3::new(moor[0], moor[1], moor[2]);
        let mmo = t * Vector3::new(moor[3], moor[4], moor[5]);
        let total = m.gravity_load(&t) + m.buoyancy_load(&t) - tb * (m.c_hs + m.k_extra) * xv
            + Vector6::new(
                fth.x + mf.x,
                mf.y,
                fth.z + mf.z,
                mth.x + mmo.x,
                mth.y + mmo.y,
                mth.z + mmo.z,
            );
        [total[0], total[2], total[4]]
    };
    let mut x = [surge, 0.0, pitch.to_radians()];
    for _ in 0..20 {
        let r0 = residual(x);
        let mut jac = nalgebra::Matrix3::zeros();
        for k in 0..3 {
            let mut xp = x;
            let d = if k == 2 { 1e-4 } else { 1e-2 };
            xp[k] += d;
            let r1 = residual(xp);
            for i in 0..3 {
                jac[(i, k)] = (r1[i] - r0[i]) / d;
            }
        }
        let dx = jac.lu().solve(&Vector3::from(r0).scale(-1.0)).unwrap();
        for k in 0..3 {
            x[k] += dx[k];
        }
        if dx.norm() < 1e-7 {
            break;
        }
    }
    println!("mean surge {surge:.3} m vs static {:.3} m; mean pitch {pitch:.3} deg vs static {:.3} deg (thrust {thrust:.0} N)", x[0], x[2].to_degrees());
    (surge, pitch, x[0], x[2].to_degrees())
}

#[test]
fn lc2_wind_alone_settles_at_the_static_equilibrium() {
    // LC2's steady 8 m/s wind in still water: mean surge and pitch within 3 % of the static
    // equilibrium under the same thrust.
    let c = case("oc3_lc2.toml", &["simulation.duration=1500", "waves.kind=\"still\""]);
    let (surge, pitch, s_eq, p_eq) = mean_and_static(&c);
    assert!((surge - s_eq).abs() < 0.03 * s_eq.abs());
    assert!((pitch - p_eq).abs() < 0.03 * p_eq.abs());
}

#[test]
fn lc2_mean_offset_is_the_static_equilibrium_under_the_mean_thrust() {
    // The issue: with the LC2 wave, mean surge and pitch within 3 % of the static equilibrium
    // under the run's mean thrust. The strips see the waves at rest (the default,
    // `platform.wave_kinematics = "undisplaced"`), so first-order waves give no mean load.
    let c = case("oc3_lc2.toml", &["simulation.duration=1500"]);
    let (surge, pitch, s_eq, p_eq) = mean_and_static(&c);
    println!(
        "LC2, undisplaced: surge {:+.1} %, pitch {:+.1} %",
        100.0 * (surge - s_eq) / s_eq,
        100.0 * (pitch - p_eq) / p_eq
    );
    assert!((surge - s_eq).abs() < 0.03 * s_eq.abs());
    assert!((pitch - p_eq).abs() < 0.03 * p_eq.abs());
}

#[test]
fn lc2_displaced_wave_kinematics_add_a_mean_drift() {
    // Kinematics at the displaced strips keep the displacement times the kinematics' gradient, a
    // second-order load with a mean (README, "Wave kinematics at the strips"): the surge moves
    // downwave beyond the 3 %. This is why they are not the default.
    let c = case(
        "oc3_lc2.toml",
        &["simulation.duration=1500", "platform.wave_kinematics=\"displaced\""],
    );
    let (surge, pitch, s_eq, p_eq) = mean_and_static(&c);
    println!(
        "LC2, displaced: surge {:+.1} %, pitch {:+.1} %",
        100.0 * (surge - s_eq) / s_eq,
        100.0 * (pitch - p_eq) / p_eq
    );
    assert!(surge - s_eq > 0.03 * s_eq);
    assert!(pitch > p_eq);
}

/// Complex numbers for the frequency-domain solution (a + i b).
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn scale(self, s: f64) -> C {
        C(self.0 * s, self.1 * s)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C((self.0 * o.0 + self.1 * o.1) / d, (self.1 * o.0 - self.0 * o.1) / d)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

#[test]
fn lc1_response_matches_a_frequency_domain_solution() {
    // Both strip kinematics: the undisplaced ones are this model's (it takes the wave at the
    // strips' rest positions); the displaced ones differ from it at second order only.
    for kin in ["undisplaced", "displaced"] {
        lc1_against_the_frequency_domain(kin);
    }
}

fn lc1_against_the_frequency_domain(kin: &str) {
    // LC1: regular wave H = 6 m, T = 10 s, no wind. Steady amplitudes of surge and pitch from the
    // time domain against the linearised surge-pitch model solved here in the frequency domain:
    // [-w^2 (M + A) + i w (B + B_drag) + K] X = F, with
    // - M the rigid-body mass about O_t from the [[bodies]] (recomputed here),
    // - A the strip added mass rho Ca A dz over the submerged spar,
    // - B the linear damping, B_drag the drag linearised as (8 / 3 pi) 1/2 rho Cd D |V_r| per
    //   strip on the relative velocity amplitude (iterated to convergence),
    // - K the buoyancy C55, the weight's pitch restoring -m g z_c and MoorPy's mooring stiffness
    //   (tests/data/moorpy_static.json: K11, K15, K55),
    // - F the Morison inertia rho (1 + Ca) A a_w plus the linearised drag excitation on u_w.
    let c = case("oc3_lc1.toml", &[&format!("platform.wave_kinematics=\"{kin}\"")]);
    let (h, rows) = series(&c);
    let (surge_td, pitch_td) = (
        amplitude(&h, &rows, "PtfmSurge", 300.0),
        amplitude(&h, &rows, "PtfmPitch", 300.0).to_radians(),
    );

    let spec = &c.spec;
    let (rho, g, depth) = (
        spec.environment.rho_water,
        spec.environment.gravity,
        spec.environment.depth,
    );
    let mass: f64 = spec.bodies.iter().map(|b| b.mass).sum();
    let zc = spec.bodies.iter().map(|b| b.mass * b.cm[2]).sum::<f64>() / mass;
    let iyy: f64 = spec
        .bodies
        .iter()
        .map(|b| b.inertia[1] + b.mass * (b.cm[0] * b.cm[0] + b.cm[2] * b.cm[2]))
        .sum();
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data("moorpy_static.json")).unwrap()).unwrap();
    let km = |i: usize, j: usize| {
        m["stiffness"]["K_analytic_moorpy_getCoupledStiffnessA"][i][j]
            .as_f64()
            .unwrap()
    };
    let p = spec.platform.as_ref().unwrap();
    let k = [
        [km(0, 0), km(0, 4)],
        [km(4, 0), km(4, 4) + p.hydrostatic_stiffness[4] - mass * g * zc],
    ];
    let mrb = [[mass, mass * zc], [mass * zc, iyy]];
    let b_lin = [p.linear_damping[0], p.linear_damping[4]];
    // Strips: 1 m slices of the submerged spar (geometry of the case's Morison sections).
    let mut strips = vec![];
    for s in &p.morison {
        let n = ((s.z_top.min(0.0) - s.z_bottom) / 1.0).ceil() as usize;
        let (top, span) = (s.z_top.min(0.0), s.z_top.min(0.0) - s.z_bottom);
        for i in 0..n {
            let z = top - (i as f64 + 0.5) * span / n as f64;
            let f = (s.z_top - z) / (s.z_top - s.z_bottom);
            let d = s.diameter + f * (s.diameter_bottom.unwrap_or(s.diameter) - s.diameter);
            strips.push((z, span / n as f64, d, s.cd, s.ca));
        }
    }
    let w = 2.0 * std::f64::consts::PI / 10.0;
    let a = 3.0;
    // Deep-water-accurate finite-depth wave number by bisection on w^2 = g k tanh(k h).
    let (mut lo, mut hi) = (1e-6, 10.0);
    for _ in 0..200 {
        let mid: f64 = 0.5 * (lo + hi);
        if g * mid * (mid * depth).tanh() > w * w {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let kw = 0.5 * (lo + hi);
    let u_amp = |z: f64| a * w * (kw * (z + depth)).cosh() / (kw * depth).sinh();
    // Complex amplitudes with e^{i w t}: eta = a at x = 0 and t = 0, u in phase, a_w = i w u.
    let mut x = [C(0.0, 0.0), C(0.0, 0.0)];
    for _ in 0..50 {
        let (mut a11, mut a15, mut a55) = (0.0, 0.0, 0.0);
        let (mut bd11, mut bd15, mut bd55) = (0.0, 0.0, 0.0);
        let (mut f1, mut f5) = (C(0.0, 0.0), C(0.0, 0.0));
        for &(z, dz, d, cd, ca) in &strips {
            let area = std::f64::consts::PI * d * d / 4.0;
            let ma = rho * ca * area * dz;
            a11 += ma;
            a15 += ma * z;
            a55 += ma * z * z;
            let u = C(u_amp(z), 0.0);
            // Strip velocity i w (x1 + z x5); relative velocity amplitude for the linearisation.
            let v = C(0.0, w).mul(x[0].add(x[1].scale(z)));
            let vr = u.sub(v).abs();
            let cdl = 8.0 / (3.0 * std::f64::consts::PI) * 0.5 * rho * cd * d * dz * vr;
            bd11 += cdl;
            bd15 += cdl * z;
            bd55 += cdl * z * z;
            let fi = C(0.0, w).mul(u).scale(rho * (1.0 + ca) * area * dz);
            let fd = u.scale(cdl);
            f1 = f1.add(fi).add(fd);
            f5 = f5.add(fi.add(fd).scale(z));
        }
        let madd = [[a11, a15], [a15, a55]];
        let bd = [[bd11 + b_lin[0], bd15], [bd15, bd55 + b_lin[1]]];
        let z_ij = |i: usize, j: usize| C(k[i][j] - w * w * (mrb[i][j] + madd[i][j]), w * bd[i][j]);
        let (z11, z15, z51, z55) = (z_ij(0, 0), z_ij(0, 1), z_ij(1, 0), z_ij(1, 1));
        let det = z11.mul(z55).sub(z15.mul(z51));
        let new = [
            f1.mul(z55).sub(z15.mul(f5)).div(det),
            z11.mul(f5).sub(z51.mul(f1)).div(det),
        ];
        let change = new[0].sub(x[0]).abs() + new[1].sub(x[1]).abs() * 50.0;
        x = new;
        if change < 1e-10 {
            break;
        }
    }
    let (surge_fd, pitch_fd) = (x[0].abs(), x[1].abs());
    println!(
        "LC1, {kin}: surge {surge_td:.4} m (time domain) vs {surge_fd:.4} m (frequency domain); pitch {:.4} vs {:.4} deg",
        pitch_td.to_degrees(),
        pitch_fd.to_degrees()
    );
    assert!((surge_td - surge_fd).abs() < 0.05 * surge_fd, "{kin}");
    assert!((pitch_td - pitch_fd).abs() < 0.05 * pitch_fd, "{kin}");
}

#[test]
fn lc3_coupling_choices_stay_close_to_the_reference_scheme() {
    // LC3 over 100 s against the method's reference scheme (dt = 0.01 s, fairleads on the straight
    // line, kinematics where the nodes are: method.md section 3). The shipped case takes
    // dt = 0.05 s with the parabolic fairlead path and the kinematics at the nodes' static
    // positions (README, Speed). The parabola must take out most of the coupling error of the
    // straight line at 0.05 s (RMS of FairTen1 below half of it; measured 56 N against 260 N),
    // leave FairTen1 within 1 kN of the reference everywhere (0.1 % of the
    // tension; measured 234 N), and the static-position kinematics must change the tensions by
    // under 10 N (measured 2.1 N; README, kinematics at the line nodes).
    let rms_and_max = |a: &[f64], b: &[f64]| {
        let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| (x - y).abs()).collect();
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        (rms, d.iter().cloned().fold(0.0, f64::max))
    };
    let ten = |sets: &[&str]| {
        let mut all = vec!["simulation.duration=100"];
        all.extend_from_slice(sets);
        let (h, rows) = series(&case("oc3_lc3.toml", &all));
        column(&h, &rows, "FairTen1").1
    };
    let reference = ten(&[
        "simulation.dt=0.01",
        "simulation.fairlead_path=\"straight\"",
        "simulation.kinematics=\"coupling\"",
    ]);
    // The reference's rows every 0.1 s are the shipped case's rows too (output_dt = 0.1 s).
    let shipped = ten(&[]);
    let straight = ten(&["simulation.fairlead_path=\"straight\""]);
    let moving = ten(&["simulation.kinematics=\"coupling\""]);
    assert_eq!(reference.len(), shipped.len());
    let (rms_p, max_p) = rms_and_max(&shipped, &reference);
    let (rms_s, max_s) = rms_and_max(&straight, &reference);
    let (_, max_k) = rms_and_max(&shipped, &moving);
    println!(
        "FairTen1 against the reference: parabolic RMS {rms_p:.1} N, max {max_p:.1} N; straight RMS {rms_s:.1} N, max {max_s:.1} N; kinematics at rest against where the nodes are: {max_k:.2} N"
    );
    assert!(rms_p < 0.5 * rms_s, "parabolic {rms_p} N against straight {rms_s} N");
    assert!(max_p < 1000.0, "{max_p} N");
    assert!(max_k < 10.0, "{max_k} N");
}
