//! The scene of chapter 1: one sphere, one light, nothing else.

use common::{Camera, DVec3, Material, PointLight, Scene, Sphere};

/// The light's power. It sets the exposure: the point of the sphere that faces the
/// light comes out just below white.
pub const POWER: f64 = 5.0e4;

// ANCHOR: scene
/// The centre sphere alone on black, lit from the upper left, in front.
pub fn scene() -> Scene {
    let light = PointLight::new(DVec3::new(-10.0, 20.0, 40.0), POWER);
    // White: this chapter has no colours yet.
    let white = Material::Diffuse { albedo: DVec3::ONE };
    let sphere = Sphere::new("centre", DVec3::ZERO, 10.0, white);
    Scene::new(Camera::course(), light, vec![sphere])
}
// ANCHOR_END: scene
