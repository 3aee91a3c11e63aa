//! The comparison itself, on the reference's real renders changed the way mistakes change
//! them: the tolerance (rounding passes, more fails), each likely cause the report names, the
//! speckle check of Figure 4 and the Monte Carlo check. The walk test plants mistakes in a
//! learner's copy and builds it; these check the rules on images directly, without building.

use common::{DVec3, Image};
use image::RgbImage;
use learn::compare::compare;
use learn::diagnose::{Evidence, likely_causes};
use learn::montecarlo;
use learn::picture::to_rgb8;
use learn::reference::{self, Linear};
use learn::speckle;
use learn::surfaces::Surfaces;

const SIZE: u32 = 128;

fn render(file: &str) -> (String, Linear) {
    let figure = reference::figure(file).expect("figure");
    let arguments = reference::arguments(figure.arguments, SIZE);
    let rendered = reference::render(figure.stage, &arguments).expect("render");
    (figure.stage.to_string(), rendered)
}

/// The report's likely causes for `yours` (linear) against the reference's `file`, and
/// whether the 8-bit images agree.
fn causes_of(file: &str, change: impl Fn(&Image) -> Image) -> (bool, Vec<String>) {
    let (stage, reference) = render(file);
    let linear = change(&reference.image);
    causes_with(
        &stage,
        &reference,
        &linear,
        &to_rgb8(&linear, reference.gamma),
    )
}

fn causes_with(
    stage: &str,
    reference: &Linear,
    linear: &Image,
    yours: &RgbImage,
) -> (bool, Vec<String>) {
    let reference8 = to_rgb8(&reference.image, reference.gamma);
    let comparison = compare(&reference8, yours);
    let scene = figures::stages::find(stage)
        .expect("stage")
        .scene()
        .expect("scene");
    let surfaces = Surfaces::of(&scene, SIZE, SIZE);
    let evidence = Evidence {
        reference: &reference8,
        yours,
        reference_linear: &reference.image,
        yours_linear: Some(linear),
        gamma: reference.gamma,
        surfaces: &surfaces,
        comparison: &comparison,
        chapter: 4,
    };
    (comparison.passes(), likely_causes(&evidence))
}

fn map(image: &Image, mut f: impl FnMut(u32, u32, DVec3) -> DVec3) -> Image {
    let mut out = Image::new(image.width(), image.height());
    for y in 0..image.height() {
        for x in 0..image.width() {
            out.set(x, y, f(x, y, image.get(x, y)));
        }
    }
    out
}

fn says(causes: &[String], words: &str) -> bool {
    causes.iter().any(|c| c.contains(words))
}

