//! `cargo learn`: write the course's chapters yourself, and check them against the book.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use learn::chapters::CHAPTERS;
use learn::check::{self, Request};
use learn::copy::{self, LearnerCopy};
use learn::error::{Failure, code};
use learn::listing;
use learn::lookup::{self, place, unique_name};
use learn::repository::Repository;
use learn::shown::shown;

/// Write each chapter's code yourself and find out whether it is right.
///
/// `new` makes your copy of the course for a chapter, its functions todo!(); `check` builds
/// your stage, renders the chapter's figures with it and compares them with the book's;
/// `hint` and `solution` show one function at a time; `next` adds the next chapter to your
/// copy, keeping your answers. Without a FOLDER, a command uses the copy the current folder
/// is in, or else the repository's `learner/`.
///
/// A session: `cargo learn new 1`, write the functions it lists, `cargo learn check` until it
/// agrees, then `cargo learn next`. The book's page "Learn by doing" says more.
#[derive(Parser)]
#[command(
    name = "learn",
    bin_name = "cargo learn",
    version,
    after_help = "Exit codes: 0 done (for check: every figure agrees); 1 check: a figure differs, or your stage stopped; 2 a bad command line or input; 3 your copy does not compile; 4 a file could not be read or written, or cargo failed; 130, 143, 129 stopped by Ctrl-C, SIGTERM or SIGHUP (your stage with it)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Make your copy of the course for chapter N: the reference's chapters 1 to N-1, and
    /// chapter N's functions todo!()
    New {
        /// The chapter to write
        chapter: u32,
        /// Where to make the copy, a new or empty folder [default: learner/ in the repository]
        folder: Option<PathBuf>,
    },
    /// Add the next chapter to your copy, its functions todo!(), keeping your answers
    Next {
        /// Your copy
        folder: Option<PathBuf>,
        /// Move on even though the current chapter's check has not passed
        #[arg(long)]
        anyway: bool,
    },
    /// Build your stage, render the chapter's figures with it and compare them with the
    /// reference; say what differs and where, and write a picture of it
    Check {
        /// Your copy
        folder: Option<PathBuf>,
        /// Check this chapter of your copy instead of the one you are writing
        #[arg(long, short)]
        chapter: Option<u32>,
        /// Render at SIZE x SIZE pixels [default: 512; 128 for Monte Carlo]
        #[arg(long, value_name = "SIZE")]
        size: Option<u32>,
    },
    /// Check again each time a source file of your copy is saved: the screen cleared,
    /// the verdict on top (Ctrl-C to stop)
    Watch {
        /// Your copy
        folder: Option<PathBuf>,
        /// Render at SIZE x SIZE pixels [default: 512; 128 for Monte Carlo]
        #[arg(long, value_name = "SIZE")]
        size: Option<u32>,
        /// Stop after this many checks
        #[arg(long, value_name = "N", hide = true)]
        rounds: Option<u32>,
    },
    /// Say what a function must do and where the book explains it
    Hint {
        /// The function: `light_visible`, `Sphere::intersect`, `stage4_shadows::radiance`
        function: String,
        /// The chapter, for a name several chapters have [default: your copy's]
        #[arg(long, short)]
        chapter: Option<u32>,
        /// Your copy, whose chapter picks among several functions of that name
        #[arg(long, value_name = "FOLDER")]
        copy: Option<PathBuf>,
    },
    /// Print the reference's version of a function
    Solution {
        /// The function: `light_visible`, `Sphere::intersect`, `stage4_shadows::radiance`
        function: String,
        /// The chapter, for a name several chapters have [default: your copy's]
        #[arg(long, short)]
        chapter: Option<u32>,
        /// Your copy
        #[arg(long, value_name = "FOLDER")]
        copy: Option<PathBuf>,
        /// Put the reference's body into your copy (yours is kept in replaced/NAME.N.rs)
        #[arg(long)]
        apply: bool,
    },
    /// Print chapter N's step: each file of its stage against the same file of the nearest
    /// earlier stage that has it, as a unified diff
    Diff {
        /// The chapter
        chapter: u32,
    },
    /// List the chapters and the functions each has you write (with a copy: which are done)
    List {
        /// Your copy
        folder: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let cli: Cli = common::cli::parse();
    learn::interrupt::watch();
    let repository = Repository::here();
    let mut out = std::io::stdout();
    match run(&repository, cli.command, &mut out) {
        Ok(true) => ExitCode::from(code::OK),
        Ok(false) => ExitCode::from(code::DIFFERS),
        Err(failure) => {
            let _ = out.flush();
            eprintln!("error: {failure}");
            ExitCode::from(failure.code)
        }
    }
}

