//! Shading of chapter 8: a path of light, bounce by bounce.

use common::random::PixelRng;
use common::side_by_side::Path;
use common::{DVec3, Hit, Material, Ray, Scene};
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::through_glass;

use crate::sampling::cosine_direction;

/// One path of light, followed from the camera: the ray it goes along, the light it has
/// gathered, and the weight of what it gathers next.
///
/// Chapters 5 to 7 followed a ray recursively: the radiance at a hit is the light found there
/// plus the albedo times the radiance of the next ray. Unrolled, that is a sum along the path:
/// at each diffuse hit, the direct light times the product of the albedos met before it, which
/// is `weight`.
#[derive(Clone, Debug)]
pub struct LightPath {
    ray: Option<Ray>,
    /// The light gathered so far: the estimate, once the path has ended.
    pub radiance: DVec3,
    weight: DVec3,
    bounces_left: u32,
    rng: PixelRng,
    epsilon: f64,
    roulette: bool,
}

impl LightPath {
    /// A path starting along `ray`, drawing its random numbers from `rng`.
    pub fn new(ray: Ray, bounces: u32, rng: PixelRng, epsilon: f64, roulette: bool) -> Self {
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

impl Path for LightPath {
    fn ray(&self) -> Option<Ray> {
        self.ray
    }

    // ANCHOR: bounce
    /// At a diffuse surface: gathers the direct light, then goes on in one direction drawn with
    /// density `cos / pi`, its weight multiplied by the albedo. (The estimator of the bounce
    /// integral is `f L cos / p = (albedo / pi) L cos / (cos / pi) = albedo L`.) Mirrors and
    /// glass as in chapter 6.
    fn bounce(&mut self, scene: &Scene, hit: Option<Hit<'_>>) {
        // The path ends here, unless a next ray is chosen below.
        let (Some(ray), Some(hit)) = (self.ray.take(), hit) else {
            return;
        };
        let (incoming, epsilon) = (ray.direction, self.epsilon);
        match hit.sphere.material {
            Material::Diffuse { albedo } => {
                self.radiance += self.weight * direct_light(scene, &hit, albedo, epsilon);
                if self.bounces_left == 0 {
                    return;
                }
                self.weight *= albedo;
                if self.roulette {
                    // Go on with probability `survival`, and count the survivors 1 / survival
                    // times over: on average the same light, for fewer rays.
                    let survival = albedo.max_element();
                    if self.rng.uniform() >= survival {
                        return;
                    }
                    self.weight /= survival;
                }
                let direction = cosine_direction(hit.normal, &mut self.rng);
                self.go_on(Ray::new(hit.point + epsilon * hit.normal, direction));
            }
            _ if self.bounces_left == 0 => {} // no bounce left: the path brings back no more
            Material::Mirror => {
                let direction = reflect(incoming, hit.normal);
                self.go_on(Ray::new(hit.point + epsilon * hit.normal, direction));
            }
            Material::Glass { ior } => self.go_on(through_glass(&ray, &hit, ior, epsilon)),
        }
    }
    // ANCHOR_END: bounce
}
