//! Standard output and standard error, written without ever panicking.
//!
//! `println!` panics when standard output cannot be written (a closed pipe, a full
//! device), and a release build aborts on a panic. Here a closed pipe becomes
//! [`Failure::StdoutClosed`] and any other error a message; an error line that
//! cannot be printed is dropped.

use std::io::{self, ErrorKind, Write};

use super::failure::Failure;

/// Prints `text` and a newline on standard output. `context` says, on failure, what
/// was being printed ("the scene", or that the image was written all the same).
pub fn print(text: &str, context: &str) -> Result<(), Failure> {
    let mut out = io::stdout().lock();
    match out
        .write_all(text.as_bytes())
        .and_then(|()| out.write_all(b"\n"))
        .and_then(|()| out.flush())
    {
        Ok(()) => Ok(()),
        Err(e) => Err(stdout_failure(&e, context)),
    }
}

/// What a failure to write standard output means for the run.
pub fn stdout_failure(error: &io::Error, context: &str) -> Failure {
    if error.kind() == ErrorKind::BrokenPipe {
        Failure::StdoutClosed
    } else {
        Failure::Environment(format!(
            "cannot write to standard output ({context}): {error}"
        ))
    }
}

/// Prints `error: <message>` on standard error, if it can be printed.
pub fn error_line(message: &str) {
    let mut err = io::stderr().lock();
    let _ = writeln!(err, "error: {message}").and_then(|()| err.flush());
}
