//! Case input: the TOML file ([`spec`]), `--set` overrides ([`overrides`]), and the checks that turn
//! it into a resolved [`Case`] (SI parameters, stable mooring step, motion) with messages that name
//! the file, the key and the fix.

pub mod overrides;
pub mod spec;

use crate::kinematics::UniformCurrent;
use crate::line::stability::{auto_substeps, stable_step, StepLimit, AUTO_FRACTION};
use crate::line::{Environment, LineInput, LineParams, MooringSystem};
use crate::motion::{Motion, Sinusoid, DOF_NAMES};
use crate::physics::seabed::SeabedParams;
use crate::platform::model::PlatformModel;
use crate::statics::StaticsOptions;
use crate::vec3::V3;
use crate::waves::Waves;
use crate::Error;
use spec::{CaseFile, MooringDt, SinusoidSpec};
use std::path::{Path, PathBuf};

/// The mooring step chosen for a case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MooringStep {
    /// Mooring step h [s].
    pub h: f64,
    /// Substeps per coupling step k = dt / h.
    pub substeps: usize,
    /// Smallest stable bound over all lines [s], the term that sets it and its line (0-based).
    pub limit: f64,
    pub limit_term: StepLimit,
    pub limit_line: usize,
    /// Whether `h` was chosen automatically.
    pub auto: bool,
}

/// A validated case.
#[derive(Clone, Debug)]
pub struct Case {
    /// The case file.
    pub path: PathBuf,
    pub spec: CaseFile,
    pub system: MooringSystem,
    pub water: UniformCurrent,
    pub motion: Motion,
    pub duration: f64,
    /// Coupling step [s].
    pub dt: f64,
    /// Coupling steps per output row.
    pub output_every: usize,
    pub mooring: MooringStep,
    pub statics: StaticsOptions,
    /// The floating platform and its sea, for a coupled run.
    pub coupled: Option<Coupled>,
}

/// A coupled case: the platform model, the sea and the initial offsets.
#[derive(Clone, Debug)]
pub struct Coupled {
    pub model: PlatformModel,
    pub waves: Waves,
    /// Initial offsets surge, sway, heave [m], roll, pitch, yaw [deg].
    pub initial: [f64; 6],
}

impl Case {
    /// Whether the fairleads follow the parabolic path (`simulation.fairlead_path`).
    pub fn parabolic_fairleads(&self) -> bool {
        self.spec.simulation.fairlead_path == spec::FairleadPath::Parabolic
    }

    /// Reads, overrides (`key=value` strings) and validates a case file.
    pub fn load(path: &Path, sets: &[String]) -> Result<Case, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Case::from_str(&text, path, sets)
    }

    /// As [`Case::load`], from text; `path` names the file in messages and anchors relative paths.
    pub fn from_str(text: &str, path: &Path, sets: &[String]) -> Result<Case, Error> {
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            let msg = e.message().to_string();
            let at = e.span().map(|s| line_col(text, s.start)).unwrap_or_default();
            Error::input(
                path,
                format!("(syntax{at})"),
                msg,
                "correct the TOML syntax at that place",
            )
        })?;
        for s in sets {
            let (p, v) = overrides::parse(s)?;
            overrides::apply(&mut table, &p, v)?;
        }
        let spec: CaseFile = serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
            let key = e.path().to_string();
            let inner = e.into_inner().message().to_string();
            let fix = if inner.starts_with("unknown field") {
                "remove the key or correct its spelling (the allowed keys are listed above; see README, Case file reference)".to_string()
            } else if let Some(rest) = inner.strip_prefix("missing field ") {
                format!("add {rest} to this table (README, Case file reference, gives its unit)")
            } else {
                "give a value of the type named above (README, Case file reference)".to_string()
            };
            // Name the missing key itself, not only its table.
            let key = match inner.strip_prefix("missing field `").and_then(|r| r.strip_suffix('`')) {
                Some(field) if key == "." => field.to_string(),
                Some(field) => format!("{key}.{field}"),
                None if key == "." => "(top level)".into(),
                None => key,
            };
            Error::input(path, key, inner, fix)
        })?;
        validate(spec, path)
    }
}

