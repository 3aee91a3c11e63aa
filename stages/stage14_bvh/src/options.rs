//! The command line of `stage14_bvh`: the options every stage shares, chapter
//! 13's flags, and this chapter's own.

use clap::Parser;
use common::cli::{CommonArgs, StageCommand};
use stage9_antialiasing::SAMPLES;

use crate::{Flags, Mistake, Stage14};

/// Chapter 14, a bounding volume hierarchy over each mesh.
///
/// Run with no options to render the chapter's figure (the bunny in the room) to
/// renders/stage14_bvh.png. Every image is chapter 13's, bit for bit, sooner. It
/// runs the fast engine of the book's Appendix A, part two; --plain runs the
/// chapter's code, with the same pixels.
#[derive(Parser)]
#[command(name = "stage14_bvh", version)]
#[command(mut_arg("model", |a| a.default_value("bunny")))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The flags of the chapters before (chapter 13's); this chapter adds none that
    /// later stages keep.
    #[command(flatten)]
    pub flags: Flags,

    /// Run the chapters' own code (the book's listings), one path at a time, instead
    /// of the fast engine of the book's Appendix A: slower, and the same pixels
    #[arg(long)]
    pub plain: bool,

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

impl StageCommand for Options {
    type Stage = Stage14;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage14 {
        Stage14 {
            chapter13: self.flags.stage13(SAMPLES),
            mistake: self.mistake,
            plain: self.plain,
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
