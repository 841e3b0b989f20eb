//! `vfmoor offsets`: the offset curve of a case as a table or JSON, and as a PNG.

use crate::case::Case;
use crate::statics::{describe_offsets, offset_curve, parse_range};
use std::path::Path;

/// The curve of `case` at the offsets `surge` (FROM:TO:STEP or a list) [m] along `direction`
/// [deg] from the motion's pose at t = 0: the text to print (JSON with `json`), the PNG drawn
/// into `png` when given.
pub fn offsets(case: &Case, surge: &str, direction: f64, png: Option<&Path>, json: bool) -> Result<String, String> {
    let at = parse_range(surge).map_err(|e| format!("--surge `{surge}`: {e}"))?;
    let base = case.motion.dofs_at(0.0);
    let curve =
        offset_curve(&case.system, base, &case.water, &case.statics, &at, direction).map_err(|e| e.to_string())?;
    if let Some(png) = png {
        crate::plot::plot_offsets(&curve, &case.path.display().to_string(), png).map_err(|e| e.to_string())?;
    }
    if json {
        serde_json::to_string_pretty(&curve)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())
    } else {
        Ok(describe_offsets(&curve))
    }
}
