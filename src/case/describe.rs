//! The description `vfmoor check` prints: what a case resolves to.

use super::model::{Case, Coupled};
use crate::line::network::{Attach, End, PointKind};
use crate::line::stability::{clearance, line_step, point_step, AUTO_FRACTION};
use crate::line::MooringSystem;
use crate::motion::Motion;
use crate::vec3::V3;

/// How a line end reads: the point's name, or the shorthand's position.
fn end_name(sys: &MooringSystem, a: &Attach) -> String {
    match a.point {
        Some(k) => format!("point \"{}\" ({})", sys.points[k].name, a.kind),
        None => {
            let x = a.position;
            let frame = if a.kind == PointKind::Fairlead {
                "fairlead, body frame"
            } else {
                "anchor"
            };
            format!("[{}, {}, {}] ({frame})", x.x, x.y, x.z)
        }
    }
}

/// The network's points: kind, position, mass, which line ends meet there, a free point's step.
fn points(sys: &MooringSystem, s: &mut String) {
    use std::fmt::Write;
    if sys.points.is_empty() {
        return;
    }
    let _ = writeln!(s, "  {} point(s), {} free", sys.points.len(), sys.free.len());
    let labels = sys.line_labels();
    for pt in &sys.points {
        let x = pt.position;
        let ends: Vec<String> = pt
            .attached
            .iter()
            .map(|&(l, e)| format!("line {} end {}", labels[l], if e == End::A { "A" } else { "B" }))
            .collect();
        let at = match pt.kind {
            PointKind::Fixed => "at",
            PointKind::Fairlead => "at (body frame)",
            PointKind::Free => "from",
        };
        let _ = writeln!(
            s,
            "  point \"{}\" ({}) {at} [{}, {}, {}] m: {}",
            pt.name,
            pt.kind,
            x.x,
            x.y,
            x.z,
            ends.join(", ")
        );
        if pt.kind == PointKind::Free {
            let c = &pt.own;
            let line_mass: f64 = pt.attached.iter().map(|&(l, _)| 0.5 * sys.lines[l].node_mass).sum();
            let _ = writeln!(
                s,
                "    mass {} kg (+ {:.2} kg of its lines' end nodes), buoyancy {:.1} N, weight in air {:.1} N, CdA drag {:.1} kg/m, added mass {:.1} kg; stable step {:.3} ms",
                c.mass,
                line_mass,
                c.buoyancy,
                c.weight,
                c.drag,
                c.added,
                1e3 * point_step(sys, pt)
            );
        }
    }
}

/// The text `vfmoor check` prints.
pub fn describe(c: &Case) -> String {
    let mut s = String::new();
    environment(c, &mut s);
    let rest = crate::statics::rest_ends(&c.system, &c.initial_pose());
    for i in 0..c.system.lines.len() {
        line(&c.system, i, &rest, &mut s);
    }
    points(&c.system, &mut s);
    steps(c, &mut s);
    if let Some(cp) = &c.coupled {
        describe_coupled(&mut s, c, cp);
    }
    s
}

/// The case's file, water and line count.
fn environment(c: &Case, s: &mut String) {
    use std::fmt::Write;
    let sys = &c.system;
    let _ = writeln!(s, "{}: valid", c.path.display());
    let _ = writeln!(
        s,
        "  depth {} m, rho_water {} kg/m3, g {} m/s2, current {:?} m/s",
        sys.env.depth,
        sys.env.rho_water,
        sys.env.gravity,
        sys.env.current.to_array()
    );
    let _ = writeln!(
        s,
        "  {} line(s){}, {} nodes in all",
        sys.legs.len(),
        if sys.legs.len() < sys.lines.len() {
            format!(" in {} sections", sys.lines.len())
        } else {
            String::new()
        },
        sys.nodes_per_realization()
    );
}

/// Line `i`: its segments and ends, masses, damping and stable step bounds, with its ends at
/// rest where `rest` gives them.
fn line(sys: &MooringSystem, i: usize, rest: &[Option<[V3; 2]>], s: &mut String) {
    use std::fmt::Write;
    let p = &sys.lines[i];
    let label = &sys.line_labels()[i];
    let b = line_step(sys, i, Some(rest));
    let (lim, term) = b.limit();
    let _ = writeln!(
        s,
        "  line {} (type \"{}\"): {} segments of {:.4} m, {} nodes, from {} to {}",
        label,
        p.type_name,
        p.segments,
        p.l0,
        p.nodes(),
        end_name(sys, &p.ends[0]),
        end_name(sys, &p.ends[1])
    );
    let _ = writeln!(
        s,
        "    node mass {:.2} kg (ends half), line mass {:.1} kg, wet weight {:.3} N/m ({:.1} kN in all)",
        p.node_mass,
        p.mass_per_length * p.length,
        p.wet_weight,
        p.wet_weight * p.length / 1e3
    );
    let _ = writeln!(
        s,
        "    axial damping BA {:.4e} N s, internal damping xi {} 1/s, strain {}",
        p.ba,
        p.xi,
        format!("{:?}", p.strain).to_lowercase()
    );
    let friction = if b.seabed_friction.is_finite() {
        format!(", seabed friction {:.3} ms", 1e3 * b.seabed_friction)
    } else {
        String::new()
    };
    let contact = match rest[i].and_then(|e| clearance(p, e, sys.seabed.z)) {
        Some(h) => format!("no seabed contact (the line stays {h:.1} m above the seabed)"),
        None => format!("seabed contact {:.3} ms", 1e3 * b.seabed_contact),
    };
    let _ = writeln!(
        s,
        "    stable step: axial wave {:.3} ms, with axial damping {:.3} ms, {contact}{friction}, drag at {} m/s {:.3} ms -> {:.3} ms ({term})",
        1e3 * b.axial_wave,
        1e3 * b.axial_damping,
        crate::line::stability::DRAG_SPEED,
        1e3 * b.drag,
        1e3 * lim
    );
}

