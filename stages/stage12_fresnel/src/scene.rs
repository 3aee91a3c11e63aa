//! The scenes of chapter 12: chapter 11's, whose glass now reflects; and a furnace,
//! where glass must vanish.

use std::f64::consts::PI;

use common::{Camera, DVec3, Filter, Material, PointLight, Sphere};
use stage6_refraction::IOR;
use stage9_antialiasing::Scene;

/// The radiance of the furnace's walls: mid-grey, 0.5.
pub const FURNACE_RADIANCE: f64 = 0.5;

/// The furnace's radius: the camera, at 55 from the centre, is well inside.
pub const FURNACE_RADIUS: f64 = 100.0;

// ANCHOR: scene
/// Chapter 11's scene: only the way glass is shaded changes.
pub fn scene() -> Scene {
    stage11_depth_of_field::scene()
}
// ANCHOR_END: scene

// ANCHOR: furnace
/// A glass ball inside a furnace: a lamp so large that the camera and the ball are
/// inside it, and see its surface glowing with the same radiance in every
/// direction. Glass absorbs nothing, so every path through it ends on the furnace's
/// wall, and the ball must vanish. It may bounce inside the ball many times at
/// grazing angles, hence the 64 bounces.
pub fn furnace() -> Scene {
    let r = FURNACE_RADIUS;
    let lamp = PointLight {
        position: DVec3::ZERO,
        power: FURNACE_RADIANCE * 4.0 * PI * PI * r * r, // L = P / (4 pi^2 r^2)
        radius: r,
    };
    let ball =
        Sphere::new("glass", DVec3::ZERO, 10.0, Material::Glass { ior: IOR });
    let mut furnace = common::Scene::new(Camera::course(), lamp, vec![ball]);
    furnace.bounces = 64;
    Scene {
        earlier: furnace.into(),
        filter: Filter::Centre,
    }
}
// ANCHOR_END: furnace
