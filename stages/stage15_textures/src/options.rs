//! The command line of `stage15_textures`: the options every stage shares,
//! the chapter's [`Flags`] (chapter 14's and the texture), and this chapter's own.

use clap::{Args, Parser};
use common::cli::{CommonArgs, StageCommand};
use stage9_antialiasing::SAMPLES;
use stage14_bvh::Stage14;

use crate::{Mistake, Pattern, Stage15};

/// Chapter 15, textures: a checker and pictures on spheres and meshes.
///
/// Run with no options to render the chapter's figure (the centre sphere wearing
/// the test card) to renders/stage15_textures.png; a scene without textures gives
/// chapter 14's image, bit for bit. It runs the fast engine of the book's Appendix
/// A, part two; --plain runs the chapter's code, with the same pixels.
#[derive(Parser)]
#[command(name = "stage15_textures", version)]
#[command(mut_arg("model", |a| a.default_value("sphere")))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The chapter's flags, which a later stage would keep.
    #[command(flatten)]
    pub flags: Flags,

    /// Run the chapters' own code (the book's listings), one path at a time, instead
    /// of the fast engine of the book's Appendix A: slower, and the same pixels
    #[arg(long)]
    pub plain: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

/// Chapter 15's flags: chapter 14's (the offset, the paths, the filter, the lamp,
/// the lens, the model) and what the centre of the room wears.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage14_bvh::Flags,

    /// What the centre of the chapter's room wears: the test card, or a checker
    #[arg(
        long,
        value_name = "TEXTURE",
        default_value = "test-card",
        conflicts_with = "scene"
    )]
    pub texture: Pattern,
}

/// Chapter 15's flags read as the earlier chapters' too.
impl std::ops::Deref for Flags {
    type Target = stage14_bvh::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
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
                chapter13: self.flags.stage13(SAMPLES),
                mistake: None,
                plain: self.plain,
            },
            pattern: self.flags.texture,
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
