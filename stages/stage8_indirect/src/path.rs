//! Chapter 8's estimate of a pixel: paths of light followed from the camera, one at
//! a time.

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage2_spheres::Scene;
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::through_glass;

use crate::Stage8;
use crate::roulette::survives;
use crate::sampling::cosine_direction;

// ANCHOR: radiance
/// The light one random path brings back along `ray`. At each diffuse hit the path
/// gathers the direct light there, times its `weight`, the product of the albedos
/// met before; then it goes on in one direction drawn with density `cos / pi`, its
/// weight multiplied by the albedo. (For that density the estimate of the bounce
/// integral is `f L cos / p = albedo L`.) Mirrors and glass send it on as in
/// chapter 6.
pub fn radiance(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    let mut radiance = DVec3::ZERO; // the light gathered so far
    let mut weight = DVec3::ONE; // what the light found next is worth
    let mut ray = ray;
    let mut bounces_left = scene.bounces;
    loop {
        let Some(hit) = scene.hit(&ray) else {
            return radiance; // the path leaves the scene
        };
        let (point, normal) = (hit.point, hit.normal);
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                radiance += weight * direct_light(scene, &hit, albedo, epsilon);
                if bounces_left == 0 {
                    return radiance;
                }
                weight *= albedo;
                if roulette && !survives(&mut weight, albedo, rng) {
                    return radiance;
                }
                Ray::new(point + epsilon * normal, cosine_direction(normal, rng))
            }
            // No bounce left for a mirror or glass.
            _ if bounces_left == 0 => return radiance,
            Material::Mirror => {
                Ray::new(point + epsilon * normal, reflect(ray.direction, normal))
            }
            Material::Glass { ior } => through_glass(&ray, &hit, ior, epsilon),
            // Not shaded here: `Stage::shades` refuses such scenes first.
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: radiance

impl Stage8 {
    // ANCHOR: mean_radiance
    /// The estimate of a pixel whose camera ray is `ray`: the mean of `samples`
    /// paths, each with its own random numbers, drawn from a stream made from the
    /// seed, the pixel and the path's number.
    pub fn mean_radiance(&self, scene: &Scene, ray: Ray, x: u32, y: u32) -> DVec3 {
        let mut sum = DVec3::ZERO;
        for sample in 0..self.samples {
            let mut rng = PixelRng::new(self.seed, x, y, sample);
            sum += radiance(scene, ray, &mut rng, self.epsilon, self.roulette);
        }
        sum / f64::from(self.samples)
    }
    // ANCHOR_END: mean_radiance
}
