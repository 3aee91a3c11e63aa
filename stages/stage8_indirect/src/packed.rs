//! The spheres of a scene packed for Appendix A's fast engine, and the two
//! questions it asks of them: which one does a ray meet first, and does anything
//! lie on a ray before a given distance.
//!
//! These two queries are where a path tracer spends most of its time, so they are
//! written for speed (the book's appendix on speed tells the story). The spheres
//! are kept packed four at a time, coordinate by coordinate ("structure of
//! arrays"), and each query tests four spheres at once with no branch inside the
//! group, which the compiler turns into SIMD instructions. The arithmetic is
//! exactly that of [`Sphere::intersect`], operation for operation, so the packed
//! queries give the same bits as testing the spheres one by one (a test checks it).

use std::sync::OnceLock;

use common::{DVec3, Ray, Sphere};
use wide::f64x4;

/// Spheres tested together: one SIMD register of four 64-bit floats (AVX).
const LANES: usize = 4;

type Lanes = f64x4;

/// The spheres of a scene, packed: their indices are their places in the scene's
/// list.
#[derive(Clone, Debug, Default)]
pub struct Packed {
    packed: Vec<Group>,
    /// Each sphere's centre and squared radius, for the query of four rays at once.
    scalars: Vec<[f64; 4]>,
    /// The spheres as seen from the light, made at the first shadow query.
    outlooks: OnceLock<Outlooks>,
}

/// Four spheres, coordinate by coordinate. Unused lanes hold a sphere no ray can
/// hit.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Group {
    x: Lanes,
    y: Lanes,
    z: Lanes,
    radius2: Lanes,
    /// The index of each lane's sphere in the list, as a float (a lane of the same
    /// register).
    index: Lanes,
}

/// A ray's origin and direction, each coordinate repeated in every lane.
struct Spread {
    origin: [Lanes; 3],
    direction: [Lanes; 3],
}

impl Spread {
    fn new(ray: &Ray) -> Self {
        let (o, d) = (ray.origin, ray.direction);
        Spread {
            origin: [Lanes::splat(o.x), Lanes::splat(o.y), Lanes::splat(o.z)],
            direction: [Lanes::splat(d.x), Lanes::splat(d.y), Lanes::splat(d.z)],
        }
    }
}

impl Group {
    /// For each sphere of the group, the distance along the ray to its hit as
    /// `Sphere::intersect` computes it, or infinity for a miss.
    #[inline(always)]
    fn distances(&self, ray: &Spread) -> Lanes {
        let [ox, oy, oz] = [
            ray.origin[0] - self.x,
            ray.origin[1] - self.y,
            ray.origin[2] - self.z,
        ];
        let [dx, dy, dz] = ray.direction;
        let b = dx * ox + dy * oy + dz * oz;
        let k = (ox * ox + oy * oy + oz * oz) - self.radius2;
        let discriminant = b * b - k;
        let root = discriminant.fast_max(Lanes::ZERO).sqrt(); // no NaN here: fast_max is exact
        let near = -b - root;
        let far = -b + root;
        let infinity = Lanes::splat(f64::INFINITY);
        let nearest = near
            .simd_gt(Lanes::ZERO)
            .select(near, far.simd_gt(Lanes::ZERO).select(far, infinity));
        discriminant.simd_lt(Lanes::ZERO).select(infinity, nearest)
    }
}

/// For each lane, whether the sphere meets the segment `o + t a`, `0 < t < 1`, from
/// `b = <a, o - c>`, `k = |o - c|^2 - r^2` and `a2 = |a|^2`: `Sphere::intersect`'s
/// question for a segment, answered without square root or division.
///
/// The roots are `t = (-b -+ sqrt(disc)) / a2` with `disc = b^2 - a2 k`. With
/// `m = -b - a2`, a root lies before the end of the segment when `m < 0` or
/// `m^2 < disc` for the near root, and when `m < 0` and `disc < m^2` for the far
/// one. The near root is the hit when the segment starts outside the sphere
/// (`k > 0`) and the sphere is ahead (`b < 0`); the far one when it starts inside
/// (`k <= 0`).
#[inline(always)]
fn crosses(b: Lanes, k: Lanes, a2: Lanes) -> Lanes {
    let discriminant = b * b - a2 * k;
    let m = -b - a2;
    let m2 = m * m;
    let zero = Lanes::ZERO;
    let before = m.simd_lt(zero);
    let ahead = b.simd_lt(zero);
    let near_hit =
        ahead & discriminant.simd_ge(zero) & (before | m2.simd_lt(discriminant));
    let far_hit = (ahead | k.simd_lt(zero)) & before & discriminant.simd_lt(m2);
    k.simd_gt(zero).select(near_hit, far_hit)
}

