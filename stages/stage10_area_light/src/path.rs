//! Chapter 10's paths: chapter 8's loop, lit by a lamp that rays can meet.

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage6_refraction::through_glass;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::Scene;

use crate::direct::direct_at;
use crate::lamp::Lamp;

// ANCHOR: radiance
/// The light one random path brings back along `ray`, as in chapter 8, with the
/// scene's light a lamp when it has a radius. At each diffuse hit the lamp's direct
/// light is estimated with a shadow ray (next-event estimation). A ray that meets
/// the lamp adds its radiance when it comes from the camera, a mirror or glass;
/// after a diffuse bounce it adds nothing, since the direct light at that bounce
/// already counted the lamp. With a point light this is chapter 8's loop exactly.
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
            Material::Glass { ior } => {
                lamp_counts = true;
                through_glass(&ray, &hit, ior, epsilon)
            }
            // Not shaded here: `Stage::shades` refuses such scenes first.
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: radiance
