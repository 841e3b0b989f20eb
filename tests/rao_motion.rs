//! RAO-driven motion and the RAOs vfmoor computes.
//!
//! - `vfmoor rao` of the VolturnUS-S against the independent frequency-domain solution of the
//!   same WAMIT data and MoorPy's mooring stiffness (`tests/data/volturnus_rao.json`, written by
//!   `validation/reference_volturnus_rao.py`).
//! - In a regular wave the motion is the closed form |R| a cos(ωt + arg R) of the RAO table.
//! - In JONSWAP seas, across an ensemble's realizations, each DOF's variance in frequency bands
//!   against the integral of |RAO(ω)|² S(ω) over the band.

mod common;

use common::volturnus::{linear_mooring, reference};
use common::{case, read_csv, Jonswap};
use nalgebra::Complex;
use vfmoor::ensemble::plan::{Ensemble, Floating};

/// The RAO CSV that ships with the case: (period, heading) -> six complex RAOs, translations
/// [m/m], rotations [deg/m], phases leading (its header says so).
fn shipped_raos() -> Vec<(f64, f64, [Complex<f64>; 6])> {
    let (h, rows) = read_csv(&common::root().join("cases/data/iea15_volturnus_rao.csv"));
    assert_eq!(h[0], "period");
    rows.iter()
        .map(|r| {
            let x = std::array::from_fn(|d| Complex::from_polar(r[2 + 2 * d], r[3 + 2 * d].to_radians()));
            (r[0], r[1], x)
        })
        .collect()
}

