//! The command line of `stage6_refraction`: the options every stage shares, and this chapter's own.

use crate::Refraction;
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;

/// Chapter 6, a glass sphere: the room upside down through refracting glass (Figure 7).
///
/// Run with no options to render Figure 7 to stage6_refraction.png.
#[derive(Parser)]
#[command(name = "stage6_refraction", version)]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// How far from the surface, along the normal, shadow, reflected and refracted rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    pub epsilon: f64,
}

impl StageCommand for Options {
    type Stage = Refraction;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Refraction {
        Refraction {
            epsilon: self.epsilon,
        }
    }
}
