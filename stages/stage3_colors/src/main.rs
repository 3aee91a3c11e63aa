//! `stage3_colors`: the binary of chapter 3.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage3_colors::Colors;

/// Chapter 3, colours: every sphere with its albedo (Figure 3).
///
/// Run with no options to render Figure 3 to stage3_colors.png.
#[derive(Parser)]
#[command(name = "stage3_colors", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(&options.common, &Colors)
}
