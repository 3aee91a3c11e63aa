//! Where the speckle of Figure 4 falls, and why: the book's claims about it,
//! measured.
//!
//! Without the offset, a lit point shadows itself when its computed position lands
//! inside its own sphere: `k = |P - C|^2 - r^2 < 0`, and the shadow ray then meets
//! the sphere's far side at a tiny distance. On the centre sphere (radius 10) that
//! is a coin flip, about half the points. On the huge spheres (radius 940 and 990),
//! `|P - C|^2` is near 10^6, where doubles are 1.2e-10 apart: `k` is often exactly
//! 0 (the point is "on" the sphere, and does not shadow itself), and when it is
//! negative, `b^2 - k` often rounds to `b^2`, so the far root is exactly 0, not a
//! hit. About a fifth of their points turn black.

use common::{Ray, Stage};
use stage4_shadows::Stage4;

/// For the lit points of sphere `name` in Figure 4's view: how many face the light,
/// how many have `k < 0`, how many `k == 0`, and how many shadow themselves.
fn rounding_of(name: &str) -> (u32, u32, u32, u32) {
    let scene = Stage4::default().scene();
    let sphere = scene
        .spheres
        .iter()
        .find(|s| s.name == name)
        .expect("sphere");
    let camera = scene.camera.rays(512, 512);
    let (mut facing, mut inside, mut on, mut self_shadowed) = (0, 0, 0, 0);
    for y in 0..512 {
        for x in 0..512 {
            let Some(hit) = scene.hit(&camera.through_pixel(x, y)) else {
                continue;
            };
            let to_light = scene.light.position - hit.point;
            if hit.name != name || to_light.dot(hit.normal) <= 0.0 {
                continue;
            }
            facing += 1;
            let k = (hit.point - sphere.center).length_squared()
                - sphere.radius * sphere.radius;
            inside += u32::from(k < 0.0);
            on += u32::from(k == 0.0);
            let shadow_ray = Ray::new(hit.point, to_light / to_light.length());
            self_shadowed += u32::from(sphere.intersect(&shadow_ray).is_some());
        }
    }
    (facing, inside, on, self_shadowed)
}

#[test]
fn about_half_the_centre_spheres_points_shadow_themselves() {
    let (facing, inside, _, self_shadowed) = rounding_of("centre");
    let share = f64::from(self_shadowed) / f64::from(facing);
    assert!(facing > 10_000, "{facing}");
    assert!((0.4..0.6).contains(&share), "{share}");
    assert!(
        self_shadowed.abs_diff(inside) < facing / 100,
        "{self_shadowed} vs {inside}"
    );
}

#[test]
fn on_the_huge_spheres_rounding_hides_most_of_it() {
    for name in ["floor", "back"] {
        let (facing, inside, on, self_shadowed) = rounding_of(name);
        let share = f64::from(self_shadowed) / f64::from(facing);
        assert!((0.1..0.3).contains(&share), "{name}: {share}");
        assert!(on > facing / 3, "{name}: k == 0 for only {on} of {facing}");
        assert!(
            self_shadowed < inside,
            "{name}: {self_shadowed} vs {inside}"
        );
    }
}
