//! Ctrl-C ends `learn` at once, and every program it started with it.
//!
//! The learner's stage catches Ctrl-C to stop at its next pixel, which a pixel stuck in
//! an endless loop never reaches; so `learn` does not wait for it. Once [`watch`] has
//! been called, SIGINT, SIGTERM or SIGHUP make a watcher thread kill every child started
//! through [`spawn`] (cargo, the learner's stage) and end `learn` with 128 + the
//! signal's number, within a few hundredths of a second, whatever the main thread is
//! doing (waiting for a child, or rendering a reference).

use std::io;
use std::process::{Child, ChildStderr, Command, ExitStatus};
use std::sync::Mutex;
use std::time::Duration;

use common::run::stop;

/// The children running now, killed if a signal comes.
static CHILDREN: Mutex<Vec<Child>> = Mutex::new(Vec::new());

/// How often the watcher looks for a signal.
const POLL: Duration = Duration::from_millis(20);

/// From now on, a stop signal kills the children and ends the process. If the signals
/// cannot be caught, they keep their default effect (ending `learn` alone).
pub fn watch() {
    if stop::watch().is_err() {
        return;
    }
    std::thread::spawn(|| {
        loop {
            if let Some(signal) = stop::requested() {
                kill_all();
                eprintln!("learn: stopped by {} (your stage too)", signal.name());
                std::process::exit(i32::from(signal.exit_code()));
            }
            std::thread::sleep(POLL);
        }
    });
}

fn kill_all() {
    let mut children = CHILDREN.lock().unwrap_or_else(|e| e.into_inner());
    for child in children.iter_mut() {
        let _ = child.kill();
        let _ = child.wait();
    }
}

/// Once a stop is asked for, the watcher ends the process: a thread that waited for a
/// child waits for that instead of going on with what the killed child left.
fn stopping() {
    if stop::requested().is_some() {
        loop {
            std::thread::sleep(POLL);
        }
    }
}

/// A child started by [`spawn`]; dropped, it is killed if still running, and forgotten.
#[derive(Debug)]
pub struct Running {
    id: u32,
}

/// Starts `command` as a child that a stop signal kills; its standard error, if piped,
/// is returned to be read.
pub fn spawn(command: &mut Command) -> io::Result<(Running, Option<ChildStderr>)> {
    let mut children = CHILDREN.lock().unwrap_or_else(|e| e.into_inner());
    let mut child = command.spawn()?;
    let stderr = child.stderr.take();
    let id = child.id();
    children.push(child);
    Ok((Running { id }, stderr))
}

impl Running {
    fn with<T>(
        &self,
        act: impl FnOnce(&mut Child) -> io::Result<T>,
    ) -> io::Result<T> {
        let mut children = CHILDREN.lock().unwrap_or_else(|e| e.into_inner());
        match children.iter_mut().find(|child| child.id() == self.id) {
            Some(child) => act(child),
            None => Err(io::Error::other("the child was stopped")),
        }
    }

    /// Its standard output, if piped, to be read (once).
    pub fn take_stdout(&self) -> Option<std::process::ChildStdout> {
        self.with(|child| Ok(child.stdout.take())).ok().flatten()
    }

    /// Its exit status, if it has ended.
    pub fn try_wait(&self) -> io::Result<Option<ExitStatus>> {
        self.with(Child::try_wait)
    }

    /// Waits for it to end.
    pub fn wait(
        &self,
        time_limit: Option<Duration>,
    ) -> io::Result<Option<ExitStatus>> {
        let start = std::time::Instant::now();
        loop {
            if let Some(status) = self.try_wait()? {
                stopping();
                return Ok(Some(status));
            }
            if time_limit.is_some_and(|limit| start.elapsed() > limit) {
                self.kill();
                return Ok(None);
            }
            std::thread::sleep(POLL);
        }
    }

    /// Ends it now.
    pub fn kill(&self) {
        let _ = self.with(|child| {
            child.kill()?;
            child.wait()
        });
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.kill();
        let mut children = CHILDREN.lock().unwrap_or_else(|e| e.into_inner());
        children.retain(|child| child.id() != self.id);
    }
}
