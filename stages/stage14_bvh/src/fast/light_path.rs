//! One path of chapter 15's loop (chapter 13's, where a surface is diffuse when it
//! has an albedo), advanced a bounce at a time so that several can be followed
//! side by side. Each bounce does what one turn of the chapters' loop does, in the
//! same order, drawing the same random numbers.

use std::f64::consts::PI;

use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage8_indirect::survives;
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

    // ANCHOR: plan
    /// The first half of one turn of the loop at `hit`, what the path's ray met
    /// first (`None`: it left the scene). At a diffuse surface: the random numbers
    /// of the turn, drawn in the chapter's order (the lamp's two, then the
    /// roulette's, then the next direction's two), and what the turn still has to
    /// do, returned for [`LightPath::finish`] once the directions are made. Anywhere
    /// else, the whole turn: the path gathers light, goes on or ends.
    pub fn plan<S: Surfaces>(
        &mut self,
        along: &Along<'_, '_, S>,
        hit: Option<Hit<'_>>,
    ) -> Option<Diffuse> {
        let ray = self.ray.take()?;
        if let Some(lamp) = &along.lamp
            && lamp.met_first(&ray, hit.map(|hit| hit.t))
        {
            if self.lamp_counts {
                self.radiance += self.weight * lamp.radiance;
            }
            return None;
        }
        let hit = hit?;
        let Some(albedo) = along.surfaces.diffuse_albedo(&hit) else {
            self.ray = self.elsewhere(along, ray, &hit);
            return None;
        };
        let light = match &along.lamp {
            None => Light::Point,
            Some(lamp) => match Cone::towards(lamp, hit.point) {
                Some(cone) => {
                    let (u1, u2) = (self.rng.uniform(), self.rng.uniform());
                    Light::Lamp { cone, u1, u2 }
                }
                None => Light::Inside,
            },
        };
        let weight = self.weight; // the weight of this turn's light
        let onward = if self.bounces_left == 0 {
            None
        } else {
            self.weight *= albedo;
            if along.roulette && !survives(&mut self.weight, albedo, &mut self.rng)
            {
                None
            } else {
                Some((self.rng.uniform(), self.rng.uniform()))
            }
        };
        Some(Diffuse {
            spot: Spot::of(&hit, along.epsilon),
            albedo,
            light,
            weight,
            onward,
        })
    }
    // ANCHOR_END: plan

    // ANCHOR: finish
    /// The second half of the turn at a diffuse surface, given the direction and
    /// distance drawn towards the lamp (if the turn draws one) and the direction
    /// the path goes on in (if it goes on): the light from the lamp, then the next
    /// ray.
    pub fn finish<S: Surfaces>(
        &mut self,
        along: &Along<'_, '_, S>,
        diffuse: &Diffuse,
        towards_lamp: Option<(DVec3, f64)>,
        onward: Option<DVec3>,
    ) {
        let Diffuse { spot, albedo, .. } = diffuse;
        let queries = along.queries;
        let direct = match (&diffuse.light, &along.lamp, towards_lamp) {
            (Light::Point, ..) => Some(direct_light(queries, spot, *albedo)),
            (Light::Lamp { cone, .. }, Some(lamp), Some(sample)) => {
                Some(light_from_lamp(queries, spot, *albedo, lamp, cone, sample))
            }
            _ => None,
        };
        if let Some(direct) = direct {
            self.radiance += diffuse.weight * direct;
        }
        self.lamp_counts = direct.is_none();
        if let Some(direction) = onward
            && spot.leaves(direction)
        {
            self.ray = Some(Ray::new(spot.lift, direction));
            self.bounces_left -= 1;
        }
    }
    // ANCHOR_END: finish

    /// The turn at a surface that is not diffuse: a mirror or glass sends the path
    /// on, anything else ends it.
    fn elsewhere<S: Surfaces>(
        &mut self,
        along: &Along<'_, '_, S>,
        ray: Ray,
        hit: &Hit<'_>,
    ) -> Option<Ray> {
        if self.bounces_left == 0 {
            return None;
        }
        let next = match *hit.material {
            Material::Mirror => {
                self.lamp_counts = true;
                let direction = reflect(ray.direction, hit.normal);
                if !leaves(hit, direction, true) {
                    return None;
                }
                Ray::new(above(hit, along.epsilon), direction)
            }
            Material::Glass { ior } => {
                self.lamp_counts = true;
                along.surfaces.glass(
                    &ray,
                    hit,
                    ior,
                    along.epsilon,
                    &mut self.rng,
                )?
            }
            _ => return None,
        };
        self.bounces_left -= 1;
        Some(next)
    }
}

