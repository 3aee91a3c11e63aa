//! The check of an image that draws no random number (`Check::Exact`): the stage's scene,
//! or a variant of it, at one path per pixel, pixel by pixel like a figure.

use super::{Context, EXACT_SIZE, Verdict, figure};
use crate::chapters::Variant;
use crate::error::Failure;
use crate::reference;
use crate::variant;

/// Checks the stage with `arguments`, or its scene changed by `variant` (from a file), at
/// one path per pixel, pixel by pixel.
pub(super) fn check(
    context: &Context,
    arguments: &str,
    variant: Option<&Variant>,
) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let size = context.size.unwrap_or(EXACT_SIZE);
    let entry =
        figures::stages::find(stage).map_err(|e| Failure::io(e.to_string()))?;
    let mut file = format!("{stage}{}", arguments.replace(' ', ""));
    let (run_arguments, scene) = match variant {
        Some(variant) => {
            let cache = reference::cache(&context.directories.target);
            let path = variant::write(&cache, stage, arguments, variant)?;
            file += &variant::suffix(variant);
            (
                format!("--scene {}", path.display()),
                variant::scene(stage, arguments, variant)?,
            )
        }
        None => {
            let words: Vec<&str> = arguments.split_whitespace().collect();
            let scene = entry.scene_with(&words).map_err(|e| {
                Failure::io(format!("the scene of {stage} {arguments}: {e}"))
            })?;
            (arguments.to_string(), scene)
        }
    };
    let all = reference::arguments(&format!("{run_arguments} --samples 1"), size);
    figure::pixel_by_pixel(context, stage, &all, &scene, &file, size)
}
