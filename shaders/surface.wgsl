// The free surface (still water level z = 0): the part of a node's share of an element, the
// half element from the node at height z to z + dz, that is under water. CPU twin:
// src/physics/surface.rs.

fn wet_fraction(z: real, dz: real) -> real {
    var lo = z;
    var hi = z + dz;
    if (dz < 0.0) {
        lo = z + dz;
        hi = z;
    }
    if (hi <= 0.0) {
        return 1.0;
    }
    if (lo >= 0.0) {
        return 0.0;
    }
    return -lo / (hi - lo);
}

// The wet fractions of a node's shares of its lower and upper elements (unit vectors lo, hi)
// at height z; 1 for both when the node is deeper than half an element. CPU twin: wet_shares in
// src/line/kernel.rs.
fn wet_shares(l0: real, z: real, lo: vec3<real>, hi: vec3<real>) -> vec2<real> {
    if (z + 0.5 * l0 < 0.0) {
        return vec2<real>(1.0, 1.0);
    }
    return vec2<real>(wet_fraction(z, -0.5 * l0 * lo.z), wet_fraction(z, 0.5 * l0 * hi.z));
}
