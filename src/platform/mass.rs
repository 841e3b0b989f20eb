//! Mass properties of the support structure and rotor assembled from components by parallel axes
//! (docs/theory.md section 4).

use nalgebra::{Matrix3, Vector3};

/// One rigid component: mass, centre of mass in the body frame about the reference point, and
/// inertia about its own centre of mass (body axes).
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass [m], body frame, from the reference point O_t.
    pub cm: Vector3<f64>,
    /// Inertia about its own centre of mass [kg m^2].
    pub inertia: Matrix3<f64>,
}

/// Whole-body mass properties about the reference point.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Total mass m [kg].
    pub mass: f64,
    /// O_t -> centre of mass r_c [m], body frame.
    pub cm: Vector3<f64>,
    /// Inertia about O_t [kg m^2], body axes.
    pub inertia: Matrix3<f64>,
}

/// Parallel-axis assembly: J_O = sum (I_i + m_i (|r_i|^2 I - r_i r_i^T)).
pub fn assemble(components: &[Component]) -> MassProperties {
    let mass: f64 = components.iter().map(|c| c.mass).sum();
    let cm = components.iter().map(|c| c.cm * c.mass).sum::<Vector3<f64>>() / mass;
    let inertia = components
        .iter()
        .map(|c| c.inertia + (Matrix3::identity() * c.cm.norm_squared() - c.cm * c.cm.transpose()) * c.mass)
        .sum();
    MassProperties { mass, cm, inertia }
}

/// Inertia of a slender body of `mass` spread linearly from density `rho_bottom` to `rho_top`
/// (per length, any unit) over `length`, about its own centre of mass, axis along body z:
/// (transverse, transverse, 0) [kg m^2]. Used for the tapered OC3 tower (stated approximation).
pub fn tapered_rod(mass: f64, length: f64, rho_bottom: f64, rho_top: f64) -> (f64, Matrix3<f64>) {
    // Linear density rho(s) = a + b s on s in [0, L]; centre of mass s_c; I = int rho (s - s_c)^2.
    let (a, b) = (rho_bottom, (rho_top - rho_bottom) / length);
    let m_raw = a * length + b * length * length / 2.0;
    let s1 = a * length * length / 2.0 + b * length.powi(3) / 3.0;
    let s2 = a * length.powi(3) / 3.0 + b * length.powi(4) / 4.0;
    let sc = s1 / m_raw;
    let i_raw = s2 - m_raw * sc * sc;
    let scale = mass / m_raw;
    let i = i_raw * scale;
    (sc, Matrix3::from_diagonal(&Vector3::new(i, i, 0.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_point_masses_by_parallel_axes() {
        let c = |m: f64, z: f64| Component {
            name: "p".into(),
            mass: m,
            cm: Vector3::new(0.0, 0.0, z),
            inertia: Matrix3::zeros(),
        };
        let mp = assemble(&[c(2.0, 1.0), c(1.0, -2.0)]);
        println!(
            "cm {:.1e}, Ixx {:.1e} from 6, Izz {:.1e}",
            mp.cm.z.abs(),
            (mp.inertia[(0, 0)] - 6.0).abs(),
            mp.inertia[(2, 2)].abs()
        );
        assert_eq!(mp.mass, 3.0);
        assert!(mp.cm.z.abs() < 1e-15);
        // Ixx = sum m z^2 = 2 + 4 = 6, Izz = 0.
        assert!((mp.inertia[(0, 0)] - 6.0).abs() < 1e-12 && mp.inertia[(2, 2)].abs() < 1e-12);
    }

    #[test]
    fn uniform_rod_inertia() {
        // Uniform rod: centre at L/2, I = m L^2 / 12.
        let (sc, i) = tapered_rod(12.0, 2.0, 1.0, 1.0);
        println!(
            "rod centre {:.1e} from 1, I {:.1e} from 4",
            (sc - 1.0).abs(),
            (i[(0, 0)] - 4.0).abs()
        );
        assert!((sc - 1.0).abs() < 1e-12);
        assert!((i[(0, 0)] - 4.0).abs() < 1e-12);
    }
}
