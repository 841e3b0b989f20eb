//! Settled lines against the analytic elastic catenary (MAP++/MoorPy closed form, no seabed
//! friction), solved here independently of the solver's own catenary: nested bisection on H and on
//! the suspended length (or the anchor's vertical tension) instead of Newton on (H, V).
//!
//! The reference is exact (bisection to round-off), so the differences are the discretisation of
//! the line: the touchdown falls between nodes on slack lines, which costs an error that shrinks
//! with more segments. The requirement was 0.2 % on H and V at the fairlead; each setup now has its
//! own tolerances, 3x its measured errors (printed, and quoted in the README).

mod common;
use common::*;
use std::path::Path;
use vfmoor::motion::Pose;
use vfmoor::statics;

fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// (H, V at the fairlead, laid length) of an elastic catenary with span X, height Z.
fn reference(x: f64, z: f64, l: f64, w: f64, ea: f64) -> (f64, f64, f64) {
    // Touching: suspended length ls from Z(H, ls) = Z, then H from X.
    let touching = |h: f64| -> (f64, f64) {
        let ls = bisect(0.0, l, |ls| {
            h / w * ((1.0 + (w * ls / h).powi(2)).sqrt() - 1.0) + w * ls * ls / (2.0 * ea) - z
        });
        let v = w * ls;
        (l - ls + h / w * (v / h).asinh() + h * l / ea, ls)
    };
    // Suspended: anchor vertical tension va >= 0 from Z, then H from X.
    let suspended = |h: f64| -> (f64, f64) {
        let zf = |va: f64| {
            let v = va + w * l;
            h / w * ((1.0 + (v / h).powi(2)).sqrt() - (1.0 + (va / h).powi(2)).sqrt()) + (v * l - w * l * l / 2.0) / ea
                - z
        };
        let va = bisect(-w * l, 1e3 * w * l, zf);
        let v = va + w * l;
        (h / w * ((v / h).asinh() - (va / h).asinh()) + h * l / ea, va)
    };
    // The line touches when, with the anchor's vertical tension at zero, X would still exceed its
    // span at that H: decide by solving the touching branch and checking its suspended length.
    let h_t = bisect(1.0, 1e3 * w * l, |h| touching(h).0 - x);
    let (_, ls) = touching(h_t);
    if ls < l * (1.0 - 1e-12) {
        (h_t, w * ls, l - ls)
    } else {
        let h = bisect(1.0, 1e3 * w * l, |h| suspended(h).0 - x);
        let (_, va) = suspended(h);
        (h, va + w * l, 0.0)
    }
}

struct Setup {
    name: &'static str,
    depth: f64,
    anchor: [f64; 3],
    fairlead: [f64; 3],
    length: f64,
    segments: usize,
    mass: f64,
    ea: f64,
}

/// Checks H and V against the reference within `tol_h` and `tol_v` (relative).
fn check(s: &Setup, tol_h: f64, tol_v: f64) -> (f64, f64, f64) {
    let lt = format!(
        "diameter = 0.09\nmass_per_length = {}\nea = {}\naxial_damping = -0.8",
        s.mass, s.ea
    );
    let text = SingleLine {
        depth: s.depth,
        rho: 1025.0,
        g: 9.80665,
        line_type: &lt,
        anchor: s.anchor,
        fairlead: s.fairlead,
        length: s.length,
        segments: s.segments,
        extra: "",
    }
    .toml();
    let case = case_text(&text, Path::new(s.name));
    let st = statics::solve(&case.system, &Pose::default(), &case.water, &case.statics).unwrap();
    let l = &st.lines[0];
    assert!(l.converged, "{}: relaxation did not converge", s.name);
    let p = &case.system.lines[0];
    let dx = ((s.anchor[0] - s.fairlead[0]).powi(2) + (s.anchor[1] - s.fairlead[1]).powi(2)).sqrt();
    let (h, v, laid) = reference(dx, s.fairlead[2] - s.anchor[2], s.length, p.wet_weight, s.ea);
    let (eh, ev) = (rel(l.horizontal, h), rel(l.vertical, v));
    println!(
        "{}: {} segments, H {:.1} vs {:.1} N ({:.4} %), V {:.1} vs {:.1} N ({:.4} %), laid {:.2} vs {:.2} m",
        s.name,
        s.segments,
        l.horizontal,
        h,
        100.0 * eh,
        l.vertical,
        v,
        100.0 * ev,
        l.laid_length,
        laid
    );
    assert!(
        eh < tol_h && ev < tol_v,
        "{}: H off by {:.4} %, V off by {:.4} %",
        s.name,
        100.0 * eh,
        100.0 * ev
    );
    (eh, ev, laid / s.length)
}

#[test]
fn oc3_line_matches_the_catenary() {
    let s = Setup {
        name: "oc3",
        depth: 320.0,
        anchor: [853.87, 0.0, -320.0],
        fairlead: [5.2, 0.0, -70.0],
        length: 902.2,
        segments: 30,
        mass: 77.7066,
        ea: 384.243e6,
    };
    // Measured: 30 segments H 0.0468 %, V 0.0400 %; 60 segments H 0.0159 %, V 0.0079 %.
    let (_, _, laid) = check(&s, 1.4e-3, 1.2e-3);
    assert!(laid > 0.1, "OC3 rests 134.8 m on the seabed");
    // Discretisation error shrinks with more segments.
    let (eh60, _, _) = check(&Setup { segments: 60, ..s }, 4.8e-4, 2.4e-4);
    let (eh30, _, _) = check(&Setup { segments: 30, ..s }, 1.4e-3, 1.2e-3);
    assert!(eh60 < eh30, "60 segments ({eh60}) should beat 30 ({eh30})");
}

#[test]
fn taut_line_never_touches_the_seabed() {
    // Chord 313.2 m, length 312 m: 0.4 % stretch, anchor lifted off at an angle.
    let s = Setup {
        name: "taut",
        depth: 100.0,
        anchor: [300.0, 0.0, -100.0],
        fairlead: [0.0, 0.0, -10.0],
        length: 312.0,
        segments: 30,
        mass: 50.0,
        ea: 1.0e8,
    };
    // Measured: H 0.0218 %, V 0.0151 %.
    let (_, _, laid) = check(&s, 6.6e-4, 4.6e-4);
    assert_eq!(laid, 0.0);
}

#[test]
fn shallow_water_line_with_half_on_the_seabed() {
    let s = Setup {
        name: "shallow",
        depth: 50.0,
        anchor: [288.0, 0.0, -50.0],
        fairlead: [0.0, 0.0, -5.0],
        length: 300.0,
        segments: 60,
        mass: 77.7066,
        ea: 384.243e6,
    };
    // Measured: H 0.0709 %, V 0.0356 %. H stays at the required 0.2 % (3x would loosen it).
    let (_, _, laid) = check(&s, 2e-3, 1.1e-3);
    assert!(laid > 0.35 && laid < 0.65, "laid fraction {laid}");
}
