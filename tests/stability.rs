//! The stable mooring step is sharp: the explicit scheme, run with `CpuBackend` directly (the case
//! validation, which refuses a step above the bound, is bypassed as in tests/axial_wave.rs), stays
//! bounded just below the bound that `vfmoor::line::stability::stable_step` predicts and blows up
//! just above it, from a small perturbation of the nodes.
//!
//! The reference is the linear stability analysis of the central difference (docs/theory.md section 1,
//! "Stable time step"): `h < 2 (sqrt(1 + z^2) - z) / w`. For a taut line with both ends fixed the
//! highest axial mode of the discrete chain is w_max sin(pi (N - 1) / (2 N)), with w_max = 2 c / l0
//! the bound uses, so the true limit lies above the predicted one by 1 / sin(pi (N - 1) / (2 N))
//! (1.0014 at N = 30): 0.99 x the bound must be stable and 1.01 x unstable. The seabed-contact
//! mode is a single node on its spring, coupled to its neighbours only through the geometric
//! stiffness T / l0 (0.3 % of kbot d l0 on the OC3 line), so it is nearly sharp too: docs/theory.md
//! measured OC3 stable at 6.0 ms and unstable at 6.2 ms against the 6.06 ms bound.

mod common;
use common::*;
use std::path::Path;
use vfmoor::backend::cpu::CpuBackend;
use vfmoor::backend::LineBackend;
use vfmoor::case::Case;
use vfmoor::line::stability::{stable_step, StepLimit};
use vfmoor::line::state::BatchState;
use vfmoor::motion::Pose;
use vfmoor::statics;
use vfmoor::vec3::V3;

/// Runs `steps` steps of size `h` from `start` (at rest), the fairleads held at rest. Returns the
/// largest node distance from `rest` (`None` once the run is non-finite or beyond `blow_up` m:
/// blown up), and the largest step-to-step chatter |x^{n+1} - 2 x^n + x^{n-1}| of the nodes
/// listed in `watch` over the last 500 steps.
fn run(
    case: &Case,
    rest: &[V3],
    start: &[V3],
    h: f64,
    steps: usize,
    blow_up: f64,
    watch: &[usize],
) -> (Option<f64>, f64) {
    let state = BatchState::at_rest(&case.system, start, 1);
    let mut b = CpuBackend::new(case.system.clone(), state, case.water, h, 1);
    let off = &case.system.node_offset;
    let fair: Vec<V3> = (0..case.system.lines.len()).map(|l| rest[off[l + 1] - 1]).collect();
    let (mut worst, mut chatter): (f64, f64) = (0.0, 0.0);
    let (mut x1, mut x2) = (start.to_vec(), start.to_vec());
    for n in 0..steps {
        if b.step(n as f64 * h, &fair, &fair).is_err() {
            return (None, f64::INFINITY);
        }
        let x = b.positions(0).unwrap();
        let d = x.iter().zip(rest).map(|(a, r)| (*a - *r).norm()).fold(0.0, f64::max);
        if !d.is_finite() || d > blow_up {
            return (None, f64::INFINITY);
        }
        worst = worst.max(d);
        if n + 500 >= steps {
            for &j in watch {
                chatter = chatter.max((x[j] - x1[j] * 2.0 + x2[j]).norm());
            }
        }
        x2 = std::mem::replace(&mut x1, x);
    }
    (Some(worst), chatter)
}

/// A taut line in vacuum without gravity, 30 segments, 1 % pretension, BA as given.
fn taut_line(axial_damping: f64) -> (Case, Vec<V3>) {
    let (n, length) = (30usize, 100.0);
    let dir = V3::new(0.6, 0.0, 0.8);
    let anchor = V3::new(0.0, 0.0, -200.0);
    let fair = anchor + dir * 101.0;
    let lt = format!(
        "diameter = 0.1\nmass_per_length = 10.0\nea = 1.0e7\naxial_damping = {axial_damping}\ninternal_damping = 0.0"
    );
    let text = SingleLine {
        depth: 1000.0,
        rho: 0.0,
        g: 0.0,
        line_type: &lt,
        anchor: anchor.to_array(),
        fairlead: fair.to_array(),
        length,
        segments: n,
        extra: "[seabed]\nstiffness = 0.0\ndamping = 0.0\n",
    }
    .toml();
    let case = case_text(&text, Path::new("taut.toml"));
    let rest = (0..=n).map(|j| anchor + dir * (101.0 * j as f64 / n as f64)).collect();
    (case, rest)
}

