//! The command line every stage shares.
//!
//! A stage's binary declares its own options beside these (`#[command(flatten)]`)
//! and parses with [`parse`], which turns every usage error into one line on stderr
//! and exit code 2.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::error::ErrorKind;
use clap::{Args, Parser};

use crate::course_scene::CourseScene;
use crate::scene_file::{LoadError, SceneFile};
use crate::stage::Stage;

/// The largest width or height accepted.
pub const MAX_DIMENSION: u32 = 65_536;

/// The largest image accepted, in pixels (8192 x 8192): about 0.8 GB for the image,
/// 1.0 GB with an 8-bit file's display values (see [`crate::output::memory`]).
pub const MAX_PIXELS: u64 = 8192 * 8192;

/// Options of every stage.
#[derive(Args, Clone, Debug, PartialEq)]
pub struct CommonArgs {
    /// Image width in pixels
    #[arg(long, default_value_t = 512, value_name = "PIXELS", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_DIMENSION)))]
    pub width: u32,

    /// Image height in pixels
    #[arg(long, default_value_t = 512, value_name = "PIXELS", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_DIMENSION)))]
    pub height: u32,

    /// Where to write the image: .png or .bmp (8-bit, for a display) or .exr
    /// (linear radiance, 32-bit floats) [default: renders/<stage>.png, with the
    /// options that change the picture in its name]
    #[arg(long, short, value_name = "PATH")]
    pub output: Option<PathBuf>,

    /// Render the scene described in this JSON file instead of the chapter's own
    /// (write one with --describe)
    #[arg(long, value_name = "FILE.json")]
    pub scene: Option<PathBuf>,

    /// Print the scene as JSON and exit without rendering
    #[arg(long)]
    pub describe: bool,

    /// Worker threads [default: one per core]. The image is the same for any number
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = clap::value_parser!(u16).range(1..=1024))]
    pub threads: Option<u16>,

    /// Instead of rendering, call the chapter's functions on N seeded cases each and
    /// print what they return (`cargo learn check` uses it; `common::cases`)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub check_functions: Option<u32>,
}

/// The help of `--output` for stage `name`: where it writes by default, with an
/// example. A stage's options set it with
/// `#[command(mut_arg("output", |a| a.help(cli::output_help(NAME))))]`.
pub fn output_help(name: &str) -> String {
    format!(
        "Where to write the image: .png or .bmp (8-bit, for a display) or .exr \
         (linear radiance, 32-bit floats) [default: renders/{name}.png, with the \
         options that change the picture in its name: renders/{name}-width64.png \
         for --width 64]"
    )
}

/// A stage's whole command line: the options every stage shares, and the stage they
/// set up. The binary of a stage is `common::run::main::<Options>()`; the figures
/// of the book are made by parsing their arguments with the same `Options`.
pub trait StageCommand: Parser {
    /// The stage this command line runs.
    type Stage: Stage;

    /// The options every stage shares.
    fn common(&self) -> &CommonArgs;

    /// The stage, as its own options set it up.
    fn stage(&self) -> Self::Stage;

    /// The stage's scene made of a scene file (`--scene`), its files read from
    /// `folder`: by default what its scene type keeps of the file; chapter 14 builds each mesh's tree here, as
    /// its options ask.
    fn scene_from(
        &self,
        file: SceneFile,
        folder: &Path,
    ) -> Result<<Self::Stage as Stage>::Scene, LoadError> {
        CourseScene::from_file(file, folder)
    }

    /// A line to print after the image is written, if any: how to render the
    /// chapter's figure, when a bare run renders less of it.
    fn note(&self) -> Option<String> {
        None
    }

    /// The chapter's function checks, `count` cases of each function a learner
    /// writes that draws no random number (`--check-functions`, `common::cases`);
    /// none unless the stage has them.
    fn cases(count: u32) -> Vec<crate::cases::Case> {
        let _ = count;
        Vec::new()
    }
}

/// Parses the command line into `P`. `--help` and `--version` print and exit 0 (1
/// if standard output cannot be written, 141 if its reader has gone); any other
/// error prints one line and exits with code 2.
pub fn parse<P: Parser>() -> P {
    parse_from(std::env::args_os())
        .unwrap_or_else(|error| std::process::exit(report(&error)))
}

/// Prints what a parse that gave no options has to say, and returns the exit code.
fn report(error: &clap::Error) -> i32 {
    if error.use_stderr() {
        let mut err = std::io::stderr().lock();
        let _ = writeln!(err, "{}", one_line(error)).and_then(|()| err.flush());
        return 2;
    }
    match error.print().and_then(|()| std::io::stdout().flush()) {
        Ok(()) => 0,
        Err(e) => {
            let failure = crate::run::streams::stdout_failure(&e, "--help");
            if let Some(message) = failure.message() {
                crate::run::streams::error_line(&message);
            }
            i32::from(failure.code())
        }
    }
}

/// Parses `args` (the first is the program's name) into `P`.
pub fn parse_from<P, I, T>(args: I) -> Result<P, clap::Error>
where
    P: Parser,
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    P::try_parse_from(args)
}

