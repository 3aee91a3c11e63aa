//! The command line of `stage4_shadows`: the options every stage shares, and this
//! chapter's own.

use crate::{EPSILON, Mistake, Stage4};
use clap::{Args, Parser};
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 4, cast shadows: a shadow ray towards the light from each point (Figure
/// 5).
///
/// Run with no options to render Figure 5 to renders/stage4_shadows.png; --epsilon
/// 0 renders the speckled Figure 4.
#[derive(Parser)]
#[command(name = "stage4_shadows", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage4_shadows"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far above the surface, along its normal, the shadow ray starts; 0 starts it on the surface and gives the speckle of Figure 4")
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

impl StageCommand for Options {
    type Stage = Stage4;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage4 {
        Stage4 {
            epsilon: self.flags.epsilon,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}

/// Chapter 4's flags, which every later stage keeps (each stage's `Flags` is the
/// stage before it's plus its own): where the rays that leave a surface start.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// How far from a surface, along its normal, the rays that leave it start
    /// (shadow rays, then reflected and refracted ones); 0 gives the speckle of
    /// Figure 4
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::offset)]
    pub epsilon: f64,
}
