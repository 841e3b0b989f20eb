//! The checks that turn a parsed case file into a [`Case`]: each table by its own function, with
//! messages that name the file, the key and the fix.

use super::checks::{non_negative, positive};
use super::ensemble::{check_vary_targets, validate_ensemble};
use super::model::{Case, MooringStep};
use super::motion::resolve_motion;
use super::platform::resolve_coupled;
use super::sea;
use super::spec::LineTypeSpec;
use super::spec::{CaseFile, MooringDt, SimulationSpec, StabilityCheck};
use crate::kinematics::UniformCurrent;
use crate::line::stability::{auto_substeps, system_step};
use crate::line::{Environment, MooringSystem};
use crate::motion::Pose;
use crate::physics::seabed::SeabedParams;
use crate::statics::StaticsOptions;
use crate::vec3::V3;
use crate::Error;
use std::path::Path;

/// Validates every table of `spec` and resolves the case.
pub fn validate(spec: CaseFile, file: &Path) -> Result<Case, Error> {
    let output_every = simulation(&spec.simulation, file)?;
    let env = environment(&spec, file)?;
    let seabed = seabed(&spec, file)?;
    line_types(&spec, file)?;
    let sea = sea::sea(&spec, &env, file)?;
    let motion = resolve_motion(&spec, file, &sea)?;
    let i = &spec.initial;
    let pose0 = if spec.platform.is_some() {
        Pose::from_dofs_deg([i.surge, i.sway, i.heave, i.roll, i.pitch, i.yaw])
    } else {
        motion.pose_at(0.0)
    };
    let system = super::network::mooring(&spec, &pose0, &env, seabed, file)?;
    let sim = &spec.simulation;
    let mut notes = vec![];
    let mooring = choose_mooring_step(&system, &pose0, sim, file, &mut notes)?;
    let statics = statics(&spec, file)?;
    let output = super::output::resolve(&spec.output, &system, spec.simulation.output_dt, file)?;
    let coupled = resolve_coupled(&spec, &env, file, sea.clone(), true, None)?;
    validate_ensemble(&spec, file)?;
    check_vary_targets(&spec, file)?;
    if coupled.is_some() && spec.motion.is_some() {
        return Err(Error::input(
            file,
            "motion",
            "is given with a [platform]: the platform's motion is computed",
            "remove [motion] (prescribed motion) or [platform] (coupled run)",
        ));
    }
    if spec.seabed.friction_velocity.is_some() {
        notes.push(format!(
            "{}: `seabed.friction_velocity` is no longer used: seabed friction sticks below mu N and slides at it \
             (docs/theory.md, seabed); remove the key",
            file.display()
        ));
    }
    Ok(Case {
        sea,
        notes,
        coupled,
        path: file.to_path_buf(),
        water: UniformCurrent { velocity: env.current },
        system,
        motion,
        duration: sim.duration,
        dt: sim.dt,
        output_every,
        mooring,
        statics,
        output,
        spec,
    })
}

/// `[simulation]`: the steps; returns the coupling steps per output row.
fn simulation(sim: &SimulationSpec, file: &Path) -> Result<usize, Error> {
    positive(file, "simulation.duration", sim.duration, "simulated time in s")?;
    positive(file, "simulation.dt", sim.dt, "coupling step in s, e.g. 0.01")?;
    positive(
        file,
        "simulation.output_dt",
        sim.output_dt,
        "output interval in s, a multiple of dt",
    )?;
    let output_every = (sim.output_dt / sim.dt).round();
    if output_every < 1.0 || (output_every * sim.dt - sim.output_dt).abs() > 1e-9 * sim.output_dt {
        return Err(Error::input(
            file,
            "simulation.output_dt",
            format!("= {} s is not a whole multiple of dt = {} s", sim.output_dt, sim.dt),
            format!("use a multiple of dt, e.g. {} s", (output_every.max(1.0)) * sim.dt),
        ));
    }
    Ok(output_every as usize)
}

