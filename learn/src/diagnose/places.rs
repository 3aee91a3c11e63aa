//! Where two images differ, surface by surface.

use super::{Evidence, factor::ratio};

/// The surfaces with the most pixels among those that `pick` selects, as "floor, back".
pub(super) fn surfaces_of(e: &Evidence, pick: impl Fn(u32, u32) -> bool) -> String {
    let (width, height) = e.reference.dimensions();
    let mut counts = vec![0usize; e.surfaces.count()];
    for y in 0..height {
        for x in 0..width {
            if pick(x, y) {
                counts[e.surfaces.at(x, y)] += 1;
            }
        }
    }
    let total: usize = counts.iter().sum();
    let mut order: Vec<usize> = (0..counts.len())
        .filter(|&i| counts[i] * 20 >= total.max(1))
        .collect();
    order.sort_by_key(|&i| std::cmp::Reverse(counts[i]));
    let names: Vec<&str> =
        order.iter().take(4).map(|&i| e.surfaces.name(i)).collect();
    names.join(", ")
}

/// Where the pixels that differ are, surface by surface: "floor: 1,904 of its 98,112 pixels
/// (1.9 %), yours 1.31 times as bright".
pub fn places(e: &Evidence) -> Vec<String> {
    let (width, height) = e.reference.dimensions();
    let sizes = e.surfaces.sizes();
    let mut differing = vec![0usize; sizes.len()];
    for y in 0..height {
        for x in 0..width {
            if e.comparison.mask[(y * width + x) as usize] {
                differing[e.surfaces.at(x, y)] += 1;
            }
        }
    }
    let mut order: Vec<usize> =
        (0..sizes.len()).filter(|&i| differing[i] > 0).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(differing[i]));
    order
        .iter()
        .take(5)
        .map(|&i| {
            let share = 100.0 * differing[i] as f64 / sizes[i].max(1) as f64;
            let mut line = format!(
                "{}: {} of its {} pixels ({share:.1} %)",
                e.surfaces.name(i),
                thousands(differing[i]),
                thousands(sizes[i])
            );
            if let Some(linear) = e.yours_linear {
                let on = |p: usize| {
                    e.surfaces.at(p as u32 % width, p as u32 / width) == i
                };
                if let Some((median, consistent)) =
                    ratio(e.reference_linear, linear, on)
                    && (median - 1.0).abs() > 0.02
                    && consistent > 0.8
                {
                    line.push_str(&format!(", yours {median:.2} times as bright"));
                }
            }
            line
        })
        .collect()
}

/// `12345` as `12,345`.
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, d) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(d);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thousands_are_grouped() {
        assert_eq!(thousands(0), "0");
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1000), "1,000");
        assert_eq!(thousands(262144), "262,144");
    }
}
