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
        // 100 periods of 0.9 MN +- 0.3 MN from the mean: 99.5 cycles of the full 0.6 MN range and
        // two half cycles of 0.3 MN at the ends (as ASTM E1049 counts the residue), so
        // D = sum n s^m / a_D with s = range / (2 pi d^2 / 4) exactly.
        let curve = TnCurve::studless_chain(0.062);
        let x: Vec<f64> = (0..=100_000)
            .map(|i| 0.9e6 + 0.3e6 * (2.0 * std::f64::consts::PI * i as f64 / 1000.0).sin())
            .collect();
        let d = curve.damage(&count(&x));
        let s = 0.6e6 / (2.0 * std::f64::consts::PI * 0.062 * 0.062 / 4.0) / 1e6;
        let closed = (99.5 * s.powi(3) + 2.0 * 0.5 * (s / 2.0).powi(3)) / 6.0e10;
        println!(
            "sine damage {d:.6e} vs closed form {closed:.6e} ({:.2e} relative)",
            (d - closed).abs() / closed
        );
        // Measured 3.1e-15 (was 0.4 % against 100 whole cycles, the ends left out); 1e-12 is
        // round-off.
        assert!((d - closed).abs() < 1e-12 * closed, "{d} vs {closed}");
    }

    #[test]
    fn nominal_diameter_changes_damage_ninefold() {
        // (0.09 / 0.062)^(2 m) = 9.4 for m = 3: why the nominal diameter matters, in numbers.
        let c = [Cycle {
            range: 1e5,
            mean: 0.0,
            count: 1.0,
        }];
        let r = TnCurve::studless_chain(0.062).damage(&c) / TnCurve::studless_chain(0.09).damage(&c);
        println!(
            "damage ratio {r}: {:.1e} relative from (0.09 / 0.062)^6",
            (r - (0.09f64 / 0.062).powi(6)).abs() / r
        );
        // Round-off: measured 3.8e-16; 1e-12 (not 3x, below machine-dependent powf round-off).
        assert!((r - (0.09f64 / 0.062).powi(6)).abs() < 1e-12 * r && r > 9.0);
    }
}
