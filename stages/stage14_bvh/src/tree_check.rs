//! `stage14_bvh --check-tree N`: the course's check of a tree, run by the stage's own
//! binary (so that `cargo learn check` tries the learner's tree, not the book's). N
//! seeded random rays through each mesh of the scene are asked of the tree and of every
//! triangle (chapter 13's `TriangleMesh::closest`, and `any_closer` for the shadow
//! ray's question); a right tree gives the same answers to the bit: the same
//! triangle, distance and barycentric coordinates. Not part of the chapter's listings:
//! it is the tool's, like the command line.

use common::random::PixelRng;
use common::{DVec3, Ray};
use stage13_meshes::Scene;

use crate::Stage14;

/// The most disagreements written out; the rest are counted.
const SHOWN: usize = 5;

/// The disagreements of the trees `stage` builds with testing every triangle, over
/// `rays` random rays through each mesh of `scene`: the number of rays that
/// disagree, and a line for each of the first few.
pub fn disagreements(
    stage: &Stage14,
    scene: &Scene,
    rays: u32,
) -> (usize, Vec<String>) {
    // The trees `stage` builds now, not any the scene was made with.
    let mut bare = scene.clone();
    for mesh in &mut bare.meshes {
        mesh.accelerator = None;
    }
    let scene = stage.with_bvhs(&bare);
    let mut count = 0;
    let mut lines = Vec::new();
    for (m, mesh) in scene.meshes.iter().enumerate() {
        let triangles = &mesh.triangles;
        let (low, high) = triangles.bounds();
        let size = high - low;
        for k in 0..rays {
            let mut rng = PixelRng::new(14, m as u32, 0, k);
            let mut point = |spread: f64| {
                let r = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform());
                low - spread * size + (1.0 + 2.0 * spread) * r * size
            };
            let origin = point(0.5);
            let target = point(0.0);
            if target == origin {
                continue;
            }
            let ray = Ray::new(origin, (target - origin).normalize());
            let tree = mesh.closest(&ray, f64::INFINITY);
            let every = triangles.closest(&ray, f64::INFINITY);
            let reach = every.map_or(f64::INFINITY, |(_, hit)| hit.t);
            let shadow_tree = [
                mesh.any_closer(&ray, reach),
                mesh.any_closer(&ray, f64::INFINITY),
            ];
            let shadow_every = [
                triangles.any_closer(&ray, reach),
                triangles.any_closer(&ray, f64::INFINITY),
            ];
            if tree == every && shadow_tree == shadow_every {
                continue;
            }
            count += 1;
            if lines.len() < SHOWN {
                let said = |answer: Option<(
                    usize,
                    stage13_meshes::triangle::TriangleHit,
                )>| match answer {
                    Some((index, hit)) => format!(
                        "triangle {index} at t = {:?} (b1 = {:?}, b2 = {:?})",
                        hit.t, hit.b1, hit.b2
                    ),
                    None => "no triangle".to_string(),
                };
                lines.push(if tree != every {
                    format!(
                        "meshes[{m}], ray {k} from {:?} along {:?}: your tree's closest hit is {}; every triangle tested gives {}",
                        origin.to_array(),
                        ray.direction.to_array(),
                        said(tree),
                        said(every)
                    )
                } else {
                    format!(
                        "meshes[{m}], ray {k} from {:?} along {:?}: your tree says a triangle is in the way before t = {reach:?}: {}, then before infinity: {}; every triangle tested says {} and {}",
                        origin.to_array(),
                        ray.direction.to_array(),
                        shadow_tree[0],
                        shadow_tree[1],
                        shadow_every[0],
                        shadow_every[1]
                    )
                });
            }
        }
    }
    (count, lines)
}

/// What the binary does with `--check-tree N`: prints the disagreements and a count,
/// and exits with 0 if there are none, 1 if there are.
pub fn main(stage: &Stage14, scene: &Scene, rays: u32) -> std::process::ExitCode {
    let (count, lines) = disagreements(stage, scene, rays);
    for line in &lines {
        println!("{line}");
    }
    let meshes = scene.meshes.len();
    println!(
        "{count} of {} rays disagree with testing every triangle ({rays} through each of {meshes} meshes)",
        u64::from(rays) * meshes as u64
    );
    std::process::ExitCode::from(u8::from(count > 0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Mistake;
    use common::Stage;

    #[test]
    fn the_book_s_tree_agrees_and_the_centre_boxes_tree_does_not() {
        let stage = Stage14::default();
        let scene = stage.scene();
        assert_eq!(disagreements(&stage, &scene, 400), (0, Vec::new()));
        let wrong = Stage14 {
            mistake: Some(Mistake::CentreBoxes),
            ..Stage14::default()
        };
        let (count, lines) = disagreements(&wrong, &scene, 400);
        assert!(
            count > 0 && lines[0].contains("your tree's closest hit is"),
            "{lines:?}"
        );
    }
}
