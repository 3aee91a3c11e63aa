//! `stage11_depth_of_field --check-functions N`: the course's check of the chapter's
//! deterministic function, its scene, run by the stage's own binary (so that `cargo
//! learn check` calls the learner's), line by line. The lens's sampler has its own
//! check (`sampler_check`), the rays through the lens the chapter's images. Not part
//! of the listings: the tool's.

use common::cases::{self, Case};

use crate::scene;

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let _ = count;
    cases::scene_cases("scene", 12, scene)
}
