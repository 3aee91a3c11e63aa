//! The command line of `stage3_colors`: the options every stage shares, and this
//! chapter's own.

use crate::{Mistake, Stage3};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 3, colours: every sphere with its albedo (Figure 3).
///
/// Run with no options to render Figure 3 to renders/stage3_colors.png.
#[derive(Parser)]
#[command(name = "stage3_colors", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage3_colors"))))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage3;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage3 {
        Stage3 {
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
