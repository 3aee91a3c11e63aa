//! A sampler of the learner's against the book's, by their counts in the same bins
//! (`common::histogram`): a two-sample chi-square test, as research renderers test
//! their sampling routines. A sampler that draws from the right region with the wrong
//! density fails it plainly; one written differently but with the right density
//! passes (its counts differ only by noise).

/// How many standard deviations of the chi-square statistic (after the
/// Wilson-Hilferty transformation) fail a sampler: 5, a chance of about 3e-7 that a
/// right one fails.
pub const MAX_Z: f64 = 5.0;

/// The test of two histograms of as many draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The chi-square statistic.
    pub chi_square: f64,
    /// Its degrees of freedom: the bins that hold a draw, less one.
    pub freedom: usize,
    /// The statistic as a standard normal deviate (Wilson-Hilferty).
    pub z: f64,
    /// The bin where yours is furthest from the reference, with the ratio of the
    /// counts there (yours over the reference's), among bins with enough draws.
    pub worst: Option<(usize, f64)>,
}

impl Fit {
    /// Whether the two could be draws of one density.
    pub fn passes(&self) -> bool {
        self.z <= MAX_Z
    }
}

/// The chi-square test of `yours` against `reference`, two histograms of the same
/// number of draws.
pub fn compare(yours: &[u64], reference: &[u64]) -> Fit {
    let mut chi_square = 0.0;
    let mut bins = 0;
    let mut worst: Option<(usize, f64)> = None;
    for (i, (&a, &b)) in yours.iter().zip(reference).enumerate() {
        let (a, b) = (a as f64, b as f64);
        if a + b == 0.0 {
            continue;
        }
        bins += 1;
        chi_square += (a - b) * (a - b) / (a + b);
        if a + b >= 200.0 {
            let ratio = (a + 0.5) / (b + 0.5);
            let far = |r: f64| r.max(1.0 / r);
            if worst.is_none_or(|(_, w)| far(ratio) > far(w)) {
                worst = Some((i, ratio));
            }
        }
    }
    let freedom = bins.max(2) - 1;
    let k = freedom as f64;
    let z = (libm::cbrt(chi_square / k) - (1.0 - 2.0 / (9.0 * k)))
        / (2.0 / (9.0 * k)).sqrt();
    Fit {
        chi_square,
        freedom,
        z,
        worst,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::histogram::cosine_bands;

    #[test]
    fn noise_passes_and_a_wrong_density_fails() {
        let reference: Vec<u64> = (0..64).map(|_| 1000).collect();
        let noisy: Vec<u64> = (0..64).map(|i| 1000 + (i % 5) * 10 - 20).collect();
        assert!(
            compare(&noisy, &reference).passes(),
            "{:?}",
            compare(&noisy, &reference)
        );
        let mut wrong = reference.clone();
        for (i, count) in wrong.iter_mut().enumerate() {
            *count = if i < 32 { 1200 } else { 800 };
        }
        let fit = compare(&wrong, &reference);
        assert!(!fit.passes() && fit.z > 20.0, "{fit:?}");
        assert_eq!(compare(&reference, &reference).chi_square, 0.0);
        assert!(
            (cosine_bands(0).0).abs() < 1e-12
                && (cosine_bands(7).1 - 90.0).abs() < 1e-9
        );
    }
}
