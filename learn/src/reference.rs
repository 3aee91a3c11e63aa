//! The reference images, rendered in this process by the repository's own stages (through
//! `figures`), and the converged ones of the Monte Carlo chapter, kept on disk once made.

use std::path::{Path, PathBuf};

use common::Image;
use common::output::{self, Format};
use figures::{FIGURES, Figure, cores, stages};

use crate::error::Failure;

/// The figure of that file name.
pub fn figure(file: &str) -> Result<&'static Figure, Failure> {
    FIGURES
        .iter()
        .find(|f| f.file == file)
        .ok_or_else(|| Failure::io(format!("no figure {file} in figures::FIGURES")))
}

/// The figure's arguments, at `size` x `size` pixels.
pub fn arguments(base: &str, size: u32) -> Vec<String> {
    let mut arguments: Vec<String> =
        base.split_whitespace().map(str::to_string).collect();
    let size = size.to_string();
    arguments.extend(["--width".into(), size.clone(), "--height".into(), size]);
    arguments
}

/// A linear image and the gamma it is shown with.
#[derive(Clone, Debug)]
pub struct Linear {
    /// The radiance of each pixel.
    pub image: Image,
    /// The display's gamma.
    pub gamma: f64,
}

/// Renders `stage` with `arguments` by the reference's code.
pub fn render(stage: &str, arguments: &[String]) -> Result<Linear, Failure> {
    let arguments: Vec<&str> = arguments.iter().map(String::as_str).collect();
    let rendered = stages::render(stage, &arguments, cores())
        .map_err(|e| Failure::io(format!("the reference {stage} failed: {e}")))?;
    Ok(Linear {
        image: rendered.image,
        gamma: rendered.gamma,
    })
}

/// The converged reference of `stage` with `arguments` (which set the size and the number of
/// samples), from `cache` if it was rendered before by the same code, else rendered and kept
/// there. The code is recognised by the hash of a tiny render of the stage.
pub fn converged(
    stage: &str,
    arguments: &[String],
    cache: &Path,
) -> Result<Linear, Failure> {
    let fingerprint = render(stage, &self::arguments("--samples 2", 16))?;
    let hash = common::hash::pixel_hash(
        16,
        16,
        &fingerprint.image.to_rgb8(common::encode::Display::linear()),
    );
    // A path among the arguments (a scene file) is named by its file name alone.
    let named: Vec<&str> = arguments
        .iter()
        .map(|a| {
            Path::new(a)
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or(a)
        })
        .collect();
    let name = format!(
        "{stage}{}-{}.exr",
        named.join("").replace("--", "-"),
        hash.trim_start_matches("fnv1a64:")
    );
    let path = cache.join(name);
    if let Ok(image) = read_exr(&path) {
        return Ok(Linear {
            image,
            gamma: fingerprint.gamma,
        });
    }
    let rendered = render(stage, arguments)?;
    std::fs::create_dir_all(cache).map_err(|e| {
        Failure::io(format!("cannot create {}: {}", cache.display(), e.kind()))
    })?;
    // An EXR file holds the linear values: no display encoding.
    let linear = common::encode::Display::linear();
    output::write(&path, &rendered.image, Format::Exr, linear).map_err(|e| {
        Failure::io(format!("cannot write {}: {e}", path.display()))
    })?;
    Ok(rendered)
}

/// Reads a linear image from an OpenEXR file.
pub fn read_exr(path: &Path) -> Result<Image, Failure> {
    let decoded = image::open(path)
        .map_err(|e| Failure::io(format!("cannot read {}: {e}", path.display())))?
        .to_rgb32f();
    let (width, height) = decoded.dimensions();
    let mut out = Image::new(width, height);
    for (target, source) in out.pixels_mut().iter_mut().zip(decoded.pixels()) {
        *target = source.0;
    }
    Ok(out)
}

/// Where the converged references are kept: `learn/` in the repository's target directory.
pub fn cache(target: &Path) -> PathBuf {
    target.join("learn")
}
