//! The lamp found by chance: paths without shadow rays, lit only when a bounce
//! happens to meet the lamp. The same image on average as
//! [`radiance`](crate::radiance), far noisier: the chapter's check that next-event
//! estimation counts the lamp's light once, no more, no less.

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage6_refraction::through_glass;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::Scene;

use crate::lamp::Lamp;

// ANCHOR: by_chance
/// The light one random path brings back along `ray` when the lamp's light is
/// gathered only by meeting the lamp. The direct light at a diffuse hit is what its
/// next ray finds, so the last diffuse hit still sends one ray, to look for the
/// lamp: the path gathers light that has bounced as many times as
/// [`radiance`](crate::radiance)'s. A point light, which no ray meets, gives black.
pub fn radiance_by_chance(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    let Some(lamp) = Lamp::of(&scene.light) else {
        return DVec3::ZERO;
    };
    let mut weight = DVec3::ONE;
    let mut ray = ray;
    let mut bounces_left = scene.bounces;
    loop {
        let hit = scene.hit(&ray);
        if lamp.met_first(&ray, hit.map(|hit| hit.t)) {
            return weight * lamp.radiance; // found by chance
        }
        let Some(hit) = hit else {
            return DVec3::ZERO;
        };
        let (point, normal) = (hit.point, hit.normal);
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                weight *= albedo;
                if bounces_left > 0
                    && roulette
                    && !survives(&mut weight, albedo, rng)
                {
                    return DVec3::ZERO;
                }
                let next = Ray::new(
                    point + epsilon * normal,
                    cosine_direction(normal, rng),
                );
                if bounces_left == 0 {
                    // The last diffuse hit: its direct light is whatever its next
                    // ray finds.
                    let found = scene.hit(&next);
                    let lit = lamp.met_first(&next, found.map(|hit| hit.t));
                    return if lit {
                        weight * lamp.radiance
                    } else {
                        DVec3::ZERO
                    };
                }
                next
            }
            _ if bounces_left == 0 => return DVec3::ZERO,
            Material::Mirror => {
                Ray::new(point + epsilon * normal, reflect(ray.direction, normal))
            }
            Material::Glass { ior } => through_glass(&ray, &hit, ior, epsilon),
            _ => return DVec3::ZERO,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: by_chance
