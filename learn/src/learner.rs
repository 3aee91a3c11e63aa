//! The learner's side of a check: their stage built in their copy, and their binary run.
//!
//! The copy is built with the repository's build directory (`CARGO_BUILD_BUILD_DIR`), where
//! the dependencies it shares with the repository (the same versions from the same
//! `Cargo.lock`, the same profile and flags) are already compiled; its own binaries go to its
//! own `target/`.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use crate::copy::LearnerCopy;
use crate::error::Failure;
use crate::interrupt;
use crate::repository::{Directories, cargo};

/// The longest a render of the learner's may take.
pub const TIME_LIMIT: Duration = Duration::from_secs(300);

/// How much of the start of a stage's error output is kept, and as much of its end: a
/// stage that prints without end costs no more than twice this.
pub const KEPT_OUTPUT: usize = 16 * 1024;

/// The same for the report a stage prints of its own check (`--check-functions`): large
/// enough for every case's line, still bounded.
pub const KEPT_REPORT: usize = 8 * 1024 * 1024;

/// Builds the learner's `stage` (dev profile, offline); cargo's messages go to the terminal.
pub fn build(
    copy: &LearnerCopy,
    stage: &str,
    directories: &Directories,
) -> Result<(), Failure> {
    let mut command = Command::new(cargo());
    command
        .args(["build", "--quiet", "--offline", "-p", stage])
        .current_dir(&copy.root)
        .env("CARGO_BUILD_BUILD_DIR", &directories.build)
        .env("CARGO_TARGET_DIR", copy.path("target"))
        .stdin(Stdio::null());
    let cannot = |e: std::io::Error| Failure::io(format!("cannot run cargo: {e}"));
    let (running, _) = interrupt::spawn(&mut command).map_err(cannot)?;
    let status = running.wait(None).map_err(cannot)?;
    if status.is_some_and(|status| status.success()) {
        Ok(())
    } else {
        Err(Failure::build(format!(
            "your copy does not compile: cargo's messages above say where ({stage})"
        )))
    }
}

/// The learner's binary of `stage`.
pub fn binary(copy: &LearnerCopy, stage: &str) -> PathBuf {
    copy.path("target/debug").join(stage)
}

/// Why a run of the learner's binary gave no image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stopped(pub String);

/// Runs the learner's binary of `stage` with `arguments`; its output goes to `output`.
pub fn run(
    copy: &LearnerCopy,
    stage: &str,
    arguments: &[String],
    output: &Path,
) -> Result<Result<(), Stopped>, Failure> {
    let mut all = arguments.to_vec();
    all.extend(["--output".to_string(), output.display().to_string()]);
    Ok(match finish(copy, stage, &all, KEPT_OUTPUT)? {
        Err(stopped) => Err(stopped),
        Ok(ended) if ended.code == Some(0) => Ok(()),
        Ok(ended) => Err(Stopped(why_stopped(&ended.stderr, ended.code))),
    })
}

/// Runs the learner's binary of `stage` with `arguments` for what it prints (a check the
/// stage makes of itself, such as chapter 14's `--check-tree`): its exit code, 0 or 1, and
/// its standard output, bounded as its error output is.
pub fn run_printing(
    copy: &LearnerCopy,
    stage: &str,
    arguments: &[String],
) -> Result<Result<(i32, String), Stopped>, Failure> {
    Ok(match finish(copy, stage, arguments, KEPT_REPORT)? {
        Err(stopped) => Err(stopped),
        Ok(Ended {
            code: Some(code @ (0 | 1)),
            stdout,
            ..
        }) => Ok((code, stdout)),
        Ok(ended) => Err(Stopped(why_stopped(&ended.stderr, ended.code))),
    })
}

