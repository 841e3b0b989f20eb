// Morison drag, added mass and fluid inertia on a line node (docs/theory.md section 1, Eqs. 61-67).
// CPU twin: src/physics/morison.rs. Each element gives half its force to each node, with the
// relative velocity taken at the node and split along that element's axis.

struct MorisonShare {
    drag_normal: real,
    drag_tangential: real,
    added_normal: real,
    added_tangential: real,
    displaced: real,
}

fn morison_share(p: LineReal) -> MorisonShare {
    return MorisonShare(p.drag_normal, p.drag_tangential, p.added_normal, p.added_tangential, p.displaced);
}

fn drag_share(v_rel: vec3<real>, e: vec3<real>, c: MorisonShare) -> vec3<real> {
    let vt_mag = dot(v_rel, e);
    let v_t = e * vt_mag;
    let v_n = v_rel - v_t;
    return v_n * (c.drag_normal * sqrt(dot(v_n, v_n))) + v_t * (c.drag_tangential * abs(vt_mag));
}

fn add_added_mass_share(m: Sym3, e: vec3<real>, c: MorisonShare) -> Sym3 {
    let out = Sym3(m.d + vec3<real>(c.added_normal, c.added_normal, c.added_normal), m.o);
    return sym3_add_outer(out, c.added_tangential - c.added_normal, e);
}

fn fluid_inertia_share(a_water: vec3<real>, e: vec3<real>, c: MorisonShare) -> vec3<real> {
    let along = e * dot(a_water, e);
    let normal = a_water - along;
    return normal * (c.displaced + c.added_normal) + along * (c.displaced + c.added_tangential);
}

// The coefficients of the `wet` fraction of the share (surface.wgsl). CPU twin:
// MorisonShare::scaled.
fn morison_scaled(c: MorisonShare, wet: real) -> MorisonShare {
    return MorisonShare(c.drag_normal * wet, c.drag_tangential * wet, c.added_normal * wet, c.added_tangential * wet, c.displaced * wet);
}

// A node's load being summed: force [N] and 3x3 added mass [kg].
struct NodeLoad {
    force: vec3<real>,
    added: Sym3,
}

// One element's share of the non-axial loads on one of its nodes (CPU twin:
// hydro_weight_share in src/line/kernel.rs): drag, fluid inertia, half its weight (the part
// above the surface in air) and half its added mass, the water's on the `wet` fraction.
fn element_share(p: LineReal, e: vec3<real>, wet: real, v_rel: vec3<real>, a_water: vec3<real>, acc: NodeLoad) -> NodeLoad {
    var c = morison_share(p);
    if (wet < 1.0) {
        c = morison_scaled(c, wet);
    }
    var f = acc.force + drag_share(v_rel, e, c);
    f = f + fluid_inertia_share(a_water, e, c);
    f.z = f.z - 0.5 * (p.wet_weight + (1.0 - wet) * p.buoyancy) * p.l0;
    return NodeLoad(f, add_added_mass_share(acc.added, e, c));
}
