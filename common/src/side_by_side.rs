//! Following several paths side by side.
//!
//! A path is a chain: each ray starts where the last one hit, so a processor following one path
//! spends most of its time waiting for the answer to the last scene query. Paths of the same
//! pixel do not depend on each other, so following a few of them in turn, one bounce of each,
//! gives the processor independent work to do while it waits: on the course's machine, four
//! side by side run about as fast as one alone (the book's appendix on speed has the numbers).
//! The light each path gathers is the same as if it were followed alone.

use crate::hit::Hit;
use crate::ray::Ray;
use crate::rays;
use crate::scene::Scene;

/// How many paths to follow side by side: more hide no more waiting.
pub const SIDE_BY_SIDE: usize = 4;

/// A path that [`follow`] can advance, one bounce at a time.
pub trait Path {
    /// The ray the path goes on along, or `None` once it has ended.
    fn ray(&self) -> Option<Ray>;

    /// What the path does at the hit its ray found (`None`: the ray left the scene): gather
    /// light, and choose its next ray or end.
    fn bounce(&mut self, scene: &Scene, hit: Option<Hit<'_>>);
}

// ANCHOR: follow
/// Follows up to four paths to their ends, a bounce of each in turn: the scene query of their
/// four rays at once (one per SIMD lane), then what each path does at its hit.
///
/// # Panics
///
/// If there are more than [`SIDE_BY_SIDE`] paths, or none.
pub fn follow<P: Path>(scene: &Scene, paths: &mut [P]) {
    assert!(
        (1..=SIDE_BY_SIDE).contains(&paths.len()),
        "1 to {SIDE_BY_SIDE} paths side by side"
    );
    let Some(first) = paths[0].ray() else { return };
    // A lane without a path of its own repeats the first ray; its answer is not used.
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
        let closest = scene.spheres.closest_of_four(&rays);
        for (lane, path) in paths.iter_mut().enumerate() {
            if going[lane] {
                let hit = closest[lane].map(|(index, t)| scene.hit_at(&rays[lane], index, t));
                path.bounce(scene, hit);
            }
        }
    }
}
// ANCHOR_END: follow
