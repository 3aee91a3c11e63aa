//! The book against the code: its figures exist and are the ones the code renders,
//! and its listings come from the code.

use std::path::{Path, PathBuf};

use figures::manifest::Manifest;
use figures::{FIGURES, cores, render};

fn book() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src")
}

/// Every chapter of the book, as (path, text).
fn chapters() -> Vec<(PathBuf, String)> {
    let mut chapters = Vec::new();
    for entry in std::fs::read_dir(book()).expect("book/src") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "md") {
            let text = std::fs::read_to_string(&path).expect("chapter");
            chapters.push((path, text));
        }
    }
    assert!(
        chapters.len() >= 10,
        "the book has {} chapters",
        chapters.len()
    );
    chapters
}

/// The targets of `](...)` and `src="..."` in a chapter that point into `figures/`.
fn figure_references(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    for pattern in ["](figures/", "src=\"figures/"] {
        for (start, _) in text.match_indices(pattern) {
            let rest = &text[start + pattern.len()..];
            let end = rest.find([')', '"']).unwrap_or(rest.len());
            found.push(rest[..end].to_string());
        }
    }
    found
}

fn manifest() -> Manifest {
    let text = std::fs::read_to_string(book().join("figures/manifest.json"))
        .expect("manifest.json");
    serde_json::from_str(&text).expect("manifest.json parses")
}

#[test]
fn every_figure_the_book_shows_exists() {
    for (chapter, text) in chapters() {
        for file in figure_references(&text) {
            assert!(
                book().join("figures").join(&file).is_file(),
                "{}: figures/{file} is missing",
                chapter.display()
            );
        }
    }
}

#[test]
fn every_figure_of_the_manifest_is_in_the_book() {
    let shown: Vec<String> = chapters()
        .iter()
        .flat_map(|(_, text)| figure_references(text))
        .collect();
    let manifest = manifest();
    assert_eq!(
        manifest.figures.len(),
        FIGURES.len(),
        "the manifest is out of date: cargo run --release -p figures -- --book"
    );
    for entry in &manifest.figures {
        assert!(
            shown.contains(&entry.file),
            "{} is in the manifest but no chapter shows it",
            entry.file
        );
    }
    assert!(
        shown.iter().any(|f| f == "convergence.svg"),
        "chapter 8 shows no convergence plot"
    );
}

#[test]
fn the_manifest_says_how_each_figure_is_made() {
    let manifest = manifest();
    for (figure, entry) in FIGURES.iter().zip(&manifest.figures) {
        assert_eq!(entry.file, figure.file);
        assert_eq!(entry.command, figure.command());
        assert_eq!((entry.width, entry.height), (512, 512), "{}", entry.file);
    }
}

#[test]
fn the_quick_figures_are_what_the_code_renders_now() {
    // A change to the code that alters a figure must come with the figure made
    // again.
    let manifest = manifest();
    for figure in FIGURES.iter().filter(|f| f.quick) {
        let entry = manifest
            .figures
            .iter()
            .find(|e| e.file == figure.file)
            .expect("in the manifest");
        let rendered = render(figure, cores()).expect("render");
        assert_eq!(
            rendered.hash, entry.pixels,
            "{} changed: run `cargo run --release -p figures -- --book` and commit the new figure",
            figure.file
        );
    }
}

#[test]
fn every_listing_comes_from_an_anchor_in_the_code() {
    let mut listings = 0;
    for (chapter, text) in chapters() {
        let folder = chapter.parent().expect("folder");
        for (start, _) in text.match_indices("{{#include ") {
            let rest = &text[start + "{{#include ".len()..];
            let target = &rest[..rest.find("}}").expect("closed include")];
            let Some((file, anchor)) = target.rsplit_once(':') else {
                // A whole file: only the tables the figures tool writes are
                // included so.
                assert!(
                    target.starts_with("figures/"),
                    "{}: {target} has no anchor",
                    chapter.display()
                );
                assert!(
                    folder.join(target).is_file(),
                    "{}: no file {target}",
                    chapter.display()
                );
                continue;
            };
            let source =
                std::fs::read_to_string(folder.join(file)).unwrap_or_else(|_| {
                    panic!("{}: no file {file}", chapter.display())
                });
            assert!(
                source.contains(&format!("ANCHOR: {anchor}\n")),
                "{file}: no ANCHOR: {anchor}"
            );
            assert!(
                source.contains(&format!("ANCHOR_END: {anchor}\n")),
                "{file}: no ANCHOR_END: {anchor}"
            );
            listings += 1;
        }
    }
    assert!(listings >= 20, "only {listings} listings in the book");
}

#[test]
fn the_example_snapshot_of_the_readme_and_the_book_is_the_real_one() {
    let snapshot = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("snapshots/figures__fig05_shadows.snap"),
    )
    .expect("snapshot");
    let body = snapshot.splitn(3, "---\n").nth(2).expect("insta header");
    let head: Vec<&str> = body.lines().take(6).collect();
    let example = head.join("\n");
    for file in ["../README.md", "../book/src/introduction.md"] {
        let text = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join(file),
        )
        .expect(file);
        assert!(
            text.contains(&example),
            "{file} shows another snapshot than tests/snapshots/figures__fig05_shadows.snap:\n{example}"
        );
    }
}

