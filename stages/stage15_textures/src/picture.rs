//! A picture to paint on a surface: an image file's pixels, as linear colours, and
//! the colour between them (chapter 15).

use common::glam::DVec3;

/// The gamma with which a texture's 8-bit pixels are decoded into linear albedo:
/// chapter 7's, the display gamma with which the course writes its own images, and
/// about the one an image file is made for.
pub const TEXTURE_GAMMA: f64 = 2.2;

/// The PNG picture built into the course: POV-Ray's `test.png` (CC-BY-SA 3.0, see
/// `common/models/README.md`), a card marked TL, TR, BL and BR in its four corners,
/// so that a picture the wrong way round or upside down shows at once.
pub const TEST_CARD_PNG: &[u8] =
    include_bytes!("../../../common/models/test-card.png");

/// The most texels a picture may have: 4096 x 4096, which take 400 MB once
/// decoded (24 bytes each). The size a PNG file declares is checked before it is
/// decoded: a small file can declare a huge picture.
pub const MAX_TEXELS: u64 = 1 << 24;
const _: () = assert!(
    MAX_TEXELS == 4096 * 4096,
    "the message below says 4096 x 4096"
);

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
    /// images are (chapter 7), and light is computed on linear values. A picture
    /// of more than [`MAX_TEXELS`] is refused before it is decoded.
    pub fn decode(bytes: &[u8], name: &str) -> Result<Picture, String> {
        let format = image::ImageFormat::Png;
        let reader =
            || image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
        let not_png =
            |e: image::ImageError| format!("{name}: not a PNG picture: {e}");
        let (width, height) = reader().into_dimensions().map_err(not_png)?;
        if u64::from(width) * u64::from(height) > MAX_TEXELS {
            let most = "the 16777216 (4096 x 4096) a picture may have";
            return Err(format!(
                "{name}: {width} x {height} texels, more than {most}"
            ));
        }
        let image = reader().decode().map_err(not_png)?.to_rgb8();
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
    pub fn texel(&self, x: i64, y: i64) -> DVec3 {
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

    #[test]
    fn a_small_file_that_declares_a_huge_picture_is_refused_before_decoding() {
        // A PNG of 16000 x 16000 RGB pixels, in 65 bytes.
        let mut png = Vec::new();
        png.extend_from_slice(b"\x89PNG\r\n\x1a\n");
        let mut ihdr = Vec::new();
        ihdr.extend_from_slice(&16000u32.to_be_bytes());
        ihdr.extend_from_slice(&16000u32.to_be_bytes());
        ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
        // The header, a first block of (too few) pixels, and the end.
        let zlib: &[u8] = &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01];
        for (kind, data) in
            [(&b"IHDR"[..], &ihdr[..]), (b"IDAT", zlib), (b"IEND", &[])]
        {
            png.extend_from_slice(&(data.len() as u32).to_be_bytes());
            let mut chunk = kind.to_vec();
            chunk.extend_from_slice(data);
            png.extend_from_slice(&chunk);
            png.extend_from_slice(&crc32(&chunk).to_be_bytes());
        }
        let error = Picture::decode(&png, "huge.png").unwrap_err();
        assert_eq!(
            error,
            "huge.png: 16000 x 16000 texels, more than the 16777216 (4096 x 4096) a picture may have"
        );
        let error = Picture::decode(b"GIF89a", "gif.png").unwrap_err();
        assert!(error.starts_with("gif.png: not a PNG picture"), "{error}");
    }

    /// The CRC of a PNG chunk (ISO 3309).
    fn crc32(bytes: &[u8]) -> u32 {
        let mut crc = !0u32;
        for &byte in bytes {
            crc ^= u32::from(byte);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xEDB8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }
}
