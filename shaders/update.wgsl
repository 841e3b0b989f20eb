// Explicit central-difference update of a node (docs/theory.md section 1, Eqs. 69-71), in the increment
// form of the CPU twin src/physics/update.rs: returns x^{n+1} - x^n from d_prev = x^n - x^{n-1}:
//   d = d_prev + M1^-1 (2 h^2 F - 2 xi h M d_prev),   M1 = (2 + xi h) M I + 2 Ma.

fn central_difference_increment(d_prev: vec3<real>, force: vec3<real>, mass: real, added: Sym3, xi: real, h: real) -> vec3<real> {
    let m_diag1 = (2.0 + xi * h) * mass;
    let m1 = Sym3(vec3<real>(m_diag1, m_diag1, m_diag1) + 2.0 * added.d, 2.0 * added.o);
    let rhs = force * (2.0 * h * h) - d_prev * (2.0 * xi * h * mass);
    return d_prev + sym3_solve(m1, rhs);
}
