//! The scene of chapter 8: chapter 7's, with the light dimmed for the light that
//! walls now add.

use stage2_spheres::Scene;

/// The light's power: below chapter 7's, since every surface now also receives the
/// light sent back by all the others.
pub const POWER: f64 = 1.5e4;

// ANCHOR: scene
/// Chapter 7's scene (gamma 2.2, five bounces), with the light dimmed.
pub fn scene() -> Scene {
    let mut scene = stage7_gamma::scene();
    scene.light.power = POWER;
    scene
}
// ANCHOR_END: scene
