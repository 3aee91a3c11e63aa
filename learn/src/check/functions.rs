//! The check of a chapter's deterministic functions (`Check::Functions`): the learner's
//! binary calls them on seeded cases (`--check-functions N`) and prints what they
//! return; the book's code does the same here, and the two must agree case by case,
//! to within rounding (a relative 1e-9: the same formula written otherwise rounds
//! otherwise), and in having an answer at all.

use super::{Context, Verdict};
use crate::chapters::Called;
use crate::error::Failure;
use crate::learner;

/// How far two numbers of a case may be apart, relative to the larger of 1 and the
/// book's.
pub const TOLERANCE: f64 = 1e-9;

/// Whether two printed answers agree: the same words, and numbers within
/// [`TOLERANCE`].
fn agree(yours: &str, books: &str) -> bool {
    let (a, b): (Vec<&str>, Vec<&str>) = (
        yours.split_whitespace().collect(),
        books.split_whitespace().collect(),
    );
    a.len() == b.len()
        && a.iter().zip(&b).all(|(x, y)| {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(x), Ok(y)) => (x - y).abs() <= TOLERANCE * y.abs().max(1.0),
                _ => x == y,
            }
        })
}

pub(super) fn check(
    context: &Context,
    called: &Called,
) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let arguments = vec!["--check-functions".to_string(), called.count.to_string()];
    let (_, printed) = match learner::run_printing(context.copy, stage, &arguments)?
    {
        Ok(done) => done,
        Err(stopped) => return Ok(Verdict::stopped(stage, &stopped)),
    };
    let books = (called.reference)(called.count);
    let yours: Vec<&str> = printed.lines().collect();
    let mut lines = Vec::new();
    let mut passed = true;
    for &(function, causes) in called.functions {
        let of_it: Vec<usize> = (0..books.len())
            .filter(|&k| books[k].function == function)
            .collect();
        let wrong: Vec<usize> = of_it
            .iter()
            .copied()
            .filter(|&k| {
                yours
                    .get(k)
                    .is_none_or(|line| !agree(line, &books[k].line(k)))
            })
            .collect();
        let Some(&k) = wrong.first() else {
            lines.push(format!("{function}: all {} cases agree", of_it.len()));
            continue;
        };
        passed = false;
        let unwritten = |k: &usize| {
            yours
                .get(*k)
                .is_some_and(|line| line.contains(" panicked: not yet implemented"))
        };
        if wrong.len() == of_it.len() && wrong.iter().all(unwritten) {
            lines.push(format!(
                "{function}: still todo!() (all {} cases)",
                of_it.len()
            ));
            continue;
        }
        let answer = |line: &str| {
            let words: Vec<&str> = line.split_whitespace().skip(2).collect();
            match words.as_slice() {
                ["none"] => "nothing (None)".to_string(),
                [] => "no answer".to_string(),
                numbers => format!("({})", numbers.join(", ")),
            }
        };
        lines.push(format!(
            "{function}: {} of {} cases differ from the book's (to a relative {TOLERANCE:e})",
            wrong.len(),
            of_it.len()
        ));
        let yours = yours.get(k).copied().unwrap_or("");
        let did = match yours.split_once(" panicked: ") {
            Some((_, message)) => format!("panicked ({message})"),
            None => format!("returned {}", answer(yours)),
        };
        lines.push(format!(
            "likely cause: your {function} {did} for {}; the book's gives {}: {causes}",
            books[k].inputs,
            answer(&books[k].line(k)),
        ));
    }
    Ok(Verdict { passed, lines })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_agrees_and_a_missing_answer_does_not() {
        assert!(agree(
            "refract 3 0.5 -0.25 1",
            "refract 3 0.5000000000001 -0.25 1"
        ));
        assert!(!agree("refract 3 0.5 -0.25 1", "refract 3 0.51 -0.25 1"));
        assert!(!agree("refract 3 NaN NaN NaN", "refract 3 none"));
        assert!(agree("refract 3 none", "refract 3 none"));
    }
}
