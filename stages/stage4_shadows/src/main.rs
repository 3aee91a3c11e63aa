//! `stage4_shadows`: the binary of chapter 4.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage4_shadows::{EPSILON, Shadows};

/// Chapter 4, cast shadows: a shadow ray towards the light from each point (Figure 5).
///
/// Run with no options to render Figure 5 to stage4_shadows.png; --epsilon 0 renders the
/// speckled Figure 4.
#[derive(Parser)]
#[command(name = "stage4_shadows", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,

    /// How far above the surface, along the normal, the shadow ray starts; 0 gives Figure 4
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    epsilon: f64,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(
        &options.common,
        &Shadows {
            epsilon: options.epsilon,
        },
    )
}
