//! `stage4_shadows --check-functions N`: the course's check of the chapter's
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): N seeded rays through the course's painted room, and at each hit
//! `light_visible` and `direct_light`. Not part of the listings: the tool's.

use common::cases::{self, Case, room_ray, shown, vector};

use crate::{EPSILON, direct_light, light_visible, radiance};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    let painted = stage2_spheres::Scene::from(cases::painted_room());
    for k in 0..count {
        let ray = room_ray(401, k);
        let inputs =
            format!("the course's painted room and {}", cases::ray_inputs(&ray));
        all.push(Case::of(
            "radiance",
            format!("{inputs}, epsilon {EPSILON}"),
            || vector(radiance(&painted, &ray, EPSILON)),
        ));
        // The hit by the tool's own search (the same as chapter 2's), so that these
        // cases check the shadows alone.
        let Some(hit) = painted.closest_hit(&ray) else {
            continue;
        };
        let at = format!(
            "{inputs}, at its hit {} on {}, epsilon {EPSILON}",
            shown(hit.point),
            hit.name
        );
        all.push(Case::of("light_visible", at.clone(), || {
            light_visible(&painted, &hit, EPSILON).to_string()
        }));
        let albedo = common::DVec3::new(0.8, 0.5, 0.2);
        all.push(Case::of(
            "direct_light",
            format!("{at}, albedo (0.8, 0.5, 0.2)"),
            || vector(direct_light(&painted, &hit, albedo, EPSILON)),
        ));
    }
    all
}
