//! A mesh of triangles: shared corners (vertices), each with a normal and perhaps
//! texture coordinates, and the triangles as three vertex numbers each (chapter
//! 13).

use common::glam::{DVec2, DVec3};

use crate::triangle::{self, TriangleHit};
use common::Ray;

// ANCHOR: triangle_mesh
/// Triangles that share their corners. Vertex `i` is at `positions[i]`, with the
/// unit normal `normals[i]` of the smooth surface the triangles stand for, and,
/// when the model has them, the texture coordinates `uvs[i]`. Each triangle names
/// its three vertices, anticlockwise as seen from the side its normals face.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleMesh {
    /// Where each vertex is.
    pub positions: Vec<DVec3>,
    /// The surface's unit normal at each vertex.
    pub normals: Vec<DVec3>,
    /// Each vertex's texture coordinates `(u, v)`, or nothing if the model has
    /// none.
    pub uvs: Vec<DVec2>,
    /// The three vertices of each triangle.
    pub triangles: Vec<[u32; 3]>,
}
// ANCHOR_END: triangle_mesh

impl TriangleMesh {
    /// A mesh of the given vertices and triangles. Without `normals`, each vertex
    /// gets the area-weighted mean of its triangles' normals ([`smooth_normals`]);
    /// given normals are made unit length, and a zero one replaced by that mean.
    /// `uvs` may be empty.
    ///
    /// An error says what is wrong: a triangle naming a vertex that does not exist,
    /// a number that is not finite, or lists of different lengths.
    pub fn new(
        positions: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        normals: Option<Vec<DVec3>>,
        uvs: Vec<DVec2>,
    ) -> Result<TriangleMesh, String> {
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(format!(
                "vertex {} is not finite: {}",
                i + 1,
                positions[i]
            ));
        }
        let count = positions.len();
        if let Some(t) = triangles
            .iter()
            .position(|corners| corners.iter().any(|&v| v as usize >= count))
        {
            return Err(format!(
                "triangle {} names a vertex beyond the {count} there are",
                t + 1
            ));
        }
        if !uvs.is_empty() && uvs.len() != count {
            return Err(format!(
                "{} texture coordinates for {count} vertices",
                uvs.len()
            ));
        }
        if let Some(i) = uvs.iter().position(|uv| !uv.is_finite()) {
            return Err(format!(
                "the texture coordinates of vertex {} are not finite",
                i + 1
            ));
        }
        let averaged = smooth_normals(&positions, &triangles);
        let normals = match normals {
            None => averaged,
            Some(given) if given.len() != count => {
                return Err(format!(
                    "{} normals for {count} vertices",
                    given.len()
                ));
            }
            Some(given) => {
                if let Some(i) = given.iter().position(|n| !n.is_finite()) {
                    return Err(format!(
                        "the normal of vertex {} is not finite",
                        i + 1
                    ));
                }
                let unit = given.iter().zip(&averaged);
                unit.map(|(n, mean)| n.try_normalize().unwrap_or(*mean))
                    .collect()
            }
        };
        Ok(TriangleMesh {
            positions,
            normals,
            uvs,
            triangles,
        })
    }

    /// The corners of triangle `index`.
    pub fn corners(&self, index: usize) -> [DVec3; 3] {
        self.triangles[index].map(|v| self.positions[v as usize])
    }

    /// The unit normal of the plane of triangle `index`, on the side from which its
    /// corners run anticlockwise (zero for a triangle of no area).
    pub fn face_normal(&self, index: usize) -> DVec3 {
        triangle::area_normal(self.corners(index)).normalize_or_zero()
    }

    // ANCHOR: normal_at
    /// The smooth surface's unit normal at the point `(b1, b2)` of triangle
    /// `index`: the vertices' normals weighted by the barycentric coordinates,
    /// `(1 - b1 - b2) n0 + b1 n1 + b2 n2`, made unit length again. (Where they
    /// cancel out, the plane's normal.)
    pub fn normal_at(&self, index: usize, b1: f64, b2: f64) -> DVec3 {
        let [n0, n1, n2] = self.triangles[index].map(|v| self.normals[v as usize]);
        let blend = (1.0 - b1 - b2) * n0 + b1 * n1 + b2 * n2;
        blend
            .try_normalize()
            .unwrap_or_else(|| self.face_normal(index))
    }
    // ANCHOR_END: normal_at

    /// The texture coordinates at the point `(b1, b2)` of triangle `index`, blended
    /// from its vertices' as the normal is; `None` if the mesh has none.
    pub fn uv_at(&self, index: usize, b1: f64, b2: f64) -> Option<DVec2> {
        if self.uvs.is_empty() {
            return None;
        }
        let [t0, t1, t2] = self.triangles[index].map(|v| self.uvs[v as usize]);
        Some((1.0 - b1 - b2) * t0 + b1 * t1 + b2 * t2)
    }

    /// The lowest and the highest coordinates of the vertices that a triangle
    /// uses (infinite, the wrong way round, for a mesh of no triangle).
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let corners = self.triangles.iter().flatten();
        corners.fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(min, max), &v| {
            let point = self.positions[v as usize];
            (min.min(point), max.max(point))
        })
    }

    // ANCHOR: closest
    /// The triangle the ray meets first, closer than `t_max`, and where: every
    /// triangle is tested (brute force). Of triangles hit at exactly the same
    /// distance, the first wins.
    pub fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        let mut closest = None;
        let mut nearest = t_max;
        for index in 0..self.triangles.len() {
            if let Some(hit) = triangle::intersect(ray, self.corners(index))
                && hit.t < nearest
            {
                nearest = hit.t;
                closest = Some((index, hit));
            }
        }
        closest
    }
    // ANCHOR_END: closest

    /// Whether the ray meets any triangle closer than `t_max`: the question of a
    /// shadow ray, which may stop at the first such triangle.
    pub fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        (0..self.triangles.len()).any(|index| {
            triangle::intersect(ray, self.corners(index))
                .is_some_and(|hit| hit.t < t_max)
        })
    }

    /// The mesh scaled by `scale` (greater than zero), turned by `degrees` about
    /// the y axis (anticlockwise seen from above) and moved by `offset`. Its
    /// normals turn with it: a uniform scale and a rotation keep angles, so a
    /// normal stays a normal.
    pub fn placed(&self, scale: f64, degrees: f64, offset: DVec3) -> TriangleMesh {
        let (sin, cos) = libm::sincos(degrees.to_radians());
        let turn = |v: DVec3| {
            DVec3::new(cos * v.x + sin * v.z, v.y, cos * v.z - sin * v.x)
        };
        TriangleMesh {
            positions: self
                .positions
                .iter()
                .map(|&p| turn(scale * p) + offset)
                .collect(),
            normals: self.normals.iter().map(|&n| turn(n)).collect(),
            uvs: self.uvs.clone(),
            triangles: self.triangles.clone(),
        }
    }

    /// The mesh as the text of an OBJ file: `v`, `vn`, `vt` (when there are texture
    /// coordinates) and `f` lines, numbers written exactly (Rust's shortest round
    /// trip).
    pub fn to_obj(&self) -> String {
        let mut obj = String::new();
        for p in &self.positions {
            obj += &format!("v {} {} {}\n", p.x, p.y, p.z);
        }
        for n in &self.normals {
            obj += &format!("vn {} {} {}\n", n.x, n.y, n.z);
        }
        for t in &self.uvs {
            obj += &format!("vt {} {}\n", t.x, t.y);
        }
        for corners in &self.triangles {
            let [a, b, c] = corners.map(|v| v + 1);
            if self.uvs.is_empty() {
                obj += &format!("f {a}//{a} {b}//{b} {c}//{c}\n");
            } else {
                obj += &format!("f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}\n");
            }
        }
        obj
    }
}

