//! Following several paths side by side.
//!
//! A path is a chain: each ray starts where the last one hit, so a processor
//! following one path spends much of its time waiting for the answer to the last
//! scene query. Paths of the same pixel do not depend on each other, so following
//! several of them in turn, one bounce of each, gives the processor independent
//! work to do while it waits; and their rays, four at a time, fill the lanes of one
//! SIMD query ([`Packed::closest_of_four`](crate::packed::Packed::closest_of_four)). The
//! light each path gathers is the same as if it were followed alone. The book's
//! appendix on speed has the measurements.

use common::{Hit, Ray, rays};

use crate::packed_scene::PackedScene;

/// How many paths to follow side by side, a multiple of four. Measured on the
/// course's machine (figure 12, 512 x 512): 4 give 0.054 s per sample, 8 give
/// 0.050, 16 give 0.043, 32 no better.
pub const SIDE_BY_SIDE: usize = 16;

/// A path that [`follow`] can advance, one bounce at a time.
pub trait Path {
    /// The ray the path goes on along, or `None` once it has ended.
    fn ray(&self) -> Option<Ray>;

    /// What the path does at the hit its ray found (`None`: the ray left the
    /// scene): gather light, and choose its next ray or end.
    fn bounce(&mut self, scene: &PackedScene, hit: Option<Hit<'_>>);
}

// ANCHOR: follow
/// Follows up to [`SIDE_BY_SIDE`] paths to their ends, a bounce of each in turn:
/// the scene queries of all their rays, four at once (one per SIMD lane), then what
/// each path does at its hit.
///
/// # Panics
///
/// If there are more than [`SIDE_BY_SIDE`] paths, or none.
pub fn follow<P: Path>(scene: &PackedScene, paths: &mut [P]) {
    assert!(
        (1..=SIDE_BY_SIDE).contains(&paths.len()),
        "1 to {SIDE_BY_SIDE} paths side by side"
    );
    let Some(first) = paths[0].ray() else { return };
    // A lane without a path of its own repeats the first ray; its answer is not
    // used.
    let mut rays = [first; SIDE_BY_SIDE];
    let mut going = [false; SIDE_BY_SIDE];
    loop {
        let mut live = 0;
        for (lane, path) in paths.iter().enumerate() {
            going[lane] = match path.ray() {
                Some(ray) => {
                    rays[lane] = ray;
                    live += 1;
                    true
                }
                None => false,
            };
        }
        if live == 0 {
            return;
        }
        rays::count_many(live);
        let mut closest = [None; SIDE_BY_SIDE];
        for (chunk, answers) in closest.chunks_exact_mut(4).enumerate() {
            let lanes = 4 * chunk..4 * chunk + 4;
            if going[lanes.clone()].contains(&true) {
                let four: &[Ray; 4] = rays[lanes].try_into().expect("four lanes");
                answers.copy_from_slice(&scene.packed.closest_of_four(four));
            }
        }
        for (lane, path) in paths.iter_mut().enumerate() {
            if going[lane] {
                let hit = closest[lane].map(|(index, t)| {
                    Hit::on_sphere(&rays[lane], t, index, &scene.spheres[index])
                });
                path.bounce(scene, hit);
            }
        }
    }
}
// ANCHOR_END: follow
