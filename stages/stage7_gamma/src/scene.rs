//! The scene of chapter 7: chapter 6's, for a display of gamma 2.2.

use stage2_spheres::Scene;

/// The display gamma of the course, the usual value for computer screens.
pub const GAMMA: f64 = 2.2;

/// The light's power with gamma: half of chapter 6's. The encoding now brightens
/// the dark parts of the image by itself; at chapter 6's power the image would look
/// washed out.
pub const POWER: f64 = 2.5e4;

// ANCHOR: scene
/// Chapter 6's scene, written for a display of gamma 2.2, with the light dimmed to
/// suit it.
pub fn scene() -> Scene {
    let mut scene = stage6_refraction::scene();
    scene.gamma = GAMMA;
    scene.light.power = POWER;
    scene
}
// ANCHOR_END: scene
