//! The filters' offsets have the distributions they claim: the box's is uniform
//! over its square, the Gaussian's (Box-Muller) normal with the right standard
//! deviation along each axis, its two coordinates independent. Each statistic is
//! checked to five standard errors, each histogram by a chi-square far beyond its
//! usual range, for 200 000 draws.

use common::Filter;
use stage9_antialiasing::{filter_offset, filter_weight, pixel_point};

const DRAWS: u32 = 200_000;

fn draws(filter: &Filter) -> Vec<(f64, f64)> {
    let mut rng = stage9_antialiasing::camera_stream(5, 6, 7, 8);
    (0..DRAWS)
        .map(|_| filter_offset(filter, &mut rng))
        .collect()
}

/// The mean of `f` over the draws and its standard error.
fn mean_of(draws: &[(f64, f64)], f: impl Fn((f64, f64)) -> f64) -> (f64, f64) {
    let n = draws.len() as f64;
    let values: Vec<f64> = draws.iter().map(|&d| f(d)).collect();
    let mean = values.iter().sum::<f64>() / n;
    let variance =
        values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt())
}

fn assert_mean(
    draws: &[(f64, f64)],
    what: &str,
    expected: f64,
    f: impl Fn((f64, f64)) -> f64,
) {
    let (mean, standard_error) = mean_of(draws, f);
    assert!(
        (mean - expected).abs() < 5.0 * standard_error,
        "{what}: {mean} against {expected} (standard error {standard_error})"
    );
}

/// The chi-square statistic of `counts` against equal expected counts.
fn chi_square(counts: &[u32]) -> f64 {
    let expected = f64::from(counts.iter().sum::<u32>()) / counts.len() as f64;
    counts
        .iter()
        .map(|&c| (f64::from(c) - expected) * (f64::from(c) - expected) / expected)
        .sum()
}

/// A bound the chi-square of `bins` equal bins exceeds with a probability far below
/// one in a million: its mean plus eight of its standard deviations.
fn chi_square_bound(bins: usize) -> f64 {
    let dof = (bins - 1) as f64;
    dof + 8.0 * (2.0 * dof).sqrt()
}

#[test]
fn the_box_spreads_points_evenly_over_its_square() {
    let width = 1.0;
    let draws = draws(&Filter::Box { width });
    let mut grid = vec![0u32; 100];
    for &(dx, dy) in &draws {
        assert!((-0.5..0.5).contains(&dx) && (-0.5..0.5).contains(&dy));
        let cell = |d: f64| ((d + 0.5) * 10.0) as usize;
        grid[cell(dy) * 10 + cell(dx)] += 1;
    }
    let chi2 = chi_square(&grid);
    assert!(
        chi2 < chi_square_bound(100),
        "chi-square {chi2} over 100 cells"
    );
    assert_mean(&draws, "mean x", 0.0, |(x, _)| x);
    assert_mean(&draws, "mean y", 0.0, |(_, y)| y);
    assert_mean(&draws, "variance x", width * width / 12.0, |(x, _)| x * x);
}

#[test]
fn the_box_of_another_width_scales_its_square() {
    for &(dx, dy) in &draws(&Filter::Box { width: 3.0 }) {
        assert!((-1.5..1.5).contains(&dx) && (-1.5..1.5).contains(&dy));
    }
}

#[test]
fn the_gaussian_is_normal_along_each_axis_with_independent_coordinates() {
    let sigma = 0.5;
    let s2 = sigma * sigma;
    let draws = draws(&Filter::Gaussian { sigma });
    assert_mean(&draws, "mean x", 0.0, |(x, _)| x);
    assert_mean(&draws, "mean y", 0.0, |(_, y)| y);
    assert_mean(&draws, "variance x", s2, |(x, _)| x * x);
    assert_mean(&draws, "variance y", s2, |(_, y)| y * y);
    // A normal distribution's fourth moment is 3 sigma^4; a uniform one of the same
    // variance would have 1.8 sigma^4.
    assert_mean(&draws, "fourth moment x", 3.0 * s2 * s2, |(x, _)| {
        x * x * x * x
    });
    assert_mean(&draws, "covariance", 0.0, |(x, y)| x * y);
    assert_mean(&draws, "E[x^2 y^2]", s2 * s2, |(x, y)| x * x * y * y);
}

#[test]
fn the_gaussian_distances_and_angles_follow_box_muller() {
    // r^2 / (2 sigma^2) is exponential of mean 1: P(r^2 / (2 sigma^2) < q) = 1 -
    // exp(-q), so the ten bins split at -ln(1 - k / 10) hold a tenth of the draws
    // each; the angle is uniform.
    let sigma = 0.5;
    let draws = draws(&Filter::Gaussian { sigma });
    let (mut radial, mut angular) = (vec![0u32; 10], vec![0u32; 16]);
    for &(dx, dy) in &draws {
        let q = (dx * dx + dy * dy) / (2.0 * sigma * sigma);
        let decile = (1.0 - libm::exp(-q)) * 10.0;
        radial[(decile as usize).min(9)] += 1;
        let turn = libm::atan2(dy, dx) / std::f64::consts::TAU + 0.5;
        angular[((turn * 16.0) as usize).min(15)] += 1;
    }
    for (what, counts) in [("distance", &radial), ("angle", &angular)] {
        let chi2 = chi_square(counts);
        assert!(
            chi2 < chi_square_bound(counts.len()),
            "{what}: chi-square {chi2}"
        );
    }
}

#[test]
fn the_centre_draws_nothing_and_a_pixel_point_lies_around_its_centre() {
    let mut rng = stage9_antialiasing::camera_stream(1, 2, 3, 4);
    let before = rng.clone().uniform();
    assert_eq!(filter_offset(&Filter::Centre, &mut rng), (0.0, 0.0));
    assert_eq!(rng.uniform(), before, "the centre drew a number");
    assert_eq!(pixel_point(&Filter::Centre, 7, 9, &mut rng), (7.5, 9.5));
    let filter = Filter::Box { width: 1.0 };
    for _ in 0..1000 {
        let (u, v) = pixel_point(&filter, 7, 9, &mut rng);
        assert!(
            (7.0..8.0).contains(&u) && (9.0..10.0).contains(&v),
            "{u}, {v}"
        );
    }
}

#[test]
fn weighting_gaussian_samples_by_the_gaussian_halves_their_mean() {
    // The mistake of the chapter: E[exp(-r^2 / (2 sigma^2))] over the Gaussian's
    // own points is E[exp(-q)] for q exponential of mean 1, which is 1/2.
    let filter = Filter::Gaussian { sigma: 0.5 };
    let draws = draws(&filter);
    assert_mean(&draws, "mean weight", 0.5, |d| filter_weight(&filter, d));
}
