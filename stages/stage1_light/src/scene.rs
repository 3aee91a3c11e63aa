//! The scene of chapter 1: one sphere, one light, nothing else.

use common::{Camera, DVec3, Material, PointLight, Scene, Sphere};

/// The light's power. It sets the exposure: the point of the sphere that faces the light comes
/// out just below white.
pub const POWER: f64 = 5.0e4;

// ANCHOR: scene
/// The centre sphere alone on black, lit from the upper left, in front.
pub fn scene() -> Scene {
    Scene {
        camera: Camera::course(),
        light: PointLight {
            position: DVec3::new(-10.0, 20.0, 40.0),
            power: POWER,
        },
        spheres: vec![Sphere::new(
            "centre",
            DVec3::ZERO,
            10.0,
            Material::Diffuse { albedo: DVec3::ONE }, // white: this chapter has no colours yet
        )]
        .into(),
        bounces: 0,
        gamma: 1.0,
    }
}
// ANCHOR_END: scene
