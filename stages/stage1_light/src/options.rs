//! The command line of `stage1_light`: the options every stage shares, and this
//! chapter's own.

use crate::{Mistake, Stage1};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 1, light: the centre sphere lit by a point light (Figure 1).
///
/// Run with no options to render Figure 1 to renders/stage1_light.png; --flat draws
/// the white disc before lighting.
#[derive(Parser)]
#[command(name = "stage1_light", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage1_light"))))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// Draw every hit flat white, without lighting: the step before Figure 1
    #[arg(long)]
    pub flat: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage1;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage1 {
        Stage1 {
            flat: self.flat,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
