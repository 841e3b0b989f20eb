//! Static equilibrium of the mooring at a given platform pose (method.md section 1, "Static
//! initial shape"): the analytic elastic catenary as the first guess, then dynamic relaxation with
//! the line's own dynamics, the fairlead held fixed, and kinetic damping (velocities reset at each
//! peak of the line's kinetic energy) until the largest node speed falls below the tolerance.

use crate::kinematics::UniformCurrent;
use crate::line::catenary::Catenary;
use crate::line::kernel::{end_forces, step_line, EndForces, StepSpan};
use crate::line::stability::{stable_step, AUTO_FRACTION};
use crate::line::state::BatchState;
use crate::line::{LineParams, MooringSystem};
use crate::motion::Pose;
use crate::physics::internal_force::resolve_axial_damping;
use crate::physics::seabed::SeabedParams;
use crate::vec3::V3;
use crate::Error;
use serde::{Deserialize, Serialize};

/// Dynamic relaxation settings.
#[derive(Clone, Copy, Debug)]
pub struct StaticsOptions {
    /// Stop when the largest node speed is below this [m/s] (default 1e-5).
    pub tolerance: f64,
    /// Pseudo-time limit [s] (default 1000).
    pub max_time: f64,
    /// Whether seabed friction acts in the relaxation (default true). Without it the static
    /// state is the frictionless equilibrium (as MoorPy's and MoorDyn's), unique, with every
    /// friction anchor under its node.
    pub friction: bool,
}

impl Default for StaticsOptions {
    fn default() -> Self {
        StaticsOptions {
            tolerance: 1e-5,
            max_time: 1000.0,
            friction: true,
        }
    }
}

/// Fraction of critical axial damping that dynamic relaxation uses at least.
pub const RELAXATION_AXIAL_DAMPING: f64 = 0.5;

/// Static result of one line.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct LineStatics {
    /// The line's pull on the platform at the fairlead [N], global.
    pub fairlead_force: [f64; 3],
    /// Its magnitude [N] (FairTen).
    pub fairlead_tension: f64,
    /// Horizontal magnitude of the fairlead force [N].
    pub horizontal: f64,
    /// Vertical magnitude of the fairlead force [N].
    pub vertical: f64,
    /// Axial force of the bottom element [N] (AnchTen).
    pub anchor_tension: f64,
    /// Unstretched length resting on the seabed [m].
    pub laid_length: f64,
    /// The analytic catenary's fairlead tension [N] (the initial guess), if it applied.
    pub catenary_fairlead_tension: Option<f64>,
    /// Pseudo time dynamic relaxation took [s].
    pub relaxation_time: f64,
    /// Largest node speed at the end [m/s].
    pub residual_speed: f64,
    pub converged: bool,
}

/// Static result of the whole mooring.
#[derive(Clone, Debug, Serialize)]
pub struct Statics {
    pub pose_dofs: [f64; 6],
    pub lines: Vec<LineStatics>,
    /// Force [N] and moment about the reference point [N m] on the platform, global, all lines.
    pub platform_load: [f64; 6],
    /// Node positions of all lines [m] (the state the dynamics start from).
    #[serde(skip)]
    pub positions: Vec<V3>,
    /// Friction anchors of all nodes (x, y) [m]: what seabed friction holds at the end.
    #[serde(skip)]
    pub anchors: Vec<[f64; 2]>,
}

/// Initial node positions of one line: the analytic catenary where it applies (sinking line), else
/// a straight line (stretched to the chord when the chord is longer). Returns the catenary too.
pub fn initial_shape(p: &LineParams, seabed: &SeabedParams, fairlead: V3) -> (Vec<V3>, Option<Catenary>) {
    let a = p.anchor;
    let d = fairlead - a;
    let x_span = d.norm_h();
    let dir = if x_span > 0.0 {
        V3::new(d.x / x_span, d.y / x_span, 0.0)
    } else {
        V3::new(1.0, 0.0, 0.0)
    };
    let on_seabed = a.z <= seabed.z + 1e-6 * seabed.z.abs().max(1.0);
    let n = p.segments;
    // The catenary needs a sinking line; with seabed contact, a fairlead above the anchor.
    if p.wet_weight > 0.0 && (!on_seabed || d.z > 0.0) {
        if let Ok(c) = Catenary::solve(x_span, d.z, p.length, p.wet_weight, p.ea, on_seabed) {
            let pts = (0..=n)
                .map(|i| {
                    let (xh, z) = c.point(p.length * i as f64 / n as f64);
                    a + dir * xh + V3::new(0.0, 0.0, z)
                })
                .collect::<Vec<_>>();
            return (pts, Some(c));
        }
    }
    ((0..=n).map(|i| a.lerp(fairlead, i as f64 / n as f64)).collect(), None)
}