impl Group {
    /// For each sphere of the group, whether the ray meets it closer than
    /// `distance`: its hit's distance as `Sphere::intersect` computes it, to the
    /// bit ([`Group::distances`]), below `distance`. (Chapter 4's question, with
    /// its rounding: asked without the square root, as the light's end asks it, a
    /// ray that starts on a sphere, with no offset, would be answered otherwise.)
    #[inline(always)]
    fn closer_than(&self, ray: &Spread, distance: Lanes) -> Lanes {
        self.distances(ray).simd_lt(distance)
    }
}

/// Four spheres as seen from a fixed point (the light): the vector from each centre
/// to the point, and its squared length minus the squared radius. Every shadow ray
/// ends at the light, so these are the same for all of them and are computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Outlook {
    x: Lanes,
    y: Lanes,
    z: Lanes,
    k: Lanes,
}

impl Outlook {
    /// The group of spheres as seen from `from`.
    #[inline(always)]
    fn of(group: &Group, from: DVec3) -> Self {
        let x = Lanes::splat(from.x) - group.x;
        let y = Lanes::splat(from.y) - group.y;
        let z = Lanes::splat(from.z) - group.z;
        let k = (x * x + y * y + z * z) - group.radius2;
        Outlook { x, y, z, k }
    }

    /// Whether a sphere of the group crosses the segment from the point it is seen
    /// from to that point plus `along` (`a2` the squared length of `along`, every
    /// value in each lane).
    #[inline(always)]
    fn crossed_by(&self, along: [Lanes; 3], a2: Lanes) -> bool {
        let b = along[0] * self.x + along[1] * self.y + along[2] * self.z;
        crosses(b, self.k, a2).any()
    }
}

/// The spheres as seen from one point, kept for the shadow rays towards it.
#[derive(Clone, Debug, PartialEq)]
struct Outlooks {
    from: DVec3,
    groups: Vec<Outlook>,
}

/// The segment from `from` to `to`, as [`Outlook::crossed_by`] takes it.
fn segment(from: DVec3, to: DVec3) -> ([Lanes; 3], Lanes) {
    let along = to - from;
    let lanes = [
        Lanes::splat(along.x),
        Lanes::splat(along.y),
        Lanes::splat(along.z),
    ];
    (lanes, Lanes::splat(along.length_squared()))
}

fn pack(list: &[Sphere]) -> Vec<Group> {
    list.chunks(LANES)
        .enumerate()
        .map(|(group, chunk)| {
            // Unused lanes: an infinitely negative squared radius makes the
            // discriminant negative whatever the ray, so they are never hit.
            let mut x = [0.0; LANES];
            let mut y = [0.0; LANES];
            let mut z = [0.0; LANES];
            let mut radius2 = [f64::NEG_INFINITY; LANES];
            for (lane, sphere) in chunk.iter().enumerate() {
                x[lane] = sphere.center.x;
                y[lane] = sphere.center.y;
                z[lane] = sphere.center.z;
                radius2[lane] = sphere.radius * sphere.radius;
            }
            let index = std::array::from_fn(|lane| (group * LANES + lane) as f64);
            Group {
                x: x.into(),
                y: y.into(),
                z: z.into(),
                radius2: radius2.into(),
                index: Lanes::from(index),
            }
        })
        .collect()
}

impl Packed {
    /// The spheres of `list`, packed.
    pub fn of(list: &[Sphere]) -> Self {
        Packed {
            packed: pack(list),
            scalars: list
                .iter()
                .map(|s| [s.center.x, s.center.y, s.center.z, s.radius * s.radius])
                .collect(),
            outlooks: OnceLock::new(),
        }
    }

