//! `stage10_area_light --check-sampler N`: the course's check of the chapter's cone
//! sampler, run by the stage's own binary (so that `cargo learn check` tries the
//! learner's `Cone::sample`): N directions drawn towards a lamp from each of three
//! points, near, middling and far, counted in the bins of `common::histogram` about
//! each cone's axis, in rings of equal solid angle. Not part of the listings: the
//! tool's.

use common::histogram::{self, BINS};
use common::random::PixelRng;
use common::{DVec3, PointLight};

use crate::{Cone, Lamp};

/// The lamp the directions are drawn towards.
pub fn lamp() -> Lamp {
    let light = PointLight {
        position: DVec3::new(1.0, 2.0, 3.0),
        power: 1.0,
        radius: 2.0,
    };
    Lamp::of(&light).expect("a lamp")
}

/// The points the directions are drawn from: 2.5, 6 and 40 radii from the centre.
pub fn points() -> [DVec3; 3] {
    let centre = lamp().ball.center;
    [
        centre + DVec3::new(5.0, 0.0, 0.0),
        centre + DVec3::new(-4.0, 8.0, 8.0),
        centre + DVec3::new(0.0, -80.0, 0.0),
    ]
}

/// The counts of `draws` directions from each point, one point after the other.
pub fn counts(draws: u32) -> Vec<u64> {
    let lamp = lamp();
    let mut counts = vec![0; BINS * 3];
    for (k, point) in points().into_iter().enumerate() {
        let cone = Cone::towards(&lamp, point).expect("outside the lamp");
        let cos_max = 1.0 - cone.one_minus_cos_max;
        for i in 0..draws {
            let mut rng = PixelRng::new(10, k as u32, 1, i);
            let (d, _) = cone.sample(&mut rng);
            counts[k * BINS + histogram::bin(d, cone.axis, cos_max, true)] += 1;
        }
    }
    counts
}

/// What the binary prints with `--check-sampler N`.
pub fn main(draws: u32) -> std::process::ExitCode {
    println!("{}", histogram::line("Cone::sample", &counts(draws)));
    std::process::ExitCode::SUCCESS
}
