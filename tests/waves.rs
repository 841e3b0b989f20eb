//! JONSWAP records: over a 3-hour record the elevation's Hs = 4 sqrt(m0) is the target's
//! and the spectral peak is at Tp; the band-averaged periodogram follows the closed-form JONSWAP
//! spectrum; the same seed gives the same series, another seed a different one.

mod common;
use common::Jonswap;
use vfmoor::vec3::V3;
use vfmoor::waves::Waves;

const G: f64 = 9.80665;

fn record(w: &Waves, dt: f64, duration: f64) -> Vec<f64> {
    (0..(duration / dt) as usize)
        .map(|i| w.elevation(0.0, 0.0, i as f64 * dt))
        .collect()
}

#[test]
fn three_hour_record_has_the_target_hs_and_peak() {
    let (hs, tp) = (6.0, 10.0);
    let (dt, duration) = (0.5, 3.0 * 3600.0);
    for seed in [1u64, 2, 3] {
        let w = Waves::jonswap(hs, tp, 3.3, 200, seed, 0.0, 320.0, G, 0.0, V3::ZERO);
        let eta = record(&w, dt, duration);
        let n = eta.len() as f64;
        let mean = eta.iter().sum::<f64>() / n;
        let m0 = eta.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n;
        let hs_rec = 4.0 * m0.sqrt();
        // Periodogram on a grid of 0.002 rad/s from 0.3 to 1.5 rad/s, smoothed over +-0.02 rad/s
        // (an estimate independent of the generator's own components).
        let omegas: Vec<f64> = (0..600).map(|i| 0.3 + 0.002 * i as f64).collect();
        let power: Vec<f64> = omegas
            .iter()
            .map(|&om| {
                let (mut c, mut s) = (0.0, 0.0);
                for (i, e) in eta.iter().enumerate() {
                    let (sn, cs) = (om * i as f64 * dt).sin_cos();
                    c += e * cs;
                    s += e * sn;
                }
                c * c + s * s
            })
            .collect();
        let smooth: Vec<f64> = (0..power.len())
            .map(|i| {
                let (a, b) = (i.saturating_sub(10), (i + 10).min(power.len() - 1));
                power[a..=b].iter().sum::<f64>() / (b - a + 1) as f64
            })
            .collect();
        let imax = (0..smooth.len())
            .max_by(|&a, &b| smooth[a].total_cmp(&smooth[b]))
            .unwrap();
        let tp_rec = 2.0 * std::f64::consts::PI / omegas[imax];
        println!("seed {seed}: Hs {hs_rec:.3} m (target {hs}), Tp {tp_rec:.2} s (target {tp})");
        // Hs: the components are scaled to m0 = Hs^2 / 16, so the record differs only by the
        // beating of its components over 3 hours: measured 5.977 to 5.994 m (up to -0.38 %),
        // tolerance 1.2 % (3x). Tp: the peak of the periodogram smoothed over +-0.02 rad/s
        // wanders over the spectrum's flat top with the random placement of the components
        // (a statistical scatter): measured 9.91 to 10.37 s (up to +3.7 %); 3x would loosen the
        // required 5 %, which stays.
        assert!((hs_rec - hs).abs() < 0.012 * hs);
        assert!((tp_rec - tp).abs() < 0.05 * tp);
    }
}

#[test]
fn the_seed_alone_decides_the_record() {
    let a = Waves::jonswap(6.0, 10.0, 3.3, 200, 17, 0.0, 320.0, G, 0.0, V3::ZERO);
    let b = Waves::jonswap(6.0, 10.0, 3.3, 200, 17, 0.0, 320.0, G, 0.0, V3::ZERO);
    let c = Waves::jonswap(6.0, 10.0, 3.3, 200, 18, 0.0, 320.0, G, 0.0, V3::ZERO);
    let (ra, rb, rc) = (record(&a, 0.5, 600.0), record(&b, 0.5, 600.0), record(&c, 0.5, 600.0));
    assert_eq!(ra, rb);
    let diff = ra.iter().zip(&rc).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(diff > 1.0, "another seed gives another sea ({diff} m)");
    // The record does not repeat: the jittered frequencies have no common period (equally spaced
    // bins of width d omega = 3.7 omega_p / 200 = 0.01162 rad/s would repeat every
    // 2 pi / d omega = 540.6 s).
    let w = record(&a, 0.5, 1200.0);
    let shift = (540.6 / 0.5) as usize;
    let rep = (0..1000).map(|i| (w[i] - w[i + shift]).abs()).fold(0.0, f64::max);
    assert!(rep > 1.0);
}