/// `[environment]`.
fn environment(spec: &CaseFile, file: &Path) -> Result<Environment, Error> {
    let envs = &spec.environment;
    positive(file, "environment.depth", envs.depth, "water depth in m")?;
    non_negative(
        file,
        "environment.rho_water",
        envs.rho_water,
        "water density in kg/m3 (0 for vacuum)",
    )?;
    non_negative(file, "environment.gravity", envs.gravity, "gravity in m/s2")?;
    Ok(Environment {
        depth: envs.depth,
        rho_water: envs.rho_water,
        gravity: envs.gravity,
        current: V3::from_array(envs.current),
    })
}

/// `[seabed]`.
fn seabed(spec: &CaseFile, file: &Path) -> Result<SeabedParams, Error> {
    let sb = &spec.seabed;
    non_negative(file, "seabed.stiffness", sb.stiffness, "contact stiffness kbot in Pa/m")?;
    non_negative(file, "seabed.damping", sb.damping, "contact damping cbot in Pa s/m")?;
    non_negative(file, "seabed.friction", sb.friction, "Coulomb coefficient")?;
    let friction_axial = sb.friction_axial.unwrap_or(sb.friction);
    if sb.friction > 0.0 || friction_axial > 0.0 {
        positive(
            file,
            "seabed.friction",
            sb.friction,
            "coefficient across the line, positive where friction_axial is (or leave friction_axial out)",
        )?;
        positive(
            file,
            "seabed.friction_axial",
            friction_axial,
            "coefficient along the line, positive where friction is (or leave it out: then friction's)",
        )?;
    }
    let shear_stiffness = sb.shear_stiffness.unwrap_or(sb.stiffness);
    if sb.friction > 0.0 {
        positive(
            file,
            "seabed.shear_stiffness",
            shear_stiffness,
            "friction anchor stiffness per contact area in Pa/m (default: seabed.stiffness)",
        )?;
    }
    if let Some(c) = sb.shear_damping {
        non_negative(
            file,
            "seabed.shear_damping",
            c,
            "friction anchor damping per contact area in Pa s/m (default: critical)",
        )?;
    }
    Ok(SeabedParams {
        z: -spec.environment.depth,
        stiffness: sb.stiffness,
        damping: sb.damping,
        friction: sb.friction,
        friction_axial,
        shear_stiffness,
    })
}

/// `[[line_types]]`.
fn line_types(spec: &CaseFile, file: &Path) -> Result<(), Error> {
    if spec.line_types.is_empty() {
        return Err(Error::input(
            file,
            "line_types",
            "is empty",
            "add a [[line_types]] table",
        ));
    }
    for (i, t) in spec.line_types.iter().enumerate() {
        let k = |f: &str| format!("line_types[{i}].{f}");
        positive(file, &k("diameter"), t.diameter, "diameter in m")?;
        positive(
            file,
            &k("mass_per_length"),
            t.mass_per_length,
            "mass per length in kg/m",
        )?;
        positive(file, &k("ea"), t.ea, "axial stiffness EA in N")?;
        non_negative(file, &k("internal_damping"), t.internal_damping, "damping xi in 1/s")?;
        for (name, v) in [
            ("cd_normal", t.cd_normal),
            ("cd_tangential", t.cd_tangential),
            ("ca_normal", t.ca_normal),
            ("ca_tangential", t.ca_tangential),
        ] {
            non_negative(file, &k(name), v, "coefficient")?;
        }
        if t.plausibility_check {
            plausible(file, i, t)?;
        }
        if spec.line_types[..i].iter().any(|o| o.name == t.name) {
            return Err(Error::input(
                file,
                k("name"),
                format!("\"{}\" is defined twice", t.name),
                "give each line type a unique name",
            ));
        }
    }
    Ok(())
}

