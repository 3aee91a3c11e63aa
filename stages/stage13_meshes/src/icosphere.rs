//! A sphere made of triangles: an icosahedron, each of its triangles cut into four
//! again and again, every new vertex pushed out onto the sphere. The test model of
//! chapter 13: the finer it is cut, the closer its image comes to that of the true
//! sphere.

use std::collections::BTreeMap;

use common::glam::DVec3;

use crate::triangle_mesh::TriangleMesh;

/// The unit sphere as `20 * 4^subdivisions` triangles, with the sphere's exact
/// normals (at a point of the unit sphere, the normal is the point).
pub fn icosphere(subdivisions: u32) -> TriangleMesh {
    // The twelve corners of an icosahedron: the cyclic permutations of (0, +-1,
    // +-phi).
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut positions: Vec<DVec3> = [
        (-1.0, phi, 0.0),
        (1.0, phi, 0.0),
        (-1.0, -phi, 0.0),
        (1.0, -phi, 0.0),
        (0.0, -1.0, phi),
        (0.0, 1.0, phi),
        (0.0, -1.0, -phi),
        (0.0, 1.0, -phi),
        (phi, 0.0, -1.0),
        (phi, 0.0, 1.0),
        (-phi, 0.0, -1.0),
        (-phi, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut triangles: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..subdivisions {
        // The vertex at the middle of each edge, made once for the two triangles
        // that share it.
        let mut middles: BTreeMap<(u32, u32), u32> = BTreeMap::new();
        let mut middle = |a: u32, b: u32| {
            *middles.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let p = (positions[a as usize] + positions[b as usize]).normalize();
                positions.push(p);
                positions.len() as u32 - 1
            })
        };
        triangles = triangles
            .iter()
            .flat_map(|&[a, b, c]| {
                let (ab, bc, ca) = (middle(a, b), middle(b, c), middle(c, a));
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    TriangleMesh {
        normals: positions.clone(),
        positions,
        uvs: Vec::new(),
        triangles,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_subdivision_has_four_times_the_triangles_on_the_unit_sphere() {
        for n in 0..4 {
            let mesh = icosphere(n);
            assert_eq!(mesh.triangles.len(), 20 * 4usize.pow(n));
            // Euler: V - E + F = 2 with E = 3F/2.
            assert_eq!(mesh.positions.len(), 2 + mesh.triangles.len() / 2);
            assert!(
                mesh.positions
                    .iter()
                    .all(|p| (p.length() - 1.0).abs() < 1e-15)
            );
        }
    }

    #[test]
    fn its_triangles_face_outwards() {
        let mesh = icosphere(2);
        for index in 0..mesh.triangles.len() {
            let centre: DVec3 = mesh.corners(index).iter().sum::<DVec3>() / 3.0;
            assert!(
                mesh.face_normal(index).dot(centre) > 0.0,
                "triangle {index}"
            );
        }
    }
}