/// How a run of the learner's binary ended, with what it printed (bounded).
struct Ended {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the learner's binary of `stage` to its end, or stops it after [`TIME_LIMIT`].
fn finish(
    copy: &LearnerCopy,
    stage: &str,
    arguments: &[String],
    kept: usize,
) -> Result<Result<Ended, Stopped>, Failure> {
    let program = binary(copy, stage);
    let mut command = Command::new(&program);
    command
        .args(arguments)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let (running, stderr) = interrupt::spawn(&mut command).map_err(|e| {
        Failure::io(format!("cannot run {}: {e}", program.display()))
    })?;
    let read = |pipe: Option<Box<dyn Read + Send>>, limit: usize| {
        std::thread::spawn(move || match pipe {
            Some(pipe) => bounded(pipe, limit),
            None => String::new(),
        })
    };
    let printed = read(
        running
            .take_stdout()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
        kept,
    );
    let errors = read(
        stderr.map(|p| Box::new(p) as Box<dyn Read + Send>),
        KEPT_OUTPUT,
    );
    let status = running
        .wait(Some(TIME_LIMIT))
        .map_err(|e| Failure::io(format!("cannot wait for {stage}: {e}")))?;
    drop(running);
    let (stdout, stderr) = (
        printed.join().unwrap_or_default(),
        errors.join().unwrap_or_default(),
    );
    Ok(match status {
        None => Err(Stopped(format!(
            "did not finish within {} s: an endless loop? (a path whose bounces never run out, a recursion that never ends)",
            TIME_LIMIT.as_secs()
        ))),
        Some(status) => Ok(Ended {
            code: status.code(),
            stdout,
            stderr,
        }),
    })
}

/// What `pipe` gives until it closes, read as text, with no more than `limit` bytes kept
/// of its start (where a panic's message is) and `limit` of its end (where the last
/// words are): the middle of a longer output is left out, and a line says so.
pub fn bounded(mut pipe: impl Read, limit: usize) -> String {
    let mut head: Vec<u8> = Vec::new();
    let mut tail: Vec<u8> = Vec::new();
    let mut left_out = 0usize;
    let mut chunk = [0u8; 8192];
    loop {
        let read = match pipe.read(&mut chunk) {
            Ok(0) => break,
            Ok(read) => read,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(_) => break,
        };
        let mut bytes = &chunk[..read];
        let room = limit - head.len();
        let (first, rest) = bytes.split_at(room.min(bytes.len()));
        head.extend_from_slice(first);
        bytes = rest;
        tail.extend_from_slice(bytes);
        if tail.len() > 2 * limit {
            left_out += tail.len() - limit;
            tail.drain(..tail.len() - limit);
        }
    }
    if tail.len() > limit {
        left_out += tail.len() - limit;
        tail.drain(..tail.len() - limit);
    }
    let mut text = String::from_utf8_lossy(&head).into_owned();
    if left_out > 0 {
        text.push_str(&format!("\n[... {left_out} bytes left out ...]\n"));
    }
    text.push_str(&String::from_utf8_lossy(&tail));
    text
}

/// What a failed run's error output says, in a line or two.
pub fn why_stopped(stderr: &str, code: Option<i32>) -> String {
    let lines: Vec<&str> = stderr.lines().collect();
    if let Some(todo) = lines.iter().find(|l| l.contains("not yet implemented")) {
        let message = todo
            .split("not yet implemented: ")
            .nth(1)
            .unwrap_or(todo)
            .trim();
        let name = message
            .strip_prefix(crate::blank::MARKER)
            .and_then(|rest| rest.split(" (").next());
        return match name {
            Some(name) => format!(
                "stopped at a todo!(): {message}; `cargo learn hint {name}` says what it must do"
            ),
            None => format!("stopped at a todo!(): {message}"),
        };
    }
    if stderr.contains("has overflowed its stack") {
        return "crashed: stack overflow (a recursion that never ends: are the bounces counted down?)"
            .to_string();
    }
    if let Some(at) = lines.iter().position(|l| l.contains("panicked at")) {
        let place = lines[at].trim();
        let message = lines.get(at + 1).map_or("", |l| l.trim());
        return format!("panicked: {message} ({place})");
    }
    let last = lines.iter().rev().find(|l| !l.trim().is_empty());
    match (code, last) {
        (Some(code), Some(line)) => {
            format!("failed with exit code {code}: {}", line.trim())
        }
        (Some(code), None) => format!("failed with exit code {code}"),
        (None, _) => "was killed by a signal (a crash)".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_start_and_the_end_of_endless_output_are_kept() {
        let lines: String = (0..100_000).map(|i| format!("line {i}\n")).collect();
        let kept = bounded(lines.as_bytes(), 1000);
        assert!(kept.len() < 2100, "{}", kept.len());
        assert!(kept.starts_with("line 0\nline 1\n"), "{kept}");
        assert!(kept.contains(" bytes left out ...]\n"), "{kept}");
        assert!(kept.ends_with("line 99999\n"), "{kept}");
        assert_eq!(bounded("short\n".as_bytes(), 1000), "short\n");
    }

    #[test]
    fn a_todo_a_panic_and_an_overflow_are_told_apart() {
        let todo = "\nthread '<unnamed>' panicked at common/src/sphere.rs:42:9:\nnot yet implemented: write Sphere::intersect (chapter 1)\nnote: run with `RUST_BACKTRACE=1`\n";
        assert_eq!(
            why_stopped(todo, Some(101)),
            "stopped at a todo!(): write Sphere::intersect (chapter 1); `cargo learn hint Sphere::intersect` says what it must do"
        );
        let panic =
            "thread 'main' panicked at src/a.rs:1:2:\nindex out of bounds\n";
        assert_eq!(
            why_stopped(panic, Some(101)),
            "panicked: index out of bounds (thread 'main' panicked at src/a.rs:1:2:)"
        );
        let overflow = "\nthread '<unknown>' has overflowed its stack\nfatal runtime error: stack overflow\n";
        assert!(why_stopped(overflow, None).starts_with("crashed: stack overflow"));
        assert_eq!(
            why_stopped("error: bad\n", Some(2)),
            "failed with exit code 2: error: bad"
        );
    }
}
