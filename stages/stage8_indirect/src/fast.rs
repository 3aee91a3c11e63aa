//! The fast engine of chapter 8 (Appendix A): the same paths as
//! [`radiance`](crate::radiance), sixteen of a pixel side by side, their rays four
//! to a SIMD query, and shadow rays tested from the light's end.
//!
//! Every operation that decides a pixel is the plain code's, in the same order, so
//! the two give the same pixels; `tests/engines.rs` renders every figure both ways
//! and compares them. The one place where they may differ is the shadow test within
//! rounding of a surface: the plain shadow ray starts at `P + epsilon N`, this one
//! is decided at the light's end. With the course's epsilon that never happens;
//! with `--epsilon 0` it moves which points of the speckle shadow themselves.

use std::f64::consts::PI;

use common::random::PixelRng;
use common::{DVec3, Hit, Material, Ray, rays};

use stage5_mirror::reflect;
use stage6_refraction::through_glass;

use crate::Stage8;
use crate::packed_scene::PackedScene;
use crate::roulette::survives;
use crate::sampling::cosine_direction;
use crate::side_by_side::{self, Path, SIDE_BY_SIDE};

/// One path of light, advanced a bounce at a time by [`side_by_side::follow`]: the
/// ray it goes along, the light it has gathered, and the weight of what it gathers
/// next.
#[derive(Clone, Debug)]
struct LightPath {
    ray: Option<Ray>,
    radiance: DVec3,
    weight: DVec3,
    bounces_left: u32,
    rng: PixelRng,
    epsilon: f64,
    roulette: bool,
}

impl LightPath {
    fn new(
        ray: Ray,
        bounces: u32,
        rng: PixelRng,
        epsilon: f64,
        roulette: bool,
    ) -> Self {
        LightPath {
            ray: Some(ray),
            radiance: DVec3::ZERO,
            weight: DVec3::ONE,
            bounces_left: bounces,
            rng,
            epsilon,
            roulette,
        }
    }

    /// Goes on along `ray`, using up one bounce.
    fn go_on(&mut self, ray: Ray) {
        self.ray = Some(ray);
        self.bounces_left -= 1;
    }
}

/// The smallest offset from which a shadow ray is asked from the light's end: a
/// ray that starts closer to its surface (`--epsilon 0`, Figure 4) is asked from
/// its own, with chapter 4's arithmetic, since there the two ends' roundings part.
/// Chapter 4's offset is 1e-4.
const OFF_THE_SURFACE: f64 = 1e-6;

/// Chapter 4's direct light (`stage4_shadows::direct_light`), with the shadow test
/// asked from the light's end
/// ([`Packed::any_between`](crate::packed::Packed::any_between)) for rays that
/// start off their surface.
fn direct_light(
    scene: &PackedScene,
    hit: &Hit,
    albedo: DVec3,
    epsilon: f64,
) -> DVec3 {
    let light = &scene.light;
    let to_light = light.position - hit.point;
    let d2 = to_light.length_squared();
    let cos = to_light.dot(hit.normal) / d2.sqrt();
    if cos <= 0.0 {
        return DVec3::ZERO;
    }
    rays::count(); // the shadow ray
    let origin = hit.point + epsilon * hit.normal;
    if epsilon < OFF_THE_SURFACE {
        // A shadow ray that starts on its surface, or within rounding of it
        // (Figure 4's acne), is decided by rounding, and the light's end rounds
        // otherwise: asked as chapter 4 asks.
        let to_light = light.position - origin;
        let distance = to_light.length();
        let ray = Ray::new(origin, to_light / distance);
        if scene.packed.any_closer_than(&ray, distance) {
            return DVec3::ZERO;
        }
    } else if scene.packed.any_between(light.position, origin) {
        return DVec3::ZERO;
    }
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}

impl Path for LightPath {
    fn ray(&self) -> Option<Ray> {
        self.ray
    }

    // ANCHOR: bounce
    /// What [`radiance`](crate::radiance) does in one turn of its loop, once the
    /// hit is known.
    fn bounce(&mut self, scene: &PackedScene, hit: Option<Hit<'_>>) {
        // The path ends here, unless a next ray is chosen below.
        let (Some(ray), Some(hit)) = (self.ray.take(), hit) else {
            return;
        };
        let (point, normal, epsilon) = (hit.point, hit.normal, self.epsilon);
        match *hit.material {
            Material::Diffuse { albedo } => {
                self.radiance +=
                    self.weight * direct_light(scene, &hit, albedo, epsilon);
                if self.bounces_left == 0 {
                    return;
                }
                self.weight *= albedo;
                if self.roulette
                    && !survives(&mut self.weight, albedo, &mut self.rng)
                {
                    return;
                }
                let direction = cosine_direction(normal, &mut self.rng);
                self.go_on(Ray::new(point + epsilon * normal, direction));
            }
            _ if self.bounces_left == 0 => {}
            Material::Mirror => {
                let direction = reflect(ray.direction, normal);
                self.go_on(Ray::new(point + epsilon * normal, direction));
            }
            Material::Glass { ior } => {
                self.go_on(through_glass(&ray, &hit, ior, epsilon))
            }
            _ => {}
        }
    }
    // ANCHOR_END: bounce
}

impl Stage8 {
    // ANCHOR: mean_radiance_fast
    /// [`mean_radiance`](Stage8::mean_radiance), with the pixel's paths followed
    /// [`SIDE_BY_SIDE`] at a time. Their light is summed in the same order, path by
    /// path.
    pub fn mean_radiance_fast(
        &self,
        scene: &PackedScene,
        ray: Ray,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let path = |sample| {
            let rng = PixelRng::new(self.seed, x, y, sample);
            LightPath::new(ray, scene.bounces, rng, self.epsilon, self.roulette)
        };
        let mut sum = DVec3::ZERO;
        for first in (0..self.samples).step_by(SIDE_BY_SIDE) {
            let count = (self.samples - first).min(SIDE_BY_SIDE as u32);
            let mut paths: [LightPath; SIDE_BY_SIDE] =
                std::array::from_fn(|i| path(first + (i as u32).min(count - 1)));
            let paths = &mut paths[..count as usize];
            side_by_side::follow(scene, paths);
            for path in paths.iter() {
                sum += path.radiance;
            }
        }
        sum / f64::from(self.samples)
    }
    // ANCHOR_END: mean_radiance_fast
}
