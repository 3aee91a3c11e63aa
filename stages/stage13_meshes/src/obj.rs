//! Triangle meshes read from Wavefront OBJ text, by the `tobj` crate (chapter 13).
//!
//! OBJ is a line-by-line text format: `v x y z` a vertex position, `vn` a normal,
//! `vt u v` texture coordinates, and `f` a face, listing its corners as `v/vt/vn`
//! numbers counted from 1. `tobj` reads it; here its faces are cut into triangles
//! (`triangulate`) and each distinct corner becomes one vertex with its own
//! position, normal and texture coordinates (`single_index`), numbered in the order
//! the faces first use them, so loading is the same every time. The file's objects
//! and groups become one mesh; its materials are not read.

use common::glam::{DVec2, DVec3};

use crate::triangle_mesh::TriangleMesh;

// ANCHOR: read
/// The mesh of an OBJ file's text. `name` (the file's name) starts every error
/// message, with the line where the text stops making sense when it can be found.
pub fn read(text: &str, name: &str) -> Result<TriangleMesh, String> {
    // A byte-order mark, which some editors write first, is no part of the text.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if let Err((line, why)) = check_lines(text) {
        return Err(format!("{name}: line {line}: {why}"));
    }
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    // Material libraries (`mtllib`) are not read: every mesh gets its material from
    // the scene.
    let no_materials = |_: &std::path::Path| Err(tobj::LoadError::OpenFileFailed);
    let (models, _) =
        tobj::load_obj_buf(&mut text.as_bytes(), &options, no_materials).map_err(
            |error| match failing_line(text, &options) {
                Some(line) => format!("{name}: line {line}: {error}"),
                None => format!("{name}: {error}"),
            },
        )?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut triangles = Vec::new();
    let mut every_model_has = (true, true); // normals, texture coordinates
    for model in &models {
        let mesh = &model.mesh;
        let first = positions.len() as u32;
        let count = mesh.positions.len() / 3;
        positions.extend(mesh.positions.chunks_exact(3).map(DVec3::from_slice));
        normals.extend(mesh.normals.chunks_exact(3).map(DVec3::from_slice));
        uvs.extend(mesh.texcoords.chunks_exact(2).map(DVec2::from_slice));
        every_model_has.0 &= mesh.normals.len() == 3 * count;
        every_model_has.1 &= mesh.texcoords.len() == 2 * count;
        let corners = mesh.indices.chunks_exact(3);
        triangles
            .extend(corners.map(|c| [c[0] + first, c[1] + first, c[2] + first]));
    }
    if triangles.is_empty() {
        return Err(format!("{name}: no faces: not a mesh"));
    }
    // Computed when the file has none.
    let normals = every_model_has.0.then_some(normals);
    let uvs = if every_model_has.1 { uvs } else { Vec::new() };
    TriangleMesh::new(positions, triangles, normals, uvs)
        .map_err(|why| format!("{name}: {why}"))
}
// ANCHOR_END: read

