//! Chapter 2's scene: chapter 1's spheres, of which a ray sees the closest.

use std::ops::{Deref, DerefMut};

use common::{Hit, Ray, rays};

// ANCHOR: scene_type
/// What chapters 2 to 8 render: chapter 1's scene of spheres, whose hit is now the
/// closest of the spheres the ray meets. Everything else of chapter 1's scene reads
/// as before (`scene.light`, `scene.spheres`): Rust's `Deref` turns `scene.light`
/// into `scene.earlier.light`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Chapter 1's scene: the camera, the light, the spheres, the bounces and the
    /// gamma.
    pub earlier: common::Scene,
}
// ANCHOR_END: scene_type

impl Deref for Scene {
    type Target = common::Scene;

    fn deref(&self) -> &common::Scene {
        &self.earlier
    }
}

impl DerefMut for Scene {
    fn deref_mut(&mut self) -> &mut common::Scene {
        &mut self.earlier
    }
}

impl From<common::Scene> for Scene {
    fn from(earlier: common::Scene) -> Self {
        Scene { earlier }
    }
}

impl Scene {
    // ANCHOR: hit
    /// The first surface the ray meets, if any ([`closest_hit`](Self::closest_hit)).
    /// Each call is counted, for the rays per second a stage prints.
    pub fn hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        rays::count();
        self.closest_hit(ray)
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::{Camera, DVec3, Material, PointLight, Sphere};

    fn scene(spheres: Vec<Sphere>) -> Scene {
        let light = PointLight::new(DVec3::ZERO, 1.0);
        common::Scene::new(Camera::course(), light, spheres).into()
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
}
