//! `stage5_mirror --check-functions N`: the course's check of the chapter's
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): N seeded directions and normals for `reflect`, and N rays through the
//! chapter's room for `radiance`. Not part of the listings: the tool's.

use common::Ray;
use common::cases::{self, Case, shown, stream, unit, vector};
use stage4_shadows::EPSILON;

use crate::{mirror_sphere, radiance, reflect, scene};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let mut rng = stream(501, k);
        let n = unit(&mut rng);
        let mut i = unit(&mut rng);
        if i.dot(n) > 0.0 {
            i = -i;
        }
        all.push(Case::of(
            "reflect",
            format!("i = {}, n = {}", shown(i), shown(n)),
            || vector(reflect(i, n)),
        ));
    }
    let room = scene();
    let mirror = mirror_sphere();
    for k in 0..count {
        let mut rng = stream(502, k);
        let mut ray = cases::room_ray(503, k);
        if k.is_multiple_of(2) {
            // Towards the mirror, half of the time.
            let target =
                mirror.center + unit(&mut rng) * mirror.radius * rng.uniform();
            ray = Ray::new(ray.origin, (target - ray.origin).normalize());
        }
        all.push(Case::of(
            "radiance",
            format!(
                "chapter 5's scene, {}, epsilon {EPSILON}, {} bounces",
                cases::ray_inputs(&ray),
                room.bounces
            ),
            || vector(radiance(&room, &ray, EPSILON, room.bounces)),
        ));
    }
    all
}
