//! The Utah teapot (Martin Newell, 1975), made of triangles from its 32 bicubic
//! Bezier patches.
//!
//! The patches are those of POV-Ray's `teapot.inc` (Alexander Enzmann's
//! adaptation), embedded from `common/models/teapot.inc` as Debian's package
//! `povray-examples` ships it: 16 control points per patch, written `<x, y, z>`,
//! with z up: the rim (patches 0 to 3), the body (4 to 11), the handle (12 to 15),
//! the spout (16 to 19), the lid (20 to 27) and the bottom (28 to 31). A patch is
//! the surface `P(u, v) = sum of B_i(v) B_j(u) P_ij` over its 4 x 4 control points,
//! with the cubic Bernstein polynomials `B_0 = (1-t)^3`, `B_1 = 3t(1-t)^2`,
//! `B_2 = 3t^2(1-t)`, `B_3 = t^3`. Cutting each patch into a grid of
//! `steps x steps` squares, each of two triangles, gives a mesh whose vertices lie
//! exactly on the surface, with its exact normals (the cross product of the two
//! derivatives) and the patch's own `(u, v)` as texture coordinates.

use common::glam::{DVec2, DVec3};

use crate::triangle_mesh::TriangleMesh;

/// POV-Ray's definition of the teapot, with its licence (CC-BY 3.0) at the top.
pub const TEAPOT_INC: &str = include_str!("../../../common/models/teapot.inc");

/// The patches of the teapot: 16 control points each, row by row, in the file's
/// z-up frame.
pub fn patches() -> Vec<[DVec3; 16]> {
    // Every `<x, y, z>` of the file is a control point, in order; nothing else is
    // in brackets.
    let points: Vec<DVec3> = TEAPOT_INC
        .split('<')
        .skip(1)
        .filter_map(|rest| {
            let inside = &rest[..rest.find('>')?];
            let numbers: Vec<f64> = inside
                .split(',')
                .map(|n| n.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .ok()?;
            (numbers.len() == 3).then(|| DVec3::from_slice(&numbers))
        })
        .collect();
    points
        .chunks_exact(16)
        .map(|patch| std::array::from_fn(|i| patch[i]))
        .collect()
}

/// The cubic Bernstein polynomials at `t`, and their derivatives.
fn bernstein(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [
            -3.0 * s * s,
            3.0 * s * s - 6.0 * t * s,
            6.0 * t * s - 3.0 * t * t,
            3.0 * t * t,
        ],
    )
}

