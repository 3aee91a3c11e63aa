//! The image in the form a file format encodes: 8-bit display values, or the linear floats.

use std::io::{Seek, Write};

use image::{ImageBuffer, ImageFormat, ImageResult, Rgb};

use super::Format;
use crate::image::Image;

/// An image ready for its encoder; it owns its buffer, so that it can be encoded on a thread of
/// its own.
#[derive(Debug)]
pub struct Pixels {
    width: u32,
    height: u32,
    format: Format,
    data: Data,
}

#[derive(Debug)]
enum Data {
    /// `r, g, b` bytes, display encoded (PNG, BMP).
    Display(Vec<u8>),
    /// `r, g, b` linear floats (EXR).
    Linear(Vec<f32>),
}

impl Pixels {
    /// The image, taken, ready to be encoded as `format` for a display of `gamma`. An EXR file
    /// uses the image's own buffer; an 8-bit one needs 3 bytes a pixel more, and the number of
    /// those bytes is the error if they cannot be allocated.
    pub fn new(image: Image, format: Format, gamma: f64) -> Result<Pixels, usize> {
        let (width, height) = (image.width(), image.height());
        let data = match format {
            Format::Png | Format::Bmp => Data::Display(image.try_to_rgb8(gamma)?),
            Format::Exr => Data::Linear(image.into_channels()),
        };
        Ok(Pixels {
            width,
            height,
            format,
            data,
        })
    }

    /// [`Pixels::new`] for an image that stays with its owner (a copy of its floats for EXR).
    pub fn copied(image: &Image, format: Format, gamma: f64) -> Result<Pixels, usize> {
        let data = match format {
            Format::Png | Format::Bmp => Data::Display(image.try_to_rgb8(gamma)?),
            Format::Exr => {
                let channels = image.pixels().as_flattened();
                let mut copy = Vec::new();
                copy.try_reserve_exact(channels.len())
                    .map_err(|_| std::mem::size_of_val(channels))?;
                copy.extend_from_slice(channels);
                Data::Linear(copy)
            }
        };
        Ok(Pixels {
            width: image.width(),
            height: image.height(),
            format,
            data,
        })
    }

    /// Encodes the pixels into `writer`.
    pub fn encode<W: Write + Seek>(&self, writer: &mut W) -> ImageResult<()> {
        let (width, height) = (self.width, self.height);
        let wrong_size = || {
            image::ImageError::Parameter(image::error::ParameterError::from_kind(
                image::error::ParameterErrorKind::DimensionMismatch,
            ))
        };
        match &self.data {
            Data::Display(bytes) => {
                let format = match self.format {
                    Format::Bmp => ImageFormat::Bmp,
                    _ => ImageFormat::Png,
                };
                ImageBuffer::<Rgb<u8>, &[u8]>::from_raw(width, height, bytes)
                    .ok_or_else(wrong_size)?
                    .write_to(writer, format)
            }
            Data::Linear(values) => {
                ImageBuffer::<Rgb<f32>, &[f32]>::from_raw(width, height, values)
                    .ok_or_else(wrong_size)?
                    .write_to(writer, ImageFormat::OpenExr)
            }
        }
    }
}
