//! Writing the image: PNG or BMP (8-bit, display-encoded) or OpenEXR (linear,
//! 32-bit float), chosen by the file's extension, and always atomically.

mod file;
pub mod memory;
mod pixels;
pub mod target;

use std::fmt;
use std::io;
use std::path::Path;

use crate::encode::Display;
use crate::image::Image;

pub use pixels::{Pixels, Reserved};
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

/// Why an image was not written. In every case the file at the path is as it was
/// before.
#[derive(Debug)]
pub enum WriteError {
    /// A stop was requested before the file was in place.
    Stopped,
    /// A buffer for the encoding could not be allocated.
    OutOfMemory {
        /// Bytes asked for.
        bytes: usize,
    },
    /// The file system refused or failed: the real cause, not the encoder's view of
    /// it.
    Io(io::Error),
}

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WriteError::Stopped => {
                f.write_str("stopped before the file was in place")
            }
            WriteError::OutOfMemory { bytes } => {
                write!(f, "not enough memory to encode the image ({bytes} bytes)")
            }
            WriteError::Io(error) => write!(f, "{error}"),
        }
    }
}

impl std::error::Error for WriteError {}

impl From<io::Error> for WriteError {
    fn from(error: io::Error) -> Self {
        WriteError::Io(error)
    }
}

/// Writes the image to `path` in `format`, 8-bit formats encoded as `display`
/// says.
///
/// The file is first written to a temporary file in the same folder, then renamed
/// over `path`: whenever the process stops, `path` holds the previous file or the
/// complete new one, never a part of it. A file that is replaced keeps its
/// permission bits.
pub fn write(
    path: &Path,
    image: &Image,
    format: Format,
    display: Display,
) -> Result<(), WriteError> {
    let pixels = Pixels::copied(image, format, display)
        .map_err(|bytes| WriteError::OutOfMemory { bytes })?;
    file::write(path, pixels, never)
}

/// [`write`], taking the image and the buffers [`Reserved`] for its format before
/// the render (an EXR file is encoded from the image's own buffer, without a copy),
/// and giving up as soon as `stop` says so: at the next write of the encoder, or at
/// once if a write does not return. It then removes the temporary file and returns
/// [`WriteError::Stopped`].
pub fn write_until(
    path: &Path,
    image: Image,
    reserved: Reserved,
    display: Display,
    stop: fn() -> bool,
) -> Result<(), WriteError> {
    if stop() {
        return Err(WriteError::Stopped);
    }
    let pixels = Pixels::new(image, reserved, display)
        .map_err(|bytes| WriteError::OutOfMemory { bytes })?;
    file::write(path, pixels, stop)
}

fn never() -> bool {
    false
}

