//! A taut line in vacuum without gravity, both ends fixed, started from its first axial mode shape,
//! oscillates at the discrete chain's first axial frequency, as the central difference gives it
//! (required: 1 %). Closed form for N - 1 free equal masses M = m l0 between N equal springs
//! k = EA / l0 with fixed ends: w_1 = 2 sqrt(k / M) sin(pi / (2 N)); the central difference of
//! step h advances that mode at w_h = (2 / h) asin(w_1 h / 2), a period (w_1 h)^2 / 24 shorter
//! (4.57e-4 at the auto step of 3.333 ms). Measured against w_h: 6.0e-6, the interpolated zero
//! crossings of the 10 ms samples; tolerance 1.8e-5, 3x.

mod common;
use common::*;
use std::path::Path;
use vfmoor::backend::cpu::CpuBackend;
use vfmoor::backend::LineBackend;
use vfmoor::line::state::BatchState;
use vfmoor::vec3::V3;

#[test]
fn first_axial_mode_frequency() {
    let (n, length, ea, m) = (20usize, 100.0, 1.0e7, 10.0);
    // Fairlead 101 m from the anchor along a diagonal: 1 % pretension strain.
    let dir = V3::new(0.6, 0.0, 0.8);
    let anchor = V3::new(0.0, 0.0, -200.0);
    let fair = anchor + dir * 101.0;
    let lt = format!("diameter = 0.1\nmass_per_length = {m}\nea = {ea}\naxial_damping = 0.0");
    let (anchor_a, fair_a) = (anchor.to_array(), fair.to_array());
    let text = SingleLine {
        depth: 300.0,
        rho: 0.0,
        g: 0.0,
        line_type: &lt,
        anchor: anchor_a,
        fairlead: fair_a,
        length,
        segments: n,
        extra: "",
    }
    .toml();
    let case = case_text(&text, Path::new("axial.toml"));
    let l0 = length / n as f64;
    let (k, mass) = (ea / l0, m * l0);
    let w1 = 2.0 * (k / mass).sqrt() * (std::f64::consts::PI / (2.0 * n as f64)).sin();
    // Mode shape: axial displacement 0.05 m * sin(pi j / N), well inside the 1 m pre-stretch.
    let seg = 101.0 / n as f64;
    let pos: Vec<V3> = (0..=n)
        .map(|j| anchor + dir * (seg * j as f64 + 0.05 * (std::f64::consts::PI * j as f64 / n as f64).sin()))
        .collect();
    let state = BatchState::at_rest(&case.system, &pos, 1);
    let (h, substeps) = (case.mooring.h, case.mooring.substeps);
    let mut b = CpuBackend::new(case.system.clone(), state, case.water, h, substeps);
    let mid = n / 2;
    let rest = anchor + dir * (seg * mid as f64);
    let mut prev = (b.positions(0).unwrap()[mid] - rest).dot(dir);
    let mut crossings = vec![];
    let t_end = 20.0 * 2.0 * std::f64::consts::PI / w1;
    let mut t = 0.0;
    while t < t_end {
        b.step(t, &[fair], &[fair]).unwrap();
        t += case.dt;
        let u = (b.positions(0).unwrap()[mid] - rest).dot(dir);
        if prev > 0.0 && u <= 0.0 {
            // Linear interpolation of the downward zero crossing.
            crossings.push(t - case.dt * u / (u - prev));
        }
        prev = u;
    }
    let periods = crossings.len() - 1;
    let t_measured = (crossings[periods] - crossings[0]) / periods as f64;
    let t_chain = 2.0 * std::f64::consts::PI / w1;
    let t_exact = 2.0 * std::f64::consts::PI / ((2.0 / h) * (0.5 * w1 * h).asin());
    println!(
        "first axial mode: period {t_measured:.8} s vs closed form {t_exact:.8} s with the step ({:.2e} relative), {t_chain:.8} s without ({:.2e}), over {periods} periods (h = {h:.3e} s)",
        rel(t_measured, t_exact),
        rel(t_measured, t_chain)
    );
    assert!(periods >= 15);
    assert!(rel(t_measured, t_exact) < 1.8e-5);
}