/// The text of an anchored region (`ANCHOR: name` to `ANCHOR_END: name`) of a file, without the
/// lines of other anchors, as mdBook's `{{#include file:name}}` takes it.
fn anchored(source: &str, anchor: &str) -> Option<String> {
    let start = format!("ANCHOR: {anchor}");
    let end = format!("ANCHOR_END: {anchor}");
    let mut inside = false;
    let mut lines = Vec::new();
    for line in source.lines() {
        if line.contains(&end) {
            return Some(lines.join("\n"));
        }
        if inside && !line.contains("ANCHOR") {
            lines.push(line);
        }
        inside |= line.trim_end().ends_with(&start);
    }
    None
}

/// Every listing a chapter includes from the code, dedented as the book shows it,
/// with the file and anchor it comes from.
fn listings(chapter: &Path, text: &str) -> Vec<(String, String)> {
    let folder = chapter.parent().expect("folder");
    let mut found = Vec::new();
    for (start, _) in text.match_indices("{{#include ") {
        let rest = &text[start + "{{#include ".len()..];
        let target = &rest[..rest.find("}}").expect("closed include")];
        let Some((file, anchor)) = target.rsplit_once(':') else {
            continue;
        };
        let source = std::fs::read_to_string(folder.join(file)).expect("source");
        let body = anchored(&source, anchor).unwrap_or_else(|| panic!("{target}"));
        let lines: Vec<String> = body.lines().map(|l| format!("{l}\n")).collect();
        let lines: Vec<&str> = lines.iter().map(String::as_str).collect();
        found.push((target.to_string(), figures::listings::dedent(&lines)));
    }
    found
}

/// Chapters 1 to 8, the report's part.
fn part_one() -> Vec<(PathBuf, String)> {
    let mut part: Vec<(PathBuf, String)> = chapters()
        .into_iter()
        .filter(|(path, _)| {
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            (1..=8).any(|n| name.starts_with(&format!("chapter{n}-")))
        })
        .collect();
    part.sort();
    assert_eq!(part.len(), 8, "chapters 1 to 8");
    part
}

#[test]
fn the_report_chapters_show_the_idea_not_the_speed_work() {
    let machinery = [
        "closest_of_four",
        "f64x4",
        "SIDE_BY_SIDE",
        "side_by_side",
        "any_between",
        "TABLE[",
        "rays::count",
        "count_many",
    ];
    for (chapter, text) in part_one() {
        for (target, listing) in listings(&chapter, &text) {
            for word in machinery {
                assert!(
                    !listing.contains(word),
                    "{}: the listing {target} shows {word}",
                    chapter.display()
                );
            }
        }
    }
}

