//! The command line of `stage4_shadows`: the options every stage shares, and this chapter's own.

use crate::{EPSILON, Shadows};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 4, cast shadows: a shadow ray towards the light from each point (Figure 5).
///
/// Run with no options to render Figure 5 to stage4_shadows.png; --epsilon 0 renders the
/// speckled Figure 4.
#[derive(Parser)]
#[command(name = "stage4_shadows", version)]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// How far above the surface, along the normal, the shadow ray starts; 0 gives Figure 4
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    pub epsilon: f64,
}

impl StageCommand for Options {
    type Stage = Shadows;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Shadows {
        Shadows {
            epsilon: self.epsilon,
        }
    }
}