fn run(
    repository: &Repository,
    command: Command,
    out: &mut dyn Write,
) -> Result<bool, Failure> {
    match command {
        Command::New { chapter, folder } => {
            let chapter = lookup::chapter(chapter)?;
            let root = folder.unwrap_or_else(|| repository.default_copy());
            let copy = copy::create(repository, &root, chapter)?;
            let before = match chapter.number {
                1 => String::new(),
                2 => " Chapter 1 is the reference's.".to_string(),
                n => format!(" Chapters 1 to {} are the reference's.", n - 1),
            };
            say(
                out,
                &format!(
                    "Made your copy for chapter {} ({}) in {}.{before}",
                    chapter.number,
                    chapter.title,
                    shown(&copy.root)
                ),
            );
            todo_list(out, repository, &copy)?;
            Ok(true)
        }
        Command::Next { folder, anyway } => {
            let copy = LearnerCopy::find(folder.as_deref(), repository)?;
            let current = copy.record.chapter;
            let passed = copy.passed(current)?;
            if passed != copy::Passed::Yes && !anyway {
                let when = match passed {
                    copy::Passed::BeforeAChange => {
                        "has not passed since your last change"
                    }
                    _ => "has not passed yet",
                };
                return Err(Failure::usage(format!(
                    "chapter {current}'s check {when}: run `cargo learn check`, or \
                     `cargo learn next --anyway` to move on all the same"
                )));
            }
            let left = copy.unwritten(copy.chapter())?;
            let (next, edited) = copy::next(repository, &copy)?;
            let chapter = next.chapter();
            say(
                out,
                &format!(
                    "Added chapter {} ({}) to {}; your answers are kept.",
                    chapter.number,
                    chapter.title,
                    shown(&next.root)
                ),
            );
            for function in edited {
                say(
                    out,
                    &format!(
                        "Kept your own {} in {}, which you had changed: it is not \
                         todo!() for you to write again. `cargo learn solution {} \
                         --apply` puts the reference's in (keeping yours in replaced/).",
                        function.name,
                        function.file,
                        unique_name(chapter, function)
                    ),
                );
            }
            if !left.is_empty() {
                let names: Vec<String> =
                    left.iter().map(|f| f.name.to_string()).collect();
                say(
                    out,
                    &format!(
                        "Note: chapter {} still has todo!() bodies: {}.",
                        copy.record.chapter,
                        names.join(", ")
                    ),
                );
            }
            todo_list(out, repository, &next)?;
            Ok(true)
        }
        Command::Check {
            folder,
            chapter,
            size,
        } => {
            let copy = LearnerCopy::find(folder.as_deref(), repository)?;
            check::run(repository, &copy, Request { chapter, size }, out)
        }
        Command::Watch {
            folder,
            size,
            rounds,
        } => {
            let copy = LearnerCopy::find(folder.as_deref(), repository)?;
            let request = Request {
                chapter: None,
                size,
            };
            learn::watch::watch(repository, &copy, request, rounds, out)?;
            Ok(true)
        }
        Command::Hint {
            function,
            chapter,
            copy,
        } => {
            let preferred = copy_chapter(copy.as_deref(), repository);
            let (chapter, function) =
                lookup::function(&function, chapter, preferred)?;
            let _ =
                write!(out, "{}", listing::hint(repository, chapter, function)?);
            Ok(true)
        }
        Command::Solution {
            function,
            chapter,
            copy,
            apply,
        } => {
            let preferred = copy_chapter(copy.as_deref(), repository);
            let (chapter, function) =
                lookup::function(&function, chapter, preferred)?;
            if !apply {
                let _ = write!(
                    out,
                    "{}",
                    listing::solution(repository, chapter, function)?
                );
                return Ok(true);
            }
            let learner = LearnerCopy::find(copy.as_deref(), repository)?;
            let applied = listing::apply(repository, &learner, chapter, function)?;
            let file = shown(&learner.path(function.file));
            let words = match applied {
                listing::Applied::AlreadyThere => {
                    format!("{file} already has the reference's {}.", function.name)
                }
                listing::Applied::OverTodo => {
                    format!("Put the reference's {} into {file}.", function.name)
                }
                listing::Applied::Kept(kept) => format!(
                    "Put the reference's {} into {file}; yours is kept in {}.",
                    function.name,
                    shown(&kept)
                ),
            };
            say(out, &words);
            Ok(true)
        }
        Command::Diff { chapter } => {
            let chapter = lookup::chapter(chapter)?;
            let _ = write!(out, "{}", learn::diff::diff(repository, chapter)?);
            Ok(true)
        }
        Command::List { folder } => {
            let copy = match &folder {
                Some(root) => Some(LearnerCopy::open(root)?),
                None => LearnerCopy::find(None, repository).ok(),
            };
            list(out, copy.as_ref())?;
            Ok(true)
        }
    }
}