// ANCHOR: smooth_normals
/// A normal for each vertex when the model gives none: the sum of the normals of
/// the triangles around it, each as long as twice the triangle's area (the cross
/// product of two edges, not made unit), then made unit. Large triangles count for
/// more than slivers, so a vertex's normal does not depend on how finely the flat
/// parts next to it happen to be cut.
pub fn smooth_normals(positions: &[DVec3], triangles: &[[u32; 3]]) -> Vec<DVec3> {
    let mut sums = vec![DVec3::ZERO; positions.len()];
    for corners in triangles {
        let area_normal =
            triangle::area_normal(corners.map(|v| positions[v as usize]));
        for &v in corners {
            sums[v as usize] += area_normal;
        }
    }
    sums.iter().map(|sum| sum.normalize_or_zero()).collect()
}
// ANCHOR_END: smooth_normals

#[cfg(test)]
mod tests {
    use super::*;

    /// Two triangles making the unit square in the plane z = 0, facing +z.
    fn square() -> TriangleMesh {
        let positions = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
        ];
        let uvs = positions.iter().map(|p| p.truncate()).collect();
        TriangleMesh::new(positions, vec![[0, 1, 2], [0, 2, 3]], None, uvs).unwrap()
    }

    #[test]
    fn a_flat_mesh_gets_the_plane_normal_at_every_vertex() {
        let mesh = square();
        assert!(mesh.normals.iter().all(|&n| n == DVec3::Z));
        assert_eq!(mesh.normal_at(1, 0.2, 0.3), DVec3::Z);
        assert_eq!(mesh.face_normal(0), DVec3::Z);
    }

    #[test]
    fn vertex_normals_are_weighted_by_area() {
        // A vertex shared by a big triangle facing +z and a small one facing +x.
        let positions = vec![
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::new(0.0, 1.0, 0.0),
        ];
        let triangles = vec![[0, 1, 2], [0, 3, 4]];
        let normals = smooth_normals(&positions, &triangles);
        // Areas 2 and 0.5: cross products (0, 0, 4) and (1, 0, 0), whose sum, made
        // unit, is the normal at vertex 0.
        let expected = DVec3::new(1.0, 0.0, 4.0).normalize();
        assert!((normals[0] - expected).length() < 1e-15, "{}", normals[0]);
        assert_eq!(normals[1], DVec3::Z);
    }

    #[test]
    fn the_closest_triangle_wins_and_ties_go_to_the_first() {
        let mut mesh = square();
        // A copy of the square, 1 below, and the square again (a tie with triangle
        // 0).
        let below = mesh.placed(1.0, 0.0, DVec3::new(0.0, 0.0, -1.0));
        let n = mesh.positions.len() as u32;
        mesh.positions.extend(below.positions);
        mesh.normals.extend(below.normals);
        mesh.uvs.extend(below.uvs);
        mesh.triangles.extend([[n, n + 1, n + 2], [0, 1, 2]]);
        let ray = Ray::new(DVec3::new(0.7, 0.2, 3.0), DVec3::NEG_Z);
        let (index, hit) = mesh.closest(&ray, f64::INFINITY).unwrap();
        assert_eq!((index, hit.t), (0, 3.0));
        assert!(mesh.closest(&ray, 3.0).is_none(), "t_max is a strict bound");
        let from_between = Ray::new(DVec3::new(0.7, 0.2, -0.5), DVec3::NEG_Z);
        assert_eq!(mesh.closest(&from_between, 10.0).unwrap().0, 2);
        assert!(mesh.any_closer(&ray, 3.5) && !mesh.any_closer(&ray, 3.0));
    }

    #[test]
    fn texture_coordinates_blend_across_the_triangle() {
        let mesh = square();
        let uv = mesh.uv_at(0, 0.25, 0.5).unwrap();
        // (1 - 0.75) (0, 0) + 0.25 (1, 0) + 0.5 (1, 1)
        assert_eq!(uv, DVec2::new(0.75, 0.5));
    }

    #[test]
    fn bad_input_is_refused_with_a_reason() {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
        let e = TriangleMesh::new(p.clone(), vec![[0, 1, 3]], None, vec![])
            .unwrap_err();
        assert!(e.contains("triangle 1"), "{e}");
        let mut nan = p.clone();
        nan[1].x = f64::NAN;
        let e = TriangleMesh::new(nan, vec![[0, 1, 2]], None, vec![]).unwrap_err();
        assert!(e.contains("vertex 2"), "{e}");
        let e = TriangleMesh::new(
            p.clone(),
            vec![[0, 1, 2]],
            Some(vec![DVec3::Z]),
            vec![],
        )
        .unwrap_err();
        assert!(e.contains("1 normals for 3 vertices"), "{e}");
        let zero = Some(vec![DVec3::ZERO, DVec3::Z * 3.0, DVec3::Z]);
        let mesh = TriangleMesh::new(p, vec![[0, 1, 2]], zero, vec![]).unwrap();
        assert!(mesh.normals.iter().all(|&n| n == DVec3::Z));
    }

    #[test]
    fn placing_a_mesh_scales_turns_and_moves_it() {
        let mesh = square().placed(2.0, 90.0, DVec3::new(0.0, 5.0, 0.0));
        // A quarter turn about y takes +x to -z and +z to +x.
        assert!((mesh.positions[1] - DVec3::new(0.0, 5.0, -2.0)).length() < 1e-15);
        assert!((mesh.normals[0] - DVec3::X).length() < 1e-15);
    }

    #[test]
    fn the_obj_text_lists_every_vertex_and_triangle() {
        let obj = square().to_obj();
        assert_eq!(obj.lines().filter(|l| l.starts_with("v ")).count(), 4);
        assert!(obj.contains("vt 1 1\n"), "{obj}");
        assert!(obj.ends_with("f 1/1/1 3/3/3 4/4/4\n"), "{obj}");
    }
}
