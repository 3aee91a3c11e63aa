//! The temporary file, the encoder's thread and the final rename.
//!
//! The encoder runs on a thread of its own while this one watches for a stop
//! request, so that a stop does not wait for a write that does not return: the
//! temporary file is removed (which needs the disk to answer) and the caller told,
//! and the thread, if it is stuck, ends with the process.

use std::fs::{self, File};
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::Path;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use super::{Pixels, WriteError, folder_of};

/// How often a stop request is looked for while the encoder works.
const POLL: Duration = Duration::from_millis(20);

/// Writes `pixels` to a temporary file beside `path`, then renames it over `path`,
/// unless `stop` says otherwise first.
pub fn write(
    path: &Path,
    pixels: Pixels,
    stop: fn() -> bool,
) -> Result<(), WriteError> {
    let previous = fs::metadata(path).ok().map(|m| m.permissions());
    let mut builder = tempfile::Builder::new();
    builder.prefix(".partial-").suffix(".tmp");
    #[cfg(unix)]
    {
        // A temporary file is private (0600) by default; an image is not.
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(fs::Permissions::from_mode(0o644));
    }
    let temporary = builder.tempfile_in(folder_of(path))?;
    if let Some(permissions) = previous {
        // The file it replaces keeps its permission bits.
        fs::set_permissions(temporary.path(), permissions)?;
    }
    let (file, temporary) = temporary.into_parts();
    let (done, result) = mpsc::channel();
    std::thread::Builder::new()
        .name("encoder".to_string())
        .spawn(move || {
            let _ = done.send(encode(file, &pixels, stop));
        })?;
    loop {
        match result.recv_timeout(POLL) {
            Ok(outcome) => {
                outcome?;
                break;
            }
            Err(RecvTimeoutError::Timeout) if stop() => {
                return Err(WriteError::Stopped);
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => {
                return Err(WriteError::Io(io::Error::other(
                    "the encoder ended without a result",
                )));
            }
        }
    }
    // The last moment to change one's mind: after the rename the new image is in
    // place.
    if stop() {
        return Err(WriteError::Stopped);
    }
    temporary
        .persist(path)
        .map_err(|e| WriteError::Io(e.error))?;
    Ok(())
}

/// Encodes into the file and makes it durable; on failure, the cause that matters.
fn encode(
    file: File,
    pixels: &Pixels,
    stop: fn() -> bool,
) -> Result<(), WriteError> {
    let file = encode_into(file, pixels, stop)?;
    file.sync_all()?;
    Ok(())
}

/// Encodes into `sink`, stopping at its first write after `stop` says so.
pub(super) fn encode_into<W: Write + Seek>(
    sink: W,
    pixels: &Pixels,
    stop: fn() -> bool,
) -> Result<W, WriteError> {
    let mut sink = Watched {
        inner: sink,
        stop,
        stopped: false,
        failure: None,
    };
    let encoded = {
        let mut writer = BufWriter::with_capacity(1 << 16, &mut sink);
        pixels
            .encode(&mut writer)
            .map_err(|e| match e {
                image::ImageError::IoError(io) => io,
                other => io::Error::other(other),
            })
            .and_then(|()| writer.flush())
    };
    match encoded {
        Ok(()) => Ok(sink.inner),
        Err(_) if sink.stopped => Err(WriteError::Stopped),
        // The encoder may have wrapped the file's error in one of its own ("Format
        // error ..."); the file's own error says what happened.
        Err(error) => Err(WriteError::Io(sink.failure.take().unwrap_or(error))),
    }
}

/// The file, refusing to go on once a stop is requested, and keeping the first
/// error it gave.
struct Watched<W> {
    inner: W,
    stop: fn() -> bool,
    stopped: bool,
    failure: Option<io::Error>,
}

impl<W> Watched<W> {
    fn check(&mut self) -> io::Result<()> {
        if (self.stop)() {
            self.stopped = true;
            return Err(io::Error::other("stop requested"));
        }
        Ok(())
    }

    fn keep<T>(&mut self, result: io::Result<T>) -> io::Result<T> {
        if let Err(error) = &result
            && self.failure.is_none()
            && error.kind() != io::ErrorKind::Interrupted
        {
            self.failure = Some(match error.raw_os_error() {
                Some(code) => io::Error::from_raw_os_error(code),
                None => io::Error::new(error.kind(), error.to_string()),
            });
        }
        result
    }
}

impl<W: Write> Write for Watched<W> {
    fn write(&mut self, buffer: &[u8]) -> io::Result<usize> {
        self.check()?;
        let result = self.inner.write(buffer);
        self.keep(result)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.check()?;
        let result = self.inner.flush();
        self.keep(result)
    }
}

impl<W: Seek> Seek for Watched<W> {
    fn seek(&mut self, position: SeekFrom) -> io::Result<u64> {
        self.check()?;
        let result = self.inner.seek(position);
        self.keep(result)
    }
}