/// `rest` with every interior node moved by up to `size` m in a random direction.
fn perturbed(rest: &[V3], size: f64, seed: u64) -> Vec<V3> {
    let mut rng = Rng(seed);
    let last = rest.len() - 1;
    rest.iter()
        .enumerate()
        .map(|(j, x)| {
            if j == 0 || j == last {
                *x
            } else {
                *x + rng.unit() * (size * rng.range(0.5, 1.0))
            }
        })
        .collect()
}

/// Runs the taut line at fractions of its bound: bounded at 0.95 and 0.99, blown up at 1.01 and
/// 1.1 (the brief's 0.95 / 1.1, and 1 % either side to show the bound is sharp, not only safe).
fn check_sharp(axial_damping: f64, expect: StepLimit) {
    let (case, rest) = taut_line(axial_damping);
    let s = stable_step(&case.system.lines[0], &case.system.seabed);
    let (bound, term) = s.limit();
    assert_eq!(term, expect, "{s:?}");
    let size = 1e-4;
    let start = perturbed(&rest, size, 7);
    // Blown up: grown by two orders of magnitude, beyond 1e-2 m. The tension-only elements go
    // slack once the alternation reaches their 0.034 m pre-stretch, which caps a blow-up (at
    // 0.028 m with BA, at tens of metres without) instead of letting it become non-finite.
    let blow_up = 1e2 * size;
    for fraction in [0.95, 0.99, 1.01, 1.1] {
        let steps = 20_000;
        let (e, _) = run(&case, &rest, &start, fraction * bound, steps, blow_up, &[]);
        println!(
            "{term}: bound {bound:.4e} s; at {fraction} x over {steps} steps the largest excursion is {e:?} m (perturbation {size:e} m; None: beyond {blow_up:e} m)"
        );
        if fraction < 1.0 {
            // Bounded: a linear undamped mode at 0.99 of its limit magnifies the displacement by
            // 1 / sqrt(1 - (w h / 2)^2) <= 7.1; measured at most 3.0 x the perturbation; 20 x
            // is far from a blow-up.
            let e = e.unwrap_or_else(|| panic!("{term}: unstable at {fraction} x the bound"));
            assert!(e < 20.0 * size, "{term}: {e} m at {fraction} x");
        } else {
            assert!(e.is_none(), "{term}: still bounded ({e:?} m) at {fraction} x the bound");
        }
    }
}

#[test]
fn the_axial_wave_bound_is_sharp() {
    check_sharp(0.0, StepLimit::AxialWave);
}

#[test]
fn the_axial_damping_bound_is_sharp() {
    // BA = -0.8: damping ratio 0.8 on the highest axial mode, bound 2 (sqrt(1.64) - 0.8) / w_max.
    check_sharp(-0.8, StepLimit::AxialDamping);
}

