//! `learn diff N`: chapter N's step, as the difference between its stage's sources and
//! those of the stages before it. Each file of stage N's `src/` is compared with the same
//! file of the nearest earlier stage that has one (chapter 14's `lib.rs` with chapter 13's,
//! its `bvh.rs` with nothing: all of it is new), as a unified diff. The crate's
//! `chapter.rs` (the course's row for the chapter) and the files that run behind the
//! chapter (Appendix A's engines, [`Chapter::behind`]) are named at the end, not shown.

use std::path::Path;

use similar::TextDiff;

use crate::chapters::{CHAPTERS, Chapter};
use crate::error::{self, Failure};
use crate::repository::Repository;

/// Lines of unchanged context around each change.
const CONTEXT: usize = 3;

/// The diff of `chapter`'s stage against the stages before it, and a line of counts at
/// the end.
pub fn diff(repository: &Repository, chapter: &Chapter) -> Result<String, Failure> {
    let folder = format!("stages/{}/src", chapter.stage);
    let mut files = Vec::new();
    list(&repository.path(&folder), Path::new(""), &mut files)?;
    files.sort();
    let has_row = files.iter().any(|file| file == "chapter.rs");
    let engine = files
        .iter()
        .map(String::as_str)
        .filter(|file| chapter.behind.contains(file))
        .collect::<Vec<_>>()
        .join(", ");
    files.retain(|file| {
        file != "chapter.rs" && !chapter.behind.contains(&file.as_str())
    });
    let earlier: Vec<&Chapter> = CHAPTERS
        .iter()
        .filter(|c| c.number < chapter.number)
        .rev()
        .collect();
    let mut out = String::new();
    let (mut added, mut removed, mut changed) = (0, 0, 0);
    for file in &files {
        let new_name = format!("{folder}/{file}");
        let new_text = error::read(&repository.path(&new_name))?;
        let before = earlier.iter().find_map(|c| {
            let name = format!("stages/{}/src/{file}", c.stage);
            let path = repository.path(&name);
            path.is_file().then_some((name, path))
        });
        let (old_name, old_text) = match before {
            Some((name, path)) => (name, error::read(&path)?),
            None => ("/dev/null".to_string(), String::new()),
        };
        let lines = TextDiff::from_lines(&old_text, &new_text);
        let unified = lines
            .unified_diff()
            .context_radius(CONTEXT)
            .header(&old_name, &new_name)
            .to_string();
        if unified.is_empty() {
            continue;
        }
        changed += 1;
        for change in lines.iter_all_changes() {
            match change.tag() {
                similar::ChangeTag::Insert => added += 1,
                similar::ChangeTag::Delete => removed += 1,
                similar::ChangeTag::Equal => {}
            }
        }
        out.push_str(&unified);
        if !unified.ends_with('\n') {
            out.push('\n');
        }
    }
    out.push_str(&format!(
        "# chapter {} ({}): {changed} of the {} files of {folder} differ from the stages before it; {added} lines added, {removed} removed\n",
        chapter.number,
        chapter.title,
        files.len()
    ));
    let mut not_shown = Vec::new();
    if has_row {
        not_shown.push("chapter.rs (the course's row for the chapter)".to_string());
    }
    if !engine.is_empty() {
        not_shown.push(format!(
            "{engine} (Appendix A's engine, which runs behind the chapter)"
        ));
    }
    if !not_shown.is_empty() {
        out.push_str(&format!("# not shown: {}\n", not_shown.join("; ")));
    }
    Ok(out)
}

/// The files under `folder`, as paths relative to it with `/` between folders.
fn list(
    folder: &Path,
    prefix: &Path,
    files: &mut Vec<String>,
) -> Result<(), Failure> {
    let here = folder.join(prefix);
    let entries = std::fs::read_dir(&here).map_err(|e| {
        Failure::io(format!("cannot read {}: {}", here.display(), e.kind()))
    })?;
    for entry in entries.filter_map(Result::ok) {
        let relative = prefix.join(entry.file_name());
        if entry.path().is_dir() {
            list(folder, &relative, files)?;
        } else {
            let parts: Vec<String> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            files.push(parts.join("/"));
        }
    }
    Ok(())
}