// ANCHOR: patch_point
/// The point of the patch at `(u, v)` and the two derivatives there, `dP/du` and
/// `dP/dv`.
pub fn patch_point(patch: &[DVec3; 16], u: f64, v: f64) -> (DVec3, DVec3, DVec3) {
    let (bu, du) = bernstein(u);
    let (bv, dv) = bernstein(v);
    let (mut point, mut along_u, mut along_v) =
        (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
    for i in 0..4 {
        for j in 0..4 {
            let p = patch[4 * i + j];
            point += bv[i] * bu[j] * p;
            along_u += bv[i] * du[j] * p;
            along_v += dv[i] * bu[j] * p;
        }
    }
    (point, along_u, along_v)
}
// ANCHOR_END: patch_point

/// The unit normal of the patch at `(u, v)`: `dP/du x dP/dv` made unit. Where a row
/// of control points is one point (the top of the lid), a derivative vanishes; the
/// normal there is the limit, taken a tiny step inside the patch.
fn patch_normal(patch: &[DVec3; 16], u: f64, v: f64) -> DVec3 {
    let (_, along_u, along_v) = patch_point(patch, u, v);
    let normal = along_u.cross(along_v);
    if normal.length_squared() > 1e-20 {
        return normal.normalize();
    }
    let inside = |t: f64| 0.5 + (t - 0.5) * (1.0 - 1e-6);
    let (_, along_u, along_v) = patch_point(patch, inside(u), inside(v));
    along_u.cross(along_v).normalize_or_zero()
}

/// From the file's frame (z up) to the course's (y up, the spout towards +x).
fn y_up(p: DVec3) -> DVec3 {
    DVec3::new(p.x, p.z, -p.y)
}

// ANCHOR: tessellate
/// The teapot as triangles: each patch cut into `steps x steps` squares of its
/// `(u, v)` square, each square two triangles. The vertices lie on the patch,
/// with its exact normal and its `(u, v)`. Triangles of no area (where a patch's
/// edge is a single point) are left out. `steps` of 0 counts as 1. The teapot
/// stands on the plane y = 0, 3.15 units high.
pub fn tessellate(steps: u32) -> TriangleMesh {
    let n = steps.max(1);
    let (mut positions, mut normals, mut uvs) =
        (Vec::new(), Vec::new(), Vec::new());
    let mut triangles = Vec::new();
    for patch in patches() {
        let first = positions.len() as u32;
        for i in 0..=n {
            for j in 0..=n {
                let (u, v) =
                    (f64::from(j) / f64::from(n), f64::from(i) / f64::from(n));
                let (point, _, _) = patch_point(&patch, u, v);
                positions.push(y_up(point));
                normals.push(y_up(patch_normal(&patch, u, v)));
                uvs.push(DVec2::new(u, v));
            }
        }
        let vertex = |i: u32, j: u32| first + i * (n + 1) + j;
        for i in 0..n {
            for j in 0..n {
                let (a, b) = (vertex(i, j), vertex(i, j + 1));
                let (c, d) = (vertex(i + 1, j + 1), vertex(i + 1, j));
                // Anticlockwise seen along the normal.
                triangles.extend([[a, b, c], [a, c, d]]);
            }
        }
    }
    // Where a patch's edge is one point, its vertices differ by rounding only:
    // slivers with no true area, and a normal of rounding errors. (The cross
    // product of two edges is at most the longest edge squared; a sliver's is ten
    // orders of magnitude below.)
    triangles.retain(|corners| {
        let [p0, p1, p2] = corners.map(|v| positions[v as usize]);
        let longest = [p1 - p0, p2 - p1, p0 - p2].map(|e| e.length_squared());
        (p1 - p0).cross(p2 - p0).length()
            > 1e-10 * longest[0].max(longest[1]).max(longest[2])
    });
    TriangleMesh {
        positions,
        normals,
        uvs,
        triangles,
    }
}
// ANCHOR_END: tessellate

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_has_32_patches_of_16_points() {
        let patches = patches();
        assert_eq!(patches.len(), 32);
        assert_eq!(patches[0][0], DVec3::new(1.4, 0.0, 2.4));
        // The last point of the file.
        assert_eq!(patches[31][15], DVec3::new(1.5, 0.0, 0.15));
    }

    #[test]
    fn the_corners_of_a_patch_are_its_corner_control_points() {
        for patch in patches() {
            for (u, v, corner) in
                [(0.0, 0.0, 0), (1.0, 0.0, 3), (0.0, 1.0, 12), (1.0, 1.0, 15)]
            {
                let (point, _, _) = patch_point(&patch, u, v);
                assert!((point - patch[corner]).length() < 1e-12);
            }
        }
    }

    #[test]
    fn it_stands_on_y_0_and_its_body_faces_outwards() {
        let (min, max) = tessellate(4).bounds();
        assert!(min.y.abs() < 1e-12 && (max.y - 3.15).abs() < 1e-12);
        // Patches 0 to 3 are the rim, 4 to 11 the body, 12 to 15 the handle, 16 to
        // 19 the spout, 20 to 27 the lid, 28 to 31 the bottom. Across the body, the
        // normals point away from the vertical axis.
        for patch in &patches()[4..12] {
            for (u, v) in [(0.1, 0.1), (0.5, 0.5), (0.9, 0.3), (0.2, 0.9)] {
                let (p, _, _) = patch_point(patch, u, v);
                let away = DVec3::new(p.x, p.y, 0.0).normalize();
                assert!(patch_normal(patch, u, v).dot(away) > 0.3, "at {p}");
            }
        }
    }

    #[test]
    fn every_normal_is_unit_and_agrees_with_its_triangles() {
        let mesh = tessellate(6);
        assert!(
            mesh.normals
                .iter()
                .all(|n| (n.length() - 1.0).abs() < 1e-12)
        );
        for index in 0..mesh.triangles.len() {
            let face = mesh.face_normal(index);
            let smooth = mesh.normal_at(index, 1.0 / 3.0, 1.0 / 3.0);
            assert!(
                face.dot(smooth) > 0.0,
                "triangle {index}: {face} vs {smooth}"
            );
        }
    }
}
