//! Reading the files a scene is made of (the scene file, its models and pictures),
//! each with a limit on its size, and why one could not be read: the lowest layer of
//! the scene files, below the geometry that is read from them.

use std::fmt;
use std::fs::File;
use std::io::{ErrorKind, Read};
use std::path::Path;

/// Why a scene file gave no scene.
#[derive(Debug, PartialEq)]
pub enum LoadError {
    /// The file is there but the system would not let it be read (permission, a
    /// read error).
    Unreadable(String),
    /// The path names no file, or the file holds no scene that can be rendered.
    Invalid(String),
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Unreadable(why) | LoadError::Invalid(why) => {
                f.write_str(why)
            }
        }
    }
}

impl std::error::Error for LoadError {}

impl LoadError {
    /// The same error, its message starting with `what` (`meshes[0]`, a scene
    /// file's path): where the trouble is.
    pub fn within(self, what: &str) -> LoadError {
        match self {
            LoadError::Unreadable(why) => {
                LoadError::Unreadable(format!("{what}: {why}"))
            }
            LoadError::Invalid(why) => LoadError::Invalid(format!("{what}: {why}")),
        }
    }
}

/// The largest scene file read, in bytes (1 MiB): some thousands of spheres, far
/// more than a scene without an acceleration structure can render in a reasonable
/// time. Reading stops there, so that `--scene /dev/zero` fails at once.
pub const MAX_SCENE_BYTES: u64 = 1 << 20;

/// The largest model or picture file read, in bytes (256 MiB): an OBJ file of some
/// millions of triangles.
pub const MAX_MODEL_BYTES: u64 = 1 << 28;