#[test]
fn every_figure_has_the_command_that_makes_it_under_it() {
    let manifest = manifest();
    let mut checked = 0;
    for (chapter, text) in chapters() {
        for (start, _) in text.match_indices("<img src=\"figures/") {
            let rest = &text[start + "<img src=\"figures/".len()..];
            let file = &rest[..rest.find('"').expect("closed src")];
            let Some(entry) = manifest.figures.iter().find(|e| e.file == file)
            else {
                continue; // a diagram or a plot, which no command under it makes
            };
            let caption = &rest[..rest.find("</figcaption>").expect("a caption")];
            assert!(
                caption.contains(&format!("<code>{}</code>", entry.command)),
                "{}: {file} is not captioned with {}",
                chapter.display(),
                entry.command
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} figures");
}

#[test]
fn every_report_chapter_has_its_mistakes_a_summary_and_exercises_with_answers() {
    for (chapter, text) in part_one() {
        let shown = chapter.display();
        let section = |title: &str| {
            let start = text
                .find(&format!("\n## {title}\n"))
                .unwrap_or_else(|| panic!("{shown}: no section {title}"));
            let rest = &text[start + 4..];
            rest[..rest.find("\n## ").unwrap_or(rest.len())].to_string()
        };
        assert!(
            section("What goes wrong").contains("figures/mistakes/"),
            "{shown}: no picture of a mistake"
        );
        assert!(text.contains("figures/diagrams/"), "{shown}: no diagram");
        section("Summary");
        let exercises = section("Exercises");
        let answers = exercises
            .matches("<details><summary>Answer</summary>")
            .count();
        assert!(answers >= 2, "{shown}: {answers} exercises with answers");
        assert!(
            exercises.contains("```sh") || exercises.contains("`cargo "),
            "{shown}: no exercise checked by a command"
        );
    }
}

#[test]
fn every_listing_fits_the_page() {
    let mut wide = Vec::new();
    for (chapter, text) in chapters() {
        for (target, listing) in listings(&chapter, &text) {
            for line in listing.lines() {
                let columns = line.chars().count();
                if columns > figures::listings::MAX_COLUMNS {
                    wide.push(format!("{target} ({columns}): {line}"));
                }
            }
        }
    }
    assert!(
        wide.is_empty(),
        "{} listing lines wider than {} columns:\n{}",
        wide.len(),
        figures::listings::MAX_COLUMNS,
        wide.join("\n")
    );
}

/// Every chapter of the course's list of stages, its page and text.
fn every_chapter() -> Vec<(PathBuf, String)> {
    figures::stages::STAGES
        .iter()
        .map(|stage| {
            let path = book().join(stage.chapter.page);
            let text = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            (path, text)
        })
        .collect()
}

#[test]
fn every_chapter_has_a_diagram_its_mistakes_a_summary_and_exercises() {
    for (chapter, text) in every_chapter() {
        let shown = chapter.display();
        let section = |title: &str| {
            let start = text
                .find(&format!("\n## {title}\n"))
                .unwrap_or_else(|| panic!("{shown}: no section {title}"));
            let rest = &text[start + 4..];
            rest[..rest.find("\n## ").unwrap_or(rest.len())].to_string()
        };
        assert!(
            section("What goes wrong").contains("figures/mistakes/"),
            "{shown}: no picture of a mistake"
        );
        assert!(text.contains("figures/diagrams/"), "{shown}: no diagram");
        assert!(text.contains("<b>Listing "), "{shown}: no listing");
        section("Summary");
        let exercises = section("Exercises");
        let answers = exercises
            .matches("<details><summary>Answer</summary>")
            .count();
        assert!(answers >= 2, "{shown}: {answers} exercises with answers");
        assert!(
            exercises.contains("```sh"),
            "{shown}: no exercise checked by a command"
        );
    }
    let summary =
        std::fs::read_to_string(book().join("SUMMARY.md")).expect("SUMMARY.md");
    for (chapter, _) in every_chapter() {
        let name = chapter.file_name().and_then(|n| n.to_str()).expect("name");
        assert!(
            summary.contains(&format!("({name})")),
            "{name} is not in SUMMARY.md"
        );
    }
}

#[test]
fn the_chapters_listings_show_the_plain_code() {
    // Every chapter's listings are its own plain code: none of Appendix A's fast
    // machinery.
    for (chapter, text) in every_chapter() {
        for (target, listing) in listings(&chapter, &text) {
            for word in [
                "side_by_side",
                "SIDE_BY_SIDE",
                "any_between",
                "closest_of_four",
            ] {
                assert!(
                    !listing.contains(word),
                    "{}: {target} shows {word}",
                    chapter.display()
                );
            }
        }
    }
}

/// Whether `word` (between backticks) is a test's name: four or more words joined by
/// underscores, as the course names its tests.
fn is_test_name(word: &str) -> bool {
    word.split('_').count() >= 4
        && word
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

#[test]
fn every_chapter_ends_with_how_we_know_and_keeps_test_names_there() {
    let mut wrong = Vec::new();
    for (path, text) in chapters() {
        let name = path
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        if !name.starts_with("chapter") {
            continue;
        }
        let Some(box_start) = text.find("\n## How we know\n") else {
            wrong.push(format!("{name}: no section \"How we know\""));
            continue;
        };
        if text[box_start + 1..].contains("\n## ") {
            wrong.push(format!("{name}: \"How we know\" is not its last section"));
        }
        let inside = &text[box_start..];
        if !inside.contains("<div class=\"how-we-know\">")
            || !inside.contains("cargo test")
        {
            wrong.push(format!("{name}: \"How we know\" names no test to run"));
        }
        // Before the box, test names and `cargo test` belong only to the exercises,
        // which may ask the reader to run a test.
        let before = &text[..box_start];
        let exercises = before.find("\n## Exercises\n").unwrap_or(before.len());
        let prose = &before[..exercises];
        for (k, word) in prose.split('`').enumerate() {
            if k % 2 == 1 && (is_test_name(word) || word.starts_with("cargo test"))
            {
                wrong.push(format!("{name}: `{word}` in the running text"));
            }
        }
        for (k, word) in before[exercises..].split('`').enumerate() {
            if k % 2 == 1 && is_test_name(word) {
                wrong.push(format!("{name}: `{word}` in the exercises"));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Chapter 1 shows only what exists at chapter 1: its prose and its listings name no
/// type, field or method of a later chapter (the scene's filter, meshes and textures,
/// a hit's geometric normal and surface, a stage's features and preparation).
#[test]
fn chapter_1_names_nothing_of_a_later_chapter() {
    let path = book().join("chapter1-light.md");
    let text = std::fs::read_to_string(&path).expect("chapter 1");
    let mut shown = text.clone();
    for (_, listing) in listings(&path, &text) {
        shown.push('\n');
        shown.push_str(&listing);
    }
    let later = [
        "meshes",
        "textures",
        "Filter",
        "geometric_normal",
        "Surface",
        "Triangle",
        "prepare",
        "Feature",
        "aperture",
        "Texture",
        "Mesh",
        "Bvh",
        "lamp",
        "Model",
    ];
    let words: Vec<&str> = shown
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .collect();
    for name in later {
        assert!(
            !words.contains(&name),
            "chapter 1 names {name}, which a later chapter brings"
        );
    }
}
