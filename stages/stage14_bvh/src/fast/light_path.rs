//! One path of chapter 15's loop (chapter 13's, where a surface is diffuse when it
//! has an albedo), advanced a bounce at a time so that several can be followed
//! side by side. Each bounce does what one turn of the chapters' loop does, in the
//! same order, drawing the same random numbers.

use std::f64::consts::PI;

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage10_area_light::{Cone, Lamp};
use stage13_meshes::{Hit, above, leaves};

use super::Surfaces;
use super::queries::Queries;

/// A path: the ray it goes on along (`None` once it has ended), the light it has
/// gathered, and what the light it finds next is worth.
#[derive(Clone, Debug)]
pub struct LightPath {
    /// The ray the path goes on along, or `None` once it has ended.
    pub ray: Option<Ray>,
    /// The light gathered so far.
    pub radiance: DVec3,
    weight: DVec3,
    bounces_left: u32,
    lamp_counts: bool,
    rng: PixelRng,
}

/// What every path of a pixel shares: the scene's queries and surfaces, the lamp,
/// and the offset and roulette of the chapter's paths.
pub struct Along<'q, 'a, S> {
    /// The scene's queries.
    pub queries: &'q Queries<'a>,
    /// How its surfaces reflect.
    pub surfaces: &'q S,
    /// The scene's lamp, if its light has a radius.
    pub lamp: Option<Lamp>,
    /// How far from a surface rays leaving it start.
    pub epsilon: f64,
    /// Whether paths end at random at diffuse bounces.
    pub roulette: bool,
}

impl LightPath {
    /// A path starting along `ray`, with `bounces` bounces and its own random numbers.
    pub fn new(ray: Ray, bounces: u32, rng: PixelRng) -> Self {
        LightPath {
            ray: Some(ray),
            radiance: DVec3::ZERO,
            weight: DVec3::ONE,
            bounces_left: bounces,
            lamp_counts: true,
            rng,
        }
    }

    /// One turn of the loop at `hit`, what the path's ray met first (`None`: it left
    /// the scene): gathers light, and sets the next ray or ends the path.
    pub fn bounce<S: Surfaces>(
        &mut self,
        along: &Along<'_, '_, S>,
        hit: Option<Hit<'_>>,
    ) {
        let Some(ray) = self.ray else { return };
        self.ray = self.next(along, ray, hit);
    }

    fn next<S: Surfaces>(
        &mut self,
        along: &Along<'_, '_, S>,
        ray: Ray,
        hit: Option<Hit<'_>>,
    ) -> Option<Ray> {
        let epsilon = along.epsilon;
        if let Some(lamp) = &along.lamp
            && lamp.met_first(&ray, hit.map(|hit| hit.t))
        {
            if self.lamp_counts {
                self.radiance += self.weight * lamp.radiance;
            }
            return None;
        }
        let hit = hit?;
        let (normal, lift) = (hit.normal, above(&hit, epsilon));
        let next = match (along.surfaces.diffuse_albedo(&hit), *hit.material) {
            (Some(albedo), _) => {
                let direct = match &along.lamp {
                    None => {
                        Some(direct_light(along.queries, &hit, albedo, epsilon))
                    }
                    Some(lamp) => direct_from_lamp(
                        along.queries,
                        &hit,
                        albedo,
                        lamp,
                        epsilon,
                        &mut self.rng,
                    ),
                };
                if let Some(direct) = direct {
                    self.radiance += self.weight * direct;
                }
                self.lamp_counts = direct.is_none();
                if self.bounces_left == 0 {
                    return None;
                }
                self.weight *= albedo;
                if along.roulette
                    && !survives(&mut self.weight, albedo, &mut self.rng)
                {
                    return None;
                }
                let direction = cosine_direction(normal, &mut self.rng);
                if !leaves(&hit, direction, true) {
                    return None;
                }
                Ray::new(lift, direction)
            }
            _ if self.bounces_left == 0 => return None,
            (None, Material::Mirror) => {
                self.lamp_counts = true;
                let direction = reflect(ray.direction, normal);
                if !leaves(&hit, direction, true) {
                    return None;
                }
                Ray::new(lift, direction)
            }
            (None, Material::Glass { ior }) => {
                self.lamp_counts = true;
                along
                    .surfaces
                    .glass(&ray, &hit, ior, epsilon, &mut self.rng)?
            }
            _ => return None,
        };
        self.bounces_left -= 1;
        Some(next)
    }
}

/// Chapter 13's `direct_light`, asking `queries`.
fn direct_light(
    queries: &Queries,
    hit: &Hit,
    albedo: DVec3,
    epsilon: f64,
) -> DVec3 {
    let light = &queries.scene.light;
    let to_light = light.position - hit.point;
    let d2 = to_light.length_squared();
    let cos = to_light.dot(hit.normal) / d2.sqrt();
    if cos <= 0.0 {
        return DVec3::ZERO;
    }
    let origin = above(hit, epsilon);
    let to_light = light.position - origin;
    let distance = to_light.length();
    if queries.blocked(&Ray::new(origin, to_light / distance), distance) {
        return DVec3::ZERO;
    }
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}

/// Chapter 13's `direct_from_lamp`, asking `queries`.
fn direct_from_lamp(
    queries: &Queries,
    hit: &Hit,
    albedo: DVec3,
    lamp: &Lamp,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Option<DVec3> {
    let cone = Cone::towards(lamp, hit.point)?;
    let (direction, distance) = cone.sample(rng);
    let cos = direction.dot(hit.normal);
    if cos <= 0.0 {
        return Some(DVec3::ZERO);
    }
    if queries.blocked(&Ray::new(above(hit, epsilon), direction), distance) {
        return Some(DVec3::ZERO);
    }
    Some(albedo * (lamp.radiance * cos * cone.solid_angle() / PI))
}