fn say(out: &mut dyn Write, text: &str) {
    let _ = writeln!(out, "{text}");
}

/// The chapter of the copy named, or of the copy found, if any.
fn copy_chapter(named: Option<&Path>, repository: &Repository) -> Option<u32> {
    LearnerCopy::find(named, repository)
        .ok()
        .map(|c| c.record.chapter)
}

fn todo_list(
    out: &mut dyn Write,
    repository: &Repository,
    copy: &LearnerCopy,
) -> Result<(), Failure> {
    let chapter = copy.chapter();
    say(out, "Write these functions, each todo!() for now:");
    let width = chapter
        .functions
        .iter()
        .map(|f| f.name.len())
        .max()
        .unwrap_or(0);
    for function in chapter.functions {
        say(
            out,
            &format!(
                "  {:width$}  {}  ({})",
                function.name,
                function.file,
                place(chapter, function)
            ),
        );
    }
    let default = std::path::absolute(copy::default_root(repository)).ok();
    let folder = match shown(&copy.root).as_str() {
        _ if std::path::absolute(&copy.root).ok() == default => String::new(),
        "." => String::new(),
        other => format!(" {other}"),
    };
    say(out, &format!("Then: cargo learn check{folder}"));
    Ok(())
}

fn list(out: &mut dyn Write, copy: Option<&LearnerCopy>) -> Result<(), Failure> {
    if let Some(copy) = copy {
        say(
            out,
            &format!(
                "Your copy in {} is at chapter {}.",
                shown(&copy.root),
                copy.record.chapter
            ),
        );
    }
    for chapter in CHAPTERS.iter() {
        say(
            out,
            &format!(
                "\nChapter {}: {} ({})",
                chapter.number, chapter.title, chapter.stage
            ),
        );
        let reached = copy.filter(|c| c.record.chapter >= chapter.number);
        let todo = match reached {
            Some(copy) => Some(copy.unwritten(chapter)?),
            None => None,
        };
        for function in chapter.functions {
            let state = match &todo {
                Some(todo) if todo.contains(&function) => "  [todo]",
                Some(_) => "  [written]",
                None => "",
            };
            say(
                out,
                &format!(
                    "  {}  in {}{state}",
                    unique_name(chapter, function),
                    function.file
                ),
            );
        }
    }
    Ok(())
}
