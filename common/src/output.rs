//! Writing the image: PNG or BMP (8-bit, display-encoded) or OpenEXR (linear, 32-bit float),
//! chosen by the file's extension, and always atomically.

use std::fmt;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use image::{ImageFormat, Rgb32FImage, RgbImage};

use crate::image::Image;

/// The file formats a stage writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// 8-bit RGB, display encoded.
    Png,
    /// 8-bit RGB, display encoded.
    Bmp,
    /// The linear radiance as 32-bit floats, before clamping and gamma.
    Exr,
}

impl Format {
    /// The format an output path asks for, from its extension (in any case).
    pub fn from_path(path: &Path) -> Result<Format, UnknownFormat> {
        let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        match extension.to_ascii_lowercase().as_str() {
            "png" => Ok(Format::Png),
            "bmp" => Ok(Format::Bmp),
            "exr" => Ok(Format::Exr),
            _ => Err(UnknownFormat(extension.to_string())),
        }
    }
}

/// An output path whose extension names no format we write.
#[derive(Debug)]
pub struct UnknownFormat(pub String);

impl fmt::Display for UnknownFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            write!(f, "the file name has no extension; use .png, .bmp or .exr")
        } else {
            write!(f, "unknown extension '.{}'; use .png, .bmp or .exr", self.0)
        }
    }
}

/// Writes the image to `path` in `format`, encoding 8-bit formats for a display of `gamma`.
///
/// The file is first written to a temporary file in the same folder, then renamed over `path`:
/// whenever the process stops, `path` holds the previous file or the complete new one, never a
/// part of it.
pub fn write(path: &Path, image: &Image, format: Format, gamma: f64) -> io::Result<()> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".partial-").suffix(".tmp");
    #[cfg(unix)]
    {
        // A temporary file is private (0600) by default; an image is not.
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let mut temporary = builder.tempfile_in(folder)?;
    {
        let mut writer = BufWriter::new(temporary.as_file_mut());
        encode(image, format, gamma, &mut writer)?;
        writer.flush()?;
    }
    temporary.as_file().sync_all()?;
    temporary.persist(path).map_err(|e| e.error)?;
    Ok(())
}

fn encode<W: Write + io::Seek>(
    image: &Image,
    format: Format,
    gamma: f64,
    writer: &mut W,
) -> io::Result<()> {
    let (width, height) = (image.width(), image.height());
    let result = match format {
        Format::Png | Format::Bmp => {
            let rgb = RgbImage::from_raw(width, height, image.to_rgb8(gamma))
                .ok_or_else(|| io::Error::other("image buffer has the wrong size"))?;
            let format = if format == Format::Png {
                ImageFormat::Png
            } else {
                ImageFormat::Bmp
            };
            rgb.write_to(writer, format)
        }
        Format::Exr => {
            let linear: Vec<f32> = image.pixels().iter().flatten().copied().collect();
            let rgb = Rgb32FImage::from_raw(width, height, linear)
                .ok_or_else(|| io::Error::other("image buffer has the wrong size"))?;
            rgb.write_to(writer, ImageFormat::OpenExr)
        }
    };
    result.map_err(|e| match e {
        image::ImageError::IoError(io) => io,
        other => io::Error::other(other),
    })
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;

    fn gradient() -> Image {
        let mut image = Image::new(4, 3);
        for y in 0..3 {
            for x in 0..4 {
                image.set(
                    x,
                    y,
                    DVec3::new(f64::from(x) / 3.0, f64::from(y) / 2.0, 2.5),
                );
            }
        }
        image
    }

    #[test]
    fn extensions_choose_the_format_in_any_case() {
        assert_eq!(
            Format::from_path(Path::new("a/b.png")).unwrap(),
            Format::Png
        );
        assert_eq!(Format::from_path(Path::new("B.BMP")).unwrap(), Format::Bmp);
        assert_eq!(Format::from_path(Path::new("c.exr")).unwrap(), Format::Exr);
        assert!(Format::from_path(Path::new("d.jpg")).is_err());
        assert!(Format::from_path(Path::new("noextension")).is_err());
    }

    #[test]
    fn png_and_bmp_read_back_as_the_encoded_pixels() {
        let folder = tempfile::tempdir().unwrap();
        let image = gradient();
        for (name, format) in [("g.png", Format::Png), ("g.bmp", Format::Bmp)] {
            let path = folder.path().join(name);
            write(&path, &image, format, 2.2).unwrap();
            let read = image::open(&path).unwrap().to_rgb8();
            assert_eq!(read.as_raw(), &image.to_rgb8(2.2), "{name}");
        }
    }

    #[test]
    fn exr_keeps_the_linear_values_beyond_one() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("g.exr");
        let image = gradient();
        write(&path, &image, Format::Exr, 2.2).unwrap();
        let read = image::open(&path).unwrap().to_rgb32f();
        let flat: Vec<f32> = image.pixels().iter().flatten().copied().collect();
        assert_eq!(read.as_raw(), &flat);
        assert_eq!(read.get_pixel(0, 0)[2], 2.5);
    }

    #[test]
    fn writing_leaves_no_temporary_file_behind() {
        let folder = tempfile::tempdir().unwrap();
        write(&folder.path().join("g.png"), &gradient(), Format::Png, 1.0).unwrap();
        let names: Vec<_> = std::fs::read_dir(folder.path())
            .unwrap()
            .map(|entry| entry.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("g.png")]);
    }
}
