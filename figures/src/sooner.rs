//! Faster ways to chapters 9 to 13's pixels, for the book's figure job: a later
//! chapter's code run behind the chapter, where it gives the same pixels.
//!
//! - Chapter 13 tests every triangle for every ray, which is its point; its
//!   figures take minutes that way. Behind it, chapter 14's tree answers the same
//!   questions with the same hits ([`stage14_bvh::Bvh`]), and Part II's fast
//!   engine follows chapter 13's loop ([`stage14_bvh::fast`]); a classic mistake
//!   of chapter 13 keeps chapter 13's own loop, its meshes asked through the tree.
//! - Chapter 12's scene is chapter 13's without a mesh, whose loop gives chapter
//!   12's pixels, bit for bit (chapter 13's page says so, `tests/ladder.rs`
//!   checks it); so Part II's fast engine renders it too. Its furnace and its
//!   mistakes keep chapter 12's code.
//! - Chapters 9 to 11's loop is chapter 12's but for the glass, which refracts
//!   without Fresnel's reflection; Part II's fast engine renders their scenes with
//!   that glass ([`BeforeFresnel`]), and chapter 9's magnifier picks the pixels.
//!   Their mistakes and chapter 10's lamp found by chance keep their own code.
//!
//! The command under each figure still runs the chapter's code; `tests/engines.rs`
//! renders every figure that these routes can render both ways and compares them.

use common::cli::StageCommand;
use common::{CameraRays, DVec3, Material, Stage};
use stage9_antialiasing::{Magnifier, Paths};
use stage11_depth_of_field::Stage11;
use stage13_meshes::{Centre, Scene, Stage13, in_room};
use stage14_bvh::Stage14;
use stage14_bvh::fast::{self, BeforeFresnel};

use crate::prepared::{prepare, render_prepared};
use crate::{FigureError, Rendered};

/// What a route needs to render a figure another way: the stage to render, the
/// scene it renders, and what to call that way in the manifest.
type Route<S> = (S, <S as Stage>::Scene, &'static str);

/// Parses `arguments` with stage `C`'s command line and makes its scene, as its
/// binary does; `route` turns its stage and scene into another stage that gives the
/// same pixels, or answers `None` when it cannot. Renders that.
fn render_by<C: StageCommand, S: Stage>(
    arguments: &[&str],
    threads: usize,
    route: impl FnOnce(C::Stage, <C::Stage as Stage>::Scene) -> Option<Route<S>>,
) -> Option<Result<Rendered, FigureError>> {
    let (command, stage, scene) = match prepare::<C>(arguments) {
        Ok(prepared) => prepared,
        Err(e) => return Some(Err(e)),
    };
    let (faster, scene, by) = route(stage, scene)?;
    let rendered = render_prepared(&faster, &scene, command.common(), threads);
    Some(rendered.map(|rendered| Rendered {
        by: Some(by),
        ..rendered
    }))
}

/// Chapter 12's figure, by Part II's fast engine on chapter 13's scene without a
/// mesh; `None` for the furnace and the mistakes.
pub fn chapter12(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    render_by::<stage12_fresnel::Options, _>(arguments, threads, |stage, scene| {
        if stage.furnace || stage.mistake.is_some() {
            return None;
        }
        let chapter13 = Stage13 {
            chapter12: stage,
            centre: Centre::Sphere,
            detail: None,
            mistake: None,
        };
        let fast = Stage14 {
            chapter13,
            mistake: None,
            plain: false,
        };
        let scene = in_room(scene, Centre::Sphere, None);
        Some((fast, scene, "Part II's fast engine"))
    })
}

/// Chapter 13's figure with chapter 14's tree over each mesh: by Part II's fast
/// engine, or, for a mistake of chapter 13, by chapter 13's loop.
pub fn chapter13(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    render_by::<stage13_meshes::Options, _>(
        arguments,
        threads,
        |chapter13, scene| {
            let with_trees = Stage14 {
                chapter13,
                mistake: None,
                plain: chapter13.mistake.is_some(),
            };
            let scene = with_trees.with_bvhs(&scene);
            let by = if with_trees.plain {
                "chapter 14's tree"
            } else {
                "chapter 14's tree and Part II's fast engine"
            };
            Some((with_trees, scene, by))
        },
    )
}

/// Chapters 9 to 11's paths, followed by Part II's fast engine on their scene
/// with their glass, through the pixels chapter 9's magnifier picks.
struct BeforeFresnelStage {
    paths: Paths,
    magnifier: Option<Magnifier>,
}

impl Stage for BeforeFresnelStage {
    /// The last of the chapters whose scenes it renders (the figure job names each
    /// figure by its own stage; this name is not written anywhere).
    const NAME: &'static str = "stage11_depth_of_field";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        in_room(Stage11::default().scene(), Centre::Sphere, None)
    }

    fn shades(&self, material: &Material) -> bool {
        Stage11::default().shades(material) // what chapters 9 to 11 shade
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let (x, y) = match self.magnifier {
            Some(magnifier) => magnifier.source(camera, x, y),
            None => (x, y),
        };
        let chapter11 = Stage11 {
            paths: self.paths,
            ..Stage11::default()
        };
        fast::mean_radiance(&chapter11, &BeforeFresnel(scene), camera, x, y)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}

/// A scene of chapters 9 to 11 made into chapter 13's, for [`BeforeFresnelStage`]
/// with `paths` and `magnifier`; `None` when `drawn_by_its_own` says the chapter's
/// own code must draw it.
fn before_fresnel(
    drawn_by_its_own: bool,
    paths: Paths,
    magnifier: Option<Magnifier>,
    scene: stage9_antialiasing::Scene,
) -> Option<Route<BeforeFresnelStage>> {
    if drawn_by_its_own {
        return None;
    }
    let scene = in_room(scene, Centre::Sphere, None);
    let fast = BeforeFresnelStage { paths, magnifier };
    Some((fast, scene, "Part II's fast engine"))
}

/// Chapter 9's figure by Part II's fast engine; `None` for its mistake.
pub fn chapter9(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    render_by::<stage9_antialiasing::Options, _>(
        arguments,
        threads,
        |stage, scene| {
            let own = stage.mistake.is_some();
            before_fresnel(own, stage.paths, stage.magnifier, scene)
        },
    )
}

/// Chapter 10's figure by Part II's fast engine; `None` for its mistakes and for
/// the lamp found by chance.
pub fn chapter10(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    render_by::<stage10_area_light::Options, _>(
        arguments,
        threads,
        |stage, scene| {
            let own = stage.mistake.is_some() || stage.by_chance;
            before_fresnel(own, stage.paths, None, scene)
        },
    )
}

/// Chapter 11's figure by Part II's fast engine; `None` for its mistakes.
pub fn chapter11(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    render_by::<stage11_depth_of_field::Options, _>(
        arguments,
        threads,
        |stage, scene| {
            before_fresnel(stage.mistake.is_some(), stage.paths, None, scene)
        },
    )
}
