//! Chapter 12's paths: chapter 10's loop, with glass that reflects as well as
//! refracts.

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::Scene;
use stage10_area_light::{Lamp, direct_at};

use crate::glass::fresnel_glass;

// ANCHOR: radiance
/// The light one random path brings back along `ray`: chapter 10's loop, where
/// glass reflects or refracts at random with the Fresnel probabilities
/// ([`fresnel_glass`]). Without glass in the scene, this is chapter 10's loop
/// exactly: the random number glass draws is the only new one.
pub fn radiance(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    let lamp = Lamp::of(&scene.light);
    let mut radiance = DVec3::ZERO; // the light gathered so far
    let mut weight = DVec3::ONE; // what the light found next is worth
    let mut ray = ray;
    let mut bounces_left = scene.bounces;
    let mut lamp_counts = true; // whether meeting the lamp adds its light
    loop {
        let hit = scene.hit(&ray);
        if let Some(lamp) = &lamp
            && lamp.met_first(&ray, hit.map(|hit| hit.t))
        {
            if lamp_counts {
                radiance += weight * lamp.radiance;
            }
            return radiance; // the lamp is black: nothing goes on from it
        }
        let Some(hit) = hit else {
            return radiance; // the path leaves the scene
        };
        let (point, normal) = (hit.point, hit.normal);
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                let direct =
                    direct_at(scene, &hit, albedo, lamp.as_ref(), epsilon, rng);
                if let Some(direct) = direct {
                    radiance += weight * direct;
                }
                // Counted by the shadow ray, the lamp must not be added again by
                // the next ray; inside the lamp there was no shadow ray.
                lamp_counts = direct.is_none();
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
            // A mirror or glass may show the lamp: no shadow ray looked that way.
            Material::Mirror => {
                lamp_counts = true;
                Ray::new(point + epsilon * normal, reflect(ray.direction, normal))
            }
            // ANCHOR: glass_arm
            Material::Glass { ior } => {
                lamp_counts = true;
                // Reflected or refracted, at random, with the Fresnel
                // probabilities.
                fresnel_glass(&ray, &hit, ior, epsilon, rng)
            }
            // ANCHOR_END: glass_arm
            // Not shaded here: `Stage::shades` refuses such scenes first.
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: radiance
