//! The learner's copy: a workspace of its own with `common` and the stages up to the chapter
//! being written, that chapter's functions `todo!()`. `new` makes one from the reference;
//! `next` adds the next chapter to one, keeping the learner's answers.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::blank;
use crate::chapters::{CHAPTERS, Chapter, Function};
use crate::error::{self, Failure};
use crate::lookup;
use crate::manifest;
use crate::repository::Repository;
use crate::shown::shown;

/// The file at the root of a copy that makes it one.
pub const RECORD: &str = "learn.json";

/// Files of the repository's root that a copy has as they are, when they exist.
const ROOT_FILES: [&str; 5] = [
    "Cargo.lock",
    "clippy.toml",
    "rustfmt.toml",
    ".rustfmt.toml",
    "rust-toolchain.toml",
];

/// What `learn.json` says of a copy.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Record {
    /// The chapter being written.
    pub chapter: u32,
    /// The chapter the copy was made at: those before it are the reference's code.
    pub first: u32,
    /// The repository it was made from.
    pub repository: PathBuf,
    /// What tells its crates from the repository's and other copies' (a hash of the folder
    /// it was made in): see [`manifest::workspace`].
    pub id: String,
}

/// A learner's copy on disk.
#[derive(Clone, Debug)]
pub struct LearnerCopy {
    /// Its root folder.
    pub root: PathBuf,
    /// Its `learn.json`.
    pub record: Record,
}

impl LearnerCopy {
    /// The copy in `root`.
    pub fn open(root: &Path) -> Result<Self, Failure> {
        let path = root.join(RECORD);
        if !root.exists() {
            return Err(Failure::usage(format!(
                "there is no copy in {}: make one with `cargo learn new 1` (or another chapter)",
                shown(root)
            )));
        }
        if !path.is_file() {
            return Err(Failure::usage(format!(
                "{} is not a learner's copy (it has no {RECORD}); make one with `cargo learn new 1`",
                shown(root)
            )));
        }
        let text = error::read(&path)?;
        let record: Record = serde_json::from_str(&text)
            .map_err(|e| Failure::usage(format!("{}: {e}", path.display())))?;
        lookup::chapter(record.chapter)?;
        Ok(LearnerCopy {
            root: root.to_path_buf(),
            record,
        })
    }

    /// The copy named on the command line; without one, the copy the current folder is in,
    /// or else the repository's `learner/`.
    pub fn find(
        named: Option<&Path>,
        repository: &Repository,
    ) -> Result<Self, Failure> {
        if let Some(root) = named {
            return Self::open(root);
        }
        Self::open(&default_root(repository))
    }

    /// The chapter being written.
    pub fn chapter(&self) -> &'static Chapter {
        // `open` checked the number.
        lookup::chapter(self.record.chapter).unwrap_or(&CHAPTERS[0])
    }

    /// A file of the copy, from its root.
    pub fn path(&self, relative: &str) -> PathBuf {
        self.root.join(relative)
    }

    /// The functions of `chapter` whose bodies are still `todo!()` in the copy.
    pub fn unwritten(
        &self,
        chapter: &Chapter,
    ) -> Result<Vec<&'static Function>, Failure> {
        let mut todo = Vec::new();
        for function in chapter.functions {
            let path = self.path(function.file);
            let text = error::read(&path)?;
            let found = blank::locate(&text, &path, function)?;
            if blank::is_todo(&text[found.body]) {
                todo.push(function);
            }
        }
        Ok(todo)
    }
}

/// The copy used when none is named: the one the current folder is in, or `learner/`.
pub fn default_root(repository: &Repository) -> PathBuf {
    if let Ok(here) = std::env::current_dir() {
        for folder in here.ancestors() {
            if folder.join(RECORD).is_file() {
                return folder.to_path_buf();
            }
        }
    }
    repository.default_copy()
}

