//! `stage14_bvh --check-functions N`: the course's check of the chapter's box
//! functions, run by the stage's own binary (so that `cargo learn check` calls the
//! learner's): `inverse` on N seeded directions, some with a zero coordinate, and
//! `Aabb::entry` on N boxes and rays: through, beside, from inside, along an axis,
//! into flat boxes, and stopped short by `t_max`. The tree itself has its own check
//! (`tree_check`): any tree that finds the same hits is right. Not part of the
//! listings: the tool's.

use common::cases::{Case, number, optional, point, shown, stream, unit, vector};
use common::{DVec3, Ray};

use crate::aabb::{self, Aabb};

/// A direction of the cases: one coordinate set to zero one time in four, so that
/// the ray runs along a face of the box. (Not minus zero: an inverse of +MAX there is
/// as right as -MAX.)
fn direction(k: u32) -> DVec3 {
    let mut rng = stream(1401, k);
    let mut d = unit(&mut rng);
    if k.is_multiple_of(4) {
        d[(k as usize / 4) % 3] = 0.0;
        d = d.normalize();
    }
    d
}

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let d = direction(k);
        all.push(Case::of(
            "inverse",
            format!("the direction {}", shown(d)),
            || vector(aabb::inverse(d)),
        ));
    }
    for k in 0..count {
        let mut rng = stream(1402, k);
        let centre = point(&mut rng, DVec3::ZERO, 10.0);
        let mut half =
            DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 5.0;
        if k.is_multiple_of(5) {
            half[(k as usize / 5) % 3] = 0.0; // a flat box
        }
        let (min, max) = (centre - half, centre + half);
        let d = direction(k);
        let origin = match k % 3 {
            0 => {
                centre
                    + half
                        * (DVec3::new(rng.uniform(), rng.uniform(), rng.uniform())
                            * 1.8
                            - 0.9)
            }
            _ => centre + unit(&mut rng) * (8.0 + 20.0 * rng.uniform()),
        };
        // Aimed at the box two times in three; on an axis-aligned ray, towards a
        // point level with the box.
        let d = if k % 3 == 1 && k % 4 != 0 {
            let target = centre
                + half
                    * (DVec3::new(rng.uniform(), rng.uniform(), rng.uniform())
                        * 2.4
                        - 1.2);
            (target - origin).normalize_or(d)
        } else {
            d
        };
        let ray = Ray::new(origin, d);
        let t_max = if k.is_multiple_of(7) {
            5.0 * rng.uniform()
        } else {
            f64::INFINITY
        };
        let inverse = book_inverse(d);
        all.push(Case::of(
            "Aabb::entry",
            format!(
                "the box from {} to {}, the ray from {} along {} (inverse {}), t_max {t_max}",
                shown(min),
                shown(max),
                shown(ray.origin),
                shown(d),
                shown(inverse)
            ),
            || optional(Aabb { min, max }.entry(&ray, inverse, t_max), number),
        ));
    }
    all
}

/// The book's inverse, made here so that `entry`'s cases check `entry` alone.
fn book_inverse(direction: DVec3) -> DVec3 {
    let largest = DVec3::splat(f64::MAX);
    direction.recip().clamp(-largest, largest)
}