/// The folder a path's file is in: its parent, or the current folder.
pub fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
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
            write(&path, &image, format, Display::linear()).unwrap();
            let read = image::open(&path).unwrap().to_rgb8();
            assert_eq!(read.as_raw(), &image.to_rgb8(Display::linear()), "{name}");
        }
    }

    #[test]
    fn exr_keeps_the_linear_values_beyond_one() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("g.exr");
        let image = gradient();
        write(&path, &image, Format::Exr, Display::linear()).unwrap();
        let read = image::open(&path).unwrap().to_rgb32f();
        let flat: Vec<f32> = image.pixels().iter().flatten().copied().collect();
        assert_eq!(read.as_raw(), &flat);
        assert_eq!(read.get_pixel(0, 0)[2], 2.5);
    }

    fn names_in(folder: &Path) -> Vec<std::ffi::OsString> {
        let mut names: Vec<_> = std::fs::read_dir(folder)
            .unwrap()
            .map(|entry| entry.unwrap().file_name())
            .collect();
        names.sort();
        names
    }

    fn always() -> bool {
        true
    }

    #[test]
    fn a_stop_before_the_write_keeps_the_previous_file() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("g.png");
        std::fs::write(&path, "previous").unwrap();
        let reserved = Reserved::new(4, 3, Format::Png).unwrap();
        let result =
            write_until(&path, gradient(), reserved, Display::linear(), always);
        assert!(matches!(result, Err(WriteError::Stopped)), "{result:?}");
        assert_eq!(std::fs::read(&path).unwrap(), b"previous");
        assert_eq!(names_in(folder.path()), vec!["g.png"]);
    }

    /// A stop request that arrives at the fifth look, in the middle of the
    /// encoding.
    fn at_the_fifth_look() -> bool {
        static LOOKS: std::sync::atomic::AtomicUsize =
            std::sync::atomic::AtomicUsize::new(0);
        LOOKS.fetch_add(1, std::sync::atomic::Ordering::SeqCst) >= 5
    }

    #[test]
    fn a_stop_during_the_encoding_abandons_it_and_removes_the_temporary_file() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("big.bmp");
        std::fs::write(&path, "previous").unwrap();
        // 786 kB of BMP: a dozen writes of the 64 kB buffer.
        let image = Image::new(512, 512);
        let reserved = Reserved::new(512, 512, Format::Bmp).unwrap();
        assert_eq!(reserved.bytes(), 512 * 512 * 3);
        let result = write_until(
            &path,
            image,
            reserved,
            Display::linear(),
            at_the_fifth_look,
        );
        assert!(matches!(result, Err(WriteError::Stopped)), "{result:?}");
        assert_eq!(std::fs::read(&path).unwrap(), b"previous");
        assert_eq!(names_in(folder.path()), vec!["big.bmp"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_replaced_file_keeps_its_permission_bits_and_a_new_one_is_readable() {
        use std::os::unix::fs::PermissionsExt;
        let folder = tempfile::tempdir().unwrap();
        let old = folder.path().join("old.png");
        std::fs::write(&old, "previous").unwrap();
        std::fs::set_permissions(&old, std::fs::Permissions::from_mode(0o600))
            .unwrap();
        write(&old, &gradient(), Format::Png, Display::linear()).unwrap();
        let mode =
            |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o7777;
        assert_eq!(mode(&old), 0o600);
        let new = folder.path().join("new.png");
        write(&new, &gradient(), Format::Png, Display::linear()).unwrap();
        assert_eq!(mode(&new) & 0o444, 0o444, "{:o}", mode(&new));
    }

    /// A disk that fills up after `room` bytes.
    #[derive(Debug)]
    struct FullAfter {
        room: usize,
        position: u64,
    }

    impl io::Write for FullAfter {
        fn write(&mut self, buffer: &[u8]) -> io::Result<usize> {
            if buffer.len() > self.room {
                return Err(io::Error::from_raw_os_error(28)); // ENOSPC
            }
            self.room -= buffer.len();
            self.position += buffer.len() as u64;
            Ok(buffer.len())
        }

        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    impl io::Seek for FullAfter {
        fn seek(&mut self, to: io::SeekFrom) -> io::Result<u64> {
            if let io::SeekFrom::Start(at) = to {
                self.position = at;
            }
            Ok(self.position)
        }
    }

    #[test]
    fn a_full_disk_is_reported_as_such_by_every_encoder() {
        let image = Image::new(300, 200);
        for format in [Format::Png, Format::Bmp, Format::Exr] {
            let pixels = Pixels::copied(&image, format, Display::linear()).unwrap();
            let sink = FullAfter {
                room: 1000,
                position: 0,
            };
            let error = file::encode_into(sink, &pixels, never).unwrap_err();
            let text = error.to_string();
            assert!(
                matches!(&error, WriteError::Io(e) if e.raw_os_error() == Some(28)),
                "{format:?}: {text}"
            );
            assert!(!text.contains("Format error"), "{format:?}: {text}");
        }
    }

    #[test]
    fn writing_leaves_no_temporary_file_behind() {
        let folder = tempfile::tempdir().unwrap();
        write(
            &folder.path().join("g.png"),
            &gradient(),
            Format::Png,
            Display::linear(),
        )
        .unwrap();
        let names: Vec<_> = std::fs::read_dir(folder.path())
            .unwrap()
            .map(|entry| entry.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("g.png")]);
    }
}
