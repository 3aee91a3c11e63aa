//! Hints and solutions: one function of the reference at a time, from its source.

use std::path::PathBuf;

use crate::blank;
use crate::chapters::{Chapter, Function};
use crate::copy::LearnerCopy;
use crate::error::{self, Failure};
use crate::lookup::{place, unique_name};
use crate::repository::Repository;
use crate::source::{self, FoundFn};

/// The reference's source of a function: its file's text and where the function is in it.
fn reference(
    repository: &Repository,
    function: &Function,
) -> Result<(String, FoundFn), Failure> {
    let path = repository.path(function.file);
    let text = error::read(&path)?;
    let found = blank::locate(&text, &path, function)?;
    Ok((text, found))
}

/// What `learn hint` prints: where the book explains the function, its signature, and what
/// its doc comment says it must do.
pub fn hint(
    repository: &Repository,
    chapter: &Chapter,
    function: &Function,
) -> Result<String, Failure> {
    let (text, found) = reference(repository, function)?;
    let mut out = format!(
        "{}: the book's {} (book/src/{}), in {}\n\n    {}\n\n",
        function.name,
        place(chapter, function),
        chapter.page,
        function.file,
        found.signature(&text).replace('\n', "\n    ")
    );
    for line in &found.doc {
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&format!(
        "\nThe reference's version: cargo learn solution {}\n",
        unique_name(chapter, function)
    ));
    Ok(out)
}

/// What `learn solution` prints: the reference's function, doc comment and body.
pub fn solution(
    repository: &Repository,
    chapter: &Chapter,
    function: &Function,
) -> Result<String, Failure> {
    let (text, found) = reference(repository, function)?;
    let start = source::line_start(&text, found.item.start);
    let indent = source::indentation(&text, found.item.start);
    let mut out = format!(
        "// {}, the reference ({}):\n",
        function.file,
        place(chapter, function)
    );
    for line in text[start..found.item.end].lines() {
        out.push_str(line.strip_prefix(indent).unwrap_or(line));
        out.push('\n');
    }
    Ok(out)
}

/// What `solution --apply` did with the learner's body.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Applied {
    /// Theirs was the untouched `todo!()` body: nothing of theirs to keep.
    OverTodo,
    /// Theirs was already the reference's: nothing changed.
    AlreadyThere,
    /// Theirs was kept in this file before it was replaced.
    Kept(PathBuf),
}

/// Puts the reference's body of the function into the copy. A body of the learner's (any
/// but the untouched `todo!()` one, or the reference's itself) is first kept, whole
/// function, in `replaced/NAME.N.rs`, N the first number not used yet.
pub fn apply(
    repository: &Repository,
    copy: &LearnerCopy,
    chapter: &Chapter,
    function: &Function,
) -> Result<Applied, Failure> {
    if chapter.number > copy.record.chapter {
        return Err(Failure::usage(format!(
            "{} is in chapter {}, which your copy has not reached (it is at chapter {})",
            function.name, chapter.number, copy.record.chapter
        )));
    }
    let (reference_text, reference_found) = reference(repository, function)?;
    let body = &reference_text[reference_found.body];
    let path = copy.path(function.file);
    let text = error::read(&path)?;
    let found = blank::locate(&text, &path, function)?;
    if text[found.body.clone()] == *body {
        return Ok(Applied::AlreadyThere);
    }
    let applied = if blank::is_untouched(&text, &found, chapter, function) {
        Applied::OverTodo
    } else {
        Applied::Kept(keep(copy, chapter, function, &text[found.item.clone()])?)
    };
    error::write(&path, &blank::splice(&text, &found, body))?;
    Ok(applied)
}

/// Saves a function of the learner's under `replaced/`, in a file of its own that no
/// later save reuses, and returns its path.
pub fn keep(
    copy: &LearnerCopy,
    chapter: &Chapter,
    function: &Function,
    item: &str,
) -> Result<PathBuf, Failure> {
    let name = unique_name(chapter, function).replace("::", "__");
    let mut number = 1;
    let kept = loop {
        let kept = copy.path(&format!("replaced/{name}.{number}.rs"));
        if !kept.exists() {
            break kept;
        }
        number += 1;
    };
    error::write(&kept, &format!("{item}\n"))?;
    Ok(kept)
}
