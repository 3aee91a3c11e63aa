//! A scene: a camera, a light, spheres, and how the image is made of them
//! (chapter 1's, which later chapters build on).

use crate::camera::Camera;
use crate::hit::Hit;
use crate::light::PointLight;
use crate::ray::Ray;
use crate::rays;
use crate::sphere::Sphere;
use crate::spheres::Spheres;

// ANCHOR: scene
/// Chapter 1's scene of spheres, at the heart of every later chapter's scene
/// (chapter 2's finds the closest hit in it). A scene read from a JSON file
/// (`--scene`) gives one; `--describe` prints it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Where the image is seen from.
    pub camera: Camera,
    /// The one light.
    pub light: PointLight,
    /// Every object of the scene, in order. It reads as a slice of spheres,
    /// `&[Sphere]`.
    pub spheres: Spheres,
    /// How many times a path may bounce off a mirror, through glass or (chapter 8)
    /// off a diffuse surface after the camera ray. Stages 1 to 4 trace no bounces
    /// and ignore it.
    pub bounces: u32,
    /// The display's gamma: pixel values are encoded with the power `1 / gamma`. 1
    /// means the linear values are written as they are (stages 1 to 6); chapter 7
    /// sets 2.2.
    pub gamma: f64,
}
// ANCHOR_END: scene

impl Scene {
    // ANCHOR: new
    /// A scene of spheres seen by `camera` and lit by `light`, with no bounces and
    /// no display encoding (gamma 1): what chapters 1 to 4 render. Later chapters
    /// change the rest.
    pub fn new(camera: Camera, light: PointLight, spheres: Vec<Sphere>) -> Self {
        Scene {
            camera,
            light,
            spheres: spheres.into(),
            bounces: 0,
            gamma: 1.0,
        }
    }
    // ANCHOR_END: new

    // ANCHOR: hit
    /// The surface the ray meets, if any ([`first_hit`](Self::first_hit)). Each
    /// call is counted, for the rays per second a stage prints.
    pub fn hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        rays::count();
        self.first_hit(ray)
    }
    // ANCHOR_END: hit

    // ANCHOR: first_hit
    /// The spheres tested in their order, the first one the ray meets taken.
    /// Chapter 1's scene has one sphere, so that is the one in front; with several
    /// (chapter 2) a sphere later in the list may be nearer, and chapter 2's scene
    /// takes the closest instead.
    pub fn first_hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        self.spheres.iter().enumerate().find_map(|(index, sphere)| {
            let t = sphere.intersect(ray)?;
            Some(Hit::on_sphere(ray, t, index, sphere))
        })
    }
    // ANCHOR_END: first_hit

    // ANCHOR: blocked
    /// Whether anything lies on the ray closer than `distance`: the question a
    /// shadow ray asks, answered as soon as one sphere is found there. Counted as a
    /// ray.
    pub fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.any_closer(ray, distance)
    }
    // ANCHOR_END: blocked

    /// Whether a sphere lies on the ray closer than `distance`, without counting
    /// the ray: [`blocked`](Self::blocked)'s question, for a later chapter's scene
    /// that asks its own objects too.
    pub fn any_closer(&self, ray: &Ray, distance: f64) -> bool {
        let sphere =
            |sphere: &Sphere| sphere.intersect(ray).is_some_and(|t| t < distance);
        self.spheres.iter().any(sphere)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::Material;
    use glam::DVec3;

    fn scene(spheres: Vec<Sphere>) -> Scene {
        let light = PointLight::new(DVec3::ZERO, 1.0);
        Scene::new(Camera::course(), light, spheres)
    }

    fn ball(name: &str, z: f64, radius: f64) -> Sphere {
        Sphere::new(name, DVec3::new(0.0, 0.0, z), radius, Material::Mirror)
    }

    #[test]
    fn the_first_sphere_of_the_list_that_the_ray_meets_is_hit() {
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        let alone = scene(vec![ball("near", -10.0, 2.0)]);
        let hit = alone.hit(&ray).unwrap();
        assert_eq!(hit.name, "near");
        assert!((hit.t - 8.0).abs() < 1e-12);
        assert_eq!(hit.normal, DVec3::Z);
        assert!(hit.outside);
        let behind = scene(vec![ball("far", -30.0, 2.0), ball("near", -10.0, 2.0)]);
        assert_eq!(behind.hit(&ray).unwrap().name, "far");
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
}
