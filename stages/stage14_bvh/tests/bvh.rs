//! The BVH gives exactly the hits of testing every triangle (proptest): the same
//! triangle, the same distance and barycentric coordinates to the bit, and the same
//! answer to the shadow ray's question, for random meshes and rays. The meshes
//! include flat ones (every triangle in one plane, so boxes of no thickness) and
//! ones on a grid, whose shared edges and corners rays along the axes pass exactly
//! through (ties between triangles).

use common::{DVec3, Ray};
use proptest::prelude::*;
use stage13_meshes::TriangleMesh;
use stage14_bvh::Bvh;

fn point(range: f64) -> impl Strategy<Value = DVec3> {
    (-range..range, -range..range, -range..range)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn mesh_of(corners: Vec<[DVec3; 3]>) -> TriangleMesh {
    let positions: Vec<DVec3> = corners.iter().flatten().copied().collect();
    let triangles = (0..corners.len() as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    TriangleMesh::new(positions, triangles, None, Vec::new()).expect("a valid mesh")
}

/// Triangles anywhere: big, small, overlapping.
fn soup() -> impl Strategy<Value = TriangleMesh> {
    let triangle = (point(10.0), point(3.0), point(3.0))
        .prop_map(|(a, e1, e2)| [a, a + e1, a + e2]);
    prop::collection::vec(triangle, 1..120).prop_map(mesh_of)
}

/// Triangles all in the plane `axis = level`: every box of the tree is flat.
fn flat() -> impl Strategy<Value = TriangleMesh> {
    let corner = (-10.0..10.0f64, -10.0..10.0f64);
    let triangle = (corner.clone(), corner.clone(), corner);
    (
        0..3usize,
        -5.0..5.0f64,
        prop::collection::vec(triangle, 1..80),
    )
        .prop_map(|(axis, level, triangles)| {
            let lift = |(a, b): (f64, f64)| {
                let mut v = [a, b, level];
                v.swap(2, axis); // the coordinate along `axis` is `level`
                DVec3::from_array(v)
            };
            mesh_of(
                triangles
                    .into_iter()
                    .map(|(a, b, c)| [lift(a), lift(b), lift(c)])
                    .collect(),
            )
        })
}

/// Unit squares of a grid, two triangles each, on the faces of cells of an integer
/// lattice: rays along the axes through lattice points cross shared edges and
/// corners exactly.
fn grid() -> impl Strategy<Value = TriangleMesh> {
    let square = (0..3usize, -4..4i32, -4..4i32, -4..4i32);
    prop::collection::vec(square, 1..60).prop_map(|squares| {
        let mut corners = Vec::new();
        for (axis, a, b, c) in squares {
            let base = DVec3::new(f64::from(a), f64::from(b), f64::from(c));
            let (u, v) = match axis {
                0 => (DVec3::Y, DVec3::Z),
                1 => (DVec3::Z, DVec3::X),
                _ => (DVec3::X, DVec3::Y),
            };
            corners.push([base, base + u, base + u + v]);
            corners.push([base, base + u + v, base + v]);
        }
        mesh_of(corners)
    })
}

fn mesh() -> impl Strategy<Value = TriangleMesh> {
    prop_oneof![soup(), flat(), grid()]
}

/// Rays from anywhere: in random directions, along the axes, from lattice points
/// (half of them through the grid's edges and corners), and towards a vertex of the
/// mesh.
fn ray(target: DVec3) -> impl Strategy<Value = Ray> {
    let axis = prop_oneof![
        Just(DVec3::X),
        Just(DVec3::NEG_X),
        Just(DVec3::Y),
        Just(DVec3::NEG_Y),
        Just(DVec3::Z),
        Just(DVec3::NEG_Z),
    ];
    let lattice = (-6..6i32, -6..6i32, -6..6i32)
        .prop_map(|(x, y, z)| DVec3::new(f64::from(x), f64::from(y), f64::from(z)));
    let half = |p: DVec3| p + DVec3::splat(0.5);
    let random = point(1.0)
        .prop_filter("long enough to normalise", |d| d.length() > 1e-3)
        .prop_map(|d| d.normalize());
    prop_oneof![
        (point(15.0), random).prop_map(|(o, d)| Ray::new(o, d)),
        (point(15.0), axis.clone()).prop_map(|(o, d)| Ray::new(o, d)),
        (lattice.clone(), axis.clone()).prop_map(|(o, d)| Ray::new(o, d)),
        (lattice, axis).prop_map(move |(o, d)| Ray::new(half(o), d)),
        point(15.0)
            .prop_filter("not at the target", move |o| (target - *o).length()
                > 1e-3)
            .prop_map(move |o| Ray::new(o, (target - o).normalize())),
    ]
}

fn case() -> impl Strategy<Value = (TriangleMesh, Vec<(Ray, f64)>)> {
    mesh().prop_flat_map(|mesh| {
        let target = mesh.positions[0];
        let rays = prop::collection::vec((ray(target), 0.0..40.0f64), 30);
        (Just(mesh), rays)
    })
}

/// A hit, bit by bit.
fn bits(
    hit: Option<(usize, stage13_meshes::triangle::TriangleHit)>,
) -> Option<(usize, [u64; 3])> {
    hit.map(|(i, h)| (i, [h.t.to_bits(), h.b1.to_bits(), h.b2.to_bits()]))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn the_bvh_finds_exactly_the_hits_of_brute_force((mesh, rays) in case()) {
        let bvh = Bvh::build(&mesh);
        for (ray, t_max) in rays {
            for limit in [f64::INFINITY, t_max] {
                let brute = bits(mesh.closest(&ray, limit));
                let tree = bits(bvh.closest(&ray, limit));
                prop_assert_eq!(tree, brute, "ray {:?}, t_max {}", ray, limit);
                prop_assert_eq!(
                    bvh.any_closer(&ray, limit),
                    mesh.any_closer(&ray, limit),
                    "ray {:?}, t_max {}", ray, limit
                );
            }
        }
    }
}

#[test]
fn ties_on_shared_edges_go_to_the_first_triangle_as_in_brute_force() {
    // A row of unit squares in z = 0; rays straight down through the shared edges
    // and corners.
    let mut corners = Vec::new();
    for i in 0..10 {
        let base = DVec3::new(f64::from(i), 0.0, 0.0);
        corners.push([base, base + DVec3::X, base + DVec3::X + DVec3::Y]);
        corners.push([base, base + DVec3::X + DVec3::Y, base + DVec3::Y]);
    }
    // So that the first triangle in the list is not the first in space.
    corners.reverse();
    let mesh = mesh_of(corners);
    let bvh = Bvh::build(&mesh);
    for i in 0..=20 {
        let ray = Ray::new(DVec3::new(f64::from(i) * 0.5, 0.5, 3.0), DVec3::NEG_Z);
        let brute = bits(mesh.closest(&ray, f64::INFINITY));
        assert!(brute.is_some());
        assert_eq!(
            bits(bvh.closest(&ray, f64::INFINITY)),
            brute,
            "x = {}",
            f64::from(i) * 0.5
        );
    }
}
