//! Counting the rays traced, for the line a stage prints after rendering.
//!
//! Every ray goes through one of the scene's two queries, [`Scene::hit`](crate::Scene::hit) and
//! [`Scene::blocks`](crate::Scene::blocks), which count it here: camera rays, bounces and shadow
//! rays alike. Each thread keeps its own count, so counting costs no synchronisation.

use std::cell::Cell;

thread_local! {
    static TRACED: Cell<u64> = const { Cell::new(0) };
}

/// Counts one ray traced by this thread.
#[inline]
pub fn count() {
    TRACED.with(|traced| traced.set(traced.get() + 1));
}

/// The rays this thread traced since the last call; the count starts again from zero.
pub fn take() -> u64 {
    TRACED.with(|traced| traced.replace(0))
}

/// Counts `n` rays traced by this thread.
#[inline]
pub fn count_many(n: u64) {
    TRACED.with(|traced| traced.set(traced.get() + n));
}
