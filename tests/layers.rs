//! The crates' modules form layers: in no library crate of the workspace does a module
//! reach, through the modules it uses, back to itself. A module's uses are the
//! `crate::NAME` paths of its files (its submodules' too) outside their tests; a
//! module sits above those it uses, so a circle would mean no module of it can be read,
//! or changed, before the others.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The `src/` folder of every library crate of the workspace.
fn library_sources() -> Vec<PathBuf> {
    let root = workspace();
    let mut folders = vec![
        root.join("common/src"),
        root.join("figures/src"),
        root.join("learn/src"),
    ];
    for entry in std::fs::read_dir(root.join("stages")).expect("stages/") {
        folders.push(entry.expect("entry").path().join("src"));
    }
    folders.retain(|folder| folder.join("lib.rs").is_file());
    folders.sort();
    folders
}

/// Every `.rs` file under `folder`.
fn rust_files(folder: &Path, files: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(folder).expect("folder") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

/// The names after `crate::` in `text`, as in `crate::scene::Scene` or
/// `crate::{hit, ray::Ray}`.
fn crate_uses(text: &str) -> BTreeSet<String> {
    let mut uses = BTreeSet::new();
    let name = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (at, _) in text.match_indices("crate::") {
        let rest = &text[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            uses.extend(group[..end].split(',').map(name));
        } else {
            uses.insert(name(rest));
        }
    }
    uses.retain(|u| !u.is_empty());
    uses
}

/// The crate's top-level modules and, for each, the others it uses.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in files {
        let relative = file.strip_prefix(src).expect("inside");
        let first = relative.components().next().expect("a name");
        let module = first
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if module == "lib" || module == "main" || module == "bin" {
            continue;
        }
        let text = std::fs::read_to_string(&file).expect("readable");
        // The unit tests at a file's end may use anything.
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        let uses = graph.entry(module.clone()).or_default();
        uses.extend(crate_uses(code).into_iter().filter(|u| *u != module));
    }
    let known: BTreeSet<String> = graph.keys().cloned().collect();
    for uses in graph.values_mut() {
        uses.retain(|u| known.contains(u)); // a re-export at the root is no module
    }
    graph
}

/// A circle of modules, each using the next, if there is one.
fn circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        graph: &BTreeMap<String, BTreeSet<String>>,
        module: &str,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|m| m == module) {
            let mut found = path[at..].to_vec();
            found.push(module.to_string());
            return Some(found);
        }
        if done.contains(module) {
            return None;
        }
        path.push(module.to_string());
        for next in &graph[module] {
            if let Some(found) = visit(graph, next, path, done) {
                return Some(found);
            }
        }
        path.pop();
        done.insert(module.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|module| visit(graph, module, &mut Vec::new(), &mut done))
}

#[test]
fn no_library_crate_has_a_circle_of_modules() {
    let sources = library_sources();
    assert!(sources.len() >= 17, "{sources:?}");
    let mut circles = Vec::new();
    for src in &sources {
        let graph = module_graph(src);
        if let Some(found) = circle(&graph) {
            circles.push(format!("{}: {}", src.display(), found.join(" -> ")));
        }
    }
    assert!(
        circles.is_empty(),
        "modules that use each other:\n{}",
        circles.join("\n")
    );
}

#[test]
fn a_circle_is_found_where_there_is_one_and_only_there() {
    let uses =
        crate_uses("use crate::{hit::Hit, ray};\nfn f() { crate::scene::x(); }");
    assert_eq!(uses, ["hit", "ray", "scene"].map(String::from).into());
    let graph = |edges: &[(&str, &str)]| {
        let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (from, to) in edges {
            graph
                .entry(from.to_string())
                .or_default()
                .insert(to.to_string());
            graph.entry(to.to_string()).or_default();
        }
        graph
    };
    let found = circle(&graph(&[("a", "b"), ("b", "c"), ("c", "a"), ("d", "a")]));
    assert_eq!(found, Some(["a", "b", "c", "a"].map(String::from).to_vec()));
    assert_eq!(circle(&graph(&[("a", "b"), ("b", "c"), ("a", "c")])), None);
}
