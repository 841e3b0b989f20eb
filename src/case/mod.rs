//! Case input: the TOML file ([`spec`]), `--set` overrides ([`overrides`]), and the checks that
//! turn it into a resolved [`Case`] (SI parameters, stable mooring step, motion, the floating
//! system) with messages that name the file, the key and the fix.
//!
//! - [`model`]: the resolved case;
//! - [`validate`]: the tables of a case, each by its own function, and the mooring step;
//! - [`sea`]: the sea of `[waves]`; [`platform`]: the floating system of a coupled case;
//! - [`motion`]: prescribed motion, sinusoids or a table;
//! - [`ensemble`]: `[ensemble]` and `[fatigue]`, and the inputs a realization draws;
//! - [`describe`]: what `vfmoor check` prints.

pub mod checks;
pub mod describe;
pub mod ensemble;
pub mod model;
pub mod motion;
pub mod overrides;
pub mod platform;
pub mod sea;
pub mod spec;
pub mod validate;

pub use describe::describe;
pub use ensemble::{validate_ensemble_record, Input, VARY_KEYS};
pub use model::{Case, Coupled, MooringStep};
pub use motion::read_motion_table;
pub use validate::choose_mooring_step;

use crate::backend::{FairleadPath, KinematicsRefresh};
use crate::Error;
use spec::CaseFile;
use std::path::Path;

impl Case {
    /// Whether the fairleads follow the parabolic path (`simulation.fairlead_path`).
    pub fn parabolic_fairleads(&self) -> bool {
        self.spec.simulation.fairlead_path == FairleadPath::Parabolic
    }

    /// When and where the water kinematics reach the line nodes (`simulation.kinematics`).
    pub fn kinematics(&self) -> KinematicsRefresh {
        self.spec.simulation.kinematics
    }

    /// Coupling steps of the whole run: the duration over dt, the last step whole.
    pub fn coupling_steps(&self) -> usize {
        (self.duration / self.dt - 1e-9).ceil() as usize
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
            let at = e.span().map(|s| checks::line_col(text, s.start)).unwrap_or_default();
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
        validate::validate(spec, path)
    }

    /// The floating system of a realization: this case's, with the wave seed `seed` and the
    /// drawn `inputs` applied. The same function resolves `vfmoor run --set waves.seed=SEED`
    /// (with the drawn inputs as `--set`s), so the two give the same realization.
    /// `strip_tables`: precompute the sea at the strips for the host's platform step (a GPU
    /// batch sums it on the device and needs no tables: about 350 KB a realization for LC3).
    pub fn realization(&self, seed: u64, inputs: &[Input], strip_tables: bool) -> Result<Coupled, Error> {
        let mut spec = self.spec.clone();
        if let Some(w) = spec.waves.as_mut() {
            w.seed = seed;
        }
        for x in inputs {
            ensemble::apply_input(&mut spec, &x.key, x.value);
        }
        let waves = sea::sea(&spec, &self.system.env, &self.path)?;
        platform::resolve_coupled(&spec, &self.system.env, &self.path, waves, strip_tables)?.ok_or_else(|| {
            Error::input(
                &self.path,
                "platform",
                "is missing: a realization is of a coupled case",
                "add [platform], e.g. as cases/oc3_lc3.toml",
            )
        })
    }
}