/// Keys `[[ensemble.vary]]` may draw: those that change a realization's sea, wind or rotor
/// speed but not its lines, steps or initial state, so that realizations batch together.
pub const VARY_KEYS: [&str; 9] = [
    "waves.hs",
    "waves.tp",
    "waves.gamma",
    "waves.height",
    "waves.period",
    "waves.direction",
    "wind.speed",
    "wind.direction",
    "rotor.rpm",
];

fn validate_ensemble(spec: &CaseFile, file: &Path) -> Result<(), Error> {
    let e = &spec.ensemble;
    non_negative(
        file,
        "ensemble.stats_from",
        e.stats_from,
        "start of the statistics in s",
    )?;
    if let Some(w) = e.window {
        positive(file, "ensemble.window", w, "extreme-value window in s, e.g. 3600")?;
    }
    if e.batch == Some(0) {
        return Err(Error::input(
            file,
            "ensemble.batch",
            "= 0",
            "give at least 1 realization per batch",
        ));
    }
    for (i, v) in e.vary.iter().enumerate() {
        let key = format!("ensemble.vary[{i}]");
        if !VARY_KEYS.contains(&v.key.as_str()) {
            return Err(Error::input(
                file,
                format!("{key}.key"),
                format!("\"{}\" cannot vary between realizations", v.key),
                format!(
                    "use one of {} (inputs that leave the lines, the steps and the initial state alone)",
                    VARY_KEYS.join(", ")
                ),
            ));
        }
        match (&v.uniform, &v.values) {
            (Some([lo, hi]), None) if lo.is_finite() && hi.is_finite() && lo <= hi => {}
            (None, Some(list)) if !list.is_empty() && list.iter().all(|x| x.is_finite()) => {}
            _ => {
                return Err(Error::input(
                    file,
                    key,
                    "needs exactly one of `uniform = [lo, hi]` (lo <= hi) or a non-empty list `values`",
                    "e.g. { key = \"waves.hs\", uniform = [5.0, 7.0] } or { key = \"waves.tp\", values = [9.0, 10.0] }",
                ))
            }
        }
    }
    let f = &spec.fatigue;
    positive(
        file,
        "fatigue.a_d",
        f.a_d,
        "T-N intercept, e.g. 6.0e10 (DNV studless chain)",
    )?;
    positive(file, "fatigue.m", f.m, "T-N slope, e.g. 3.0")?;
    positive(file, "fatigue.range_bin", f.range_bin, "histogram bin in N, e.g. 1e4")?;
    if let Some(d) = f.nominal_diameter {
        positive(
            file,
            "fatigue.nominal_diameter",
            d,
            "nominal chain diameter in m, e.g. 0.0625",
        )?;
    }
    Ok(())
}

/// The checks of `[ensemble]` against the record, made when an ensemble runs (a plain run of the
/// same case, perhaps shortened, does not use them).
pub fn validate_ensemble_record(spec: &CaseFile, file: &Path) -> Result<(), Error> {
    let e = &spec.ensemble;
    if e.stats_from >= spec.simulation.duration {
        return Err(Error::input(
            file,
            "ensemble.stats_from",
            format!(
                "= {} s leaves nothing of the {} s record",
                e.stats_from, spec.simulation.duration
            ),
            "give a start before simulation.duration",
        ));
    }
    if let Some(w) = e.window {
        if w > spec.simulation.duration - e.stats_from + 1e-9 {
            return Err(Error::input(
                file,
                "ensemble.window",
                format!(
                    "= {w} s is longer than the record after stats_from ({} s)",
                    spec.simulation.duration - e.stats_from
                ),
                "shorten the window or lengthen simulation.duration",
            ));
        }
    }
    Ok(())
}

fn line_col(text: &str, offset: usize) -> String {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
    format!(" at line {line}, column {col}")
}

