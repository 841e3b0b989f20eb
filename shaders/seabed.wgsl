// Seabed contact with smoothed Coulomb friction (method.md section 1, Eqs. 59-60). CPU twin:
// src/physics/seabed.rs. `gap` is the node's height above the seabed (z - z_bot).

struct SeabedParams {
    stiffness: real,
    damping: real,
    friction: real,
    friction_velocity: real,
}

fn seabed_params(g: Globals) -> SeabedParams {
    return SeabedParams(g.seabed_stiffness, g.seabed_damping, g.seabed_friction, g.seabed_friction_velocity);
}

// e^y - 1 for |y| <= 1 by its Taylor series (to y^18 / 18!, below 1e-17): exact near 0.
fn expm1_small(y: real) -> real {
    var term = y;
    var sum = y;
    for (var k = 2; k <= 18; k++) {
        term = term * y / real(k);
        sum = sum + term;
    }
    return sum;
}

// tanh for f32 and f64 alike (SPIR-V has no 64-bit tanh or exp): expm1 near zero, otherwise
// e^(-2|x|) as (e^(-2|x|/64))^64; saturated beyond |x| = 20.
fn tanh_r(x: real) -> real {
    let ax = abs(x);
    var t = real(1.0);
    if (ax < 0.5) {
        let em = expm1_small(-2.0 * ax);
        t = -em / (2.0 + em);
    } else if (ax < 20.0) {
        var e = 1.0 + expm1_small(-2.0 * ax / 64.0);
        for (var k = 0; k < 6; k++) {
            e = e * e;
        }
        t = (1.0 - e) / (1.0 + e);
    }
    return select(t, -t, x < 0.0);
}

fn seabed_force(gap: real, v: vec3<real>, area: real, sb: SeabedParams) -> vec3<real> {
    if (gap >= 0.0) {
        return vec3<real>(0.0, 0.0, 0.0);
    }
    let normal = area * (-sb.stiffness * gap - sb.damping * v.z);
    let fz = max(normal, 0.0);
    var f = vec3<real>(0.0, 0.0, fz);
    if (sb.friction > 0.0 && fz > 0.0) {
        let vh = sqrt(v.x * v.x + v.y * v.y);
        if (vh > 0.0) {
            let scale = -sb.friction * fz * tanh_r(vh / sb.friction_velocity) / vh;
            f.x = scale * v.x;
            f.y = scale * v.y;
        }
    }
    return f;
}
