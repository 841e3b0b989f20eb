//! Gumbel (type I extreme value) fits of sample maxima: method of moments and maximum likelihood,
//! quantiles, and the asymptotic standard errors of the maximum-likelihood estimates.

/// Euler-Mascheroni constant.
const EULER: f64 = 0.577_215_664_901_532_9;

/// A Gumbel distribution F(x) = exp(-exp(-(x - mu) / beta)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gumbel {
    /// Location (the mode: the most probable maximum).
    pub mu: f64,
    /// Scale.
    pub beta: f64,
}

impl Gumbel {
    /// Method of moments: beta = s sqrt(6) / pi, mu = mean - gamma beta (sample std with n - 1).
    pub fn moments(x: &[f64]) -> Gumbel {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let s = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let beta = s * 6f64.sqrt() / std::f64::consts::PI;
        Gumbel {
            mu: mean - EULER * beta,
            beta,
        }
    }

    /// Maximum likelihood: beta solves beta = mean - sum x e^{-x/beta} / sum e^{-x/beta} (Newton
    /// from the moments estimate), then mu = -beta ln(mean of e^{-x/beta}).
    pub fn max_likelihood(x: &[f64]) -> Gumbel {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let shift = x.iter().cloned().fold(f64::INFINITY, f64::min);
        let mut beta = Gumbel::moments(x).beta.max(1e-12);
        for _ in 0..100 {
            // Shifted by the minimum for overflow safety; the ratio is shift-invariant.
            let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
            for &v in x {
                let y = v - shift;
                let w = (-y / beta).exp();
                s0 += w;
                s1 += y * w;
                s2 += y * y * w;
            }
            let g = beta - (mean - shift) + s1 / s0;
            // d/dbeta of s1/s0 = (s2 s0 - s1^2) / (s0^2 beta^2).
            let dg = 1.0 + (s2 * s0 - s1 * s1) / (s0 * s0 * beta * beta);
            let step = g / dg;
            beta -= step;
            if step.abs() < 1e-12 * beta {
                break;
            }
        }
        let s0: f64 = x.iter().map(|v| (-(v - shift) / beta).exp()).sum::<f64>() / n;
        Gumbel {
            mu: shift - beta * s0.ln(),
            beta,
        }
    }

    /// The value not exceeded with probability p.
    pub fn quantile(&self, p: f64) -> f64 {
        self.mu - self.beta * (-p.ln()).ln()
    }

    /// Asymptotic standard errors (mu, beta) of maximum-likelihood estimates from n samples:
    /// var(mu) = 1.1087 beta^2 / n, var(beta) = 0.6079 beta^2 / n.
    pub fn ml_standard_errors(&self, n: usize) -> (f64, f64) {
        let n = n as f64;
        ((1.1087 / n).sqrt() * self.beta, (0.6079 / n).sqrt() * self.beta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples of Gumbel(mu, beta) by the inverse CDF on a SplitMix64 sequence.
    fn samples(mu: f64, beta: f64, n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
                let mut z = s;
                z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                let u = ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64;
                mu - beta * (-(u.max(1e-300)).ln()).ln()
            })
            .collect()
    }

    #[test]
    fn fits_recover_the_parameters_within_the_sampling_error() {
        // n = 500 maxima of Gumbel(1.9 MN, 60 kN): each estimate within 3 standard errors
        // (ML: 0.047 beta for mu and 0.035 beta for beta at n = 500). A statistical test: the
        // tolerance is set by the estimators' standard errors (measured at most 1.27 of them for
        // ML and 1.78 for the moments over the 5 seeds), not by 3x a measurement.
        let (mu, beta, n) = (1.9e6, 6.0e4, 500);
        for seed in 1..=5 {
            let x = samples(mu, beta, n, seed);
            let ml = Gumbel::max_likelihood(&x);
            let mm = Gumbel::moments(&x);
            let (se_mu, se_beta) = ml.ml_standard_errors(n);
            println!(
                "seed {seed}: ML mu {:+.2}, beta {:+.2}; moments mu {:+.2}, beta {:+.2} ML standard errors",
                (ml.mu - mu) / se_mu,
                (ml.beta - beta) / se_beta,
                (mm.mu - mu) / se_mu,
                (mm.beta - beta) / se_beta
            );
            assert!((ml.mu - mu).abs() < 3.0 * se_mu, "seed {seed}: mu {}", ml.mu);
            assert!((ml.beta - beta).abs() < 3.0 * se_beta, "seed {seed}: beta {}", ml.beta);
            // Moments are less efficient: allow 4 ML standard errors.
            assert!((mm.mu - mu).abs() < 4.0 * se_mu && (mm.beta - beta).abs() < 4.0 * se_beta);
        }
    }

    #[test]
    fn quantiles() {
        let g = Gumbel { mu: 100.0, beta: 10.0 };
        println!(
            "mode {:.1e} from 100; p90 {:.1e} from 100 + 10 x 2.250367",
            (g.quantile((-1.0f64).exp()) - 100.0).abs(),
            (g.quantile(0.9) - (100.0 + 10.0 * 2.250_367)).abs()
        );
        assert!(
            (g.quantile((-1.0f64).exp()) - 100.0).abs() < 1e-12,
            "the mode is the exp(-1) quantile"
        );
        // -ln(-ln 0.9) = 2.2503673 is given to 7 digits here: measured 3.3e-6 from it, and 1e-5
        // (3x) is also the constant's rounding times beta.
        assert!((g.quantile(0.9) - (100.0 + 10.0 * 2.250_367)).abs() < 1e-5);
    }
}
