//! What fixes an ensemble's realizations: the plan that shards and resumed runs must agree on,
//! and the one function that gives realization i its seed, its drawn inputs and its sea.
//!
//! Realization i of a case is fixed by the case and i alone: its wave seed is the i-th output of
//! SplitMix64 seeded with the case's `waves.seed` (shifted right by one bit, so that it is a TOML
//! integer), and its `[[ensemble.vary]]` inputs are drawn from ChaCha8 seeded with that seed,
//! stream 1 (the wave phases use stream 0). So realization 17 is the same alone, in a batch of 64,
//! or in shard 3 of 10, and `vfmoor run CASE --set waves.seed=SEED` with the seed of
//! `realizations.csv` (and the drawn inputs) replays it.

use crate::case::spec::{FatigueSpec, VarySpec};
use crate::case::{Case, Coupled, Input};
use crate::motion::Motion;
use crate::stats::fatigue::TnCurve;
use crate::waves::Waves;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The i-th output (from 0) of SplitMix64 seeded with `base`, shifted right by one bit.
pub fn realization_seed(base: u64, i: usize) -> u64 {
    let mut z = base.wrapping_add((i as u64).wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) >> 1
}

/// The `[[ensemble.vary]]` inputs of the realization with wave seed `seed`.
pub fn draw_inputs(vary: &[VarySpec], seed: u64) -> Vec<Input> {
    use rand_chacha::rand_core::{RngCore, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    vary.iter()
        .map(|v| {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            let value = match (&v.uniform, &v.values) {
                (Some([lo, hi]), _) => lo + u * (hi - lo),
                (None, Some(list)) => list[((u * list.len() as f64) as usize).min(list.len() - 1)],
                (None, None) => f64::NAN,
            };
            Input {
                key: v.key.clone(),
                value,
            }
        })
        .collect()
}

/// What fixes an ensemble's realizations: shards and resumed runs must agree on all of it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Plan {
    pub case: String,
    /// FNV-1a 64 of the case file's text.
    pub case_fingerprint: String,
    pub sets: Vec<String>,
    pub base_seed: u64,
    pub duration: f64,
    pub dt: f64,
    pub output_dt: f64,
    pub stats_from: f64,
    pub window: f64,
    pub vary: Vec<VarySpec>,
    pub fatigue: FatigueSpec,
    /// The JONSWAP Hs every realization has (none when it is varied or the sea is not JONSWAP).
    pub hs_target: Option<f64>,
    /// The nominal diameter of each line of the case (its top section's) [m], and where it came
    /// from.
    pub nominal_diameters: Vec<f64>,
    pub nominal_diameter_sources: Vec<String>,
    /// Realizations first..first + count - 1.
    pub first: usize,
    pub count: usize,
    /// The design check (`[design]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design: Option<super::design::DesignPlan>,
}

impl Plan {
    /// The first field (other than the realization range) in which two plans differ.
    pub fn differs(&self, other: &Plan) -> Option<&'static str> {
        let checks: [(&'static str, bool); 10] = [
            (
                "case_fingerprint (the case file's text)",
                self.case_fingerprint == other.case_fingerprint,
            ),
            ("sets (--set overrides)", self.sets == other.sets),
            ("base_seed", self.base_seed == other.base_seed),
            ("duration", self.duration == other.duration),
            ("dt", self.dt == other.dt),
            ("output_dt", self.output_dt == other.output_dt),
            ("stats_from", self.stats_from == other.stats_from),
            ("window", self.window == other.window),
            ("vary", self.vary == other.vary),
            (
                "fatigue",
                self.fatigue == other.fatigue && self.nominal_diameters == other.nominal_diameters,
            ),
        ];
        checks.iter().find(|(_, same)| !same).map(|(n, _)| *n)
    }
}

