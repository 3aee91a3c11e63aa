//! Signals: a render stopped while it runs, or while its file is being written,
//! keeps the previous file, leaves nothing behind and exits with 128 + the signal's
//! number.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::listing;

/// The exit code a signal's stop gives, by the name `kill` takes.
pub fn exit_code(signal: &str) -> i32 {
    match signal {
        "-HUP" => 129,
        "-INT" => 130,
        "-TERM" => 143,
        other => panic!("no exit code for {other}"),
    }
}

/// Starts a render over an existing `out.<extension>` and sends it `signal` as soon
/// as its temporary file appears, that is while the image is being encoded and
/// written. Checks that it then exits with the signal's code and one line, that the
/// old file is untouched and that no temporary file is left. `render` must take
/// long enough to write for the signal to come before the rename (a 4096 x 4096 BMP
/// takes a quarter of a second or more).
pub fn interrupt_while_writing(
    binary: &str,
    render: &[&str],
    extension: &str,
    signal: &str,
) {
    let folder = tempfile::tempdir().expect("temporary folder");
    let name = format!("out.{extension}");
    let previous = b"the previous figure".to_vec();
    std::fs::write(folder.path().join(&name), &previous).expect("previous file");
    let mut child = Command::new(binary)
        .args(render)
        .args(["-o", &name])
        .current_dir(folder.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the render");
    let started = Instant::now();
    let writing = || {
        listing(folder.path())
            .iter()
            .any(|n| n.starts_with(".partial-"))
    };
    while !writing() {
        assert!(
            child.try_wait().expect("poll").is_none(),
            "the run ended before its temporary file was seen"
        );
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no temporary file"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
    let kill = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(kill.success());
    let output = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        output.status.code(),
        Some(exit_code(signal)),
        "{signal} while writing: {stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("no image written"), "{stderr}");
    assert_eq!(
        std::fs::read(folder.path().join(&name)).expect("old file"),
        previous,
        "{name} was replaced"
    );
    assert_eq!(listing(folder.path()), vec![name], "files left behind");
}

/// Starts a long render over an existing `out.png`, sends it `signal` after half a
/// second, and checks that it stops within two seconds, that `out.png` is untouched
/// and that nothing else was left in the folder. Returns the exit code and stderr
/// (`None` if killed by the signal).
pub fn interrupt(
    binary: &str,
    long_render: &[&str],
    signal: &str,
) -> (Option<i32>, String) {
    let folder = tempfile::tempdir().expect("temporary folder");
    let previous = b"the previous figure".to_vec();
    std::fs::write(folder.path().join("out.png"), &previous)
        .expect("previous file");
    let mut child = Command::new(binary)
        .args(long_render)
        .args(["-o", "out.png"])
        .current_dir(folder.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the render");
    std::thread::sleep(Duration::from_millis(500));
    assert!(
        child.try_wait().expect("poll").is_none(),
        "the render finished too soon to interrupt"
    );
    let sent = Instant::now();
    let kill = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(kill.success());
    let status = loop {
        if let Some(status) = child.try_wait().expect("poll") {
            break status;
        }
        assert!(
            sent.elapsed() < Duration::from_secs(2),
            "still running 2 s after {signal}"
        );
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(
        &mut child.stderr.take().expect("stderr"),
        &mut stderr,
    )
    .expect("read stderr");
    assert_eq!(
        std::fs::read(folder.path().join("out.png")).expect("out.png"),
        previous,
        "out.png changed"
    );
    assert_eq!(
        listing(folder.path()),
        vec!["out.png".to_string()],
        "files left behind"
    );
    (status.code(), stderr)
}
