//! Sine and cosine of a fraction of a turn, fast and the same on every machine.
//!
//! Sampling a direction needs `sin(2 pi r)` and `cos(2 pi r)` for a random `r` in
//! [0, 1), and it needs them quickly: the next ray waits for them. A general `sin`
//! reduces its argument modulo `pi / 2` and evaluates long polynomials. Here
//! `256 r` splits exactly into a whole part `k` and a fraction; the sine and cosine
//! of `2 pi k / 256` come from a table, computed once with the pure-Rust libm, and
//! those of the small rest (under `2 pi / 256`) from short polynomials, joined by
//! the angle-addition formulas. Plain arithmetic in a fixed order, so every machine
//! gives the same bits.

use std::f64::consts::TAU;
use std::sync::LazyLock;

/// Entries of the table: one per 256th of a turn.
const STEPS: usize = 256;

/// `(sin, cos)` of `2 pi k / 256`, for k = 0 to 255.
static TABLE: LazyLock<[(f64, f64); STEPS]> = LazyLock::new(|| {
    std::array::from_fn(|k| libm::sincos(TAU * k as f64 / STEPS as f64))
});

// ANCHOR: sin_cos_turns
/// `(sin(2 pi r), cos(2 pi r))`, for any finite `r` (only its fractional part
/// matters).
pub fn sin_cos_turns(r: f64) -> (f64, f64) {
    let steps = STEPS as f64 * (r - r.floor()); // exact, in [0, 256)
    let k = steps.floor();
    let (sin_k, cos_k) = TABLE[k as usize % STEPS];
    // The rest of the angle, under 2 pi / 256 = 0.0245: the first terms left out of
    // these series are below 9e-21 (sine) and 3.3e-18 (cosine), under the rounding
    // of a double near 1 (1.1e-16).
    let d = (steps - k) * (TAU / STEPS as f64);
    let d2 = d * d;
    let sin_d =
        d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0))));
    let cos_d = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
    (sin_k * cos_d + cos_k * sin_d, cos_k * cos_d - sin_k * sin_d)
}
// ANCHOR_END: sin_cos_turns

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::PixelRng;

    #[test]
    fn agrees_with_libm_all_around_the_circle() {
        let mut rng = PixelRng::new(9, 9, 9, 0);
        for i in 0..100_000 {
            let r = if i < 1000 {
                f64::from(i) / 1000.0
            } else {
                rng.uniform()
            };
            let (s, c) = sin_cos_turns(r);
            let (s_ref, c_ref) = libm::sincos(TAU * r);
            // The reference rounds 2 pi r first: an error of up to 4.4e-16 in its
            // angle.
            assert!((s - s_ref).abs() < 2e-15, "sin at r = {r}: {s} vs {s_ref}");
            assert!((c - c_ref).abs() < 2e-15, "cos at r = {r}: {c} vs {c_ref}");
            assert!((s * s + c * c - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn every_octant_has_the_right_signs() {
        for octant in 0..8 {
            let r = (f64::from(octant) + 0.5) / 8.0;
            let (s, c) = sin_cos_turns(r);
            let (s_ref, c_ref) = libm::sincos(TAU * r);
            assert_eq!(
                (s.signum(), c.signum()),
                (s_ref.signum(), c_ref.signum()),
                "octant {octant}"
            );
        }
    }

    #[test]
    fn the_quarter_turns_are_exact_to_rounding() {
        for (r, expected) in [
            (0.0, (0.0, 1.0)),
            (0.25, (1.0, 0.0)),
            (0.5, (0.0, -1.0)),
            (0.75, (-1.0, 0.0)),
            (1.25, (1.0, 0.0)),
        ] {
            let (s, c) = sin_cos_turns(r);
            assert!(
                (s - expected.0).abs() < 1e-15 && (c - expected.1).abs() < 1e-15,
                "r = {r}: ({s}, {c})"
            );
        }
    }
}
