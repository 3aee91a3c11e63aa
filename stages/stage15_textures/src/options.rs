//! The command line of `stage15_textures`: the options every stage shares,
//! chapters 8 to 14's, and this chapter's own.

use clap::Parser;
use common::cli::{CommonArgs, StageCommand};
use stage4_shadows::Offset;
use stage9_antialiasing::{FilterOption, PathOptions};
use stage10_area_light::LampOption;
use stage11_depth_of_field::{LensOptions, Stage11};
use stage12_fresnel::Stage12;

use stage13_meshes::{Centre, Stage13};
use stage14_bvh::Stage14;

use crate::{Mistake, Pattern, Stage15};

/// Chapter 15, textures: a checker and pictures on spheres and meshes.
///
/// Run with no options to render the chapter's figure (the centre sphere wearing
/// the test card) to renders/stage15_textures.png; a scene without textures gives
/// chapter 14's image, bit for bit.
#[derive(Parser)]
#[command(name = "stage15_textures", version)]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// How many paths, and their random numbers.
    #[command(flatten)]
    pub paths: PathOptions,

    /// Where rays leaving a surface start.
    #[command(flatten)]
    pub offset: Offset,

    /// The pixel filter.
    #[command(flatten)]
    pub filter: FilterOption,

    /// The lamp's size.
    #[command(flatten)]
    pub lamp: LampOption,

    /// The lens.
    #[command(flatten)]
    pub lens: LensOptions,

    /// What stands in the middle of the chapter's room
    #[arg(
        long,
        value_name = "MODEL",
        default_value = "sphere",
        conflicts_with = "scene"
    )]
    pub model: Centre,

    /// How finely the teapot or the icosphere is made: squares along each side of a
    /// teapot patch (1 to 128, default 4), or subdivisions of the icosphere (0 to 7,
    /// default 2)
    #[arg(long, value_name = "N", conflicts_with = "scene",
          value_parser = clap::value_parser!(u32).range(0..=128))]
    pub detail: Option<u32>,

    /// What the centre of the chapter's room wears: the test card, or a checker
    #[arg(
        long,
        value_name = "TEXTURE",
        default_value = "test-card",
        conflicts_with = "scene"
    )]
    pub texture: Pattern,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl Options {
    /// Chapter 12's stage, as these options set it up.
    pub fn chapter12(&self) -> Stage12 {
        Stage12 {
            chapter11: Stage11 {
                paths: self.paths.paths(&self.offset),
                filter: self.filter.filter(),
                aperture_radius: self.lens.aperture,
                focus_distance: self.lens.focus,
                lamp_radius: self.lamp.lamp_radius,
                mistake: None,
            },
            furnace: false,
            mistake: None,
        }
    }
}

impl StageCommand for Options {
    type Stage = Stage15;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage15 {
        Stage15 {
            chapter14: Stage14 {
                chapter13: Stage13 {
                    chapter12: self.chapter12(),
                    centre: self.model,
                    detail: self.detail,
                    mistake: None,
                },
                mistake: None,
            },
            pattern: self.texture,
            mistake: self.mistake,
        }
    }

    fn scene_from(
        &self,
        file: common::SceneFile,
        folder: &std::path::Path,
    ) -> Result<crate::Scene, common::scene_file::LoadError> {
        let scene = common::CourseScene::from_file(file, folder)?;
        Ok(self.stage().with_bvhs(&scene))
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
