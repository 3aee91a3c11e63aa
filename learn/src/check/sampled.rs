//! The check of a chapter's sampler (`Check::Sampler`): the learner's binary draws with
//! it (`--check-sampler N`) and prints its counts; the reference's code draws as many
//! here; the chi-square test of `sampler` says whether both follow one density.

use super::{Context, Verdict};
use crate::chapters::Sampled;
use crate::error::Failure;
use crate::learner;
use crate::sampler;

pub(super) fn check(
    context: &Context,
    sampled: &Sampled,
) -> Result<Verdict, Failure> {
    let stage = context.chapter.stage;
    let arguments = vec!["--check-sampler".to_string(), sampled.draws.to_string()];
    let (_, printed) = match learner::run_printing(context.copy, stage, &arguments)?
    {
        Ok(done) => done,
        Err(stopped) => return Ok(Verdict::stopped(stage, &stopped)),
    };
    let reference = (sampled.reference)(sampled.draws);
    let yours = printed
        .lines()
        .filter_map(common::histogram::parse)
        .find(|(name, _)| name == sampled.function)
        .map(|(_, counts)| counts)
        .filter(|counts| counts.len() == reference.len());
    let Some(yours) = yours else {
        return Ok(Verdict {
            passed: false,
            lines: vec![format!(
                "your {stage} --check-sampler printed no counts for {}: {}",
                sampled.function,
                printed.lines().next().unwrap_or("nothing")
            )],
        });
    };
    let fit = sampler::compare(&yours, &reference);
    let same = fit.chi_square == 0.0;
    let mut lines = vec![if same {
        format!(
            "your {}: the same counts as the book's, {} draws about each of {} axes",
            sampled.function,
            sampled.draws,
            reference.len() / common::histogram::BINS
        )
    } else {
        format!(
            "your {}: chi-square {:.1} on {} degrees of freedom against the book's, z = {:.1} (at most {:.0} passes), {} draws about each of {} axes",
            sampled.function,
            fit.chi_square,
            fit.freedom,
            fit.z,
            sampler::MAX_Z,
            sampled.draws,
            reference.len() / common::histogram::BINS
        )
    }];
    if let (false, Some((bin, ratio))) = (fit.passes(), fit.worst) {
        let (how, times) = if ratio > 1.0 {
            ("often", ratio)
        } else {
            ("seldom", 1.0 / ratio)
        };
        lines.push(format!(
            "likely cause: your {} draws directions {} {times:.2} times too {how}: {}",
            sampled.function,
            (sampled.place)(bin),
            sampled.causes
        ));
    }
    Ok(Verdict {
        passed: fit.passes(),
        lines,
    })
}
