//! Analytic elastic catenary with seabed contact and no seabed friction (the closed form of MAP++
//! and MoorPy; docs/theory.md section 1): the initial shape for dynamic relaxation.
//!
//! Unknowns are the horizontal tension H and the vertical fairlead tension V, solved by damped
//! Newton iteration from the two geometric equations (horizontal span X, vertical span Z):
//!
//! suspended (V > w L):
//!   X = H/w [asinh(V/H) - asinh(Va/H)] + H L / EA,               Va = V - w L
//!   Z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + (Va/H)^2)] + (V L - w L^2 / 2) / EA
//! touching (V <= w L, anchor on the seabed), laid length LB = L - V / w:
//!   X = LB + H/w asinh(V/H) + H L / EA
//!   Z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)

use std::fmt;

/// A solved catenary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Catenary {
    /// Horizontal tension H [N] (constant along the line without seabed friction).
    pub h: f64,
    /// Vertical tension at the fairlead V [N].
    pub v: f64,
    /// Unstretched length on the seabed LB [m] (0 when suspended).
    pub laid_length: f64,
    /// Unstretched length L [m].
    pub length: f64,
    /// Wet weight per length w [N/m].
    pub w: f64,
    /// Axial stiffness EA [N].
    pub ea: f64,
}

/// Why the catenary could not be solved.
#[derive(Clone, Debug, PartialEq)]
pub struct CatenaryError(pub String);

impl fmt::Display for CatenaryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

fn spans(h: f64, v: f64, l: f64, w: f64, ea: f64, contact: bool) -> (f64, f64) {
    let va = v - w * l;
    if contact && va < 0.0 {
        let lb = l - v / w;
        let x = lb + h / w * (v / h).asinh() + h * l / ea;
        let z = h / w * ((1.0 + (v / h).powi(2)).sqrt() - 1.0) + v * v / (2.0 * ea * w);
        (x, z)
    } else {
        let x = h / w * ((v / h).asinh() - (va / h).asinh()) + h * l / ea;
        let z =
            h / w * ((1.0 + (v / h).powi(2)).sqrt() - (1.0 + (va / h).powi(2)).sqrt()) + (v * l - w * l * l / 2.0) / ea;
        (x, z)
    }
}

impl Catenary {
    /// Solves for a line of unstretched length `l` [m], wet weight `w` [N/m] (> 0) and stiffness
    /// `ea` [N] whose fairlead sits `x_span` [m] horizontally from and `z_span` [m] above its
    /// anchor. `contact` allows line to rest on the seabed (the anchor lies on it).
    pub fn solve(x_span: f64, z_span: f64, l: f64, w: f64, ea: f64, contact: bool) -> Result<Catenary, CatenaryError> {
        if w <= 0.0 || w.is_nan() {
            return Err(CatenaryError(format!(
                "wet weight {w} N/m is not positive: no catenary"
            )));
        }
        let x_span = x_span.max(1e-6 * l);
        let chord = (x_span * x_span + z_span * z_span).sqrt();
        let lambda = if l <= chord {
            0.2
        } else {
            (3.0 * ((l * l - z_span * z_span) / (x_span * x_span) - 1.0)).sqrt()
        };
        let lambda = lambda.max(1e-3);
        let mut h = (w * x_span / (2.0 * lambda)).abs().max(1e-3 * w * l);
        let mut v = (w / 2.0 * (z_span / lambda.tanh() + l)).max(1e-3 * w * l);
        let scale = chord.max(1.0);
        let resid = |h: f64, v: f64| {
            let (x, z) = spans(h, v, l, w, ea, contact);
            (x - x_span, z - z_span)
        };
        let mut r = resid(h, v);
        for _ in 0..200 {
            let rn = (r.0 * r.0 + r.1 * r.1).sqrt();
            if rn < 1e-10 * scale {
                let va = v - w * l;
                let laid = if contact && va < 0.0 { l - v / w } else { 0.0 };
                return Ok(Catenary {
                    h,
                    v,
                    laid_length: laid,
                    length: l,
                    w,
                    ea,
                });
            }
            // Central-difference Jacobian (the equations are smooth in each branch).
            let (dh, dv) = (1e-6 * h.abs().max(1e-3), 1e-6 * v.abs().max(w * l * 1e-6));
            let (rhp, rhm) = (resid(h + dh, v), resid(h - dh, v));
            let (rvp, rvm) = (resid(h, v + dv), resid(h, v - dv));
            let j11 = (rhp.0 - rhm.0) / (2.0 * dh);
            let j21 = (rhp.1 - rhm.1) / (2.0 * dh);
            let j12 = (rvp.0 - rvm.0) / (2.0 * dv);
            let j22 = (rvp.1 - rvm.1) / (2.0 * dv);
            let det = j11 * j22 - j12 * j21;
            if !det.is_finite() || det == 0.0 {
                break;
            }
            let step_h = -(j22 * r.0 - j12 * r.1) / det;
            let step_v = -(-j21 * r.0 + j11 * r.1) / det;
            // Backtrack: keep H > 0 and reduce the residual.
            let mut a = 1.0;
            loop {
                let (hn, vn) = (h + a * step_h, v + a * step_v);
                if hn > 0.0 {
                    let rn_new = resid(hn, vn);
                    let n_new = (rn_new.0 * rn_new.0 + rn_new.1 * rn_new.1).sqrt();
                    if n_new.is_finite() && (n_new < rn || a < 1e-4) {
                        h = hn;
                        v = vn;
                        r = rn_new;
                        break;
                    }
                }
                a *= 0.5;
                if a < 1e-6 {
                    return Err(CatenaryError(format!(
                        "catenary iteration stalled (span {x_span:.3} m x {z_span:.3} m, length {l:.3} m)"
                    )));
                }
            }
        }
        Err(CatenaryError(format!(
            "catenary did not converge (span {x_span:.3} m horizontally, {z_span:.3} m vertically, length {l:.3} m)"
        )))
    }