fn positive(file: &Path, key: &str, v: f64, what: &str) -> Result<(), Error> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::input(
            file,
            key,
            format!("= {v} must be positive"),
            format!("give the {what}"),
        ))
    }
}

fn non_negative(file: &Path, key: &str, v: f64, what: &str) -> Result<(), Error> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::input(
            file,
            key,
            format!("= {v} must be zero or positive"),
            format!("give the {what}"),
        ))
    }
}

fn validate(spec: CaseFile, file: &Path) -> Result<Case, Error> {
    let sim = &spec.simulation;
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
    let envs = &spec.environment;
    positive(file, "environment.depth", envs.depth, "water depth in m")?;
    non_negative(
        file,
        "environment.rho_water",
        envs.rho_water,
        "water density in kg/m3 (0 for vacuum)",
    )?;
    non_negative(file, "environment.gravity", envs.gravity, "gravity in m/s2")?;
    let env = Environment {
        depth: envs.depth,
        rho_water: envs.rho_water,
        gravity: envs.gravity,
        current: V3::from_array(envs.current),
    };
    let sb = &spec.seabed;
    non_negative(file, "seabed.stiffness", sb.stiffness, "contact stiffness kbot in Pa/m")?;
    non_negative(file, "seabed.damping", sb.damping, "contact damping cbot in Pa s/m")?;
    non_negative(file, "seabed.friction", sb.friction, "Coulomb coefficient")?;
    positive(
        file,
        "seabed.friction_velocity",
        sb.friction_velocity,
        "friction speed scale in m/s, e.g. 1e-3",
    )?;
    let seabed = SeabedParams {
        z: -envs.depth,
        stiffness: sb.stiffness,
        damping: sb.damping,
        friction: sb.friction,
        friction_velocity: sb.friction_velocity,
    };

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
        if spec.line_types[..i].iter().any(|o| o.name == t.name) {
            return Err(Error::input(
                file,
                k("name"),
                format!("\"{}\" is defined twice", t.name),
                "give each line type a unique name",
            ));
        }
    }

    let motion = resolve_motion(&spec, file)?;
    let i = &spec.initial;
    let pose0 = if spec.platform.is_some() {
        crate::motion::Pose::from_dofs_deg([i.surge, i.sway, i.heave, i.roll, i.pitch, i.yaw])
    } else {
        motion.pose_at(0.0)
    };
    if spec.lines.is_empty() {
        return Err(Error::input(file, "lines", "is empty", "add a [[lines]] table"));
    }
    let mut params = Vec::with_capacity(spec.lines.len());
    for (i, l) in spec.lines.iter().enumerate() {
        let k = |f: &str| format!("lines[{i}].{f}");
        let t = spec.line_types.iter().find(|t| t.name == l.line_type).ok_or_else(|| {
            let names: Vec<_> = spec.line_types.iter().map(|t| format!("\"{}\"", t.name)).collect();
            Error::input(
                file,
                k("type"),
                format!("\"{}\" is not a defined line type", l.line_type),
                format!("use one of {}", names.join(", ")),
            )
        })?;
        positive(file, &k("length"), l.length, "unstretched length in m")?;
        if l.segments < 1 {
            return Err(Error::input(
                file,
                k("segments"),
                format!("= {} must be at least 1", l.segments),
                "use 20 or more segments for a catenary line",
            ));
        }
        let anchor = V3::from_array(l.anchor);
        let tol = 1e-6 * envs.depth;
        if anchor.z < -envs.depth - tol {
            return Err(Error::input(
                file,
                k("anchor"),
                format!("z = {} m is below the seabed at z = {} m", anchor.z, -envs.depth),
                format!("put the anchor on the seabed (z = {}) or above it", -envs.depth),
            ));
        }
        let fair = pose0.to_global(V3::from_array(l.fairlead));
        if fair.z < -envs.depth - tol {
            return Err(Error::input(
                file,
                k("fairlead"),
                format!("is below the seabed (global z = {:.3} m)", fair.z),
                "check the fairlead's body-frame position and the water depth",
            ));
        }
        let chord = (fair - anchor).norm();
        if chord > 1.1 * l.length {
            return Err(Error::input(
                file,
                k("length"),
                format!("= {} m cannot reach the fairlead: the anchor is {:.3} m away, more than the length stretched by 10 %", l.length, chord),
                format!("lengthen the line to at least {:.3} m or move the anchor closer", chord / 1.1),
            ));
        }
        let inp = LineInput {
            type_name: t.name.clone(),
            diameter: t.diameter,
            mass_per_length: t.mass_per_length,
            ea: t.ea,
            axial_damping: t.axial_damping,
            internal_damping: t.internal_damping,
            cd_normal: t.cd_normal,
            cd_tangential: t.cd_tangential,
            ca_normal: t.ca_normal,
            ca_tangential: t.ca_tangential,
            anchor,
            fairlead_body: V3::from_array(l.fairlead),
            length: l.length,
            segments: l.segments as usize,
            strain: sim.strain,
        };
        params.push(LineParams::new(&inp, &env));
    }
    let system = MooringSystem::new(params, env, seabed);
    let mooring = choose_mooring_step(&system, sim.dt, sim.mooring_dt, file)?;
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
    let coupled = resolve_coupled(&spec, &env, file)?;
    validate_ensemble(&spec, file)?;
    if coupled.is_some() && spec.motion.is_some() {
        return Err(Error::input(
            file,
            "motion",
            "is given with a [platform]: the platform's motion is computed",
            "remove [motion] (prescribed motion) or [platform] (coupled run)",
        ));
    }
    Ok(Case {
        coupled,
        path: file.to_path_buf(),
        water: UniformCurrent { velocity: env.current },
        system,
        motion,
        duration: sim.duration,
        dt: sim.dt,
        output_every: output_every as usize,
        mooring,
        statics: StaticsOptions {
            tolerance: st.tolerance,
            max_time: st.max_time,
        },
        spec,
    })
}

