//! The rigid bodies of an ElastoDyn model, the arithmetic of `validation/iea15_rigid_mass.py`:
//! each body a mass, its centre and its inertia tensor about that centre, in the platform's body
//! frame about the reference point (x downwind, z up). Distributed masses (the tower's TMassDen,
//! a blade's BMassDen) are interpolated linearly between their stations, [`REFINE`] points to an
//! interval, and summed as point masses at the middle of each piece.
//!
//! The rotor's geometry is ElastoDyn's (`modules/elastodyn/src/ElastoDyn.f90`, `SetCoordSy`, v4.0):
//! the shaft's downwind axis c1 = cos(ShftTilt) xn + sin(ShftTilt) zn, the rotor apex OverHang c1
//! from the shaft's point Twr2Shft above the tower top, blade k's span axis
//! sin(PreCone) c1 + cos(PreCone) (cos(phi_k) c2 + sin(phi_k) c3) with c2 = -sin(ShftTilt) xn +
//! cos(ShftTilt) zn, c3 = -yn and phi_k = Azimuth - AzimB1Up + 360 (k - 1) / NumBl from blade 1
//! up; the nacelle frame turned NacYaw about the tower axis.

use nalgebra::{Matrix3, Vector3};

/// Points an interval of a station table is cut into.
pub const REFINE: usize = 20;

/// A rigid body: mass [kg], centre [m] and inertia tensor about its centre [kg m^2], with the
/// inputs each came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: &'static str,
    pub mass: f64,
    pub cm: Vector3<f64>,
    pub inertia: Matrix3<f64>,
    /// Where the mass, the centre and the inertia came from.
    pub from: [String; 3],
}

/// A point mass [kg] at a position [m].
pub type Point = (f64, Vector3<f64>);

/// The body of point masses `pts` with `own` inertia added about its centre.
/// A body without mass has its centre at the origin.
pub fn point_masses(name: &'static str, pts: &[Point], own: Matrix3<f64>, from: [String; 3]) -> Body {
    let m: f64 = pts.iter().map(|p| p.0).sum();
    let c = if m == 0.0 {
        Vector3::zeros()
    } else {
        Vector3::from_fn(|k, _| pts.iter().map(|p| p.0 * p.1[k]).sum::<f64>() / m)
    };
    let mut j = Matrix3::zeros();
    for (pm, x) in pts {
        let d = x - c;
        let r2 = d.dot(&d);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] += pm * ((if a == b { r2 } else { 0.0 }) - d[a] * d[b]);
            }
        }
    }
    Body {
        name,
        mass: m,
        cm: c,
        inertia: j + own,
        from,
    }
}

/// A station table `(xs, ys)` interpolated linearly onto `n` points an interval, the last
/// station kept.
pub fn refine(xs: &[f64], ys: &[f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut fx, mut fy) = (vec![], vec![]);
    for i in 0..xs.len().saturating_sub(1) {
        for k in 0..n {
            let s = k as f64 / n as f64;
            fx.push(xs[i] + s * (xs[i + 1] - xs[i]));
            fy.push(ys[i] + s * (ys[i + 1] - ys[i]));
        }
    }
    if let (Some(x), Some(y)) = (xs.last(), ys.last()) {
        fx.push(*x);
        fy.push(*y);
    }
    (fx, fy)
}

/// The tower: the mass density `dens` [kg/m] at heights `zs` [m] on the tower axis, a line mass.
pub fn tower(zs: &[f64], dens: &[f64], from: [String; 3]) -> Body {
    let (z, m) = refine(zs, dens, REFINE);
    let pts: Vec<Point> = (0..z.len() - 1)
        .map(|i| {
            let dz = z[i + 1] - z[i];
            (
                m[i] * dz / 2.0 + m[i + 1] * dz / 2.0,
                Vector3::new(0.0, 0.0, (z[i] + z[i + 1]) / 2.0),
            )
        })
        .collect();
    point_masses("tower", &pts, Matrix3::zeros(), from)
}

/// The rotor's geometry in the platform's body frame.
#[derive(Clone, Copy, Debug)]
pub struct Rotor {
    /// The rotor apex [m].
    pub apex: Vector3<f64>,
    /// The shaft's downwind axis c1 and the rotor plane's axes c2 (blade 1 up at azimuth 0) and c3.
    pub c1: Vector3<f64>,
    pub c2: Vector3<f64>,
    pub c3: Vector3<f64>,
}