/// A fixed sequence of pseudo-random numbers in [0, 1).
fn sequence(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn rounding_passes_and_more_fails() {
    let (_, reference) = render("fig03-colors.png");
    let reference8 = to_rgb8(&reference.image, reference.gamma);
    let nudged = |count: usize, wrong: usize| {
        let mut yours = reference8.clone();
        for (i, pixel) in yours.pixels_mut().enumerate() {
            if i % 7 == 0 && i / 7 < count {
                // One level up or down, as rounding another order moves a value.
                let step = if (i / 7) % 2 == 0 { 1 } else { -1 };
                pixel.0[0] = (i32::from(pixel.0[0]) + step).clamp(0, 255) as u8;
            }
            if i % 97 == 0 && i / 97 < wrong {
                pixel.0 = [255, 0, 255];
            }
        }
        compare(&reference8, &yours)
    };
    let rounding = nudged(2000, 16);
    assert!(rounding.passes(), "{:?}", rounding.fraction());
    assert!(
        !nudged(2000, 17).passes(),
        "17 wrong pixels of 16,384 is over 0.1 %"
    );
}

#[test]
fn a_constant_factor_is_named() {
    let scaled = |k: f64| move |image: &Image| map(image, |_, _, v| v * k);
    let (passes, causes) =
        causes_of("fig01-light.png", scaled(1.0 / std::f64::consts::PI));
    assert!(!passes);
    assert!(
        says(&causes, "too dark by a factor pi (3.142)"),
        "{causes:?}"
    );
    let (_, causes) =
        causes_of("fig03-colors.png", scaled(4.0 * std::f64::consts::PI));
    assert!(says(&causes, "too bright by a factor 4 pi"), "{causes:?}");
    let (_, causes) = causes_of("fig03-colors.png", scaled(1.37));
    assert!(says(&causes, "too bright by a factor 1.370"), "{causes:?}");
}

#[test]
fn an_image_upside_down_mirrored_or_black_is_told() {
    let flip = |vertical: bool, horizontal: bool| {
        move |image: &Image| {
            let (w, h) = (image.width(), image.height());
            map(image, |x, y, _| {
                let x = if horizontal { w - 1 - x } else { x };
                let y = if vertical { h - 1 - y } else { y };
                image.get(x, y)
            })
        }
    };
    let (_, causes) = causes_of("fig02-spheres.png", flip(true, false));
    assert!(says(&causes, "upside down"), "{causes:?}");
    let (_, causes) = causes_of("fig03-colors.png", flip(false, true));
    assert!(says(&causes, "mirrored left to right"), "{causes:?}");
    let (_, causes) = causes_of("fig03-colors.png", flip(true, true));
    assert!(says(&causes, "half a turn"), "{causes:?}");
    let (_, causes) = causes_of("fig06-mirror.png", |image| {
        map(image, |_, _, _| DVec3::ZERO)
    });
    assert!(says(&causes, "black everywhere"), "{causes:?}");
}

#[test]
fn nan_pixels_and_black_speckle_are_told() {
    let (_, causes) = causes_of("fig07-refraction.png", |image| {
        map(image, |x, y, v| if x == y { DVec3::NAN } else { v })
    });
    assert!(
        says(&causes, &format!("{SIZE} pixels are NaN")),
        "{causes:?}"
    );
    let (_, causes) = causes_of("fig05-shadows.png", |image| {
        let mut random = sequence(7);
        map(
            image,
            |_, _, v| if random() < 0.05 { DVec3::ZERO } else { v },
        )
    });
    assert!(says(&causes, "black speckle"), "{causes:?}");
}

/// An 8-bit encoding of a clamped linear value, before the cast to `u8`.
type Encode = Box<dyn Fn(f64) -> f64>;

#[test]
fn an_encoding_that_is_not_the_displays_is_named() {
    let (stage, reference) = render("fig08-gamma.png");
    let gamma = reference.gamma;
    let encodings: [(&str, Encode); 4] = [
        ("written linear", Box::new(|v| (v * 255.0).round())),
        (
            "gamma is applied twice",
            Box::new(move |v| {
                (libm::pow(v, 1.0 / (gamma * gamma)) * 255.0).round()
            }),
        ),
        (
            "the power is gamma instead of 1/gamma",
            Box::new(move |v| (libm::pow(v, gamma) * 255.0).round()),
        ),
        (
            "truncated",
            Box::new(move |v| (libm::pow(v, 1.0 / gamma) * 255.0).floor()),
        ),
    ];
    for (words, encode) in encodings {
        let mut yours = RgbImage::new(SIZE, SIZE);
        for (pixel, linear) in yours.pixels_mut().zip(reference.image.pixels()) {
            pixel.0 = linear.map(|c| encode(f64::from(c).clamp(0.0, 1.0)) as u8);
        }
        let (passes, causes) =
            causes_with(&stage, &reference, &reference.image, &yours);
        assert!(!passes, "{words}");
        assert!(says(&causes, words), "{words}: {causes:?}");
        assert!(
            says(&causes, "your linear image (the EXR) is right"),
            "{causes:?}"
        );
    }
}

#[test]
fn figure_4_passes_with_other_speckle_and_fails_without() {
    let eight = |file: &str| {
        let (_, linear) = render(file);
        to_rgb8(&linear.image, linear.gamma)
    };
    let (noisy, clean) =
        (eight("fig04-shadow-acne.png"), eight("fig05-shadows.png"));
    assert!(speckle::check(&clean, &noisy, &noisy).passes());
    // Other speckle: the reference's speckle moved by a pixel, as another order of the same
    // arithmetic would put it elsewhere (black only where Figure 5 is lit).
    let mut other = clean.clone();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let source = noisy.get_pixel((x + 1) % SIZE, y);
            let lit = clean.get_pixel(x, y).0.iter().any(|&c| c > 1);
            if lit && source.0 == [0, 0, 0] {
                other.put_pixel(x, y, *source);
            }
        }
    }
    let moved = speckle::check(&clean, &noisy, &other);
    assert!(moved.passes(), "{moved:?}");
    let none = speckle::check(&clean, &noisy, &clean);
    assert!(!none.passes() && none.speckled == 0);
    // Black all over: every lit pixel "speckle", and no figure.
    let black = image::RgbImage::new(SIZE, SIZE);
    let dark = speckle::check(&clean, &noisy, &black);
    assert!(!dark.passes() && dark.speckled == dark.lit, "{dark:?}");
    let (share, reference_share) = dark.fractions();
    assert!(share == 1.0 && reference_share < speckle::MAX_SPECKLE);
    let mut wrong = noisy.clone();
    for x in 0..SIZE {
        wrong.put_pixel(x, SIZE / 2, image::Rgb([255, 0, 0]));
    }
    assert!(!speckle::check(&clean, &noisy, &wrong).passes());
}

#[test]
fn a_monte_carlo_estimate_passes_with_other_noise_and_fails_when_biased_or_noisy() {
    let size = 64;
    let at = |samples: u32, seed: u32| {
        let arguments = reference::arguments(
            &format!("--samples {samples} --seed {seed}"),
            size,
        );
        reference::render("stage8_indirect", &arguments)
            .expect("render")
            .image
    };
    let (converged, same, yours) = (at(256, 1), at(32, 0), at(32, 5));
    let other_noise = montecarlo::compare(&converged, &yours, &same);
    assert!(other_noise.passes(), "{other_noise:?}");

    let darker = map(&yours, |_, _, v| v / std::f64::consts::PI);
    let result = montecarlo::compare(&converged, &darker, &same);
    assert!(!result.passes());
    assert!(says(
        &learn::estimate::likely_causes(
            &result,
            &stage8_indirect::chapter::INDIRECT
        ),
        "too dark overall"
    ));

    let redder = map(&yours, |_, _, v| DVec3::new(v.x * 1.1, v.y, v.z));
    let result = montecarlo::compare(&converged, &redder, &same);
    assert!(!result.passes());
    assert!(says(
        &learn::estimate::likely_causes(
            &result,
            &stage8_indirect::chapter::INDIRECT
        ),
        "colours drift"
    ));

    let result = montecarlo::compare(&converged, &at(2, 5), &same);
    assert!(!result.passes() && result.noise > 3.0, "{}", result.noise);
    assert!(says(
        &learn::estimate::likely_causes(
            &result,
            &stage8_indirect::chapter::INDIRECT
        ),
        "times as noisy"
    ));
}
