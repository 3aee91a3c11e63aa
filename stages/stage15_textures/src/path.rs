//! Chapter 15's paths: chapter 13's loop, where a textured surface is diffuse with
//! the albedo its texture has at the hit.

use crate::Scene;
use common::glam::DVec2;
use common::random::PixelRng;
use common::{DVec3, Material, Ray};

use crate::texture::Texture;
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage10_area_light::Lamp;
use stage13_meshes::{above, direct_at, glass, leaves};

use crate::uv::uv;

/// How a path reads a texture's albedo at texture coordinates.
pub type LookUp = fn(&Texture, DVec2) -> DVec3;

/// The light one random path brings back along `ray`: [`path`] with textures
/// looked up as they should be ([`Texture::albedo`]).
pub fn radiance(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    path(scene, ray, rng, epsilon, roulette, Texture::albedo)
}

// ANCHOR: path
/// The light one random path brings back along `ray`: chapter 13's loop, where a
/// textured surface is diffuse, its albedo the texture's at the hit's texture
/// coordinates ([`uv`]), read by `look_up`. Without textures in the scene it draws
/// the same random numbers as chapter 13's loop, and gives its light exactly.
pub fn path(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
    look_up: LookUp,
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
        let (normal, lift) = (hit.normal, above(&hit, epsilon));
        let diffuse = match *hit.material {
            Material::Diffuse { albedo } => Some(albedo),
            Material::Textured { texture } => {
                Some(look_up(&scene.textures[texture], uv(scene, &hit)))
            }
            _ => None,
        };
        ray = match (diffuse, *hit.material) {
            (Some(albedo), _) => {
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
                let direction = cosine_direction(normal, rng);
                if !leaves(&hit, direction, true) {
                    return radiance; // into the triangle's plane: no light
                }
                Ray::new(lift, direction)
            }
            // No bounce left for a mirror or glass.
            _ if bounces_left == 0 => return radiance,
            (None, Material::Mirror) => {
                lamp_counts = true;
                let direction = reflect(ray.direction, normal);
                if !leaves(&hit, direction, true) {
                    return radiance;
                }
                Ray::new(lift, direction)
            }
            (None, Material::Glass { ior }) => {
                lamp_counts = true;
                let Some(next) = glass(&ray, &hit, ior, epsilon, rng) else {
                    return radiance;
                };
                next
            }
            // Not shaded here: `Stage::shades` refuses such scenes first.
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: path
