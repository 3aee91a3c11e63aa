//! Where on its texture a hit is.

use crate::Scene;
use common::glam::DVec2;
use stage13_meshes::{Hit, Surface};

// ANCHOR: uv
/// The texture coordinates of the hit: on a sphere, its longitude and latitude
/// ([`Sphere::uv`](common::Sphere::uv)); on a triangle, its vertices' coordinates
/// blended by the barycentric coordinates of the hit, as the normal is. (A mesh
/// without texture coordinates is refused before rendering if it is textured; it
/// gets `(0, 0)` here.)
pub fn uv(scene: &Scene, hit: &Hit) -> DVec2 {
    match hit.surface {
        Surface::Sphere { index } => scene.spheres[index].uv(hit.point),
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
