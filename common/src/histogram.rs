//! Histograms of random directions, for the course's checks of a learner's samplers
//! (`--check-sampler` in the stages that draw directions): the same binning on both
//! sides, the learner's binary and the reference, so that two samplers can be
//! compared by their counts. Not part of any chapter.

use glam::DVec3;

/// Bands of `cos^2` of the angle from the axis, and sectors around it.
pub const BANDS: usize = 8;
/// Sectors around the axis.
pub const SECTORS: usize = 8;
/// Bins of one axis: the bands times the sectors, and one for directions on the
/// axis's other side.
pub const BINS: usize = BANDS * SECTORS + 1;

/// The bin of direction `d` about the unit `axis` whose cone, if any, reaches
/// `cos_max` (1 - `cos_max` split into bands of equal `cos^2`: for a direction drawn
/// with the cosine law about the axis, every band holds the same share; for one drawn
/// evenly over a cone, likewise with bands of equal `cos`): the band, the sector
/// around the axis in a frame of its own, or the last bin if `d` points away.
pub fn bin(d: DVec3, axis: DVec3, cos_max: f64, by_cos: bool) -> usize {
    let cos = d.dot(axis);
    if cos <= 0.0 || cos < cos_max - 1e-12 {
        return BINS - 1;
    }
    let along = if by_cos {
        (1.0 - cos) / (1.0 - cos_max).max(f64::MIN_POSITIVE)
    } else {
        (1.0 - cos * cos) / (1.0 - cos_max * cos_max).max(f64::MIN_POSITIVE)
    };
    let band = ((along * BANDS as f64) as usize).min(BANDS - 1);
    let helper = if axis.x.abs() < 0.9 {
        DVec3::X
    } else {
        DVec3::Y
    };
    let t = axis.cross(helper).normalize();
    let b = axis.cross(t);
    let turn = libm::atan2(d.dot(b), d.dot(t)) / std::f64::consts::TAU + 0.5;
    let sector = ((turn * SECTORS as f64) as usize).min(SECTORS - 1);
    band * SECTORS + sector
}

/// Cells across a side of the grid of [`grid_bin`].
pub const CELLS: usize = 12;

/// The bin of a point `(x, y)` in a grid of `CELLS` x `CELLS` over the square from
/// `-half` to `half` on each side, or the last bin (`CELLS^2`) if outside it.
pub fn grid_bin((x, y): (f64, f64), half: f64) -> usize {
    let cell = |v: f64| {
        let at = (v + half) / (2.0 * half) * CELLS as f64;
        (at >= 0.0 && at < CELLS as f64).then_some(at as usize)
    };
    match (cell(x), cell(y)) {
        (Some(i), Some(j)) => j * CELLS + i,
        _ => CELLS * CELLS,
    }
}

/// The line a stage prints for the counts of one sampler: its name, then the counts.
pub fn line(name: &str, counts: &[u64]) -> String {
    let numbers: Vec<String> = counts.iter().map(u64::to_string).collect();
    format!("{name} {}", numbers.join(" "))
}

/// Reads a line written by [`line`]: the sampler's name and its counts.
pub fn parse(text: &str) -> Option<(String, Vec<u64>)> {
    let mut words = text.split_whitespace();
    let name = words.next()?.to_string();
    let counts = words
        .map(|w| w.parse().ok())
        .collect::<Option<Vec<u64>>>()?;
    Some((name, counts))
}

/// Where bin `index` of a histogram of directions is, in words: which axis, and where
/// about it (`band` says it of the band), or on its wrong side.
pub fn place(
    index: usize,
    axis_name: &str,
    band: fn(usize, &str) -> String,
) -> String {
    let (axis, bin) = (index / BINS, index % BINS);
    let axis_name = format!("{axis_name} {}", axis + 1);
    if bin == BINS - 1 {
        return format!("outside the cone or hemisphere of {axis_name}");
    }
    let (ring, sector) = (bin / SECTORS, bin % SECTORS);
    format!(
        "{} (sector {} of {SECTORS} around it)",
        band(ring, &axis_name),
        sector + 1
    )
}

/// The angles of band `band` of equal `sin^2` (a cosine-law sampler's bands).
pub fn cosine_bands(band: usize) -> (f64, f64) {
    let edge = |b: usize| libm::asin((b as f64 / BANDS as f64).sqrt()).to_degrees();
    (edge(band), edge(band + 1))
}

/// Where bin `index` of a cosine sampler's counts is.
pub fn cosine_place(index: usize) -> String {
    place(index, "normal", cosine_band)
}

/// Where bin `index` of a cone sampler's counts is.
pub fn cone_place(index: usize) -> String {
    place(index, "cone", cone_band)
}

/// Where bin `index` of a grid of points ([`grid_bin`]) is: its
/// cell, counted from the bottom left, or outside the grid.
pub fn grid_place(index: usize) -> String {
    if index >= CELLS * CELLS {
        return "outside the square the check counts in".to_string();
    }
    let (column, row) = (index % CELLS, index / CELLS);
    let middle = |v: usize| 2.0 * (v as f64 + 0.5) / CELLS as f64 - 1.0;
    format!(
        "near ({:.2}, {:.2}) of the square the check counts in (-1 to 1 each way)",
        middle(column),
        middle(row)
    )
}

/// A cosine-law band in words: "from 41 to 48 degrees from normal 2".
pub fn cosine_band(band: usize, axis: &str) -> String {
    let (from, to) = cosine_bands(band);
    format!("from {from:.0} to {to:.0} degrees from {axis}")
}

/// A ring of a cone in words: "in ring 3 of 8 of equal solid angle, from the axis of
/// cone 2 out".
pub fn cone_band(band: usize, axis: &str) -> String {
    format!(
        "in ring {} of {BANDS} of equal solid angle, counted from the axis of {axis} out to its rim",
        band + 1
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_direction_falls_in_its_band_and_sector_and_a_line_reads_back() {
        assert_eq!(bin(DVec3::NEG_Z, DVec3::Z, 0.0, false), BINS - 1);
        let near_axis = DVec3::new(0.01, 0.0, 1.0).normalize();
        assert!(bin(near_axis, DVec3::Z, 0.0, false) < SECTORS);
        let grazing = DVec3::new(1.0, 0.0, 0.01).normalize();
        assert!(bin(grazing, DVec3::Z, 0.0, false) >= (BANDS - 1) * SECTORS);
        let text = line("cosine_direction", &[1, 2, 30]);
        assert_eq!(
            parse(&text),
            Some(("cosine_direction".to_string(), vec![1, 2, 30]))
        );
    }
}
