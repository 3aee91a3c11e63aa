//! `stage5_mirror`: the binary of chapter 5.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;
use stage5_mirror::Mirror;

/// Chapter 5, a mirror: the room reflected in a mirror sphere (Figure 6).
///
/// Run with no options to render Figure 6 to stage5_mirror.png.
#[derive(Parser)]
#[command(name = "stage5_mirror", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,

    /// How far above the surface, along the normal, shadow and reflected rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    epsilon: f64,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(
        &options.common,
        &Mirror {
            epsilon: options.epsilon,
        },
    )
}
