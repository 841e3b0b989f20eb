// Seabed contact with stick-slip Coulomb friction (docs/theory.md section 1, Eqs. 59-60). CPU twin:
// src/physics/seabed.rs, which states the model. `gap` is the node's height above the seabed
// (z - z_bot); `ext` its horizontal offset from its friction anchor.

struct SeabedParams {
    stiffness: real,
    damping: real,
    friction: real,
    shear_stiffness: real,
}

fn seabed_params(g: Globals) -> SeabedParams {
    return SeabedParams(g.seabed_stiffness, g.seabed_damping, g.seabed_friction, g.seabed_shear_stiffness);
}

// The force on the node and its offset from its anchor after this step.
struct SeabedContact {
    force: vec3<real>,
    ext: vec2<real>,
}

fn seabed_force(gap: real, v: vec3<real>, ext: vec2<real>, area: real, shear_damping: real, sb: SeabedParams) -> SeabedContact {
    let none = vec2<real>(0.0, 0.0);
    if (gap >= 0.0) {
        return SeabedContact(vec3<real>(0.0, 0.0, 0.0), none);
    }
    let normal = area * (-sb.stiffness * gap - sb.damping * v.z);
    let fz = max(normal, 0.0);
    if (fz <= 0.0 || sb.friction <= 0.0) {
        return SeabedContact(vec3<real>(0.0, 0.0, fz), none);
    }
    let ks = area * sb.shear_stiffness;
    let cs = area * shear_damping;
    let f = -ks * ext - cs * v.xy;
    let trial = sqrt(f.x * f.x + f.y * f.y);
    // The contact's elastic force bounds friction (its damping part would shake the limit).
    let limit = sb.friction * (-area * sb.stiffness * gap);
    if (trial <= limit) {
        return SeabedContact(vec3<real>(f, fz), ext);
    }
    // Sliding: mu N along the trial force; the anchor follows so that the spring carries it.
    let fs = f * (limit / trial);
    return SeabedContact(vec3<real>(fs, fz), -fs / ks);
}
