//! From linear radiance to the 8-bit values a display shows (chapter 7).

// ANCHOR: channel
/// One channel of a pixel as an 8-bit display value: the linear value clamped to
/// [0, 1], raised to the power `1 / gamma` (gamma 1 leaves it as it is), and
/// quantised to 0..=255.
pub fn channel(linear: f32, gamma: f64) -> u8 {
    let clamped = f64::from(linear).clamp(0.0, 1.0);
    let encoded = if gamma == 1.0 {
        clamped
    } else {
        // libm's pow gives the same bits on every machine; the platform's powf may
        // not.
        libm::pow(clamped, 1.0 / gamma)
    };
    (encoded * 255.0).round() as u8
}
// ANCHOR_END: channel

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_values_are_clamped_and_quantised() {
        assert_eq!(channel(-0.5, 1.0), 0);
        assert_eq!(channel(0.0, 1.0), 0);
        assert_eq!(channel(0.5, 1.0), 128);
        assert_eq!(channel(1.0, 1.0), 255);
        assert_eq!(channel(7.0, 1.0), 255);
    }

    #[test]
    fn gamma_lifts_the_dark_values_and_keeps_black_and_white() {
        assert_eq!(channel(0.0, 2.2), 0);
        assert_eq!(channel(1.0, 2.2), 255);
        // 0.2 ^ (1 / 2.2) = 0.4812..., 0.5 ^ (1 / 2.2) = 0.7297...
        assert_eq!(channel(0.2, 2.2), 123);
        assert_eq!(channel(0.5, 2.2), 186);
        assert!(channel(0.2, 2.2) > channel(0.2, 1.0));
    }

    #[test]
    fn nan_is_black_rather_than_a_panic() {
        assert_eq!(channel(f32::NAN, 2.2), 0);
    }

    #[test]
    fn with_gamma_1_it_writes_what_chapter_1_writes() {
        for i in -100..=1100 {
            let value = i as f32 / 1000.0;
            assert_eq!(channel(value, 1.0), common::encode::linear(value, 1.0));
        }
    }
}
