//! The one shape of the course, and where a ray meets it.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::material::Material;
use crate::ray::Ray;

// ANCHOR: sphere
/// A sphere: a centre, a radius and what its surface is made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    /// A name for people reading the scene ("floor", "mirror"); the renderer
    /// ignores it.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// Centre of the sphere.
    pub center: DVec3,
    /// Radius, greater than zero.
    pub radius: f64,
    /// What the surface does with light.
    pub material: Material,
}
// ANCHOR_END: sphere

impl Sphere {
    /// A sphere with a name, a centre, a radius and a material.
    pub fn new(name: &str, center: DVec3, radius: f64, material: Material) -> Self {
        Sphere {
            name: name.to_string(),
            center,
            radius,
            material,
        }
    }

    // ANCHOR: intersect
    /// Distance along the ray to the nearest point of the sphere in front of the
    /// ray's origin, or `None` if the ray misses it.
    ///
    /// A point `o + t d` is on the sphere when `|o + t d - c|^2 = r^2`. With
    /// `|d| = 1` that is `t^2 + 2 b t + k = 0`, where `b = <d, o - c>` and
    /// `k = |o - c|^2 - r^2`, whose roots are `t = -b -+ sqrt(b^2 - k)`. The
    /// smaller positive root is the hit.
    pub fn intersect(&self, ray: &Ray) -> Option<f64> {
        let oc = ray.origin - self.center;
        let b = ray.direction.dot(oc);
        let k = oc.length_squared() - self.radius * self.radius;
        let discriminant = b * b - k;
        if discriminant < 0.0 {
            return None; // the line passes beside the sphere
        }
        let root = discriminant.sqrt();
        let near = -b - root;
        if near > 0.0 {
            return Some(near); // the ray arrives from outside
        }
        let far = -b + root;
        (far > 0.0).then_some(far) // inside the sphere, or the sphere is behind the ray
    }
    // ANCHOR_END: intersect

    // ANCHOR: normal
    /// The unit normal at `point` of the sphere, pointing outwards: the direction
    /// from the centre to the point, `N = (P - C) / r`.
    pub fn normal(&self, point: DVec3) -> DVec3 {
        (point - self.center) / self.radius
    }
    // ANCHOR_END: normal
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_sphere_at(center: DVec3) -> Sphere {
        Sphere::new("test", center, 1.0, Material::Mirror)
    }

    fn ray(origin: DVec3, direction: DVec3) -> Ray {
        Ray::new(origin, direction.normalize())
    }

    #[test]
    fn a_ray_towards_the_centre_hits_the_near_side() {
        let sphere = unit_sphere_at(DVec3::new(0.0, 0.0, -5.0));
        let t = sphere.intersect(&ray(DVec3::ZERO, DVec3::NEG_Z)).unwrap();
        assert!((t - 4.0).abs() < 1e-12, "t = {t}");
    }

    #[test]
    fn a_ray_beside_the_sphere_misses() {
        let sphere = unit_sphere_at(DVec3::new(0.0, 0.0, -5.0));
        assert_eq!(
            sphere.intersect(&ray(DVec3::new(1.5, 0.0, 0.0), DVec3::NEG_Z)),
            None
        );
        assert_eq!(sphere.intersect(&ray(DVec3::ZERO, DVec3::X)), None);
    }

    #[test]
    fn a_tangent_ray_touches_at_one_point() {
        let sphere = unit_sphere_at(DVec3::new(0.0, 0.0, -5.0));
        let t = sphere
            .intersect(&ray(DVec3::new(1.0, 0.0, 0.0), DVec3::NEG_Z))
            .unwrap();
        assert!((t - 5.0).abs() < 1e-12, "t = {t}");
        let point = DVec3::new(1.0, 0.0, -t);
        assert!(((point - sphere.center).length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn from_inside_the_ray_hits_the_far_side() {
        let sphere = unit_sphere_at(DVec3::ZERO);
        let t = sphere
            .intersect(&ray(DVec3::new(0.0, 0.0, 0.5), DVec3::NEG_Z))
            .unwrap();
        assert!((t - 1.5).abs() < 1e-12, "t = {t}");
    }

    #[test]
    fn the_normal_is_a_unit_vector_away_from_the_centre() {
        let sphere =
            Sphere::new("", DVec3::new(1.0, 2.0, 3.0), 4.0, Material::Mirror);
        assert_eq!(sphere.normal(DVec3::new(1.0, 2.0, 7.0)), DVec3::Z);
        assert_eq!(sphere.normal(DVec3::new(-3.0, 2.0, 3.0)), DVec3::NEG_X);
    }

    #[test]
    fn a_sphere_behind_the_origin_is_not_hit() {
        let sphere = unit_sphere_at(DVec3::new(0.0, 0.0, 5.0));
        assert_eq!(sphere.intersect(&ray(DVec3::ZERO, DVec3::NEG_Z)), None);
    }
}
