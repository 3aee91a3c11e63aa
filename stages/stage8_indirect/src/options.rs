//! The command line of `stage8_indirect`: the options every stage shares, and this
//! chapter's own.

use crate::{Mistake, SAMPLES, Stage8};
use clap::Parser;
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};
use stage4_shadows::Offset;

/// Chapter 8, indirect light: Monte Carlo paths through the room (Figures 9 to 12).
///
/// Run with no options to render Figure 11 (100 samples per pixel) to
/// renders/stage8_indirect.png; --samples 1, 10 and 1000 give Figures 9, 10 and 12.
#[derive(Parser)]
#[command(name = "stage8_indirect", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage8_indirect"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow rays, bounces, reflected and refracted rays); at 0, rounding decides which points shadow themselves, and the fast engine and --plain then differ")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// Paths per pixel, averaged: 1, 10, 100 and 1000 give Figures 9 to 12
    #[arg(long, default_value_t = SAMPLES, value_name = "N", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub samples: u32,

    /// Seed of the random numbers: the same seed gives the same image, on any
    /// number of threads
    #[arg(
        long,
        default_value_t = 0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    seed: u64,

    /// End paths at random at diffuse bounces (Russian roulette): faster, unbiased,
    /// noisier
    #[arg(long)]
    pub roulette: bool,

    /// Run the chapter's own code (the book's listings), one path at a time,
    /// instead of the fast engine of the book's Appendix A: slower, and the same
    /// pixels
    #[arg(long)]
    pub plain: bool,

    /// Where rays leaving a surface start.
    #[command(flatten)]
    pub offset: Offset,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, draw N directions with the chapter's sampler about a few
    /// normals and print how many fall in each bin (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    pub check_sampler: Option<u32>,
}

impl StageCommand for Options {
    type Stage = Stage8;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage8 {
        Stage8 {
            epsilon: self.offset.epsilon,
            samples: self.samples,
            seed: self.seed,
            roulette: self.roulette,
            plain: self.plain,
            mistake: self.mistake,
        }
    }
}
