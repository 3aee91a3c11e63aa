//! `learn check`: builds the learner's stage, renders each figure of the chapter with their
//! binary, compares it with the reference, and says how it differs.

mod converged;
mod exact;
mod figure;
mod functions;
mod sampled;
mod speckled;
mod tree;

use std::io::Write;
use std::path::{Path, PathBuf};

use image::RgbImage;

use crate::chapters::{Chapter, Check};
use crate::copy::LearnerCopy;
use crate::error::Failure;
use crate::learner::{self, Stopped};
use crate::lookup::{self, unique_name};
use crate::picture;
use crate::reference;
use crate::repository::{Directories, Repository};
use crate::shown::shown;

/// The size of the figures' check, in pixels: the book's.
pub const FIGURE_SIZE: u32 = 512;

/// The size of a check of an image that draws no random number (`Check::Exact`): chapter
/// 13's brute force renders it in a second or two.
pub const EXACT_SIZE: u32 = 128;

/// The size of a Monte Carlo check: small enough to take seconds.
pub const MONTE_CARLO_SIZE: u32 = 128;

/// Paths per pixel of the learner's Monte Carlo render.
pub const SAMPLES: u32 = 64;

/// Paths per pixel of the converged reference.
pub const CONVERGED_SAMPLES: u32 = 512;

/// What the check is asked to do.
#[derive(Clone, Copy, Debug, Default)]
pub struct Request {
    /// The chapter to check (default: the copy's).
    pub chapter: Option<u32>,
    /// The size of the renders, in pixels (default: [`FIGURE_SIZE`], and
    /// [`EXACT_SIZE`] for images that draw no random number, [`MONTE_CARLO_SIZE`] for Monte
    /// Carlo checks).
    pub size: Option<u32>,
}

/// One check's verdict, and the lines that explain it.
#[derive(Clone, Debug)]
pub(super) struct Verdict {
    pub(super) passed: bool,
    pub(super) lines: Vec<String>,
}

impl Verdict {
    pub(super) fn wrong_size((width, height): (u32, u32), size: u32) -> Self {
        Verdict {
            passed: false,
            lines: vec![format!(
                "your image is {width} x {height}, not {size} x {size}: does your binary keep --width and --height?"
            )],
        }
    }

    pub(super) fn stopped(stage: &str, why: &Stopped) -> Self {
        Verdict {
            passed: false,
            lines: vec![format!("your {stage} {}", why.0)],
        }
    }
}

/// Everything a check of one figure needs.
pub(super) struct Context<'a> {
    pub(super) copy: &'a LearnerCopy,
    pub(super) chapter: &'static Chapter,
    pub(super) directories: &'a Directories,
    pub(super) size: Option<u32>,
    pub(super) folder: PathBuf,
}

