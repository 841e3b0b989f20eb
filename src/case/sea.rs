//! The sea of a case, `[waves]`: still water, a regular wave or a JONSWAP sea, with the current.
//! The lines of every run see it, prescribed-motion runs included, and so does a platform.

use super::checks::{non_negative, positive};
use super::spec::{CaseFile, WavesSpec};
use crate::line::Environment;
use crate::waves::Waves;
use crate::Error;
use std::path::Path;

/// The case's sea: `[waves]`, or still water with the current without it.
pub fn sea(spec: &CaseFile, env: &Environment, file: &Path) -> Result<Waves, Error> {
    match &spec.waves {
        None => Ok(Waves::still(env.depth, env.current)),
        Some(w) => waves(w, env, file),
    }
}

/// The sea of `[waves]`: still water, a regular wave or a JONSWAP sea, with the current.
pub fn waves(w: &WavesSpec, env: &Environment, file: &Path) -> Result<Waves, Error> {
    let current = env.current;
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
    non_negative(file, "waves.ramp", w.ramp, "ramp time in s (0 for none)")?;
    if !w.direction.is_finite() {
        return Err(Error::input(
            file,
            "waves.direction",
            format!("= {} is not a direction", w.direction),
            "give the heading in degrees from +x",
        ));
    }
    match w.kind.as_str() {
        "still" => Ok(Waves::still(env.depth, current)),
        "regular" => Ok(Waves::regular(
            need(w.height, "height", "wave height in m")?,
            need(w.period, "period", "wave period in s")?,
            w.direction,
            env.depth,
            env.gravity,
            w.ramp,
            current,
        )),
        "jonswap" => {
            positive(
                file,
                "waves.gamma",
                w.gamma,
                "peak enhancement factor, e.g. 3.3 (1 is Pierson-Moskowitz)",
            )?;
            if w.components == 0 {
                return Err(Error::input(
                    file,
                    "waves.components",
                    "= 0",
                    "use 100 or more components",
                ));
            }
            Ok(Waves::jonswap(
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
            ))
        }
        k => Err(Error::input(
            file,
            "waves.kind",
            format!("\"{k}\" is not a wave kind"),
            "use \"still\", \"regular\" or \"jonswap\"",
        )),
    }
}
