// A free point's own loads and its lines' end shares (CPU twins: src/physics/point.rs and
// end_share in src/line/kernel.rs).

struct PointConst {
    // dry mass [kg], weight in air [N], buoyancy submerged [N], drag 1/2 rho CdA [kg/m]
    mass: real,
    weight: real,
    buoyancy: real,
    drag: real,
    // added mass Ca rho V [kg], displaced mass rho V [kg], seabed contact area [m^2], vertical
    // extent [m]
    added: real,
    displaced: real,
    seabed_area: real,
    height: real,
}

fn point_wet_fraction(z: real, height: real) -> real {
    if (height > 0.0) {
        return clamp(0.5 - z / height, 0.0, 1.0);
    }
    return select(real(0.0), real(1.0), z <= 0.0);
}

struct PointLoad {
    force: vec3<real>,
    added: real,
}

// The point's own load at height z above the free surface moving at v in water u, a_w, and its
// isotropic added mass.
fn point_load(c: PointConst, z: real, v: vec3<real>, u: vec3<real>, a_w: vec3<real>) -> PointLoad {
    let f = point_wet_fraction(z, c.height);
    let v_rel = u - v;
    var force = v_rel * (f * c.drag * sqrt(dot(v_rel, v_rel))) + a_w * (f * (c.displaced + c.added));
    force.z = force.z + f * c.buoyancy - c.weight;
    return PointLoad(force, f * c.added);
}

// A line end node's share of the loads on the point it is attached to: the end element's force
// `el` (e, tension + damping) on it and that element's share of weight, buoyancy, drag, fluid
// inertia and added mass, at height z above the free surface. `is_b`: end B (the element runs
// toward the node).
fn end_share(p: LineReal, el: vec4<real>, is_b: bool, z: real, v: vec3<real>, u: vec3<real>, a_w: vec3<real>, acc: NodeLoad) -> NodeLoad {
    var pull = el.xyz * el.w;
    var dz = 0.5 * p.l0 * el.z;
    if (is_b) {
        pull = -pull;
        dz = -dz;
    }
    var wet = real(1.0);
    if (z + 0.5 * p.l0 >= 0.0) {
        wet = wet_fraction(z, dz);
    }
    return element_share(p, el.xyz, wet, u - v, a_w, NodeLoad(acc.force + pull, acc.added));
}
