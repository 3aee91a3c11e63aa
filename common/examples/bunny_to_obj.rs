//! The one-off converter that made `common/models/bunny.obj`: the Stanford bunny of
//! the npm package `bunny` 1.0.1 (public domain), whose `index.js` holds two
//! JavaScript statements of a line each, `exports.positions=[[x,y,z],...]` and
//! `exports.cells=[[a,b,c],...]` (vertex indices from 0).
//!
//! ```sh
//! npm pack bunny@1.0.1 && tar xzf bunny-1.0.1.tgz
//! cargo run -p common --example bunny_to_obj -- package/index.js > common/models/bunny.obj
//! ```
//!
//! Each array is JSON as it stands, so serde_json reads it; the OBJ file numbers
//! vertices from 1, and its numbers are written exactly as the package spells them.

use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: bunny_to_obj <path to the bunny package's index.js>");
        return ExitCode::from(2);
    };
    match convert(&path) {
        Ok(obj) => {
            print!("{obj}");
            ExitCode::SUCCESS
        }
        Err(why) => {
            eprintln!("error: {path}: {why}");
            ExitCode::FAILURE
        }
    }
}

/// The text of `exports.NAME=...` in the script: the JSON array after the `=`, to
/// the end of its line or statement.
fn array<'a>(script: &'a str, name: &str) -> Result<&'a str, String> {
    let start = script
        .find(&format!("exports.{name}="))
        .ok_or(format!("no exports.{name}"))?
        + name.len()
        + "exports.=".len();
    let rest = &script[start..];
    let end = rest.find([';', '\n']).unwrap_or(rest.len());
    Ok(&rest[..end])
}

fn convert(path: &str) -> Result<String, String> {
    let script = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    // Read as raw JSON numbers, so that each coordinate is written back as the
    // package has it.
    let positions: Vec<[serde_json::Number; 3]> =
        serde_json::from_str(array(&script, "positions")?)
            .map_err(|e| e.to_string())?;
    let cells: Vec<[usize; 3]> = serde_json::from_str(array(&script, "cells")?)
        .map_err(|e| e.to_string())?;
    let mut obj = String::from(
        "# The Stanford bunny, from the Stanford 3D Scanning Repository (Stanford University\n\
         # Computer Graphics Laboratory), as the npm package bunny 1.0.1 has it (public domain).\n\
         # Converted by common/examples/bunny_to_obj.rs. See common/models/README.md.\n",
    );
    obj += &format!(
        "# {} vertices, {} triangles\n",
        positions.len(),
        cells.len()
    );
    for [x, y, z] in &positions {
        obj += &format!("v {x} {y} {z}\n");
    }
    for cell in &cells {
        if let Some(bad) = cell.iter().find(|&&i| i >= positions.len()) {
            return Err(format!(
                "a cell names vertex {bad} of {}",
                positions.len()
            ));
        }
        let [a, b, c] = cell.map(|i| i + 1);
        obj += &format!("f {a} {b} {c}\n");
    }
    Ok(obj)
}
