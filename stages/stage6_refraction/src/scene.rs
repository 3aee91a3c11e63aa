//! The scene of chapter 6: chapter 5's, with a glass sphere on the other side.

use common::{Material, Sphere};
use stage2_spheres::Scene;
use stage5_mirror::on_the_floor;

/// The refractive index of the glass sphere: 1.3, the report's rounding of water's
/// 1.333.
pub const IOR: f64 = 1.3;

// ANCHOR: scene
/// The glass sphere: the size of the others, on the floor to the right of the
/// centre sphere.
pub fn glass_sphere() -> Sphere {
    Sphere::new(
        "glass",
        on_the_floor(21.0, -8.0),
        10.0,
        Material::Glass { ior: IOR },
    )
}

/// Chapter 5's scene with the glass sphere added.
pub fn scene() -> Scene {
    let mut scene = stage5_mirror::scene();
    let mut spheres = scene.spheres.to_vec();
    spheres.insert(2, glass_sphere());
    scene.spheres = spheres.into();
    scene
}
// ANCHOR_END: scene

// ANCHOR: bubble
/// An air bubble inside the glass sphere, at its centre. Seen from the glass around
/// it, its surface has glass outside (1.3) and air inside (1): a relative index of
/// 1 / 1.3.
pub fn air_bubble() -> Sphere {
    Sphere::new(
        "bubble",
        glass_sphere().center,
        6.0,
        Material::Glass { ior: 1.0 / IOR },
    )
}

/// The chapter's scene with the air bubble in its glass sphere.
pub fn scene_with_bubble() -> Scene {
    let mut scene = scene();
    let mut spheres = scene.spheres.to_vec();
    spheres.push(air_bubble());
    scene.spheres = spheres.into();
    scene
}
// ANCHOR_END: bubble
