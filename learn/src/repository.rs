//! The course's repository, which holds the reference code, and where cargo builds it.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::Failure;

/// The repository this tool was built in.
#[derive(Clone, Debug)]
pub struct Repository {
    /// Its root folder, where `Cargo.toml` names the workspace.
    pub root: PathBuf,
}

impl Repository {
    /// The repository `learn` belongs to.
    pub fn here() -> Self {
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
        let root = manifest.parent().unwrap_or(manifest);
        Repository {
            root: root.to_path_buf(),
        }
    }

    /// A file of the repository, from its root.
    pub fn path(&self, relative: &str) -> PathBuf {
        self.root.join(relative)
    }

    /// Where the learner's copy goes when no folder is named: `learner/`, which git ignores.
    pub fn default_copy(&self) -> PathBuf {
        self.root.join("learner")
    }

    /// Where cargo keeps the repository's compiled dependencies (its build directory) and
    /// its outputs (its target directory), as `cargo metadata` says.
    pub fn directories(&self) -> Result<Directories, Failure> {
        let output = Command::new(cargo())
            .args([
                "metadata",
                "--no-deps",
                "--offline",
                "--format-version",
                "1",
            ])
            .current_dir(&self.root)
            .output()
            .map_err(|e| Failure::io(format!("cannot run cargo: {e}")))?;
        if !output.status.success() {
            let why = String::from_utf8_lossy(&output.stderr);
            let first = why.lines().next().unwrap_or("no message");
            return Err(Failure::io(format!("cargo metadata failed: {first}")));
        }
        let metadata: serde_json::Value = serde_json::from_slice(&output.stdout)
            .map_err(|e| {
                Failure::io(format!("cargo metadata printed no JSON: {e}"))
            })?;
        let folder = |key: &str| {
            metadata
                .get(key)
                .and_then(|v| v.as_str())
                .map(PathBuf::from)
        };
        let target = folder("target_directory").ok_or_else(|| {
            Failure::io("cargo metadata gave no target directory")
        })?;
        let build = folder("build_directory").unwrap_or_else(|| target.clone());
        Ok(Directories { build, target })
    }
}

/// Where cargo builds the repository.
#[derive(Clone, Debug)]
pub struct Directories {
    /// Intermediate artifacts: the compiled dependencies a copy shares.
    pub build: PathBuf,
    /// Final outputs; the tool keeps its cached references under `learn/` there.
    pub target: PathBuf,
}

/// The cargo to run: the one that runs this tool, if any.
pub fn cargo() -> PathBuf {
    std::env::var_os("CARGO").map_or_else(|| PathBuf::from("cargo"), PathBuf::from)
}
