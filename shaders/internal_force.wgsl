// VFIFE axial internal force by fictitious reverse motion (docs/theory.md section 1, Eqs. 54-56) and the
// axial strain-rate damping BA. CPU twin: src/physics/internal_force.rs (same names, same inputs).

// The GPU implements the engineering strain (sigma += E dl / l0) only: the logarithmic option needs
// a 64-bit log, which SPIR-V does not have, and the host refuses it for the GPU backend.
struct AxialSection {
    l0: real,
    inv_l0: real,
    e_mod: real,
    area: real,
}

fn axial_section(p: LineReal) -> AxialSection {
    return AxialSection(p.l0, p.inv_l0, p.e_mod, p.area);
}

// Total-form stress E eps [Pa].
fn stress_total(length: real, s: AxialSection) -> real {
    return s.e_mod * (length - s.l0) * s.inv_l0;
}

// One path unit a -> b: `state` holds (sigma, length) at a and is advanced to b. Returns the
// tension at b (zero when slack; the stress is then rebuilt from the current strain).
fn path_unit(state: ptr<function, vec2<real>>, length_b: real, s: AxialSection) -> real {
    let dl = length_b - (*state).y;
    (*state).y = length_b;
    if (length_b > s.l0) {
        (*state).x = (*state).x + s.e_mod * dl * s.inv_l0;
        return (*state).x * s.area;
    }
    (*state).x = stress_total(length_b, s);
    return real(0.0);
}

// Axial damping force along the element [N]: BA (e . (v_b - v_a)) / l0.
fn axial_damping(ba: real, e: vec3<real>, v_a: vec3<real>, v_b: vec3<real>, inv_l0: real) -> real {
    return ba * dot(e, v_b - v_a) * inv_l0;
}

// Element force: unit vector (xyz) and tension plus axial damping (w), from the element vector
// d = x_b - x_a and the end velocities; advances the element state.
fn element_force(p: LineReal, d: vec3<real>, v_a: vec3<real>, v_b: vec3<real>, state: ptr<function, vec2<real>>) -> vec4<real> {
    let l = sqrt(dot(d, d));
    let e = d * (1.0 / l);
    let s = axial_section(p);
    let tension = path_unit(state, l, s);
    return vec4<real>(e, tension + axial_damping(p.ba, e, v_a, v_b, s.inv_l0));
}
