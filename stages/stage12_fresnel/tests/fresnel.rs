//! The Fresnel equations against what is known of them: the reflectance at normal
//! incidence, Brewster's angle, total reflection past the critical angle, the same
//! reflectance from either side of a surface; glass that follows the reflected ray
//! as often as the equations say; and Schlick's approximation, and how far off it
//! is for the course's glass.

use common::random::PixelRng;
use common::{DVec3, Hit, Material, Ray};
use stage12_fresnel::{fresnel, fresnel_glass, schlick};

fn cos_of(degrees: f64) -> f64 {
    libm::cos(degrees.to_radians())
}

fn degrees(radians: f64) -> f64 {
    radians.to_degrees()
}

const INDICES: [f64; 4] = [1.3, 1.5, 2.4, 1.0001];

#[test]
fn head_on_the_reflectance_is_the_square_of_n_minus_1_over_n_plus_1() {
    for n in INDICES {
        let expected = ((n - 1.0) / (n + 1.0)) * ((n - 1.0) / (n + 1.0));
        for eta in [1.0 / n, n] {
            let r = fresnel(1.0, eta);
            assert!(
                (r.s - expected).abs() < 1e-15 && (r.p - expected).abs() < 1e-15
            );
            assert!((r.unpolarised() - expected).abs() < 1e-15, "n = {n}");
        }
    }
    let r0 = fresnel(1.0, 1.0 / 1.3).unpolarised();
    assert!((r0 - 0.017013).abs() < 1e-6, "R(0) = {r0} for n = 1.3");
}

#[test]
fn at_brewsters_angle_no_light_polarised_along_the_plane_is_reflected() {
    // tan(theta_B) = n2 / n1, from either side.
    for n in INDICES {
        for (eta, brewster) in [(1.0 / n, libm::atan(n)), (n, libm::atan(1.0 / n))]
        {
            let r = fresnel(libm::cos(brewster), eta);
            assert!(r.p < 1e-28, "n = {n}, eta = {eta}: p = {}", r.p);
            assert!(
                r.s > 1e6 * r.p,
                "the other polarisation is reflected: {}",
                r.s
            );
            for off in [-0.01, 0.01] {
                assert!(fresnel(libm::cos(brewster + off), eta).p > r.p);
            }
        }
    }
    let brewster = degrees(libm::atan(1.3));
    assert!((brewster - 52.43).abs() < 0.01, "{brewster}");
}

#[test]
fn past_the_critical_angle_everything_is_reflected() {
    for n in INDICES {
        let critical = degrees(libm::asin(1.0 / n));
        for step in 1..100 {
            let beyond = critical + (90.0 - critical) * f64::from(step) / 100.0;
            assert_eq!(
                fresnel(cos_of(beyond), n).unpolarised(),
                1.0,
                "n = {n} at {beyond}"
            );
        }
        let before = fresnel(cos_of(critical - 1e-3), n).unpolarised();
        assert!(before < 1.0, "n = {n}: {before} before the critical angle");
        // And it gets there continuously: R tends to 1 at the critical angle.
        let close = fresnel(cos_of(critical - 1e-7), n).unpolarised();
        assert!(
            close > 0.99,
            "n = {n}: {close} just before the critical angle"
        );
    }
    let critical = degrees(libm::asin(1.0 / 1.3));
    assert!((critical - 50.28).abs() < 0.01, "{critical}");
}

#[test]
fn a_surface_reflects_as_much_from_either_side() {
    // Light crossing at theta_i one way and at theta_t the other way is reflected
    // alike.
    for n in INDICES {
        for step in 0..90 {
            let cos_i = cos_of(f64::from(step));
            let sin_t = (1.0 - cos_i * cos_i).sqrt() / n;
            let cos_t = (1.0 - sin_t * sin_t).sqrt();
            let (outside, inside) = (fresnel(cos_i, 1.0 / n), fresnel(cos_t, n));
            assert!((outside.s - inside.s).abs() < 1e-12, "n = {n} at {step}");
            assert!((outside.p - inside.p).abs() < 1e-12, "n = {n} at {step}");
        }
    }
}

