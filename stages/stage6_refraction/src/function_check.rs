//! `stage6_refraction --check-functions N`: the course's check of the chapter's
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): N seeded cases of each, printed by `common::cases`. Figure 7 cannot
//! tell a `refract` without total internal reflection from a right one; these cases
//! can. Not part of the listings: the tool's.

use common::cases::{self, Case, point, shown, stream, unit, vector};
use common::{DVec3, Hit, Ray};
use stage4_shadows::EPSILON;

use crate::{IOR, glass_sphere, radiance, refract, scene, through_glass};

/// The cases of `refract`: a unit direction, a unit normal facing it, and the ratio
/// of indices; a third of them past the critical angle.
pub fn refract_cases(count: u32) -> Vec<(DVec3, DVec3, f64)> {
    (0..count)
        .map(|k| {
            let mut rng = stream(6, k);
            let n = unit(&mut rng);
            let mut i = unit(&mut rng);
            if i.dot(n) > 0.0 {
                i = -i; // arriving against the normal
            }
            let eta = [1.0 / 1.3, 1.3, 1.0 / 1.5, 1.5, 2.4, 1.0][k as usize % 6];
            (i, n, eta)
        })
        .collect()
}

fn ray_words(ray: &Ray) -> String {
    format!("{} {}", vector(ray.origin), vector(ray.direction))
}

/// The chapter's cases, `count` of each function.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for (i, n, eta) in refract_cases(count) {
        all.push(Case::of(
            "refract",
            format!("i = {}, n = {}, eta = {eta}", shown(i), shown(n)),
            || match refract(i, n, eta) {
                Some(t) => vector(t),
                None => "none".to_string(),
            },
        ));
    }
    // Rays that meet the glass sphere, from outside and from inside it.
    let glass = glass_sphere();
    for k in 0..count {
        let mut rng = stream(601, k);
        let inside = k % 2 == 1;
        let origin = if inside {
            glass.center + unit(&mut rng) * glass.radius * 0.9 * rng.uniform()
        } else {
            glass.center
                + unit(&mut rng) * glass.radius * (1.5 + 3.0 * rng.uniform())
        };
        let target = glass.center + unit(&mut rng) * glass.radius * rng.uniform();
        let ray = Ray::new(origin, (target - origin).normalize());
        let Some(t) = cases::sphere_distance(glass.center, glass.radius, &ray)
        else {
            continue;
        };
        let hit = Hit::on_sphere(&ray, t, 2, &glass);
        all.push(Case::of(
            "through_glass",
            format!(
                "the ray from {} along {}, meeting the glass at {} from {}, ior {IOR}, epsilon {EPSILON}",
                shown(ray.origin),
                shown(ray.direction),
                shown(hit.point),
                if inside { "inside" } else { "outside" }
            ),
            || ray_words(&through_glass(&ray, &hit, IOR, EPSILON)),
        ));
    }
    let room = scene();
    for k in 0..count {
        let mut rng = stream(602, k);
        let origin = if k.is_multiple_of(2) {
            room.camera.position
        } else {
            point(&mut rng, DVec3::new(0.0, 20.0, 0.0), 30.0)
        };
        // Towards the glass sphere half of the time.
        let target = if k % 4 < 2 {
            glass.center + unit(&mut rng) * glass.radius * rng.uniform()
        } else {
            point(&mut rng, DVec3::new(0.0, 0.0, -10.0), 40.0)
        };
        let ray = Ray::new(origin, (target - origin).normalize());
        all.push(Case::of(
            "radiance",
            format!(
                "chapter 6's scene, the ray from {} along {}, epsilon {EPSILON}, {} bounces",
                shown(ray.origin),
                shown(ray.direction),
                room.bounces
            ),
            || vector(radiance(&room, &ray, EPSILON, room.bounces)),
        ));
    }
    all
}