/// Makes a copy for `chapter` in `root`: the reference's code for the chapters before it, the
/// chapter's own functions `todo!()`.
pub fn create(
    repository: &Repository,
    root: &Path,
    chapter: &Chapter,
) -> Result<LearnerCopy, Failure> {
    if root.exists() && !is_empty_folder(root) {
        return Err(Failure::usage(format!(
            "{} already exists and is not empty: name another folder, or remove it",
            shown(root)
        )));
    }
    let stages = stages_up_to(chapter.number);
    copy_tree(&repository.path("common"), &root.join("common"))?;
    for stage in &stages {
        copy_stage(repository, root, stage, &members(&stages))?;
    }
    for function in chapter.functions {
        let path = root.join(function.file);
        let text = error::read(&path)?;
        error::write(&path, &blank::blank(&text, &path, chapter, function)?)?;
    }
    let record = Record {
        chapter: chapter.number,
        first: chapter.number,
        repository: repository.root.clone(),
        id: id_of(root),
    };
    finish(repository, root, record, &stages)
}

/// Adds the chapter after the copy's to it: its stage from the reference, its functions
/// `todo!()` (also those in files the learner already has), the learner's answers kept.
/// A function of the new chapter in a file the learner has, and that they edited (it is no
/// longer the reference's), is left as they wrote it: it is returned, to be told.
pub fn next(
    repository: &Repository,
    copy: &LearnerCopy,
) -> Result<(LearnerCopy, Vec<&'static Function>), Failure> {
    let current = copy.record.chapter;
    let chapter = lookup::next_chapter(current).ok_or_else(|| {
        Failure::usage(format!(
            "your copy is at chapter {current}, the last one there is to write"
        ))
    })?;
    let stage_folder = format!("stages/{}", chapter.stage);
    if copy.path(&stage_folder).exists() {
        return Err(Failure::usage(format!(
            "{} already has {stage_folder}; was it added by hand?",
            shown(&copy.root)
        )));
    }
    // Blank the learner's own files in memory first, so that nothing is written if one of
    // them lacks its function.
    let mut theirs: Vec<(PathBuf, String)> = Vec::new();
    let mut edited = Vec::new();
    for function in chapter.functions {
        if function.file.starts_with(&stage_folder) {
            continue;
        }
        let path = copy.path(function.file);
        let index = match theirs.iter().position(|(p, _)| *p == path) {
            Some(index) => index,
            None => {
                theirs.push((path.clone(), error::read(&path)?));
                theirs.len() - 1
            }
        };
        let text = &theirs[index].1;
        let found = blank::locate(text, &path, function)?;
        let reference_path = repository.path(function.file);
        let reference = error::read(&reference_path)?;
        let original = blank::locate(&reference, &reference_path, function)?;
        if text[found.body] != reference[original.body] {
            edited.push(function);
            continue;
        }
        let blanked = blank::blank(text, &path, chapter, function)?;
        theirs[index].1 = blanked;
    }
    let stages = stages_up_to(chapter.number);
    copy_stage(repository, &copy.root, chapter.stage, &members(&stages))?;
    for function in chapter.functions {
        if function.file.starts_with(&stage_folder) {
            let path = copy.path(function.file);
            let text = error::read(&path)?;
            error::write(&path, &blank::blank(&text, &path, chapter, function)?)?;
        }
    }
    for (path, text) in theirs {
        error::write(&path, &text)?;
    }
    let record = Record {
        chapter: chapter.number,
        ..copy.record.clone()
    };
    Ok((finish(repository, &copy.root, record, &stages)?, edited))
}

/// Where a check of chapter `number` that passed leaves its mark.
fn pass_mark(copy: &LearnerCopy, number: u32) -> PathBuf {
    copy.path(&format!("check/passed-{number}"))
}

/// Notes that chapter `number`'s check passed on the copy's sources as they are.
pub fn mark_passed(copy: &LearnerCopy, number: u32) -> Result<(), Failure> {
    error::write(&pass_mark(copy, number), &(copy.fingerprint()? + "\n"))
}

