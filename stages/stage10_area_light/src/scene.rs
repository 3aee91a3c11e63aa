//! The scene of chapter 10: chapter 9's, its point light grown into a lamp.

use stage9_antialiasing::Scene;

/// The lamp's radius: a ball of radius 8 where chapter 9 had a point, large enough
/// for soft shadows, small enough to stay clear of the walls and the spheres.
pub const LAMP_RADIUS: f64 = 8.0;

// ANCHOR: scene
/// Chapter 9's scene, its light a lamp of the same power.
pub fn scene() -> Scene {
    let mut scene = stage9_antialiasing::scene();
    scene.light.radius = LAMP_RADIUS; // the point light of the same power, grown
    scene
}
// ANCHOR_END: scene
