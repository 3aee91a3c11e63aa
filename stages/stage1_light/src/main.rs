//! `stage1_light`: the binary of chapter 1.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage1_light::Light;

/// Chapter 1, light: the centre sphere lit by a point light (Figure 1).
///
/// Run with no options to render Figure 1 to stage1_light.png; --flat draws the white disc
/// before lighting.
#[derive(Parser)]
#[command(name = "stage1_light", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,

    /// Draw every hit flat white, without lighting: the step before Figure 1
    #[arg(long)]
    flat: bool,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(&options.common, &Light { flat: options.flat })
}
