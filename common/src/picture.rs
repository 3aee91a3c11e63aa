//! A picture to paint on a surface: an image file's pixels, as linear colours, and
//! the colour between them (chapter 15).

use glam::DVec3;

/// The gamma with which a texture's 8-bit pixels are decoded into linear albedo:
/// chapter 7's, the display gamma with which the course writes its own images, and
/// about the one an image file is made for.
pub const TEXTURE_GAMMA: f64 = 2.2;

/// The PNG picture built into the course: POV-Ray's `test.png` (CC-BY-SA 3.0, see
/// `common/models/README.md`), a card marked TL, TR, BL and BR in its four corners,
/// so that a picture the wrong way round or upside down shows at once.
pub const TEST_CARD_PNG: &[u8] = include_bytes!("../models/test-card.png");

/// A grid of texels, row 0 at the top, each a linear colour from 0 to 1.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Picture {
    width: usize,
    height: usize,
    texels: Vec<DVec3>,
}

impl Picture {
    // ANCHOR: decode
    /// The picture in a PNG file's bytes (`name` starts the error message if they
    /// are not one). Each 8-bit channel `c` becomes the linear value `(c /
    /// 255)^2.2`: the file holds values encoded for a display, as the course's own
    /// images are (chapter 7), and light is computed on linear values.
    pub fn decode(bytes: &[u8], name: &str) -> Result<Picture, String> {
        let format = image::ImageFormat::Png;
        let image = image::load_from_memory_with_format(bytes, format)
            .map_err(|e| format!("{name}: not a PNG picture: {e}"))?
            .to_rgb8();
        let linear: Vec<f64> = (0..=255u8)
            .map(|c| libm::pow(f64::from(c) / 255.0, TEXTURE_GAMMA))
            .collect();
        let texels = image
            .pixels()
            .map(|p| {
                DVec3::new(
                    linear[p[0] as usize],
                    linear[p[1] as usize],
                    linear[p[2] as usize],
                )
            })
            .collect();
        Ok(Picture {
            width: image.width() as usize,
            height: image.height() as usize,
            texels,
        })
    }
    // ANCHOR_END: decode

    /// A picture of the given texels, row by row from the top.
    ///
    /// # Panics
    ///
    /// If there are not `width * height` of them, or none.
    pub fn new(width: usize, height: usize, texels: Vec<DVec3>) -> Picture {
        assert!(width * height == texels.len() && !texels.is_empty());
        Picture {
            width,
            height,
            texels,
        }
    }

    /// Width and height, in texels.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Texel (column x, row y), the columns wrapping around and the rows stopping
    /// at the edges.
    fn texel(&self, x: i64, y: i64) -> DVec3 {
        let x = x.rem_euclid(self.width as i64) as usize;
        let y = y.clamp(0, self.height as i64 - 1) as usize;
        self.texels[y * self.width + x]
    }

    // ANCHOR: bilinear
    /// The colour at the point `(x, y)` of the picture, in texels from its top-left
    /// corner: the four texels around it blended by how near their centres are
    /// (bilinear), so that a picture seen up close is smooth rather than made of
    /// squares.
    pub fn bilinear(&self, x: f64, y: f64) -> DVec3 {
        // Texel (i, j) is the square from (i, j) to (i + 1, j + 1); its centre is
        // half a texel in.
        let (x, y) = (x - 0.5, y - 0.5);
        let (left, top) = (x.floor(), y.floor());
        // How far past the centres at left and top.
        let (fx, fy) = (x - left, y - top);
        let (i, j) = (left as i64, top as i64);
        let upper = self.texel(i, j) * (1.0 - fx) + self.texel(i + 1, j) * fx;
        let lower =
            self.texel(i, j + 1) * (1.0 - fx) + self.texel(i + 1, j + 1) * fx;
        upper * (1.0 - fy) + lower * fy
    }
    // ANCHOR_END: bilinear
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_test_card_decodes_with_its_corners_in_place() {
        let card = Picture::decode(TEST_CARD_PNG, "test card").unwrap();
        assert_eq!(card.size(), (320, 200));
        // Top left is magenta, top right yellow, bottom left cyan, bottom right red
        // (the texels of the 8-bit picture, at 2.2).
        let red_green_blue = |x, y| {
            let t: DVec3 = card.texel(x, y);
            (t.x > 0.5, t.y > 0.5, t.z > 0.5)
        };
        assert_eq!(red_green_blue(2, 2), (true, false, true));
        assert_eq!(red_green_blue(317, 2), (true, true, false));
        assert_eq!(red_green_blue(2, 197), (false, true, true));
        assert_eq!(red_green_blue(317, 197), (true, false, false));
    }

    #[test]
    fn channels_are_linearised_with_gamma_2_2() {
        // A 1 x 1 PNG of (0, 128, 255).
        let mut png = Vec::new();
        let image = image::RgbImage::from_raw(1, 1, vec![0, 128, 255]).unwrap();
        image
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let picture = Picture::decode(&png, "one").unwrap();
        let t = picture.texel(0, 0);
        assert_eq!(t.x, 0.0);
        assert!((t.y - libm::pow(128.0 / 255.0, 2.2)).abs() < 1e-15 && t.y < 0.22);
        assert_eq!(t.z, 1.0);
    }

    #[test]
    fn bilinear_blends_between_texel_centres_and_wraps_sideways() {
        // Two texels side by side: black and white.
        let picture = Picture::new(2, 1, vec![DVec3::ZERO, DVec3::ONE]);
        // The centre of the first.
        assert_eq!(picture.bilinear(0.5, 0.5), DVec3::ZERO);
        assert_eq!(picture.bilinear(1.5, 0.5), DVec3::ONE);
        assert_eq!(picture.bilinear(1.0, 0.5), DVec3::splat(0.5)); // half way
        // Wraps to the right edge.
        assert_eq!(picture.bilinear(0.0, 0.5), DVec3::splat(0.5));
        // Rows stop at the edge.
        assert_eq!(picture.bilinear(1.0, 7.0), DVec3::splat(0.5));
    }

    #[test]
    fn what_is_not_a_png_is_refused_in_one_line() {
        let error = Picture::decode(b"GIF89a", "cat.gif").unwrap_err();
        assert!(error.starts_with("cat.gif: not a PNG picture"), "{error}");
        assert!(!error.contains('\n'));
    }
}