/// Unstretched length on the seabed [m]. Without seabed friction the suspended part carries its
/// own wet weight, so the vertical fairlead force V gives the suspended length V / w and the laid
/// length `L - V / w` (exact for the catenary; on the discrete line it puts the touchdown between
/// nodes instead of on one). Zero unless a node besides the anchor rests on the seabed (within
/// l0 / 1000 of it).
pub fn laid_length(p: &LineParams, seabed: &SeabedParams, x: &[V3], fairlead_vertical: f64) -> f64 {
    let tol = 1e-3 * p.l0;
    let on_seabed = x.iter().skip(1).any(|xi| xi.z - seabed.z < tol);
    if !on_seabed || p.wet_weight <= 0.0 {
        return 0.0;
    }
    (p.length - fairlead_vertical / p.wet_weight).clamp(0.0, p.length)
}

/// Relaxes one line with its fairlead fixed; returns (pseudo time, residual speed, converged).
fn relax_line(
    single: &MooringSystem,
    water: &UniformCurrent,
    st: &mut BatchState,
    h: f64,
    opts: &StaticsOptions,
) -> (f64, f64, bool) {
    let p = &single.lines[0];
    let fair = st.x[p.segments];
    let span = StepSpan {
        t0: 0.0,
        h,
        substeps: 1,
        fair_from: fair,
        fair_curvature: V3::ZERO,
        fair_to: fair,
        xi: p.xi,
    };
    let masses = p.node_mass;
    let (mut t, mut ke_prev, mut speed) = (0.0, 0.0, f64::INFINITY);
    let max_steps = (opts.max_time / h).ceil() as usize;
    for step in 0..max_steps {
        if step_line(p, &single.seabed, water, &mut st.line_mut(single, 0, 0), &span).is_err() {
            return (t, f64::NAN, false);
        }
        t += h;
        let (mut ke, mut vmax2) = (0.0f64, 0.0f64);
        for (x, xp) in st.x.iter().zip(&st.x_prev) {
            let d2 = (*x - *xp).norm2();
            ke += d2;
            vmax2 = vmax2.max(d2);
        }
        ke *= 0.5 * masses / (h * h);
        speed = vmax2.sqrt() / h;
        if speed < opts.tolerance && step > 10 {
            return (t, speed, true);
        }
        if ke < ke_prev {
            // Kinetic damping: past a kinetic-energy peak, stop every node.
            st.x_prev.copy_from_slice(&st.x);
            ke_prev = 0.0;
        } else {
            ke_prev = ke;
        }
    }
    (t, speed, false)
}

/// Static equilibrium of every line with the platform at `pose`.
pub fn solve(
    sys: &MooringSystem,
    pose: &Pose,
    water: &UniformCurrent,
    opts: &StaticsOptions,
) -> Result<Statics, Error> {
    let mut positions = Vec::with_capacity(sys.nodes_per_realization());
    let mut anchors = Vec::with_capacity(sys.nodes_per_realization());
    let mut lines = Vec::with_capacity(sys.lines.len());
    let mut load = [0.0; 6];
    for (li, p) in sys.lines.iter().enumerate() {
        let fair = pose.to_global(p.fairlead_body);
        let (x0, cat) = initial_shape(p, &sys.seabed, fair);
        // Relaxation damping: at least half of critical axial damping on the highest mode, so
        // that the axial ringing a poor first guess starts dies out; kinetic damping takes care
        // of the slow modes. The static state does not depend on damping.
        let mut relaxed = p.clone();
        relaxed.ba = relaxed.ba.max(resolve_axial_damping(
            -RELAXATION_AXIAL_DAMPING,
            p.l0,
            p.ea,
            p.mass_per_length,
        ));
        let mut seabed = sys.seabed;
        if !opts.friction {
            seabed.friction = 0.0;
        }
        let single = MooringSystem::new(vec![relaxed], sys.env, seabed);
        let mut st = BatchState::at_rest(&single, &x0, 1);
        let h = AUTO_FRACTION * stable_step(&single.lines[0], &seabed).limit().0;
        let (t, speed, converged) = relax_line(&single, water, &mut st, h, opts);
        if !speed.is_finite() {
            return Err(Error::Statics(format!(
                "line {}: dynamic relaxation became non-finite",
                li + 1
            )));
        }
        st.x_prev.copy_from_slice(&st.x);
        let ef: EndForces = end_forces(p, &sys.seabed, water, st.line(&single, 0, 0), t, h);
        let f = ef.fairlead;
        let arm = fair - pose.translation;
        let m = arm.cross(f);
        for (k, v) in [f.x, f.y, f.z, m.x, m.y, m.z].into_iter().enumerate() {
            load[k] += v;
        }
        lines.push(LineStatics {
            fairlead_force: f.to_array(),
            fairlead_tension: f.norm(),
            horizontal: f.norm_h(),
            vertical: f.z.abs(),
            anchor_tension: ef.anchor_tension,
            laid_length: laid_length(p, &sys.seabed, &st.x, f.z.abs()),
            catenary_fairlead_tension: cat.map(|c| c.fairlead_tension()),
            relaxation_time: t,
            residual_speed: speed,
            converged,
        });
        positions.extend_from_slice(&st.x);
        anchors.extend_from_slice(&st.anchor);
    }
    Ok(Statics {
        pose_dofs: pose.to_dofs_deg(),
        lines,
        platform_load: load,
        positions,
        anchors,
    })
}

