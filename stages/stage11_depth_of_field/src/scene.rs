//! The scene of chapter 11: chapter 10's, seen through a lens.

use stage9_antialiasing::Scene;

/// The lens's aperture radius, in scene units.
pub const APERTURE_RADIUS: f64 = 2.0;

/// The distance in focus: 55, the plane of the centre sphere's centre (the camera
/// is at z = 55).
pub const FOCUS_DISTANCE: f64 = 55.0;

// ANCHOR: scene
/// Chapter 10's scene, through a lens focused on the plane of the centre sphere's
/// centre.
pub fn scene() -> Scene {
    let mut scene = stage10_area_light::scene(); // a pinhole camera
    scene.camera.aperture_radius = APERTURE_RADIUS;
    scene.camera.focus_distance = Some(FOCUS_DISTANCE);
    scene
}
// ANCHOR_END: scene