/// How a diffuse hit is lit.
#[derive(Clone, Copy, Debug)]
pub enum Light {
    /// By the point light (chapter 4's direct light).
    Point,
    /// By the lamp, seen in `cone`, towards which the path drew `u1` and `u2`.
    Lamp {
        /// The directions in which the lamp is seen.
        cone: Cone,
        /// The first number drawn for the direction.
        u1: f64,
        /// The second.
        u2: f64,
    },
    /// Not at all: the point is inside the lamp.
    Inside,
}

/// What is left of a turn at a diffuse hit once its random numbers are drawn.
#[derive(Clone, Copy, Debug)]
pub struct Diffuse {
    /// Where the hit is, and its normals.
    pub spot: Spot,
    albedo: DVec3,
    /// How the hit is lit.
    pub light: Light,
    weight: DVec3,
    /// The two numbers drawn for the next direction, if the path goes on.
    pub onward: Option<(f64, f64)>,
}

/// What the rest of a turn needs of a hit.
#[derive(Clone, Copy, Debug)]
pub struct Spot {
    point: DVec3,
    /// The (smooth) normal.
    pub normal: DVec3,
    geometric_normal: DVec3,
    /// Where the rays that leave it start: chapter 13's `above`.
    lift: DVec3,
}

impl Spot {
    fn of(hit: &Hit<'_>, epsilon: f64) -> Spot {
        Spot {
            point: hit.point,
            normal: hit.normal,
            geometric_normal: hit.geometric_normal,
            lift: above(hit, epsilon),
        }
    }

    /// Chapter 13's `leaves(hit, direction, true)`: whether a ray in `direction`
    /// leaves the surface on the side it came from.
    fn leaves(&self, direction: DVec3) -> bool {
        direction.dot(self.geometric_normal) > 0.0
    }
}

/// Chapter 13's `direct_light`, asking `queries`.
fn direct_light(queries: &Queries, spot: &Spot, albedo: DVec3) -> DVec3 {
    let light = &queries.scene.light;
    let to_light = light.position - spot.point;
    let d2 = to_light.length_squared();
    let cos = to_light.dot(spot.normal) / d2.sqrt();
    if cos <= 0.0 {
        return DVec3::ZERO;
    }
    let origin = spot.lift;
    let to_light = light.position - origin;
    let distance = to_light.length();
    if queries.blocked(&Ray::new(origin, to_light / distance), distance) {
        return DVec3::ZERO;
    }
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}

/// Chapter 13's `direct_from_lamp`, asking `queries`, with the direction and
/// distance towards the lamp already drawn in `cone`.
fn light_from_lamp(
    queries: &Queries,
    spot: &Spot,
    albedo: DVec3,
    lamp: &Lamp,
    cone: &Cone,
    (direction, distance): (DVec3, f64),
) -> DVec3 {
    let cos = direction.dot(spot.normal);
    if cos <= 0.0 {
        return DVec3::ZERO;
    }
    if queries.blocked(&Ray::new(spot.lift, direction), distance) {
        return DVec3::ZERO;
    }
    albedo * (lamp.radiance * cos * cone.solid_angle() / PI)
}