/// The first line of the text that cannot be a mesh's, and why, in one pass: a
/// number that is none, and a face corner that names no vertex, texture coordinate
/// or normal defined above it (OBJ counts them from 1, and from the last one back
/// with -1, -2...). `tobj` would refuse most of these without saying where, and
/// take a normal's index past the end by wrapping it around.
fn check_lines(text: &str) -> Result<(), (usize, String)> {
    let mut defined = [0usize; 3]; // positions, texture coordinates, normals
    for (number, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        let mut words = line.split_whitespace();
        let fail = |why: String| Err((number + 1, why));
        match words.next() {
            Some(kind @ ("v" | "vt" | "vn")) => {
                let (what, index, needed) = match kind {
                    "v" => ("position", 0, 3),
                    "vt" => ("texture coordinate", 1, 1),
                    _ => ("normal", 2, 3),
                };
                let numbers: Vec<&str> = words.collect();
                if numbers.len() < needed {
                    return fail(format!("a {what} needs {needed} numbers"));
                }
                if let Some(bad) =
                    numbers.iter().find(|w| w.parse::<f64>().is_err())
                {
                    return fail(format!("{what}: {bad:?} is not a number"));
                }
                defined[index] += 1;
            }
            Some("f") => {
                for corner in words {
                    for (part, what) in corner.split('/').zip([
                        ("a position", 0),
                        ("a texture coordinate", 1),
                        ("a normal", 2),
                    ]) {
                        let ((name, index), count) = (what, defined[what.1]);
                        if part.is_empty() && index > 0 {
                            continue; // `1//3`: no texture coordinate
                        }
                        let Ok(at) = part.parse::<i64>() else {
                            return fail(format!(
                                "face corner {corner:?}: {part:?} is not a number"
                            ));
                        };
                        let fits = match at {
                            0 => false,
                            1.. => at as u64 <= count as u64,
                            _ => at.unsigned_abs() <= count as u64,
                        };
                        if !fits {
                            let above = match count {
                                0 => "none is defined above it".to_string(),
                                1 => "1 is defined above it".to_string(),
                                n => format!("{n} are defined above it"),
                            };
                            let zero =
                                if at == 0 { " (they count from 1)" } else { "" };
                            return fail(format!(
                                "face corner {corner:?} names {name} {at}{zero}, and {above}"
                            ));
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// The line at which the text, read that far, first fails to load: `tobj`'s errors
/// do not say where they are. Found by halving: a prefix of the text that fails to
/// load shows the line is in it. (A face may name a vertex defined further down,
/// which a prefix would refuse; files are not written that way.)
fn failing_line(text: &str, options: &tobj::LoadOptions) -> Option<usize> {
    let ends: Vec<usize> = text
        .match_indices('\n')
        .map(|(i, _)| i + 1)
        .chain((!text.ends_with('\n')).then_some(text.len()))
        .collect();
    let fails = |lines: usize| {
        let prefix = &text[..ends[lines - 1]];
        let no_materials =
            |_: &std::path::Path| Err(tobj::LoadError::OpenFileFailed);
        tobj::load_obj_buf(&mut prefix.as_bytes(), options, no_materials).is_err()
    };
    // The first failing prefix is in low..=high.
    let (mut low, mut high) = (1, ends.len());
    if high == 0 || !fails(high) {
        return None;
    }
    while low < high {
        let middle = (low + high) / 2;
        if fails(middle) {
            high = middle;
        } else {
            low = middle + 1;
        }
    }
    Some(low)
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD: &str = "\
# a unit square in z = 0, as one quad
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3 4/4
";

    #[test]
    fn a_quad_becomes_two_triangles_with_normals_and_texture_coordinates() {
        let mesh = read(QUAD, "quad.obj").unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(mesh.positions[2], DVec3::new(1.0, 1.0, 0.0));
        assert!(mesh.normals.iter().all(|&n| n == DVec3::Z));
        assert_eq!(mesh.uvs[3], DVec2::new(0.0, 1.0));
    }

    #[test]
    fn the_normals_of_the_file_are_used_and_made_unit() {
        let text =
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 0 3 4\nf 1//1 2//2 3//1\n";
        let mesh = read(text, "t.obj").unwrap();
        assert_eq!(mesh.normals[0], DVec3::Z);
        assert!((mesh.normals[1] - DVec3::new(0.0, 0.6, 0.8)).length() < 1e-15);
        assert!(mesh.uvs.is_empty());
    }

    #[test]
    fn a_mesh_written_as_obj_reads_back_the_same() {
        let mesh = read(QUAD, "quad.obj").unwrap();
        assert_eq!(read(&mesh.to_obj(), "again.obj").unwrap(), mesh);
    }

    #[test]
    fn errors_name_the_file_and_the_line() {
        let bad_number = "v 0 0 0\nv 1 0 0\nv 0 one 0\nf 1 2 3\n";
        let error = read(bad_number, "bad.obj").unwrap_err();
        assert_eq!(error, "bad.obj: line 3: position: \"one\" is not a number");
        let bad_face = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n";
        let error = read(bad_face, "face.obj").unwrap_err();
        assert_eq!(
            error,
            "face.obj: line 5: face corner \"7\" names a position 7, and 3 are defined above it"
        );
        let error = read("# nothing\n", "empty.obj").unwrap_err();
        assert_eq!(error, "empty.obj: no faces: not a mesh");
        let error =
            read("v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3", "nan.obj").unwrap_err();
        assert!(
            error.starts_with("nan.obj: vertex 1 is not finite"),
            "{error}"
        );
        assert!(!error.contains('\n'));
    }

    #[test]
    fn indices_of_zero_past_the_end_or_before_the_start_are_refused_with_their_line()
     {
        let head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
        for (face, says) in [
            (
                "f 1/0 2/0 3/0",
                "names a texture coordinate 0 (they count from 1), and 1 is",
            ),
            (
                "f 1//1 2//2 3//1",
                "names a normal 2, and 1 is defined above it",
            ),
            (
                "f -1 -2 -4",
                "names a position -4, and 3 are defined above it",
            ),
            ("f 1/x 2 3", "\"x\" is not a number"),
        ] {
            let error = read(&format!("{head}{face}\n"), "i.obj").unwrap_err();
            assert!(
                error.starts_with("i.obj: line 6: face corner"),
                "{face}: {error}"
            );
            assert!(error.contains(says), "{face}: {error}");
        }
        // Counted back from the last: -1 is the last vertex defined.
        let mesh = read(&format!("{head}f -3/1/1 -2/-1/-1 -1\n"), "i.obj").unwrap();
        assert_eq!(mesh.triangles.len(), 1);
    }

    #[test]
    fn a_byte_order_mark_and_crlf_line_ends_are_read_as_plain_text() {
        let crlf = QUAD.replace('\n', "\r\n");
        let marked = format!("\u{feff}{crlf}");
        assert_eq!(
            read(&marked, "q.obj").unwrap(),
            read(QUAD, "q.obj").unwrap()
        );
    }

    #[test]
    fn a_bad_number_on_the_last_line_of_a_long_file_is_found_with_its_line() {
        let mut text = String::new();
        for i in 0..200_000 {
            text.push_str(&format!(
                "v {i} 0 0\nv {i} 1 0\nv {i} 0 1\nf -3 -2 -1\n"
            ));
        }
        text.push_str("v 0 zero 0\n");
        let error = read(&text, "long.obj").unwrap_err();
        assert_eq!(
            error,
            "long.obj: line 800001: position: \"zero\" is not a number"
        );
    }
}
