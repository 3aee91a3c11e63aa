//! The JSON text of a scene: vectors on one line when printed, and errors in words
//! when read.

/// The fields of a scene that hold a vector of three numbers.
const VECTORS: [&str; 5] = ["position", "look_at", "up", "center", "albedo"];

/// The message of a deserialisation error at `path` (`.` for the whole scene).
pub fn message(path: &str, error: &serde_json::Error) -> String {
    let text = error.to_string();
    if path == "." {
        return text;
    }
    let field = path.rsplit('.').next().unwrap_or(path);
    if VECTORS.contains(&field)
        && (text.starts_with("trailing characters")
            || text.starts_with("invalid length"))
    {
        let at = match (error.line(), error.column()) {
            (0, _) => String::new(),
            (line, column) => format!(" (line {line} column {column})"),
        };
        return format!("{path} must be an array of 3 numbers{at}");
    }
    format!("{path}: {text}")
}

/// Rewrites `[\n  1.0,\n  2.0\n]` as `[1.0, 2.0]` wherever an array holds only
/// numbers, and leaves the text of strings as it is.
pub fn inline_number_arrays(pretty: &str) -> String {
    let mut out = String::with_capacity(pretty.len());
    let mut rest = pretty;
    while let Some(at) = rest.find(['"', '[']) {
        out.push_str(&rest[..at]);
        let after = &rest[at + 1..];
        if rest.as_bytes()[at] == b'"' {
            let end = string_end(after);
            out.push('"');
            out.push_str(&after[..end]);
            rest = &after[end..];
            continue;
        }
        match after.find(|c: char| !(c.is_ascii_digit() || " \n,.-+eE".contains(c)))
        {
            Some(close) if after.as_bytes()[close] == b']' => {
                let items: Vec<&str> =
                    after[..close].split(',').map(str::trim).collect();
                out.push('[');
                out.push_str(&items.join(", "));
                out.push(']');
                rest = &after[close + 1..];
            }
            _ => {
                out.push('[');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// Where a JSON string whose opening quote has been read ends: just after its
/// closing quote.
fn string_end(text: &str) -> usize {
    let mut escaped = false;
    for (index, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '"' => return index + 1,
            _ => {}
        }
    }
    text.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_arrays_go_on_one_line_and_strings_stay_as_they_are() {
        let pretty = "{\n  \"name\": \"pos[1,\\n 2] \\\"[3,\\n4]\\\"\",\n  \"v\": [\n    1.0,\n    -2e-5\n  ],\n  \"e\": []\n}";
        let expected = "{\n  \"name\": \"pos[1,\\n 2] \\\"[3,\\n4]\\\"\",\n  \"v\": [1.0, -2e-5],\n  \"e\": []\n}";
        assert_eq!(inline_number_arrays(pretty), expected);
    }

    #[test]
    fn arrays_of_other_things_are_left_alone() {
        let pretty = "[\n  {\n    \"a\": [\n      1\n    ]\n  }\n]";
        assert_eq!(
            inline_number_arrays(pretty),
            "[\n  {\n    \"a\": [1]\n  }\n]"
        );
    }
}
