//! Where a ray meets a scene with meshes: chapter 1's hit, and which triangle it
//! is on.

use std::ops::Deref;

use crate::mesh::Mesh;
use crate::triangle::TriangleHit;
use common::{DVec3, Ray};

// ANCHOR: hit
/// The first surface a ray meets, sphere or triangle: chapter 1's hit, whose
/// `normal` is, on a mesh, the smooth surface's (it may lean past a grazing ray),
/// with the normal of the shape actually hit and which surface that is. `hit.t`,
/// `hit.normal` and the rest read as before (`Deref`).
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// Chapter 1's hit: where, the (smooth) normal, the side, the material, the
    /// name.
    pub earlier: common::Hit<'a>,
    /// The normal of the shape actually hit, on the same side: for a sphere,
    /// `normal`; for a triangle, its plane's. Rays leaving the surface start a
    /// little along this one.
    pub geometric_normal: DVec3,
    /// Which surface of the scene this is.
    pub surface: Surface,
}
// ANCHOR_END: hit

impl<'a> Deref for Hit<'a> {
    type Target = common::Hit<'a>;

    fn deref(&self) -> &common::Hit<'a> {
        &self.earlier
    }
}

// ANCHOR: surface
/// Which surface of the scene a hit is on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// The sphere of that index in the scene's list.
    Sphere {
        /// Its index in `Scene::spheres`.
        index: usize,
    },
    /// A triangle of a mesh, and where on it: the point
    /// `(1 - b1 - b2) p0 + b1 p1 + b2 p2` of its corners.
    Triangle {
        /// The mesh's index in `Scene::meshes`.
        mesh: usize,
        /// The triangle's index in the mesh.
        index: usize,
        /// The weight of its second corner.
        b1: f64,
        /// The weight of its third corner.
        b2: f64,
    },
}
// ANCHOR_END: surface

impl<'a> Hit<'a> {
    // ANCHOR: of_sphere
    /// A hit on a sphere, as chapter 1 makes it: both normals are the sphere's.
    pub fn of_sphere(hit: common::Hit<'a>) -> Self {
        Hit {
            earlier: hit,
            geometric_normal: hit.normal,
            surface: Surface::Sphere { index: hit.index },
        }
    }
    // ANCHOR_END: of_sphere

    // ANCHOR: on_triangle
    /// The hit of `ray` on triangle `index` of `mesh` (number `mesh_index` of the
    /// scene), at the distance and barycentric coordinates `at`. The normal is the
    /// smooth surface's, blended from the vertices'; the side the vertices' normals
    /// face is the mesh's outside.
    pub fn on_triangle(
        ray: &Ray,
        at: TriangleHit,
        mesh_index: usize,
        index: usize,
        mesh: &'a Mesh,
    ) -> Self {
        let triangles = &mesh.triangles;
        let smooth = triangles.normal_at(index, at.b1, at.b2);
        let face = triangles.face_normal(index);
        // The plane's normal, turned to the side the vertices' normals face.
        let outward = if face.dot(smooth) < 0.0 { -face } else { face };
        let outside = outward.dot(ray.direction) < 0.0;
        let side = if outside { 1.0 } else { -1.0 };
        Hit {
            earlier: common::Hit {
                t: at.t,
                point: ray.at(at.t),
                normal: side * smooth,
                outside,
                material: &mesh.material,
                name: &mesh.name,
                index: mesh_index, // its place in `scene.meshes`
            },
            geometric_normal: side * outward,
            surface: Surface::Triangle {
                mesh: mesh_index,
                index,
                b1: at.b1,
                b2: at.b2,
            },
        }
    }
    // ANCHOR_END: on_triangle
}
