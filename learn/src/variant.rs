//! The scenes of the Monte Carlo checks that change the stage's own: fewer bounces, so that
//! the noise left is the chapter's feature alone (the points of a pixel, of a lens), or the
//! camera brought close to one sphere, so that a small image shows it large. Both the
//! reference and the learner's binary render such a scene from a file (`--scene`).

use std::path::{Path, PathBuf};

use common::{SceneFile, scene_file};

use crate::chapters::Variant;
use crate::error::Failure;

/// How much of the view the sphere of a close-up fills, across.
const CLOSE_UP_FILL: f64 = 0.9;

/// The stage's scene, as its command line with `arguments` makes it, changed by `variant`.
pub fn scene(
    stage: &str,
    arguments: &str,
    variant: &Variant,
) -> Result<SceneFile, Failure> {
    let words: Vec<&str> = arguments.split_whitespace().collect();
    let entry =
        figures::stages::find(stage).map_err(|e| Failure::io(e.to_string()))?;
    let mut scene = entry.scene_with(&words).map_err(|e| {
        Failure::io(format!("the scene of {stage} {arguments}: {e}"))
    })?;
    if let Some(bounces) = variant.bounces {
        scene.bounces = bounces;
    }
    if let Some(name) = variant.close_up {
        let sphere =
            scene
                .spheres
                .iter()
                .find(|s| s.name == name)
                .ok_or_else(|| {
                    Failure::io(format!("{stage}'s scene has no sphere {name}"))
                })?;
        let (center, radius) = (sphere.center, sphere.radius);
        let camera = &mut scene.camera;
        let distance = (center - camera.position).length();
        let half_angle = libm::asin((radius / distance).min(1.0));
        camera.look_at = center;
        camera.fov_degrees =
            (2.0 * half_angle / CLOSE_UP_FILL).to_degrees().min(179.0);
        camera.focus_distance = Some(distance - radius); // the sphere's near side
    }
    Ok(scene)
}

/// Writes the scene of a check to `folder` (the converged references' cache), under a name
/// made of the stage and the check's arguments; returns its path.
pub fn write(
    folder: &Path,
    stage: &str,
    arguments: &str,
    variant: &Variant,
) -> Result<PathBuf, Failure> {
    let text = scene_file::describe(&scene(stage, arguments, variant)?);
    // The name carries a hash of the text, so that a converged reference kept under the
    // file's name (`reference::converged`) is never that of another scene.
    let name = format!(
        "{stage}{}{}-{:016x}",
        arguments.replace(' ', ""),
        suffix(variant),
        {
            let mut hash = common::hash::Fnv1a64::new();
            hash.write(text.as_bytes());
            hash.finish()
        }
    );
    let folder = folder.join("scenes");
    std::fs::create_dir_all(&folder).map_err(|e| {
        Failure::io(format!("cannot create {}: {}", folder.display(), e.kind()))
    })?;
    let path = folder.join(format!("{name}.json"));
    // Written whole under another name, then renamed: a check running beside this one
    // never reads half a file.
    let partial = folder.join(format!(".{name}.{}.partial", std::process::id()));
    std::fs::write(&partial, &text)
        .and_then(|()| std::fs::rename(&partial, &path))
        .map_err(|e| {
            Failure::io(format!("cannot write {}: {}", path.display(), e.kind()))
        })?;
    Ok(path)
}

/// What a variant adds to the names of its files: `-bounces0`, `-close-up-glass`.
pub fn suffix(variant: &Variant) -> String {
    let mut suffix = String::new();
    if let Some(bounces) = variant.bounces {
        suffix += &format!("-bounces{bounces}");
    }
    if let Some(sphere) = variant.close_up {
        suffix += &format!("-close-up-{sphere}");
    }
    suffix
}
