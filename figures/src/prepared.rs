//! A stage's command line parsed and its scene made, as its binary does, then its
//! render timed and its 8-bit pixels hashed: what the list of stages
//! (`stages.rs`) and the figure job's faster ways (`sooner.rs`) share.

use std::time::Instant;

use common::cli::StageCommand;
use common::hash::pixel_hash;
use common::render::{self, Watch};
use common::run::check_scene;
use common::scene_file;
use common::{CourseScene, Stage};

use crate::{FigureError, Rendered};

/// How the course writes an image of the given gamma: chapter 7's channel (with
/// gamma 1, chapter 1's linear values).
pub fn display(gamma: f64) -> common::encode::Display {
    common::encode::Display::new(stage7_gamma::channel, gamma)
}

/// A stage's command line, its stage, and the scene it renders.
pub type Prepared<C> = (
    C,
    <C as StageCommand>::Stage,
    <<C as StageCommand>::Stage as Stage>::Scene,
);

/// A stage's command line parsed from `arguments`, its stage, and the scene it
/// renders (its own, or the `--scene` file's, checked as the stage's binary checks
/// it).
pub fn prepare<C: StageCommand>(
    arguments: &[&str],
) -> Result<Prepared<C>, FigureError> {
    let args =
        std::iter::once(<C::Stage as Stage>::NAME).chain(arguments.iter().copied());
    let command =
        C::try_parse_from(args).map_err(|e| FigureError(e.to_string()))?;
    let stage = command.stage();
    let scene = match &command.common().scene {
        Some(path) => {
            let path = from_the_root(path);
            let file =
                scene_file::load(&path).map_err(|e| FigureError(e.to_string()))?;
            check_scene(&stage, &file).map_err(FigureError)?;
            let folder = scene_file::folder_of(&path);
            command
                .scene_from(file, folder)
                .map_err(|e| FigureError(format!("{}: {e}", path.display())))?
        }
        None => {
            let scene = stage.scene();
            check_scene(&stage, &scene.to_file()).map_err(FigureError)?;
            scene
        }
    };
    Ok((command, stage, scene))
}

/// Renders `stage` on `scene` at the size `common` asks, on `threads` threads,
/// timed, its 8-bit pixels hashed.
pub fn render_prepared<S: Stage>(
    stage: &S,
    scene: &S::Scene,
    common: &common::cli::CommonArgs,
    threads: usize,
) -> Result<Rendered, FigureError> {
    let gamma = scene.spheres_scene().gamma;
    let start = Instant::now();
    let rendered = render::render(
        stage,
        scene,
        common.width,
        common.height,
        threads,
        &Watch::default(),
    )
    .map_err(|e| FigureError(e.to_string()))?;
    let seconds = start.elapsed().as_secs_f64();
    let hash = pixel_hash(
        common.width,
        common.height,
        &rendered.image.to_rgb8(display(gamma)),
    );
    Ok(Rendered {
        image: rendered.image,
        gamma,
        hash,
        seconds,
        rays: rendered.rays,
        by: None,
    })
}

/// A scene file named in a figure's arguments, which are a command run at the
/// repository's root: a relative path is taken from there, wherever the figures'
/// code runs (the tests run in their own crate's folder).
fn from_the_root(path: &std::path::Path) -> std::path::PathBuf {
    if path.is_relative() {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join(path)
    } else {
        path.to_path_buf()
    }
}
