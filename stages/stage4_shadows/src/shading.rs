//! Shading of chapter 4: direct light, when the light is in sight.

use std::f64::consts::PI;

use common::{DVec3, Hit, Material, Ray};
use stage2_spheres::Scene;

// ANCHOR: light_visible
/// Whether the light is in sight from the hit. A shadow ray leaves the point
/// towards the light (along `L - P`), starting a little above the surface, at
/// `P + epsilon N`; the light is in sight unless the ray meets something before
/// reaching it.
pub fn light_visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool {
    let origin = hit.point + epsilon * hit.normal;
    let to_light = scene.light.position - origin;
    let distance = to_light.length();
    let shadow_ray = Ray::new(origin, to_light / distance);
    match scene.hit(&shadow_ray) {
        // What it meets lies beyond the light.
        Some(blocker) => blocker.t >= distance,
        None => true,
    }
}
// ANCHOR_END: light_visible

// ANCHOR: direct_light
/// Radiance that a diffuse surface of the given albedo sends back from the point
/// light: `albedo / pi` times the irradiance `I / (4 pi d^2) <l, N>`, or black when
/// the light is behind the surface or hidden from it.
pub fn direct_light(
    scene: &Scene,
    hit: &Hit,
    albedo: DVec3,
    epsilon: f64,
) -> DVec3 {
    let light = &scene.light;
    let to_light = light.position - hit.point;
    let d2 = to_light.length_squared();
    // <l, N>, l the unit vector to the light.
    let cos = to_light.dot(hit.normal) / d2.sqrt();
    if cos <= 0.0 || !light_visible(scene, hit, epsilon) {
        // Facing away from the light, or in the shadow of something.
        return DVec3::ZERO;
    }
    // albedo / pi * I / (4 pi d^2) * cos
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}
// ANCHOR_END: direct_light

// ANCHOR: radiance
/// Radiance towards the camera from the first surface the ray meets, with shadows.
pub fn radiance(scene: &Scene, ray: &Ray, epsilon: f64) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO;
    };
    let Material::Diffuse { albedo } = *hit.material else {
        // Not shaded here: `Stage::shades` refuses such scenes up front.
        return DVec3::ZERO;
    };
    direct_light(scene, &hit, albedo, epsilon)
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EPSILON;

    fn visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool {
        light_visible(scene, hit, epsilon)
    }

    fn floor_hit_below_the_sphere(scene: &Scene) -> Hit<'_> {
        // The floor point straight below the centre sphere, on the far side from
        // the light.
        let ray = Ray::new(DVec3::new(3.0, -9.5, 3.0), DVec3::NEG_Y);
        scene.hit(&ray).unwrap()
    }

    #[test]
    fn the_floor_under_the_sphere_is_in_its_shadow() {
        let scene = stage3_colors::scene();
        let hit = floor_hit_below_the_sphere(&scene);
        assert_eq!(hit.name, "floor");
        assert!(!visible(&scene, &hit, EPSILON));
        assert_eq!(direct_light(&scene, &hit, DVec3::ONE, EPSILON), DVec3::ZERO);
    }

    #[test]
    fn the_lit_side_of_the_sphere_sees_the_light_with_the_offset() {
        let scene = stage3_colors::scene();
        let towards_light = scene.light.position.normalize();
        let ray = Ray::new(towards_light * 30.0, -towards_light);
        let hit = scene.hit(&ray).unwrap();
        assert!(visible(&scene, &hit, EPSILON));
        let lit = radiance(&scene, &ray, EPSILON);
        let before = stage3_colors::radiance(&scene, &ray);
        // Lit points are as in chapter 3, to rounding (the constants are grouped
        // differently).
        assert!(
            (lit - before).length() < 1e-12 * before.length(),
            "{lit} vs {before}"
        );
        assert!(before.length() > 0.1);
    }

    #[test]
    fn without_the_offset_many_lit_points_shadow_themselves() {
        // The speckle of Figure 4: sample lit points of the centre sphere and count
        // how many find their own surface in the way of the light.
        let scene = stage3_colors::scene();
        let (mut lit, mut self_shadowed) = (0, 0);
        for i in 0..400 {
            let x = -9.0 + f64::from(i % 20) * 0.9;
            let y = -9.0 + f64::from(i / 20) * 0.9;
            let ray = Ray::new(DVec3::new(x, y, 30.0), DVec3::NEG_Z);
            let Some(hit) = scene.hit(&ray) else { continue };
            let facing = (scene.light.position - hit.point).dot(hit.normal) > 0.0;
            if hit.name != "centre" || !facing {
                continue;
            }
            lit += 1;
            assert!(
                visible(&scene, &hit, EPSILON),
                "offset ray blocked at {}",
                hit.point
            );
            if !visible(&scene, &hit, 0.0) {
                self_shadowed += 1;
            }
        }
        assert!(lit > 100, "{lit}");
        assert!(
            self_shadowed > lit / 10,
            "only {self_shadowed} of {lit} points self-shadowed"
        );
    }
}
