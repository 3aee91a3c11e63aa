//! Standard output and standard error that cannot be written: a full device, a
//! reader that has gone. None of them may make a binary panic or abort; a written
//! image stays written.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Output, Stdio};

use serde_json::{Value, json};

use super::{describe, edited, listing};

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

/// Runs `binary` in `folder` with stdout and stderr as given.
fn run_with(
    binary: &str,
    folder: &Path,
    args: &[String],
    stdout: Stdio,
    stderr: Stdio,
) -> Output {
    Command::new(binary)
        .args(args)
        .current_dir(folder)
        .stdout(stdout)
        .stderr(stderr)
        .output()
        .expect("run the binary")
}

fn full() -> Stdio {
    Stdio::from(std::fs::File::create("/dev/full").expect("/dev/full"))
}

/// Checks every case of a stream that cannot be written (Linux: they need
/// `/dev/full`).
pub fn check_streams(binary: &str) {
    if !Path::new("/dev/full").exists() {
        return;
    }
    let folder = tempfile::tempdir().expect("temporary folder");
    let at = folder.path();
    let small = args(&["--width", "8", "--height", "6", "-o", "p.png"]);

    // A full standard output after the render: exit 1, the image is there all the
    // same.
    let output = run_with(binary, at, &small, full(), Stdio::piped());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "stdout full: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains(
            "cannot write to standard output (the image p.png was written)"
        ) && stderr.contains("No space left on device"),
        "{stderr}"
    );
    assert_eq!(
        png_size(&at.join("p.png")),
        Some((8, 6)),
        "the image was written"
    );
    assert_eq!(listing(at), vec!["p.png".to_string()]);

    // A full stderr with a usage error, and --help or --describe into a full
    // stdout.
    for (list, code) in [
        (&["--width", "0"][..], 2),
        (&["--help"][..], 1),
        (&["--describe"][..], 1),
    ] {
        let errors_full = list == ["--width", "0"];
        let (stdout, stderr) = if errors_full {
            (Stdio::piped(), full())
        } else {
            (full(), Stdio::piped())
        };
        let output = run_with(binary, at, &args(list), stdout, stderr);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(code), "{list:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{list:?}: {stderr}");
        if !errors_full {
            assert!(
                stderr.contains("No space left on device"),
                "{list:?}: {stderr}"
            );
        }
    }
    check_closed_pipes(binary, at);
}

/// A reader that goes away: after one byte of a long `--describe`, and before a
/// render ends.
fn check_closed_pipes(binary: &str, at: &Path) {
    // Some 1500 spheres: well over a pipe's 64 kB, so the writer is still writing
    // when the reader leaves.
    let scene = edited(&describe(binary), |j| {
        let first = j["spheres"][0].clone();
        let spheres: Vec<Value> = (0..1500)
            .map(|i| {
                let mut sphere = first.clone();
                sphere["name"] = json!(format!("copy {i}"));
                sphere
            })
            .collect();
        j["spheres"] = json!(spheres);
    });
    assert!(scene.len() > 100_000, "{}", scene.len());
    std::fs::write(at.join("big.json"), &scene).expect("scene file");
    let mut child = Command::new(binary)
        .args(["--scene", "big.json", "--describe"])
        .current_dir(at)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start --describe");
    let mut stdout = child.stdout.take().expect("stdout");
    let mut first = [0u8; 1];
    stdout.read_exact(&mut first).expect("one byte");
    drop(stdout);
    let output = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        output.status.code(),
        Some(141),
        "--describe | head -c1: {stderr}"
    );
    assert!(stderr.is_empty(), "a closed pipe ends quietly: {stderr}");

    let mut child = Command::new(binary)
        .args(["--width", "64", "--height", "64", "-o", "q.png"])
        .current_dir(at)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start a render");
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(141), "render | closed: {stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(
        png_size(&at.join("q.png")),
        Some((64, 64)),
        "the image stays written"
    );
}

/// The width and height in a PNG file's header, if it is one.
pub fn png_size(path: &Path) -> Option<(u32, u32)> {
    let bytes = std::fs::read(path).ok()?;
    let number = |at: usize| {
        Some(u32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
    };
    (bytes.get(1..4) == Some(b"PNG")).then_some(())?;
    Some((number(16)?, number(20)?))
}
