//! The table of what a learner writes against the code and the book: every function is in
//! its file, every section is a heading of its chapter's page, every check names a figure of
//! the chapter's stage. A renamed function or section fails here, with the row to change.

use std::path::Path;

use figures::FIGURES;
use learn::chapters::{CHAPTERS, Check};
use learn::source;

fn repository(relative: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(relative);
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_function_of_the_table_is_in_its_file() {
    for chapter in CHAPTERS.iter() {
        for function in chapter.functions {
            let text = repository(function.file);
            let found = source::find(&text, function.name);
            assert!(
                found.is_ok(),
                "chapter {}: {} is not in {} ({found:?}): change its row in the stage's src/chapter.rs",
                chapter.number,
                function.name,
                function.file
            );
        }
    }
}

#[test]
fn every_section_of_the_table_is_a_heading_of_its_chapter() {
    for chapter in CHAPTERS.iter() {
        let page = repository(&format!("book/src/{}", chapter.page));
        let headings: Vec<&str> = page
            .lines()
            .filter(|l| l.starts_with('#'))
            .map(|l| l.trim_start_matches('#').trim())
            .collect();
        assert_eq!(
            headings.first().copied(),
            Some(format!("Chapter {}: {}", chapter.number, chapter.title).as_str()),
            "{}: the chapter's title",
            chapter.page
        );
        for function in chapter.functions {
            assert!(
                headings.contains(&function.section),
                "{}: no heading \"{}\" (for {}): change its row in the stage's src/chapter.rs",
                chapter.page,
                function.section,
                function.name
            );
        }
    }
}

#[test]
fn the_chapters_follow_the_stages_and_check_their_own_figures() {
    for (index, chapter) in CHAPTERS.iter().enumerate() {
        assert_eq!(
            chapter.number as usize,
            index + 1,
            "chapters are numbered in order"
        );
        assert!(
            figures::stages::find(chapter.stage).is_ok(),
            "{} is not in figures::stages::STAGES",
            chapter.stage
        );
        assert!(!chapter.functions.is_empty() && !chapter.checks.is_empty());
        for check in chapter.checks {
            let files = match *check {
                Check::Figure(file) => vec![file],
                Check::Speckle { noisy, clean } => vec![noisy, clean],
                Check::Exact { .. }
                | Check::Converged { .. }
                | Check::Tree { .. }
                | Check::Sampler(_)
                | Check::Functions(_) => vec![],
            };
            for file in files {
                let figure = FIGURES.iter().find(|f| f.file == file);
                assert_eq!(
                    figure.map(|f| f.stage),
                    Some(chapter.stage),
                    "chapter {}: {file} is not a figure of {}",
                    chapter.number,
                    chapter.stage
                );
            }
        }
    }
}

#[test]
fn every_figure_of_a_chapter_is_checked() {
    // A mistake's picture is drawn by the reference only (`--mistake`); every other figure of
    // a chapter must be checked.
    for figure in FIGURES.iter().filter(|f| !f.is_mistake()) {
        let chapter = CHAPTERS.iter().find(|c| c.stage == figure.stage);
        let Some(chapter) = chapter else {
            continue; // a stage no learner writes yet
        };
        let checked = chapter.checks.iter().any(|check| match *check {
            Check::Figure(file) => file == figure.file,
            Check::Speckle { noisy, .. } => noisy == figure.file,
            // They render the stage's own scenes (its figures' at a smaller size).
            Check::Exact { .. }
            | Check::Converged { .. }
            | Check::Tree { .. }
            | Check::Sampler(_)
            | Check::Functions(_) => true,
        });
        assert!(
            checked,
            "{} is not checked in chapter {}",
            figure.file, chapter.number
        );
    }
}

#[test]
fn an_exact_check_renders_a_scene_that_draws_no_random_number() {
    // A pinhole, a point light, every path through the pixel's centre and no bounce: the
    // reference and a right answer give the same pixels, whatever the order in which the
    // learner's code would draw random numbers.
    for chapter in CHAPTERS.iter() {
        for check in chapter.checks {
            let Check::Exact {
                name,
                arguments,
                ref variant,
            } = *check
            else {
                continue;
            };
            let scene = match variant {
                Some(variant) => {
                    learn::variant::scene(chapter.stage, arguments, variant)
                        .expect("the variant's scene")
                }
                None => {
                    let words: Vec<&str> = arguments.split_whitespace().collect();
                    figures::stages::find(chapter.stage)
                        .and_then(|s| s.scene_with(&words))
                        .expect("the stage's scene")
                }
            };
            let random = [
                (scene.camera.aperture_radius > 0.0, "a lens"),
                (scene.light.radius > 0.0, "a lamp"),
                (!scene.filter.is_centre(), "a pixel filter"),
                (scene.bounces > 0, "bounces"),
            ];
            for (draws, what) in random {
                assert!(
                    !draws,
                    "chapter {}, {name}: the scene has {what}, which draws random numbers",
                    chapter.number
                );
            }
        }
    }
}

#[test]
fn every_function_a_learner_writes_has_a_check_of_its_own() {
    let mut unchecked = Vec::new();
    for chapter in CHAPTERS.iter() {
        let cased: Vec<&str> = chapter
            .checks
            .iter()
            .flat_map(|check| match check {
                Check::Functions(called) => {
                    called.functions.iter().map(|f| f.0).collect()
                }
                Check::Sampler(sampled) => vec![sampled.function],
                _ => Vec::new(),
            })
            .collect();
        let by_images = chapter.checks.iter().any(|check| {
            matches!(
                check,
                Check::Converged { .. } | Check::Exact { .. } | Check::Tree { .. }
            )
        });
        for function in chapter.functions {
            let by_cases = cased.contains(&function.name);
            let by_what_it_does = chapter.by_what_they_do.contains(&function.name);
            if by_cases == by_what_it_does || (by_what_it_does && !by_images) {
                unchecked.push(format!(
                    "chapter {}: {} (cases: {by_cases}, by what it does: {by_what_it_does})",
                    chapter.number, function.name
                ));
            }
        }
        // Every function a check names is one the chapter has the learner write.
        for name in cased.iter().chain(chapter.by_what_they_do) {
            assert!(
                chapter.functions.iter().any(|f| f.name == *name),
                "chapter {}: {name} is checked but not in its list",
                chapter.number
            );
        }
    }
    assert!(unchecked.is_empty(), "{}", unchecked.join("\n"));
}

#[test]
fn the_books_cases_name_only_the_functions_their_check_lists() {
    // And each function a check lists has cases: the book's own code answers them,
    // and none of its answers is a panic.
    for chapter in CHAPTERS.iter() {
        for check in chapter.checks {
            let Check::Functions(called) = check else {
                continue;
            };
            let cases = (called.reference)(20);
            for case in &cases {
                assert!(
                    called.functions.iter().any(|f| f.0 == case.function),
                    "chapter {}: a case of {} is not in the check's list",
                    chapter.number,
                    case.function
                );
                // Numbers stand alone, so that each is compared within rounding.
                assert!(
                    !case.answer.contains(','),
                    "chapter {}: the answer of {} joins numbers with commas: {}",
                    chapter.number,
                    case.function,
                    case.answer
                );
                assert!(
                    !case.answer.starts_with("panicked"),
                    "chapter {}: the book's {} panicked for {}: {}",
                    chapter.number,
                    case.function,
                    case.inputs,
                    case.answer
                );
            }
            for (function, _) in called.functions {
                assert!(
                    cases.iter().any(|c| c.function == *function),
                    "chapter {}: no case of {function}",
                    chapter.number
                );
            }
        }
    }
}

#[test]
fn the_diff_of_each_chapter_is_its_step_without_the_engines() {
    let repository = learn::repository::Repository::here();
    for chapter in CHAPTERS.iter() {
        let diff = learn::diff::diff(&repository, chapter).expect("diff");
        for file in chapter.behind.iter().chain(&["chapter.rs"]) {
            let shown = format!("+++ stages/{}/src/{file}\n", chapter.stage);
            assert!(
                !diff.contains(&shown),
                "chapter {} shows {file}",
                chapter.number
            );
        }
        // Every file of an engine's folder runs behind the chapter.
        let engine = repository.path(&format!("stages/{}/src/fast", chapter.stage));
        if let Ok(files) = std::fs::read_dir(&engine) {
            for entry in files {
                let name = entry.expect("a file of fast/").file_name();
                let file = format!("fast/{}", name.to_string_lossy());
                assert!(
                    chapter.behind.contains(&file.as_str()),
                    "chapter {}: {file} is not listed as behind the chapter",
                    chapter.number
                );
            }
        }
        for file in chapter.behind {
            let path = format!("stages/{}/src/{file}", chapter.stage);
            assert!(repository.path(&path).is_file(), "{path} is not a file");
            assert!(
                diff.contains(file),
                "chapter {}: {file} is not named",
                chapter.number
            );
        }
    }
    let tree = CHAPTERS
        .iter()
        .find(|c| c.number == 14)
        .expect("chapter 14");
    let diff = learn::diff::diff(&repository, tree).expect("diff");
    for file in ["aabb.rs", "bvh.rs"] {
        let shown = format!("+++ stages/stage14_bvh/src/{file}\n");
        assert!(diff.contains(&shown), "chapter 14's diff lacks {file}");
    }
}
