//! Where a ray meets the scene.

use glam::DVec3;

use crate::material::Material;
use crate::ray::Ray;
use crate::sphere::Sphere;

// ANCHOR: hit
/// The first surface a ray meets: where, which way the surface faces there, and
/// what it is.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// Distance along the ray.
    pub t: f64,
    /// The point hit.
    pub point: DVec3,
    /// Unit normal of the surface on the side the ray came from, so
    /// `<ray direction, normal> < 0`.
    pub normal: DVec3,
    /// True when the ray arrived from outside the object (the normal is then its
    /// outward normal), false when it hit the surface from within.
    pub outside: bool,
    /// What the surface does with light.
    pub material: &'a Material,
    /// The object's name in the scene ("floor", "mirror").
    pub name: &'a str,
    /// The object's place in the scene's list of spheres.
    pub index: usize,
}
// ANCHOR_END: hit

impl<'a> Hit<'a> {
    // ANCHOR: on_sphere
    /// The hit of `ray` on `sphere` (number `index` of the scene) at distance `t`.
    pub fn on_sphere(ray: &Ray, t: f64, index: usize, sphere: &'a Sphere) -> Self {
        let point = ray.at(t);
        let outward = sphere.normal(point);
        // Arriving from outside, the ray goes against the outward normal.
        let outside = outward.dot(ray.direction) < 0.0;
        let normal = if outside { outward } else { -outward };
        Hit {
            t,
            point,
            normal,
            outside,
            material: &sphere.material,
            name: &sphere.name,
            index,
        }
    }
    // ANCHOR_END: on_sphere
}
