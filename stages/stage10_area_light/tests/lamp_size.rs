//! What a larger lamp changes, as chapter 10's exercises and figures say.
//!
//! - A bounce from the floor meets the lamp by way of the mirror about `k^2` times as
//!   often when the lamp's radius is `k` times larger (the lamp seen in the mirror
//!   fills a solid angle that grows as `r^2`): Exercise 2's "four times as many"
//!   speckles for a lamp of radius 16 instead of 8.
//! - The two scene files of the shadow figures differ in the lamp's radius alone.

use common::glam::DVec3;
use common::random::PixelRng;
use common::{Material, Ray, Sphere};

/// Of `draws` bounces from each of a grid of floor points, cosine-distributed as
/// chapter 8 draws them, how many meet a lamp of radius `radius` straight after the
/// mirror.
fn met_by_the_mirror(radius: f64, draws: u32) -> u32 {
    let scene = stage10_area_light::scene();
    let black = Material::Diffuse {
        albedo: DVec3::ZERO,
    };
    let lamp = Sphere::new("lamp", scene.light.position, radius, black);
    let mut met = 0;
    for i in 0..10 {
        for j in 0..5 {
            let point = DVec3::new(
                -40.0 + 8.0 * f64::from(i),
                -10.0,
                -5.0 + 8.0 * f64::from(j),
            );
            let mut rng = PixelRng::new(1, i, j, 0);
            for _ in 0..draws {
                let d = stage8_indirect::cosine_direction(DVec3::Y, &mut rng);
                let Some(hit) =
                    scene.closest_hit(&Ray::new(point + 1e-6 * DVec3::Y, d))
                else {
                    continue;
                };
                if !matches!(hit.material, Material::Mirror) {
                    continue;
                }
                let out = Ray::new(
                    hit.point + 1e-6 * hit.normal,
                    stage5_mirror::reflect(d, hit.normal),
                );
                let next = scene.closest_hit(&out).map_or(f64::INFINITY, |h| h.t);
                if lamp.intersect(&out).is_some_and(|t| t < next) {
                    met += 1;
                }
            }
        }
    }
    met
}

#[test]
fn a_lamp_twice_the_radius_is_met_in_the_mirror_four_times_as_often() {
    let small = met_by_the_mirror(8.0, 20_000);
    let large = met_by_the_mirror(16.0, 20_000);
    let ratio = f64::from(large) / f64::from(small);
    // About 560 and 2270 of a million: the ratio's spread is about 5 %.
    assert!(small > 300, "{small} bounces met the lamp of radius 8");
    assert!((3.4..4.6).contains(&ratio), "{large} / {small} = {ratio}");
}

#[test]
fn the_shadow_figures_scenes_differ_in_the_lamps_radius_alone() {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let read = |name: &str| {
        std::fs::read_to_string(folder.join(name))
            .unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    let (point, lamp) = (read("point-behind.json"), read("lamp-behind.json"));
    let differing: Vec<(&str, &str)> = point
        .lines()
        .zip(lamp.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(differing, [("    \"radius\": 0.0", "    \"radius\": 4.0")]);
    assert_eq!(point.lines().count(), lamp.lines().count());
    for text in [point, lamp] {
        let scene = common::scene_file::parse(&text).expect("a scene");
        assert!(
            scene
                .spheres
                .iter()
                .all(|s| matches!(s.material, Material::Diffuse { .. })),
            "the shadow figures' spheres are all diffuse"
        );
    }
}
