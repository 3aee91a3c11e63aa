//! Where a ray meets the scene.

use glam::DVec3;

use crate::sphere::Sphere;

/// The first surface a ray meets.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// Distance along the ray.
    pub t: f64,
    /// The point hit.
    pub point: DVec3,
    /// Unit normal of the surface on the side the ray came from, so `<ray direction, normal> < 0`.
    /// For a ray arriving from outside the sphere this is the outward normal.
    pub normal: DVec3,
    /// True when the ray arrived from outside the sphere, false when it hit the sphere from within.
    pub outside: bool,
    /// The sphere hit, with its material.
    pub sphere: &'a Sphere,
}
