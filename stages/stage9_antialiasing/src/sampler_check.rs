//! `stage9_antialiasing --check-sampler N`: the course's check of the chapter's
//! filters, run by the stage's own binary (so that `cargo learn check` tries the
//! learner's `box_offset` and `gaussian_offset`): N offsets of each, counted in a grid
//! (`common::histogram::grid_bin`). Not part of the listings: the tool's.

use common::histogram::{self, CELLS};
use common::random::PixelRng;

use crate::{box_offset, gaussian_offset};

/// The counts of `draws` offsets of a box filter of width 1.5, in a grid one filter
/// wide.
pub fn box_counts(draws: u32) -> Vec<u64> {
    let mut counts = vec![0; CELLS * CELLS + 1];
    for i in 0..draws {
        let mut rng = PixelRng::new(9, 1, 0, i);
        counts[histogram::grid_bin(box_offset(1.5, &mut rng), 0.75)] += 1;
    }
    counts
}

/// The counts of `draws` offsets of a Gaussian of sigma 0.8, in a grid 3 sigma each
/// way.
pub fn gaussian_counts(draws: u32) -> Vec<u64> {
    let mut counts = vec![0; CELLS * CELLS + 1];
    for i in 0..draws {
        let mut rng = PixelRng::new(9, 2, 0, i);
        counts[histogram::grid_bin(gaussian_offset(0.8, &mut rng), 2.4)] += 1;
    }
    counts
}

/// What the binary prints with `--check-sampler N`.
pub fn main(draws: u32) -> std::process::ExitCode {
    println!("{}", histogram::line("box_offset", &box_counts(draws)));
    println!(
        "{}",
        histogram::line("gaussian_offset", &gaussian_counts(draws))
    );
    std::process::ExitCode::SUCCESS
}
