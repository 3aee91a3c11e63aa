//! The book's numbers, recomputed. Each number below is computed here, from the
//! course's constants and functions or from the committed figures, written as the book
//! writes it, and looked for on its page (whitespace taken as one space): if the code,
//! a figure or the text changes, the test says which number no longer agrees.
//!
//! Numbers that come from a render or a measurement have their own tests, named in
//! each chapter's "How we know"; render times come from the manifest and the
//! benchmarks (Appendices A and B).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use figures::spaced;
use stage12_fresnel::{fresnel, schlick};

fn book() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src")
}

/// A page's text with every run of whitespace as one space.
fn page(name: &str) -> String {
    let text = std::fs::read_to_string(book().join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A committed figure, 8-bit.
fn figure(name: &str) -> image::RgbImage {
    image::open(book().join("figures").join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .to_rgb8()
}

/// Pixels with at least one channel at 255.
fn white_somewhere(image: &image::RgbImage) -> usize {
    image.pixels().filter(|p| p.0.contains(&255)).count()
}

/// The mean 8-bit value, over pixels and channels.
fn mean_value(image: &image::RgbImage) -> f64 {
    let sum: u64 = image.as_raw().iter().map(|&v| u64::from(v)).sum();
    sum as f64 / image.as_raw().len() as f64
}

fn degrees(radians: f64) -> f64 {
    radians.to_degrees()
}

/// Checks that each (page, text) is on its page.
fn on_their_pages(expected: &[(&str, String)]) {
    let missing: Vec<String> = expected
        .iter()
        .filter(|(name, text)| !page(name).contains(text.as_str()))
        .map(|(name, text)| format!("{name}: no {text:?}"))
        .collect();
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

#[test]
fn chapter_1_s_exposure() {
    let scene = stage1_light::scene();
    let distance = scene.light.position.length();
    let radius = scene.spheres[0].radius;
    let gap = distance - radius;
    let irradiance = scene.light.power / (4.0 * PI * gap * gap);
    let brightest = figure("fig01-light.png")
        .as_raw()
        .iter()
        .copied()
        .max()
        .unwrap_or(0);
    on_their_pages(&[
        (
            "chapter1-light.md",
            format!("{distance:.2} - {radius} = {gap:.2}"),
        ),
        ("chapter1-light.md", format!("= {irradiance:.2}$")),
        (
            "chapter1-light.md",
            format!("{irradiance:.2} / \\pi = {:.3}$", irradiance / PI),
        ),
        (
            "chapter1-light.md",
            format!("the brightest pixel, {brightest} of 255"),
        ),
    ]);
}

#[test]
fn chapter_2_s_back_wall_seen_from_the_camera() {
    let scene = stage2_spheres::scene();
    let back = scene
        .spheres
        .iter()
        .find(|s| s.name == "back")
        .expect("the back wall");
    let distance = (back.center - scene.camera.position).length();
    let half_angle = degrees(libm::asin(back.radius / distance));
    on_their_pages(&[(
        "chapter2-spheres.md",
        format!(
            "fills {half_angle:.0} degrees around the view's axis (its radius, {}, seen from {distance:.0} away)",
            back.radius
        ),
    )]);
}

#[test]
fn chapter_4_s_spacing_of_doubles_near_a_million() {
    let spacing = 1e6f64.next_up() - 1e6;
    on_their_pages(&[(
        "chapter4-shadows.md",
        format!("{:.1} \\times 10^{{-10}}$ apart", spacing * 1e10),
    )]);
}

#[test]
fn chapter_6_s_angles_of_refraction() {
    let n = 1.3f64;
    let into = degrees(libm::asin(libm::sin(45f64.to_radians()) / n));
    let out_of = degrees(libm::asin(libm::sin(30f64.to_radians()) * n));
    let critical = degrees(libm::asin(1.0 / n));
    on_their_pages(&[
        (
            "chapter6-refraction.md",
            format!(
                "entering, 45&deg; becomes {into:.1}&deg;; leaving, 30&deg; becomes {out_of:.1}&deg;"
            ),
        ),
        (
            "chapter6-refraction.md",
            format!("at the critical angle, {critical:.1}&deg;"),
        ),
        (
            "chapter6-refraction.md",
            format!("({critical:.1} degrees for 1.3)"),
        ),
    ]);
}

#[test]
fn chapter_7_s_encodings_and_whites() {
    let gamma = stage7_gamma::GAMMA;
    let half = 0.5f64;
    let encoded = libm::pow(half, 1.0 / gamma) * 255.0;
    let lifted = libm::pow(0.2, 1.0 / gamma);
    let figure_7 = figure("fig07-refraction.png");
    let alone = figure("ch7-gamma-alone.png");
    let figure_8 = figure("fig08-gamma.png");
    on_their_pages(&[
        (
            "chapter7-gamma.md",
            format!(
                "$0.5 \\times 255 = {:.1}$, rounded to {}",
                half * 255.0,
                stage7_gamma::channel(0.5, 1.0)
            ),
        ),
        (
            "chapter7-gamma.md",
            format!(
                "$0.5^{{1/2.2}} \\times 255 = {encoded:.1}$, rounded to {}",
                stage7_gamma::channel(0.5, gamma)
            ),
        ),
        ("chapter7-gamma.md", format!("$0.2$ becomes ${lifted:.2}$")),
        (
            "chapter7-gamma.md",
            format!(
                "goes from {:.0} to {:.0}",
                mean_value(&figure_7),
                mean_value(&alone)
            ),
        ),
        (
            "chapter7-gamma.md",
            format!(
                "({} pixels have a channel at 255, against {} in Figure 7)",
                white_somewhere(&alone),
                white_somewhere(&figure_7)
            ),
        ),
        (
            "chapter7-gamma.md",
            format!(
                "({} pixels with a channel at 255)",
                white_somewhere(&figure_8)
            ),
        ),
    ]);
}

#[test]
fn chapter_10_s_lamp() {
    let scene = stage10_area_light::scene();
    let power = scene.light.power;
    let radiance = |r: f64| power / (4.0 * PI * PI * r * r);
    let r = stage10_area_light::LAMP_RADIUS;
    // The closed sphere of the checks: R = 10, a = 0.5, P = 4000, a lamp of radius 4.
    let (big, albedo, sphere_power, lamp) = (10.0f64, 0.5f64, 4000.0f64, 4.0f64);
    let q = albedo * (1.0 - lamp * lamp / (big * big));
    let series: f64 = (0..=5).map(|k| libm::pow(q, f64::from(k))).sum();
    let wall = albedo / PI * sphere_power / (4.0 * PI * big * big) * series;
    on_their_pages(&[
        (
            "chapter10-area-light.md",
            format!("$L = {:.2}$", radiance(r)),
        ),
        (
            "chapter10-area-light.md",
            format!("{:.2} instead of {:.2}", radiance(2.0 * r), radiance(r)),
        ),
        (
            "chapter10-area-light.md",
            format!("$(2 + q)/(1 + q) = {:.2}$", (2.0 + q) / (1.0 + q)),
        ),
        (
            "chapter10-area-light.md",
            format!("$L_{{wall}} = {wall:.4}$"),
        ),
        (
            "chapter10-area-light.md",
            "a lamp eighty million times smaller, $r = 10^{-7}$".to_string(),
        ),
    ]);
    assert_eq!((r / 1e-7).round(), 8e7, "eighty million times smaller");
}

/// The exact unpolarised reflectance and Schlick's, from air into glass of index
/// 1.3, at `angle` degrees.
fn from_air(angle: f64) -> (f64, f64) {
    let cos = libm::cos(angle.to_radians());
    let eta = 1.0 / 1.3;
    (fresnel(cos, eta).unpolarised(), schlick(cos, eta))
}

#[test]
fn chapter_12_s_schlick_against_the_exact_curve() {
    // Every thousandth of a degree from 0 to 90.
    let angles = (0..90_000).map(|k| f64::from(k) / 1000.0);
    let crossing = angles
        .clone()
        .skip(1000)
        .find(|&a| {
            let (exact, approximate) = from_air(a);
            approximate > exact
        })
        .expect("Schlick above the exact curve somewhere");
    let (worst_low, low_gap) = angles
        .clone()
        .map(|a| {
            let (exact, approximate) = from_air(a);
            (a, exact - approximate)
        })
        .fold(
            (0.0, f64::MIN),
            |best, x| if x.1 > best.1 { x } else { best },
        );
    let (worst_high, high_gap) = angles
        .map(|a| {
            let (exact, approximate) = from_air(a);
            (a, approximate - exact)
        })
        .fold(
            (0.0, f64::MIN),
            |best, x| if x.1 > best.1 { x } else { best },
        );
    let (exact_55, schlick_55) = from_air(55.0);
    let (exact_high, schlick_high) = from_air(worst_high);
    // Inside the glass, the angle that refracts to `worst_high`.
    let inside = degrees(libm::asin(libm::sin(worst_high.to_radians()) / 1.3));
    // Schlick with the cosine inside the glass, at the critical angle.
    let critical = libm::asin(1.0 / 1.3);
    let r0 = (0.3f64 / 2.3) * (0.3 / 2.3);
    let with_inside_cosine =
        r0 + (1.0 - r0) * libm::pow(1.0 - libm::cos(critical), 5.0);
    on_their_pages(&[
        (
            "chapter12-fresnel.md",
            format!(
                "a little low up to {crossing:.1} degrees from air (by at most {low_gap:.4}, near {worst_low:.0} degrees, where the exact $R$ is {exact_55:.4} and Schlick's {schlick_55:.4})"
            ),
        ),
        (
            "chapter12-fresnel.md",
            format!(
                "by at most {high_gap:.3}, at {worst_high:.2} degrees, where the exact $R$ is {exact_high:.3} and Schlick's {schlick_high:.3}"
            ),
        ),
        (
            "chapter12-fresnel.md",
            format!("the same {high_gap:.3} comes at {inside:.2} degrees"),
        ),
        (
            "chapter12-fresnel.md",
            format!("{with_inside_cosine:.3} at the critical angle"),
        ),
    ]);
}

#[test]
fn chapter_12_s_furnace_figures() {
    let furnace = figure("ch12-furnace.png");
    let pixels = furnace.width() * furnace.height();
    let all_128 = furnace.as_raw().iter().all(|&v| v == 128);
    assert!(all_128, "the furnace's figure is not 128 everywhere");
    let unweighted = figure("mistakes/ch12-both-unweighted.png");
    let white = unweighted
        .pixels()
        .filter(|p| p.0 == [255, 255, 255])
        .count();
    on_their_pages(&[
        (
            "chapter12-fresnel.md",
            format!(
                "every one of the {} pixels is 128",
                spaced(u64::from(pixels))
            ),
        ),
        (
            "chapter12-fresnel.md",
            format!(
                "makes {} of the figure's pixels white",
                spaced(white as u64)
            ),
        ),
    ]);
}

#[test]
fn chapter_8_s_wrong_density_and_chapter_9_s_fourth_moment() {
    // The uniform density in place of the cosine one weighs light by 2 cos(theta):
    // under even light, the integral of 2 cos(theta) cos(theta) / pi over the
    // hemisphere, by the midpoint rule in cos(theta).
    let steps = 100_000;
    let integral: f64 = (0..steps)
        .map(|k| {
            let c = (f64::from(k) + 0.5) / f64::from(steps);
            2.0 * c * c / PI * 2.0 * PI / f64::from(steps)
        })
        .sum();
    assert!((integral - 4.0 / 3.0).abs() < 1e-9, "{integral}");
    // A uniform distribution on [-w, w]: variance w^2 / 3, fourth moment w^4 / 5, so
    // the fourth moment is 9/5 of the variance squared.
    let ratio = (1.0f64 / 5.0) / ((1.0 / 3.0) * (1.0 / 3.0));
    on_their_pages(&[
        (
            "chapter8-indirect.md",
            "comes out $4/3$ too bright".to_string(),
        ),
        (
            "chapter9-antialiasing.md",
            format!("would have ${ratio:.1}\\sigma^4$"),
        ),
    ]);
}

#[test]
fn chapter_6_s_rays_totally_reflected() {
    use stage6_refraction::{count_reflections, scene_with_bubble};
    let epsilon = stage4_shadows::EPSILON;
    let with_bubble = count_reflections(&scene_with_bubble(), 512, 512, epsilon);
    let mut larger = scene_with_bubble();
    let mut spheres = larger.spheres.to_vec();
    for sphere in spheres.iter_mut().filter(|s| s.name == "bubble") {
        sphere.radius = 9.0;
    }
    larger.spheres = spheres.into();
    let with_larger = count_reflections(&larger, 512, 512, epsilon);
    on_their_pages(&[
        (
            "chapter6-refraction.md",
            format!(
                "\"{} camera rays reach glass, {} of them totally reflected inside it\"",
                with_bubble.into_glass, with_bubble.totally_reflected
            ),
        ),
        (
            "chapter6-refraction.md",
            format!(
                "of the {} camera rays that reach the glass",
                spaced(with_bubble.into_glass)
            ),
        ),
        (
            "chapter6-refraction.md",
            format!(
                "Fewer: {} instead of {}",
                with_larger.totally_reflected, with_bubble.totally_reflected
            ),
        ),
    ]);
}

#[test]
fn chapter_6_s_swapped_indices_reflect_off_the_outside() {
    // Exercise 3: with `ior` entering and `1 / ior` leaving, a camera ray's first meeting
    // with the glass, from outside, is past the critical angle of that inverted law when
    // ior^2 (1 - cos^2) > 1. Followed as the chapter follows it: by way of the mirror.
    use common::{Material, Ray};
    let scene = stage6_refraction::scene();
    let epsilon = stage4_shadows::EPSILON;
    let camera = scene.camera.rays(512, 512);
    let (mut reach, mut reflected) = (0u32, 0u32);
    for y in 0..512 {
        for x in 0..512 {
            let mut ray = camera.through_pixel(x, y);
            for _ in 0..scene.bounces {
                let Some(hit) = scene.hit(&ray) else { break };
                match *hit.material {
                    Material::Mirror => {
                        ray = Ray::new(
                            hit.point + epsilon * hit.normal,
                            stage5_mirror::reflect(ray.direction, hit.normal),
                        );
                    }
                    Material::Glass { ior } => {
                        reach += 1;
                        let cos = -ray.direction.dot(hit.normal);
                        reflected += u32::from(ior * ior * (1.0 - cos * cos) > 1.0);
                        break;
                    }
                    _ => break,
                }
            }
        }
    }
    on_their_pages(&[(
        "chapter6-refraction.md",
        format!(
            "{reflected} of the {} camera rays that reach the sphere",
            spaced(u64::from(reach))
        ),
    )]);
}
