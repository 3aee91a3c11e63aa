//! Limits of the system the binary runs on: memory, file size, who may replace a
//! file. Each is met with one line and exit code 1, before rendering where it can
//! be known then, and with nothing left behind.

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use super::listing;

/// Runs `binary args` in `folder` through `sh -c`, after the shell commands `setup`
/// (limits).
fn run_limited(setup: &str, binary: &str, folder: &Path, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("{setup} && exec \"$0\" \"$@\""))
        .arg(binary)
        .args(args)
        .current_dir(folder)
        .output()
        .expect("run sh")
}

fn one_error_line(output: &Output, code: i32, says: &str, shown: &str) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(code), "{shown}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{shown}: {stderr}");
    assert!(
        stderr.contains(says),
        "{shown}: expected {says:?} in {stderr}"
    );
}

/// The largest image under a memory limit too small for it: refused before
/// rendering (so at once), for each format with its own need. Linux only
/// (`ulimit -v`).
pub fn check_memory_limits(binary: &str) {
    if !cfg!(target_os = "linux") {
        return;
    }
    // An 8192 x 8192 image is 805 MB; an 8-bit file needs 201 MB more.
    for (name, kilobytes) in [
        ("big.png", 1_000_000),
        ("big.bmp", 1_000_000),
        ("big.exr", 700_000),
    ] {
        let folder = tempfile::tempdir().expect("temporary folder");
        let start = Instant::now();
        let args = ["--width", "8192", "--height", "8192", "-o", name];
        let output = run_limited(
            &format!("ulimit -v {kilobytes}"),
            binary,
            folder.path(),
            &args,
        );
        one_error_line(&output, 1, "not enough memory: 8192 x 8192 pixels", name);
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "{name}: not refused up front"
        );
        assert!(
            listing(folder.path()).is_empty(),
            "{name}: files left behind"
        );
    }
}

/// A file-size limit hit while writing (as a full disk would be): the file system's
/// own error, not the encoder's ("Format error ..."), the old file kept, no
/// temporary file left.
pub fn check_file_too_large(binary: &str) {
    if !cfg!(unix) {
        return;
    }
    for name in ["out.png", "out.bmp", "out.exr"] {
        let folder = tempfile::tempdir().expect("temporary folder");
        std::fs::write(folder.path().join(name), "previous").expect("old file");
        // SIGXFSZ ignored, so that the write fails with EFBIG instead of killing
        // the process.
        let args = ["--width", "128", "--height", "128", "-o", name];
        let output =
            run_limited("trap '' XFSZ; ulimit -f 1", binary, folder.path(), &args);
        one_error_line(
            &output,
            1,
            &format!("cannot write {name}: File too large"),
            name,
        );
        let kept = std::fs::read(folder.path().join(name)).expect("old file");
        assert_eq!(kept, b"previous", "{name} changed");
        assert_eq!(listing(folder.path()), vec![name.to_string()]);
    }
}

/// A file that is replaced keeps its permission bits.
pub fn check_permissions_kept(binary: &str) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let folder = tempfile::tempdir().expect("temporary folder");
        let path = folder.path().join("out.png");
        std::fs::write(&path, "previous").expect("old file");
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600))
            .expect("chmod");
        let output = super::run_in(
            binary,
            folder.path(),
            &["--width", "8", "--height", "8", "-o", "out.png"].map(String::from),
        );
        assert!(output.status.success(), "{output:?}");
        let mode = std::fs::metadata(&path)
            .expect("out.png")
            .permissions()
            .mode();
        assert_eq!(mode & 0o7777, 0o600, "{mode:o}");
    }
    let _ = binary;
}

/// A file of someone else in a sticky folder (like /tmp) cannot be replaced by a
/// rename: said before rendering. Needs root, to make the files and run the binary
/// as `nobody`.
pub fn check_sticky_folder(binary: &str) {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::PermissionsExt;
        let root = Command::new("id").arg("-u").output().ok();
        let is_root = root.is_some_and(|o| o.stdout.starts_with(b"0\n"));
        if !is_root || !Path::new("/usr/bin/setpriv").exists() {
            return;
        }
        let folder = tempfile::tempdir().expect("temporary folder");
        let open = std::fs::Permissions::from_mode(0o755);
        std::fs::set_permissions(folder.path(), open).expect("chmod");
        let sticky = folder.path().join("shared");
        std::fs::create_dir(&sticky).expect("folder");
        std::fs::set_permissions(&sticky, std::fs::Permissions::from_mode(0o1777))
            .expect("chmod");
        std::fs::write(sticky.join("x.png"), "root's file").expect("file");
        let start = Instant::now();
        let output = Command::new("setpriv")
            .args(["--reuid=65534", "--regid=65534", "--clear-groups", binary])
            .args(["--width", "4096", "--height", "4096", "-o", "shared/x.png"])
            .current_dir(folder.path())
            .output()
            .expect("setpriv");
        one_error_line(
            &output,
            1,
            "the file belongs to another user",
            "sticky folder",
        );
        assert!(start.elapsed() < Duration::from_secs(20));
        let kept = std::fs::read(sticky.join("x.png")).expect("file");
        assert_eq!(kept, b"root's file");
        assert_eq!(listing(&sticky), vec!["x.png".to_string()]);
    }
    let _ = binary;
}
