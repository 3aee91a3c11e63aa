//! Hostile models and pictures, made on the spot and handed to the real binary in a
//! scene file: each is refused with one line naming what is wrong (exit 2) and no
//! image written, or, when it is a good file written oddly (a byte-order mark,
//! CRLF line ends), rendered.

use std::path::Path;
use std::process::Command;

use course_tests::cli::{describe, edited};
use serde_json::json;

const BINARY: &str = env!("CARGO_BIN_EXE_stage15_textures");

/// A file of the case, by name and bytes, or a FIFO.
enum File {
    Bytes(&'static str, Vec<u8>),
    Fifo(&'static str),
}

struct Case {
    what: &'static str,
    files: Vec<File>,
    /// The scene's mesh model file and texture file, if any.
    model: Option<&'static str>,
    picture: Option<&'static str>,
    light: Option<[f64; 3]>,
    exit: i32,
    says: &'static str,
}

const TRIANGLE: &str =
    "v -5 0 -5\nv 5 0 -5\nv 0 0 5\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";

fn obj(what: &'static str, text: &str, exit: i32, says: &'static str) -> Case {
    Case {
        what,
        files: vec![File::Bytes("m.obj", text.as_bytes().to_vec())],
        model: Some("m.obj"),
        picture: None,
        light: None,
        exit,
        says,
    }
}

fn png(what: &'static str, bytes: Vec<u8>, exit: i32, says: &'static str) -> Case {
    Case {
        what,
        files: vec![File::Bytes("p.png", bytes)],
        model: None,
        picture: Some("p.png"),
        light: None,
        exit,
        says,
    }
}

/// The CRC of a PNG chunk.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in bytes {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// A PNG that declares `width` x `height` RGB pixels and holds almost none.
fn declared_png(width: u32, height: u32) -> Vec<u8> {
    let mut ihdr = width.to_be_bytes().to_vec();
    ihdr.extend_from_slice(&height.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    let zlib: &[u8] = &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01];
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    for (kind, data) in [(&b"IHDR"[..], &ihdr[..]), (b"IDAT", zlib), (b"IEND", &[])]
    {
        png.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut chunk = kind.to_vec();
        chunk.extend_from_slice(data);
        png.extend_from_slice(&chunk);
        png.extend_from_slice(&crc32(&chunk).to_be_bytes());
    }
    png
}

/// A real PNG of 4 x 2 pixels.
fn small_png() -> Vec<u8> {
    let picture = image::RgbImage::from_fn(4, 2, |x, y| {
        image::Rgb([60 * x as u8, 100 * y as u8, 9])
    });
    let mut bytes = Vec::new();
    picture
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .expect("a PNG");
    bytes
}

fn cases() -> Vec<Case> {
    let mut long = String::new();
    for i in 0..20_000 {
        long.push_str(&format!("v {i} 0 0\nv {i} 1 0\nv {i} 0 1\nf -3 -2 -1\n"));
    }
    long.push_str("vn 0 one 0\n");
    let real = small_png();
    vec![
        obj("a good triangle", TRIANGLE, 0, "wrote "),
        obj(
            "a byte-order mark and CRLF line ends",
            &format!("\u{feff}{}", TRIANGLE.replace('\n', "\r\n")),
            0,
            "wrote ",
        ),
        obj(
            "texture coordinate 0",
            &TRIANGLE.replace("f 1/1 2/2 3/3", "f 1/0 2/0 3/0"),
            2,
            "line 7: face corner \"1/0\" names a texture coordinate 0 (they count from 1)",
        ),
        obj(
            "a normal past the end",
            &format!("{TRIANGLE}vn 0 1 0\nf 1//1 2//2 3//1\n"),
            2,
            "line 9: face corner \"2//2\" names a normal 2, and 1 is defined above it",
        ),
        obj(
            "a position past the end",
            &TRIANGLE.replace("3/3", "9/3"),
            2,
            "names a position 9",
        ),
        obj(
            "a bad number on the last line",
            &long,
            2,
            "line 80001: normal: \"one\" is not a number",
        ),
        obj("no faces", "v 0 0 0\n", 2, "no faces: not a mesh"),
        Case {
            what: "a FIFO for a model",
            files: vec![File::Fifo("m.obj")],
            model: Some("m.obj"),
            picture: None,
            light: None,
            exit: 2,
            says: "m.obj: not a regular file",
        },
        Case {
            what: "a folder for a model",
            files: vec![File::Bytes("m.obj/x", Vec::new())],
            model: Some("m.obj"),
            picture: None,
            light: None,
            exit: 2,
            says: "m.obj: it is a folder, not a file",
        },
        Case {
            what: "the light on a triangle",
            files: vec![File::Bytes("m.obj", TRIANGLE.as_bytes().to_vec())],
            model: Some("m.obj"),
            picture: None,
            light: Some([0.5, 0.0, 0.5]),
            exit: 2,
            says: "light.position must not lie on the surface of meshes[0]",
        },
        png("a good picture", real.clone(), 0, "wrote "),
        png(
            "16000 x 16000 declared in 65 bytes",
            declared_png(16_000, 16_000),
            2,
            "16000 x 16000 texels, more than the 16777216 (4096 x 4096) a picture may have",
        ),
        png(
            "a picture cut short",
            real[..real.len() / 2].to_vec(),
            2,
            "not a PNG picture",
        ),
        png(
            "text named .png",
            b"not a picture\n".to_vec(),
            2,
            "not a PNG picture",
        ),
        png(
            "a GIF named .png",
            b"GIF89a\x01\x00\x01\x00".to_vec(),
            2,
            "not a PNG picture",
        ),
    ]
}

/// The chapter's scene with the case's model (in the air above the centre sphere)
/// and picture.
fn scene(case: &Case) -> String {
    edited(&describe(BINARY), |scene| {
        if let Some(file) = case.picture {
            scene["textures"][0] = json!({"type": "image", "file": file});
        }
        if let Some(file) = case.model {
            scene["meshes"] = json!([{
                "model": {"type": "obj", "file": file},
                "position": [0.0, 20.0, 0.0],
                "material": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
            }]);
        }
        if let Some(light) = case.light {
            scene["light"]["position"] =
                json!([light[0], light[1] + 20.0, light[2]]);
        }
    })
}

fn run(case: &Case, folder: &Path) -> (Option<i32>, String, String) {
    for file in &case.files {
        match file {
            File::Bytes(name, bytes) => {
                let path = folder.join(name);
                std::fs::create_dir_all(path.parent().expect("a folder"))
                    .expect("folder");
                std::fs::write(path, bytes).expect("file");
            }
            File::Fifo(name) => {
                let made = Command::new("mkfifo").arg(folder.join(name)).status();
                assert!(made.is_ok_and(|s| s.success()), "mkfifo");
            }
        }
    }
    std::fs::write(folder.join("s.json"), scene(case)).expect("scene");
    let output = Command::new(BINARY)
        .args([
            "--scene",
            "s.json",
            "--width",
            "8",
            "--height",
            "8",
            "--samples",
            "1",
            "-o",
            "out.png",
        ])
        .current_dir(folder)
        .output()
        .expect("the stage runs");
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[cfg(target_os = "linux")]
#[test]
fn hostile_models_and_pictures_are_refused_in_one_line_and_good_ones_render() {
    for case in cases() {
        let folder = tempfile::tempdir().expect("folder");
        let (code, out, err) = run(&case, folder.path());
        let what = case.what;
        assert_eq!(code, Some(case.exit), "{what}: {out}{err}");
        if case.exit == 0 {
            assert!(out.contains(case.says), "{what}: {out}");
            assert!(folder.path().join("out.png").is_file(), "{what}");
        } else {
            assert_eq!(err.lines().count(), 1, "{what}: {err}");
            assert!(err.starts_with("error: "), "{what}: {err}");
            assert!(
                err.contains(case.says),
                "{what}: expected {:?} in {err}",
                case.says
            );
            assert!(
                !folder.path().join("out.png").exists(),
                "{what}: an image was written"
            );
        }
    }
}
