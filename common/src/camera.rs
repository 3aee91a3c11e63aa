//! The pinhole camera of the course, and the ray through each pixel.
//!
//! From chapter 11 on, the camera may have a lens instead of a pinhole: an aperture
//! of some radius, focused at some distance. The lens's rays are chapter 11's code;
//! the camera here holds its two numbers and the frame they are measured in.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::ray::Ray;

/// A pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// Where the eye is.
    pub position: DVec3,
    /// The point seen at the centre of the image.
    pub look_at: DVec3,
    /// Which way is up in the image (need not be exactly perpendicular to the view
    /// direction).
    pub up: DVec3,
    /// Horizontal field of view, in degrees, between 0 and 180.
    pub fov_degrees: f64,
    /// The radius of the lens's aperture, in scene units: 0 (the default, left out
    /// of scene files) for a pinhole, where everything is sharp. Chapter 11 and
    /// later render a lens.
    #[serde(default, skip_serializing_if = "crate::light::is_zero")]
    pub aperture_radius: f64,
    /// How far in front of the lens, along the view direction, the plane in focus
    /// lies. Left out, it is the distance to `look_at`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub focus_distance: Option<f64>,
}

impl Camera {
    /// The camera of the course: at (0, 0, 55), looking down -z, 60 degrees across.
    pub fn course() -> Self {
        Camera {
            position: DVec3::new(0.0, 0.0, 55.0),
            look_at: DVec3::ZERO,
            up: DVec3::Y,
            fov_degrees: 60.0,
            aperture_radius: 0.0,
            focus_distance: None,
        }
    }

    /// The distance from the lens to the plane in focus: `focus_distance`, or the
    /// distance to `look_at` when it is not given.
    pub fn focus(&self) -> f64 {
        self.focus_distance
            .unwrap_or_else(|| (self.look_at - self.position).length())
    }

    /// The rays of this camera for an image of `width` x `height` pixels.
    pub fn rays(&self, width: u32, height: u32) -> CameraRays {
        let forward = (self.look_at - self.position).normalize();
        let right = forward.cross(self.up).normalize();
        let up = right.cross(forward);
        let half_fov = self.fov_degrees.to_radians() / 2.0;
        CameraRays {
            origin: self.position,
            right,
            up,
            forward,
            half_width: f64::from(width) / 2.0,
            half_height: f64::from(height) / 2.0,
            // libm, not the platform's tan, so that every machine computes the same
            // rays.
            depth: f64::from(width) / (2.0 * libm::tan(half_fov)),
        }
    }
}

/// The camera's rays for one image size.
#[derive(Clone, Copy, Debug)]
pub struct CameraRays {
    origin: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    half_width: f64,
    half_height: f64,
    depth: f64,
}

impl CameraRays {
    // ANCHOR: through_pixel
    /// The ray through the centre of the pixel in column `x` and row `y`, row 0 at
    /// the top.
    ///
    /// In the camera's frame its direction is
    /// `(x + 0.5 - W/2, H/2 - y - 0.5, -W / (2 tan(fov/2)))`: the image plane
    /// stands at the distance where `W` pixels span the field of view.
    pub fn through_pixel(&self, x: u32, y: u32) -> Ray {
        self.through(f64::from(x) + 0.5, f64::from(y) + 0.5)
    }

    /// The ray through the point `(u, v)` of the image, in pixels from its top-left
    /// corner.
    pub fn through(&self, u: f64, v: f64) -> Ray {
        let direction = (u - self.half_width) * self.right
            + (self.half_height - v) * self.up
            + self.depth * self.forward;
        Ray::new(self.origin, direction.normalize())
    }
    // ANCHOR_END: through_pixel

    /// The point `(u, v)` of the image plane, as the vector from the eye to it: the
    /// direction of [`through`](Self::through) before it is normalised. Its
    /// component along [`forward`](Self::forward) is [`depth`](Self::depth).
    pub fn towards(&self, u: f64, v: f64) -> DVec3 {
        let (across, above) = (u - self.half_width, self.half_height - v);
        across * self.right + above * self.up + self.depth * self.forward
    }

    /// Where the eye (the pinhole, or the centre of the lens) is.
    pub fn origin(&self) -> DVec3 {
        self.origin
    }

    /// The unit vector to the right in the image.
    pub fn right(&self) -> DVec3 {
        self.right
    }

    /// The unit vector up in the image.
    pub fn up(&self) -> DVec3 {
        self.up
    }

    /// The unit view direction.
    pub fn forward(&self) -> DVec3 {
        self.forward
    }

    /// The distance from the eye to the image plane, in pixels: `W / (2 tan(fov /
    /// 2))`.
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// The image's width and height in pixels.
    pub fn size(&self) -> (f64, f64) {
        (2.0 * self.half_width, 2.0 * self.half_height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_of_the_image_looks_down_minus_z() {
        let rays = Camera::course().rays(512, 512);
        let ray = rays.through(256.0, 256.0);
        assert_eq!(ray.origin, DVec3::new(0.0, 0.0, 55.0));
        assert_eq!(ray.direction, DVec3::NEG_Z);
    }

    #[test]
    fn the_left_and_right_edges_are_half_the_field_of_view_off_axis() {
        let camera = Camera::course();
        let rays = camera.rays(512, 384);
        for u in [0.0, 512.0] {
            let ray = rays.through(u, 192.0);
            let angle = ray.direction.angle_between(DVec3::NEG_Z).to_degrees();
            assert!((angle - 30.0).abs() < 1e-9, "angle {angle} at u = {u}");
            assert!(ray.direction.y.abs() < 1e-15);
        }
        assert!(
            rays.through(0.0, 192.0).direction.x < 0.0,
            "the left edge looks left"
        );
    }

    #[test]
    fn a_pixel_ray_passes_through_its_pixel_centre_and_rows_go_down() {
        let rays = Camera::course().rays(4, 4);
        let top_left = rays.through_pixel(0, 0);
        assert!(top_left.direction.x < 0.0 && top_left.direction.y > 0.0);
        let expected =
            DVec3::new(-1.5, 1.5, -2.0 / libm::tan(30f64.to_radians())).normalize();
        assert!((top_left.direction - expected).length() < 1e-12);
    }

    #[test]
    fn towards_is_the_unnormalised_direction_of_through() {
        let rays = Camera::course().rays(64, 48);
        for (u, v) in [(0.0, 0.0), (10.5, 40.25), (64.0, 48.0)] {
            let towards = rays.towards(u, v);
            assert_eq!(towards.normalize(), rays.through(u, v).direction);
            assert!((towards.dot(rays.forward()) - rays.depth()).abs() < 1e-9);
        }
        assert_eq!(rays.size(), (64.0, 48.0));
    }

    #[test]
    fn the_focus_is_at_look_at_unless_given() {
        let mut camera = Camera::course();
        assert_eq!(camera.focus(), 55.0);
        camera.focus_distance = Some(30.0);
        assert_eq!(camera.focus(), 30.0);
    }

    #[test]
    fn a_turned_camera_looks_at_its_target() {
        let camera = Camera {
            position: DVec3::new(10.0, 5.0, 0.0),
            look_at: DVec3::new(10.0, 5.0, -1.0) + DVec3::new(3.0, 0.0, 0.0),
            up: DVec3::Y,
            fov_degrees: 90.0,
            ..Camera::course()
        };
        let ray = camera.rays(100, 100).through(50.0, 50.0);
        let expected = DVec3::new(3.0, 0.0, -1.0).normalize();
        assert!((ray.direction - expected).length() < 1e-12);
    }
}
