//! `stage6_refraction --check-functions N`: the course's check of the chapter's
//! `refract`, run by the stage's own binary (so that `cargo learn check` tries the
//! learner's): N seeded cases, from head on to grazing, into glass and out of it, a
//! third of them past the critical angle, each printed as a line that `cargo learn`
//! compares with the book's. Figure 7 cannot tell a `refract` without total internal
//! reflection from a right one; these cases can. Not part of the listings: the tool's.

use common::DVec3;
use common::random::PixelRng;

use crate::refract;

/// The cases: a unit direction, a unit normal facing it, and the ratio of indices.
pub fn cases(count: u32) -> Vec<(DVec3, DVec3, f64)> {
    (0..count)
        .map(|k| {
            let mut rng = PixelRng::new(6, k, 0, 0);
            let mut unit = || loop {
                let v = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform())
                    * 2.0
                    - 1.0;
                let length = v.length();
                if length > 0.1 && length <= 1.0 {
                    break v / length;
                }
            };
            let n = unit();
            let mut i = unit();
            if i.dot(n) > 0.0 {
                i = -i; // arriving against the normal
            }
            let eta = [1.0 / 1.3, 1.3, 1.0 / 1.5, 1.5, 2.4, 1.0][k as usize % 6];
            (i, n, eta)
        })
        .collect()
}

/// One line per case: `refract K x y z`, or `refract K none`.
pub fn lines(count: u32) -> Vec<String> {
    cases(count)
        .into_iter()
        .enumerate()
        .map(|(k, (i, n, eta))| match refract(i, n, eta) {
            Some(t) => format!("refract {k} {:?} {:?} {:?}", t.x, t.y, t.z),
            None => format!("refract {k} none"),
        })
        .collect()
}

/// What the binary prints with `--check-functions N`.
pub fn main(count: u32) -> std::process::ExitCode {
    for line in lines(count) {
        println!("{line}");
    }
    std::process::ExitCode::SUCCESS
}
