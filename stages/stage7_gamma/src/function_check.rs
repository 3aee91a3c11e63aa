//! `stage7_gamma --check-functions N`: the course's check of the chapter's `channel`,
//! run by the stage's own binary (so that `cargo learn check` calls the learner's):
//! values from below 0 to above 1, NaN and the ends, without gamma and with the
//! chapter's. Not part of the listings: the tool's.

use crate::{GAMMA, channel};
use common::cases::{Case, stream};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut values: Vec<f32> =
        vec![0.0, 1.0, -0.5, 2.0, f32::NAN, f32::INFINITY, 0.5, 1e-6];
    for k in 0..count {
        let mut rng = stream(701, k);
        values.push((rng.uniform() * 1.4 - 0.2) as f32);
    }
    let mut all = Vec::new();
    for gamma in [1.0, GAMMA] {
        for &value in &values {
            all.push(Case::of(
                "channel",
                format!("the linear value {value:?} and gamma {gamma}"),
                || channel(value, gamma).to_string(),
            ));
        }
    }
    all
}
