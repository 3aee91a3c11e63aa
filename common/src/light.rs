//! The light of the course: a point, or (from chapter 10) a glowing ball.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A point light that sends the power `power` (watts, in the scene's units) equally
/// in every direction, so that a surface at distance `d`, facing it, receives the
/// irradiance `power / (4 pi d^2)`.
///
/// The report calls this number `I`. In radiometry, *intensity* is power per
/// steradian, which for this light is `power / (4 pi)`; the name here is the one
/// pbrt and Mitsuba would use.
///
/// With a `radius` greater than zero it is a spherical lamp instead (chapter 10): a
/// ball whose surface glows evenly, with the radiance `power / (4 pi^2 radius^2)`,
/// and which rays can hit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLight {
    /// Where the light is: the centre of the lamp.
    pub position: DVec3,
    /// Its power, the report's `I`. Also the exposure of the image: more power,
    /// brighter pixels.
    pub power: f64,
    /// The lamp's radius; 0 (the default, left out of scene files) for a point
    /// light. Only chapter 10 and later render a lamp with a size.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub radius: f64,
}

impl PointLight {
    /// A point light of the given power at `position` (its radius 0).
    pub fn new(position: DVec3, power: f64) -> Self {
        PointLight {
            position,
            power,
            radius: 0.0,
        }
    }

    /// Whether the light has a size: a spherical lamp rather than a point.
    pub fn is_lamp(&self) -> bool {
        self.radius > 0.0
    }
}

/// Whether a number is zero, for fields left out of scene files when they are.
pub(crate) fn is_zero(value: &f64) -> bool {
    *value == 0.0
}