    /// Fairlead tension sqrt(H^2 + V^2) [N].
    pub fn fairlead_tension(&self) -> f64 {
        self.h.hypot(self.v)
    }

    /// Vertical tension at unstretched arc length `s` from the anchor [N] (negative: pointing down).
    fn v_at(&self, s: f64) -> f64 {
        if self.laid_length > 0.0 {
            (self.w * (s - self.laid_length)).max(0.0)
        } else {
            self.v - self.w * (self.length - s)
        }
    }

    /// Tension at unstretched arc length `s` from the anchor [N].
    pub fn tension_at(&self, s: f64) -> f64 {
        self.h.hypot(self.v_at(s))
    }

    /// Position (horizontal distance from the anchor, height above it) [m] of the point at
    /// unstretched arc length `s` from the anchor.
    pub fn point(&self, s: f64) -> (f64, f64) {
        let (h, w, ea) = (self.h, self.w, self.ea);
        let lb = self.laid_length;
        if lb > 0.0 {
            if s <= lb {
                return (s * (1.0 + h / ea), 0.0);
            }
            let su = s - lb;
            let vs = w * su;
            let x = lb * (1.0 + h / ea) + h / w * (vs / h).asinh() + h * su / ea;
            let z = h / w * ((1.0 + (vs / h).powi(2)).sqrt() - 1.0) + w * su * su / (2.0 * ea);
            (x, z)
        } else {
            let va = self.v - w * self.length;
            let vs = va + w * s;
            let x = h / w * ((vs / h).asinh() - (va / h).asinh()) + h * s / ea;
            let z = h / w * ((1.0 + (vs / h).powi(2)).sqrt() - (1.0 + (va / h).powi(2)).sqrt())
                + (va * s + w * s * s / 2.0) / ea;
            (x, z)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: f64 = 698.094;
    const EA: f64 = 384.243e6;

    #[test]
    fn oc3_line_matches_moorpy() {
        // moorpy_static.json, line 1: H = 736938.8513934169 N, V = 535727.8495310353 N, seabed
        // 134.7855293206834 m (MoorPy's catenary, itself checked against an independent one to
        // 2e-16). Measured 2.9e-9 N, 8.1e-10 N and 1.4e-12 m (Newton's stopping point);
        // tolerances 1e-8 N and 5e-12 m (3x). The old 0.1 N came from the rounded reference.
        let c = Catenary::solve(853.87 - 5.2, 250.0, 902.2, 698.094536915375, EA, true).unwrap();
        println!(
            "H {:.7} (MoorPy 736938.8513934169), V {:.7} (535727.8495310353), laid {:.10} (134.7855293206834): {:.1e}, {:.1e} N, {:.1e} m",
            c.h,
            c.v,
            c.laid_length,
            (c.h - 736_938.851_393_416_9).abs(),
            (c.v - 535_727.849_531_035_3).abs(),
            (c.laid_length - 134.785_529_320_683_4).abs()
        );
        assert!((c.h - 736_938.851_393_416_9).abs() < 1e-8, "H = {}", c.h);
        assert!((c.v - 535_727.849_531_035_3).abs() < 1e-8, "V = {}", c.v);
        assert!((c.laid_length - 134.785_529_320_683_4).abs() < 5e-12);
    }

    #[test]
    fn end_point_reproduces_spans() {
        for &(x, z, l, contact) in &[
            (848.67, 250.0, 902.2, true),
            (400.0, 300.0, 490.0, true),
            (600.0, 200.0, 630.0, false),
        ] {
            let c = Catenary::solve(x, z, l, W, EA, contact).unwrap();
            let (xe, ze) = c.point(l);
            println!(
                "span {x} x {z}: end point off by {:.1e}, {:.1e} m",
                (xe - x).abs(),
                (ze - z).abs()
            );
            // Measured at most 3.4e-12 m; tolerance 1e-11 m (3x).
            assert!((xe - x).abs() < 1e-11 && (ze - z).abs() < 1e-11, "{xe} {ze} vs {x} {z}");
            assert_eq!(c.point(0.0), (0.0, 0.0));
        }
    }

    #[test]
    fn taut_line_lifts_off_the_anchor() {
        // Chord 500 m, length 490 m: the line must stretch and cannot touch the seabed.
        let c = Catenary::solve(400.0, 300.0, 490.0, W, EA, true).unwrap();
        assert_eq!(c.laid_length, 0.0);
        assert!(c.v > W * 490.0);
    }

    #[test]
    fn rejects_weightless_line() {
        assert!(Catenary::solve(100.0, 50.0, 120.0, 0.0, EA, true).is_err());
    }
}
