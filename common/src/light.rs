//! The point light of the course.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A point light that sends the power `power` (watts, in the scene's units) equally
/// in every direction, so that a surface at distance `d`, facing it, receives the
/// irradiance `power / (4 pi d^2)`.
///
/// The report calls this number `I`. In radiometry, *intensity* is power per
/// steradian, which for this light is `power / (4 pi)`; the name here is the one
/// pbrt and Mitsuba would use.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLight {
    /// Where the light is.
    pub position: DVec3,
    /// Its power, the report's `I`. Also the exposure of the image: more power,
    /// brighter pixels.
    pub power: f64,
}
