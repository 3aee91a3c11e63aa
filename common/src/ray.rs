//! A ray: an origin and a unit direction.

use glam::DVec3;

// ANCHOR: ray
/// A half-line `origin + t * direction`, `t > 0`. The direction is a unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: DVec3,
    /// Where it goes; always of length 1.
    pub direction: DVec3,
}

impl Ray {
    /// A ray from `origin` along `direction`, which must already be a unit vector.
    pub fn new(origin: DVec3, direction: DVec3) -> Self {
        // 1e-6, not tighter: a normal (P - C) / r is a unit vector only to within
        // about (D / r)^2 * 1e-16, D the distance from the ray's origin to the
        // centre, and the scenes' limits allow D / r up to 1e4
        // (`scene_file::MIN_RADIUS_FRACTION`).
        debug_assert!(
            (direction.length_squared() - 1.0).abs() < 1e-6,
            "ray direction must be a unit vector, got {direction}"
        );
        Ray { origin, direction }
    }

    /// The point at distance `t` along the ray.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + t * self.direction
    }
}
// ANCHOR_END: ray
