//! `stage6_refraction`: the binary of chapter 6.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;
use stage6_refraction::Refraction;

/// Chapter 6, a glass sphere: the room upside down through refracting glass (Figure 7).
///
/// Run with no options to render Figure 7 to stage6_refraction.png.
#[derive(Parser)]
#[command(name = "stage6_refraction", version)]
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
        &Refraction {
            epsilon: options.epsilon,
        },
    )
}