fn fnv1a(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// A case prepared for ensembles.
pub struct Ensemble {
    pub base: Case,
    pub plan: Plan,
    /// The T-N curve of each line.
    pub curves: Vec<TnCurve>,
}

/// One realization to run: its index, seed, drawn inputs, and its platform and sea.
pub struct Member {
    pub index: usize,
    pub seed: u64,
    pub inputs: Vec<Input>,
    pub floating: Floating,
}

/// A realization's platform in its sea: coupled, or following a prescribed motion (RAO-driven:
/// its own motion in its own sea). One per realization, made once: its size is nothing against
/// the run it starts.
#[allow(clippy::large_enum_variant)]
pub enum Floating {
    Coupled(Coupled),
    Prescribed { motion: Motion, waves: Waves },
}

impl Floating {
    /// The realization's sea.
    pub fn waves(&self) -> &Waves {
        match self {
            Floating::Coupled(cp) => &cp.waves,
            Floating::Prescribed { waves, .. } => waves,
        }
    }
}

impl Ensemble {
    /// Reads the case (with `--set` overrides); it must be a coupled case.
    pub fn load(path: &Path, sets: &[String]) -> Result<Ensemble, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let base = Case::from_str(&text, path, sets)?;
        refuse_seas_that_cannot_vary(&base, path)?;
        let spec = &base.spec;
        crate::case::validate_ensemble_record(spec, path)?;
        let stats_from = spec.ensemble.stats_from;
        let window = spec.ensemble.window.unwrap_or(spec.simulation.duration - stats_from);
        // Per line of the case: the tension channels and fatigue follow its end B, so its top
        // section's type.
        let sys = &base.system;
        let (diameters, sources): (Vec<f64>, Vec<String>) = sys
            .legs
            .iter()
            .map(|g| &sys.lines[g.last()])
            .map(|p| {
                let t = spec.line_types.iter().find(|t| t.name == p.type_name);
                match (t.and_then(|t| t.nominal_diameter), spec.fatigue.nominal_diameter) {
                    (Some(d), _) => (d, format!("line_types \"{}\" nominal_diameter", p.type_name)),
                    (None, Some(d)) => (d, "fatigue.nominal_diameter".to_string()),
                    (None, None) => {
                        let m = p.mass_per_length;
                        (
                            (m / 19.9e3).sqrt(),
                            format!("{m} kg/m by the studless-chain mass 19.9e3 d^2 kg/m"),
                        )
                    }
                }
            })
            .unzip();
        let f = &spec.fatigue;
        let plan = Plan {
            case: path.display().to_string(),
            case_fingerprint: fnv1a(&text),
            sets: sets.to_vec(),
            base_seed: spec.waves.as_ref().map(|w| w.seed).unwrap_or(0),
            duration: spec.simulation.duration,
            dt: spec.simulation.dt,
            output_dt: spec.simulation.output_dt,
            stats_from,
            window,
            vary: spec.ensemble.vary.clone(),
            fatigue: f.clone(),
            hs_target: spec
                .waves
                .as_ref()
                .filter(|w| w.kind == "jonswap" && !spec.ensemble.vary.iter().any(|v| v.key == "waves.hs"))
                .and_then(|w| w.hs),
            nominal_diameters: diameters.clone(),
            nominal_diameter_sources: sources,
            first: 0,
            count: 0,
            design: super::design::plan(spec, &base.system, path)?,
        };
        let curves = diameters
            .iter()
            .map(|&d| TnCurve {
                a_d: f.a_d,
                m: f.m,
                nominal_diameter: d,
            })
            .collect();
        Ok(Ensemble { base, plan, curves })
    }

    /// Realization `i`: its wave seed, drawn inputs, and its platform in its own sea, from
    /// [`Case::realization`] (which `vfmoor run --set waves.seed=SEED` replays); with the host's
    /// strip tables where `strip_tables` (the CPU path; a GPU batch sums the strips itself).
    pub fn member(&self, i: usize, strip_tables: bool) -> Result<Member, Error> {
        let seed = realization_seed(self.plan.base_seed, i);
        let inputs = draw_inputs(&self.plan.vary, seed);
        let floating = if self.base.coupled.is_some() {
            Floating::Coupled(self.base.realization(seed, &inputs, strip_tables)?)
        } else {
            let (waves, motion) = self.base.prescribed_realization(seed, &inputs)?;
            Floating::Prescribed { motion, waves }
        };
        Ok(Member {
            index: i,
            seed,
            inputs,
            floating,
        })
    }
}

/// Refuses a prescribed-motion ensemble whose realizations could not differ (no random sea) or
/// would not start from the one static state they share (RAO-driven motion in an unramped sea
/// starts each at its own wave offset, with a jump in velocity).
fn refuse_seas_that_cannot_vary(base: &Case, path: &Path) -> Result<(), Error> {
    let random = base.spec.waves.as_ref().is_some_and(|w| w.kind == "jonswap");
    if base.coupled.is_none() && !random {
        return Err(Error::input(
            path,
            "waves",
            "is missing or not random: an ensemble of a prescribed motion draws one JONSWAP sea per realization",
            "add [waves] with kind = \"jonswap\" (and [motion] kind = \"rao\" for the decoupled analysis, \
             or [platform] for a coupled one, as cases/oc3_lc3.toml)",
        ));
    }
    if base.coupled.is_none()
        && matches!(base.motion, Motion::Rao(_))
        && base.sea.ramp <= 0.0
        && !base.sea.components.is_empty()
    {
        return Err(Error::input(
            path,
            "waves.ramp",
            "is 0 for an ensemble of RAO-driven motion: each realization would start at its own wave offset, \
             its velocity jumping, from the static state they share",
            "set waves.ramp, e.g. 20 (s), so every realization starts at rest at the mean offset",
        ));
    }
    Ok(())
}
