//! The command line of `stage14_bvh`: the options every stage shares, chapters 8
//! to 13's, and this chapter's own.

use clap::Parser;
use common::cli::{CommonArgs, StageCommand};
use stage4_shadows::Offset;
use stage9_antialiasing::{FilterOption, PathOptions};
use stage10_area_light::LampOption;
use stage11_depth_of_field::{LensOptions, Stage11};
use stage12_fresnel::Stage12;

use stage13_meshes::{Centre, Stage13};

use crate::{Mistake, Stage14};

/// Chapter 14, a bounding volume hierarchy over each mesh.
///
/// Run with no options to render the chapter's figure (the bunny in the room) to
/// renders/stage14_bvh.png. Every image is chapter 13's, bit for bit, sooner.
#[derive(Parser)]
#[command(name = "stage14_bvh", version)]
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
        default_value = "bunny",
        conflicts_with = "scene"
    )]
    pub model: Centre,

    /// How finely the teapot or the icosphere is made: squares along each side of a
    /// teapot patch (1 to 128, default 4), or subdivisions of the icosphere (0 to 7,
    /// default 2)
    #[arg(long, value_name = "N", conflicts_with = "scene",
          value_parser = clap::value_parser!(u32).range(0..=128))]
    pub detail: Option<u32>,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, ask N random rays through each mesh of the chapter's
    /// scene of the tree and of every triangle, and print where they disagree
    /// (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true, conflicts_with = "scene",
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub check_tree: Option<u32>,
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
    type Stage = Stage14;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage14 {
        Stage14 {
            chapter13: Stage13 {
                chapter12: self.chapter12(),
                centre: self.model,
                detail: self.detail,
                mistake: None,
            },
            mistake: self.mistake,
        }
    }

    fn scene_from(
        &self,
        file: common::SceneFile,
        folder: &std::path::Path,
    ) -> Result<stage13_meshes::Scene, common::scene_file::LoadError> {
        let scene = common::CourseScene::from_file(file, folder)?;
        Ok(self.stage().with_bvhs(&scene))
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
