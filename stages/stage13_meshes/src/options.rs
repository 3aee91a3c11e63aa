//! The command line of `stage13_meshes`: the options every stage shares, chapters 8
//! to 12's, and this chapter's own.

use clap::Parser;
use common::cli::{CommonArgs, StageCommand};
use stage4_shadows::Offset;
use stage9_antialiasing::{FilterOption, PathOptions};
use stage10_area_light::LampOption;
use stage11_depth_of_field::{LensOptions, Stage11};
use stage12_fresnel::Stage12;

use crate::{Centre, Mistake, Stage13};

/// Chapter 13, meshes: triangles from OBJ files, with smooth normals.
///
/// Every triangle is tested for every ray, so a bare run takes 4 paths per pixel,
/// about a minute on two cores; run with --samples 16 to render the chapter's figure
/// (the teapot in the room) to renders/stage13_meshes-samples16.png, in about five
/// minutes. A scene without meshes gives chapter 12's image, bit for bit. Chapter 14
/// makes it fast.
#[derive(Parser)]
#[command(name = "stage13_meshes", version)]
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
        default_value = "teapot",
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
}

impl Options {
    /// Chapter 12's stage, as these options set it up.
    pub fn chapter12(&self) -> Stage12 {
        Stage12 {
            chapter11: Stage11 {
                paths: self.paths.paths_by_default(&self.offset, BARE_SAMPLES),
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
    type Stage = Stage13;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage13 {
        Stage13 {
            chapter12: self.chapter12(),
            centre: self.model,
            detail: self.detail,
            mistake: self.mistake,
        }
    }

    fn note(&self) -> Option<String> {
        let bare = self.paths.samples.is_none() && self.common.scene.is_none();
        bare.then(|| {
            format!(
                "{BARE_SAMPLES} paths per pixel, for a first look; the chapter's figure has {FIGURE_SAMPLES}: cargo run --release -p stage13_meshes -- --samples {FIGURE_SAMPLES} (about five minutes on two cores)"
            )
        })
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}

/// Paths per pixel of a run without `--samples`: brute force is slow.
pub const BARE_SAMPLES: u32 = 4;

/// Paths per pixel of the chapter's figure.
pub const FIGURE_SAMPLES: u32 = 16;