/// The first line of a clap error, which names the option and what is wrong with
/// it.
fn one_line(error: &clap::Error) -> String {
    let text = error.render().to_string();
    let mut lines = text.lines();
    let first = lines
        .next()
        .unwrap_or("error: invalid arguments")
        .trim_end();
    // What clap puts under the first line, before the usage: the arguments that
    // are missing, and its tips ("a similar argument exists: '--samples'").
    let mut more = Vec::new();
    let mut tips = Vec::new();
    for line in lines.take_while(|line| !line.starts_with("Usage:")) {
        let line = line.trim();
        if let Some(tip) = line.strip_prefix("tip: ") {
            tips.push(tip.to_string());
        } else if !line.is_empty() && !line.starts_with("For more information") {
            more.push(line.to_string());
        }
    }
    let mut one = first.to_string();
    if !more.is_empty() {
        one = format!(
            "{} {}",
            one.trim_end_matches(':').to_string() + ":",
            more.join(", ")
        );
    }
    if !tips.is_empty() {
        one = format!("{one} (tip: {})", tips.join("; "));
    }
    match error.kind() {
        ErrorKind::UnknownArgument
        | ErrorKind::InvalidSubcommand
        | ErrorKind::MissingRequiredArgument => format!("{one} (see --help)"),
        _ => one,
    }
}

/// The largest offset of a ray leaving a surface (`--epsilon`): the largest
/// coordinate a scene may have. Beyond it, the offset point alone could overflow
/// the arithmetic of a shadow ray.
pub const MAX_OFFSET: f64 = crate::scene_file::limits::MAX_COORDINATE;

/// A value parser for an offset, a finite number from 0 to [`MAX_OFFSET`]:
/// `#[arg(value_parser = cli::offset)]`.
pub fn offset(text: &str) -> Result<f64, String> {
    number_in(text, 0.0, MAX_OFFSET)
}

/// A value parser for a light's power, from 0 to the largest a scene file may give:
/// `#[arg(value_parser = cli::power)]`.
pub fn power(text: &str) -> Result<f64, String> {
    number_in(text, 0.0, crate::scene_file::limits::MAX_POWER)
}

/// A value parser for a length of the scene, a finite number from 0 to the largest
/// coordinate a scene may have (a lamp's radius, a lens's aperture):
/// `#[arg(value_parser = cli::length)]`.
pub fn length(text: &str) -> Result<f64, String> {
    number_in(text, 0.0, crate::scene_file::limits::MAX_COORDINATE)
}

/// A value parser for a distance that must not be 0, from the shortest a camera
/// allows to the largest coordinate (a focus distance):
/// `#[arg(value_parser = cli::distance)]`.
pub fn distance(text: &str) -> Result<f64, String> {
    number_in(
        text,
        crate::scene_file::limits::MIN_CAMERA_LENGTH,
        crate::scene_file::limits::MAX_COORDINATE,
    )
}

fn number_in(text: &str, low: f64, high: f64) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() && (low..=high).contains(&value) => {
            Ok(value)
        }
        _ => Err(format!("must be a finite number from {low} to {high:e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Parser, Debug)]
    #[command(name = "stage_test")]
    struct Cli {
        #[command(flatten)]
        common: CommonArgs,
        #[arg(long, default_value_t = 1e-4, allow_negative_numbers = true, value_parser = offset)]
        epsilon: f64,
    }

    fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
        parse_from(std::iter::once("stage_test").chain(args.iter().copied()))
    }

    #[test]
    fn the_defaults_make_the_chapter_figure() {
        let cli = parse(&[]).unwrap();
        assert_eq!((cli.common.width, cli.common.height), (512, 512));
        assert_eq!(cli.common.output, None);
        assert!(!cli.common.describe);
        assert_eq!(cli.epsilon, 1e-4);
    }

    #[test]
    fn every_usage_error_is_one_line_naming_the_option() {
        for (args, option) in [
            (&["--width", "0"][..], "--width"),
            (&["--height", "-3"][..], "--height"),
            (&["--width", "70000"][..], "--width"),
            (&["--threads", "0"][..], "--threads"),
            (&["--epsilon", "-1"][..], "--epsilon"),
            (&["--epsilon", "nan"][..], "--epsilon"),
            (&["--epsilon", "inf"][..], "--epsilon"),
            (&["--bogus"][..], "--bogus"),
        ] {
            let error = parse(args).unwrap_err();
            let line = one_line(&error);
            assert!(!line.contains('\n'), "{args:?}: {line}");
            assert!(line.starts_with("error: "), "{args:?}: {line}");
            assert!(line.contains(option), "{args:?}: {line}");
        }
    }

    #[test]
    fn a_tip_and_the_missing_arguments_stay_on_the_one_line() {
        let line = one_line(&parse(&["--epsilo", "1"]).unwrap_err());
        assert!(!line.contains('\n'), "{line}");
        assert!(
            line.contains("tip: a similar argument exists: '--epsilon'"),
            "{line}"
        );
        #[derive(Parser, Debug)]
        #[command(name = "needs")]
        struct Needs {
            #[arg(long)]
            book: String,
        }
        let error = parse_from::<Needs, _, _>(["needs"]).unwrap_err();
        let line = one_line(&error);
        assert!(!line.contains('\n'), "{line}");
        assert!(line.contains("--book <BOOK>"), "{line}");
    }

    #[test]
    fn help_is_not_an_error() {
        let error = parse(&["--help"]).unwrap_err();
        assert!(!error.use_stderr());
    }
}