/// The stable limit, the mooring step and substeps, the duration and output step, the motion.
fn steps(c: &Case, s: &mut String) {
    use std::fmt::Write;
    let m = &c.mooring;
    let _ = writeln!(
        s,
        "  stable limit {:.3} ms (line {}, {}); coupling step {} s",
        1e3 * m.limit,
        c.system.line_labels()[m.limit_line],
        m.limit_term,
        c.dt
    );
    let _ = writeln!(
        s,
        "  mooring step {:.4} ms ({}), {} substep(s) per coupling step",
        1e3 * m.h,
        if m.auto {
            format!("auto: at most {:.0} % of the limit, dividing dt", 100.0 * AUTO_FRACTION)
        } else {
            "as given".into()
        },
        m.substeps
    );
    let _ = writeln!(
        s,
        "  duration {} s, output every {} s",
        c.duration,
        c.dt * c.output_every as f64
    );
    let motion = match &c.motion {
        _ if c.coupled.is_some() => "computed (coupled platform)".to_string(),
        Motion::Fixed => "fixed".to_string(),
        Motion::Sinusoid(_) => "sinusoid".into(),
        Motion::Table { time, .. } => format!("table of {} rows", time.len()),
        Motion::Rao(_) => format!(
            "RAO-driven ({}) in the case's sea",
            c.spec.motion.as_ref().and_then(|m| m.file.as_deref()).unwrap_or("")
        ),
    };
    let _ = writeln!(s, "  motion: {motion}");
}

/// A 6x6 matrix under its title, indented.
pub fn matrix(s: &mut String, title: &str, a: &nalgebra::Matrix6<f64>) {
    use std::fmt::Write;
    let _ = writeln!(s, "    {title}:");
    for i in 0..6 {
        let row: Vec<String> = (0..6).map(|j| format!("{:>11.3e}", a[(i, j)])).collect();
        let _ = writeln!(s, "      {}", row.join(" "));
    }
}

fn describe_coupled(s: &mut String, c: &Case, cp: &Coupled) {
    use std::fmt::Write;
    let m = &cp.model;
    let mp = &m.mass;
    let _ = writeln!(
        s,
        "  floating system, assembled from {} bodies by parallel axes:",
        c.spec.bodies.len()
    );
    let _ = writeln!(
        s,
        "    mass {:.0} kg, centre of mass ({:.4}, {:.4}, {:.4}) m",
        mp.mass, mp.cm.x, mp.cm.y, mp.cm.z
    );
    matrix(
        s,
        "mass matrix about the reference point [kg, kg m, kg m2]",
        &m.rigid_mass(),
    );
    // A member's ends (length 0) are point loads, not strips.
    let strips = m.strips.iter().filter(|st| st.length > 0.0);
    let submerged = strips.clone().filter(|st| st.centre.z < 0.0).count();
    let _ = writeln!(s, "    {} Morison strips ({submerged} submerged)", strips.count());
    if let Some(pf) = &m.potential {
        for n in &pf.coefficients.notes {
            let _ = writeln!(s, "    {n}");
        }
    }
    matrix(s, "added mass at infinite frequency [kg, kg m, kg m2]", &m.added_mass);
    let k = m.restoring_at_rest();
    matrix(
        s,
        "restoring at rest without the mooring (hydrostatics, gravity, buoyancy) [N/m, N, N m/rad]",
        &k,
    );
    let buoyancy = m.rho_water * m.gravity * m.displaced_volume;
    let _ = writeln!(s, "    buoyancy {buoyancy:.4e} N, weight {:.4e} N", mp.mass * m.gravity);
    if let Some(r) = &m.rotor {
        let rpm = r.speed * 30.0 / std::f64::consts::PI;
        let aero = if m.wind.is_some() { "on" } else { "off (no [wind])" };
        let _ = writeln!(
            s,
            "    rotor at {rpm:.3} rpm, spin inertia {:.4e} kg m2, aerodynamic load {aero}",
            r.spin_inertia
        );
    }
    let _ = writeln!(
        s,
        "    waves: {} component(s); initial offsets {:?} (m, deg)",
        cp.waves.components.len(),
        cp.initial
    );
}

/// For a coupled case: the mooring's stiffness at the initial pose (central differences of
/// statics, 1 m and 1 deg steps), the whole restoring matrix and the undamped natural periods of
/// the rigid mass plus the infinite-frequency added mass on it.
pub fn linearised(c: &Case) -> Result<String, crate::Error> {
    use std::fmt::Write;
    let Some(cp) = &c.coupled else { return Ok(String::new()) };
    let m = &cp.model;
    let moor = crate::statics::stiffness(&c.system, cp.initial, &c.water, &c.statics, 1.0, 1.0)?;
    let k = m.restoring_at_rest() + nalgebra::Matrix6::from_fn(|i, j| moor.k[i][j]);
    let mut s = String::new();
    matrix(
        &mut s,
        "restoring with the mooring at the initial pose (steps 1 m, 1 deg) [N/m, N, N m/rad]",
        &k,
    );
    let p = crate::platform::linear::natural_periods(&(m.rigid_mass() + m.added_mass), &k);
    let fmt = |t: &[f64]| t.iter().map(|t| format!("{t:.2}")).collect::<Vec<_>>().join(", ");
    let _ = writeln!(
        s,
        "    undamped natural periods with the infinite-frequency added mass [s]:\n      \
         per DOF (surge, sway, heave, roll, pitch, yaw): {}\n      coupled modes, longest first: {}",
        fmt(&p.uncoupled),
        fmt(&p.coupled)
    );
    Ok(s)
}
