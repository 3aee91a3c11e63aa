//! `learn watch`: the check again each time a source file of the copy changes, as
//! learners know it from rustlings. The screen is cleared before each check and its
//! verdict printed on top, its details after; cargo's messages, when the copy does
//! not compile, come first. Ctrl-C ends it.

use std::io::Write;
use std::time::Duration;

use crate::check::{self, Request};
use crate::copy::LearnerCopy;
use crate::error::Failure;
use crate::repository::Repository;

/// How often the copy's files are looked at.
const POLL: Duration = Duration::from_millis(400);

/// Clears a terminal and puts the cursor at its top left.
const CLEAR: &str = "\x1b[2J\x1b[H";

/// Checks the copy, then again after every change to its sources, until stopped
/// (or, with `rounds`, after that many checks: for the tests).
pub fn watch(
    repository: &Repository,
    copy: &LearnerCopy,
    request: Request,
    rounds: Option<u32>,
    out: &mut dyn Write,
) -> Result<(), Failure> {
    let mut done = 0;
    loop {
        let seen = copy.fingerprint()?;
        let watching = format!(
            "Watching {} for changes (Ctrl-C to stop)...",
            crate::shown::shown(&copy.root)
        );
        let _ = writeln!(out, "{CLEAR}cargo learn watch: checking...");
        let _ = out.flush();
        let mut details = Vec::new();
        let result = check::run(repository, copy, request, &mut details);
        let details = String::from_utf8_lossy(&details);
        let _ = match result {
            Ok(passed) => {
                let verdict = if passed { "agrees" } else { "DIFFERS" };
                let last = details.lines().rev().find(|l| !l.trim().is_empty());
                // The check ran: a clean screen, its verdict on top.
                write!(
                    out,
                    "{CLEAR}cargo learn watch: {verdict}. {}\n\n{details}\n{watching}\n",
                    last.unwrap_or("").trim()
                )
            }
            // It could not (the copy does not compile): below cargo's messages.
            Err(failure) => {
                write!(out, "\n{details}\nerror: {failure}\n\n{watching}\n")
            }
        };
        let _ = out.flush();
        done += 1;
        if rounds.is_some_and(|rounds| done >= rounds) {
            return Ok(());
        }
        while copy.fingerprint()? == seen {
            std::thread::sleep(POLL);
        }
    }
}
