//! The memory a render and its file need, checked before the render starts.
//!
//! The image is 12 bytes a pixel (three `f32`). Writing an 8-bit file (PNG, BMP)
//! adds 3 bytes a pixel for the display values; writing EXR encodes the image's own
//! buffer. The encoders add a few megabytes of their own, which [`ENCODER_MARGIN`]
//! covers with room to spare.

use super::Format;

/// Room for the encoders' own buffers, and for the threads' stacks.
pub const ENCODER_MARGIN: u64 = 64 << 20;

/// The bytes a `width` x `height` render written as `format` needs, at its peak.
pub fn need(width: u32, height: u32, format: Format) -> u64 {
    let pixels = u64::from(width) * u64::from(height);
    let per_pixel = match format {
        Format::Png | Format::Bmp => 12 + 3,
        Format::Exr => 12,
    };
    pixels * per_pixel + ENCODER_MARGIN
}

/// Whether `bytes` can be had now: they are asked for, and given back at once.
/// Under a limit on the process's memory (`ulimit -v`), this fails when the render
/// and its encoding would.
pub fn available(bytes: u64) -> bool {
    let Ok(bytes) = usize::try_from(bytes) else {
        return false;
    };
    let mut probe: Vec<u8> = Vec::new();
    crate::allocator::fallibly(|| probe.try_reserve_exact(bytes)).is_ok()
}

/// A number of bytes as people read it: "1.07 GB", "806 MB".
pub fn shown(bytes: u64) -> String {
    let value = bytes as f64;
    if value >= 1e9 {
        format!("{:.2} GB", value / 1e9)
    } else {
        format!("{:.0} MB", value / 1e6)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eight_bit_files_need_their_display_values_on_top_of_the_image() {
        let exr = need(8192, 8192, Format::Exr);
        let png = need(8192, 8192, Format::Png);
        assert_eq!(exr - ENCODER_MARGIN, 8192 * 8192 * 12);
        assert_eq!(png - exr, 8192 * 8192 * 3);
        assert_eq!(need(1, 1, Format::Bmp), 15 + ENCODER_MARGIN);
    }

    #[test]
    fn a_small_need_is_available_and_an_impossible_one_is_not() {
        assert!(available(1 << 20));
        assert!(!available(u64::MAX));
        assert!(!available(1 << 62));
    }

    #[test]
    fn sizes_read_in_megabytes_or_gigabytes() {
        assert_eq!(shown(805_306_368), "805 MB");
        assert_eq!(shown(1_073_741_824), "1.07 GB");
    }
}
