//! The copy's Cargo files, made from the repository's: the same profiles, dependencies and
//! compiler flags (so cargo reuses the repository's compiled dependencies), fewer members.
//!
//! They are edited line by line, section by section, which keeps every comment and the order
//! of everything; `toml_edit` reads the repository's files and checks each file made.

use toml_edit::{Document, Item};

use crate::error::Failure;

/// What the copy's lints allow on top of the repository's: while a function is `todo!()`, the
/// imports and fields that only it uses would warn.
const ALLOWED: [&str; 2] = ["dead_code", "unused_imports"];

fn parse(text: &str, what: &str) -> Result<Document<String>, Failure> {
    Document::parse(text.to_string())
        .map_err(|e| Failure::io(format!("{what} is not valid TOML: {e}")))
}

/// A TOML file as lines, and its sections by header.
struct Lines(Vec<String>);

impl Lines {
    fn new(text: &str) -> Self {
        Lines(text.lines().map(str::to_string).collect())
    }

    fn is_header(line: &str) -> bool {
        line.trim_start().starts_with('[')
    }

    /// The lines of the section under `header` (after it, up to the next header).
    fn section(&self, header: &str) -> Option<std::ops::Range<usize>> {
        let start = self.0.iter().position(|l| l.trim() == header)? + 1;
        let end = (start..self.0.len())
            .find(|&i| Self::is_header(&self.0[i]))
            .unwrap_or(self.0.len());
        Some(start..end)
    }

    /// The name of the key a line sets (`course_tests` for `course_tests.workspace = true`).
    fn key(line: &str) -> Option<&str> {
        let (key, _) = line.split_once('=')?;
        let key = key.trim();
        (!key.starts_with('#')).then(|| key.split('.').next().unwrap_or(key).trim())
    }

    /// Removes the entries of a section whose key is one of `names`.
    fn remove_keys(&mut self, header: &str, names: &[String]) {
        let Some(range) = self.section(header) else {
            return;
        };
        let mut index = range.start;
        let mut end = range.end;
        while index < end {
            if Self::key(&self.0[index])
                .is_some_and(|k| names.iter().any(|n| n == k))
            {
                self.0.remove(index);
                end -= 1;
            } else {
                index += 1;
            }
        }
    }

    /// Sets `key` in a section to `value` (TOML text), replacing a value of one or more lines,
    /// or adding it at the end of the section, or the section at the end of the file.
    fn set(&mut self, header: &str, key: &str, value: &str) {
        let line = format!("{key} = {value}");
        let Some(range) = self.section(header) else {
            self.0.push(String::new());
            self.0.push(header.to_string());
            self.0.push(line);
            return;
        };
        if let Some(at) =
            range.clone().find(|&i| Self::key(&self.0[i]) == Some(key))
        {
            let mut last = at;
            let depth = |s: &str| {
                s.matches('[').count() as i64 - s.matches(']').count() as i64
            };
            let mut open = depth(&self.0[at]);
            while open > 0 && last + 1 < range.end {
                last += 1;
                open += depth(&self.0[last]);
            }
            self.0.splice(at..=last, [line]);
            return;
        }
        let mut end = range.end;
        while end > range.start && self.0[end - 1].trim().is_empty() {
            end -= 1;
        }
        self.0.insert(end, line);
    }

    /// Removes every `[[name]]` table.
    fn remove_array_tables(&mut self, name: &str) {
        let header = format!("[[{name}]]");
        while let Some(range) = self.section(&header) {
            let mut end = range.end;
            // Keep the blank line before the next header, drop the one before this header.
            let mut start = range.start - 1;
            if start > 0 && self.0[start - 1].trim().is_empty() {
                start -= 1;
            }
            if end == self.0.len() {
                while end > start && self.0[end - 1].trim().is_empty() {
                    end -= 1;
                }
            }
            self.0.drain(start..end);
        }
    }

    fn text(&self) -> String {
        let mut text = self.0.join("\n");
        text.push('\n');
        text
    }
}

fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

fn checked(text: String, what: &str) -> Result<String, Failure> {
    parse(&text, what)?;
    Ok(text)
}

/// The copy's `Cargo.toml`: the repository's, with `members`, nothing of the workspace's own
/// crates but those members, and the version of its crates marked with the copy's `id`.
///
/// Cargo names a crate's compiled files after its name, version and path from the workspace's
/// root, which are the same for `common` in the repository and in a copy. The copy shares the
/// repository's build directory, so without its own version the two would overwrite each
/// other's `common` at every switch, and rebuild it.
pub fn workspace(
    repository: &str,
    members: &[String],
    id: &str,
) -> Result<String, Failure> {
    let missing = missing_crates(repository, members)?;
    let doc = parse(repository, "Cargo.toml")?;
    let version = doc
        .get("workspace")
        .and_then(|w| w.get("package"))
        .and_then(|p| p.get("version"))
        .and_then(Item::as_str)
        .unwrap_or("0.1.0");
    let separator = if version.contains('-') { "." } else { "-" };
    let mut lines = Lines::new(repository);
    lines.set(
        "[workspace.package]",
        "version",
        &quoted(&format!("{version}{separator}learner-{id}")),
    );
    let list: Vec<String> = members.iter().map(|m| quoted(m)).collect();
    lines.set("[workspace]", "members", &format!("[{}]", list.join(", ")));
    lines.remove_keys("[workspace.dependencies]", &missing);
    for lint in ALLOWED {
        lines.set("[workspace.lints.rust]", lint, "\"allow\"");
    }
    let text = format!(
        "# Your copy of the course, made by `cargo learn`: the repository's workspace with the\n\
         # chapters you have reached. `cargo learn next` rewrites this file.\n{}",
        lines.text()
    );
    checked(text, "the copy's Cargo.toml")
}

