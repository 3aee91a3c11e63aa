//! `stage3_colors --check-functions N`: the course's check of the chapter's
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): N seeded rays for `radiance` in the course's painted room (written out
//! in `common::cases`, not the learner's scene), every name for `albedo_of`, and the
//! scene sphere by sphere. Not part of the listings: the tool's.

use common::cases::{self, Case, room_ray, vector};

use crate::{albedo_of, radiance, scene};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    let painted = stage2_spheres::Scene::from(cases::painted_room());
    for k in 0..count {
        let ray = room_ray(301, k);
        all.push(Case::of(
            "radiance",
            format!("the course's painted room and {}", cases::ray_inputs(&ray)),
            || vector(radiance(&painted, &ray)),
        ));
    }
    for name in [
        "centre",
        "left",
        "right",
        "back",
        "behind",
        "ceiling",
        "floor",
        "anything else",
    ] {
        all.push(Case::of("albedo_of", format!("the name {name:?}"), || {
            vector(albedo_of(name))
        }));
    }
    all.extend(cases::scene_cases("scene", 10, scene));
    all
}
