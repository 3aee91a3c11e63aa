//! The command line of `stage5_mirror`: the options every stage shares, and this
//! chapter's own.

use crate::{Flags, Mistake, Stage5};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 5, a mirror: the room reflected in a mirror sphere (Figure 6).
///
/// Run with no options to render Figure 6 to renders/stage5_mirror.png.
#[derive(Parser)]
#[command(name = "stage5_mirror", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage5_mirror"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far above the surface, along its normal, the rays that leave it start (shadow rays and reflected rays)")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The flags of the chapters before (chapter 4's offset); this chapter adds
    /// none that later stages keep.
    #[command(flatten)]
    pub flags: Flags,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage5;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage5 {
        Stage5 {
            epsilon: self.flags.epsilon,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
