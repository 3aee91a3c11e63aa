//! Counting the rays traced, for the line a stage prints after rendering.
//!
//! Every ray of the chapters' code goes through [`Scene::hit`](crate::Scene::hit),
//! which counts it here: camera rays, bounces and shadow rays alike. The fast
//! engine of chapter 8 counts its rays itself, with [`count_many`] and [`count`].
//! Each thread keeps its own count, so counting costs no synchronisation; the
//! render loop collects the counts row by row.

use std::cell::Cell;

// ANCHOR: count
thread_local! {
    static TRACED: Cell<u64> = const { Cell::new(0) };
}

/// Counts one ray traced by this thread.
#[inline]
pub fn count() {
    TRACED.with(|traced| traced.set(traced.get() + 1));
}

/// The rays this thread traced since the last call; the count starts again from
/// zero.
pub fn take() -> u64 {
    TRACED.with(|traced| traced.replace(0))
}
// ANCHOR_END: count

/// Counts `n` rays traced by this thread.
#[inline]
pub fn count_many(n: u64) {
    TRACED.with(|traced| traced.set(traced.get() + n));
}
