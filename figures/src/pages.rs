//! What a built page of the book shows, checked for the ways Markdown goes wrong
//! without a warning: a code block that swallowed the rest of the page (its
//! `<details>`, bold text and mathematics shown as raw markup), an empty code
//! block, commands that became prose (their `--` turned into a dash, so they no
//! longer paste), comments of a shell block that became headings, and an answer's
//! `<details>` left open.

/// Every problem of one built page, each a line that says what and where.
pub fn page_problems(html: &str) -> Vec<String> {
    let main = main_content(html);
    let mut problems = Vec::new();
    for block in between(main, "<pre>", "</pre>") {
        let text = code_text(block);
        if text.trim().is_empty() {
            problems.push("an empty code block".to_string());
            continue;
        }
        for markup in RAW_MARKUP {
            if block.contains(markup) {
                problems.push(format!(
                    "raw markup {markup} inside the code block starting {:?}",
                    first_line(&text)
                ));
            }
        }
    }
    for paragraph in between(main, "<p>", "</p>") {
        let prose = without(paragraph, "<code", "</code>");
        let prose = without(&prose, "<a ", "</a>");
        if prose.contains("cargo run") || prose.contains("cargo learn") {
            problems.push(format!(
                "a command shown as prose (its dashes no longer paste): {:?}",
                first_line(&prose)
            ));
        }
    }
    let titles = main.matches("<h1").count();
    if titles > 1 {
        problems.push(format!(
            "{titles} top-level headings (a `# comment` of a code block read as one?)"
        ));
    }
    let mut tags: Vec<(usize, i32)> = main
        .match_indices("<details")
        .map(|(at, _)| (at, 1))
        .collect();
    tags.extend(main.match_indices("</details>").map(|(at, _)| (at, -1)));
    tags.sort_unstable();
    let (mut depth, mut deepest, mut lowest) = (0, 0, 0);
    for (_, step) in tags {
        depth += step;
        deepest = deepest.max(depth);
        lowest = lowest.min(depth);
    }
    if depth != 0 || lowest < 0 {
        let opened = main.matches("<details").count();
        let closed = main.matches("</details>").count();
        problems.push(format!("{opened} <details> opened, {closed} closed"));
    }
    if deepest > 1 {
        problems.push("a <details> opened inside another".to_string());
    }
    problems
}

/// Markup that Markdown or HTML should have rendered, as it shows once escaped
/// inside a code block.
const RAW_MARKUP: [&str; 6] = [
    "&lt;details",
    "&lt;/details",
    "&lt;summary",
    "&lt;span class=&quot;katex",
    "&lt;img ",
    "&lt;/p&gt;",
];

/// The chapter itself: between mdBook's `<main>` and `</main>`, without the
/// menus around it.
fn main_content(html: &str) -> &str {
    let start = html.find("<main>").map_or(0, |at| at + "<main>".len());
    let end = html[start..]
        .find("</main>")
        .map_or(html.len(), |at| start + at);
    &html[start..end]
}

/// The text between each `open` and the `close` after it.
fn between<'a>(text: &'a str, open: &str, close: &str) -> Vec<&'a str> {
    let mut parts = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find(open) {
        let inner = &rest[at + open.len()..];
        let end = inner.find(close).unwrap_or(inner.len());
        parts.push(&inner[..end]);
        rest = &inner[end..];
    }
    parts
}

/// `text` without the spans from each `open` to the `close` after it.
fn without(text: &str, open: &str, close: &str) -> String {
    let mut kept = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(open) {
        kept.push_str(&rest[..at]);
        rest = rest[at..]
            .find(close)
            .map_or("", |end| &rest[at + end + close.len()..]);
    }
    kept.push_str(rest);
    kept
}

/// A code block's text: its tags removed (mdBook marks up nothing in it before
/// the page's script highlights it, but a `<code class=...>` wraps it).
fn code_text(block: &str) -> String {
    without(block, "<", ">")
}

fn first_line(text: &str) -> &str {
    let line = text.trim_start().lines().next().unwrap_or("");
    line.get(..60).unwrap_or(line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn page(main: &str) -> String {
        format!("<html><nav><h1>menu</h1></nav><main>{main}</main></html>")
    }

    #[test]
    fn a_page_as_markdown_means_it_has_no_problem() {
        let html = page(
            "<h1>Chapter</h1><ol><li><p>Run:</p><pre><code class=\"language-sh\">\
             cargo run --release -p a -- --epsilon 0\n</code></pre>\
             <details><summary>Answer</summary><p><strong>Yes</strong>, with \
             <code>cargo run -p a</code>.</p></details></li></ol>",
        );
        assert_eq!(page_problems(&html), Vec::<String>::new());
    }

    /// Chapter 2's exercise as the preprocessor that dedented a list item's block
    /// to the margin made it: the block closed at once, the commands became a
    /// paragraph and a heading, and the closing fence opened a block that
    /// swallowed the answer.
    #[test]
    fn the_page_a_block_dedented_out_of_its_list_item_made_has_every_problem() {
        let html = page(
            "<h1>Chapter 2</h1><ol><li><p>What changes?</p><pre><code \
             class=\"language-sh\"></code></pre></li></ol><p>cargo run \
             –release -p stage2_spheres – –describe &gt; room.json</p>\
             <h1 id=\"reverse\">reverse the list</h1><p>cmp a b</p><pre><code>\
             &lt;details&gt;&lt;summary&gt;Answer&lt;/summary&gt;\n**Almost nothing**\n\
             </code></pre>",
        );
        let problems = page_problems(&html);
        let has = |words: &str| problems.iter().any(|p| p.contains(words));
        assert!(has("an empty code block"), "{problems:?}");
        assert!(has("a command shown as prose"), "{problems:?}");
        assert!(has("2 top-level headings"), "{problems:?}");
        assert!(has("raw markup &lt;details"), "{problems:?}");
    }

    #[test]
    fn an_answer_left_open_or_nested_is_seen() {
        let open = page("<h1>A</h1><details><summary>x</summary><p>y</p>");
        assert!(page_problems(&open)[0].contains("1 <details> opened, 0 closed"));
        let nested = page("<h1>A</h1><details><details></details></details>");
        assert!(page_problems(&nested)[0].contains("inside another"));
    }
}
