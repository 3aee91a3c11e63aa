//! The point light of the course.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A point light that sends `intensity` watts equally in every direction, so that a surface at
/// distance `d`, facing it, receives the irradiance `intensity / (4 pi d^2)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLight {
    /// Where the light is.
    pub position: DVec3,
    /// Its power `I`. Also the exposure of the image: brighter light, brighter pixels.
    pub intensity: f64,
}
