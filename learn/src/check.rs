//! `learn check`: builds the learner's stage, renders each figure of the chapter with their
//! binary, compares it with the reference, and says how it differs.

use std::io::Write;
use std::path::{Path, PathBuf};

use image::RgbImage;

use crate::chapters::{Chapter, Check};
use crate::compare::{self, ALLOWED, LEVELS};
use crate::copy::LearnerCopy;
use crate::diagnose::{self, Evidence, thousands};
use crate::error::Failure;
use crate::learner::{self, Stopped};
use crate::lookup::{self, unique_name};
use crate::montecarlo;
use crate::picture;
use crate::reference::{self, Linear};
use crate::repository::{Directories, Repository};
use crate::shown::shown;
use crate::speckle;
use crate::surfaces::Surfaces;

/// The size of the figures' check, in pixels: the book's.
pub const FIGURE_SIZE: u32 = 512;

/// The size of a Monte Carlo check: small enough to take seconds.
pub const MONTE_CARLO_SIZE: u32 = 128;

/// Paths per pixel of the learner's Monte Carlo render.
pub const SAMPLES: u32 = 64;

/// Paths per pixel of the converged reference.
pub const CONVERGED_SAMPLES: u32 = 1024;

/// What the check is asked to do.
#[derive(Clone, Copy, Debug, Default)]
pub struct Request {
    /// The chapter to check (default: the copy's).
    pub chapter: Option<u32>,
    /// The size of the renders, in pixels (default: [`FIGURE_SIZE`], and
    /// [`MONTE_CARLO_SIZE`] for Monte Carlo checks).
    pub size: Option<u32>,
}

/// One check's verdict, and the lines that explain it.
#[derive(Clone, Debug)]
struct Verdict {
    passed: bool,
    lines: Vec<String>,
}

impl Verdict {
    fn stopped(stage: &str, why: &Stopped) -> Self {
        Verdict {
            passed: false,
            lines: vec![format!("your {stage} {}", why.0)],
        }
    }
}

/// Everything a check of one figure needs.
struct Context<'a> {
    copy: &'a LearnerCopy,
    chapter: &'static Chapter,
    directories: &'a Directories,
    size: Option<u32>,
    folder: PathBuf,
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
        let names: Vec<String> = todo.iter().map(|f| unique_name(chapter, f)).collect();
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
            Check::Figure(file) => (title_of(file)?, figure(&context, file)?),
            Check::Speckle { noisy, clean } => {
                (title_of(noisy)?, speckled(&context, noisy, clean)?)
            }
            Check::Converged { name, arguments } => {
                (name.to_string(), converged(&context, name, arguments)?)
            }
        };
        let word = if verdict.passed { "agrees" } else { "DIFFERS" };
        say(out, &format!("\n{title}: {word}"));
        for line in &verdict.lines {
            say(out, &format!("  {line}"));
        }
        failed += usize::from(!verdict.passed);
    }
    let total = chapter.checks.len();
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
    Ok(format!("Figure {} ({file}{options})", figure.number))
}

/// Renders with the learner's binary: the 8-bit image and, if it can, the linear one.
fn yours(
    context: &Context,
    name: &str,
    arguments: &[String],
) -> Result<Result<(RgbImage, Option<common::Image>), Stopped>, Failure> {
    let stem = Path::new(name).with_extension("");
    let base = context.folder.join("yours").join(stem);
    std::fs::create_dir_all(context.folder.join("yours")).map_err(|e| {
        Failure::io(format!(
            "cannot create {}: {}",
            context.folder.display(),
            e.kind()
        ))
    })?;
    let png = base.with_extension("png");
    if let Err(stopped) = learner::run(context.copy, context.chapter.stage, arguments, &png)? {
        return Ok(Err(stopped));
    }
    let image = image::open(&png)
        .map_err(|e| Failure::io(format!("cannot read {}: {e}", png.display())))?
        .to_rgb8();
    let exr = base.with_extension("exr");
    let linear = match learner::run(context.copy, context.chapter.stage, arguments, &exr)? {
        Ok(()) => reference::read_exr(&exr).ok(),
        Err(_) => None,
    };
    Ok(Ok((image, linear)))
}

fn picture_path(context: &Context, file: &str) -> PathBuf {
    context.folder.join(file).with_extension("png")
}

