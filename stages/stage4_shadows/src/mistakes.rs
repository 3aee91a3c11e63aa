//! Chapter 4's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's listing with one thing wrong. (Its other one,
//! the shadow ray without the offset, is Figure 4 itself: `--epsilon 0`.)

use std::f64::consts::PI;

use clap::ValueEnum;
use common::{DVec3, Hit, Material, Ray};
use stage2_spheres::Scene;

/// A mistake of chapter 4.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The shadow ray sent along P - L, the report's slip: away from the light, so
    /// it finds what lies behind the point instead of what stands between it and
    /// the light
    ReversedShadowRay,
}

impl Mistake {
    /// The radiance along the camera ray `ray` with this mistake made.
    pub fn radiance(self, scene: &Scene, ray: &Ray, epsilon: f64) -> DVec3 {
        let Some(hit) = scene.hit(ray) else {
            return DVec3::ZERO;
        };
        let Material::Diffuse { albedo } = *hit.material else {
            return DVec3::ZERO;
        };
        let light = &scene.light;
        let to_light = light.position - hit.point;
        let d2 = to_light.length_squared();
        let cos = to_light.dot(hit.normal) / d2.sqrt();
        if cos <= 0.0 || !self.light_visible(scene, &hit, epsilon) {
            return DVec3::ZERO;
        }
        albedo * (light.power * cos / (4.0 * PI * PI * d2))
    }

    fn light_visible(self, scene: &Scene, hit: &Hit, epsilon: f64) -> bool {
        match self {
            Mistake::ReversedShadowRay => {
                let origin = hit.point + epsilon * hit.normal;
                let from_light = origin - scene.light.position; // P - L: the wrong way
                let distance = from_light.length();
                let shadow_ray = Ray::new(origin, from_light / distance);
                scene
                    .hit(&shadow_ray)
                    .is_none_or(|blocker| blocker.t >= distance)
            }
        }
    }
}
