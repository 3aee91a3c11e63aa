//! A function's body replaced by `todo!()`, and the reference body put back: the signature and
//! doc comment stay as they are, so the copy still compiles.

use std::path::Path;

use crate::chapters::{Chapter, Function};
use crate::error::Failure;
use crate::lookup::{place, unique_name};
use crate::source::{self, FoundFn, NotFound};

/// The text `todo!()` bodies say, which the check looks for in a stage's panic.
pub const MARKER: &str = "write ";

/// Finds the function in `text`, the contents of `path`, or says why it cannot.
pub fn locate(
    text: &str,
    path: &Path,
    function: &Function,
) -> Result<FoundFn, Failure> {
    source::find(text, function.name).map_err(|why| match why {
        NotFound::Syntax(message, line) => Failure::usage(format!(
            "{}:{line}: not valid Rust ({message}); fix it first",
            path.display()
        )),
        NotFound::Missing => Failure::usage(format!(
            "{}: no function {} (was it renamed or deleted?)",
            path.display(),
            function.name
        )),
    })
}

/// The body a learner starts from: a comment that says where the book explains it, the
/// arguments marked as used (so that they do not warn until the learner uses them), and a
/// `todo!()` that names the function.
pub fn todo_body(
    chapter: &Chapter,
    function: &Function,
    found: &FoundFn,
    indent: &str,
) -> String {
    let inner = format!("{indent}    ");
    let mut body = String::from("{\n");
    body.push_str(&format!(
        "{inner}// Yours to write: the book's {}. Stuck? `cargo learn hint {}`\n",
        place(chapter, function),
        unique_name(chapter, function)
    ));
    match found.arguments.as_slice() {
        [] => {}
        [one] => body.push_str(&format!(
            "{inner}let _ = {one}; // delete this line when you use it\n"
        )),
        several => body.push_str(&format!(
            "{inner}let _ = ({}); // delete this line when you use them\n",
            several.join(", ")
        )),
    }
    body.push_str(&format!(
        "{inner}todo!(\"{MARKER}{} ({})\")\n",
        unique_name(chapter, function),
        place(chapter, function).replace('"', "\\\"")
    ));
    body.push_str(indent);
    body.push('}');
    body
}

/// `text` with the function's body replaced by its `todo!()` body.
pub fn blank(
    text: &str,
    path: &Path,
    chapter: &Chapter,
    function: &Function,
) -> Result<String, Failure> {
    let found = locate(text, path, function)?;
    let indent = source::indentation(text, found.body.end - 1);
    let body = todo_body(chapter, function, &found, indent);
    Ok(splice(text, &found, &body))
}

/// `text` with the function's body replaced by `body`.
pub fn splice(text: &str, found: &FoundFn, body: &str) -> String {
    let mut out = String::with_capacity(text.len() + body.len());
    out.push_str(&text[..found.body.start]);
    out.push_str(body);
    out.push_str(&text[found.body.end..]);
    out
}

/// Whether a body is still (or again) to be written.
pub fn is_todo(body: &str) -> bool {
    body.contains("todo!(")
}

/// Whether the function's body in `text` is exactly the `todo!()` body that `new` or
/// `next` wrote: nothing of the learner's in it. A body they touched, even one that still
/// has a `todo!()` in it, is theirs.
pub fn is_untouched(
    text: &str,
    found: &FoundFn,
    chapter: &Chapter,
    function: &Function,
) -> bool {
    let indent = source::indentation(text, found.body.end - 1);
    text[found.body.clone()] == todo_body(chapter, function, found, indent)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lookup;

    #[test]
    fn a_blank_body_keeps_the_signature_and_names_the_book() {
        let (chapter, function) =
            lookup::function("light_visible", None, None).unwrap();
        let text = "use x;\n\n/// Doc.\npub fn light_visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool {\n    true\n}\n\nfn after() {}\n";
        let blanked =
            blank(text, Path::new("shading.rs"), chapter, function).unwrap();
        let expected = "use x;\n\n/// Doc.\npub fn light_visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool {\n    // Yours to write: the book's chapter 4, \"Shadows\". Stuck? `cargo learn hint light_visible`\n    let _ = (scene, hit, epsilon); // delete this line when you use them\n    todo!(\"write light_visible (chapter 4, \\\"Shadows\\\")\")\n}\n\nfn after() {}\n";
        assert_eq!(blanked, expected);
        let again = source::find(&blanked, "light_visible").unwrap();
        assert!(is_todo(&blanked[again.body]));
    }

    #[test]
    fn a_function_that_is_not_there_is_a_clear_error() {
        let (chapter, function) =
            lookup::function("light_visible", None, None).unwrap();
        let error = blank("fn other() {}\n", Path::new("a.rs"), chapter, function)
            .unwrap_err();
        assert_eq!(
            error.message,
            "a.rs: no function light_visible (was it renamed or deleted?)"
        );
        let error =
            blank("fn (", Path::new("a.rs"), chapter, function).unwrap_err();
        assert!(
            error.message.starts_with("a.rs:1: not valid Rust"),
            "{}",
            error.message
        );
    }
}
