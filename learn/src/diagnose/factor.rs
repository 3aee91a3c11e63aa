//! A constant factor between the learner's linear image and the reference's.

use std::f64::consts::PI;

use common::Image;

use super::Evidence;

/// Factors a mistake in the constants gives, with what each one suggests when yours is that
/// much brighter (and, the other way, darker).
const FACTORS: [(f64, &str, &str, &str); 5] = [
    (
        PI,
        "pi",
        "a missing 1/pi: the diffuse BRDF is albedo / pi",
        "a 1/pi too many (the BRDF's 1/pi applied twice?)",
    ),
    (
        4.0 * PI,
        "4 pi",
        "a missing 1/(4 pi): a point light's power spreads over the sphere of area 4 pi d^2",
        "a 1/(4 pi) too many",
    ),
    (
        4.0 * PI * PI,
        "4 pi^2",
        "both 1/pi (the BRDF) and 1/(4 pi) (the sphere around the light) missing",
        "both 1/pi and 1/(4 pi) applied twice",
    ),
    (
        2.0,
        "2",
        "a factor 2 too many",
        "a factor 2 missing (or a 1/2 too many)",
    ),
    (
        4.0,
        "4",
        "a factor 4 too many",
        "a factor 4 missing (or a 1/4 too many)",
    ),
];

/// The median ratio of yours to the reference over the channels of lit pixels, and the
/// fraction of them within 2 % of it; `None` if there are too few to tell.
pub fn ratio(
    reference: &Image,
    yours: &Image,
    pick: impl Fn(usize) -> bool,
) -> Option<(f64, f64)> {
    let mut ratios: Vec<f64> = Vec::new();
    for (i, (r, y)) in reference.pixels().iter().zip(yours.pixels()).enumerate() {
        if !pick(i) {
            continue;
        }
        for c in 0..3 {
            let (r, y) = (f64::from(r[c]), f64::from(y[c]));
            if r > 1e-4 && y.is_finite() {
                ratios.push(y / r);
            }
        }
    }
    if ratios.len() < 30 {
        return None;
    }
    let middle = ratios.len() / 2;
    let (_, median, _) = ratios.select_nth_unstable_by(middle, f64::total_cmp);
    let median = *median;
    let close = ratios
        .iter()
        .filter(|r| (*r / median - 1.0).abs() < 0.02)
        .count();
    Some((median, close as f64 / ratios.len() as f64))
}

pub(super) fn factor(e: &Evidence) -> Option<String> {
    let linear = e.yours_linear?;
    let (median, consistent) = ratio(e.reference_linear, linear, |_| true)?;
    if consistent < 0.9 {
        return None;
    }
    told(median)
}

/// What a constant ratio `median` of yours to the reference says, if it is not 1.
fn told(median: f64) -> Option<String> {
    if (median - 1.0).abs() < 0.02 || median <= 0.0 {
        return None;
    }
    let (brighter, size) = if median > 1.0 {
        (true, median)
    } else {
        (false, 1.0 / median)
    };
    let how = if brighter { "bright" } else { "dark" };
    for (value, name, more, less) in FACTORS {
        if (size / value - 1.0).abs() < 0.01 {
            let why = if brighter { more } else { less };
            return Some(format!(
                "your image is too {how} by a factor {name} ({value:.3}) everywhere: {why}"
            ));
        }
    }
    Some(if size < 1e3 {
        format!(
            "your image is too {how} by a factor {size:.3} everywhere (a constant: the light's power, or a factor of the shading)"
        )
    } else {
        format!(
            "your image is too {how} by a factor of {size:.2e} everywhere: far more than any constant of the shading; a value that overflows, or a division by a tiny number"
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_factor_is_named_and_a_huge_one_written_in_powers_of_ten() {
        let pi = told(PI).expect("told");
        assert!(pi.contains("too bright by a factor pi (3.142)"), "{pi}");
        let dark = told(1.0 / 1.5).expect("told");
        assert!(
            dark.contains("too dark by a factor 1.500 everywhere"),
            "{dark}"
        );
        let huge = told(5.690_201_339_632_628e33).expect("told");
        assert!(huge.contains("by a factor of 5.69e33 everywhere"), "{huge}");
        assert!(!huge.contains("000000"), "{huge}");
        assert_eq!(told(1.01), None);
    }
}