#[test]
fn the_seabed_contact_bound_of_oc3_is_sharp() {
    // The lines of cases/oc3_mooring.toml from their static state, fairleads held, the laid nodes
    // pushed 1 mm into the seabed, 20,000 steps. The contact mode (kbot d l0 with cbot, z = 2.8)
    // is overdamped: above the bound its unstable root is real and negative, so it grows as a
    // step-to-step alternation; the node then leaves the seabed (no suction), which caps it at a
    // limit cycle instead of a blow-up. So the test watches the laid nodes' chatter
    // |z^{n+1} - 2 z^n + z^{n-1}| over the last 500 steps: below the bound it decays to
    // round-off (measured 2.1e-10 m at 6.0 ms, tolerance 1e-9 m), above it it persists at its
    // start (measured 3.2e-4 m at 1.01 x, threshold 1e-5 m). Steps: 0.99 x the bound and docs/theory.md's stable 6.0 ms; 1.01 x and docs/theory.md's
    // unstable 6.2 ms, against the predicted 6.056 ms.
    let case = case("oc3_mooring.toml", &[]);
    let p = &case.system.lines[0];
    let s = stable_step(p, &case.system.seabed);
    let (bound, term) = s.limit();
    println!("OC3 line: bounds {s:?}");
    assert_eq!(term, StepLimit::SeabedContact);
    let st = statics::solve(&case.system, &Pose::default(), &case.water, &case.statics).unwrap();
    let rest = st.positions.clone();
    let off = &case.system.node_offset;
    let mut start = rest.clone();
    let zb = case.system.seabed.z;
    let mut laid = vec![];
    for l in 0..case.system.lines.len() {
        for (j, x) in start.iter_mut().enumerate().take(off[l + 1] - 1).skip(off[l] + 1) {
            if x.z < zb {
                x.z -= 1e-3;
                laid.push(j);
            }
        }
    }
    assert!(laid.len() >= 9, "{laid:?}");
    for (h, stable) in [
        (0.99 * bound, true),
        (6.0e-3, true),
        (1.01 * bound, false),
        (6.2e-3, false),
    ] {
        let (e, chatter) = run(&case, &rest, &start, h, 20_000, 1.0, &laid);
        println!(
            "OC3 seabed contact: h = {:.4} ms ({:.3} x the bound {:.4} ms): largest excursion {e:?} m, late chatter {chatter:.3e} m",
            h * 1e3,
            h / bound,
            bound * 1e3
        );
        assert!(e.is_some(), "the contact chatter stays small at {h} s");
        if stable {
            assert!(chatter < 1e-9, "chatter {chatter} m at {h} s");
        } else {
            assert!(chatter > 1e-5, "chatter {chatter} m at {h} s");
        }
    }
}

#[test]
fn a_taut_line_clear_of_the_seabed_steps_at_its_axial_bound() {
    // The taut line above, 100 m from a point 120 m above a 320 m seabed, with gravity, water
    // and the default seabed (kbot 3e6 Pa/m, cbot 3e5 Pa s/m). No shape of it reaches the seabed
    // (its lowest reach with the allowance is 108.6 m above it), so its step is the axial bound
    // with BA, 1.602 ms, 1.34 times the seabed-contact bound (1.196 ms) it would otherwise have. The reference is the
    // linear stability analysis the bounds come from (docs/theory.md section 1): 0.99 x the axial
    // bound runs bounded, as the_axial_damping_bound_is_sharp shows for the same line without
    // gravity, and the nodes never come near the seabed.
    let (n, length) = (30usize, 100.0);
    let dir = V3::new(0.6, 0.0, 0.8);
    let anchor = V3::new(0.0, 0.0, -200.0);
    let text = SingleLine {
        depth: 320.0,
        rho: 1025.0,
        g: 9.80665,
        line_type: "diameter = 0.1\nmass_per_length = 10.0\nea = 1.0e7\naxial_damping = -0.8",
        anchor: anchor.to_array(),
        fairlead: (anchor + dir * 101.0).to_array(),
        length,
        segments: n,
        extra: "",
    }
    .toml();
    let case = case_text(&text, Path::new("midwater.toml"));
    let s = stable_step(&case.system.lines[0], &case.system.seabed);
    let m = &case.mooring;
    println!(
        "mid-water taut line: bounds {s:?}; chosen limit {:.4} ms ({})",
        m.limit * 1e3,
        m.limit_term
    );
    assert_eq!(m.limit_term, StepLimit::AxialDamping);
    assert_eq!(m.limit, s.axial_damping);
    assert!(s.seabed_contact < m.limit / 1.3, "{s:?}");
    let st = statics::solve(&case.system, &Pose::default(), &case.water, &case.statics).unwrap();
    let rest = st.positions.clone();
    let lowest = rest.iter().map(|x| x.z).fold(f64::MAX, f64::min);
    assert!(lowest > case.system.seabed.z + 100.0, "{lowest}");
    let size = 1e-4;
    let start = perturbed(&rest, size, 11);
    let (e, _) = run(&case, &rest, &start, 0.99 * m.limit, 20_000, 1e2 * size, &[]);
    println!("at 0.99 x the axial bound: largest excursion {e:?} m");
    // Bounded as in check_sharp: at most 20 x the perturbation.
    let e = e.expect("unstable at 0.99 x the axial bound");
    assert!(e < 20.0 * size, "{e} m");
}
