//! A scene: a camera, a light, spheres, and how the image is made of them.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::hit::Hit;
use crate::light::PointLight;
use crate::ray::Ray;
use crate::rays;
use crate::spheres::Spheres;

/// Everything a stage renders. The built-in scene of each chapter is one of these, and so is a
/// scene read from a JSON file (`--scene`); `--describe` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Where the image is seen from.
    pub camera: Camera,
    /// The one light.
    pub light: PointLight,
    /// Every object of the scene.
    pub spheres: Spheres,
    /// How many times a path may bounce off a mirror, through glass or (chapter 8) off a diffuse
    /// surface after the camera ray. Stages 1 to 4 trace no bounces and ignore it.
    pub bounces: u32,
    /// The display's gamma: pixel values are encoded with the power `1 / gamma`. 1 means the
    /// linear values are written as they are (stages 1 to 6); chapter 7 sets 2.2.
    pub gamma: f64,
}

impl Scene {
    // ANCHOR: hit
    /// The first surface the ray meets, if any: of all the spheres it hits, the closest wins.
    pub fn hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        rays::count();
        let (index, t) = self.spheres.closest(ray)?;
        Some(self.hit_at(ray, index, t))
    }
    // ANCHOR_END: hit

    /// The hit of `ray` on sphere `index` at distance `t`, as [`Spheres::closest`] or
    /// [`Spheres::closest_of_four`] found them.
    pub fn hit_at(&self, ray: &Ray, index: usize, t: f64) -> Hit<'_> {
        let sphere = &self.spheres[index];
        let point = ray.at(t);
        let outward = self.spheres.outward_normal(index, point);
        let outside = outward.dot(ray.direction) < 0.0;
        let normal = if outside { outward } else { -outward };
        Hit {
            t,
            point,
            normal,
            outside,
            sphere,
        }
    }

    /// Whether something lies on the ray closer than `distance`.
    pub fn blocks(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.spheres.any_closer_than(ray, distance)
    }

    // ANCHOR: shadowed
    /// Whether something lies between `point` and the light: the question a shadow ray from
    /// `point` asks.
    pub fn shadowed(&self, point: DVec3) -> bool {
        rays::count();
        self.spheres.any_between(self.light.position, point)
    }
    // ANCHOR_END: shadowed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::Material;
    use crate::sphere::Sphere;

    fn scene(spheres: Vec<Sphere>) -> Scene {
        Scene {
            camera: Camera::course(),
            light: PointLight {
                position: DVec3::ZERO,
                power: 1.0,
            },
            spheres: spheres.into(),
            bounces: 0,
            gamma: 1.0,
        }
    }

    fn ball(name: &str, z: f64, radius: f64) -> Sphere {
        Sphere::new(name, DVec3::new(0.0, 0.0, z), radius, Material::Mirror)
    }

    #[test]
    fn the_closest_of_several_hits_wins_whatever_their_order() {
        let spheres = vec![
            ball("far", -30.0, 2.0),
            ball("near", -10.0, 2.0),
            ball("mid", -20.0, 2.0),
        ];
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        for rotation in 0..spheres.len() {
            let mut order = spheres.clone();
            order.rotate_left(rotation);
            let scene = scene(order);
            let hit = scene.hit(&ray).unwrap();
            assert_eq!(hit.sphere.name, "near");
            assert!((hit.t - 8.0).abs() < 1e-12);
            assert_eq!(hit.normal, DVec3::Z);
            assert!(hit.outside);
        }
    }

    #[test]
    fn nothing_is_hit_when_every_sphere_is_missed() {
        let scene = scene(vec![ball("a", -10.0, 1.0), ball("b", 10.0, 1.0)]);
        assert!(scene.hit(&Ray::new(DVec3::ZERO, DVec3::X)).is_none());
    }

    #[test]
    fn from_inside_a_sphere_the_normal_faces_the_ray() {
        let scene = scene(vec![ball("room", 0.0, 100.0)]);
        let hit = scene.hit(&Ray::new(DVec3::ZERO, DVec3::NEG_Z)).unwrap();
        assert!(!hit.outside);
        assert_eq!(hit.normal, DVec3::Z);
        assert!((hit.point - DVec3::new(0.0, 0.0, -100.0)).length() < 1e-12);
    }

    #[test]
    fn only_what_lies_before_the_distance_blocks() {
        let scene = scene(vec![ball("wall", -10.0, 1.0)]);
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        assert!(scene.blocks(&ray, 20.0));
        assert!(!scene.blocks(&ray, 8.5));
    }
}
