//! The scene of chapter 10: chapter 9's, its point light grown into a lamp.

use common::{PointLight, Scene};

/// The lamp's radius: a ball of radius 8 where chapter 9 had a point, large enough
/// for soft shadows, small enough to stay clear of the walls and the spheres.
pub const LAMP_RADIUS: f64 = 8.0;

// ANCHOR: scene
/// Chapter 9's scene, its light a lamp of the same power.
pub fn scene() -> Scene {
    let point_lit = stage9_antialiasing::scene();
    Scene {
        light: PointLight {
            radius: LAMP_RADIUS,
            ..point_lit.light
        },
        ..point_lit
    }
}
// ANCHOR_END: scene
