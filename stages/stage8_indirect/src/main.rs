//! `stage8_indirect`: the binary of chapter 8.

use std::process::ExitCode;

use clap::Parser;
use common::cli::{self, CommonArgs};
use stage4_shadows::EPSILON;
use stage8_indirect::{Indirect, SAMPLES};

/// Chapter 8, indirect light: Monte Carlo paths through the room (Figures 9 to 12).
///
/// Run with no options to render Figure 11 (100 samples per pixel) to stage8_indirect.png;
/// --samples 1, 10 and 1000 give Figures 9, 10 and 12.
#[derive(Parser)]
#[command(name = "stage8_indirect", version)]
struct Options {
    #[command(flatten)]
    common: CommonArgs,

    /// Paths per pixel, averaged: 1, 10, 100 and 1000 give Figures 9 to 12
    #[arg(long, default_value_t = SAMPLES, value_name = "N", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    samples: u32,

    /// Seed of the random numbers: the same seed gives the same image, on any number of threads
    #[arg(
        long,
        default_value_t = 0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    seed: u64,

    /// End paths at random at diffuse bounces (Russian roulette): faster, unbiased, noisier
    #[arg(long)]
    roulette: bool,

    /// How far from the surface, along the normal, secondary rays start
    #[arg(long, default_value_t = EPSILON, allow_negative_numbers = true, value_parser = cli::non_negative)]
    epsilon: f64,
}

fn main() -> ExitCode {
    let options: Options = cli::parse();
    let stage = Indirect {
        epsilon: options.epsilon,
        samples: options.samples,
        seed: options.seed,
        roulette: options.roulette,
    };
    common::run(&options.common, &stage)
}
