//! The book's listings as a reader sees them: an anchored part of a file, taken out
//! of its `impl` block, is shown without the indentation it has there.

/// The widest line a listing may have, in characters: what the book's page shows
/// without a scroll bar at its usual width.
pub const MAX_COLUMNS: usize = 84;

/// `markdown` with the lines of every fenced code block shifted left by the
/// indentation they share beyond their fence's. A block inside a list item or a
/// blockquote keeps its container's part of the line (the spaces or `>` before
/// its fence): without it, Markdown would end the list item at the block's first
/// line and read the rest of the page differently.
pub fn dedent_code_blocks(markdown: &str) -> String {
    let mut out = String::with_capacity(markdown.len());
    // The open block: its fence's prefix and its lines so far.
    let mut block: Option<(&str, Vec<&str>)> = None;
    for line in markdown.split_inclusive('\n') {
        match (&mut block, fence_prefix(line)) {
            (None, Some(prefix)) => {
                out.push_str(line);
                block = Some((prefix, Vec::new()));
            }
            (Some((prefix, lines)), Some(_)) => {
                out.push_str(&dedent_within(prefix, lines));
                out.push_str(line);
                block = None;
            }
            (Some((_, lines)), None) => lines.push(line),
            (None, None) => out.push_str(line),
        }
    }
    if let Some((_, lines)) = block {
        out.push_str(&lines.concat()); // an unclosed fence: left as it was
    }
    out
}

/// The container's part of a fence line (the spaces and `>` before its three
/// backticks), or `None` if the line is no fence.
fn fence_prefix(line: &str) -> Option<&str> {
    let rest = line.trim_start_matches([' ', '>']);
    rest.starts_with("```")
        .then(|| &line[..line.len() - rest.len()])
}

/// A block's lines, each keeping the fence's `prefix` and losing the spaces that
/// all of them have after it; blank lines stay as they are. A line without the
/// prefix (text that leaves the container) leaves the whole block as it is:
/// nothing is shifted out of its container.
fn dedent_within(prefix: &str, lines: &[&str]) -> String {
    let marker = prefix.trim_end(); // a blank line of a blockquote may be ">" alone
    let blank = |line: &str| {
        line.trim().is_empty()
            || line
                .strip_prefix(marker)
                .is_some_and(|r| r.trim().is_empty())
    };
    let mut shift = usize::MAX;
    for line in lines.iter().filter(|line| !blank(line)) {
        let Some(rest) = line.strip_prefix(prefix) else {
            return lines.concat();
        };
        shift = shift.min(rest.len() - rest.trim_start_matches(' ').len());
    }
    lines
        .iter()
        .map(|line| match blank(line) {
            true => line.to_string(),
            false => format!("{prefix}{}", &line[prefix.len() + shift..]),
        })
        .collect()
}

/// The lines, each without the leading spaces they all share (blank lines aside).
pub fn dedent(lines: &[&str]) -> String {
    let indent = lines
        .iter()
        .filter(|line| !line.trim().is_empty())
        .map(|line| line.len() - line.trim_start_matches(' ').len())
        .min()
        .unwrap_or(0);
    lines
        .iter()
        .map(|line| line.get(indent..).filter(|_| !line.trim().is_empty()))
        .zip(lines)
        .map(|(shifted, line)| {
            shifted.unwrap_or(if line.ends_with('\n') { "\n" } else { "" })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn code_blocks_lose_their_common_indentation_and_prose_keeps_its_own() {
        let markdown = "    prose\n```rust\n    fn a() {\n        b();\n\n    }\n```\n  more\n";
        assert_eq!(
            dedent_code_blocks(markdown),
            "    prose\n```rust\nfn a() {\n    b();\n\n}\n```\n  more\n"
        );
    }

    #[test]
    fn an_unindented_block_is_left_alone() {
        let markdown = "```\nfn a() {}\n  x\n```\n";
        assert_eq!(dedent_code_blocks(markdown), markdown);
    }
    #[test]
    fn a_block_in_a_list_item_keeps_the_indentation_of_its_fence() {
        // An exercise: its commands stay inside the item, and so does what follows.
        let markdown = "1. Run:\n\n   ```sh\n   cargo run -p a\n   # a comment\n   ```\n\n   <details><summary>Answer</summary>\n\n   **Yes.**\n\n   </details>\n";
        assert_eq!(dedent_code_blocks(markdown), markdown);
        // A listing taken out of an `impl` block, in a list nested in another.
        let nested = "- a\n  - b\n\n    ```rust\n        fn a() {\n\n            b();\n        }\n    ```\n";
        assert_eq!(
            dedent_code_blocks(nested),
            "- a\n  - b\n\n    ```rust\n    fn a() {\n\n        b();\n    }\n    ```\n"
        );
    }

    #[test]
    fn a_block_in_a_blockquote_keeps_its_markers_and_blank_lines() {
        let markdown =
            "> ```rust\n>     fn a() {\n>\n>         b();\n>     }\n> ```\n";
        assert_eq!(
            dedent_code_blocks(markdown),
            "> ```rust\n> fn a() {\n>\n>     b();\n> }\n> ```\n"
        );
    }

    #[test]
    fn a_line_that_leaves_the_container_leaves_the_block_alone() {
        let markdown = "1. a\n   ```\n   x\nlazy\n   ```\n";
        assert_eq!(dedent_code_blocks(markdown), markdown);
    }
}
