//! `stage12_fresnel --check-functions N`: the course's check of the chapter's
//! deterministic functions, run by the stage's own binary (so that `cargo learn
//! check` calls the learner's): the Fresnel equations at N seeded angles, from head
//! on to grazing and past the critical angle, from either side of four glasses;
//! `unit` on N stretched directions; the furnace line by line. The glass's choice of
//! ray draws a random number, and is checked by the chapter's images. Not part of the
//! listings: the tool's.

use common::cases::{
    self, Case, number, shown, stream, unit as unit_vector, vector,
};

use crate::{fresnel, furnace, unit};

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let mut rng = stream(1201, k);
        let cos_i = match k % 10 {
            0 => 1.0,
            1 => 1e-9,
            _ => rng.uniform().max(1e-12),
        };
        let ior = [1.3, 1.5, 2.4, 1.0][(k / 2) as usize % 4];
        let eta = if k.is_multiple_of(2) { 1.0 / ior } else { ior };
        all.push(Case::of(
            "fresnel",
            format!("cos_i = {cos_i:?}, eta = {eta:?}"),
            || {
                let r = fresnel(cos_i, eta);
                format!("s {} p {}", number(r.s), number(r.p))
            },
        ));
        let direction =
            unit_vector(&mut rng) * (1.0 + 1e-3 * (rng.uniform() - 0.5));
        all.push(Case::of(
            "unit",
            format!("the direction {}", shown(direction)),
            || vector(unit(direction)),
        ));
    }
    all.extend(cases::scene_cases("furnace", 6, furnace));
    all
}