/// The stable bound over all lines and the step to use.
pub fn choose_mooring_step(
    sys: &MooringSystem,
    dt: f64,
    requested: MooringDt,
    file: &Path,
) -> Result<MooringStep, Error> {
    let (mut limit, mut term, mut line) = (f64::INFINITY, StepLimit::AxialWave, 0);
    for (i, p) in sys.lines.iter().enumerate() {
        let (l, t) = stable_step(p, &sys.seabed).limit();
        if l < limit {
            (limit, term, line) = (l, t, i);
        }
    }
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
                return Err(Error::input(
                    file,
                    "simulation.mooring_dt",
                    format!(
                        "= {h} s is above the stable limit {limit:.4e} s of line {} (set by the {term})",
                        line + 1
                    ),
                    suggestion,
                ));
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

fn resolve_motion(spec: &CaseFile, file: &Path) -> Result<Motion, Error> {
    let Some(m) = &spec.motion else {
        return Ok(Motion::Fixed);
    };
    let sins: [Option<SinusoidSpec>; 6] = [m.surge, m.sway, m.heave, m.roll, m.pitch, m.yaw];
    match m.kind.as_str() {
        "sinusoid" => {
            if m.file.is_some() {
                return Err(Error::input(
                    file,
                    "motion.file",
                    "is given with kind = \"sinusoid\"",
                    "remove `file`, or set kind = \"table\"",
                ));
            }
            let mut out = [None; 6];
            for (i, s) in sins.iter().enumerate() {
                if let Some(s) = s {
                    positive(
                        file,
                        &format!("motion.{}.period", DOF_NAMES[i]),
                        s.period,
                        "period in s",
                    )?;
                    out[i] = Some(Sinusoid {
                        amplitude: s.amplitude,
                        period: s.period,
                        phase: s.phase,
                    });
                }
            }
            Ok(Motion::Sinusoid(out))
        }
        "table" => {
            if let Some(i) = sins.iter().position(Option::is_some) {
                return Err(Error::input(
                    file,
                    format!("motion.{}", DOF_NAMES[i]),
                    "is a sinusoid but kind = \"table\"",
                    "remove the sinusoids or set kind = \"sinusoid\"",
                ));
            }
            let rel = m.file.as_ref().ok_or_else(|| {
                Error::input(
                    file,
                    "motion.file",
                    "is missing for kind = \"table\"",
                    "add file = \"motion.csv\" (columns time,surge,sway,heave,roll,pitch,yaw)",
                )
            })?;
            let path = file.parent().unwrap_or(Path::new(".")).join(rel);
            read_motion_table(&path)
        }
        other => Err(Error::input(
            file,
            "motion.kind",
            format!("\"{other}\" is not a motion kind"),
            "use \"sinusoid\" or \"table\"",
        )),
    }
}

/// Reads a motion table: a header naming `time` and any of surge..yaw, then rows [s, m, deg].
pub fn read_motion_table(path: &Path) -> Result<Motion, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or_else(|| {
        Error::input(
            path,
            "(header)",
            "the table is empty",
            "add a header line time,surge,sway,heave,roll,pitch,yaw and rows",
        )
    })?;
    let cols: Vec<String> = header.split(',').map(|c| c.trim().to_ascii_lowercase()).collect();
    let time_col = cols.iter().position(|c| c == "time").ok_or_else(|| {
        Error::input(
            path,
            "(header)",
            format!("has no `time` column: {header}"),
            "name the columns time,surge,sway,heave,roll,pitch,yaw",
        )
    })?;
    let mut map = [None; 6];
    for (ci, c) in cols.iter().enumerate() {
        match DOF_NAMES.iter().position(|d| d == c) {
            Some(d) => map[d] = Some(ci),
            None if ci != time_col => {
                return Err(Error::input(
                    path,
                    "(header)",
                    format!("unknown column `{c}`"),
                    "use only time,surge,sway,heave,roll,pitch,yaw",
                ))
            }
            None => {}
        }
    }
    let (mut time, mut values) = (Vec::new(), Vec::new());
    for (ln, row) in lines {
        let key = format!("row at line {}", ln + 1);
        let f: Vec<f64> = row
            .split(',')
            .map(|s| s.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|e| {
                Error::input(
                    path,
                    &key,
                    format!("has a value that is not a number ({e})"),
                    "write plain numbers separated by commas",
                )
            })?;
        if f.len() != cols.len() {
            return Err(Error::input(
                path,
                &key,
                format!("has {} values for {} columns", f.len(), cols.len()),
                "give one value per header column",
            ));
        }
        let t = f[time_col];
        if let Some(&last) = time.last() {
            if t <= last || t.is_nan() {
                return Err(Error::input(
                    path,
                    &key,
                    format!("time {t} s does not increase (previous {last} s)"),
                    "sort the rows by strictly increasing time",
                ));
            }
        }
        let mut v = [0.0; 6];
        for d in 0..6 {
            if let Some(ci) = map[d] {
                v[d] = f[ci];
            }
        }
        time.push(t);
        values.push(v);
    }
    if time.is_empty() {
        return Err(Error::input(
            path,
            "(rows)",
            "the table has no rows",
            "add at least one row of values",
        ));
    }
    Ok(Motion::Table { time, values })
}

