//! The directions the paths draw at their diffuse hits, four at a time (Appendix
//! A part two, step five): chapter 10's direction towards the lamp
//! ([`Cone::sample`]) and chapter 8's cosine-weighted direction
//! ([`cosine_direction`](stage8_indirect::cosine_direction)), each computed for four
//! paths in the four lanes of SIMD registers.
//!
//! Lane by lane these are the chapters' operations, in the chapters' order, on
//! the same numbers: the same sine and cosine of a turn (its table and its short
//! series), the same tangent frame, the same square roots. Every one of them is
//! rounded as the scalar one is (and Rust never fuses a multiply and an add unless
//! asked), so the directions have the same bits; a test compares them with the
//! chapters' functions on many random numbers. The paths draw their random numbers
//! themselves, in their own order, before the directions are made.

use std::f64::consts::TAU;

use common::DVec3;
use common::turns;
use stage10_area_light::Cone;
use wide::f64x4;

type Lanes = f64x4;

/// Four vectors, coordinate by coordinate.
#[derive(Clone, Copy)]
struct Four {
    x: Lanes,
    y: Lanes,
    z: Lanes,
}

impl Four {
    fn of(v: [DVec3; 4]) -> Four {
        Four {
            x: Lanes::from(v.map(|v| v.x)),
            y: Lanes::from(v.map(|v| v.y)),
            z: Lanes::from(v.map(|v| v.z)),
        }
    }

    fn vectors(self) -> [DVec3; 4] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        std::array::from_fn(|i| DVec3::new(x[i], y[i], z[i]))
    }

    /// `a * self`, lane by lane (`f64 * DVec3`).
    fn scaled(self, a: Lanes) -> Four {
        Four {
            x: a * self.x,
            y: a * self.y,
            z: a * self.z,
        }
    }

    fn plus(self, other: Four) -> Four {
        Four {
            x: self.x + other.x,
            y: self.y + other.y,
            z: self.z + other.z,
        }
    }
}

/// [`turns::sin_cos_turns`] in each lane.
fn sin_cos_turns(r: Lanes) -> (Lanes, Lanes) {
    let steps = Lanes::splat(turns::STEPS as f64) * (r - r.floor());
    let k = steps.floor();
    let table = turns::table();
    let entries = k.to_array().map(|k| table[k as usize % turns::STEPS]);
    let sin_k = Lanes::from(entries.map(|(sin, _)| sin));
    let cos_k = Lanes::from(entries.map(|(_, cos)| cos));
    let d = (steps - k) * Lanes::splat(TAU / turns::STEPS as f64);
    let d2 = d * d;
    let c = Lanes::splat;
    let sin_d = d
        * (c(1.0)
            - d2 * (c(1.0 / 6.0) - d2 * (c(1.0 / 120.0) - d2 * c(1.0 / 5040.0))));
    let cos_d = c(1.0) - d2 * (c(0.5) - d2 * (c(1.0 / 24.0) - d2 * c(1.0 / 720.0)));
    (sin_k * cos_d + cos_k * sin_d, cos_k * cos_d - sin_k * sin_d)
}

/// [`tangent_frame`](stage8_indirect::tangent_frame) in each lane.
fn tangent_frame(n: Four) -> (Four, Four) {
    // 1 with the sign of n.z, as `copysign` gives it (-1 for -0).
    let sign =
        n.z.is_sign_negative()
            .select(Lanes::splat(-1.0), Lanes::ONE);
    let a = Lanes::splat(-1.0) / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Four {
            x: Lanes::ONE + sign * n.x * n.x * a,
            y: sign * b,
            z: -sign * n.x,
        },
        Four {
            x: b,
            y: sign + n.y * n.y * a,
            z: -n.y,
        },
    )
}

// ANCHOR: cone_samples
/// [`Cone::sample`] for four cones, given the two numbers each path drew for it
/// (`u1`, then `u2`): the directions and the distances to the lamp.
pub fn cone_samples(
    cones: [&Cone; 4],
    u1: [f64; 4],
    u2: [f64; 4],
) -> [(DVec3, f64); 4] {
    let axis = Four::of(cones.map(|cone| cone.axis));
    let one_minus_cos =
        Lanes::from(u1) * Lanes::from(cones.map(|c| c.one_minus_cos_max));
    let cos = Lanes::ONE - one_minus_cos;
    let sin2 = one_minus_cos * (Lanes::splat(2.0) - one_minus_cos);
    let sin = sin2.sqrt();
    let (sin_phi, cos_phi) = sin_cos_turns(Lanes::from(u2));
    let (t1, t2) = tangent_frame(axis);
    let direction = t1
        .scaled(sin * cos_phi)
        .plus(t2.scaled(sin * sin_phi))
        .plus(axis.scaled(cos));
    let (d, r) = (
        Lanes::from(cones.map(|c| c.distance)),
        Lanes::from(cones.map(|c| c.radius)),
    );
    let across = (r * r - d * d * sin2).max(Lanes::ZERO).sqrt();
    let distance = (d * cos - across).to_array();
    let directions = direction.vectors();
    std::array::from_fn(|i| (directions[i], distance[i]))
}
// ANCHOR_END: cone_samples