    // ANCHOR: closest
    /// Index and distance of the sphere the ray meets first, if any. Of spheres hit
    /// at exactly the same distance, the first in the list wins.
    pub fn closest(&self, ray: &Ray) -> Option<(usize, f64)> {
        let spread = Spread::new(ray);
        // Lane by lane, the nearest distance so far and the index of its sphere.
        let mut best_t = Lanes::splat(f64::INFINITY);
        let mut best_index = Lanes::ZERO;
        for group in &self.packed {
            let t = group.distances(&spread);
            let nearer = t.simd_lt(best_t);
            best_t = nearer.select(t, best_t);
            best_index = nearer.select(group.index, best_index);
        }
        // Across the lanes, pair by pair: the nearer hit, or of two at the same
        // distance, the sphere first in the list. Written without branches (`&`,
        // `|` rather than `&&`, `||`), which random rays would mispredict.
        let (t, index) = (best_t.to_array(), best_index.to_array());
        let pick = |(ta, ia): (f64, f64), (tb, ib): (f64, f64)| {
            let b_wins = (tb < ta) | ((tb == ta) & (ib < ia));
            if b_wins { (tb, ib) } else { (ta, ia) }
        };
        let (t, index) = pick(
            pick((t[0], index[0]), (t[1], index[1])),
            pick((t[2], index[2]), (t[3], index[3])),
        );
        (t < f64::INFINITY).then_some((index as usize, t))
    }
    // ANCHOR_END: closest

    // ANCHOR: closest_of_four
    /// [`closest`](Self::closest) for four rays at once, one in each SIMD lane:
    /// every sphere is tested against the four rays together. The same arithmetic,
    /// lane by lane, so the same answers as four calls of `closest`.
    pub fn closest_of_four(&self, rays: &[Ray; 4]) -> [Option<(usize, f64)>; 4] {
        let lanes = |f: fn(&Ray) -> f64| {
            Lanes::from([f(&rays[0]), f(&rays[1]), f(&rays[2]), f(&rays[3])])
        };
        let (ox, oy, oz) = (
            lanes(|r| r.origin.x),
            lanes(|r| r.origin.y),
            lanes(|r| r.origin.z),
        );
        let (dx, dy, dz) = (
            lanes(|r| r.direction.x),
            lanes(|r| r.direction.y),
            lanes(|r| r.direction.z),
        );
        let mut best_t = Lanes::splat(f64::INFINITY);
        let mut best_index = Lanes::ZERO;
        for (index, &[cx, cy, cz, radius2]) in self.scalars.iter().enumerate() {
            let (ocx, ocy, ocz) = (
                ox - Lanes::splat(cx),
                oy - Lanes::splat(cy),
                oz - Lanes::splat(cz),
            );
            let b = dx * ocx + dy * ocy + dz * ocz;
            let k = (ocx * ocx + ocy * ocy + ocz * ocz) - Lanes::splat(radius2);
            let discriminant = b * b - k;
            let root = discriminant.fast_max(Lanes::ZERO).sqrt();
            let near = -b - root;
            let t = near.simd_gt(Lanes::ZERO).select(near, -b + root);
            // A hit if the discriminant is not negative and the chosen root is
            // ahead; strictly nearer than the best so far, so that of two spheres
            // at the same distance the first one stays.
            let nearer = discriminant.simd_ge(Lanes::ZERO)
                & t.simd_gt(Lanes::ZERO)
                & t.simd_lt(best_t);
            best_t = nearer.select(t, best_t);
            best_index = nearer.select(Lanes::splat(index as f64), best_index);
        }
        let (t, index) = (best_t.to_array(), best_index.to_array());
        std::array::from_fn(|lane| {
            (t[lane] < f64::INFINITY).then_some((index[lane] as usize, t[lane]))
        })
    }
    // ANCHOR_END: closest_of_four

    // ANCHOR: any_between
    /// Whether a sphere crosses the segment between `light` and `point`: the
    /// question a shadow ray from `point` asks, answered from the light's end. That
    /// end is the same for every shadow ray, so its part of the work is done once,
    /// for the first light asked about, and kept; any other light is seen afresh,
    /// group by group, without allocating.
    pub fn any_between(&self, light: DVec3, point: DVec3) -> bool {
        let (along, a2) = segment(light, point);
        let kept = self.outlooks.get_or_init(|| Outlooks {
            from: light,
            groups: self.packed.iter().map(|g| Outlook::of(g, light)).collect(),
        });
        if kept.from == light {
            kept.groups.iter().any(|o| o.crossed_by(along, a2))
        } else {
            self.packed
                .iter()
                .any(|g| Outlook::of(g, light).crossed_by(along, a2))
        }
    }
    // ANCHOR_END: any_between

