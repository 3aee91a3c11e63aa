//! The book against the code: its figures exist and are the ones the code renders, and its
//! listings come from the code.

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
    let text =
        std::fs::read_to_string(book().join("figures/manifest.json")).expect("manifest.json");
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
        "the manifest is out of date: cargo run --release -p figures"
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
    // A change to the code that alters a figure must come with the figure made again.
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
            "{} changed: run `cargo run --release -p figures` and commit the new figure",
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
                // A whole file: only the tables the figures tool writes are included so.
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
            let source = std::fs::read_to_string(folder.join(file))
                .unwrap_or_else(|_| panic!("{}: no file {file}", chapter.display()));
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
        Path::new(env!("CARGO_MANIFEST_DIR")).join("snapshots/figures__fig05_shadows.snap"),
    )
    .expect("snapshot");
    let body = snapshot.splitn(3, "---\n").nth(2).expect("insta header");
    let head: Vec<&str> = body.lines().take(6).collect();
    let example = head.join("\n");
    for file in ["../README.md", "../book/src/introduction.md"] {
        let text =
            std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(file)).expect(file);
        assert!(
            text.contains(&example),
            "{file} shows another snapshot than tests/snapshots/figures__fig05_shadows.snap:\n{example}"
        );
    }
}
