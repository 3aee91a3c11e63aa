//! `cargo run -p figures --bin book_check [BOOK]`: checks a built book (default
//! `book/book`) reads correctly offline. Every resource its pages and stylesheets
//! load (scripts, stylesheets, images, fonts) must be a file of the book itself:
//! nothing from another host, nothing missing. Links the reader may follow
//! (`<a href>`) are not loads and are not checked. Every page must also show what
//! its Markdown says ([`figures::pages`]): no raw markup in a code block, no empty
//! block, no command turned into prose, every answer's `<details>` closed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn main() -> ExitCode {
    let book = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/book")
        });
    if !book.join("index.html").is_file() {
        eprintln!(
            "error: {} holds no built book (run mdbook build book)",
            book.display()
        );
        return ExitCode::from(2);
    }
    let mut files = Vec::new();
    collect(&book, &mut files);
    let mut problems = Vec::new();
    let mut loads = 0;
    let mut pages = 0;
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue;
        };
        let shown = file.strip_prefix(&book).unwrap_or(file).display();
        let is_page = file.extension().is_some_and(|e| e == "html");
        // mdBook's print.html repeats every page; 404.html is its own.
        if is_page && !file.ends_with("print.html") {
            pages += 1;
            for problem in figures::pages::page_problems(&text) {
                problems.push(format!("{shown}: {problem}"));
            }
        }
        let references = match file.extension().and_then(|e| e.to_str()) {
            Some("html") => html_loads(&text),
            Some("css") => css_loads(&text),
            _ => continue,
        };
        for reference in references {
            loads += 1;
            if is_external(&reference) {
                problems
                    .push(format!("{shown}: loads {reference} from another host"));
            } else if !is_local_file(file, &reference) {
                problems.push(format!(
                    "{shown}: loads {reference}, which is not in the book"
                ));
            }
        }
    }
    for problem in &problems {
        eprintln!("{problem}");
    }
    if problems.is_empty() {
        println!(
            "book_check: {} files, {loads} loads, all from the book itself; \
             {pages} pages show their Markdown as written",
            files.len()
        );
        ExitCode::SUCCESS
    } else {
        eprintln!(
            "error: {} problems: resources the book cannot load offline, or pages \
             that do not show what their Markdown says",
            problems.len()
        );
        ExitCode::FAILURE
    }
}

fn collect(folder: &Path, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, files);
        } else {
            files.push(path);
        }
    }
}

/// What an HTML page loads: `src` of any element, `href` of `<link>`, `url(...)` in
/// styles.
fn html_loads(text: &str) -> Vec<String> {
    let mut loads = Vec::new();
    for (start, _) in text.match_indices('<') {
        let tag = &text[start
            ..text[start..]
                .find('>')
                .map_or(text.len(), |end| start + end)];
        let name = tag[1..]
            .split(|c: char| c.is_whitespace() || c == '/')
            .next()
            .unwrap_or("");
        if let Some(src) = attribute(tag, "src") {
            loads.push(src);
        }
        if name.eq_ignore_ascii_case("link")
            && let Some(href) = attribute(tag, "href")
        {
            loads.push(href);
        }
    }
    loads.extend(css_loads(text));
    loads
}

/// What a stylesheet loads: `url(...)` and `@import "..."`.
fn css_loads(text: &str) -> Vec<String> {
    let mut loads = Vec::new();
    for (start, _) in text.match_indices("url(") {
        let rest = &text[start + 4..];
        if let Some(end) = rest.find(')') {
            let value = rest[..end].trim().trim_matches(|c| c == '"' || c == '\'');
            if !value.starts_with("data:")
                && !value.starts_with('#')
                && !value.is_empty()
            {
                loads.push(value.to_string());
            }
        }
    }
    for (start, _) in text.match_indices("@import") {
        let rest = text[start + 7..].trim_start();
        if let Some(quote) = rest.chars().next().filter(|c| *c == '"' || *c == '\'')
            && let Some(end) = rest[1..].find(quote)
        {
            loads.push(rest[1..=end].to_string());
        }
    }
    loads
}

/// The value of `name="..."` (or `'...'`) in a tag, if any.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let mut search = tag;
    while let Some(at) = search.find(name) {
        let before = search[..at].chars().last();
        let after = search[at + name.len()..].trim_start();
        if before.is_some_and(char::is_whitespace) && after.starts_with('=') {
            let value = after[1..].trim_start();
            let quote = value.chars().next()?;
            if quote == '"' || quote == '\'' {
                return value[1..]
                    .find(quote)
                    .map(|end| value[1..=end].to_string());
            }
        }
        search = &search[at + name.len()..];
    }
    None
}

fn is_external(reference: &str) -> bool {
    let lower = reference.to_ascii_lowercase();
    lower.starts_with("http:")
        || lower.starts_with("https:")
        || lower.starts_with("//")
}

fn is_local_file(page: &Path, reference: &str) -> bool {
    let path = reference.split(['?', '#']).next().unwrap_or("");
    if path.is_empty() {
        return true;
    }
    page.parent()
        .is_some_and(|folder| folder.join(path).is_file())
}
