//! The command line of `stage2_spheres`: the options every stage shares, and this
//! chapter's own.

use crate::{Mistake, Stage2};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 2, several spheres: the centre sphere in a room of huge spheres (Figure
/// 2).
///
/// Run with no options to render Figure 2 to renders/stage2_spheres.png.
#[derive(Parser)]
#[command(name = "stage2_spheres", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage2_spheres"))))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage2;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage2 {
        Stage2 {
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
