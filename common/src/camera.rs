//! The pinhole camera of the course, and the ray through each pixel.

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
}

impl Camera {
    /// The camera of the course: at (0, 0, 55), looking down -z, 60 degrees across.
    pub fn course() -> Self {
        Camera {
            position: DVec3::new(0.0, 0.0, 55.0),
            look_at: DVec3::ZERO,
            up: DVec3::Y,
            fov_degrees: 60.0,
        }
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
    fn a_turned_camera_looks_at_its_target() {
        let camera = Camera {
            position: DVec3::new(10.0, 5.0, 0.0),
            look_at: DVec3::new(10.0, 5.0, -1.0) + DVec3::new(3.0, 0.0, 0.0),
            up: DVec3::Y,
            fov_degrees: 90.0,
        };
        let ray = camera.rays(100, 100).through(50.0, 50.0);
        let expected = DVec3::new(3.0, 0.0, -1.0).normalize();
        assert!((ray.direction - expected).length() < 1e-12);
    }
}
