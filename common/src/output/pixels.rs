//! The image in the form a file format encodes: 8-bit display values, or the linear
//! floats.

use std::io::{Seek, Write};

use image::{ImageBuffer, ImageFormat, ImageResult, Rgb};

use super::Format;
use crate::encode::Display;
use crate::image::Image;

/// An image ready for its encoder; it owns its buffer, so that it can be encoded on
/// a thread of its own.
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

/// The memory an encoding needs besides the image, allocated before the render so
/// that a lack of it is known before the render: the display values of an 8-bit
/// file, 3 bytes a pixel.
#[derive(Debug)]
pub struct Reserved {
    format: Format,
    display: Vec<u8>,
}

impl Reserved {
    /// The buffers for a `width` x `height` image written as `format`, or the
    /// number of bytes they need if they cannot be allocated.
    pub fn new(width: u32, height: u32, format: Format) -> Result<Reserved, usize> {
        let mut display = Vec::new();
        if format != Format::Exr {
            let count = (width as usize)
                .saturating_mul(height as usize)
                .saturating_mul(3);
            crate::allocator::fallibly(|| display.try_reserve_exact(count))
                .map_err(|_| count)?;
        }
        Ok(Reserved { format, display })
    }

    /// The bytes reserved.
    pub fn bytes(&self) -> usize {
        self.display.capacity()
    }
}

impl Pixels {
    /// The image, taken, ready to be encoded as `display` says in the format
    /// `reserved` was made for. An EXR file uses the image's own buffer; an 8-bit
    /// one the reserved bytes. The error is the number of bytes needed if more had
    /// to be allocated and could not be.
    pub fn new(
        image: Image,
        reserved: Reserved,
        display: Display,
    ) -> Result<Pixels, usize> {
        let (width, height) = (image.width(), image.height());
        let format = reserved.format;
        let data = match format {
            Format::Png | Format::Bmp => {
                let mut bytes = reserved.display;
                image.rgb8_into(&mut bytes, display)?;
                Data::Display(bytes)
            }
            Format::Exr => Data::Linear(image.into_channels()),
        };
        Ok(Pixels {
            width,
            height,
            format,
            data,
        })
    }

    /// [`Pixels::new`] for an image that stays with its owner (a copy of its floats
    /// for EXR).
    pub fn copied(
        image: &Image,
        format: Format,
        display: Display,
    ) -> Result<Pixels, usize> {
        let data = match format {
            Format::Png | Format::Bmp => Data::Display(image.try_to_rgb8(display)?),
            Format::Exr => {
                let channels = image.pixels().as_flattened();
                let mut copy = Vec::new();
                crate::allocator::fallibly(|| {
                    copy.try_reserve_exact(channels.len())
                })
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
