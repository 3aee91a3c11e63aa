//! The command line of `stage13_meshes`: the options every stage shares, the
//! chapter's [`Flags`] (chapter 12's and the model, which every later stage keeps),
//! and this chapter's own.

use clap::{Args, Parser};
use common::cli::{CommonArgs, StageCommand};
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
#[command(mut_arg("samples", |a| {
    a.help("Paths per pixel, averaged [default: 4, since every ray tests every triangle]")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The chapter's flags, which every later stage keeps.
    #[command(flatten)]
    pub flags: Flags,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

/// Chapter 13's flags, which every later stage keeps: chapter 12's (the offset, the
/// paths, the filter, the lamp, the lens) and the model in the middle of the room.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage12_fresnel::Flags,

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
}

impl Flags {
    /// Chapter 13's stage as these flags set it up, `samples` paths per pixel unless
    /// `--samples` says otherwise, without a mistake.
    pub fn stage13(&self, samples: u32) -> Stage13 {
        Stage13 {
            chapter12: Stage12 {
                chapter11: self.earlier.stage11(samples),
                furnace: false,
                mistake: None,
            },
            centre: self.model,
            detail: self.detail,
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
            mistake: self.mistake,
            ..self.flags.stage13(BARE_SAMPLES)
        }
    }

    fn note(&self) -> Option<String> {
        let bare = self.flags.samples.is_none() && self.common.scene.is_none();
        bare.then(|| {
            format!(
                "{BARE_SAMPLES} paths per pixel, for a first look; the chapter's figure has {FIGURE_SAMPLES}: cargo run --release -p stage13_meshes -- --samples {FIGURE_SAMPLES} (five to eight minutes on two cores)"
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

/// Chapter 13's flags read as the earlier chapters' too (`flags.epsilon`, chapter 4's).
impl std::ops::Deref for Flags {
    type Target = stage12_fresnel::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
    }
}