#[test]
fn at_grazing_incidence_everything_is_reflected_and_nothing_is_nan() {
    for n in INDICES {
        for eta in [1.0 / n, n, 1.0] {
            for cos in [0.0, 1e-300, 1e-17, 1e-9] {
                let r = fresnel(cos, eta).unpolarised();
                assert!(r.is_finite() && (0.0..=1.0).contains(&r), "{r}");
            }
            assert!((fresnel(0.0, eta).unpolarised() - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn glass_follows_the_reflected_ray_as_often_as_fresnel_says() {
    let glass = Material::Glass { ior: 1.3 };
    let n = 200_000;
    for (degrees, outside) in [
        (0.0, true),
        (60.0, true),
        (85.0, true),
        (40.0, false),
        (60.0, false),
    ] {
        let (sin, cos) = libm::sincos(f64::to_radians(degrees));
        let ray = Ray::new(DVec3::new(0.0, 1.0, 0.0), DVec3::new(sin, -cos, 0.0));
        let hit = Hit {
            t: 1.0,
            point: DVec3::ZERO,
            normal: DVec3::Y,
            outside,
            material: &glass,
            name: "glass",
            index: 0,
        };
        let eta = if outside { 1.0 / 1.3 } else { 1.3 };
        let expected = fresnel(cos, eta).unpolarised();
        let mut rng = PixelRng::new(3, 1, 4, 1);
        let reflected = (0..n)
            .filter(|_| {
                fresnel_glass(&ray, &hit, 1.3, 1e-4, &mut rng).direction.y > 0.0
            })
            .count();
        let fraction = reflected as f64 / f64::from(n);
        let standard_error = (expected * (1.0 - expected) / f64::from(n)).sqrt();
        assert!(
            (fraction - expected).abs() <= 5.0 * standard_error + 1e-12,
            "{degrees} degrees, outside {outside}: {fraction} reflected, expected {expected}"
        );
    }
}

/// The largest error of Schlick's approximation for index `n`, over angles of
/// arrival from 0 to 90 degrees in steps of 0.001 degree, and where it is.
fn largest_schlick_error(eta: f64, cosine: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut worst = (0.0f64, 0.0);
    for k in 0..=90_000 {
        let degrees = f64::from(k) / 1000.0;
        let cos = cos_of(degrees);
        let error = cosine(cos) - fresnel(cos, eta).unpolarised();
        if error.abs() > worst.0.abs() {
            worst = (error, degrees);
        }
    }
    worst
}

#[test]
fn schlicks_approximation_is_off_by_up_to_0_068_for_the_course_glass() {
    let n = 1.3;
    // Exact at both ends.
    for eta in [1.0 / n, n] {
        assert!(
            (schlick(1.0, eta) - fresnel(1.0, eta).unpolarised()).abs() < 1e-15
        );
    }
    assert_eq!(schlick(0.0, 1.0 / n), 1.0);
    // From air: 0.068 too much, near 83.5 degrees, where the exact reflectance is
    // 0.490.
    let (error, at) = largest_schlick_error(1.0 / n, |cos| schlick(cos, 1.0 / n));
    assert!(
        (error - 0.0683).abs() < 5e-5 && (at - 83.55).abs() < 0.01,
        "{error} at {at}"
    );
    // From inside the glass, with the cosine on the air's side: the same error, at
    // 49.85.
    let (error, at) = largest_schlick_error(n, |cos| schlick(cos, n));
    assert!(
        (error - 0.0683).abs() < 5e-5 && (at - 49.85).abs() < 0.01,
        "{error} at {at}"
    );
    // With the glass's own cosine, it misses total reflection: 0.023 where it
    // should be 1.
    let r0 = ((n - 1.0) / (n + 1.0)) * ((n - 1.0) / (n + 1.0));
    let naive = |cos: f64| r0 + (1.0 - r0) * libm::pow(1.0 - cos, 5.0);
    let (error, at) = largest_schlick_error(n, naive);
    assert!(
        (error + 0.977).abs() < 1e-3 && (at - 50.285).abs() < 0.01,
        "{error} at {at}"
    );
}

#[test]
fn from_air_schlick_reflects_too_little_up_to_64_7_degrees_and_too_much_past_it() {
    let eta = 1.0 / 1.3;
    let error = |degrees: f64| {
        let cos = cos_of(degrees);
        schlick(cos, eta) - fresnel(cos, eta).unpolarised()
    };
    // Below: at most 0.0072 too little, near 55 degrees (exact 0.0381, Schlick
    // 0.0309).
    let (mut lowest, mut at) = (0.0f64, 0.0);
    let mut crossing = None;
    for k in 100..=90_000 {
        let degrees = f64::from(k) / 1000.0;
        let e = error(degrees);
        if e < lowest {
            (lowest, at) = (e, degrees);
        }
        if crossing.is_none() && e > 0.0 {
            crossing = Some(degrees);
        }
    }
    assert!(
        (lowest + 0.00724).abs() < 5e-5 && (at - 54.95).abs() < 0.05,
        "{lowest} at {at}"
    );
    let (exact, approximate) = (
        fresnel(cos_of(55.0), eta).unpolarised(),
        schlick(cos_of(55.0), eta),
    );
    assert!((exact - 0.0381).abs() < 5e-5 && (approximate - 0.0309).abs() < 5e-5);
    let crossing = crossing.expect("Schlick crosses the exact curve");
    assert!((crossing - 64.66).abs() < 0.01, "crosses at {crossing}");
}
