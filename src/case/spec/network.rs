//! `[[points]]` and the network forms of `[[lines]]` (`from`/`to`, `sections`).

use crate::line::network::PointKind;
use serde::{Deserialize, Serialize};

/// `[[points]]`: a point that line ends attach to.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    /// Name that `lines[].from` and `lines[].to` refer to. Required.
    pub name: String,
    /// "fixed" (an anchor), "fairlead" (moves with the platform) or "free". Required.
    pub kind: PointKind,
    /// [m]: global for a fixed point, platform body frame for a fairlead, the initial guess for a
    /// free point. Required.
    pub position: [f64; 3],
    /// Dry mass [kg]. Default 0.
    #[serde(default)]
    pub mass: f64,
    /// Displaced volume [m^3]: buoyancy rho g V and added mass ca rho V. Default 0.
    #[serde(default)]
    pub volume: f64,
    /// Drag area Cd A [m^2] on the relative velocity. Default 0.
    #[serde(default)]
    pub cd_area: f64,
    /// Added-mass coefficient on the volume [-]. Default 0.
    #[serde(default)]
    pub ca: f64,
    /// Contact area on the seabed [m^2] (the attached line ends add their own). Default 0.
    #[serde(default)]
    pub seabed_area: f64,
    /// Vertical extent [m] over which the volume is spread, centred on the point, for the
    /// surface (a surface buoy floats at the draught that balances it). Default 0: a point.
    #[serde(default)]
    pub height: f64,
}

/// One section of `lines[].sections`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    /// Name of a `[[line_types]]` entry. Required.
    #[serde(rename = "type")]
    pub line_type: String,
    /// Unstretched length [m]. Required.
    pub length: f64,
    /// Number of elements (at least 1). Default 20.
    #[serde(default)]
    pub segments: Option<i64>,
}
