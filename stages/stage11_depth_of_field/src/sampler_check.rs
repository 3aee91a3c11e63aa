//! `stage11_depth_of_field --check-sampler N`: the course's check of the chapter's lens
//! sampler, run by the stage's own binary (so that `cargo learn check` tries the
//! learner's `disc_point`): N points, counted in a grid over the disc's square
//! (`common::histogram::grid_bin`). Not part of the listings: the tool's.

use common::histogram::{self, CELLS};
use common::random::PixelRng;

use crate::disc_point;

/// The counts of `draws` points of the unit disc.
pub fn counts(draws: u32) -> Vec<u64> {
    let mut counts = vec![0; CELLS * CELLS + 1];
    for i in 0..draws {
        let mut rng = PixelRng::new(11, 1, 0, i);
        counts[histogram::grid_bin(disc_point(&mut rng), 1.0)] += 1;
    }
    counts
}

/// What the binary prints with `--check-sampler N`.
pub fn main(draws: u32) -> std::process::ExitCode {
    println!("{}", histogram::line("disc_point", &counts(draws)));
    std::process::ExitCode::SUCCESS
}
