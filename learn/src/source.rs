//! Where a function is in a Rust source file: parsed with `syn`, whose spans (with
//! `proc-macro2`'s `span-locations`) give the byte offsets of the item and of its body.

use std::ops::Range;

use syn::{
    Attribute, Block, Expr, FnArg, ImplItem, Item, Lit, Meta, Pat, Signature, Type,
    Visibility,
};

/// A function found in a source file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FoundFn {
    /// The whole item, from its first doc comment or attribute to its closing brace.
    pub item: Range<usize>,
    /// The body, from its opening brace to its closing brace, both included.
    pub body: Range<usize>,
    /// Its doc comment, one string per line, without the `///`.
    pub doc: Vec<String>,
    /// The names of its arguments, `self` first for a method, and those an array or tuple
    /// pattern binds (`p0, p1, p2` of `[p0, p1, p2]: [DVec3; 3]`); other patterns are left
    /// out.
    pub arguments: Vec<String>,
}

impl FoundFn {
    /// The signature as written, from `pub fn` to just before the body.
    pub fn signature<'a>(&self, text: &'a str) -> &'a str {
        let start = signature_start(text, self);
        text[start..self.body.start].trim()
    }
}

/// Why a function could not be found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotFound {
    /// The file is not valid Rust: the message and the line.
    Syntax(String, usize),
    /// No function of that name.
    Missing,
}

/// Finds `name` (`function` or `Type::method`) among the top-level items of `text`.
pub fn find(text: &str, name: &str) -> Result<FoundFn, NotFound> {
    let file: syn::File = syn::parse_str(text).map_err(|e| {
        let line = e.span().start().line;
        NotFound::Syntax(e.to_string(), line)
    })?;
    let (owner, function) = match name.rsplit_once("::") {
        Some((owner, function)) => (Some(owner), function),
        None => (None, name),
    };
    for item in &file.items {
        let found = match (owner, item) {
            (None, Item::Fn(f)) if f.sig.ident == function => {
                Some(describe(&f.attrs, &f.vis, &f.sig, &f.block))
            }
            (Some(owner), Item::Impl(block))
                if names_type(&block.self_ty, owner) =>
            {
                block.items.iter().find_map(|inner| match inner {
                    ImplItem::Fn(m) if m.sig.ident == function => {
                        Some(describe(&m.attrs, &m.vis, &m.sig, &m.block))
                    }
                    _ => None,
                })
            }
            _ => None,
        };
        if let Some(found) = found {
            return Ok(found);
        }
    }
    Err(NotFound::Missing)
}

/// Whether `ty` is the type called `name` (its last path segment, without generics).
fn names_type(ty: &Type, name: &str) -> bool {
    match ty {
        Type::Path(path) => {
            path.path.segments.last().is_some_and(|s| s.ident == name)
        }
        _ => false,
    }
}

fn describe(
    attrs: &[Attribute],
    vis: &Visibility,
    sig: &Signature,
    block: &Block,
) -> FoundFn {
    let body = block.brace_token.span.join().byte_range();
    FoundFn {
        item: start(attrs, vis, sig)..body.end,
        body,
        doc: doc_lines(attrs),
        arguments: sig.inputs.iter().flat_map(argument_names).collect(),
    }
}

/// Where an item starts: at its first attribute (a doc comment is one), or else at its first
/// keyword.
fn start(attrs: &[Attribute], vis: &Visibility, sig: &Signature) -> usize {
    let mut starts: Vec<usize> = attrs
        .iter()
        .map(|a| a.pound_token.span.byte_range().start)
        .collect();
    match vis {
        Visibility::Public(token) => starts.push(token.span.byte_range().start),
        Visibility::Restricted(restricted) => {
            starts.push(restricted.pub_token.span.byte_range().start);
        }
        Visibility::Inherited => {}
    }
    starts.extend(sig.constness.as_ref().map(|t| t.span.byte_range().start));
    starts.extend(sig.asyncness.as_ref().map(|t| t.span.byte_range().start));
    starts.extend(sig.unsafety.as_ref().map(|t| t.span.byte_range().start));
    starts.extend(
        sig.abi
            .as_ref()
            .map(|a| a.extern_token.span.byte_range().start),
    );
    starts.push(sig.fn_token.span.byte_range().start);
    starts.into_iter().min().unwrap_or(0)
}

