//! The likely cause of a Monte Carlo estimate that is off: NaN, too bright or too dark
//! overall, colours that drift, too much noise, or blocks off without an overall bias, each
//! in the chapter's terms ([`Causes`]).

use crate::chapters::Causes;
use crate::montecarlo::{BLOCK, Converged, MAX_BIAS, MAX_NOISE, MAX_OUTLYING, Z};

/// The likely causes, most telling first, in the terms of `causes`.
pub fn likely_causes(result: &Converged, causes_of: &Causes) -> Vec<String> {
    let mut causes = Vec::new();
    if result.nan > 0 {
        causes.push(format!(
            "{} pixels are NaN or infinite: a square root of a negative number, or a division by a zero density",
            result.nan
        ));
    }
    let [r, g, b] = result.ratio;
    let (low, high) = (r.min(g).min(b), r.max(g).max(b));
    let bias = result.max_bias();
    if low > 1.0 + bias {
        causes.push(format!("too bright overall: {}", causes_of.brighter));
    } else if high < 1.0 - bias {
        causes.push(format!("too dark overall: {}", causes_of.darker));
    }
    if high > low * (1.0 + 2.0 * MAX_BIAS) && low > 0.0 {
        causes.push(format!(
            "and the colours drift (red, green, blue: {r:.3}, {g:.3}, {b:.3}): {}",
            causes_of.drift
        ));
    }
    // An image black all over has no noise to compare.
    if result.noise > MAX_NOISE && high > 1e-3 {
        causes.push(format!(
            "yours is {:.1} times as noisy as the reference with as many paths: {}",
            result.noise, causes_of.noisier
        ));
    }
    let too_many =
        result.outlying as f64 > MAX_OUTLYING * result.blocks.len() as f64;
    if causes.is_empty() && too_many {
        let outlying: Vec<_> = result
            .blocks
            .iter()
            .filter(|b| b.worst().abs() > Z)
            .collect();
        let rows = outlying.iter().map(|b| b.y * BLOCK);
        let columns = outlying.iter().map(|b| b.x * BLOCK);
        let (top, bottom) = (
            rows.clone().min().unwrap_or(0),
            rows.max().unwrap_or(0) + BLOCK - 1,
        );
        let (left, right) = (
            columns.clone().min().unwrap_or(0),
            columns.max().unwrap_or(0) + BLOCK - 1,
        );
        causes.push(format!(
            "the image is right on average but off in places (rows {top} to {bottom}, columns {left} to {right}): {}",
            causes_of.places
        ));
    }
    causes
}
