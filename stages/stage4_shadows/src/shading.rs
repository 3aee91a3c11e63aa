//! Shading of chapter 4: direct light, when the light is in sight.

use std::f64::consts::PI;

use common::{DVec3, Hit, Material, Ray, Scene};
use stage1_light::irradiance;

// ANCHOR: light_visible
/// Whether the light is in sight from the hit: a shadow ray from `P + epsilon N` towards the
/// light meets nothing before reaching it. (The ray goes from P to the light, along `L - P`.)
pub fn light_visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool {
    let origin = hit.point + epsilon * hit.normal;
    let to_light = scene.light.position - origin;
    let distance = to_light.length();
    let shadow_ray = Ray::new(origin, to_light / distance);
    !scene.blocks(&shadow_ray, distance)
}
// ANCHOR_END: light_visible

// ANCHOR: direct_light
/// Radiance that a diffuse surface of the given albedo sends back from the point light:
/// `albedo / pi` times the irradiance, or black when the light is hidden.
pub fn direct_light(scene: &Scene, hit: &Hit, albedo: DVec3, epsilon: f64) -> DVec3 {
    let irradiance = irradiance(&scene.light, hit.point, hit.normal);
    if irradiance == 0.0 || !light_visible(scene, hit, epsilon) {
        return DVec3::ZERO; // facing away from the light, or in the shadow of something
    }
    albedo / PI * irradiance
}
// ANCHOR_END: direct_light

// ANCHOR: radiance
/// Radiance towards the camera from the first surface the ray meets, with shadows.
pub fn radiance(scene: &Scene, ray: &Ray, epsilon: f64) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO;
    };
    let Material::Diffuse { albedo } = hit.sphere.material else {
        return DVec3::ZERO; // not shaded here: `Stage::shades` refuses such scenes up front
    };
    direct_light(scene, &hit, albedo, epsilon)
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EPSILON;

    fn floor_hit_below_the_sphere(scene: &Scene) -> Hit<'_> {
        // The floor point straight below the centre sphere, on the far side from the light.
        let ray = Ray::new(DVec3::new(3.0, -9.5, 3.0), DVec3::NEG_Y);
        scene.hit(&ray).unwrap()
    }

    #[test]
    fn the_floor_under_the_sphere_is_in_its_shadow() {
        let scene = stage3_colors::scene();
        let hit = floor_hit_below_the_sphere(&scene);
        assert_eq!(hit.sphere.name, "floor");
        assert!(!light_visible(&scene, &hit, EPSILON));
        assert_eq!(direct_light(&scene, &hit, DVec3::ONE, EPSILON), DVec3::ZERO);
    }

    #[test]
    fn the_lit_side_of_the_sphere_sees_the_light_with_the_offset() {
        let scene = stage3_colors::scene();
        let towards_light = scene.light.position.normalize();
        let ray = Ray::new(towards_light * 30.0, -towards_light);
        let hit = scene.hit(&ray).unwrap();
        assert!(light_visible(&scene, &hit, EPSILON));
        let shadowed = radiance(&scene, &ray, EPSILON);
        assert_eq!(
            shadowed,
            stage3_colors::radiance(&scene, &ray),
            "lit points are as before"
        );
    }

    #[test]
    fn without_the_offset_many_lit_points_shadow_themselves() {
        // The speckle of Figure 4: sample lit points of the centre sphere and count how many
        // find their own surface in the way of the light.
        let scene = stage3_colors::scene();
        let (mut lit, mut self_shadowed) = (0, 0);
        for i in 0..400 {
            let x = -9.0 + f64::from(i % 20) * 0.9;
            let y = -9.0 + f64::from(i / 20) * 0.9;
            let ray = Ray::new(DVec3::new(x, y, 30.0), DVec3::NEG_Z);
            let Some(hit) = scene.hit(&ray) else { continue };
            if hit.sphere.name != "centre" || irradiance(&scene.light, hit.point, hit.normal) == 0.0
            {
                continue;
            }
            lit += 1;
            assert!(
                light_visible(&scene, &hit, EPSILON),
                "offset ray blocked at {}",
                hit.point
            );
            if !light_visible(&scene, &hit, 0.0) {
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