/// Whether chapter `number`'s check passed, and on the sources as they are now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Passed {
    /// It passed, and no source changed since.
    Yes,
    /// It passed, then a source changed.
    BeforeAChange,
    /// It never passed.
    Never,
}

impl LearnerCopy {
    /// Whether the check of `number` passed, on these sources.
    pub fn passed(&self, number: u32) -> Result<Passed, Failure> {
        let Ok(mark) = std::fs::read_to_string(pass_mark(self, number)) else {
            return Ok(Passed::Never);
        };
        Ok(match mark.trim() == self.fingerprint()? {
            true => Passed::Yes,
            false => Passed::BeforeAChange,
        })
    }

    /// A hash of every file of the copy's crates (`common/`, `stages/`), by path and
    /// contents, build outputs aside.
    pub fn fingerprint(&self) -> Result<String, Failure> {
        let mut files = Vec::new();
        for top in ["common", "stages"] {
            list_files(&self.path(top), &mut files)?;
        }
        files.sort();
        let mut hash = common::hash::Fnv1a64::new();
        for file in files {
            let bytes = std::fs::read(&file).map_err(|e| {
                Failure::io(format!("cannot read {}: {}", file.display(), e.kind()))
            })?;
            let relative = file.strip_prefix(&self.root).unwrap_or(&file);
            hash.write(relative.as_os_str().as_encoded_bytes());
            hash.write(&(bytes.len() as u64).to_le_bytes());
            hash.write(&bytes);
        }
        Ok(format!("{:016x}", hash.finish()))
    }
}

/// Every file under `folder` but build outputs, into `files`.
fn list_files(folder: &Path, files: &mut Vec<PathBuf>) -> Result<(), Failure> {
    let entries = std::fs::read_dir(folder).map_err(|e| {
        Failure::io(format!("cannot read {}: {}", folder.display(), e.kind()))
    })?;
    for entry in entries.filter_map(Result::ok) {
        let path = entry.path();
        if path.file_name().is_some_and(|name| name == "target") {
            continue;
        }
        if path.is_dir() {
            list_files(&path, files)?;
        } else {
            files.push(path);
        }
    }
    Ok(())
}

/// The stage crates of chapters 1 to `number`.
fn stages_up_to(number: u32) -> Vec<&'static str> {
    CHAPTERS
        .iter()
        .filter(|c| c.number <= number)
        .map(|c| c.stage)
        .collect()
}

/// The workspace members of a copy with these stages.
fn members(stages: &[&str]) -> Vec<String> {
    std::iter::once("common".to_string())
        .chain(stages.iter().map(|s| format!("stages/{s}")))
        .collect()
}

/// Copies a stage crate: its `Cargo.toml` (without what the copy lacks) and its sources. Its
/// tests and benchmarks use the repository's test harness, which the copy does not have.
fn copy_stage(
    repository: &Repository,
    root: &Path,
    stage: &str,
    members: &[String],
) -> Result<(), Failure> {
    let from = repository.path(&format!("stages/{stage}"));
    let to = root.join(format!("stages/{stage}"));
    copy_tree(&from.join("src"), &to.join("src"))?;
    let workspace = error::read(&repository.path("Cargo.toml"))?;
    let missing = manifest::missing_crates(&workspace, members)?;
    let text = error::read(&from.join("Cargo.toml"))?;
    error::write(&to.join("Cargo.toml"), &manifest::stage(&text, &missing)?)
}

