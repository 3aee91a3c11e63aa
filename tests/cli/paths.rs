//! Paths that cannot take the image, found before rendering: each is refused at
//! once.

use super::Case;

/// One case per way an output or scene path can be wrong or unusable.
pub fn cases() -> Vec<Case> {
    let long_name = format!("{}.png", "n".repeat(252));
    let mut cases = vec![
        Case::new(&["--output", "x.png/"], 2, "ends with '/'"),
        Case::new(
            &["--output", &long_name],
            2,
            "256 bytes long, more than the 255",
        ),
        Case::new(
            &["--output", "afile/x.png"],
            2,
            "afile is a file, not a folder",
        )
        .with_file("afile", "not a folder"),
        Case::new(
            &["--output", "afile/b/x.png"],
            2,
            "afile is a file, not a folder",
        )
        .with_file("afile", "not a folder"),
        Case::new(
            &["--scene", "."],
            2,
            "cannot read scene file .: it is a folder",
        ),
        Case::new(&["--scene", "huge.json"], 2, "larger than 1048576 bytes")
            .with_file("huge.json", &" ".repeat((1 << 20) + 1)),
    ];
    if std::path::Path::new("/dev/zero").exists() {
        cases.push(Case::new(
            &["--scene", "/dev/zero"],
            2,
            "/dev/zero: not a regular file (a FIFO, a device or a socket)",
        ));
    }
    if cfg!(target_os = "linux") {
        // Reading a process's own memory at offset 0 fails with EIO, even for root:
        // a file that is there but cannot be read, which is the system's failure
        // (exit 1).
        cases.push(Case::new(
            &["--scene", "/proc/self/mem"],
            1,
            "cannot read scene file /proc/self/mem: Input/output error",
        ));
    }
    cases
}