/// Fraction of the stable limit that `auto` uses, re-exported for messages.
pub const AUTO_STEP_FRACTION: f64 = AUTO_FRACTION;

/// The text `vfmoor check` prints.
pub fn describe(c: &Case) -> String {
    use std::fmt::Write;
    let mut s = String::new();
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
        "  {} line(s), {} nodes in all",
        sys.lines.len(),
        sys.nodes_per_realization()
    );
    for (i, p) in sys.lines.iter().enumerate() {
        let b = stable_step(p, &sys.seabed);
        let (lim, term) = b.limit();
        let _ = writeln!(
            s,
            "  line {} (type \"{}\"): {} segments of {:.4} m, {} nodes",
            i + 1,
            p.type_name,
            p.segments,
            p.l0,
            p.nodes()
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
            "    axial damping BA {:.4e} N s, internal damping xi {} 1/s, strain {:?}",
            p.ba, p.xi, p.strain
        );
        let _ = writeln!(
            s,
            "    stable step: axial wave {:.3} ms, with axial damping {:.3} ms, seabed contact {:.3} ms -> {:.3} ms ({term})",
            1e3 * b.axial_wave, 1e3 * b.axial_damping, 1e3 * b.seabed_contact, 1e3 * lim
        );
    }
    let m = &c.mooring;
    let _ = writeln!(
        s,
        "  stable limit {:.3} ms (line {}, {}); coupling step {} s",
        1e3 * m.limit,
        m.limit_line + 1,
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
    };
    let _ = writeln!(s, "  motion: {motion}");
    if let Some(cp) = &c.coupled {
        describe_coupled(&mut s, c, cp);
    }
    s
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
    let (ixx, iyy, izz, ixz) = (
        mp.inertia[(0, 0)],
        mp.inertia[(1, 1)],
        mp.inertia[(2, 2)],
        mp.inertia[(0, 2)],
    );
    let _ = writeln!(
        s,
        "    inertia about the reference point: Ixx {ixx:.4e}, Iyy {iyy:.4e}, Izz {izz:.4e}, Ixz {ixz:.4e} kg m2"
    );
    let submerged = m.strips.iter().filter(|st| st.z < 0.0).count();
    let _ = writeln!(
        s,
        "    {} Morison strips ({submerged} submerged); added mass: surge {:.4e} kg, pitch {:.4e} kg m2",
        m.strips.len(),
        m.added_mass[(0, 0)],
        m.added_mass[(4, 4)]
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

fn resolve_coupled(spec: &CaseFile, env: &Environment, file: &Path) -> Result<Option<Coupled>, Error> {
    use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
    let Some(p) = &spec.platform else { return Ok(None) };
    if spec.bodies.is_empty() {
        return Err(Error::input(
            file,
            "bodies",
            "is empty but [platform] is given",
            "list the platform, tower, nacelle and rotor as [[bodies]]",
        ));
    }
    let mut comps = Vec::new();
    for (i, b) in spec.bodies.iter().enumerate() {
        positive(file, &format!("bodies[{i}].mass"), b.mass, "mass in kg")?;
        for (k, v) in b.inertia.iter().enumerate() {
            non_negative(
                file,
                &format!("bodies[{i}].inertia[{k}]"),
                *v,
                "inertia about the body's own centre of mass in kg m2",
            )?;
        }
        comps.push(crate::platform::mass::Component {
            name: b.name.clone(),
            mass: b.mass,
            cm: Vector3::from(b.cm),
            inertia: Matrix3::from_diagonal(&Vector3::from(b.inertia)),
        });
    }
    positive(
        file,
        "platform.displaced_volume",
        p.displaced_volume,
        "displaced volume in m3",
    )?;
    let mut strips = Vec::new();
    for (i, m) in p.morison.iter().enumerate() {
        let k = |f: &str| format!("platform.morison[{i}].{f}");
        if m.z_top <= m.z_bottom {
            return Err(Error::input(
                file,
                k("z_top"),
                format!("= {} is not above z_bottom = {}", m.z_top, m.z_bottom),
                "give the section's top above its bottom",
            ));
        }
        positive(file, &k("diameter"), m.diameter, "diameter in m")?;
        positive(file, &k("strip_length"), m.strip_length, "strip length in m")?;
        let span = m.z_top - m.z_bottom;
        let n = (span / m.strip_length - 1e-9).ceil().max(1.0) as usize;
        let (d_top, d_bot) = (m.diameter, m.diameter_bottom.unwrap_or(m.diameter));
        for j in 0..n {
            let z = m.z_top - (j as f64 + 0.5) * span / n as f64;
            let s = (m.z_top - z) / span;
            strips.push(crate::platform::model::Strip {
                z,
                length: span / n as f64,
                diameter: d_top + s * (d_bot - d_top),
                cd: m.cd,
                ca: m.ca,
            });
        }
    }
    let rotor = match &spec.rotor {
        None => None,
        Some(r) => {
            positive(file, "rotor.diameter", r.diameter, "rotor diameter in m")?;
            non_negative(file, "rotor.spin_inertia", r.spin_inertia, "spin inertia in kg m2")?;
            let ct_table: Vec<(f64, f64)> = match &r.ct_table {
                Some(t) => t.iter().map(|a| (a[0], a[1])).collect(),
                None => crate::platform::nrel5mw::CT_TABLE.to_vec(),
            };
            if ct_table.windows(2).any(|w| w[1].0 <= w[0].0) {
                return Err(Error::input(
                    file,
                    "rotor.ct_table",
                    "wind speeds do not increase",
                    "sort the table by strictly increasing wind speed",
                ));
            }
            Some(crate::platform::model::Rotor {
                hub: Vector3::from(r.hub),
                diameter: r.diameter,
                spin_inertia: r.spin_inertia,
                speed: r.rpm * std::f64::consts::PI / 30.0,
                ct_table,
                rho_air: r.rho_air,
            })
        }
    };
    let wind = spec.wind.as_ref().map(|w| {
        let d = w.direction.to_radians();
        Vector3::new(w.speed * d.cos(), w.speed * d.sin(), 0.0)
    });
    let current = env.current;
    let waves = match &spec.waves {
        None => Waves::still(env.depth, current),
        Some(w) => {
            let need = |v: Option<f64>, key: &str, what: &str| {
                v.filter(|x| *x > 0.0).ok_or_else(|| {
                    Error::input(
                        file,
                        format!("waves.{key}"),
                        format!("is missing or not positive for kind = \"{}\"", w.kind),
                        format!("give the {what}"),
                    )
                })
            };
            match w.kind.as_str() {
                "still" => Waves::still(env.depth, current),
                "regular" => Waves::regular(
                    need(w.height, "height", "wave height in m")?,
                    need(w.period, "period", "wave period in s")?,
                    w.direction,
                    env.depth,
                    env.gravity,
                    w.ramp,
                    current,
                ),
                "jonswap" => {
                    if w.components == 0 {
                        return Err(Error::input(
                            file,
                            "waves.components",
                            "= 0",
                            "use 100 or more components",
                        ));
                    }
                    Waves::jonswap(
                        need(w.hs, "hs", "significant wave height in m")?,
                        need(w.tp, "tp", "peak period in s")?,
                        w.gamma,
                        w.components,
                        w.seed,
                        w.direction,
                        env.depth,
                        env.gravity,
                        w.ramp,
                        current,
                    )
                }
                k => {
                    return Err(Error::input(
                        file,
                        "waves.kind",
                        format!("\"{k}\" is not a wave kind"),
                        "use \"still\", \"regular\" or \"jonswap\"",
                    ))
                }
            }
        }
    };
    let mass = crate::platform::mass::assemble(&comps);
    let added_mass = PlatformModel::strip_added_mass(&strips, env.rho_water);
    let mut model = PlatformModel {
        mass,
        rho_water: env.rho_water,
        gravity: env.gravity,
        displaced_volume: p.displaced_volume,
        c_hs: Matrix6::from_diagonal(&Vector6::from(p.hydrostatic_stiffness)),
        k_extra: Matrix6::from_diagonal(&Vector6::from(p.extra_stiffness)),
        b_damp: Matrix6::from_diagonal(&Vector6::from(p.linear_damping)),
        strips,
        rotor,
        wind,
        added_mass,
        wave_kinematics: p.wave_kinematics,
        strip_waves: None,
    };
    model.cache_strip_waves(&waves);
    let i = &spec.initial;
    Ok(Some(Coupled {
        model,
        waves,
        initial: [i.surge, i.sway, i.heave, i.roll, i.pitch, i.yaw],
    }))
}
