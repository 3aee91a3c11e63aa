//! Finding chapters and functions of the table by what a learner types.

use crate::chapters::{CHAPTERS, Chapter, Function};
use crate::error::Failure;

/// The chapter of that number.
pub fn chapter(number: u32) -> Result<&'static Chapter, Failure> {
    CHAPTERS.iter().find(|c| c.number == number).ok_or_else(|| {
        let last = CHAPTERS.last().map_or(0, |c| c.number);
        Failure::usage(format!(
            "there is no chapter {number} to write: the chapters are 1 to {last}"
        ))
    })
}

/// The chapter after `number`, if any.
pub fn next_chapter(number: u32) -> Option<&'static Chapter> {
    CHAPTERS.iter().find(|c| c.number == number + 1)
}

/// The short name of a function: `intersect` for `Sphere::intersect`.
pub fn short_name(function: &Function) -> &'static str {
    function
        .name
        .rsplit_once("::")
        .map_or(function.name, |(_, name)| name)
}

/// The name that finds the function whatever the chapter: `Sphere::intersect` and
/// `light_visible` as they are, `stage4_shadows::radiance` for a name several chapters share.
pub fn unique_name(chapter: &Chapter, function: &Function) -> String {
    let shared = all()
        .filter(|(_, other)| short_name(other) == short_name(function))
        .count()
        > 1;
    if shared && !function.name.contains("::") {
        format!("{}::{}", chapter.stage, function.name)
    } else {
        function.name.to_string()
    }
}

/// Every function of the table, with its chapter.
pub fn all() -> impl Iterator<Item = (&'static Chapter, &'static Function)> {
    CHAPTERS
        .iter()
        .flat_map(|c| c.functions.iter().map(move |f| (c, f)))
}

/// The function a learner names: `intersect`, `Sphere::intersect`, `stage4_shadows::radiance`.
/// A name several chapters share is taken from `chapter` if given, else from `preferred`
/// (the chapter of the learner's copy), and otherwise refused with the names to use.
pub fn function(
    name: &str,
    chapter: Option<u32>,
    preferred: Option<u32>,
) -> Result<(&'static Chapter, &'static Function), Failure> {
    if let Some(number) = chapter {
        self::chapter(number)?;
    }
    let matches = |c: &Chapter, f: &Function| {
        let qualified = format!("{}::{}", c.stage, f.name);
        let in_chapter = chapter.is_none_or(|n| n == c.number);
        in_chapter && (f.name == name || short_name(f) == name || qualified == name)
    };
    let found: Vec<_> = all().filter(|(c, f)| matches(c, f)).collect();
    match found.as_slice() {
        [] => Err(Failure::usage(match chapter {
            Some(n) => {
                format!(
                    "chapter {n} has no function {name} to write (`learn list` shows them)"
                )
            }
            None => format!(
                "no chapter has a function {name} to write (`learn list` shows them)"
            ),
        })),
        [one] => Ok(*one),
        several => {
            if let Some(one) =
                several.iter().find(|(c, _)| Some(c.number) == preferred)
            {
                return Ok(*one);
            }
            let names: Vec<String> = several
                .iter()
                .map(|(c, f)| {
                    format!("{} (chapter {})", unique_name(c, f), c.number)
                })
                .collect();
            Err(Failure::usage(format!(
                "several chapters have a function {name}: say which, {}",
                names.join(", ")
            )))
        }
    }
}

/// Where the book explains a function: `chapter 4, "Shadows"` for a chapter's opening,
/// `chapter 1, section "A ray through each pixel"` for a section of it.
pub fn place(chapter: &Chapter, function: &Function) -> String {
    let opening = format!("Chapter {}: {}", chapter.number, chapter.title);
    if function.section == opening {
        format!("chapter {}, \"{}\"", chapter.number, chapter.title)
    } else {
        format!(
            "chapter {}, section \"{}\"",
            chapter.number, function.section
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_found_short_long_or_by_chapter() {
        let (c, f) = function("Sphere::intersect", None, None).unwrap();
        assert_eq!((c.number, f.name), (1, "Sphere::intersect"));
        // Chapter 13's triangle has one too: the copy's chapter says which.
        let (c, _) = function("intersect", None, Some(1)).unwrap();
        assert_eq!(c.number, 1);
        let (c, f) = function("intersect", None, Some(13)).unwrap();
        assert_eq!(
            (c.number, f.file),
            (13, "stages/stage13_meshes/src/triangle.rs")
        );
        let (c, _) = function("stage13_meshes::intersect", None, None).unwrap();
        assert_eq!(c.number, 13);
        let (c, _) = function("stage4_shadows::radiance", None, None).unwrap();
        assert_eq!(c.number, 4);
        let (c, _) = function("radiance", Some(6), None).unwrap();
        assert_eq!(c.number, 6);
        let (c, _) = function("radiance", None, Some(5)).unwrap();
        assert_eq!(c.number, 5);
        let shared = function("radiance", None, Some(2)).unwrap_err();
        assert!(
            shared
                .message
                .contains("stage4_shadows::radiance (chapter 4)")
        );
        assert!(function("radiance", Some(7), None).is_err());
        assert!(function("nothing", None, None).is_err());
        assert!(function("radiance", Some(99), None).is_err());
    }

    #[test]
    fn places_name_the_chapter_and_section() {
        let (c, f) = function("light_visible", None, None).unwrap();
        assert_eq!(place(c, f), "chapter 4, \"Shadows\"");
        let (c, f) = function("through_pixel", None, None).unwrap();
        assert_eq!(
            place(c, f),
            "chapter 1, section \"A ray through each pixel\""
        );
    }
}
