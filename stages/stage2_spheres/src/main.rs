//! `stage2_spheres`: the binary of chapter 2.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage2_spheres::Spheres;

/// Chapter 2, several spheres: the centre sphere in a room of huge spheres (Figure 2).
///
/// Run with no options to render Figure 2 to stage2_spheres.png.
#[derive(Parser)]
#[command(name = "stage2_spheres", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    common::run(&options.common, &Spheres)
}