/// Writes the files of the copy's root: `Cargo.toml`, `Cargo.lock`, `.cargo/config.toml`, the
/// record and the copy's README.
fn finish(
    repository: &Repository,
    root: &Path,
    record: Record,
    stages: &[&str],
) -> Result<LearnerCopy, Failure> {
    let members = members(stages);
    let workspace = error::read(&repository.path("Cargo.toml"))?;
    error::write(
        &root.join("Cargo.toml"),
        &manifest::workspace(&workspace, &members, &record.id)?,
    )?;
    for file in ROOT_FILES {
        let from = repository.path(file);
        if from.is_file() {
            error::write(&root.join(file), &error::read(&from)?)?;
        }
    }
    let config = error::read(&repository.path(".cargo/config.toml"))?;
    let learn = repository.path("learn/Cargo.toml");
    error::write(
        &root.join(".cargo/config.toml"),
        &manifest::config(
            &config,
            inside(root, &repository.root),
            &learn.display().to_string(),
        )?,
    )?;
    error::write(&root.join(".gitignore"), "/target\n/check\n")?;
    let json = serde_json::to_string_pretty(&record)
        .map_err(|e| Failure::io(format!("cannot write {RECORD}: {e}")))?;
    error::write(&root.join(RECORD), &(json + "\n"))?;
    let copy = LearnerCopy {
        root: root.to_path_buf(),
        record,
    };
    error::write(&root.join("README.md"), &readme(&copy))?;
    Ok(copy)
}

/// A copy's id: 8 hex digits of the hash of its folder's absolute path.
fn id_of(root: &Path) -> String {
    let absolute = std::path::absolute(root).unwrap_or_else(|_| root.to_path_buf());
    let mut hash = common::hash::Fnv1a64::new();
    hash.write(absolute.as_os_str().as_encoded_bytes());
    format!("{:08x}", hash.finish() as u32)
}

/// Whether `folder` is inside the repository, whose `.cargo/config.toml` cargo then reads too.
fn inside(folder: &Path, repository: &Path) -> bool {
    let canonical =
        |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    canonical(folder).starts_with(canonical(repository))
}

fn is_empty_folder(path: &Path) -> bool {
    std::fs::read_dir(path).is_ok_and(|mut entries| entries.next().is_none())
}

/// Copies a folder and everything in it, except build outputs.
fn copy_tree(from: &Path, to: &Path) -> Result<(), Failure> {
    let entries = std::fs::read_dir(from).map_err(|e| {
        Failure::io(format!("cannot read {}: {}", from.display(), e.kind()))
    })?;
    std::fs::create_dir_all(to).map_err(|e| {
        Failure::io(format!("cannot create {}: {}", to.display(), e.kind()))
    })?;
    let mut names: Vec<_> =
        entries.filter_map(Result::ok).map(|e| e.path()).collect();
    names.sort();
    for path in names {
        let Some(name) = path.file_name() else {
            continue;
        };
        if name == "target" {
            continue;
        }
        if path.is_dir() {
            copy_tree(&path, &to.join(name))?;
        } else {
            std::fs::copy(&path, to.join(name)).map_err(|e| {
                Failure::io(format!("cannot copy {}: {}", path.display(), e.kind()))
            })?;
        }
    }
    Ok(())
}

/// The copy's README: where it stands and what to type.
fn readme(copy: &LearnerCopy) -> String {
    let chapter = copy.chapter();
    let mut text = format!(
        "# Your copy of the course: chapter {} ({})\n\n\
         Write the bodies of these functions, each `todo!()` for now:\n\n",
        chapter.number, chapter.title
    );
    for function in chapter.functions {
        text.push_str(&format!(
            "- `{}` in `{}` (the book's {})\n",
            function.name,
            function.file,
            lookup::place(chapter, function)
        ));
    }
    text.push_str(
        "\nThen, from this folder:\n\n\
         ```sh\n\
         cargo learn check            # build your stage, render its figures, compare them\n\
         cargo learn hint NAME        # what a function must do, and where the book says it\n\
         cargo learn solution NAME    # the reference's version of it\n\
         cargo learn next             # add the next chapter, keeping your answers\n\
         ```\n\n\
         The book's page \"Learn by doing\" says more.\n",
    );
    text
}