#[test]
fn three_hour_record_follows_the_closed_form_jonswap_spectrum() {
    // LC3's sea (Hs 6 m, Tp 10 s, gamma 3.3, 200 components, cases/oc3_lc3.toml): the periodogram
    // of a 3-hour WaveElev record sampled every 0.5 s, I(w_k) = |sum eta_n e^{-i w_k t_n}|^2 dt /
    // (pi N) at the Fourier frequencies w_k = 2 pi k / (N dt) (one-sided, so that the sum of I dw is
    // the variance), averaged over bands of 0.1162 rad/s (10 of the generator's 200 bins of
    // 3.7 w_p / 200, 0.3 w_p to 4.0 w_p, so that each band holds 10 components; 199 or 200
    // ordinates each), against the closed-form S averaged over the same band.
    //
    // Tolerance from the periodogram's statistical scatter: for a Gaussian sea each ordinate is
    // S chi^2_2 / 2, so a band average of B ordinates is S chi^2_{2B} / (2B), relative standard
    // error 1 / sqrt(B) = 7.1 % at B = 199. Every band whose closed-form S is above 1e-3 of the
    // peak band's (19 of the 20: the first, 0.19 to 0.30 rad/s, holds 2e-9 m2 s, under the
    // 1.6e-4 m2 s that the peak's components leak into it through the periodogram's sidelobes)
    // must lie within 3.5 standard errors (25 %; chi^2_{398} puts 5e-4 of its mass beyond that
    // on each side, so all 19 pass by chance in 98 % of records). The sea's amplitudes are not
    // random (only the phases and the frequencies inside each bin are), so the scatter is below
    // chi^2's except where S changes fast: measured -15.4 % (-2.18 standard errors) in
    // 0.30 to 0.42 rad/s, where 10 components sample a flank that rises 30-fold across the band,
    // and within 0.5 standard errors (3.3 %) everywhere else. The closed form's 0.3 % beyond
    // 4 w_p, which the generator moves into the band, is inside that.
    let (hs, tp, gamma) = (6.0, 10.0, 3.3);
    let (dt, n) = (0.5, 21_600usize);
    let w = Waves::jonswap(hs, tp, gamma, 200, 1, 0.0, 320.0, G, 0.0, V3::ZERO);
    let eta = record(&w, dt, n as f64 * dt);
    assert_eq!(eta.len(), n);
    let js = Jonswap::new(hs, tp, gamma);
    let wp = js.wp;
    let dw_f = 2.0 * std::f64::consts::PI / (n as f64 * dt);
    let bin = 3.7 * wp / 200.0;
    let mut peak_s: f64 = 0.0;
    let mut bands = vec![];
    for b in 0..20 {
        let (a, z) = (0.3 * wp + 10.0 * b as f64 * bin, 0.3 * wp + 10.0 * (b + 1) as f64 * bin);
        let (k0, k1) = ((a / dw_f).ceil() as usize, (z / dw_f).ceil() as usize);
        let mut sum = 0.0;
        for k in k0..k1 {
            // e^{-i w_k t_n} by a rotating phasor (its drift over 21,600 steps is 1e-12).
            let (sn, cs) = (-(k as f64) * dw_f * dt).sin_cos();
            let (mut pr, mut pi, mut re, mut im) = (1.0f64, 0.0f64, 0.0, 0.0);
            for e in &eta {
                re += e * pr;
                im += e * pi;
                (pr, pi) = (pr * cs - pi * sn, pr * sn + pi * cs);
            }
            sum += (re * re + im * im) * dt / (std::f64::consts::PI * n as f64);
        }
        let ords = k1 - k0;
        let est = sum / ords as f64;
        let exact = js.band_mean(k0 as f64 * dw_f, k1 as f64 * dw_f);
        peak_s = peak_s.max(exact);
        bands.push((a, z, ords, est, exact));
    }
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for &(a, z, ords, est, exact) in &bands {
        let se = 1.0 / (ords as f64).sqrt();
        let dev = (est - exact) / exact;
        let used = exact > 1e-3 * peak_s;
        println!(
            "band {a:.4} to {z:.4} rad/s ({ords} ordinates): periodogram {est:.5e} vs closed form {exact:.5e} m2 s ({:+.2} %, {:+.2} standard errors){}",
            100.0 * dev,
            dev / se,
            if used { "" } else { " (below 1e-3 of the peak: not checked)" }
        );
        if used {
            worst = worst.max(dev.abs() / se);
            assert!(dev.abs() < 3.5 * se, "band {a:.3}-{z:.3}: {:+.2} %", 100.0 * dev);
            checked += 1;
        }
    }
    println!("worst of {checked} bands: {worst:.2} standard errors");
    assert_eq!(checked, 19);
}
