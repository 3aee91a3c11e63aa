//! Chapter 6's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's listings with one thing wrong.

use clap::ValueEnum;
use common::{DVec3, Hit, Material, Ray};
use stage2_spheres::Scene;
use stage5_mirror::reflect;

use crate::refract::refract;

/// A mistake of chapter 6.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The refracted ray started above the surface, at P + epsilon N, outside the
    /// glass: it meets the same surface again at once and never gets in
    OffsetWrongSide,
    /// Refraction without the case of total internal reflection: the square root of
    /// a negative number gives NaN, drawn magenta (see it with `--bubble`)
    NoTotalReflection,
}

/// The colour that shows a NaN pixel.
pub const NAN_COLOUR: DVec3 = DVec3::new(1.0, 0.0, 1.0);

impl Mistake {
    /// The radiance along `ray` with this mistake made: through glass, what the
    /// mistaken ray brings back; anything else as the chapter shades it. A NaN is
    /// drawn [`NAN_COLOUR`].
    pub fn radiance(
        self,
        scene: &Scene,
        ray: &Ray,
        epsilon: f64,
        bounces_left: u32,
    ) -> DVec3 {
        let radiance = self.traced(scene, ray, epsilon, bounces_left);
        if radiance.is_nan() {
            NAN_COLOUR
        } else {
            radiance
        }
    }

    fn traced(
        self,
        scene: &Scene,
        ray: &Ray,
        epsilon: f64,
        bounces_left: u32,
    ) -> DVec3 {
        let Some(hit) = scene.hit(ray) else {
            return DVec3::ZERO;
        };
        let Material::Glass { ior } = *hit.material else {
            return crate::radiance(scene, ray, epsilon, bounces_left);
        };
        if bounces_left == 0 {
            return DVec3::ZERO;
        }
        let next = self.through_glass(ray, &hit, ior, epsilon);
        if !next.direction.is_finite() {
            return DVec3::NAN;
        }
        self.traced(scene, &next, epsilon, bounces_left - 1)
    }

    fn through_glass(self, ray: &Ray, hit: &Hit, ior: f64, epsilon: f64) -> Ray {
        let eta = if hit.outside { 1.0 / ior } else { ior };
        let (point, normal, i) = (hit.point, hit.normal, ray.direction);
        match self {
            Mistake::OffsetWrongSide => match refract(i, normal, eta) {
                Some(direction) => Ray::new(point + epsilon * normal, direction),
                None => Ray::new(point + epsilon * normal, reflect(i, normal)),
            },
            Mistake::NoTotalReflection => {
                // The formula applied whatever the sign under the square root.
                let cos_i = i.dot(normal);
                let sin2_t = eta * eta * (1.0 - cos_i * cos_i);
                let direction =
                    eta * (i - cos_i * normal) - (1.0 - sin2_t).sqrt() * normal;
                Ray {
                    origin: point - epsilon * normal,
                    direction,
                }
            }
        }
    }
}
