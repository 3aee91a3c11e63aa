//! The picture a check writes: the reference, the learner's image and a map of where they
//! differ, side by side, in one PNG.

use std::path::Path;

use common::Image;
use image::{Rgb, RgbImage};

use crate::compare::{LEVELS, difference};
use crate::error::Failure;
use crate::label;

/// The gap between the panels, in pixels.
const GAP: u32 = 8;

/// What the colours of a difference map mean, for the report.
pub const LEGEND: &str = "reference | yours | difference: grey where they agree, red where yours is brighter, blue where it is darker, yellow where it is NaN";

/// Panels side by side under their labels, each scaled up `scale` times (nearest pixel), on a
/// dark grey ground.
pub fn side_by_side(panels: &[(&str, &RgbImage)], scale: u32) -> RgbImage {
    let (width, height) = panels.first().map_or((0, 0), |(_, p)| p.dimensions());
    let count = panels.len() as u32;
    let total = count * width * scale + count.saturating_sub(1) * GAP;
    let top = label::height(2);
    let mut out =
        RgbImage::from_pixel(total, top + height * scale, Rgb([48, 48, 48]));
    for (i, (name, panel)) in panels.iter().enumerate() {
        let left = i as u32 * (width * scale + GAP);
        label::draw(&mut out, left + 4, 4, name, 2, Rgb([230, 230, 230]));
        for y in 0..height * scale {
            for x in 0..width * scale {
                out.put_pixel(
                    left + x,
                    top + y,
                    *panel.get_pixel(x / scale, y / scale),
                );
            }
        }
    }
    out
}

/// The map of where two 8-bit images differ: the reference dimmed to grey where they agree,
/// red where yours is brighter and blue where it is darker (the larger the difference, the
/// brighter the colour), yellow where your linear image is NaN.
pub fn difference_map(
    reference: &RgbImage,
    yours: &RgbImage,
    linear: Option<&Image>,
) -> RgbImage {
    let (width, height) = reference.dimensions();
    let mut map = RgbImage::new(width, height);
    for y in 0..height {
        for x in 0..width {
            let (r, m) = (reference.get_pixel(x, y).0, yours.get_pixel(x, y).0);
            let nan = linear.is_some_and(|l| !l.get(x, y).is_finite());
            let d = difference(&r, &m);
            let colour = if nan {
                [255, 230, 0]
            } else if d <= LEVELS {
                let grey =
                    (u16::from(r[0]) + u16::from(r[1]) + u16::from(r[2])) / 12;
                [grey as u8; 3]
            } else {
                let brighter = m.iter().map(|&c| i32::from(c)).sum::<i32>()
                    >= r.iter().map(|&c| i32::from(c)).sum::<i32>();
                let level = (96 + u16::from(d) * 159 / 255) as u8;
                if brighter {
                    [level, 0, 0]
                } else {
                    [0, level / 2, level]
                }
            };
            map.put_pixel(x, y, Rgb(colour));
        }
    }
    map
}

/// Writes a picture as PNG, compressed hard: it may be committed (the book shows one).
pub fn write(path: &Path, picture: &RgbImage) -> Result<(), Failure> {
    use image::ImageEncoder;
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| {
            Failure::io(format!("cannot create {}: {}", parent.display(), e.kind()))
        })?;
    }
    let failed = |e: &dyn std::fmt::Display| {
        Failure::io(format!("cannot write {}: {e}", path.display()))
    };
    let file = std::fs::File::create(path).map_err(|e| failed(&e))?;
    let encoder = PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        CompressionType::Best,
        FilterType::Adaptive,
    );
    let (width, height) = picture.dimensions();
    encoder
        .write_image(
            picture.as_raw(),
            width,
            height,
            image::ExtendedColorType::Rgb8,
        )
        .map_err(|e| failed(&e))
}

/// The 8-bit image a linear one is shown as, for a display of `gamma`.
pub fn to_rgb8(image: &Image, gamma: f64) -> RgbImage {
    let display = common::encode::Display::new(stage7_gamma::channel, gamma);
    RgbImage::from_raw(image.width(), image.height(), image.to_rgb8(display))
        .unwrap_or_else(|| RgbImage::new(image.width(), image.height()))
}
