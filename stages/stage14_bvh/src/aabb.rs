//! Axis-aligned boxes, and whether a ray passes through one: the bounding volumes
//! of chapter 14.

use common::{DVec3, Ray};

/// A box with faces parallel to the axes, from its lowest corner to its highest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The corner with the smallest coordinates.
    pub min: DVec3,
    /// The corner with the largest coordinates.
    pub max: DVec3,
}

// ANCHOR: inverse
/// `1 / d` for each component of a ray's direction, for [`Aabb::entry`]. Where a
/// component is 0 (a ray parallel to a face), its inverse is made the largest
/// finite number rather than infinity, so that no `0 * infinity` (NaN) arises: a
/// ray in the plane of a face then counts as inside the slab (a slab of some
/// thickness, as every padded box has), and a ray beside it enters it at a distance
/// so great that it never does.
pub fn inverse(direction: DVec3) -> DVec3 {
    let largest = DVec3::splat(f64::MAX);
    direction.recip().clamp(-largest, largest)
}
// ANCHOR_END: inverse

impl Aabb {
    /// The box that holds nothing: any point or box added to it is the new box.
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    /// The smallest box holding every one of `points`.
    pub fn around(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points.into_iter().fold(Aabb::EMPTY, Aabb::with_point)
    }

    /// This box grown to hold `point`.
    pub fn with_point(self, point: DVec3) -> Aabb {
        Aabb {
            min: self.min.min(point),
            max: self.max.max(point),
        }
    }

    /// The smallest box holding both boxes.
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// Whether the box holds nothing.
    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }

    /// The box's extent along each axis (zero or more; zero for an empty box).
    pub fn size(&self) -> DVec3 {
        (self.max - self.min).max(DVec3::ZERO)
    }

    /// The centre of the box.
    pub fn center(&self) -> DVec3 {
        0.5 * (self.min + self.max)
    }

    /// The area of its six faces: a ray through a bigger box is likelier, in
    /// proportion to this area, which is what the surface area heuristic weighs
    /// (chapter 14).
    pub fn surface_area(&self) -> f64 {
        let d = self.size();
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    /// The axis along which the box is longest: 0, 1 or 2 for x, y, z (the first of
    /// equals).
    pub fn longest_axis(&self) -> usize {
        let d = self.size();
        if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        }
    }

    /// The box made larger on every side by a small margin, relative to its size
    /// and to how far it is from the origin: wide enough to hold the rounding
    /// errors of a ray-triangle test, so that a box never turns away a ray that the
    /// triangles inside it would accept. A flat box (a mesh in a plane) gets a
    /// thickness this way.
    pub fn padded(&self) -> Aabb {
        let scale = self.size().max_element()
            + self.min.abs().max(self.max.abs()).max_element();
        let margin = DVec3::splat(1e-9 * scale);
        Aabb {
            min: self.min - margin,
            max: self.max + margin,
        }
    }

    // ANCHOR: entry
    /// Where the ray enters the box, if it meets it between its origin and `t_max`
    /// (a ray that starts inside enters at 0). `inverse` is [`inverse`] of the
    /// ray's direction, worked out once per ray, since a ray meets many boxes.
    ///
    /// The box is the overlap of three slabs, one per axis, such as
    /// `min.x <= x <= max.x`. The ray is inside the x slab for `t` between
    /// `(min.x - o.x) / d.x` and `(max.x - o.x) / d.x` (in either order, as it
    /// goes towards +x or -x), and inside the box where it is inside all three:
    /// from the latest entry to the earliest exit.
    pub fn entry(&self, ray: &Ray, inverse: DVec3, t_max: f64) -> Option<f64> {
        let t0 = (self.min - ray.origin) * inverse;
        let t1 = (self.max - ray.origin) * inverse;
        let near = t0.min(t1).max_element().max(0.0);
        let far = t0.max(t1).min_element().min(t_max);
        (near <= far).then_some(near)
    }
    // ANCHOR_END: entry
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Aabb {
        Aabb::around([DVec3::ZERO, DVec3::ONE])
    }

    #[test]
    fn a_ray_through_the_box_enters_where_it_crosses_the_first_face() {
        let ray = Ray::new(DVec3::new(0.5, 0.5, 5.0), DVec3::NEG_Z);
        assert_eq!(
            unit_box().entry(&ray, inverse(ray.direction), f64::INFINITY),
            Some(4.0)
        );
        assert_eq!(
            unit_box().entry(&ray, inverse(ray.direction), 3.0),
            None,
            "the box is beyond t_max"
        );
    }

    #[test]
    fn a_ray_from_inside_enters_at_zero_and_one_beside_the_box_misses() {
        let inside = Ray::new(DVec3::splat(0.5), DVec3::X);
        assert_eq!(
            unit_box().entry(&inside, inverse(inside.direction), 10.0),
            Some(0.0)
        );
        let beside = Ray::new(DVec3::new(2.0, 0.5, 5.0), DVec3::NEG_Z);
        assert_eq!(
            unit_box().entry(&beside, inverse(beside.direction), 10.0),
            None
        );
        let behind = Ray::new(DVec3::new(0.5, 0.5, 5.0), DVec3::Z);
        assert_eq!(
            unit_box().entry(&behind, inverse(behind.direction), 10.0),
            None
        );
    }

    #[test]
    fn rays_along_an_axis_and_flat_boxes_are_handled() {
        // A flat box in the plane z = 0, and padded: rays in that plane along x,
        // across it, and just above it.
        let flat =
            Aabb::around([DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.0)]);
        let padded = flat.padded();
        let entry = |ray: &Ray| padded.entry(ray, inverse(ray.direction), 10.0);
        let along = Ray::new(DVec3::new(-1.0, 0.5, 0.0), DVec3::X);
        assert!((entry(&along).unwrap() - 1.0).abs() < 1e-8);
        let across = Ray::new(DVec3::new(0.5, 0.5, 1.0), DVec3::NEG_Z);
        assert!((entry(&across).unwrap() - 1.0).abs() < 1e-8);
        let just_above = Ray::new(DVec3::new(-1.0, 0.5, 1e-300), DVec3::X);
        assert!(entry(&just_above).is_some());
        let above = Ray::new(DVec3::new(-1.0, 0.5, 1e-3), DVec3::X);
        assert_eq!(entry(&above), None);
        // On a face of a box with thickness, a ray along the face is inside.
        let on_face = Ray::new(DVec3::new(-1.0, 0.0, 0.5), DVec3::X);
        let unit = Aabb::around([DVec3::ZERO, DVec3::ONE]);
        assert_eq!(
            unit.entry(&on_face, inverse(on_face.direction), 10.0),
            Some(1.0)
        );
        // Without padding, a flat box is met only by rays that cross its plane.
        assert_eq!(
            flat.entry(&across, inverse(across.direction), 10.0),
            Some(1.0)
        );
    }

    #[test]
    fn the_empty_box_grows_to_what_is_added() {
        assert!(Aabb::EMPTY.is_empty());
        let b = Aabb::EMPTY.with_point(DVec3::ONE);
        assert_eq!(b, Aabb::around([DVec3::ONE]));
        assert!(!b.is_empty());
        assert_eq!(b.surface_area(), 0.0);
        assert_eq!(unit_box().surface_area(), 6.0);
        assert_eq!(Aabb::EMPTY.union(unit_box()), unit_box());
        let long = Aabb::around([DVec3::ZERO, DVec3::new(1.0, 3.0, 2.0)]);
        assert_eq!(long.longest_axis(), 1);
    }
}