fn argument_names(argument: &FnArg) -> Vec<String> {
    match argument {
        FnArg::Receiver(_) => vec!["self".to_string()],
        FnArg::Typed(typed) => pattern_names(&typed.pat),
    }
}

/// The names a pattern binds: `p0, p1, p2` of `[p0, p1, p2]`; none for `_name`.
fn pattern_names(pattern: &Pat) -> Vec<String> {
    match pattern {
        Pat::Ident(ident) if !ident.ident.to_string().starts_with('_') => {
            vec![ident.ident.to_string()]
        }
        Pat::Slice(slice) => slice.elems.iter().flat_map(pattern_names).collect(),
        Pat::Tuple(tuple) => tuple.elems.iter().flat_map(pattern_names).collect(),
        _ => Vec::new(),
    }
}

fn doc_lines(attrs: &[Attribute]) -> Vec<String> {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            Meta::NameValue(pair) => match &pair.value {
                Expr::Lit(lit) => match &lit.lit {
                    Lit::Str(text) => Some(text.value()),
                    _ => None,
                },
                _ => None,
            },
            _ => None,
        })
        .map(|line| line.strip_prefix(' ').unwrap_or(&line).to_string())
        .collect()
}

/// Where the signature starts: after the doc comment and attributes, at the first line of the
/// item that is not one of them.
fn signature_start(text: &str, found: &FoundFn) -> usize {
    let mut offset = found.item.start;
    for line in text[found.item.start..found.body.start].split_inclusive('\n') {
        let trimmed = line.trim_start();
        if trimmed.starts_with("///")
            || trimmed.starts_with("#[")
            || trimmed.is_empty()
        {
            offset += line.len();
        } else {
            break;
        }
    }
    offset
}

/// The start of the line that holds `offset`.
pub fn line_start(text: &str, offset: usize) -> usize {
    text[..offset].rfind('\n').map_or(0, |i| i + 1)
}

/// The indentation of the line that holds `offset`.
pub fn indentation(text: &str, offset: usize) -> &str {
    let start = line_start(text, offset);
    let line = &text[start..];
    &line[..line.len() - line.trim_start().len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "//! A module.\n\nuse x::Y;\n\n/// Adds.\n///\n/// Really.\npub fn add(a: f64, _b: f64) -> f64 {\n    a + 1.0 // { not a brace }\n}\n\nstruct S;\n\nimpl<'a> Thing<'a> {\n    /// A method.\n    #[inline]\n    pub fn get(&self, i: usize) -> usize {\n        \"}\".len() + i\n    }\n}\n";

    #[test]
    fn a_free_function_is_found_with_its_doc_and_body() {
        let found = find(TEXT, "add").unwrap();
        assert_eq!(
            &TEXT[found.body.clone()],
            "{\n    a + 1.0 // { not a brace }\n}"
        );
        assert!(TEXT[found.item.clone()].starts_with("/// Adds."));
        assert_eq!(found.doc, vec!["Adds.", "", "Really."]);
        assert_eq!(found.arguments, vec!["a"]);
        assert_eq!(found.signature(TEXT), "pub fn add(a: f64, _b: f64) -> f64");
    }

    #[test]
    fn a_method_is_found_in_the_impl_of_its_type() {
        let found = find(TEXT, "Thing::get").unwrap();
        assert_eq!(
            &TEXT[found.body.clone()],
            "{\n        \"}\".len() + i\n    }"
        );
        assert_eq!(found.arguments, vec!["self", "i"]);
        assert_eq!(
            found.signature(TEXT),
            "pub fn get(&self, i: usize) -> usize"
        );
        assert_eq!(indentation(TEXT, found.item.start), "    ");
        assert_eq!(find(TEXT, "Other::get"), Err(NotFound::Missing));
        assert_eq!(find(TEXT, "get"), Err(NotFound::Missing));
    }

    #[test]
    fn a_syntax_error_says_where() {
        let Err(NotFound::Syntax(_, line)) = find("fn a() {}\nfn b( {\n", "a")
        else {
            panic!("expected a syntax error");
        };
        assert_eq!(line, 2);
    }
}
