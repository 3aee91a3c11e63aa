//! The thin lens: rays from points of a disc, aimed through the plane in focus.

use common::random::PixelRng;
use common::turns::sin_cos_turns;
use common::{Camera, CameraRays, Ray};

/// A thin lens in place of the pinhole: a disc at the eye, square to the view
/// direction, which bends every ray through one point of the image towards one
/// point of the plane in focus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lens {
    /// The radius of the aperture, in scene units.
    pub aperture_radius: f64,
    /// The distance from the lens to the plane in focus, along the view direction.
    pub focus_distance: f64,
}

impl Lens {
    /// The camera's lens, or `None` for a pinhole (an aperture of radius 0).
    pub fn of(camera: &Camera) -> Option<Lens> {
        (camera.aperture_radius > 0.0).then(|| Lens {
            aperture_radius: camera.aperture_radius,
            focus_distance: camera.focus(),
        })
    }

    /// The radius, in pixels, of the disc in which a point at distance `z` in front
    /// of the lens (along the view direction) is drawn, for an image plane `depth`
    /// pixels from the eye: the circle of confusion, `A depth |z - f| / (z f)`, 0
    /// on the plane in focus.
    pub fn circle_of_confusion(&self, depth: f64, z: f64) -> f64 {
        let f = self.focus_distance;
        self.aperture_radius * depth * (z - f).abs() / (z * f)
    }
}

// ANCHOR: disc_point
/// A point drawn evenly over the disc of radius 1: the square root of a uniform
/// number as its distance from the centre (the area within distance `s` grows as
/// `s^2`), and a uniform angle.
pub fn disc_point(rng: &mut PixelRng) -> (f64, f64) {
    let (u1, u2) = (rng.uniform(), rng.uniform());
    let s = u1.sqrt();
    let (sin, cos) = sin_cos_turns(u2);
    (s * cos, s * sin)
}
// ANCHOR_END: disc_point

// ANCHOR: through_lens
/// The ray through the point `(u, v)` of the image (in pixels) from a random point
/// of the lens. The pinhole's ray through `(u, v)` meets the plane in focus at one
/// point; every ray of the lens through `(u, v)` is aimed at that point, so what
/// lies on that plane is sharp and what lies before or behind it is spread over a
/// disc.
pub fn through_lens(
    camera: &CameraRays,
    lens: &Lens,
    u: f64,
    v: f64,
    rng: &mut PixelRng,
) -> Ray {
    // The pinhole's ray reaches the image plane at `towards`, `depth` pixels ahead;
    // scaled by focus / depth it reaches the plane in focus.
    let towards = camera.towards(u, v);
    let in_focus =
        camera.origin() + towards * (lens.focus_distance / camera.depth());
    let (a, b) = disc_point(rng);
    let on_lens = camera.origin()
        + lens.aperture_radius * (a * camera.right() + b * camera.up());
    Ray::new(on_lens, (in_focus - on_lens).normalize())
}
// ANCHOR_END: through_lens

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disc_points_lie_in_the_disc_and_fill_it_evenly() {
        // Evenly over the disc: the squared distance from the centre is uniform, of
        // mean 1/2.
        let mut rng = PixelRng::new(4, 5, 6, 7);
        let n = 100_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let (a, b) = disc_point(&mut rng);
            let s2 = a * a + b * b;
            assert!(s2 < 1.0 + 1e-15);
            sum += s2;
        }
        let mean = sum / f64::from(n);
        // The variance of a uniform number is 1/12.
        assert!(
            (mean - 0.5).abs() < 5.0 * (1.0 / 12.0 / f64::from(n)).sqrt(),
            "{mean}"
        );
    }

    #[test]
    fn the_circle_of_confusion_vanishes_on_the_plane_in_focus() {
        let lens = Lens {
            aperture_radius: 2.0,
            focus_distance: 45.0,
        };
        assert_eq!(lens.circle_of_confusion(443.4, 45.0), 0.0);
        // Far away, a point is spread over the aperture as seen on the focus plane.
        let far = lens.circle_of_confusion(443.4, 1e12);
        assert!((far - 2.0 * 443.4 / 45.0).abs() < 1e-6, "{far}");
    }
}
