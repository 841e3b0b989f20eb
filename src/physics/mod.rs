//! Line physics, one term per file, each the CPU (f64) twin of the WGSL function of the same name
//! in the `shaders/` file of the same name (docs/theory.md section 1); `tests/gpu_terms.rs` compares the
//! two. The terms are pure functions of the node and element state so that the stepping kernel
//! ([`crate::line::kernel`]), the statics and the tests share one definition.

pub mod internal_force;
pub mod morison;
pub mod point;
pub mod seabed;
pub mod surface;
pub mod update;

/// Wet weight per unit length (Eq. 58): `(rho_l - rho_w) g A = (m_l - rho_w A) g` [N/m].
///
/// Positive for a line that sinks. OC3: 77.7066 kg/m, d = 0.09 m, rho_w = 1025, g = 9.80665 gives
/// 698.094 N/m.
pub fn wet_weight_per_length(mass_per_length: f64, diameter: f64, rho_water: f64, gravity: f64) -> f64 {
    let area = std::f64::consts::PI * diameter * diameter / 4.0;
    (mass_per_length - rho_water * area) * gravity
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn oc3_wet_weight() {
        // docs/theory.md sections 1 and 4: 698.094 N/m published (6 significant digits); MoorPy
        // computes 698.094536915375 from the same inputs (moorpy_static.json).
        let w = wet_weight_per_length(77.7066, 0.09, 1025.0, 9.80665);
        println!(
            "wet weight {w:.12} N/m: {:.1e} from MoorPy's, {:.1e} from the published",
            (w - 698.094536915375).abs(),
            (w - 698.094).abs()
        );
        // MoorPy's number: measured 0; 1e-12 (15 ulps) is round-off, not 3x of 0. The published
        // number is 698.094536... cut to 698.094 (measured 5.4e-4 from it): 1e-3 is set by its
        // digits.
        assert!((w - 698.094536915375).abs() < 1e-12, "w = {w}");
        assert!((w - 698.094).abs() < 1e-3, "w = {w}");
    }

    #[test]
    fn wet_weight_in_vacuum_is_dry_weight() {
        let w = wet_weight_per_length(10.0, 0.1, 0.0, 9.81);
        println!("dry weight {w} N/m: {:.1e} from 98.1", (w - 98.1).abs());
        // Round-off (measured 1.4e-14); 1e-12 stays.
        assert!((w - 98.1).abs() < 1e-12);
    }
}
