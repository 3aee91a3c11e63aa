//! An mdBook preprocessor (`book/book.toml`, `[preprocessor.dedent]`): shows every
//! listing without the indentation it has in its source file, so a method taken out
//! of its `impl` block starts at the left margin. mdBook runs it as
//! `dedent supports <renderer>`, then with the book as JSON on standard input, and
//! reads the book back on standard output.

use std::io::Read;
use std::process::ExitCode;

use figures::listings::dedent_code_blocks;
use serde_json::Value;

fn main() -> ExitCode {
    if std::env::args().nth(1).as_deref() == Some("supports") {
        return ExitCode::SUCCESS; // plain text: any renderer
    }
    let mut input = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut input) {
        eprintln!("error: dedent: cannot read the book: {e}");
        return ExitCode::FAILURE;
    }
    let book = match serde_json::from_str::<Value>(&input) {
        Ok(Value::Array(mut pair)) if pair.len() == 2 => pair.pop(),
        _ => None,
    };
    let Some(mut book) = book else {
        eprintln!(
            "error: dedent: expected [context, book] as JSON on standard input"
        );
        return ExitCode::FAILURE;
    };
    dedent_chapters(&mut book);
    println!("{book}");
    ExitCode::SUCCESS
}

/// Dedents the content of every chapter, at any depth.
fn dedent_chapters(value: &mut Value) {
    match value {
        Value::Object(map) => {
            if let Some(Value::String(content)) = map.get_mut("content") {
                *content = dedent_code_blocks(content);
            }
            map.values_mut().for_each(dedent_chapters);
        }
        Value::Array(items) => items.iter_mut().for_each(dedent_chapters),
        _ => {}
    }
}