/// [`cosine_direction`](stage8_indirect::cosine_direction) about four normals,
/// given the two numbers each path drew for it (`r1`, then `r2`).
pub fn cosine_directions(
    normals: [DVec3; 4],
    r1: [f64; 4],
    r2: [f64; 4],
) -> [DVec3; 4] {
    let n = Four::of(normals);
    let (sin, cos) = sin_cos_turns(Lanes::from(r1));
    let r2 = Lanes::from(r2);
    let across = (Lanes::ONE - r2).sqrt();
    let (t1, t2) = tangent_frame(n);
    t1.scaled(cos * across)
        .plus(t2.scaled(sin * across))
        .plus(n.scaled(r2.sqrt()))
        .vectors()
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::PointLight;
    use common::random::PixelRng;
    use stage8_indirect::cosine_direction;
    use stage10_area_light::Lamp;

    /// A stream that gives `numbers`, then anything.
    fn drawn(rng: &mut PixelRng) -> (f64, f64, PixelRng) {
        let copy = rng.clone();
        (rng.uniform(), rng.uniform(), copy)
    }

    fn bits(v: DVec3) -> [u64; 3] {
        v.to_array().map(f64::to_bits)
    }

    #[test]
    fn four_lamp_directions_are_the_chapters_to_the_bit() {
        let mut rng = PixelRng::new(3, 1, 4, 1);
        for round in 0..20_000 {
            let radius = [8.0, 0.5, 1e-6, 30.0][round % 4];
            let lamp = Lamp::of(&PointLight {
                position: DVec3::new(-10.0, 20.0, 40.0),
                power: 1.0,
                radius,
            })
            .expect("a lamp");
            let point = |rng: &mut PixelRng| {
                let u = |rng: &mut PixelRng| 120.0 * (rng.uniform() - 0.5);
                DVec3::new(u(rng), u(rng), u(rng))
            };
            let cones: [Cone; 4] = std::array::from_fn(|_| {
                loop {
                    if let Some(cone) = Cone::towards(&lamp, point(&mut rng)) {
                        break cone;
                    }
                }
            });
            let mut u1 = [0.0; 4];
            let mut u2 = [0.0; 4];
            let mut plain = [(DVec3::ZERO, 0.0); 4];
            for i in 0..4 {
                let (a, b, mut copy) = drawn(&mut rng);
                (u1[i], u2[i]) = (a, b);
                plain[i] = cones[i].sample(&mut copy);
            }
            let four = cone_samples(std::array::from_fn(|i| &cones[i]), u1, u2);
            for i in 0..4 {
                assert_eq!(bits(four[i].0), bits(plain[i].0), "{:?}", cones[i]);
                assert_eq!(four[i].1.to_bits(), plain[i].1.to_bits());
            }
        }
    }

    #[test]
    fn four_cosine_directions_are_the_chapters_to_the_bit() {
        let mut rng = PixelRng::new(2, 7, 1, 8);
        for round in 0..20_000 {
            let normals: [DVec3; 4] = std::array::from_fn(|i| {
                let v =
                    DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) - 0.5;
                // Normals along the axes too, with both zeros: the frame's sign.
                match (round + i) % 8 {
                    0 => DVec3::Z,
                    1 => DVec3::NEG_Z,
                    2 => DVec3::new(0.0, 1.0, -0.0),
                    3 => DVec3::new(0.0, -1.0, 0.0),
                    _ => v.normalize(),
                }
            });
            let mut r1 = [0.0; 4];
            let mut r2 = [0.0; 4];
            let mut plain = [DVec3::ZERO; 4];
            for i in 0..4 {
                let (a, b, mut copy) = drawn(&mut rng);
                (r1[i], r2[i]) = (a, b);
                plain[i] = cosine_direction(normals[i], &mut copy);
            }
            let four = cosine_directions(normals, r1, r2);
            for i in 0..4 {
                assert_eq!(bits(four[i]), bits(plain[i]), "normal {}", normals[i]);
            }
        }
    }
}
