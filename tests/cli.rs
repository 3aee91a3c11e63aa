//! Running a stage's real binary: with bad arguments, it must fail with one clear
//! line and write nothing; with good ones, it must write the image it says it
//! wrote.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

pub mod environment;
pub mod limits;
pub mod paths;
pub mod signals;
pub mod streams;

pub use signals::interrupt;

/// One bad invocation and what it must give.
#[derive(Clone, Debug)]
pub struct Case {
    /// The arguments after the program's name.
    pub args: Vec<String>,
    /// The exit code expected.
    pub exit: i32,
    /// A piece of the one-line error message.
    pub says: String,
    /// Files to create in the run's folder first, as (name, contents).
    pub files: Vec<(String, String)>,
    /// Folders to create in the run's folder first.
    pub folders: Vec<String>,
}

impl Case {
    /// A case with the given arguments, exit code and piece of message.
    pub fn new(args: &[&str], exit: i32, says: &str) -> Self {
        Case {
            args: args.iter().map(|a| a.to_string()).collect(),
            exit,
            says: says.to_string(),
            files: Vec::new(),
            folders: Vec::new(),
        }
    }

    /// The case, with a file written in the run's folder before it runs.
    pub fn with_file(mut self, name: &str, contents: &str) -> Self {
        self.files.push((name.to_string(), contents.to_string()));
        self
    }

    /// The case, with a folder made in the run's folder before it runs.
    pub fn with_folder(mut self, name: &str) -> Self {
        self.folders.push(name.to_string());
        self
    }
}

/// Runs `binary` with `args` in `folder`.
pub fn run_in(binary: &str, folder: &Path, args: &[String]) -> Output {
    Command::new(binary)
        .args(args)
        .current_dir(folder)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {binary}: {e}"))
}

/// The scene a stage renders by default, as its `--describe` prints it.
pub fn describe(binary: &str) -> String {
    let folder = tempfile::tempdir().expect("temporary folder");
    let output = run_in(binary, folder.path(), &["--describe".to_string()]);
    assert!(output.status.success(), "--describe failed");
    String::from_utf8(output.stdout).expect("--describe prints UTF-8")
}

/// The stage's scene (its `--describe` JSON) with one change, as JSON text.
pub fn edited(scene: &str, edit: impl FnOnce(&mut Value)) -> String {
    let mut json: Value =
        serde_json::from_str(scene).expect("--describe prints JSON");
    edit(&mut json);
    json.to_string()
}

/// Bad invocations that every stage must refuse. `scene` is the stage's own scene
/// as JSON, from which the malformed scene files are made.
pub fn common_cases(scene: &str) -> Vec<Case> {
    let bad_scene = |says: &str, edit: fn(&mut Value)| {
        Case::new(&["--scene", "s.json"], 2, says)
            .with_file("s.json", &edited(scene, edit))
    };
    let mut cases = vec![
        Case::new(&["--width", "0"], 2, "--width"),
        Case::new(&["--height", "0"], 2, "--height"),
        Case::new(&["--width", "-5"], 2, "--width"),
        Case::new(&["--height", "70000"], 2, "--height"),
        Case::new(&["--width", "wide"], 2, "--width"),
        Case::new(&["--width"], 2, "--width"),
        Case::new(
            &["--width", "20000", "--height", "20000"],
            2,
            "400000000 pixels",
        ),
        Case::new(&["--threads", "0"], 2, "--threads"),
        Case::new(&["--frobnicate"], 2, "--frobnicate"),
        Case::new(&["--output", "figure.jpg"], 2, "unknown extension '.jpg'"),
        Case::new(&["--output", "figure"], 2, "no extension"),
        Case::new(
            &["--output", "no/such/folder/figure.png"],
            2,
            "does not exist",
        ),
        Case::new(&["--output", "taken.png"], 2, "is a folder")
            .with_folder("taken.png"),
        Case::new(
            &["--scene", "absent.json"],
            2,
            "cannot read scene file absent.json",
        ),
        Case::new(&["--scene", "s.json"], 2, "line 1 column")
            .with_file("s.json", "{ \"camera\": "),
        Case::new(&["--scene", "s.json"], 2, "line 1 column")
            .with_file("s.json", "{\"bounces\": NaN}"),
        bad_scene("spheres[0].radius must be from 0.001 to 1e6", |j| {
            j["spheres"][0]["radius"] = (-10.0).into()
        }),
        bad_scene("unknown variant `metal`", |j| {
            j["spheres"][0]["material"]["type"] = "metal".into()
        }),
        bad_scene("spheres[0]: missing field `radius`", |j| {
            j["spheres"][0]
                .as_object_mut()
                .map(|sphere| sphere.remove("radius"));
        }),
        bad_scene("camera.fov_degrees", |j| {
            j["camera"]["fov_degrees"] = (-60.0).into()
        }),
        bad_scene("light.power", |j| j["light"]["power"] = (-1.0).into()),
        bad_scene("camera.position", |j| {
            j["camera"]["position"] = serde_json::json!([0.0, 0.0])
        }),
    ];
    cases.extend(limits::cases(scene));
    cases.extend(paths::cases());
    if Path::new("/sys").is_dir() {
        // sysfs refuses new files, even to root: a folder that exists but cannot be
        // written.
        cases.push(Case::new(
            &["--output", "/sys/figure.png"],
            1,
            "cannot write in /sys",
        ));
    }
    cases
}

/// A scene file with a sphere of a material the stage cannot shade.
pub fn unshadable(scene: &str, material: Value) -> Case {
    let text = edited(scene, |j| j["spheres"][0]["material"] = material);
    Case::new(&["--scene", "s.json"], 2, "cannot shade").with_file("s.json", &text)
}

