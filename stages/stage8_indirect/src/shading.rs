//! Shading of chapter 8: direct and indirect light, mirrors and glass.

use common::random::PixelRng;
use common::{DVec3, Material, Ray, Scene};
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::refract;

use crate::sampling::cosine_direction;

/// What a path needs besides the scene: its random numbers and its options.
pub struct Path<'a> {
    /// The pixel's random stream.
    pub rng: &'a mut PixelRng,
    /// How far from the surface secondary rays start.
    pub epsilon: f64,
    /// Whether paths may end at random at diffuse bounces (Russian roulette).
    pub roulette: bool,
}

// ANCHOR: radiance
/// One Monte Carlo estimate of the radiance towards the ray's origin. At a diffuse surface: the
/// direct light, plus the albedo times the radiance from one direction drawn with density
/// `cos / pi`. (The estimator of the bounce integral is `f L cos / p = (albedo / pi) L cos /
/// (cos / pi) = albedo L`.) Mirrors and glass as in chapter 6.
pub fn radiance(scene: &Scene, ray: &Ray, bounces_left: u32, path: &mut Path) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO;
    };
    let epsilon = path.epsilon;
    match hit.sphere.material {
        Material::Diffuse { albedo } => {
            let direct = direct_light(scene, &hit, albedo, epsilon);
            if bounces_left == 0 {
                return direct;
            }
            let mut weight = albedo;
            if path.roulette {
                // Go on with probability `survival`, and count the survivors 1 / survival
                // times over: on average the same light, for fewer rays.
                let survival = albedo.max_element();
                if path.rng.uniform() >= survival {
                    return direct;
                }
                weight /= survival;
            }
            let direction = cosine_direction(hit.normal, path.rng);
            let bounce = Ray::new(hit.point + epsilon * hit.normal, direction);
            direct + weight * radiance(scene, &bounce, bounces_left - 1, path)
        }
        _ if bounces_left == 0 => DVec3::ZERO, // no bounce left: the path brings back no light
        Material::Mirror => {
            let direction = reflect(ray.direction, hit.normal);
            let reflected = Ray::new(hit.point + epsilon * hit.normal, direction);
            radiance(scene, &reflected, bounces_left - 1, path)
        }
        Material::Glass { ior } => {
            let eta = if hit.outside { 1.0 / ior } else { ior };
            let (point, normal) = (hit.point, hit.normal);
            let next = match refract(ray.direction, normal, eta) {
                Some(direction) => Ray::new(point - epsilon * normal, direction),
                None => Ray::new(point + epsilon * normal, reflect(ray.direction, normal)),
            };
            radiance(scene, &next, bounces_left - 1, path)
        }
    }
}
// ANCHOR_END: radiance
