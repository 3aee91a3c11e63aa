//! The command line of `stage6_refraction`: the options every stage shares, and
//! this chapter's own.

use crate::{Flags, Mistake, Stage6};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 6, a glass sphere: the room upside down through refracting glass (Figure
/// 7).
///
/// Run with no options to render Figure 7 to renders/stage6_refraction.png.
#[derive(Parser)]
#[command(name = "stage6_refraction", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage6_refraction"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow and reflected rays above it, refracted rays below it)")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The flags of the chapters before (chapter 4's offset); this chapter adds
    /// none that later stages keep.
    #[command(flatten)]
    pub flags: Flags,

    /// Put an air bubble (radius 6) inside the glass sphere: light inside the glass
    /// that meets the bubble beyond the critical angle is totally reflected
    #[arg(long)]
    pub bubble: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage6;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage6 {
        Stage6 {
            epsilon: self.flags.epsilon,
            bubble: self.bubble,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
