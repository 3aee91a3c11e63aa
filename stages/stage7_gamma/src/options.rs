//! The command line of `stage7_gamma`: the options every stage shares, and this
//! chapter's own.

use crate::{Flags, Mistake, POWER, Stage7};
use clap::Parser;
use common::cli::CommonArgs;
use common::cli::{self, StageCommand};

/// Chapter 7, gamma correction: chapter 6's scene encoded for the display (Figure
/// 8).
///
/// Run with no options to render Figure 8 to renders/stage7_gamma.png.
#[derive(Parser)]
#[command(name = "stage7_gamma", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage7_gamma"))))]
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

    /// The light's power; 5e4, chapter 6's, shows what gamma does alone
    #[arg(long, value_name = "WATTS", default_value_t = POWER, allow_negative_numbers = true, value_parser = cli::power)]
    pub power: f64,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage7;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage7 {
        Stage7 {
            epsilon: self.flags.epsilon,
            power: self.power,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
