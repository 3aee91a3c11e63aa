//! The command line of `stage5_mirror`: the options every stage shares, and this chapter's own.

use crate::Mirror;
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;

/// Chapter 5, a mirror: the room reflected in a mirror sphere (Figure 6).
///
/// Run with no options to render Figure 6 to stage5_mirror.png.
#[derive(Parser)]
#[command(name = "stage5_mirror", version)]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// How far above the surface, along the normal, shadow and reflected rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    pub epsilon: f64,
}

impl StageCommand for Options {
    type Stage = Mirror;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Mirror {
        Mirror {
            epsilon: self.epsilon,
        }
    }
}
