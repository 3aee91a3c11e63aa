//! `stage8_indirect --check-sampler N`: the course's check of the chapter's sampler,
//! run by the stage's own binary (so that `cargo learn check` tries the learner's
//! `cosine_direction`): N directions drawn about each of three normals, counted in
//! the bins of `common::histogram`. The check compares the counts with the
//! reference's by a chi-square test. Not part of the chapter's listings: the tool's.

use common::DVec3;
use common::histogram::{self, BINS};
use common::random::PixelRng;

use crate::cosine_direction;

/// The normals the directions are drawn about.
pub fn normals() -> [DVec3; 3] {
    [
        DVec3::Z,
        DVec3::new(1.0, 2.0, 3.0).normalize(),
        DVec3::NEG_X,
    ]
}

/// The counts of `draws` directions about each normal, one after the other.
pub fn counts(draws: u32) -> Vec<u64> {
    let mut counts = vec![0; BINS * 3];
    for (k, n) in normals().into_iter().enumerate() {
        for i in 0..draws {
            let mut rng = PixelRng::new(8, k as u32, 1, i);
            let d = cosine_direction(n, &mut rng);
            counts[k * BINS + histogram::bin(d, n, 0.0, false)] += 1;
        }
    }
    counts
}

/// What the binary prints with `--check-sampler N`.
pub fn main(draws: u32) -> std::process::ExitCode {
    println!("{}", histogram::line("cosine_direction", &counts(draws)));
    std::process::ExitCode::SUCCESS
}
