//! The check of a figure, pixel by pixel.

use super::{Context, FIGURE_SIZE, Verdict, picture, yours, yours_linear};
use crate::compare::{self, ALLOWED, LEVELS};
use crate::diagnose::{self, Evidence, thousands};
use crate::error::Failure;
use crate::reference::{self, Linear};
use crate::shown::shown;
use crate::surfaces::Surfaces;
use common::SceneFile;

/// Checks a figure pixel by pixel, within the tolerance of `compare`.
pub(super) fn check(context: &Context, file: &str) -> Result<Verdict, Failure> {
    let figure = reference::figure(file)?;
    let size = context.size.unwrap_or(FIGURE_SIZE);
    let arguments = reference::arguments(figure.arguments, size);
    let stage = figures::stages::find(figure.stage)
        .map_err(|e| Failure::io(e.to_string()))?;
    let scene = stage.scene().map_err(|e| Failure::io(e.to_string()))?;
    pixel_by_pixel(context, figure.stage, &arguments, &scene, file, size)
}

/// Renders `stage` with `arguments` (which set the size, `size` x `size`) by the reference
/// and by the learner's binary, and compares the two pixel by pixel; `scene` is what the
/// arguments render, whose surfaces the report names. `file` names the learner's image and
/// the picture of the difference.
pub(super) fn pixel_by_pixel(
    context: &Context,
    stage: &str,
    arguments: &[String],
    scene: &SceneFile,
    file: &str,
    size: u32,
) -> Result<Verdict, Failure> {
    // Yours first: a copy that stops at a todo!() need not wait for the reference.
    let yours = match yours(context, file, arguments)? {
        Ok(rendered) => rendered,
        Err(stopped) => {
            return Ok(Verdict::stopped(context.chapter.stage, &stopped));
        }
    };
    let Linear {
        image: linear,
        gamma,
    } = reference::render(stage, arguments)?;
    let reference = picture::to_rgb8(&linear, gamma);
    if yours.dimensions() != reference.dimensions() {
        return Ok(Verdict::wrong_size(yours.dimensions(), size));
    }
    let comparison = compare::compare(&reference, &yours);
    let passed = comparison.passes();
    let yours_linear = if passed {
        None
    } else {
        yours_linear(context, file, arguments)?
            .filter(|l| (l.width(), l.height()) == yours.dimensions())
    };
    let surfaces = Surfaces::of(scene, size, size);
    let evidence = Evidence {
        reference: &reference,
        yours: &yours,
        reference_linear: &linear,
        yours_linear: yours_linear.as_ref(),
        gamma,
        surfaces: &surfaces,
        comparison: &comparison,
        chapter: context.chapter.number,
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
            lines.push(
                "likely cause: none recognised; the picture shows where"
                    .to_string(),
            );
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
