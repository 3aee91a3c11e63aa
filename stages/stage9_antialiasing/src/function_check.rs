//! `stage9_antialiasing --check-functions N`: the course's check of the chapter's
//! deterministic functions, run by the stage's own binary (so that `cargo learn
//! check` calls the learner's): the camera's stream for N seeded pixels and samples,
//! and the scene line by line. The samplers have their own check (`sampler_check`).
//! Not part of the listings: the tool's.

use common::cases::{self, Case, number, stream};

use crate::scene;

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let mut rng = stream(901, k);
        let seed = (rng.uniform() * 1e6) as u64;
        let (x, y, sample) = (
            (rng.uniform() * 4096.0) as u32,
            (rng.uniform() * 4096.0) as u32,
            (rng.uniform() * 1000.0) as u32,
        );
        all.push(Case::of(
            "camera_stream",
            format!("seed {seed}, pixel ({x}, {y}), sample {sample}: its first four numbers"),
            || {
                let mut camera = crate::camera_stream(seed, x, y, sample);
                (0..4).map(|_| number(camera.uniform())).collect::<Vec<_>>().join(" ")
            },
        ));
    }
    all.extend(cases::scene_cases("scene", 10, scene));
    all
}