/// The shipped RAOs at heading 0 by increasing ω: (ω, RAOs).
fn heading_zero() -> Vec<(f64, [Complex<f64>; 6])> {
    let mut v: Vec<(f64, [Complex<f64>; 6])> = shipped_raos()
        .into_iter()
        .filter(|r| r.1 == 0.0)
        .map(|r| (2.0 * std::f64::consts::PI / r.0, r.2))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// `vfmoor rao` with the reference's linear mooring: at every period of the reference on the
/// WAMIT grid and both headings, each DOF's RAO against the reference's, relative to the largest
/// translation (or rotation) there.
#[test]
fn computed_raos_match_the_frequency_domain_reference() {
    let r = reference();
    let sets = linear_mooring(&r);
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    let c = case("iea15_volturnus.toml", &sets);
    let got = vfmoor::case::rao::compute(&c).unwrap();
    let t = &got.table;
    let mut worst = 0.0f64;
    for p in r["periods"].as_array().unwrap() {
        if !p["on_wamit_grid"].as_bool().unwrap() {
            continue;
        }
        let w = p["omega_rad_s"].as_f64().unwrap();
        let f = t.omega.iter().position(|&x| (x - w).abs() < 1e-6 * w).unwrap();
        for (hk, hv) in p["headings"].as_object().unwrap() {
            let h = t
                .headings
                .iter()
                .position(|&x| x == hk.parse::<f64>().unwrap())
                .unwrap();
            let ours = &t.x[f * t.headings.len() + h];
            let re = &hv["rao"];
            let refx: Vec<Complex<f64>> = (0..6)
                .map(|d| Complex::new(re[d]["re"].as_f64().unwrap(), re[d]["im"].as_f64().unwrap()))
                .collect();
            for d in 0..6 {
                let kind = if d < 3 { 0..3 } else { 3..6 };
                let scale = kind.map(|k| refx[k].norm()).fold(0.0, f64::max);
                worst = worst.max((ours[d] - refx[d]).norm() / scale);
            }
        }
    }
    println!("worst RAO difference {worst:.3e} of the largest of its kind");
    // Measured 4.2e-7 (the same equations; the reference's slack thread of 0.01 kg/m adds a
    // little stiffness); tolerance 1.3e-6, 3x.
    assert!(worst < 1.3e-6, "{worst}");
    // The natural periods: surge, heave, pitch of the reference (each with A(ω_n)).
    let np = &r["natural_periods"];
    for dof in ["surge", "heave", "pitch"] {
        let tr = np[dof]["period_s"].as_f64().unwrap();
        let near = got
            .natural_periods
            .iter()
            .map(|t| (t - tr).abs() / tr)
            .fold(f64::INFINITY, f64::min);
        println!("{dof}: reference {tr:.4} s, nearest of ours {near:.2e} off");
        // Measured 8.0e-8 (surge), 2.2e-9, 4.0e-8; tolerance 2.5e-7, 3x the largest.
        assert!(near < 2.5e-7, "{dof}: {near}");
    }
}

/// Wave number of ω [rad/s] in water of depth h [m] (g = 9.81): Newton on ω² = g k tanh(k h).
fn wave_number(w: f64, h: f64) -> f64 {
    let mut k = w * w / 9.81;
    for _ in 0..100 {
        let f = 9.81 * k * (k * h).tanh() - w * w;
        let df = 9.81 * (k * h).tanh() + 9.81 * k * h / (k * h).cosh().powi(2);
        k -= f / df;
    }
    k
}

/// A regular wave from 30 deg at a period of the RAO table (2 pi / 0.6 s, no interpolation):
/// every DOF channel of the run is mean + |R| a cos(ωt - k s0 + arg R), the crest at the origin
/// at t = 0 and s0 the mean position along the waves' direction (the RAOs' phases are those of
/// the wave at the body).
#[test]
fn a_regular_wave_moves_the_platform_as_the_closed_form() {
    let (period, _, rao) = shipped_raos()
        .into_iter()
        .find(|r| (r.0 - 2.0 * std::f64::consts::PI / 0.6).abs() < 1e-4 && r.1 == 30.0)
        .unwrap();
    let w = 2.0 * std::f64::consts::PI / period;
    let waves = format!("waves={{kind=\"regular\", height=2.0, period={period}, direction=30.0}}");
    let c = case("iea15_volturnus_rao.toml", &["simulation.duration=30", &waves]);
    let (h, rows) = common::cpu_series(&c);
    let mean = [0.42, 0.0, -0.351, 0.0, -1.451, 0.0];
    let shift = wave_number(w, 200.0) * 0.42 * 30f64.to_radians().cos();
    let names = ["PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw"];
    let mut worst = 0.0f64;
    for (d, n) in names.iter().enumerate() {
        let col = h.iter().position(|x| x == n).unwrap();
        for r in &rows {
            let closed = mean[d] + rao[d].norm() * 1.0 * (w * r[0] - shift + rao[d].arg()).cos();
            worst = worst.max((r[col] - closed).abs());
        }
    }
    println!("worst difference from the closed form {worst:.3e} m or deg");
    // Round-off (the run and this test read the same digits of the CSV; the run advances the
    // components' phasors by complex products, 1500 steps here): measured 5.9e-15; tolerance
    // 1.8e-14, 3x.
    assert!(worst < 1.8e-14, "{worst}");
}

/// |R(ω)|² by complex-linear interpolation in the table (as the table is defined).
fn rao2(t: &[(f64, [Complex<f64>; 6])], w: f64, d: usize) -> f64 {
    let i = t.partition_point(|r| r.0 <= w).clamp(1, t.len() - 1);
    let s = (w - t[i - 1].0) / (t[i].0 - t[i - 1].0);
    (t[i - 1].1[d] * (1.0 - s) + t[i].1[d] * s).norm_sqr()
}

/// Power of `x` (sampled every `dt`) between `a` and `b` rad/s: the one-sided periodogram of the
/// Hann-windowed record summed, divided by the window's mean square (3/8), so that a band next to
/// a stronger one does not take in its leakage.
fn band_power(x: &[f64], dt: f64, a: f64, b: f64) -> f64 {
    let n = x.len();
    let hann = |i: usize| (std::f64::consts::PI * i as f64 / n as f64).sin().powi(2);
    let x: Vec<f64> = x.iter().enumerate().map(|(i, v)| v * hann(i)).collect();
    let dw = 2.0 * std::f64::consts::PI / (n as f64 * dt);
    let (k0, k1) = ((a / dw).ceil() as usize, (b / dw).ceil() as usize);
    (k0..k1)
        .map(|k| {
            let (st, ct) = (k as f64 * dw * dt).sin_cos();
            let (mut re, mut im, mut c, mut s) = (0.0, 0.0, 1.0, 0.0);
            for &v in &x {
                re += v * c;
                im += v * s;
                (c, s) = (c * ct - s * st, s * ct + c * st);
            }
            2.0 * (re * re + im * im) / (n * n) as f64
        })
        .sum::<f64>()
        / 0.375
}

/// Across 24 realizations of `cases/iea15_volturnus_rao.toml` (Hs 6 m, Tp 10 s), the surge, heave
/// and pitch variance in five bands of the spectrum against ∫ |RAO|² S dω over the band.
///
/// The test: each realization's band power is one draw; the mean of 24 draws against the
/// integral, within 3 standard errors of that mean plus 1 % (the band edges fall between
/// periodogram bins, and the record's finite length leaks power across them).
#[test]
fn jonswap_motion_spectra_follow_the_rao_squared_times_the_wave_spectrum() {
    let path = common::root().join("cases/iea15_volturnus_rao.toml");
    let ens = Ensemble::load(&path, &[]).unwrap();
    let raos = heading_zero();
    let js = Jonswap::new(6.0, 10.0, 3.3);
    let (dt, n, t0) = (0.5, 8192, 60.0);
    let bands = [(0.35, 0.5), (0.5, 0.6), (0.6, 0.75), (0.75, 1.0), (1.0, 1.5)];
    let mut worst = 0.0f64;
    for d in [0, 2, 4] {
        let mut draws = vec![vec![]; bands.len()];
        for i in 0..24 {
            let m = ens.member(i, false).unwrap();
            let Floating::Prescribed { motion, .. } = &m.floating else {
                panic!("prescribed")
            };
            let x: Vec<f64> = (0..n).map(|k| motion.dofs_at(t0 + k as f64 * dt)[d]).collect();
            let mean = x.iter().sum::<f64>() / n as f64;
            let x: Vec<f64> = x.iter().map(|v| v - mean).collect();
            for (b, &(lo, hi)) in bands.iter().enumerate() {
                draws[b].push(band_power(&x, dt, lo, hi));
            }
        }
        for (b, &(lo, hi)) in bands.iter().enumerate() {
            let m = 2000;
            let dw = (hi - lo) / m as f64;
            let expect: f64 = (0..m)
                .map(|k| {
                    let w = lo + (k as f64 + 0.5) * dw;
                    rao2(&raos, w, d) * js.s(w) * dw
                })
                .sum();
            let v = &draws[b];
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
            let se = sd / (v.len() as f64).sqrt();
            let z = (mean - expect).abs() / (3.0 * se + 0.01 * expect);
            println!(
                "dof {d} band {lo}-{hi} rad/s: mean {mean:.4e}, expected {expect:.4e} ({:+.2} %), standard error {:.2} %",
                100.0 * (mean / expect - 1.0),
                100.0 * se / expect
            );
            worst = worst.max(z);
        }
    }
    assert!(worst < 1.0, "a band lies outside 3 standard errors + 1 %: {worst}");
}
