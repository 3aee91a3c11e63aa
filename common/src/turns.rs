//! Sine and cosine of a fraction of a turn, fast and the same on every machine.
//!
//! Sampling a direction needs `sin(2 pi r)` and `cos(2 pi r)` for a random `r` in [0, 1). A
//! general `sin` first reduces its argument modulo `pi / 2`, which is a large part of its cost.
//! Here the reduction is exact and almost free: `8 r` splits into an octant (its integer part)
//! and a fraction, both without rounding, and the symmetries of the octants bring every angle
//! back to [0, pi/4], where libm's polynomials apply directly. libm, not the platform's
//! functions, so that every machine gives the same bits.

use std::f64::consts::FRAC_PI_4;

// ANCHOR: sin_cos_turns
/// `(sin(2 pi r), cos(2 pi r))`, for any finite `r` (only its fractional part matters).
pub fn sin_cos_turns(r: f64) -> (f64, f64) {
    let eighths = 8.0 * (r - r.floor()); // exact, in [0, 8)
    let octant = eighths.floor();
    let within = eighths - octant; // exact, in [0, 1)
    let q = octant as u64 & 7;
    // In an odd octant the angle is measured back from the next quarter turn.
    let odd = q & 1 == 1;
    let (s, c) = libm::sincos(if odd { 1.0 - within } else { within } * FRAC_PI_4);
    // Every octant is the first one turned and mirrored: sine and cosine swap places in
    // octants 1, 2, 5 and 6; the sine is negative in octants 4 to 7, the cosine in 2 to 5.
    // Chosen by arithmetic on the octant's bits, not by branches, which random angles would
    // mispredict.
    let swap = (q + 1) & 2 != 0;
    let (s, c) = if swap { (c, s) } else { (s, c) };
    let sine_sign = (q >> 2) << 63;
    let cosine_sign = (((q + 2) >> 2) & 1) << 63;
    (
        f64::from_bits(s.to_bits() ^ sine_sign),
        f64::from_bits(c.to_bits() ^ cosine_sign),
    )
}
// ANCHOR_END: sin_cos_turns

#[cfg(test)]
mod tests {
    use std::f64::consts::TAU;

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
            // The reference rounds 2 pi r first: an error of up to 4.4e-16 in its angle.
            assert!((s - s_ref).abs() < 1e-15, "sin at r = {r}: {s} vs {s_ref}");
            assert!((c - c_ref).abs() < 1e-15, "cos at r = {r}: {c} vs {c_ref}");
            assert!((s * s + c * c - 1.0).abs() < 4e-16);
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
    fn the_quarter_turns_are_exact() {
        assert_eq!(sin_cos_turns(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_turns(0.25), (1.0, 0.0));
        assert_eq!(sin_cos_turns(0.5), (0.0, -1.0));
        assert_eq!(sin_cos_turns(0.75), (-1.0, 0.0));
        assert_eq!(sin_cos_turns(1.25), (1.0, 0.0));
    }
}
