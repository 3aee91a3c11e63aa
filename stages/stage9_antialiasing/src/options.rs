//! The command line of `stage9_antialiasing`: the options every stage shares, the
//! chapter's [`Flags`] (chapter 8's and the filter, which every later stage keeps),
//! and this chapter's own.

use clap::{Args, Parser, ValueEnum};
use common::Filter;
use common::cli::{self, CommonArgs, StageCommand};

use crate::magnify::Magnifier;
use crate::pixel::Paths;
use crate::scene::{BOX_WIDTH, SIGMA};
use crate::{Mistake, SAMPLES, Stage9};

/// Chapter 9, anti-aliasing: each path through its own point of the pixel, drawn
/// from a filter.
///
/// Run with no options to render the chapter's figure (a Gaussian filter, 100 paths
/// per pixel) to renders/stage9_antialiasing.png; --filter centre gives chapter 8's
/// Figure 11, bit for bit. This chapter runs its own code (no fast engine).
#[derive(Parser)]
#[command(name = "stage9_antialiasing", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage9_antialiasing"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow rays, bounces, reflected and refracted rays)")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The chapter's flags, which every later stage keeps.
    #[command(flatten)]
    pub flags: Flags,

    /// Draw a part of the image K times larger, each pixel as a K x K block (the
    /// same pixels as the full image): aliasing is too small to see otherwise
    #[arg(long, value_name = "K", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(2..=64))]
    pub magnify: Option<u32>,

    /// The top-left corner of the part --magnify draws, as fractions of the image's
    /// width and height
    #[arg(long, value_name = "X,Y", default_value = "0.5,0.5", value_parser = fractions,
          requires = "magnify")]
    pub magnify_at: (f64, f64),

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, draw N samples with the chapter's samplers and print how
    /// many fall in each bin (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    pub check_sampler: Option<u32>,
}

/// Chapter 9's flags, which every later stage keeps: chapter 8's (the offset and
/// the paths) and the pixel filter.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage8_indirect::Flags,

    /// The pixel filter of the chapter's scene: centre (every path through the
    /// pixel's centre, as in chapter 8), box (spread evenly over the pixel) or
    /// gaussian (sigma 0.5 pixel) [default: the scene's, gaussian]. A --scene file
    /// gives its own
    #[arg(long, value_name = "FILTER", conflicts_with = "scene")]
    pub filter: Option<FilterKind>,
}

impl Flags {
    /// The paths these flags ask for, `samples` per pixel unless `--samples` says
    /// otherwise.
    pub fn paths(&self, samples: u32) -> Paths {
        Paths {
            samples: self.samples_or(samples),
            seed: self.seed,
            epsilon: self.epsilon,
            roulette: self.roulette,
        }
    }

    /// The filter asked for, if any.
    pub fn filter(&self) -> Option<Filter> {
        self.filter.map(FilterKind::filter)
    }
}

/// The filters `--filter` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FilterKind {
    /// Every path through the pixel's centre: chapter 8's pixels
    Centre,
    /// Points spread evenly over the pixel
    Box,
    /// Points spread as a normal distribution of standard deviation 0.5 pixel
    Gaussian,
}

impl FilterKind {
    /// The filter, with the chapter's size.
    pub fn filter(self) -> Filter {
        match self {
            FilterKind::Centre => Filter::Centre,
            FilterKind::Box => Filter::Box { width: BOX_WIDTH },
            FilterKind::Gaussian => Filter::Gaussian { sigma: SIGMA },
        }
    }
}

/// Parses `X,Y`, two numbers from 0 to 1.
fn fractions(text: &str) -> Result<(f64, f64), String> {
    let wrong = || "must be two numbers from 0 to 1, as X,Y".to_string();
    let (x, y) = text.split_once(',').ok_or_else(wrong)?;
    let parse = |s: &str| match s.trim().parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err(wrong()),
    };
    Ok((parse(x)?, parse(y)?))
}

impl StageCommand for Options {
    type Stage = Stage9;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage9 {
        Stage9 {
            paths: self.flags.paths(SAMPLES),
            filter: self.flags.filter(),
            magnifier: self.magnify.map(|factor| Magnifier {
                factor,
                at: self.magnify_at,
            }),
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}

/// Chapter 9's flags read as the earlier chapters' too (`flags.epsilon`, chapter 4's).
impl std::ops::Deref for Flags {
    type Target = stage8_indirect::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
    }
}
