//! The scene of chapter 3: chapter 2's room, painted.

use common::{DVec3, Material, PointLight, Sphere};
use stage2_spheres::Scene;

/// The light's power: brighter than chapter 2's, because coloured surfaces send
/// back less.
pub const POWER: f64 = 5.0e4;

// ANCHOR: albedo
/// The albedo of each sphere of the course, by name.
pub fn albedo_of(name: &str) -> DVec3 {
    match name {
        "left" => DVec3::new(0.5, 0.8, 0.1),
        "right" => DVec3::new(0.9, 0.2, 0.3),
        "back" => DVec3::new(0.1, 0.6, 0.7),
        "behind" => DVec3::new(0.8, 0.2, 0.9),
        "ceiling" => DVec3::new(0.3, 0.5, 0.3),
        "floor" => DVec3::new(0.6, 0.5, 0.7),
        _ => DVec3::new(0.8, 0.8, 0.8), // the centre sphere, light grey
    }
}
// ANCHOR_END: albedo

// ANCHOR: scene
/// Chapter 2's scene with every sphere given its colour.
pub fn scene() -> Scene {
    // Chapter 1's fields of chapter 2's scene.
    let white = stage2_spheres::scene().earlier;
    let painted: Vec<Sphere> = Vec::from(white.spheres)
        .into_iter()
        .map(|sphere| Sphere {
            material: Material::Diffuse {
                albedo: albedo_of(&sphere.name),
            },
            ..sphere
        })
        .collect();
    let painted = common::Scene {
        spheres: painted.into(),
        light: PointLight {
            power: POWER,
            ..white.light
        },
        ..white
    };
    Scene::from(painted)
}
// ANCHOR_END: scene
