//! Shading of chapter 1: a white diffuse surface under a point light.

use std::f64::consts::PI;

use common::{DVec3, PointLight, Ray, Scene};

// ANCHOR: flat
/// The step before lighting: white wherever the ray meets something, black
/// elsewhere.
pub fn flat(scene: &Scene, ray: &Ray) -> DVec3 {
    match scene.hit(ray) {
        Some(_) => DVec3::ONE,
        None => DVec3::ZERO,
    }
}
// ANCHOR_END: flat

// ANCHOR: irradiance
/// The light's power arriving per unit area at `point` of a surface with unit
/// normal `normal`: `I / (4 pi d^2)`, the power spread over the sphere of radius
/// `d` around the light, times the cosine between the normal and the direction `l`
/// to the light, or 0 when the light is behind.
pub fn irradiance(light: &PointLight, point: DVec3, normal: DVec3) -> f64 {
    let to_light = light.position - point;
    let d2 = to_light.length_squared();
    let l = to_light / d2.sqrt();
    light.power / (4.0 * PI * d2) * l.dot(normal).max(0.0)
}
// ANCHOR_END: irradiance

// ANCHOR: radiance
/// Radiance towards the camera from the first surface the ray meets. The surface is
/// white and diffuse: it sends back all it receives, spread evenly over the
/// half-space above it, so its BRDF is `1 / pi` and its radiance `irradiance / pi`.
pub fn radiance(scene: &Scene, ray: &Ray) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO; // nothing there: black
    };
    DVec3::splat(irradiance(&scene.light, hit.point, hit.normal) / PI)
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;

    fn light_at(position: DVec3) -> PointLight {
        PointLight {
            position,
            power: 4.0 * PI,
            radius: 0.0,
        }
    }

    #[test]
    fn irradiance_falls_off_with_the_square_of_the_distance() {
        let near =
            irradiance(&light_at(DVec3::new(0.0, 1.0, 0.0)), DVec3::ZERO, DVec3::Y);
        let far =
            irradiance(&light_at(DVec3::new(0.0, 2.0, 0.0)), DVec3::ZERO, DVec3::Y);
        assert!((near - 1.0).abs() < 1e-15);
        assert!((far - 0.25).abs() < 1e-15);
    }

    #[test]
    fn irradiance_follows_the_cosine_and_is_zero_from_behind() {
        let slanted =
            irradiance(&light_at(DVec3::new(1.0, 1.0, 0.0)), DVec3::ZERO, DVec3::Y);
        // distance^2 = 2, cosine = 1 / sqrt(2)
        assert!((slanted - 0.5 / 2f64.sqrt()).abs() < 1e-15);
        let behind = irradiance(
            &light_at(DVec3::new(0.0, -1.0, 0.0)),
            DVec3::ZERO,
            DVec3::Y,
        );
        assert_eq!(behind, 0.0);
    }

    #[test]
    fn the_point_facing_the_light_is_the_brightest_and_just_below_white() {
        let scene = crate::scene();
        let to_light = scene.light.position.normalize();
        let facing = Ray::new(to_light * 30.0, -to_light);
        let brightest = radiance(&scene, &facing).x;
        assert!(brightest > 0.9 && brightest < 1.0, "{brightest}");
        let aside = Ray::new(DVec3::new(3.0, 0.0, 30.0), DVec3::NEG_Z);
        assert!(radiance(&scene, &aside).x < brightest);
    }
}
