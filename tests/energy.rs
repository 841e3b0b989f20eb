//! Energy: in vacuum with all damping off, a slack line hanging between two fixed ends, pushed
//! sideways and released, keeps its total energy (kinetic + gravity + elastic) over 100 swing
//! periods (required: 0.5 %). The deviation is taken of the energy the push put in (total
//! minus the static equilibrium's), which is far stricter than of the total. Measured 1.19e-7 of
//! it over 130 swings (the symplectic scheme's bounded energy oscillation with the centred
//! kinetic energy); tolerance 4e-7 (3x).

mod common;
use common::*;
use std::path::Path;
use vfmoor::backend::cpu::CpuBackend;
use vfmoor::backend::LineBackend;
use vfmoor::line::state::BatchState;
use vfmoor::line::LineParams;
use vfmoor::motion::Pose;
use vfmoor::statics;
use vfmoor::vec3::V3;

/// Gravity plus elastic energy of node positions `x` [J].
fn potential(p: &LineParams, g: f64, x: &[V3]) -> f64 {
    let n = p.segments;
    let mut e = 0.0;
    for (j, xj) in x.iter().enumerate() {
        let mass = if j == 0 || j == n {
            0.5 * p.node_mass
        } else {
            p.node_mass
        };
        e += mass * g * xj.z;
    }
    for i in 0..n {
        let strain = ((x[i + 1] - x[i]).norm() - p.l0) / p.l0;
        if strain > 0.0 {
            e += 0.5 * p.ea * strain * strain * p.l0;
        }
    }
    e
}

#[test]
fn hanging_line_conserves_energy_over_100_swings() {
    let (g, n, length) = (9.80665, 20usize, 100.0);
    let anchor = [0.0, 0.0, -100.0];
    let fair = [80.0, 0.0, -100.0];
    let lt = "diameter = 0.05\nmass_per_length = 10.0\nea = 1.0e7\naxial_damping = 0.0\ninternal_damping = 0.0";
    let extra = "[seabed]\nstiffness = 0.0\ndamping = 0.0\n[statics]\ntolerance = 1e-7\n";
    let text = SingleLine {
        depth: 400.0,
        rho: 0.0,
        g,
        line_type: lt,
        anchor,
        fairlead: fair,
        length,
        segments: n,
        extra,
    }
    .toml();
    let text = text.replace("dt = 0.01", "dt = 0.01\nmooring_dt = 0.001");
    let case = case_text(&text, Path::new("energy.toml"));
    let st = statics::solve(&case.system, &Pose::default(), &case.water, &case.statics).unwrap();
    assert!(st.lines[0].converged);
    let p = &case.system.lines[0];
    let e_static = potential(p, g, &st.positions);
    // Push: sideways (y) velocity 1 m/s * sin(pi s / L), ends fixed.
    let h = case.mooring.h;
    let mut state = BatchState::at_rest(&case.system, &st.positions, 1);
    for j in 1..n {
        let v = (std::f64::consts::PI * j as f64 / n as f64).sin();
        state.x_prev[j] = state.x[j] - V3::new(0.0, v * h, 0.0);
    }
    let mut b = CpuBackend::new(case.system.clone(), state, case.water, h, 1);
    // Sag about 25 m: the lowest swing mode has a period of about 2 pi sqrt(sag / g) ~ 10 s;
    // 100 periods take well under the 1200 s run.
    let fair_v = V3::from_array(fair);
    // Drive the loop by hand to keep x^{n-1}, x^n, x^{n+1} for the centred kinetic energy.
    let mut x_old = b.state().x_prev.clone();
    let mut x_cur = b.positions(0).unwrap();
    let centred = |x_old: &[V3], x_cur: &[V3], x_new: &[V3]| {
        let mut ke = 0.0;
        for j in 1..n {
            let v = (x_new[j] - x_old[j]) / (2.0 * h);
            ke += 0.5 * p.node_mass * v.norm2();
        }
        ke + potential(p, g, x_cur)
    };
    let mut t = 0.0;
    let mut e0 = None;
    let (mut e_min, mut e_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y_prev = 0.0;
    let mut swings = 0usize;
    let mid = n / 2;
    while t < 1200.0 {
        b.step(t, &[fair_v], &[fair_v]).unwrap();
        t += h;
        let x_new = b.positions(0).unwrap();
        let e = centred(&x_old, &x_cur, &x_new);
        e0.get_or_insert(e);
        e_min = e_min.min(e);
        e_max = e_max.max(e);
        if y_prev < 0.0 && x_new[mid].y >= 0.0 {
            swings += 1;
        }
        y_prev = x_new[mid].y;
        x_old = x_cur;
        x_cur = x_new;
    }
    let e0 = e0.unwrap();
    let put_in = e0 - e_static;
    let drift = (e_max - e0).abs().max((e_min - e0).abs());
    println!(
        "energy put in {put_in:.3} J, largest deviation {drift:.3e} J = {:.3e} % over {swings} swings",
        100.0 * drift / put_in
    );
    assert!(swings >= 100, "only {swings} swing periods");
    assert!(drift < 4e-7 * put_in, "{drift} J of {put_in} J");
}
