//! Stop requests: Ctrl-C (SIGINT), SIGTERM and SIGHUP.
//!
//! Until [`watch`] is called a signal has its default effect, which ends the
//! process at once; that is right while nothing has been written yet (reading the
//! scene, even from a terminal or a pipe that never ends). From [`watch`] on, a
//! signal only sets a flag: the render stops at the next pixel, the encoding at its
//! next write, and the run abandons the temporary file, keeps the previous image
//! and exits with `128 + the signal's number`.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Set by any of the three signals once [`watch`] has been called.
pub static REQUESTED: AtomicBool = AtomicBool::new(false);

/// The number of the last signal that asked to stop, 0 if none.
static SIGNAL: AtomicUsize = AtomicUsize::new(0);

/// A signal that stops a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// SIGHUP (1): the terminal went away.
    HangUp,
    /// SIGINT (2): Ctrl-C.
    Interrupt,
    /// SIGTERM (15): asked to terminate.
    Terminate,
}

impl Signal {
    /// The signal's number on Linux and the BSDs.
    pub fn number(self) -> u8 {
        match self {
            Signal::HangUp => 1,
            Signal::Interrupt => 2,
            Signal::Terminate => 15,
        }
    }

    /// The exit code of a run it stopped: 128 + its number, as a shell reports it.
    pub fn exit_code(self) -> u8 {
        128 + self.number()
    }

    /// Its usual name.
    pub fn name(self) -> &'static str {
        match self {
            Signal::HangUp => "SIGHUP",
            Signal::Interrupt => "SIGINT",
            Signal::Terminate => "SIGTERM",
        }
    }

    fn from_number(number: usize) -> Option<Signal> {
        [Signal::HangUp, Signal::Interrupt, Signal::Terminate]
            .into_iter()
            .find(|signal| usize::from(signal.number()) == number)
    }
}

/// From now on, the three signals set [`REQUESTED`] instead of ending the process.
pub fn watch() -> std::io::Result<()> {
    static WATCHING: AtomicBool = AtomicBool::new(false);
    if WATCHING.swap(true, Ordering::SeqCst) {
        return Ok(()); // once is enough: each call would add one more action per signal
    }
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        for number in [SIGHUP, SIGINT, SIGTERM] {
            // The number first, then the flag: whoever sees the flag finds the
            // number set.
            signal_hook::flag::register_usize(number, &SIGNAL, number as usize)?;
            signal_hook::flag::register(number, &REQUESTED)?;
        }
    }
    Ok(())
}

/// The signal that asked to stop, if one did.
pub fn requested() -> Option<Signal> {
    if REQUESTED.load(Ordering::SeqCst) {
        Some(
            Signal::from_number(SIGNAL.load(Ordering::SeqCst))
                .unwrap_or(Signal::Interrupt),
        )
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes_are_128_plus_the_signal() {
        assert_eq!(Signal::HangUp.exit_code(), 129);
        assert_eq!(Signal::Interrupt.exit_code(), 130);
        assert_eq!(Signal::Terminate.exit_code(), 143);
        for signal in [Signal::HangUp, Signal::Interrupt, Signal::Terminate] {
            assert_eq!(
                Signal::from_number(usize::from(signal.number())),
                Some(signal)
            );
        }
        assert_eq!(Signal::from_number(9), None);
    }
}
