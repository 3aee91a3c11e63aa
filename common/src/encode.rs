//! From linear radiance to the 8-bit values a file holds: how a stage writes each
//! channel of its images ([`Channel`]), with the display's gamma ([`Display`]).
//! Chapter 1 writes the linear values as they are ([`linear`]); chapter 7 writes
//! its own channel function, which encodes them for the display, and its stage and
//! the later ones write their images with it.

/// One channel of a pixel as an 8-bit value, from its linear value and the
/// display's gamma: how a stage writes its images ([`Stage::channel`]).
///
/// [`Stage::channel`]: crate::Stage::channel
pub type Channel = fn(f32, f64) -> u8;

/// How the linear pixels of an image become the 8-bit values of a file: a stage's
/// channel function and the scene's gamma.
#[derive(Clone, Copy, Debug)]
pub struct Display {
    /// The stage's channel function.
    pub channel: Channel,
    /// The display's gamma, which the scene gives.
    pub gamma: f64,
}

impl Display {
    /// The values `channel` writes for a display of `gamma`.
    pub fn new(channel: Channel, gamma: f64) -> Self {
        Display { channel, gamma }
    }

    /// Chapter 1's: the linear values clamped and quantised, gamma 1.
    pub fn linear() -> Self {
        Display::new(linear, 1.0)
    }

    /// One channel, encoded.
    pub fn encode(&self, linear: f32) -> u8 {
        (self.channel)(linear, self.gamma)
    }
}

/// Chapter 1's channel: the linear value as it is, clamped to [0, 1] and quantised
/// ([`quantise`]). Chapters 1 to 6 write their images so; their scenes have gamma 1
/// (a scene with another is refused before chapter 7).
pub fn linear(linear: f32, _gamma: f64) -> u8 {
    quantise(f64::from(linear))
}

/// A value clamped to [0, 1] and quantised to 0..=255, to the nearest step; NaN is
/// 0, rather than a panic.
pub fn quantise(value: f64) -> u8 {
    (value.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_values_are_clamped_and_quantised() {
        assert_eq!(linear(-0.5, 1.0), 0);
        assert_eq!(linear(0.0, 1.0), 0);
        assert_eq!(linear(0.5, 1.0), 128);
        assert_eq!(linear(1.0, 1.0), 255);
        assert_eq!(linear(7.0, 1.0), 255);
        assert_eq!(Display::linear().encode(0.2), 51);
    }

    #[test]
    fn nan_is_black_rather_than_a_panic() {
        assert_eq!(linear(f32::NAN, 1.0), 0);
        assert_eq!(quantise(f64::NAN), 0);
    }
}
