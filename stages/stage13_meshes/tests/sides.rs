//! The rule of sides (`stage13_meshes::leaves`) changes a path only where a smooth
//! normal leans away from its triangle's plane: on a mesh shaded flat, every path of
//! the chapter's loop brings back what the loop without the rule
//! (`--mistake through-the-plane`) brings back, to the bit; on a smooth one, some do
//! not, and those the rule changes it makes darker, never brighter in the mean.

use std::sync::Arc;

use common::random::PixelRng;
use common::{DVec3, Stage};
use stage13_meshes::{
    Centre, Scene, Stage13, TriangleMesh, path, path_through_the_plane,
};

/// The chapter's room with a coarse icosphere (80 triangles) in the middle.
fn room() -> Scene {
    let stage = Stage13 {
        centre: Centre::Icosphere,
        detail: Some(1),
        ..Stage13::default()
    };
    stage.scene()
}

/// The same triangles, each corner carrying its triangle's own normal.
fn flat(mesh: &TriangleMesh) -> TriangleMesh {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for t in 0..mesh.triangles.len() {
        positions.extend(mesh.corners(t));
        normals.extend([mesh.face_normal(t); 3]);
    }
    let triangles = (0..mesh.triangles.len() as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    TriangleMesh::new(positions, triangles, Some(normals), Vec::new())
        .expect("a mesh")
}

/// The sums, over paths through the room's pixels at 24 x 24, of what each loop
/// brings back, and how many paths differ between the two.
fn both_loops(scene: &Scene) -> (DVec3, DVec3, usize) {
    let camera = scene.camera.rays(24, 24);
    let (mut ruled, mut unruled, mut differ) = (DVec3::ZERO, DVec3::ZERO, 0);
    for y in 0..24 {
        for x in 0..24 {
            for sample in 0..8 {
                let ray = camera.through_pixel(x, y);
                let mut rng = PixelRng::new(0, x, y, sample);
                let a = path(scene, ray, &mut rng, 1e-4, false, |_, hit| hit);
                let mut rng = PixelRng::new(0, x, y, sample);
                let b = path_through_the_plane(scene, ray, &mut rng, 1e-4, false);
                ruled += a;
                unruled += b;
                differ += usize::from(a != b);
            }
        }
    }
    (ruled, unruled, differ)
}

#[test]
fn on_a_mesh_shaded_flat_the_rule_changes_no_path() {
    let mut scene = room();
    let triangles = flat(&scene.meshes[0].triangles);
    scene.meshes[0].triangles = Arc::new(triangles);
    let (ruled, unruled, differ) = both_loops(&scene);
    assert_eq!(differ, 0);
    assert_eq!(ruled, unruled);
}

#[test]
fn on_a_smooth_mesh_the_rule_ends_paths_that_would_scatter_twice() {
    let (ruled, unruled, differ) = both_loops(&room());
    assert!(differ > 0, "no path met its own triangle again");
    // What the rule removes is light the second scattering added.
    assert!(
        ruled.max_element() < unruled.max_element(),
        "{ruled} {unruled}"
    );
    eprintln!(
        "{differ} of {} paths changed; the sum {unruled} became {ruled}",
        24 * 24 * 8
    );
}