/// A stage's `Cargo.toml` in the copy: without its benchmarks (not copied) and without the
/// development dependencies on the repository's crates that the copy does not have.
pub fn stage(text: &str, missing: &[String]) -> Result<String, Failure> {
    let mut lines = Lines::new(text);
    lines.remove_array_tables("bench");
    lines.remove_keys("[dev-dependencies]", missing);
    checked(lines.text(), "a stage's Cargo.toml")
}

/// The names of the repository's own crates (path dependencies of the workspace) that are not
/// among the copy's `members`.
pub fn missing_crates(
    repository: &str,
    members: &[String],
) -> Result<Vec<String>, Failure> {
    let doc = parse(repository, "Cargo.toml")?;
    let Some(dependencies) = doc
        .get("workspace")
        .and_then(|w| w.get("dependencies"))
        .and_then(Item::as_table_like)
    else {
        return Ok(Vec::new());
    };
    Ok(dependencies
        .iter()
        .filter_map(|(name, item)| {
            let path = item.as_table_like()?.get("path")?.as_str()?;
            (!members.iter().any(|m| m == path)).then(|| name.to_string())
        })
        .collect())
}

/// The copy's `.cargo/config.toml`: the repository's settings (unless the copy is inside the
/// repository, where cargo reads the repository's own as well, and the same flags given twice
/// would rebuild everything), and `cargo learn` run from the repository.
pub fn config(
    repository: &str,
    inside: bool,
    learn_manifest: &str,
) -> Result<String, Failure> {
    let mut lines = Lines::new(if inside { "" } else { repository });
    let alias = format!("run --manifest-path {learn_manifest} --");
    lines.set("[alias]", "learn", &quoted(&alias));
    let text = format!(
        "# Made by `cargo learn`: `cargo learn check` and the other commands work from here.\n{}",
        lines.text()
    );
    checked(text, "the copy's .cargo/config.toml")
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOT: &str = "[workspace]\nresolver = \"3\"\nmembers = [\"common\", \"stages/*\", \"tests\"]\n\n[workspace.package]\nversion = \"0.1.0\"\n\n[workspace.dependencies]\ncommon = { path = \"common\" }\nstage1_light = { path = \"stages/stage1_light\" }\nstage2_spheres = { path = \"stages/stage2_spheres\" }\ncourse_tests = { path = \"tests\" }\nglam = \"0.34\"\n\n[workspace.lints.rust]\n# A comment.\nmissing_docs = \"warn\"\n\n[profile.dev]\nopt-level = 1\n";

    #[test]
    fn the_workspace_keeps_its_profiles_and_loses_the_crates_it_lacks() {
        let members = vec!["common".to_string(), "stages/stage1_light".to_string()];
        let text = workspace(ROOT, &members, "00c0ffee").unwrap();
        assert!(text.contains(
            "[workspace.package]\nversion = \"0.1.0-learner-00c0ffee\"\n"
        ));
        assert!(
            text.contains("members = [\"common\", \"stages/stage1_light\"]\n"),
            "{text}"
        );
        assert!(text.contains("stage1_light = { path = \"stages/stage1_light\" }"));
        assert!(!text.contains("stage2_spheres"));
        assert!(!text.contains("course_tests"));
        assert!(text.contains("glam = \"0.34\""));
        assert!(text.contains(
            "# A comment.\nmissing_docs = \"warn\"\ndead_code = \"allow\"\nunused_imports = \"allow\"\n\n[profile.dev]\nopt-level = 1\n"
        ));
        assert_eq!(
            missing_crates(ROOT, &members).unwrap(),
            vec!["stage2_spheres", "course_tests"]
        );
    }

    #[test]
    fn a_list_of_members_on_several_lines_is_replaced_whole() {
        let root =
            "[workspace]\nmembers = [\n  \"a\",\n  \"b\",\n]\nresolver = \"3\"\n";
        let text = workspace(root, &["common".to_string()], "1").unwrap();
        assert!(text.ends_with("[workspace]\nmembers = [\"common\"]\nresolver = \"3\"\n\n[workspace.package]\nversion = \"0.1.0-learner-1\"\n\n[workspace.lints.rust]\ndead_code = \"allow\"\nunused_imports = \"allow\"\n"), "{text}");
    }

    #[test]
    fn a_stage_loses_its_benchmarks_and_missing_dev_dependencies() {
        let text = "[package]\nname = \"s\"\n\n[dev-dependencies]\nlibm.workspace = true\ncourse_tests.workspace = true\n\n[lints]\nworkspace = true\n\n[[bench]]\nname = \"b\"\nharness = false\n";
        let out = stage(text, &["course_tests".to_string()]).unwrap();
        assert_eq!(
            out,
            "[package]\nname = \"s\"\n\n[dev-dependencies]\nlibm.workspace = true\n\n[lints]\nworkspace = true\n"
        );
    }

    #[test]
    fn the_config_keeps_the_flags_outside_the_repository_only() {
        let repository = "[build]\nrustflags = [\"-C\", \"target-cpu=native\"]\n\n[alias]\n# The tool.\nlearn = \"run -p learn --\"\n";
        let outside = config(repository, false, "/r/learn/Cargo.toml").unwrap();
        assert!(outside.contains("rustflags = [\"-C\", \"target-cpu=native\"]"));
        assert!(outside.contains(
            "# The tool.\nlearn = \"run --manifest-path /r/learn/Cargo.toml --\"\n"
        ));
        assert!(!outside.contains("-p learn"));
        let inside = config(repository, true, "/r/learn/Cargo.toml").unwrap();
        assert!(!inside.contains("rustflags"));
        assert!(inside.contains(
            "[alias]\nlearn = \"run --manifest-path /r/learn/Cargo.toml --\"\n"
        ));
    }
}
