//! Where a ray meets the scene.

use glam::DVec3;

use crate::material::Material;
use crate::mesh::Mesh;
use crate::ray::Ray;
use crate::sphere::Sphere;
use crate::triangle::TriangleHit;

// ANCHOR: hit
/// The first surface a ray meets: where, which way the surface faces there, and
/// what it is.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// Distance along the ray.
    pub t: f64,
    /// The point hit.
    pub point: DVec3,
    /// Unit normal of the surface on the side the ray came from, so
    /// `<ray direction, normal> < 0` (on a mesh, the smooth surface's normal, which
    /// may lean past a grazing ray: chapter 13).
    pub normal: DVec3,
    /// The normal of the shape actually hit, on the same side: for a sphere,
    /// `normal`; for a triangle, its plane's. Rays leaving the surface start a
    /// little along this one.
    pub geometric_normal: DVec3,
    /// True when the ray arrived from outside the object (the normal is then its
    /// outward normal), false when it hit the surface from within.
    pub outside: bool,
    /// What the surface does with light.
    pub material: &'a Material,
    /// The object's name in the scene ("floor", "mirror").
    pub name: &'a str,
    /// Which surface of the scene this is.
    pub surface: Surface,
}
// ANCHOR_END: hit

/// Which surface of the scene a hit is on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// The sphere of that index in the scene's list.
    Sphere {
        /// Its index in `Scene::spheres`.
        index: usize,
    },
    /// A triangle of a mesh (chapter 13), and where on it: the point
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

impl<'a> Hit<'a> {
    // ANCHOR: on_sphere
    /// The hit of `ray` on `sphere` (number `index` of the scene) at distance `t`.
    pub fn on_sphere(ray: &Ray, t: f64, index: usize, sphere: &'a Sphere) -> Self {
        let point = ray.at(t);
        let outward = sphere.normal(point);
        // Arriving from outside, the ray goes against the outward normal.
        let outside = outward.dot(ray.direction) < 0.0;
        let normal = if outside { outward } else { -outward };
        Hit {
            t,
            point,
            normal,
            geometric_normal: normal,
            outside,
            material: &sphere.material,
            name: &sphere.name,
            surface: Surface::Sphere { index },
        }
    }
    // ANCHOR_END: on_sphere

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
            t: at.t,
            point: ray.at(at.t),
            normal: side * smooth,
            geometric_normal: side * outward,
            outside,
            material: &mesh.material,
            name: &mesh.name,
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