/// Values of line type `i` that a real line cannot have, refused with the unit mistake they look
/// like (`plausibility_check = false` on the type says they are meant).
pub(super) fn plausible(file: &Path, i: usize, t: &LineTypeSpec) -> Result<(), Error> {
    let k = |f: &str| format!("line_types[{i}].{f}");
    let meant = "or set plausibility_check = false on this line type if the value is meant";
    if t.diameter > 2.0 {
        return Err(Error::input(
            file,
            k("diameter"),
            format!("= {} m is not a mooring line's diameter", t.diameter),
            format!(
                "give it in metres: {} mm is {} m; {meant}",
                t.diameter,
                t.diameter / 1e3
            ),
        ));
    }
    let area = std::f64::consts::PI * t.diameter * t.diameter / 4.0;
    let density = t.mass_per_length / area;
    if !(50.0..=25_000.0).contains(&density) {
        let guess = if density > 25_000.0 {
            format!(
                "is the mass per length in g/m? {} g/m is {} kg/m",
                t.mass_per_length,
                t.mass_per_length / 1e3
            )
        } else {
            "check the mass per length [kg/m] against the diameter [m]".to_string()
        };
        return Err(Error::input(
            file,
            k("mass_per_length"),
            format!(
                "= {} kg/m on a {} m diameter is a material density of {density:.0} kg/m3 (steel chain is about 12,000, \
                 polyester about 1,400)",
                t.mass_per_length, t.diameter
            ),
            format!("{guess}; {meant}"),
        ));
    }
    let c = (t.ea / t.mass_per_length).sqrt();
    if !(100.0..=20_000.0).contains(&c) {
        let guess = if c < 100.0 {
            format!("is EA in kN? {} kN is {:e} N", t.ea, t.ea * 1e3)
        } else {
            "check EA [N] against the mass per length [kg/m]".to_string()
        };
        return Err(Error::input(
            file,
            k("ea"),
            format!(
                "= {} N on {} kg/m gives an axial wave speed sqrt(EA / m) of {c:.0} m/s (chain and wire about 2,000, \
                 synthetic ropes 500 to 2,000)",
                t.ea, t.mass_per_length
            ),
            format!("{guess}; {meant}"),
        ));
    }
    Ok(())
}

/// `[statics]`.
fn statics(spec: &CaseFile, file: &Path) -> Result<StaticsOptions, Error> {
    let st = &spec.statics;
    positive(
        file,
        "statics.tolerance",
        st.tolerance,
        "node-speed tolerance in m/s, e.g. 1e-5",
    )?;
    positive(
        file,
        "statics.max_time",
        st.max_time,
        "pseudo-time limit in s, e.g. 1000",
    )?;
    Ok(StaticsOptions {
        tolerance: st.tolerance,
        max_time: st.max_time,
        friction: st.friction,
    })
}

/// The stable bound over all lines and the step to use, the lines' ends resting at `pose0`.
pub fn choose_mooring_step(
    sys: &MooringSystem,
    pose0: &Pose,
    sim: &SimulationSpec,
    file: &Path,
    notes: &mut Vec<String>,
) -> Result<MooringStep, Error> {
    let (dt, requested) = (sim.dt, sim.mooring_dt);
    let rest = crate::statics::rest_ends(sys, pose0);
    let (limit, term, line) = system_step(sys, Some(&rest));
    let auto_k = auto_substeps(dt, limit);
    match requested {
        MooringDt::Auto => Ok(MooringStep {
            h: dt / auto_k as f64,
            substeps: auto_k,
            limit,
            limit_term: term,
            limit_line: line,
            auto: true,
        }),
        MooringDt::Fixed(h) => {
            positive(file, "simulation.mooring_dt", h, "mooring step in s, or \"auto\"")?;
            let suggestion = format!(
                "use mooring_dt = \"auto\" or a step that divides dt and is at most {:.4e} s, e.g. {:.4e} s",
                limit,
                dt / auto_k as f64
            );
            if h > limit {
                let problem = format!(
                    "= {h} s is above the stable limit {limit:.4e} s of line {} (set by the {term})",
                    line + 1
                );
                if sim.stability_check == StabilityCheck::Warn {
                    notes.push(format!(
                        "{}: `simulation.mooring_dt` {problem}; running it as asked (simulation.stability_check = \"warn\")",
                        file.display()
                    ));
                } else {
                    return Err(Error::input(
                        file,
                        "simulation.mooring_dt",
                        problem,
                        format!("{suggestion}; or set simulation.stability_check = \"warn\" to run it anyway"),
                    ));
                }
            }
            let k = (dt / h).round();
            if k < 1.0 || (k * h - dt).abs() > 1e-9 * dt {
                return Err(Error::input(
                    file,
                    "simulation.mooring_dt",
                    format!("= {h} s does not divide the coupling step dt = {dt} s"),
                    suggestion,
                ));
            }
            Ok(MooringStep {
                h: dt / k,
                substeps: k as usize,
                limit,
                limit_term: term,
                limit_line: line,
                auto: false,
            })
        }
    }
}
