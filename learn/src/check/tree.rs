//! The check of chapter 14's tree against testing every triangle (`Check::Tree`): the
//! learner's binary asks random rays of both (`--check-tree N`) and says where they
//! disagree. A right tree gives the same hits to the bit, so no disagreement is
//! allowed: a tree that stops early, or misses a branch, is told here with the ray
//! that shows it, even where the image of a small render would not show it.

use super::{Context, Verdict};
use crate::error::Failure;
use crate::learner;

/// Runs the learner's stage with `arguments` and `--check-tree rays`.
pub(super) fn check(
    context: &Context,
    arguments: &str,
    rays: u32,
) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let mut all: Vec<String> =
        arguments.split_whitespace().map(String::from).collect();
    all.extend(["--check-tree".to_string(), rays.to_string()]);
    let (code, printed) = match learner::run_printing(context.copy, stage, &all)? {
        Ok(done) => done,
        Err(stopped) => return Ok(Verdict::stopped(stage, &stopped)),
    };
    let mut lines: Vec<String> = printed.lines().map(String::from).collect();
    let passed = code == 0;
    if !passed {
        lines.push(
            "likely cause: the walk must visit every box the ray enters before the nearest hit so far, and keep the nearest of all the triangles it tests (a tree that stops at its first hit, or skips the far child, misses nearer triangles)".to_string(),
        );
    }
    Ok(Verdict { passed, lines })
}