/// The text of the scene file at `path`.
pub fn text(path: &Path) -> Result<String, LoadError> {
    let name = path.display();
    let bytes = bytes(path, "scene file", MAX_SCENE_BYTES)?;
    String::from_utf8(bytes).map_err(|e| {
        LoadError::Invalid(format!(
            "scene file {name} is not UTF-8 text (byte {} is not)",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// The bytes of the file at `path`, at most `limit` of them; `what` names the
/// file in messages ("scene file", "model").
pub fn bytes(path: &Path, what: &str, limit: u64) -> Result<Vec<u8>, LoadError> {
    let name = shown(path);
    let cannot = |e: std::io::Error| {
        // ELOOP, which std names only in an unstable kind.
        let looped = cfg!(target_os = "linux") && e.raw_os_error() == Some(40);
        let why = match e.kind() {
            _ if looped => "a loop of symbolic links".to_string(),
            ErrorKind::InvalidInput => "the path holds a NUL byte".to_string(),
            ErrorKind::NotFound => "no such file".to_string(),
            ErrorKind::IsADirectory => "it is a folder, not a file".to_string(),
            ErrorKind::NotADirectory => {
                "a part of the path is a file, not a folder".to_string()
            }
            ErrorKind::InvalidFilename => {
                "the path is too long for the file system".to_string()
            }
            _ => e.to_string(),
        };
        let message = format!("cannot read {what} {name}: {why}");
        match e.kind() {
            // The path names no file that could hold a scene: the command must
            // change.
            _ if looped => LoadError::Invalid(message),
            ErrorKind::NotFound
            | ErrorKind::IsADirectory
            | ErrorKind::NotADirectory
            | ErrorKind::InvalidInput
            | ErrorKind::InvalidFilename => LoadError::Invalid(message),
            // A file is there, and the system will not give its bytes.
            _ => LoadError::Unreadable(message),
        }
    };
    let file = open_without_waiting(path).map_err(cannot)?;
    let kind = file.metadata().map_err(cannot)?.file_type();
    if !kind.is_file() {
        let why = match kind.is_dir() {
            true => "it is a folder, not a file",
            false => "not a regular file (a FIFO, a device or a socket)",
        };
        return Err(LoadError::Invalid(format!(
            "cannot read {what} {name}: {why}"
        )));
    }
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > limit {
        let mib = limit >> 20;
        return Err(LoadError::Invalid(format!(
            "{what} {name} is larger than {limit} bytes ({mib} MiB), the most a {what} may be"
        )));
    }
    Ok(bytes)
}

/// The file opened for reading, without waiting: opening a FIFO that no program
/// writes to would wait for one forever, before there is a file to look at.
fn open_without_waiting(path: &Path) -> std::io::Result<File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(all(
        target_os = "linux",
        any(
            target_arch = "x86_64",
            target_arch = "x86",
            target_arch = "aarch64",
            target_arch = "arm",
            target_arch = "riscv64"
        )
    ))]
    {
        use std::os::unix::fs::OpenOptionsExt;
        const O_NONBLOCK: i32 = 0o4000; // Linux's value on these processors
        options.custom_flags(O_NONBLOCK);
    }
    options.open(path)
}

/// A path as a message shows it: control characters (a NUL, a newline) escaped, so
/// that the message stays one line of text.
pub fn shown(path: &Path) -> String {
    let text = path.display().to_string();
    if !text.chars().any(char::is_control) {
        return text;
    }
    text.chars()
        .map(|c| match c.is_control() {
            true => c.escape_default().to_string(),
            false => c.to_string(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_is_refused_as_no_regular_file() {
        let path = Path::new("/dev/zero");
        if !path.exists() {
            return;
        }
        let error = text(path).unwrap_err();
        assert!(
            matches!(&error, LoadError::Invalid(why) if why.ends_with("/dev/zero: not a regular file (a FIFO, a device or a socket)")),
            "{error:?}"
        );
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_fifo_a_loop_of_links_and_a_nul_byte_are_wrong_paths_told_at_once() {
        let folder = tempfile::tempdir().unwrap();
        let fifo = folder.path().join("pipe.obj");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|status| status.success()) {
            // Nothing writes to it: opening it must not wait.
            let error = bytes(&fifo, "model", MAX_MODEL_BYTES).unwrap_err();
            assert!(
                matches!(&error, LoadError::Invalid(why) if why.contains("not a regular file")),
                "{error:?}"
            );
        }
        let a = folder.path().join("a.obj");
        let b = folder.path().join("b.obj");
        std::os::unix::fs::symlink(&b, &a).unwrap();
        std::os::unix::fs::symlink(&a, &b).unwrap();
        let error = bytes(&a, "model", MAX_MODEL_BYTES).unwrap_err();
        assert!(
            matches!(&error, LoadError::Invalid(why) if why.ends_with("a.obj: a loop of symbolic links")),
            "{error:?}"
        );
        let nul = Path::new("bad\0name.obj");
        let error = bytes(nul, "model", MAX_MODEL_BYTES).unwrap_err();
        assert_eq!(
            error,
            LoadError::Invalid(
                "cannot read model bad\\u{0}name.obj: the path holds a NUL byte"
                    .to_string()
            )
        );
    }

    #[test]
    fn a_file_of_exactly_the_limit_is_read_and_one_byte_more_is_not() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("s.json");
        std::fs::write(&path, " ".repeat(MAX_SCENE_BYTES as usize)).unwrap();
        assert_eq!(text(&path).unwrap().len() as u64, MAX_SCENE_BYTES);
        std::fs::write(&path, " ".repeat(MAX_SCENE_BYTES as usize + 1)).unwrap();
        assert!(matches!(text(&path), Err(LoadError::Invalid(_))));
    }

    #[test]
    fn missing_files_and_folders_are_wrong_paths_and_bytes_must_be_text() {
        let folder = tempfile::tempdir().unwrap();
        let missing = text(&folder.path().join("absent.json")).unwrap_err();
        assert!(
            matches!(&missing, LoadError::Invalid(why) if why.contains("no such file")),
            "{missing:?}"
        );
        let dir = text(folder.path()).unwrap_err();
        assert!(
            matches!(&dir, LoadError::Invalid(why) if why.contains("is a folder")),
            "{dir:?}"
        );
        let binary = folder.path().join("b.json");
        std::fs::write(&binary, [b'{', 0xff, b'}']).unwrap();
        let error = text(&binary).unwrap_err();
        assert!(
            matches!(&error, LoadError::Invalid(why) if why.contains("not UTF-8")),
            "{error:?}"
        );
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_file_whose_bytes_cannot_be_read_is_the_systems_failure() {
        // Reading a process's memory at offset 0 fails with an I/O error, even for
        // root.
        let error = text(Path::new("/proc/self/mem")).unwrap_err();
        assert!(
            matches!(&error, LoadError::Unreadable(why) if why.contains("cannot read scene file")),
            "{error:?}"
        );
    }
}
