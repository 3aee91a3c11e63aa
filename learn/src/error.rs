//! Why a command failed, and the exit code that says so.

use std::fmt;

/// The exit codes of `learn`, as `--help` lists them.
pub mod code {
    /// The command did what was asked; for `check`, every figure agrees.
    pub const OK: u8 = 0;
    /// `check`: a figure differs from the reference, or the stage stopped (a `todo!()`, a
    /// panic, a crash, too long a run).
    pub const DIFFERS: u8 = 1;
    /// A bad command line or input: no such chapter or function, not a copy, a folder in use.
    pub const USAGE: u8 = 2;
    /// `check`: the copy does not compile (cargo's messages are above).
    pub const BUILD: u8 = 3;
    /// A file could not be read or written, or cargo could not be run.
    pub const IO: u8 = 4;
}

/// A failed command: its message (one line) and exit code.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The exit code, one of [`code`].
    pub code: u8,
    /// What went wrong, in one line.
    pub message: String,
}

impl Failure {
    /// A bad command line or input.
    pub fn usage(message: impl Into<String>) -> Self {
        Failure {
            code: code::USAGE,
            message: message.into(),
        }
    }

    /// A file or a program that failed.
    pub fn io(message: impl Into<String>) -> Self {
        Failure {
            code: code::IO,
            message: message.into(),
        }
    }

    /// The copy does not compile.
    pub fn build(message: impl Into<String>) -> Self {
        Failure {
            code: code::BUILD,
            message: message.into(),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Failure {}

/// Reads a file, or says which could not be read.
pub fn read(path: &std::path::Path) -> Result<String, Failure> {
    std::fs::read_to_string(path).map_err(|e| {
        Failure::io(format!("cannot read {}: {}", path.display(), e.kind()))
    })
}

/// Writes a file, or says which could not be written.
pub fn write(path: &std::path::Path, text: &str) -> Result<(), Failure> {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| {
            Failure::io(format!("cannot create {}: {}", parent.display(), e.kind()))
        })?;
    }
    std::fs::write(path, text).map_err(|e| {
        Failure::io(format!("cannot write {}: {}", path.display(), e.kind()))
    })
}
