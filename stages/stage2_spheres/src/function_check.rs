//! `stage2_spheres --check-functions N`: the course's check of the chapter's
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): N seeded rays for `Scene::closest_hit`, and the room and the scene
//! sphere by sphere. Not part of the listings: the tool's.

use common::cases::{self, Case, optional, room_ray};

use crate::{room, scene};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    // The painted room, written out in the tool: not the learner's `scene`.
    let painted = crate::Scene::from(cases::painted_room());
    for k in 0..count {
        let ray = room_ray(201, k);
        all.push(Case::of(
            "Scene::closest_hit",
            format!("the course's room and {}", cases::ray_inputs(&ray)),
            || optional(painted.closest_hit(&ray), |hit| cases::hit(&hit)),
        ));
    }
    for name in ["left", "right", "back", "behind", "ceiling", "floor"] {
        all.push(Case::of(
            "room",
            format!("the wall named {name} in room()"),
            || {
                room()
                    .iter()
                    .find(|wall| wall.name == name)
                    .map_or_else(|| "none".to_string(), cases::sphere)
            },
        ));
    }
    // Chapter 2's scene has a camera, a light, 7 spheres and a last line.
    all.extend(cases::scene_cases("scene", 10, scene));
    all
}
