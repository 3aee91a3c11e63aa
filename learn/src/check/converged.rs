//! The check of a Monte Carlo estimate.

use super::{
    CONVERGED_SAMPLES, Context, MONTE_CARLO_SIZE, SAMPLES, Verdict, picture,
    yours_path,
};
use crate::chapters::{Causes, Variant};
use crate::error::Failure;
use crate::learner;
use crate::montecarlo;
use crate::reference;
use crate::shown::shown;
use crate::variant;

/// Checks a Monte Carlo estimate against a converged reference (`montecarlo`): of the
/// stage's scene with `arguments`, or of that scene changed by `variant`, from a file.
pub(super) fn check(
    context: &Context,
    arguments: &str,
    variant: Option<&Variant>,
    causes: &Causes,
) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let size = context.size.unwrap_or(MONTE_CARLO_SIZE);
    let cache = reference::cache(&context.directories.target);
    let run_arguments = match variant {
        Some(variant) => {
            let path = variant::write(&cache, stage, arguments, variant)?;
            format!("--scene {}", path.display())
        }
        None => arguments.to_string(),
    };
    let with = |extra: &str| {
        reference::arguments(&format!("{run_arguments} {extra}"), size)
    };
    let converged = reference::converged(
        stage,
        &with(&format!("--samples {CONVERGED_SAMPLES} --seed 1")),
        &cache,
    )?;
    let same = reference::render(stage, &with(&format!("--samples {SAMPLES}")))?;
    let entry =
        figures::stages::find(stage).map_err(|e| Failure::io(e.to_string()))?;
    let plain = if entry.fast_engine { "--plain" } else { "" };
    let mut file = format!("{stage}{}", arguments.replace(' ', ""));
    if let Some(variant) = variant {
        file += &variant::suffix(variant);
    }
    file += ".exr";
    let exr = yours_path(context, &file, "exr")?;
    let your_arguments = with(&format!("--samples {SAMPLES} {plain}"));
    if let Err(stopped) = learner::run(context.copy, stage, &your_arguments, &exr)?
    {
        return Ok(Verdict::stopped(stage, &stopped));
    }
    let yours = reference::read_exr(&exr)?;
    let size_of = |image: &common::Image| (image.width(), image.height());
    if size_of(&yours) != size_of(&converged.image) {
        return Ok(Verdict::wrong_size(size_of(&yours), size));
    }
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
            "overall yours is {:.3}, {:.3}, {:.3} times the reference (red, green, blue; standard error {:.2} %, within {:.1} % may), and {:.2} times as noisy ({} may)",
            result.ratio[0],
            result.ratio[1],
            result.ratio[2],
            100.0 * result.error,
            100.0 * result.max_bias(),
            result.noise,
            montecarlo::MAX_NOISE
        ),
    ];
    let passed = result.passes();
    if !passed {
        for cause in crate::estimate::likely_causes(&result, causes) {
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
