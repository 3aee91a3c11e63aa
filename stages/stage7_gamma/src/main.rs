//! `stage7_gamma`: the binary of chapter 7.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;
use stage7_gamma::Gamma;

/// Chapter 7, gamma correction: chapter 6's scene encoded for the display (Figure 8).
///
/// Run with no options to render Figure 8 to stage7_gamma.png.
#[derive(Parser)]
#[command(name = "stage7_gamma", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,

    /// How far from the surface, along the normal, shadow, reflected and refracted rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    epsilon: f64,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(
        &options.common,
        &Gamma {
            epsilon: options.epsilon,
        },
    )
}
