//! The book's listings as a reader sees them: an anchored part of a file, taken out
//! of its `impl` block, is shown without the indentation it has there.

/// The widest line a listing may have, in characters: what the book's page shows
/// without a scroll bar at its usual width.
pub const MAX_COLUMNS: usize = 84;

/// `markdown` with the lines of every fenced code block shifted left by their
/// common indentation.
pub fn dedent_code_blocks(markdown: &str) -> String {
    let mut out = String::with_capacity(markdown.len());
    let mut block: Option<Vec<&str>> = None;
    for line in markdown.split_inclusive('\n') {
        let fence = line.trim_start().starts_with("```");
        match (&mut block, fence) {
            (None, true) => {
                out.push_str(line);
                block = Some(Vec::new());
            }
            (Some(lines), true) => {
                out.push_str(&dedent(lines));
                out.push_str(line);
                block = None;
            }
            (Some(lines), false) => lines.push(line),
            (None, false) => out.push_str(line),
        }
    }
    if let Some(lines) = block {
        out.push_str(&lines.concat()); // an unclosed fence: left as it was
    }
    out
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
}