/// The table `vfmoor statics` prints.
pub fn describe(st: &Statics) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let d = st.pose_dofs;
    let _ = writeln!(
        s,
        "platform offset: surge {} m, sway {} m, heave {} m, roll {} deg, pitch {} deg, yaw {} deg",
        d[0], d[1], d[2], d[3], d[4], d[5]
    );
    let _ = writeln!(
        s,
        "| line | Fx [kN] | Fy [kN] | Fz [kN] | tension [kN] | H [kN] | V [kN] | anchor [kN] | laid [m] | converged |"
    );
    let _ = writeln!(s, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    for (i, l) in st.lines.iter().enumerate() {
        let f = l.fairlead_force;
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2} | {} |",
            i + 1,
            f[0] / 1e3,
            f[1] / 1e3,
            f[2] / 1e3,
            l.fairlead_tension / 1e3,
            l.horizontal / 1e3,
            l.vertical / 1e3,
            l.anchor_tension / 1e3,
            l.laid_length,
            if l.converged { "yes" } else { "NO" }
        );
    }
    let p = st.platform_load;
    let _ = writeln!(s, "platform load (global, about the reference point): Fx {:.1} N, Fy {:.1} N, Fz {:.1} N, Mx {:.1} N m, My {:.1} N m, Mz {:.1} N m", p[0], p[1], p[2], p[3], p[4], p[5]);
    s
}
/// The mooring's 6x6 stiffness at a pose: minus the change of the load on the platform per unit
/// offset, by central differences of static equilibria (`vfmoor stiffness`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Stiffness {
    /// The pose [m, deg] and the steps of the differences [m] and [deg].
    pub pose_dofs: [f64; 6],
    pub step_m: f64,
    pub step_deg: f64,
    /// K[i][j] = -dF_i / dx_j: rows force x, y, z [N] and moment x, y, z [N m] about the
    /// reference point, global; columns surge, sway, heave [m] and roll, pitch, yaw [rad].
    pub k: [[f64; 6]; 6],
}

/// The stiffness of `sys` at `pose_dofs` by central differences of `step_m` [m] in translation and
/// `step_deg` [deg] in rotation. A step of a few metres spans the touchdown's travel across a
/// segment and averages out the ripple the discrete line's stiffness has there (OC3: K33 from
/// +-0.1 m steps swings from 11.07e3 to 12.30e3 N/m between 30 and 45 segments).
pub fn stiffness(
    sys: &MooringSystem,
    pose_dofs: [f64; 6],
    water: &UniformCurrent,
    opts: &StaticsOptions,
    step_m: f64,
    step_deg: f64,
) -> Result<Stiffness, Error> {
    let mut k = [[0.0; 6]; 6];
    for j in 0..6 {
        let step = if j < 3 { step_m } else { step_deg };
        let unit = if j < 3 { 1.0 } else { 1f64.to_radians() };
        let load = |sign: f64| -> Result<[f64; 6], Error> {
            let mut d = pose_dofs;
            d[j] += sign * step;
            Ok(solve(sys, &Pose::from_dofs_deg(d), water, opts)?.platform_load)
        };
        let (plus, minus) = (load(1.0)?, load(-1.0)?);
        for (i, row) in k.iter_mut().enumerate() {
            row[j] = -(plus[i] - minus[i]) / (2.0 * step * unit);
        }
    }
    Ok(Stiffness {
        pose_dofs,
        step_m,
        step_deg,
        k,
    })
}

/// The stiffness as a table with the units of each block.
pub fn describe_stiffness(s: &Stiffness) -> String {
    let p = s.pose_dofs;
    let mut out = format!(
        "mooring stiffness at surge {} m, sway {} m, heave {} m, roll {} deg, pitch {} deg, yaw {} deg\n\
         central differences of statics, steps {} m and {} deg; K = -dF/dx, global frame\n\
         rows Fx Fy Fz [N] Mx My Mz [N m]; columns surge sway heave [m] roll pitch yaw [rad]\n",
        p[0], p[1], p[2], p[3], p[4], p[5], s.step_m, s.step_deg
    );
    let names = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];
    out += &format!(
        "{:>4} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
        "", "surge", "sway", "heave", "roll", "pitch", "yaw"
    );
    for (n, row) in names.iter().zip(&s.k) {
        out += &format!("{n:>4}");
        for v in row {
            // No "-0" for an exact zero.
            let v = if *v == 0.0 { 0.0 } else { *v };
            out += &format!(" {v:>12.4e}");
        }
        out += "\n";
    }
    out
}
