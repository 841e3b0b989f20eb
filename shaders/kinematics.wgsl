// Water kinematics at a node (method.md sections 1 and 5). CPU twin: src/kinematics.rs.
// Uniform current now; waves plug in here with the same signature.

struct WaterKin {
    velocity: vec3<real>,
    acceleration: vec3<real>,
}

fn water_at(g: Globals, pos: vec3<real>) -> WaterKin {
    return WaterKin(g.current.xyz, vec3<real>(0.0, 0.0, 0.0));
}