    /// Whether some sphere meets the ray at a distance less than `distance`. It
    /// stops at the first group of spheres with such a hit.
    pub fn any_closer_than(&self, ray: &Ray, distance: f64) -> bool {
        let spread = Spread::new(ray);
        let distance = Lanes::splat(distance);
        let mut closer = Lanes::ZERO.simd_lt(Lanes::ZERO);
        for group in &self.packed {
            closer |= group.closer_than(&spread, distance);
        }
        closer.any()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::Material;
    use common::random::PixelRng;

    /// The closest hit the plain way: every sphere, one by one.
    fn closest_one_by_one(list: &[Sphere], ray: &Ray) -> Option<(usize, f64)> {
        let mut closest: Option<(usize, f64)> = None;
        for (index, sphere) in list.iter().enumerate() {
            if let Some(t) = sphere.intersect(ray)
                && closest.is_none_or(|(_, best)| t < best)
            {
                closest = Some((index, t));
            }
        }
        closest
    }

    fn random_spheres(rng: &mut PixelRng, count: usize) -> Vec<Sphere> {
        (0..count)
            .map(|_| {
                let center =
                    DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 40.0
                        - 20.0;
                Sphere::new("", center, 0.5 + 8.0 * rng.uniform(), Material::Mirror)
            })
            .collect()
    }

    fn random_ray(rng: &mut PixelRng) -> Ray {
        let origin =
            DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 60.0 - 30.0;
        let direction =
            DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) - 0.5;
        Ray::new(origin, direction.normalize())
    }

    #[test]
    fn the_packed_queries_agree_bit_for_bit_with_the_spheres_one_by_one() {
        let mut rng = PixelRng::new(5, 0, 0, 0);
        for count in [0, 1, 3, 4, 5, 9, 13] {
            let list = random_spheres(&mut rng, count);
            let spheres = Packed::of(&list);
            for _ in 0..2000 {
                let ray = random_ray(&mut rng);
                let packed = spheres.closest(&ray);
                let plain = closest_one_by_one(&list, &ray);
                assert_eq!(
                    packed.map(|(i, t)| (i, t.to_bits())),
                    plain.map(|(i, t)| (i, t.to_bits()))
                );
                let distance = 60.0 * rng.uniform();
                let blocked = list
                    .iter()
                    .any(|s| s.intersect(&ray).is_some_and(|t| t < distance));
                assert_eq!(spheres.any_closer_than(&ray, distance), blocked);
            }
        }
    }

    #[test]
    fn four_rays_at_once_get_the_answers_of_four_rays_one_by_one() {
        let mut rng = PixelRng::new(6, 0, 0, 0);
        for count in [0, 1, 4, 9, 13] {
            let spheres = Packed::of(&random_spheres(&mut rng, count));
            for _ in 0..500 {
                let rays = [0; 4].map(|_| random_ray(&mut rng));
                let one_by_one = rays.map(|ray| {
                    spheres.closest(&ray).map(|(i, t)| (i, t.to_bits()))
                });
                let at_once = spheres
                    .closest_of_four(&rays)
                    .map(|hit| hit.map(|(i, t)| (i, t.to_bits())));
                assert_eq!(at_once, one_by_one);
            }
        }
    }

    #[test]
    fn a_second_light_gets_the_answers_it_would_get_as_the_first() {
        let mut rng = PixelRng::new(7, 0, 0, 0);
        let list = random_spheres(&mut rng, 9);
        let spheres = Packed::of(&list);
        let first = DVec3::new(0.0, 25.0, 0.0);
        for _ in 0..500 {
            let point = random_ray(&mut rng).origin;
            let light = random_ray(&mut rng).origin;
            let fresh = Packed::of(&list);
            assert_eq!(
                spheres.any_between(first, point),
                fresh.any_between(first, point)
            );
            let fresh = Packed::of(&list);
            assert_eq!(
                spheres.any_between(light, point),
                fresh.any_between(light, point),
                "light {light}, point {point}"
            );
        }
    }

    #[test]
    fn of_two_spheres_at_the_same_distance_the_first_wins() {
        let sphere =
            Sphere::new("", DVec3::new(0.0, 0.0, -10.0), 1.0, Material::Mirror);
        for count in [2, 5, 8] {
            let spheres = Packed::of(&vec![sphere.clone(); count]);
            let (index, _) = spheres
                .closest(&Ray::new(DVec3::ZERO, DVec3::NEG_Z))
                .unwrap();
            assert_eq!(index, 0);
        }
    }
}
