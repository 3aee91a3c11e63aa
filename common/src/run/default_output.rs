//! Where a stage writes when `--output` is not given: `renders/<stage>.png`, with
//! the options that change the picture in the name, so that the default outputs of
//! different figures do not overwrite each other (`renders/stage8_indirect-samples10.png`,
//! `renders/stage2_spheres-mistake-first-hit.png`). The folder `renders/` is
//! ignored by git.

use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// The folder of default outputs, in the current folder.
pub const FOLDER: &str = "renders";

/// Options that do not change the picture, left out of the name: with their value,
/// and without.
const VALUED: [&str; 3] = ["--output", "-o", "--threads"];
const BARE: [&str; 4] = ["--plain", "--describe", "--help", "--version"];

/// The default output of stage `name` run with `args` (the program's name first).
pub fn default_output(
    name: &str,
    args: impl IntoIterator<Item = OsString>,
) -> PathBuf {
    let args: Vec<String> = args
        .into_iter()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let mut parts = vec![name.to_string()];
    let mut i = 0;
    while i < args.len() {
        let (flag, attached) = match args[i].split_once('=') {
            Some((flag, value)) if flag.starts_with('-') => {
                (flag, Some(value.to_string()))
            }
            _ => (args[i].as_str(), None),
        };
        i += 1;
        let value = attached.or_else(|| {
            let next = args.get(i)?;
            (!next.starts_with("--") && next != "-o").then(|| {
                i += 1;
                next.clone()
            })
        });
        if BARE.contains(&flag) || VALUED.contains(&flag) {
            continue;
        }
        parts.push(part(flag, value.as_deref()));
    }
    Path::new(FOLDER).join(format!("{}.png", parts.join("-")))
}

/// One option as a piece of a file name: `--samples 10` is `samples10`, `--mistake
/// first-hit` is `mistake-first-hit`, `--scene rooms/red.json` is `scene-red`.
fn part(flag: &str, value: Option<&str>) -> String {
    let name = flag.trim_start_matches('-');
    let Some(value) = value else {
        return name.to_string();
    };
    let value = if name == "scene" {
        Path::new(value)
            .file_stem()
            .map_or_else(|| value.to_string(), |s| s.to_string_lossy().into_owned())
    } else {
        value.to_string()
    };
    let clean: String = value
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' {
                c
            } else {
                '-'
            }
        })
        .collect();
    let numeric = clean.starts_with(|c: char| c.is_ascii_digit() || c == '.');
    if numeric {
        format!("{name}{clean}")
    } else {
        format!("{name}-{clean}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn name(args: &[&str]) -> String {
        let args = std::iter::once("stage").chain(args.iter().copied());
        let path = default_output("stage8_indirect", args.map(OsString::from));
        path.to_string_lossy().into_owned()
    }

    #[test]
    fn the_options_that_change_the_picture_are_in_the_name() {
        assert_eq!(name(&[]), "renders/stage8_indirect.png");
        assert_eq!(
            name(&["--samples", "10"]),
            "renders/stage8_indirect-samples10.png"
        );
        assert_eq!(
            name(&["--samples=1000", "--roulette"]),
            "renders/stage8_indirect-samples1000-roulette.png"
        );
        assert_eq!(
            name(&["--mistake", "uniform-density", "--seed", "3"]),
            "renders/stage8_indirect-mistake-uniform-density-seed3.png"
        );
        assert_eq!(
            name(&["--scene", "rooms/red room.json", "--width", "64"]),
            "renders/stage8_indirect-scene-red-room-width64.png"
        );
    }

    #[test]
    fn the_options_that_do_not_change_it_are_not() {
        assert_eq!(
            name(&["--threads", "2", "--plain", "--samples", "10"]),
            "renders/stage8_indirect-samples10.png"
        );
        assert_eq!(
            name(&["--epsilon", "0"]),
            "renders/stage8_indirect-epsilon0.png"
        );
    }
}
