//! The scene of chapter 5: chapter 4's room with a mirror sphere beside the centre
//! one.

use common::{DVec3, Material, Sphere};
use stage2_spheres::Scene;

/// Where the centre of a sphere of radius 10 stands, at `x` and `z`, when it rests
/// on the floor: 1000 from the floor sphere's centre, the sum of their radii (990 +
/// 10).
pub fn on_the_floor(x: f64, z: f64) -> DVec3 {
    DVec3::new(x, -1000.0 + (1000.0 * 1000.0 - x * x - z * z).sqrt(), z)
}

// ANCHOR: scene
/// The mirror sphere: the size of the centre sphere, on the floor to its left and a
/// little back.
pub fn mirror_sphere() -> Sphere {
    Sphere::new("mirror", on_the_floor(-21.0, -8.0), 10.0, Material::Mirror)
}

/// Chapter 4's scene with the mirror sphere added, and five bounces for the rays it
/// reflects.
pub fn scene() -> Scene {
    let mut scene = stage4_shadows::scene();
    let mut spheres = scene.spheres.to_vec();
    spheres.insert(1, mirror_sphere());
    scene.spheres = spheres.into();
    scene.bounces = 5;
    scene
}
// ANCHOR_END: scene

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sphere_on_the_floor_touches_it() {
        let floor = DVec3::new(0.0, -1000.0, 0.0);
        for (x, z) in [(0.0, 0.0), (-21.0, -8.0), (21.0, -8.0)] {
            let center = on_the_floor(x, z);
            assert!(((center - floor).length() - 1000.0).abs() < 1e-9);
        }
        assert_eq!(on_the_floor(0.0, 0.0), DVec3::ZERO);
    }
}
