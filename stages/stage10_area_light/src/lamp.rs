//! The lamp of chapter 10: a glowing ball.

use std::f64::consts::PI;

use common::{DVec3, Material, PointLight, Ray, Sphere};

// ANCHOR: lamp
/// A spherical lamp: a ball whose surface glows with the same radiance in every
/// direction. Each unit of its area sends out `pi L` (the radiance integrated over
/// a hemisphere with its cosine), so a lamp of radius `r` and power `P` has the
/// radiance `L = P / (4 pi^2 r^2)`.
#[derive(Clone, Debug)]
pub struct Lamp {
    /// The ball, as rays meet it: black, since the lamp's surface reflects nothing.
    pub ball: Sphere,
    /// The radiance of its surface, the same in every direction and on both sides.
    pub radiance: f64,
}

impl Lamp {
    /// The scene's light as a lamp, or `None` when it is a point (radius 0), which
    /// no ray can meet.
    pub fn of(light: &PointLight) -> Option<Lamp> {
        if !light.is_lamp() {
            return None;
        }
        let black = Material::Diffuse {
            albedo: DVec3::ZERO,
        };
        let r = light.radius;
        Some(Lamp {
            ball: Sphere {
                name: String::new(),
                center: light.position,
                radius: r,
                material: black,
            },
            radiance: light.power / (4.0 * PI * PI * r * r),
        })
    }

    /// Whether the ray meets the lamp before the surface it hits at `surface` (or
    /// before leaving the scene, when it hits none).
    pub fn met_first(&self, ray: &Ray, surface: Option<f64>) -> bool {
        match self.ball.intersect(ray) {
            Some(t) => surface.is_none_or(|surface| t < surface),
            None => false,
        }
    }
}
// ANCHOR_END: lamp
