//! Whether an output path can be written, found out before a long render rather
//! than after it.

use std::fmt;
use std::fs;
use std::io::ErrorKind;
use std::path::Path;

use super::{Format, folder_of};

/// The longest file name most file systems take, in bytes (Linux's and macOS's
/// `NAME_MAX`).
pub const MAX_NAME_BYTES: usize = 255;

/// Why an output path cannot be written.
#[derive(Debug, PartialEq, Eq)]
pub enum TargetError {
    /// The path itself is wrong: no format, a folder, a folder that does not exist,
    /// a name too long. The command must change.
    Wrong(String),
    /// The path is right but the system will not let the file be written there.
    Refused(String),
}

impl fmt::Display for TargetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TargetError::Wrong(why) | TargetError::Refused(why) => f.write_str(why),
        }
    }
}

/// Checks that an image can be written at `path`, and returns the format its
/// extension asks for. Creates and removes a probe file in the folder; writes
/// nothing else.
pub fn check(path: &Path) -> Result<Format, TargetError> {
    let shown = path.display();
    let wrong =
        |why: String| Err(TargetError::Wrong(format!("--output {shown}: {why}")));
    let format = match Format::from_path(path) {
        Ok(format) => format,
        Err(unknown) => return wrong(unknown.to_string()),
    };
    let text = path.as_os_str().as_encoded_bytes();
    if text.ends_with(b"/") || text.ends_with(b"/.") || path.file_name().is_none() {
        return wrong(
            "ends with '/', so it names a folder, not a file".to_string(),
        );
    }
    let name_bytes = path.file_name().map_or(0, |name| name.len());
    if name_bytes > MAX_NAME_BYTES {
        return wrong(format!(
            "the file name is {name_bytes} bytes long, more than the {MAX_NAME_BYTES} a file name may have"
        ));
    }
    let folder = folder_of(path);
    match fs::metadata(folder) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => {
            return wrong(format!("{} is a file, not a folder", folder.display()));
        }
        Err(e) => return Err(folder_error(path, folder, e)),
    }
    let existing = match fs::metadata(path) {
        Ok(meta) if meta.is_dir() => {
            return Err(TargetError::Wrong(format!(
                "--output {shown} is a folder, not a file"
            )));
        }
        Ok(_) => fs::symlink_metadata(path).ok(),
        Err(e) if e.kind() == ErrorKind::NotFound => None,
        Err(e) => return Err(folder_error(path, folder, e)),
    };
    // Try a file in that folder now rather than after a long render.
    let probe = tempfile::Builder::new()
        .prefix(".probe-")
        .tempfile_in(folder)
        .map_err(|e| {
            TargetError::Refused(format!(
                "cannot write in {}: {}",
                folder.display(),
                e
            ))
        })?;
    if let Some(existing) = existing {
        replaceable(path, folder, &existing, probe.path())?;
    }
    Ok(format)
}

/// What an error about the folder or the file means, in words.
fn folder_error(path: &Path, folder: &Path, error: std::io::Error) -> TargetError {
    let shown = path.display();
    match error.kind() {
        ErrorKind::NotFound => TargetError::Wrong(format!(
            "--output {shown}: the folder {} does not exist",
            folder.display()
        )),
        ErrorKind::NotADirectory => {
            let file = first_file_on_the_way(folder);
            TargetError::Wrong(format!(
                "--output {shown}: {} is a file, not a folder",
                file.map_or_else(
                    || folder.display().to_string(),
                    |f| f.display().to_string()
                )
            ))
        }
        ErrorKind::InvalidFilename => TargetError::Wrong(format!(
            "--output {shown}: the path is too long for the file system"
        )),
        _ => TargetError::Refused(format!("--output {shown}: {error}")),
    }
}

/// The first ancestor of `folder`, from the root down, that exists and is not a
/// folder.
fn first_file_on_the_way(folder: &Path) -> Option<&Path> {
    let mut ancestors: Vec<&Path> = folder
        .ancestors()
        .filter(|a| !a.as_os_str().is_empty())
        .collect();
    ancestors.reverse();
    for ancestor in ancestors {
        match fs::metadata(ancestor) {
            Ok(meta) if meta.is_dir() => continue,
            Ok(_) => return Some(ancestor),
            Err(_) => return None,
        }
    }
    None
}

/// Whether an existing file may be replaced by a rename: not, in a sticky folder
/// (like /tmp), when it belongs to someone else than the user, who owns neither it
/// nor the folder.
#[cfg(unix)]
fn replaceable(
    path: &Path,
    folder: &Path,
    existing: &fs::Metadata,
    probe: &Path,
) -> Result<(), TargetError> {
    use std::os::unix::fs::MetadataExt;
    const STICKY: u32 = 0o1000;
    let (Ok(folder_meta), Ok(probe_meta)) =
        (fs::metadata(folder), fs::metadata(probe))
    else {
        return Ok(());
    };
    // The probe was made by this process: its owner is who we write as.
    let user = probe_meta.uid();
    let sticky = folder_meta.mode() & STICKY != 0;
    if sticky && user != 0 && existing.uid() != user && folder_meta.uid() != user {
        return Err(TargetError::Refused(format!(
            "--output {}: the file belongs to another user, in a folder ({}) where only its owner may replace it",
            path.display(),
            folder.display()
        )));
    }
    Ok(())
}

#[cfg(not(unix))]
fn replaceable(
    _path: &Path,
    _folder: &Path,
    _existing: &fs::Metadata,
    _probe: &Path,
) -> Result<(), TargetError> {
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_in(folder: &Path, path: &str) -> TargetError {
        check(&folder.join(path)).unwrap_err()
    }

    #[test]
    fn a_good_path_gives_its_format_and_leaves_nothing() {
        let folder = tempfile::tempdir().unwrap();
        assert_eq!(check(&folder.path().join("a.EXR")), Ok(Format::Exr));
        std::fs::write(folder.path().join("old.png"), "x").unwrap();
        assert_eq!(check(&folder.path().join("old.png")), Ok(Format::Png));
        let names: Vec<_> = std::fs::read_dir(folder.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    #[test]
    fn wrong_paths_say_what_is_wrong() {
        let folder = tempfile::tempdir().unwrap();
        let root = folder.path();
        std::fs::write(root.join("afile"), "x").unwrap();
        std::fs::create_dir(root.join("taken.png")).unwrap();
        let long = format!("{}.png", "n".repeat(252));
        for (path, says) in [
            ("x.png/", "ends with '/'"),
            ("x.png/.", "ends with '/'"),
            (long.as_str(), "256 bytes long"),
            ("afile/x.png", "afile is a file, not a folder"),
            ("afile/deeper/x.png", "afile is a file, not a folder"),
            ("taken.png", "is a folder, not a file"),
            ("no/such/x.png", "does not exist"),
            ("x.jpg", "unknown extension"),
        ] {
            match error_in(root, path) {
                TargetError::Wrong(why) => {
                    assert!(why.contains(says), "{path}: {why}")
                }
                other => panic!("{path}: {other:?}"),
            }
        }
    }
}
