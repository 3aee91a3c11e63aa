//! The command line of `stage8_indirect`: the options every stage shares, and this
//! chapter's own.

use crate::{Mistake, SAMPLES, Stage8};
use clap::{Args, Parser};
use common::cli::StageCommand;
use common::cli::{self, CommonArgs};

/// Chapter 8, indirect light: Monte Carlo paths through the room (Figures 9 to 12).
///
/// Run with no options to render Figure 11 (100 samples per pixel) to
/// renders/stage8_indirect.png; --samples 1, 10 and 1000 give Figures 9, 10 and 12.
#[derive(Parser)]
#[command(name = "stage8_indirect", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage8_indirect"))))]
#[command(mut_arg("samples", |a| {
    a.help("Paths per pixel, averaged: 1, 10, 100 and 1000 give Figures 9 to 12 [default: 100]")
}))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow rays, bounces, reflected and refracted rays); at 0, rounding decides which points shadow themselves, and the fast engine and --plain then differ")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The chapter's flags, which every later stage keeps.
    #[command(flatten)]
    pub flags: Flags,

    /// Run the chapter's own code (the book's listings), one path at a time,
    /// instead of the fast engine of the book's Appendix A: slower, and the same
    /// pixels
    #[arg(long)]
    pub plain: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, draw N directions with the chapter's sampler about a few
    /// normals and print how many fall in each bin (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    pub check_sampler: Option<u32>,
}

/// Chapter 8's flags, which every later stage keeps: chapter 7's (the offset) and
/// how many paths, with which random numbers.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage7_gamma::Flags,

    /// Paths per pixel, averaged [default: 100]
    #[arg(long, value_name = "N", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub samples: Option<u32>,

    /// Seed of the random numbers: the same seed gives the same image, on any
    /// number of threads
    #[arg(
        long,
        default_value_t = 0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub seed: u64,

    /// End paths at random at diffuse bounces (Russian roulette): faster, unbiased,
    /// noisier
    #[arg(long)]
    pub roulette: bool,
}

impl Flags {
    /// The paths per pixel: `--samples`, or the stage's own number.
    pub fn samples_or(&self, samples: u32) -> u32 {
        self.samples.unwrap_or(samples)
    }
}

impl StageCommand for Options {
    type Stage = Stage8;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage8 {
        Stage8 {
            epsilon: self.flags.epsilon,
            samples: self.flags.samples_or(SAMPLES),
            seed: self.flags.seed,
            roulette: self.flags.roulette,
            plain: self.plain,
            mistake: self.mistake,
        }
    }
}

/// Chapter 8's flags read as the earlier chapters' too (`flags.epsilon`, chapter 4's).
impl std::ops::Deref for Flags {
    type Target = stage7_gamma::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
    }
}
