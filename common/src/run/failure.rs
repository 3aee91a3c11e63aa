//! Why a run failed, and the exit code that says so.
//!
//! - 2: the command or the scene is wrong (an option, a value, the scene's
//!   content, an output path that cannot name a new image file, a scene path that
//!   names no file); change them.
//! - 1: they are right, but the system could not do it: a file that cannot be
//!   read or written (permission, a read or write error, a full disk), not enough
//!   memory, no threads.
//! - 128 + the signal's number: stopped by SIGHUP (129), SIGINT (130) or SIGTERM
//!   (143); and 141 (as for SIGPIPE) when standard output was closed by its
//!   reader.

use super::stop::Signal;

/// A run that did not end well.
#[derive(Debug, PartialEq, Eq)]
pub enum Failure {
    /// The command or the scene is wrong: exit 2.
    Usage(String),
    /// The system could not do what was asked: exit 1.
    Environment(String),
    /// A signal asked to stop before the image was in place.
    Stopped(Signal),
    /// The reader of standard output went away: end quietly.
    StdoutClosed,
}

/// The exit code of a run whose standard output was closed, as if SIGPIPE had ended
/// it.
pub const STDOUT_CLOSED: u8 = 128 + 13;

impl Failure {
    /// The exit code.
    pub fn code(&self) -> u8 {
        match self {
            Failure::Usage(_) => 2,
            Failure::Environment(_) => 1,
            Failure::Stopped(signal) => signal.exit_code(),
            Failure::StdoutClosed => STDOUT_CLOSED,
        }
    }

    /// The one line to print on stderr, after "error: ", if any.
    pub fn message(&self) -> Option<String> {
        match self {
            Failure::Usage(why) | Failure::Environment(why) => Some(why.clone()),
            Failure::Stopped(signal) => {
                let what = match signal {
                    Signal::HangUp => "hung up",
                    Signal::Interrupt => "interrupted",
                    Signal::Terminate => "terminated",
                };
                Some(format!("{what} ({}); no image written", signal.name()))
            }
            Failure::StdoutClosed => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_of_failure_has_its_code() {
        assert_eq!(Failure::Usage("x".into()).code(), 2);
        assert_eq!(Failure::Environment("x".into()).code(), 1);
        assert_eq!(Failure::Stopped(Signal::Terminate).code(), 143);
        assert_eq!(Failure::StdoutClosed.code(), 141);
        assert_eq!(Failure::StdoutClosed.message(), None);
        assert_eq!(
            Failure::Stopped(Signal::Interrupt).message().as_deref(),
            Some("interrupted (SIGINT); no image written")
        );
    }
}
