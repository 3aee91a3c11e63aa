//! The one list of the course's chapters: a row for each stage crate, with the
//! chapter its crate describes (its `chapter.rs`: title, page, the learner's
//! functions and checks, the figures). The figures, the snapshot, thread and engine
//! tests, the book's tests and `cargo learn` all go through it, so a new chapter is
//! its crate, one row here and its page.

use common::cli::StageCommand;
use common::course::Chapter;
use common::{CourseScene, SceneFile, Stage};

pub use crate::prepared::display;
use crate::prepared::{prepare, render_prepared};
use crate::{FigureError, Rendered};

/// A faster way to a stage's pixels: renders `arguments` on `threads` threads as
/// the stage would, or answers `None` when it cannot render them (a classic
/// mistake drawn by the chapter's own code, say).
pub type Sooner = fn(&[&str], usize) -> Option<Result<Rendered, FigureError>>;

/// A stage of the course, as the figures and the tests use it.
#[derive(Clone, Copy, Debug)]
pub struct StageEntry {
    /// The crate's name, which is also its binary's.
    pub name: &'static str,
    /// Whether the stage runs a faster engine than its chapter's code by default,
    /// in which case `--plain` runs the chapter's code and must give the same
    /// pixels.
    pub fast_engine: bool,
    /// The chapter the stage is the code of.
    pub chapter: &'static Chapter,
    /// A faster way to the same pixels that the book's figure job takes, where
    /// there is one (`sooner.rs`: a later chapter's code behind this one's).
    pub sooner: Option<Sooner>,
    render: fn(&[&str], usize) -> Result<Rendered, FigureError>,
    describe: fn(&[&str]) -> Result<SceneFile, FigureError>,
    accepts: fn(&[&str]) -> bool,
}

impl StageEntry {
    /// Renders the stage with `arguments` (as after `cargo run -p <stage> --`) on
    /// `threads` threads.
    pub fn render(
        &self,
        arguments: &[&str],
        threads: usize,
    ) -> Result<Rendered, FigureError> {
        (self.render)(arguments, threads)
    }

    /// Renders what the stage renders with `arguments`, by the faster way to the
    /// same pixels where the stage has one and it can render them
    /// ([`StageEntry::sooner`]); otherwise as [`StageEntry::render`]. The book's
    /// figure job renders this way.
    pub fn render_sooner(
        &self,
        arguments: &[&str],
        threads: usize,
    ) -> Result<Rendered, FigureError> {
        match self.sooner.and_then(|sooner| sooner(arguments, threads)) {
            Some(rendered) => rendered,
            None => self.render(arguments, threads),
        }
    }

    /// The same row, its figures rendered by `sooner` where it can.
    const fn with_sooner(self, sooner: Sooner) -> StageEntry {
        StageEntry {
            sooner: Some(sooner),
            ..self
        }
    }

    /// Whether the stage's command line accepts `arguments`.
    pub fn accepts(&self, arguments: &[&str]) -> bool {
        (self.accepts)(arguments)
    }

    /// The stage's own scene, as `--describe` prints it.
    pub fn scene(&self) -> Result<SceneFile, FigureError> {
        (self.describe)(&[])
    }

    /// The scene the stage renders with `arguments` (those that change it, such as
    /// `--filter box`), as `--describe` with them prints it.
    pub fn scene_with(&self, arguments: &[&str]) -> Result<SceneFile, FigureError> {
        (self.describe)(arguments)
    }
}

const fn entry<C: StageCommand>(
    chapter: &'static Chapter,
    fast_engine: bool,
) -> StageEntry {
    StageEntry {
        name: <C::Stage as Stage>::NAME,
        fast_engine,
        chapter,
        sooner: None,
        render: render_with::<C>,
        describe: scene_of::<C>,
        accepts: accepts::<C>,
    }
}

/// Every stage, in the book's order.
pub const STAGES: &[StageEntry] = &[
    entry::<stage1_light::Options>(&stage1_light::chapter::CHAPTER, false),
    entry::<stage2_spheres::Options>(&stage2_spheres::chapter::CHAPTER, false),
    entry::<stage3_colors::Options>(&stage3_colors::chapter::CHAPTER, false),
    entry::<stage4_shadows::Options>(&stage4_shadows::chapter::CHAPTER, false),
    entry::<stage5_mirror::Options>(&stage5_mirror::chapter::CHAPTER, false),
    entry::<stage6_refraction::Options>(
        &stage6_refraction::chapter::CHAPTER,
        false,
    ),
    entry::<stage7_gamma::Options>(&stage7_gamma::chapter::CHAPTER, false),
    entry::<stage8_indirect::Options>(&stage8_indirect::chapter::CHAPTER, true),
    entry::<stage9_antialiasing::Options>(
        &stage9_antialiasing::chapter::CHAPTER,
        false,
    )
    .with_sooner(crate::sooner::chapter9),
    entry::<stage10_area_light::Options>(
        &stage10_area_light::chapter::CHAPTER,
        false,
    )
    .with_sooner(crate::sooner::chapter10),
    entry::<stage11_depth_of_field::Options>(
        &stage11_depth_of_field::chapter::CHAPTER,
        false,
    )
    .with_sooner(crate::sooner::chapter11),
    entry::<stage12_fresnel::Options>(&stage12_fresnel::chapter::CHAPTER, false)
        .with_sooner(crate::sooner::chapter12),
    entry::<stage13_meshes::Options>(&stage13_meshes::chapter::CHAPTER, false)
        .with_sooner(crate::sooner::chapter13),
    entry::<stage14_bvh::Options>(&stage14_bvh::chapter::CHAPTER, true),
    entry::<stage15_textures::Options>(&stage15_textures::chapter::CHAPTER, true),
];

/// The stage called `name`.
pub fn find(name: &str) -> Result<&'static StageEntry, FigureError> {
    STAGES
        .iter()
        .find(|stage| stage.name == name)
        .ok_or_else(|| FigureError(format!("no stage called {name}")))
}

/// Renders stage `name` with `arguments` on `threads` threads.
pub fn render(
    name: &str,
    arguments: &[&str],
    threads: usize,
) -> Result<Rendered, FigureError> {
    find(name)?.render(arguments, threads)
}

fn accepts<C: StageCommand>(arguments: &[&str]) -> bool {
    let args =
        std::iter::once(<C::Stage as Stage>::NAME).chain(arguments.iter().copied());
    C::try_parse_from(args).is_ok()
}

fn scene_of<C: StageCommand>(arguments: &[&str]) -> Result<SceneFile, FigureError> {
    let args =
        std::iter::once(<C::Stage as Stage>::NAME).chain(arguments.iter().copied());
    let command = C::try_parse_from(args);
    Ok(command
        .map_err(|e| FigureError(e.to_string()))?
        .stage()
        .scene()
        .to_file())
}

fn render_with<C: StageCommand>(
    arguments: &[&str],
    threads: usize,
) -> Result<Rendered, FigureError> {
    let (command, stage, scene) = prepare::<C>(arguments)?;
    render_prepared(&stage, &scene, command.common(), threads)
}