/// The nacelle frame's axes (xn, yn, zn) turned `yaw` [rad] about the tower axis.
pub fn nacelle_axes(yaw: f64) -> [Vector3<f64>; 3] {
    let (s, c) = yaw.sin_cos();
    [
        Vector3::new(c, s, 0.0),
        Vector3::new(-s, c, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
    ]
}

impl Rotor {
    /// The rotor of a tower top at height `top` [m] (from the reference point): the shaft tilted
    /// `tilt` [rad], the apex `overhang` [m] along it from the point `twr2shft` [m] above the
    /// tower top, the nacelle turned `yaw` [rad].
    pub fn new(top: f64, twr2shft: f64, overhang: f64, tilt: f64, yaw: f64) -> Rotor {
        let [xn, yn, zn] = nacelle_axes(yaw);
        let (st, ct) = tilt.sin_cos();
        let c1 = xn * ct + zn * st;
        Rotor {
            apex: Vector3::new(0.0, 0.0, top) + zn * twr2shft + c1 * overhang,
            c1,
            c2: -xn * st + zn * ct,
            c3: -yn,
        }
    }

    /// The span axis of a blade at azimuth `phi` [rad] from up, coned `cone` [rad].
    pub fn span_axis(&self, phi: f64, cone: f64) -> Vector3<f64> {
        let radial = self.c2 * phi.cos() + self.c3 * phi.sin();
        radial * cone.cos() + self.c1 * cone.sin()
    }
}

/// One blade: its mass density `dens` [kg/m] at span `rs` [m] from the apex along `axis`, and a
/// tip mass [kg] at `tip` [m].
pub struct Blade {
    pub rs: Vec<f64>,
    pub dens: Vec<f64>,
    pub axis: Vector3<f64>,
    pub tip_mass: f64,
    pub tip: f64,
}

/// The point masses of a blade of the rotor at `apex`.
pub fn blade_points(b: &Blade, apex: Vector3<f64>) -> Vec<Point> {
    let (r, m) = refine(&b.rs, &b.dens, REFINE);
    let mut pts: Vec<Point> = (0..r.len() - 1)
        .map(|i| {
            let dm = (m[i] + m[i + 1]) / 2.0 * (r[i + 1] - r[i]);
            (dm, apex + b.axis * ((r[i] + r[i + 1]) / 2.0))
        })
        .collect();
    if b.tip_mass != 0.0 {
        pts.push((b.tip_mass, apex + b.axis * b.tip));
    }
    pts
}

/// The spin inertia of point masses about the shaft through `apex` along `c1` [kg m^2].
pub fn spin_inertia(pts: &[Point], apex: Vector3<f64>, c1: Vector3<f64>) -> f64 {
    pts.iter()
        .map(|(m, x)| {
            let d = x - apex;
            let along = d.dot(&c1);
            m * (d.dot(&d) - along * along)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_uniform_rod_has_the_closed_form_inertia() {
        // A uniform rod of 2 kg/m from z = 10 to 30 m: mass 40 kg at z = 20 m, m L^2 / 12 about
        // its centre less the midpoint rule's m (L/n)^2 / 12 with n = 20 pieces.
        let b = tower(&[10.0, 30.0], &[2.0, 2.0], Default::default());
        let ixx = 40.0 * 400.0 / 12.0 * (1.0 - 1.0 / 400.0);
        println!(
            "rod: mass {}, z {}, Ixx {} against {ixx}",
            b.mass,
            b.cm.z,
            b.inertia[(0, 0)]
        );
        assert!((b.mass - 40.0).abs() < 1e-12 && (b.cm.z - 20.0).abs() < 1e-12);
        assert!((b.inertia[(0, 0)] / ixx - 1.0).abs() < 1e-12 && b.inertia[(2, 2)] == 0.0);
    }

    #[test]
    fn the_apex_is_at_the_published_hub_height() {
        // IEA 15 MW (ED: TowerHt 144.386, Twr2Shft 4.3495, OverHang -12.098, ShftTilt -6 deg):
        // hub height 150 m (TP-5000-76773), ElastoDyn's HubHt = TowerHt + Twr2Shft + OverHang
        // sin(ShftTilt) = 150.000085 m; the shaft points downwind and down, the upwind end up.
        let r = Rotor::new(144.386, 4.3495, -12.098, (-6.0f64).to_radians(), 0.0);
        println!("apex {:?}, c1 {:?}", r.apex, r.c1);
        assert!((r.apex.z - 150.000_085).abs() < 1e-6 && (r.apex.x + 12.031_726).abs() < 1e-6);
        assert!(r.c1.x > 0.99 && r.c1.z < 0.0 && r.c2.x > 0.0);
        let up = r.span_axis(0.0, 0.0);
        assert!((up - r.c2).norm() < 1e-15 && r.c1.dot(&r.c2).abs() < 1e-15);
    }
}