/// Checks a chapter of the copy; returns whether every figure agrees.
pub fn run(
    repository: &Repository,
    copy: &LearnerCopy,
    request: Request,
    out: &mut dyn Write,
) -> Result<bool, Failure> {
    let chapter = match request.chapter {
        Some(number) => lookup::chapter(number)?,
        None => copy.chapter(),
    };
    if chapter.number > copy.record.chapter {
        return Err(Failure::usage(format!(
            "your copy is at chapter {}: `cargo learn next` adds the next one",
            copy.record.chapter
        )));
    }
    if let Some(size) = request.size
        && !(8..=2048).contains(&size)
    {
        return Err(Failure::usage(format!(
            "--size {size}: must be between 8 and 2048 pixels"
        )));
    }
    let say = |out: &mut dyn Write, text: &str| {
        let _ = writeln!(out, "{text}");
        let _ = out.flush();
    };
    say(
        out,
        &format!(
            "Chapter {} ({}): checking {} in {}",
            chapter.number,
            chapter.title,
            chapter.stage,
            shown(&copy.root)
        ),
    );
    let todo = copy.unwritten(chapter)?;
    if !todo.is_empty() {
        let names: Vec<String> =
            todo.iter().map(|f| unique_name(chapter, f)).collect();
        say(out, &format!("still todo!(): {}", names.join(", ")));
    }
    let directories = repository.directories()?;
    say(out, &format!("building {} with cargo...", chapter.stage));
    learner::build(copy, chapter.stage, &directories)?;
    let context = Context {
        copy,
        chapter,
        directories: &directories,
        size: request.size,
        folder: copy.path("check"),
    };
    let mut failed = 0;
    for check in chapter.checks {
        let (title, verdict) = match *check {
            Check::Figure(file) => {
                (title_of(file)?, figure::check(&context, file)?)
            }
            Check::Speckle { noisy, clean } => {
                (title_of(noisy)?, speckled::check(&context, noisy, clean)?)
            }
            Check::Exact {
                name,
                arguments,
                ref variant,
            } => (
                name.to_string(),
                exact::check(&context, arguments, variant.as_ref())?,
            ),
            Check::Tree {
                name,
                arguments,
                rays,
            } => (name.to_string(), tree::check(&context, arguments, rays)?),
            Check::Functions(ref called) => {
                (called.name.to_string(), functions::check(&context, called)?)
            }
            Check::Sampler(ref sampled) => {
                (sampled.name.to_string(), sampled::check(&context, sampled)?)
            }
            Check::Converged {
                name,
                arguments,
                ref variant,
                causes,
            } => (
                name.to_string(),
                converged::check(&context, arguments, variant.as_ref(), causes)?,
            ),
        };
        let word = if verdict.passed { "agrees" } else { "DIFFERS" };
        say(out, &format!("\n{title}: {word}"));
        for line in &verdict.lines {
            say(out, &format!("  {line}"));
        }
        failed += usize::from(!verdict.passed);
    }
    let total = chapter.checks.len();
    if failed == 0 {
        crate::copy::mark_passed(copy, chapter.number)?;
    }
    let last = if failed == 0 {
        let next = match lookup::next_chapter(chapter.number) {
            Some(next) if copy.record.chapter == chapter.number => format!(
                " `cargo learn next` adds chapter {} ({}).",
                next.number, next.title
            ),
            _ => String::new(),
        };
        format!(
            "\nAll {total} checks of chapter {} agree.{next}",
            chapter.number
        )
    } else {
        format!(
            "\nNot yet: {failed} of {total} checks of chapter {} differ. `cargo learn hint NAME` tells what a function must do.",
            chapter.number
        )
    };
    say(out, &last);
    Ok(failed == 0)
}

fn title_of(file: &str) -> Result<String, Failure> {
    let figure = reference::figure(file)?;
    let options = if figure.arguments.is_empty() {
        String::new()
    } else {
        format!(", {}", figure.arguments)
    };
    Ok(format!("{} ({file}{options})", figure.label()))
}

/// The learner's renders of a figure go to `check/yours/<name>.png` (and `.exr`).
pub(super) fn yours_path(
    context: &Context,
    name: &str,
    extension: &str,
) -> Result<PathBuf, Failure> {
    let folder = context.folder.join("yours");
    std::fs::create_dir_all(&folder).map_err(|e| {
        Failure::io(format!("cannot create {}: {}", folder.display(), e.kind()))
    })?;
    Ok(folder.join(Path::new(name).with_extension(extension)))
}

/// Renders with the learner's binary, as 8-bit PNG.
pub(super) fn yours(
    context: &Context,
    name: &str,
    arguments: &[String],
) -> Result<Result<RgbImage, Stopped>, Failure> {
    let png = yours_path(context, name, "png")?;
    if let Err(stopped) =
        learner::run(context.copy, context.chapter.stage, arguments, &png)?
    {
        return Ok(Err(stopped));
    }
    let image = image::open(&png)
        .map_err(|e| Failure::io(format!("cannot read {}: {e}", png.display())))?
        .to_rgb8();
    Ok(Ok(image))
}

/// Renders with the learner's binary as linear EXR, for the diagnosis; `None` if it fails.
pub(super) fn yours_linear(
    context: &Context,
    name: &str,
    arguments: &[String],
) -> Result<Option<common::Image>, Failure> {
    let exr = yours_path(context, name, "exr")?;
    Ok(
        match learner::run(context.copy, context.chapter.stage, arguments, &exr)? {
            Ok(()) => reference::read_exr(&exr).ok(),
            Err(_) => None,
        },
    )
}

fn picture_path(context: &Context, file: &str) -> PathBuf {
    context.folder.join(file).with_extension("png")
}

/// Writes the picture of a check that failed; removes that of an earlier run when it passes.
pub(super) fn picture(
    context: &Context,
    file: &str,
    panels: Option<[(&str, &RgbImage); 3]>,
    scale: u32,
) -> Result<Option<PathBuf>, Failure> {
    let path = picture_path(context, file);
    match panels {
        Some(panels) => {
            picture::write(&path, &picture::side_by_side(&panels, scale))?;
            Ok(Some(path))
        }
        None => {
            let _ = std::fs::remove_file(&path);
            Ok(None)
        }
    }
}
