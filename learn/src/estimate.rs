//! The likely cause of a Monte Carlo estimate that is off: NaN, too bright or too dark
//! overall, colours that drift, too much noise, or blocks off without an overall bias.

use crate::montecarlo::{BLOCK, Converged, MAX_BIAS, MAX_NOISE, MAX_OUTLYING, Z};

/// The likely causes, most telling first.
pub fn likely_causes(result: &Converged) -> Vec<String> {
    let mut causes = Vec::new();
    if result.nan > 0 {
        causes.push(format!(
            "{} pixels are NaN or infinite: a square root of a negative number, or a division by a zero density",
            result.nan
        ));
    }
    let [r, g, b] = result.ratio;
    let (low, high) = (r.min(g).min(b), r.max(g).max(b));
    if low > 1.0 + MAX_BIAS {
        causes.push(
            "too bright overall: at a diffuse bounce the next ray's light is weighed by the albedo \
             alone (f cos / p = albedo for the density p = cos / pi). A direction drawn with the \
             density cos / pi but divided by the uniform one, 1 / (2 pi), weighs light by cos^2; \
             a weight without the albedo, or a missing 1/pi, make it brighter too"
                .to_string(),
        );
    } else if high < 1.0 - MAX_BIAS {
        causes.push(
            "too dark overall: a 1/pi too many in a bounce's weight (the BRDF's 1/pi cancels the \
             pi of the density cos / pi), paths that stop early, or, with Russian roulette, a \
             weight not divided by the probability of going on"
                .to_string(),
        );
    }
    if high > low * (1.0 + 2.0 * MAX_BIAS) && low > 0.0 {
        causes.push(format!(
            "and the colours drift (red, green, blue: {r:.3}, {g:.3}, {b:.3}): the weight is multiplied by the albedo at each diffuse bounce, once"
        ));
    }
    if result.noise > MAX_NOISE {
        causes.push(format!(
            "yours is {:.1} times as noisy as the reference with as many paths: are the paths of a pixel the same path? Each draws from its own stream, PixelRng::new(seed, x, y, sample)",
            result.noise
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
            "the image is right on average but off in places (rows {top} to {bottom}, columns {left} to {right}): the picture shows where"
        ));
    }
    causes
}
