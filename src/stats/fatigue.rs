//! Miner damage of tension cycles on a T-N curve `N = a_D s^-m` (DNV-OS-E301, Ch. 2 Sec. 2,
//! "Fatigue limit state": s the nominal stress range [MPa] of the chain, the tension range over the
//! cross-section of the link's two legs, 2 pi d^2 / 4, with d the nominal diameter).

use super::rainflow::Cycle;

/// A T-N curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TnCurve {
    /// Intercept a_D [cycles MPa^m].
    pub a_d: f64,
    /// Slope m [-].
    pub m: f64,
    /// Nominal chain diameter [m] (not the hydrodynamic one: a 77.7 kg/m studless chain is about
    /// 62 mm nominal where OC3's equivalent diameter is 90 mm).
    pub nominal_diameter: f64,
}

impl TnCurve {
    /// DNV-OS-E301 studless chain: a_D = 6.0e10, m = 3.0.
    pub fn studless_chain(nominal_diameter: f64) -> TnCurve {
        TnCurve {
            a_d: 6.0e10,
            m: 3.0,
            nominal_diameter,
        }
    }

    /// Nominal stress range [MPa] of a tension range [N].
    pub fn stress_range(&self, tension_range: f64) -> f64 {
        let area = 2.0 * std::f64::consts::PI * self.nominal_diameter * self.nominal_diameter / 4.0;
        tension_range / area / 1e6
    }

    /// Miner damage of one counted cycle (or half cycle): n / N(s) = n s^m / a_D.
    pub fn cycle_damage(&self, c: &Cycle) -> f64 {
        c.count * self.stress_range(c.range).powf(self.m) / self.a_d
    }

    /// Miner damage of counted cycles: sum n_i / N(s_i).
    pub fn damage(&self, cycles: &[Cycle]) -> f64 {
        cycles.iter().map(|c| self.cycle_damage(c)).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::rainflow::count;

    #[test]
    fn constant_amplitude_sine_matches_the_closed_form() {
        // 100 periods of 0.9 MN +- 0.3 MN: D = n s^m / a_D with s = 0.6 MN / (2 pi d^2 / 4).
        let curve = TnCurve::studless_chain(0.062);
        let x: Vec<f64> = (0..=100_000)
            .map(|i| 0.9e6 + 0.3e6 * (2.0 * std::f64::consts::PI * i as f64 / 1000.0).sin())
            .collect();
        let d = curve.damage(&count(&x));
        let s = 0.6e6 / (2.0 * std::f64::consts::PI * 0.062 * 0.062 / 4.0) / 1e6;
        let closed = 100.0 * s.powi(3) / 6.0e10;
        assert!((d - closed).abs() < 0.01 * closed, "{d} vs {closed}");
    }

    #[test]
    fn nominal_diameter_changes_damage_ninefold() {
        // (0.09 / 0.062)^(2 m) = 9.4 for m = 3: the warning, in numbers.
        let c = [Cycle {
            range: 1e5,
            mean: 0.0,
            count: 1.0,
        }];
        let r = TnCurve::studless_chain(0.062).damage(&c) / TnCurve::studless_chain(0.09).damage(&c);
        assert!((r - (0.09f64 / 0.062).powi(6)).abs() < 1e-9 * r && r > 9.0);
    }
}
