//! JONSWAP records (issue 4): over a 3-hour record the elevation's Hs = 4 sqrt(m0) is within 2 % of
//! the target and the spectral peak within 5 % of Tp; the same seed gives the same series, another
//! seed a different one.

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
        assert!((hs_rec - hs).abs() < 0.02 * hs);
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
