//! The check of Figure 4, made of rounding noise.

use image::RgbImage;

use super::{Context, FIGURE_SIZE, Verdict, picture, yours};
use crate::compare::ALLOWED;
use crate::diagnose::thousands;
use crate::error::Failure;
use crate::reference::{self, Linear};
use crate::shown::shown;
use crate::speckle;

/// Checks a figure of rounding noise against the clean one (`speckle`).
pub(super) fn check(
    context: &Context,
    noisy: &str,
    clean: &str,
) -> Result<Verdict, Failure> {
    let size = context.size.unwrap_or(FIGURE_SIZE);
    let noisy_figure = reference::figure(noisy)?;
    let clean_figure = reference::figure(clean)?;
    let noisy_arguments = reference::arguments(noisy_figure.arguments, size);
    let render = |arguments: &[String]| -> Result<RgbImage, Failure> {
        let Linear { image, gamma } =
            reference::render(noisy_figure.stage, arguments)?;
        Ok(picture::to_rgb8(&image, gamma))
    };
    let reference_noisy = render(&noisy_arguments)?;
    let reference_clean =
        render(&reference::arguments(clean_figure.arguments, size))?;
    let yours = match yours(context, noisy, &noisy_arguments)? {
        Ok(rendered) => rendered,
        Err(stopped) => {
            return Ok(Verdict::stopped(context.chapter.stage, &stopped));
        }
    };
    if yours.dimensions() != reference_clean.dimensions() {
        return Ok(Verdict::wrong_size(yours.dimensions(), size));
    }
    let check = speckle::check(&reference_clean, &reference_noisy, &yours);
    let (your_share, reference_share) = check.fractions();
    let mut lines = vec![format!(
        "speckle on {:.1} % of the lit pixels (the reference's: {:.1} %; from {:.0} to {:.0} %), {} pixels neither {}'s colour nor speckle ({:.1} % may)",
        100.0 * your_share,
        100.0 * reference_share,
        100.0 * speckle::MIN_SPECKLE,
        100.0 * speckle::MAX_SPECKLE,
        thousands(check.other),
        clean_figure.label(),
        100.0 * ALLOWED
    )];
    let passed = check.passes();
    if !passed && (check.speckled as f64) < speckle::MIN_SPECKLE * check.lit as f64
    {
        lines.push(format!(
            "likely cause: too little speckle: with {} the shadow ray must start at the hit point itself (P + epsilon N with epsilon 0), where rounding puts about half the points below their surface",
            noisy_figure.arguments
        ));
    }
    if !passed && (check.speckled as f64) > speckle::MAX_SPECKLE * check.lit as f64
    {
        lines.push(
            "likely cause: black nearly everywhere the figure is lit: no light reaches the surfaces (is every shadow ray blocked, or the light's contribution never added?); rounding puts only some points below their surface".to_string(),
        );
    }
    if !passed && check.other as f64 > ALLOWED * check.pixels as f64 {
        lines.push(format!(
            "likely cause: away from the speckle your image is not {}: check that figure first",
            clean_figure.label()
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
