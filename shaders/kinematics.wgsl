// Water kinematics at the line nodes (docs/theory.md sections 1 and 5). CPU twin: src/kinematics.rs
// and src/waves/mod.rs. Airy components are summed once per coupling step for every node, with the
// node positions held (kinematics_pass), and the stepping kernels read the result per node.
// SPIR-V has no 64-bit sin, cos or exp, so they are written out here for both precisions.

struct WaterKin {
    velocity: vec3<real>,
    acceleration: vec3<real>,
}

// Still water plus the uniform current: what the kernels use when no waves are bound.
fn water_at(g: Globals, pos: vec3<real>) -> WaterKin {
    return WaterKin(g.current.xyz, vec3<real>(0.0, 0.0, 0.0));
}

// pi / 2 in three parts (fdlibm's pio2_1, pio2_2, pio2_3): n * HALF_PI_1 is exact.
const HALF_PI_1: real = 1.57079632673412561417;
const HALF_PI_2: real = 6.07710050630396597660e-11;
const HALF_PI_3: real = 2.02226624871116645580e-21;

// (sin x, cos x) by Cody-Waite reduction to |r| <= pi/4 and Taylor series to r^17 / r^18.
fn sin_cos_r(x: real) -> vec2<real> {
    let n = round(x / 1.5707963267948966);
    let r = ((x - n * HALF_PI_1) - n * HALF_PI_2) - n * HALF_PI_3;
    let r2 = r * r;
    var s = r;
    var c = real(1.0);
    var ts = r;
    var tc = real(1.0);
    for (var k = 1; k <= 9; k++) {
        ts = -ts * r2 / real((2 * k) * (2 * k + 1));
        tc = -tc * r2 / real((2 * k - 1) * (2 * k));
        s = s + ts;
        c = c + tc;
    }
    let q = i32(n - 4.0 * floor(n / 4.0));
    if (q == 0) {
        return vec2<real>(s, c);
    } else if (q == 1) {
        return vec2<real>(c, -s);
    } else if (q == 2) {
        return vec2<real>(-s, -c);
    }
    return vec2<real>(-c, s);
}

// e^x by e^x = 2^n e^r, |r| <= ln 2 / 2, Taylor to r^16, 2^n by squaring; 0 below -700.
fn exp_r(x: real) -> real {
    if (x < -700.0) {
        return real(0.0);
    }
    let n = round(x / 0.6931471805599453);
    // ln 2 in two parts (fdlibm's ln2_hi, ln2_lo).
    let r = (x - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
    var t = real(1.0);
    var e = real(1.0);
    for (var k = 1; k <= 16; k++) {
        t = t * r / real(k);
        e = e + t;
    }
    var m = i32(abs(n));
    var b = real(2.0);
    var p = real(1.0);
    for (var i = 0; i < 11; i++) {
        if ((m & 1) == 1) {
            p = p * b;
        }
        b = b * b;
        m = m >> 1u;
    }
    return select(e * p, e / p, n < 0.0);
}

// cosh(k (z + h)) / sinh(k h) and sinh(k (z + h)) / sinh(k h) as in Waves::orbital
// (src/waves/mod.rs): (E +- e^{-2kh} / E) / (1 - e^{-2kh}) with E = e^{k z}, exact and free of
// overflow; e^{-2kh} and 1 / (1 - e^{-2kh}) are the component's constants from the host. (The
// CPU also stops summing once the remaining components are below 1e-14; the GPU sums them all.)
fn depth_factors(k: real, z: real, e2kh: real, c_inv: real) -> vec2<real> {
    let e = exp_r(k * z);
    if (e <= 0.0) {
        return vec2<real>(0.0, 0.0);
    }
    let tail = e2kh / e;
    return vec2<real>((e + tail) * c_inv, (e - tail) * c_inv);
}

// One sea, at wave_components[base]: a header (direction cos, sin, water depth, ramp time [s])
// and `count` components of two records each: amplitude x omega [m/s], omega [rad/s], k [rad/m],
// phase [rad] at the sea's epoch (phi - omega t_e, reduced modulo 2 pi on the host); e^{-2kh},
// 1 / (1 - e^{-2kh}) (src/gpu/seas.rs). `tw` = (t - t_e, t): the phase at t is
// phase - omega (t - t_e), with t - t_e kept short so that f32 never sees a large time.
fn airy_at(pos: vec3<real>, count: u32, base: u32, tw: vec2<real>) -> WaterKin {
    // Components are bound by the module that includes this file (step.wgsl, terms.wgsl).
    var u = vec3<real>(0.0, 0.0, 0.0);
    var a = vec3<real>(0.0, 0.0, 0.0);
    if (pos.z > 0.0 || count == 0u) {
        return WaterKin(u, a);
    }
    let field = wave_components[base];
    let s = pos.x * field.x + pos.y * field.y;
    var uh = real(0.0);
    var w = real(0.0);
    var ah = real(0.0);
    var aw = real(0.0);
    for (var j = 0u; j < count; j++) {
        var c = wave_components[base + 1u + 2u * j];
        let d = wave_components[base + 2u + 2u * j];
        c.w = c.w - c.y * tw.x;
        let f = depth_factors(c.z, pos.z, d.x, d.y);
        let sc = sin_cos_r(c.z * s + c.w);
        let aw1 = c.x;
        uh = uh + aw1 * f.x * sc.y;
        w = w + aw1 * f.y * sc.x;
        ah = ah + aw1 * c.y * f.x * sc.x;
        aw = aw - aw1 * c.y * f.y * sc.y;
    }
    let r = ramp_at(field.w, tw.y);
    return WaterKin(vec3<real>(uh * field.x, uh * field.y, w) * r, vec3<real>(ah * field.x, ah * field.y, aw) * r);
}

// The wave ramp at t for a ramp time `ramp` (CPU twin: Waves::ramp_factor): 0.5 (1 - cos(pi t /
// T)) for t < T.
fn ramp_at(ramp: real, t: real) -> real {
    if (ramp > 0.0 && t < ramp) {
        return 0.5 * (1.0 - sin_cos_r(3.14159265358979323846 * t / ramp).y);
    }
    return real(1.0);
}

// The free surface's height over the still water level at the horizontal position of pos of the
// sea at wave_components[base], at t = t_e + tw.x = tw.y (CPU twin: Waves::elevation).
fn surface_at(pos: vec3<real>, count: u32, base: u32, tw: vec2<real>) -> real {
    if (count == 0u) {
        return real(0.0);
    }
    let field = wave_components[base];
    let s = pos.x * field.x + pos.y * field.y;
    var eta = real(0.0);
    for (var j = 0u; j < count; j++) {
        let c = wave_components[base + 1u + 2u * j];
        let d = wave_components[base + 2u + 2u * j];
        eta = eta + d.z * sin_cos_r(c.z * s + (c.w - c.y * tw.x)).y;
    }
    return eta * ramp_at(field.w, tw.y);
}
