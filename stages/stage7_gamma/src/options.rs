//! The command line of `stage7_gamma`: the options every stage shares, and this chapter's own.

use crate::Gamma;
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;

/// Chapter 7, gamma correction: chapter 6's scene encoded for the display (Figure 8).
///
/// Run with no options to render Figure 8 to stage7_gamma.png.
#[derive(Parser)]
#[command(name = "stage7_gamma", version)]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// How far from the surface, along the normal, shadow, reflected and refracted rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    pub epsilon: f64,
}

impl StageCommand for Options {
    type Stage = Gamma;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Gamma {
        Gamma {
            epsilon: self.epsilon,
        }
    }
}
