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
/// Follows every path to its end, one bounce of each in turn.
pub fn follow<P: Path>(scene: &Scene, paths: &mut [P]) {
    loop {
        let mut going = false;
        for path in paths.iter_mut() {
            if let Some(ray) = path.ray() {
                let hit = scene.hit(&ray);
                path.bounce(scene, hit);
                going = true;
            }
        }
        if !going {
            return;
        }
    }
}
// ANCHOR_END: follow
