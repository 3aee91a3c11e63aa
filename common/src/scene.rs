//! A scene: a camera, a light, spheres, and how the image is made of them.

use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::filter::Filter;
use crate::hit::Hit;
use crate::light::PointLight;
use crate::mesh::Mesh;
use crate::ray::Ray;
use crate::rays;
use crate::sphere::Sphere;
use crate::spheres::Spheres;
use crate::texture::Texture;

// ANCHOR: scene
/// Everything a stage renders. The built-in scene of each chapter is one of these,
/// and so is a scene read from a JSON file (`--scene`); `--describe` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Where the image is seen from.
    pub camera: Camera,
    /// The one light.
    pub light: PointLight,
    /// Every object of the scene, in order. It reads as a slice of spheres,
    /// `&[Sphere]`; it also keeps the packed copy that the fast engine of Appendix
    /// A queries.
    pub spheres: Spheres,
    /// How many times a path may bounce off a mirror, through glass or (chapter 8)
    /// off a diffuse surface after the camera ray. Stages 1 to 4 trace no bounces
    /// and ignore it.
    pub bounces: u32,
    /// The display's gamma: pixel values are encoded with the power `1 / gamma`. 1
    /// means the linear values are written as they are (stages 1 to 6); chapter 7
    /// sets 2.2.
    pub gamma: f64,
    /// How the paths of a pixel are spread over it (chapter 9): through its centre
    /// by default, which is left out of scene files.
    #[serde(default, skip_serializing_if = "Filter::is_centre")]
    pub filter: Filter,
    /// Meshes of triangles (chapter 13), met by rays after the spheres. None by
    /// default, and then left out of scene files.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub meshes: Vec<Mesh>,
    /// The textures that textured materials name by their place in this list
    /// (chapter 15).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub textures: Vec<Texture>,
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
            filter: Filter::Centre,
            meshes: Vec::new(),
            textures: Vec::new(),
        }
    }
    // ANCHOR_END: new

    // ANCHOR: hit
    /// The first surface the ray meets, if any
    /// ([`closest_hit`](Self::closest_hit)). Each call is counted, for the rays per
    /// second a stage prints.
    pub fn hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        rays::count();
        let hit = self.closest_hit(ray);
        if self.meshes.is_empty() {
            return hit;
        }
        self.closer_mesh_hit(ray, hit) // chapter 13
    }
    // ANCHOR_END: hit

    // ANCHOR: closest_hit
    /// The first surface the ray meets: of all the spheres it hits, the closest
    /// wins. Of two spheres hit at exactly the same distance, the first in the list
    /// wins.
    pub fn closest_hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        let mut closest: Option<(usize, f64)> = None;
        for (index, sphere) in self.spheres.iter().enumerate() {
            let Some(t) = sphere.intersect(ray) else {
                continue; // this sphere is not on the ray's way
            };
            if closest.is_none_or(|(_, nearest)| t < nearest) {
                closest = Some((index, t));
            }
        }
        let (index, t) = closest?;
        Some(Hit::on_sphere(ray, t, index, &self.spheres[index]))
    }
    // ANCHOR_END: closest_hit

    // ANCHOR: closer_mesh_hit
    /// The first surface the ray meets, given `hit`, the spheres' answer: a
    /// triangle of a mesh if one is strictly closer, `hit` otherwise. Of two meshes
    /// hit at the same distance, the first in the list wins.
    pub fn closer_mesh_hit<'a>(
        &'a self,
        ray: &Ray,
        hit: Option<Hit<'a>>,
    ) -> Option<Hit<'a>> {
        let mut nearest = hit.map_or(f64::INFINITY, |hit| hit.t);
        let mut closest = None;
        for (index, mesh) in self.meshes.iter().enumerate() {
            if let Some((triangle, at)) = mesh.closest(ray, nearest) {
                nearest = at.t;
                closest = Some((index, triangle, at));
            }
        }
        match closest {
            Some((index, triangle, at)) => Some(Hit::on_triangle(
                ray,
                at,
                index,
                triangle,
                &self.meshes[index],
            )),
            None => hit,
        }
    }
    // ANCHOR_END: closer_mesh_hit

    // ANCHOR: blocked
    /// Whether anything lies on the ray closer than `distance`: the question a
    /// shadow ray asks, answered as soon as one sphere or triangle is found there.
    /// Counted as a ray.
    pub fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        let sphere =
            |sphere: &Sphere| sphere.intersect(ray).is_some_and(|t| t < distance);
        self.spheres.iter().any(sphere)
            || self.meshes.iter().any(|m| m.any_closer(ray, distance))
    }
    // ANCHOR_END: blocked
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
            assert_eq!(hit.name, "near");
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

    fn with_icosphere(spheres: Vec<Sphere>, z: f64) -> Scene {
        let mut scene = scene(spheres);
        let model = crate::mesh::Model::Icosphere { subdivisions: 2 };
        let position = DVec3::new(0.0, 0.0, z);
        let mesh =
            Mesh::new("ball", model, 2.0, position, Material::Mirror).unwrap();
        scene.meshes.push(mesh);
        scene
    }

    #[test]
    fn a_mesh_in_front_of_the_spheres_is_hit_and_one_behind_is_not() {
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        let front = with_icosphere(vec![ball("far", -30.0, 2.0)], -10.0);
        let hit = front.hit(&ray).unwrap();
        assert_eq!(hit.name, "ball");
        assert!(matches!(
            hit.surface,
            crate::hit::Surface::Triangle { mesh: 0, .. }
        ));
        // (0, 0, 1) is a vertex of the icosphere once subdivided (the middle of the
        // edge from (0, -1, phi) to (0, 1, phi)): the ray meets the mesh where it
        // meets the true sphere.
        assert!((hit.t - 8.0).abs() < 1e-12, "t = {}", hit.t);
        assert!(hit.outside && hit.normal.dot(ray.direction) < 0.0);
        assert!(hit.geometric_normal.dot(ray.direction) < 0.0);
        let behind = with_icosphere(vec![ball("near", -5.0, 2.0)], -10.0);
        assert_eq!(behind.hit(&ray).unwrap().name, "near");
    }

    #[test]
    fn a_shadow_ray_is_blocked_by_spheres_and_triangles_before_its_end() {
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        let meshes = with_icosphere(vec![ball("far", -30.0, 2.0)], -10.0);
        assert!(meshes.blocked(&ray, 9.0) && !meshes.blocked(&ray, 7.9));
        let spheres = scene(vec![ball("far", -30.0, 2.0)]);
        assert!(spheres.blocked(&ray, 28.5) && !spheres.blocked(&ray, 27.5));
    }
}