/// Runs every case in a fresh folder and checks the exit code, that stderr is one
/// line holding the expected words and no panic, and that the folder holds nothing
/// new afterwards.
pub fn check_failures(binary: &str, cases: &[Case]) {
    assert!(cases.len() >= 10, "too few cases to mean much");
    for case in cases {
        let folder = tempfile::tempdir().expect("temporary folder");
        for name in &case.folders {
            std::fs::create_dir(folder.path().join(name)).expect("folder");
        }
        for (name, contents) in &case.files {
            std::fs::write(folder.path().join(name), contents).expect("file");
        }
        let before = listing(folder.path());
        let output = run_in(binary, folder.path(), &case.args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        let shown = format!("{binary} {:?}", case.args);
        assert_eq!(
            output.status.code(),
            Some(case.exit),
            "{shown}: exit code; stderr: {stderr}"
        );
        assert_eq!(
            stderr.lines().count(),
            1,
            "{shown}: stderr is not one line: {stderr}"
        );
        assert!(stderr.starts_with("error: "), "{shown}: {stderr}");
        assert!(
            stderr.contains(&case.says),
            "{shown}: expected {:?} in {stderr}",
            case.says
        );
        assert!(!stderr.contains("panicked"), "{shown}: {stderr}");
        assert!(output.stdout.is_empty(), "{shown}: printed on stdout");
        assert_eq!(listing(folder.path()), before, "{shown}: files appeared");
    }
}

/// Runs the binary with no arguments in an empty folder and checks that it writes
/// `renders/<name>.png` at 512 x 512, saying so in one line; returns the PNG's
/// bytes.
pub fn check_default_run(binary: &str, name: &str) -> Vec<u8> {
    let folder = tempfile::tempdir().expect("temporary folder");
    let output = run_in(binary, folder.path(), &[]);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{binary}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    assert!(
        stdout.starts_with(&format!(
            "wrote renders/{name}.png: 512 x 512 pixels, rendered in "
        )),
        "{stdout}"
    );
    let file = folder.path().join("renders").join(format!("{name}.png"));
    let bytes = std::fs::read(&file).expect("the figure was written");
    assert_eq!(&bytes[1..4], b"PNG");
    assert_eq!(listing(folder.path()), vec!["renders".to_string()]);
    assert_eq!(
        listing(&folder.path().join("renders")),
        vec![format!("{name}.png")]
    );
    bytes
}

/// The names in a folder, sorted.
pub fn listing(folder: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder)
        .expect("folder")
        .map(|entry| {
            entry
                .expect("entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    names.sort();
    names
}

/// Runs the binary twice on a small image: once with its own scene, once with that
/// scene as `--describe` printed it, read back with `--scene`. The two images must
/// be the same file.
pub fn check_describe_round_trip(binary: &str, extra: &[&str]) {
    let folder = tempfile::tempdir().expect("temporary folder");
    let scene = describe(binary);
    std::fs::write(folder.path().join("scene.json"), &scene).expect("scene file");
    let mut args: Vec<String> = ["--width", "24", "--height", "20"]
        .iter()
        .map(|a| a.to_string())
        .collect();
    args.extend(extra.iter().map(|a| a.to_string()));
    let own = [args.clone(), vec!["-o".into(), "own.png".into()]].concat();
    let read = [
        args,
        vec![
            "--scene".into(),
            "scene.json".into(),
            "-o".into(),
            "read.png".into(),
        ],
    ]
    .concat();
    for run in [own, read] {
        let output = run_in(binary, folder.path(), &run);
        assert!(
            output.status.success(),
            "{run:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    let own = std::fs::read(folder.path().join("own.png")).expect("own.png");
    let read = std::fs::read(folder.path().join("read.png")).expect("read.png");
    assert!(
        own == read,
        "{binary}: the described scene renders differently"
    );
}

/// Sphere names that hold brackets, commas, quotes and escapes come back from
/// `--describe` exactly as they were given.
pub fn check_names_round_trip(binary: &str) {
    let names = [
        "pos[1,2]",
        "[3, 4]",
        "a \"[5,6]\" b",
        "back\\slash[7]",
        "[\n8]",
    ];
    let scene = edited(&describe(binary), |j| {
        for name in names {
            let mut sphere = j["spheres"][0].clone();
            sphere["name"] = Value::from(name);
            if let Some(list) = j["spheres"].as_array_mut() {
                list.push(sphere);
            }
        }
    });
    let folder = tempfile::tempdir().expect("temporary folder");
    std::fs::write(folder.path().join("s.json"), &scene).expect("scene file");
    let args = ["--scene", "s.json", "--describe"].map(String::from);
    let output = run_in(binary, folder.path(), &args);
    assert!(output.status.success(), "{output:?}");
    let described: Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let read: Vec<&str> = described["spheres"]
        .as_array()
        .expect("spheres")
        .iter()
        .filter_map(|s| s["name"].as_str())
        .collect();
    for name in names {
        assert!(
            read.contains(&name),
            "{name:?} came back as one of {read:?}"
        );
    }
}

/// Everything of the system around a run that every stage must meet alike: streams
/// that cannot be written, memory and file-size limits, permissions, names that
/// `--describe` must keep.
pub fn check_environment(binary: &str) {
    streams::check_streams(binary);
    environment::check_memory_limits(binary);
    environment::check_file_too_large(binary);
    environment::check_permissions_kept(binary);
    check_names_round_trip(binary);
}
