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

use common::{CameraRays, DVec3, Material, Stage};
use stage9_antialiasing::{Magnifier, Paths, Stage9};
use stage10_area_light::Stage10;
use stage11_depth_of_field::Stage11;
use stage12_fresnel::Stage12;
use stage13_meshes::{Centre, Scene, Stage13, in_room};
use stage14_bvh::Stage14;
use stage14_bvh::fast::{self, BeforeFresnel};

use crate::prepared::{prepare, render_prepared};
use crate::{FigureError, Rendered};

/// Chapter 12's figure, by Part II's fast engine on chapter 13's scene without a
/// mesh; `None` for the furnace and the mistakes.
pub fn chapter12(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let (command, stage, scene) =
        match prepare::<stage12_fresnel::Options>(arguments) {
            Ok(prepared) => prepared,
            Err(e) => return Some(Err(e)),
        };
    let Stage12 {
        chapter11,
        furnace: false,
        mistake: None,
    } = stage
    else {
        return None;
    };
    let chapter13 = Stage13 {
        chapter12: Stage12 {
            chapter11,
            furnace: false,
            mistake: None,
        },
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
    Some(by(
        render_prepared(&fast, &scene, &command.common, threads),
        "Part II's fast engine",
    ))
}

/// Chapter 13's figure with chapter 14's tree over each mesh: by Part II's fast
/// engine, or, for a mistake of chapter 13, by chapter 13's loop.
pub fn chapter13(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let (command, chapter13, scene) =
        match prepare::<stage13_meshes::Options>(arguments) {
            Ok(prepared) => prepared,
            Err(e) => return Some(Err(e)),
        };
    let with_trees = Stage14 {
        chapter13,
        mistake: None,
        plain: chapter13.mistake.is_some(),
    };
    let scene = with_trees.prepared(&scene);
    let rendered = render_prepared(&with_trees, &scene, &command.common, threads);
    Some(by(
        rendered,
        if with_trees.plain {
            "chapter 14's tree"
        } else {
            "chapter 14's tree and Part II's fast engine"
        },
    ))
}

/// The render, marked as made by `code`.
fn by(
    rendered: Result<Rendered, FigureError>,
    code: &'static str,
) -> Result<Rendered, FigureError> {
    rendered.map(|rendered| Rendered {
        by: Some(code),
        ..rendered
    })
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
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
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

/// Renders a scene of chapters 9 to 11 by [`BeforeFresnelStage`].
fn before_fresnel(
    stage: BeforeFresnelStage,
    scene: stage9_antialiasing::Scene,
    common: &common::cli::CommonArgs,
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let scene = in_room(scene, Centre::Sphere, None);
    Some(by(
        render_prepared(&stage, &scene, common, threads),
        "Part II's fast engine",
    ))
}

/// Chapter 9's figure by Part II's fast engine; `None` for its mistake.
pub fn chapter9(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let (command, stage, scene) =
        match prepare::<stage9_antialiasing::Options>(arguments) {
            Ok(prepared) => prepared,
            Err(e) => return Some(Err(e)),
        };
    let Stage9 {
        paths,
        magnifier,
        mistake: None,
        ..
    } = stage
    else {
        return None;
    };
    let fast = BeforeFresnelStage { paths, magnifier };
    before_fresnel(fast, scene, &command.common, threads)
}

/// Chapter 10's figure by Part II's fast engine; `None` for its mistakes and for
/// the lamp found by chance.
pub fn chapter10(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let (command, stage, scene) =
        match prepare::<stage10_area_light::Options>(arguments) {
            Ok(prepared) => prepared,
            Err(e) => return Some(Err(e)),
        };
    let Stage10 {
        paths,
        by_chance: false,
        mistake: None,
        ..
    } = stage
    else {
        return None;
    };
    let fast = BeforeFresnelStage {
        paths,
        magnifier: None,
    };
    before_fresnel(fast, scene, &command.common, threads)
}

/// Chapter 11's figure by Part II's fast engine; `None` for its mistakes.
pub fn chapter11(
    arguments: &[&str],
    threads: usize,
) -> Option<Result<Rendered, FigureError>> {
    let (command, stage, scene) =
        match prepare::<stage11_depth_of_field::Options>(arguments) {
            Ok(prepared) => prepared,
            Err(e) => return Some(Err(e)),
        };
    let Stage11 {
        paths,
        mistake: None,
        ..
    } = stage
    else {
        return None;
    };
    let fast = BeforeFresnelStage {
        paths,
        magnifier: None,
    };
    before_fresnel(fast, scene, &command.common, threads)
}
