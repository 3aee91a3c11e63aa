//! Pictures of what changed, for a reader of a failed snapshot: the old image, the
//! new one and where they differ, side by side, with how many pixels changed and by
//! how much.

use std::path::Path;

use image::{Rgb, RgbImage};

/// How two 8-bit images of the same size differ.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Change {
    /// Pixels with at least one channel changed.
    pub pixels: usize,
    /// The largest change of a channel, in 8-bit levels.
    pub largest: u8,
    /// Pixels whose largest channel change is more than 8 levels (visible).
    pub visible: usize,
}

impl std::fmt::Display for Change {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} pixels changed, by at most {} levels of 255 ({} by more than 8)",
            self.pixels, self.largest, self.visible
        )
    }
}

/// The change from `old` to `new` (8-bit RGB, row after row, the same size).
pub fn change(old: &[u8], new: &[u8]) -> Change {
    let mut change = Change::default();
    for (a, b) in old.chunks_exact(3).zip(new.chunks_exact(3)) {
        let largest = a
            .iter()
            .zip(b)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        if largest > 0 {
            change.pixels += 1;
            change.visible += usize::from(largest > 8);
            change.largest = change.largest.max(largest);
        }
    }
    change
}

/// Writes `old`, `new` and a map of their difference side by side to `path` (PNG):
/// in the map, black where nothing changed, and the brighter the larger the change
/// (8 times amplified).
pub fn write_side_by_side(
    path: &Path,
    width: u32,
    height: u32,
    old: &[u8],
    new: &[u8],
) -> image::ImageResult<()> {
    let gap = 4;
    let mut picture =
        RgbImage::from_pixel(3 * width + 2 * gap, height, Rgb([255, 255, 255]));
    for y in 0..height {
        for x in 0..width {
            let i = 3 * (y as usize * width as usize + x as usize);
            let (a, b) = (&old[i..i + 3], &new[i..i + 3]);
            picture.put_pixel(x, y, Rgb([a[0], a[1], a[2]]));
            picture.put_pixel(width + gap + x, y, Rgb([b[0], b[1], b[2]]));
            let d: [u8; 3] =
                std::array::from_fn(|c| a[c].abs_diff(b[c]).saturating_mul(8));
            picture.put_pixel(2 * (width + gap) + x, y, Rgb(d));
        }
    }
    picture.save(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_counts_pixels_and_the_largest_step() {
        let old = [0, 0, 0, 10, 10, 10, 200, 0, 0];
        let new = [0, 0, 0, 12, 10, 10, 180, 0, 0];
        assert_eq!(
            change(&old, &new),
            Change {
                pixels: 2,
                largest: 20,
                visible: 1
            }
        );
        assert_eq!(change(&old, &old), Change::default());
    }
}