/// Writes the picture of a check that failed; removes that of an earlier run when it passes.
fn picture(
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

fn figure(context: &Context, file: &str) -> Result<Verdict, Failure> {
    let figure = reference::figure(file)?;
    let size = context.size.unwrap_or(FIGURE_SIZE);
    let arguments = reference::arguments(figure.arguments, size);
    let Linear {
        image: linear,
        gamma,
    } = reference::render(figure.stage, &arguments)?;
    let reference = picture::to_rgb8(&linear, gamma);
    let (yours, yours_linear) = match yours(context, file, &arguments)? {
        Ok(rendered) => rendered,
        Err(stopped) => return Ok(Verdict::stopped(context.chapter.stage, &stopped)),
    };
    if yours.dimensions() != reference.dimensions() {
        return Ok(Verdict {
            passed: false,
            lines: vec![format!(
                "your image is {} x {}, not {size} x {size}",
                yours.width(),
                yours.height()
            )],
        });
    }
    let comparison = compare::compare(&reference, &yours);
    let stage = figures::stages::find(figure.stage).map_err(|e| Failure::io(e.to_string()))?;
    let scene = stage.scene().map_err(|e| Failure::io(e.to_string()))?;
    let surfaces = Surfaces::of(&scene, size, size);
    let evidence = Evidence {
        reference: &reference,
        yours: &yours,
        reference_linear: &linear,
        yours_linear: yours_linear.as_ref(),
        gamma,
        surfaces: &surfaces,
        comparison: &comparison,
    };
    let (largest, x, y) = comparison.largest;
    let at = if largest > LEVELS {
        format!(", at column {x}, row {y}")
    } else {
        String::new()
    };
    let mut lines = vec![format!(
        "{} of {} pixels ({:.2} %) differ by more than {LEVELS}/255 ({:.1} % may); the largest difference is {largest}/255{at}",
        thousands(comparison.differing),
        thousands(comparison.pixels),
        100.0 * comparison.fraction(),
        100.0 * ALLOWED,
    )];
    let passed = comparison.passes();
    if comparison.fraction() <= ALLOWED && !passed {
        lines.push(format!(
            "but the agreeing pixels are off on average by {:+.2}, {:+.2}, {:+.2} levels (red, green, blue; {} may): a small shift everywhere",
            comparison.shift[0],
            comparison.shift[1],
            comparison.shift[2],
            compare::MAX_SHIFT
        ));
    }
    if !passed {
        let places = diagnose::places(&evidence);
        if !places.is_empty() {
            lines.push(format!("where: {}", places.join("; ")));
        }
        let causes = diagnose::likely_causes(&evidence);
        if causes.is_empty() {
            lines.push("likely cause: none recognised; the picture shows where".to_string());
        }
        for cause in causes {
            lines.push(format!("likely cause: {cause}"));
        }
    }
    let map = picture::difference_map(&reference, &yours, yours_linear.as_ref());
    let panels = (!passed).then_some([
        ("REFERENCE", &reference),
        ("YOURS", &yours),
        ("DIFFERENCE", &map),
    ]);
    if let Some(path) = picture(context, file, panels, 1)? {
        lines.push(format!("picture: {} ({})", shown(&path), picture::LEGEND));
    }
    Ok(Verdict { passed, lines })
}

fn speckled(context: &Context, noisy: &str, clean: &str) -> Result<Verdict, Failure> {
    let size = context.size.unwrap_or(FIGURE_SIZE);
    let noisy_figure = reference::figure(noisy)?;
    let clean_figure = reference::figure(clean)?;
    let noisy_arguments = reference::arguments(noisy_figure.arguments, size);
    let render = |arguments: &[String]| -> Result<RgbImage, Failure> {
        let Linear { image, gamma } = reference::render(noisy_figure.stage, arguments)?;
        Ok(picture::to_rgb8(&image, gamma))
    };
    let reference_noisy = render(&noisy_arguments)?;
    let reference_clean = render(&reference::arguments(clean_figure.arguments, size))?;
    let (yours, _) = match yours(context, noisy, &noisy_arguments)? {
        Ok(rendered) => rendered,
        Err(stopped) => return Ok(Verdict::stopped(context.chapter.stage, &stopped)),
    };
    let check = speckle::check(&reference_clean, &reference_noisy, &yours);
    let (your_share, reference_share) = check.fractions();
    let mut lines = vec![format!(
        "speckle on {:.1} % of the lit pixels (the reference's: {:.1} %; at least {:.0} %), {} pixels neither Figure {}'s colour nor speckle ({:.1} % may)",
        100.0 * your_share,
        100.0 * reference_share,
        100.0 * speckle::MIN_SPECKLE,
        thousands(check.other),
        clean_figure.number,
        100.0 * ALLOWED
    )];
    let passed = check.passes();
    if !passed && (check.speckled as f64) < speckle::MIN_SPECKLE * check.lit as f64 {
        lines.push(format!(
            "likely cause: too little speckle: with {} the shadow ray must start at the hit point itself (P + epsilon N with epsilon 0), where rounding puts about half the points below their surface",
            noisy_figure.arguments
        ));
    }
    if !passed && check.other as f64 > ALLOWED * check.pixels as f64 {
        lines.push(format!(
            "likely cause: away from the speckle your image is not Figure {}: check that figure first",
            clean_figure.number
        ));
    }
    let map = speckle::map(&reference_clean, &yours);
    let panels = (!passed).then_some([
        ("REFERENCE", &reference_noisy),
        ("YOURS", &yours),
        ("SPECKLE", &map),
    ]);
    if let Some(path) = picture(context, noisy, panels, 1)? {
        lines.push(format!("picture: {} ({})", shown(&path), speckle::LEGEND));
    }
    Ok(Verdict { passed, lines })
}

fn converged(context: &Context, name: &str, arguments: &str) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let size = context.size.unwrap_or(MONTE_CARLO_SIZE);
    let with = |extra: &str| reference::arguments(&format!("{arguments} {extra}"), size);
    let cache = reference::cache(&context.directories.target);
    let converged = reference::converged(
        stage,
        &with(&format!("--samples {CONVERGED_SAMPLES} --seed 1")),
        &cache,
    )?;
    let same = reference::render(stage, &with(&format!("--samples {SAMPLES}")))?;
    let entry = figures::stages::find(stage).map_err(|e| Failure::io(e.to_string()))?;
    let plain = if entry.fast_engine { "--plain" } else { "" };
    let file = format!("{stage}{}.exr", arguments.replace(' ', ""));
    let folder = context.folder.join("yours");
    std::fs::create_dir_all(&folder)
        .map_err(|e| Failure::io(format!("cannot create {}: {}", folder.display(), e.kind())))?;
    let exr = folder.join(&file);
    let your_arguments = with(&format!("--samples {SAMPLES} {plain}"));
    if let Err(stopped) = learner::run(context.copy, stage, &your_arguments, &exr)? {
        return Ok(Verdict::stopped(stage, &stopped));
    }
    let yours = reference::read_exr(&exr)?;
    let result = montecarlo::compare(&converged.image, &yours, &same.image);
    let mut lines = vec![
        format!(
            "{size} x {size} pixels, {SAMPLES} paths per pixel{}, against {CONVERGED_SAMPLES} paths per pixel of the reference",
            if plain.is_empty() {
                String::new()
            } else {
                format!(" ({plain}: your chapter's code)")
            }
        ),
        format!(
            "{} of {} blocks of {b} x {b} pixels are off by more than {} standard errors ({:.0} % may)",
            result.outlying,
            result.blocks.len(),
            montecarlo::Z,
            100.0 * montecarlo::MAX_OUTLYING,
            b = montecarlo::BLOCK
        ),
        format!(
            "overall yours is {:.3}, {:.3}, {:.3} times the reference (red, green, blue; within {:.0} % may), and {:.2} times as noisy ({} may)",
            result.ratio[0],
            result.ratio[1],
            result.ratio[2],
            100.0 * montecarlo::MAX_BIAS,
            result.noise,
            montecarlo::MAX_NOISE
        ),
    ];
    let passed = result.passes();
    if !passed {
        let _ = name;
        for cause in crate::estimate::likely_causes(&result) {
            lines.push(format!("likely cause: {cause}"));
        }
    }
    let reference8 = picture::to_rgb8(&converged.image, converged.gamma);
    let yours8 = picture::to_rgb8(&yours, converged.gamma);
    let map = montecarlo::map(&reference8, &result);
    let panels = (!passed).then_some([
        ("CONVERGED", &reference8),
        ("YOURS", &yours8),
        ("BLOCKS", &map),
    ]);
    let scale = (512 / size).max(1);
    let stem = file.trim_end_matches(".exr");
    if let Some(path) = picture(context, stem, panels, scale)? {
        lines.push(format!(
            "picture: {} ({})",
            shown(&path),
            montecarlo::LEGEND
        ));
    }
    Ok(Verdict { passed, lines })
}
