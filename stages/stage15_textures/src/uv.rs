//! Where on its texture a hit is.

use std::f64::consts::{PI, TAU};

use common::Sphere;
use common::glam::{DVec2, DVec3};
use stage13_meshes::{Hit, Surface};

use crate::Scene;

// ANCHOR: sphere_uv
/// The texture coordinates of `point` on the sphere, as on a globe: `u` the
/// longitude, from 0 to 1 around the vertical axis, 0.5 facing +z (the course's
/// camera) and growing towards +x; `v` the latitude, from 0 at the bottom (-y) to
/// 1 at the top.
pub fn sphere_uv(sphere: &Sphere, point: DVec3) -> DVec2 {
    let n = sphere.normal(point);
    let longitude = libm::atan2(n.x, n.z); // from -pi to pi, 0 facing +z
    // 0 at the top, pi at the bottom.
    let polar = libm::acos(n.y.clamp(-1.0, 1.0));
    DVec2::new(0.5 + longitude / TAU, 1.0 - polar / PI)
}
// ANCHOR_END: sphere_uv

// ANCHOR: uv
/// The texture coordinates of the hit: on a sphere, its longitude and latitude
/// ([`sphere_uv`]); on a triangle, its vertices' coordinates blended by the
/// barycentric coordinates of the hit, as the normal is. (A mesh without texture
/// coordinates is refused before rendering if it is textured; it gets `(0, 0)`
/// here.)
pub fn uv(scene: &Scene, hit: &Hit) -> DVec2 {
    match hit.surface {
        Surface::Sphere { index } => sphere_uv(&scene.spheres[index], hit.point),
        Surface::Triangle {
            mesh,
            index,
            b1,
            b2,
        } => {
            let triangles = &scene.meshes[mesh].triangles;
            triangles.uv_at(index, b1, b2).unwrap_or_default()
        }
    }
}
// ANCHOR_END: uv

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_coordinates_run_around_and_up_the_sphere() {
        let sphere = Sphere::new(
            "",
            DVec3::new(1.0, 2.0, 3.0),
            2.0,
            common::Material::Mirror,
        );
        let at = |d: DVec3| sphere_uv(&sphere, sphere.center + 2.0 * d);
        assert_eq!(at(DVec3::Z), DVec2::new(0.5, 0.5));
        assert_eq!(at(DVec3::X), DVec2::new(0.75, 0.5));
        assert_eq!(at(DVec3::NEG_X), DVec2::new(0.25, 0.5));
        assert_eq!(at(DVec3::Y).y, 1.0);
        assert_eq!(at(DVec3::NEG_Y).y, 0.0);
    }
}
