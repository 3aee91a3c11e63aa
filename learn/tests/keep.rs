//! The learner's work is never lost: `solution --apply` keeps every body of theirs under a
//! name never reused, `next` leaves a function they changed as they wrote it and moves on
//! only from a chapter whose check passed (or with `--anyway`), and Ctrl-C ends a check,
//! the learner's stage with it, at once.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use learn::chapters::CHAPTERS;
use learn::lookup::unique_name;

fn learn(args: &[&str]) -> (i32, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_learn"))
        .args(args)
        .current_dir(env!("CARGO_TARGET_TMPDIR"))
        .output()
        .expect("learn runs");
    let mut text = String::from_utf8_lossy(&output.stdout).into_owned();
    text.push_str(&String::from_utf8_lossy(&output.stderr));
    (output.status.code().unwrap_or(-1), text)
}

/// A new copy for `chapter` in a fresh folder named `name`.
fn new_copy(name: &str, chapter: u32) -> (PathBuf, String) {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&root);
    let arg = root.display().to_string();
    let (code, text) = learn(&["new", &chapter.to_string(), &arg]);
    assert_eq!(code, 0, "{text}");
    (root, arg)
}

/// A new copy for chapter 1 in a fresh folder named `name`, its functions the book's.
fn solved_copy(name: &str) -> (PathBuf, String) {
    let (root, copy) = new_copy(name, 1);
    let chapter = &CHAPTERS[0];
    for function in chapter.functions {
        let name = unique_name(chapter, function);
        let (code, text) = learn(&["solution", &name, "--apply", "--copy", &copy]);
        assert_eq!(code, 0, "{text}");
    }
    (root, copy)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).expect("readable")
}

/// Replaces the first `from` in the copy's `file` by `to`.
fn edit(root: &Path, file: &str, from: &str, to: &str) {
    let path = root.join(file);
    let text = read(&path);
    assert!(text.contains(from), "{file} has no {from}");
    std::fs::write(&path, text.replacen(from, to, 1)).expect("writable");
}

const SHADING: &str = "stages/stage4_shadows/src/shading.rs";

#[test]
fn applying_a_solution_keeps_every_version_of_the_learners_under_a_new_name() {
    let (root, copy) = new_copy("keep-apply", 4);
    let apply =
        || learn(&["solution", "light_visible", "--apply", "--copy", &copy]);
    // Half written: a line of theirs, and the todo!() still there.
    edit(
        &root,
        SHADING,
        "let _ = (scene, hit, epsilon);",
        "let mine = hit.point + epsilon * hit.normal; let _ = (scene, mine);",
    );
    let (code, text) = apply();
    assert_eq!(code, 0, "{text}");
    let first = root.join("replaced/light_visible.1.rs");
    assert!(text.contains("yours is kept in"), "{text}");
    assert!(
        read(&first).contains("let mine = hit.point"),
        "{}",
        read(&first)
    );
    // Again: theirs is the reference's now, so nothing is kept or changed.
    let before = read(&root.join(SHADING));
    let (code, text) = apply();
    assert_eq!(code, 0, "{text}");
    assert!(
        text.contains("already has the reference's light_visible"),
        "{text}"
    );
    assert_eq!(read(&root.join(SHADING)), before);
    assert!(!root.join("replaced/light_visible.2.rs").exists());
    // A second version of theirs goes to a second file; the first stays as it was.
    edit(
        &root,
        SHADING,
        "epsilon: f64) -> bool {",
        "epsilon: f64) -> bool {\n    // try two",
    );
    let (code, text) = apply();
    assert_eq!(code, 0, "{text}");
    assert!(read(&first).contains("let mine = hit.point"));
    let second = read(&root.join("replaced/light_visible.2.rs"));
    assert!(second.contains("try two"), "{second}");
    // The untouched todo!() body is nothing of theirs: applied over, nothing kept.
    let (root, copy) = new_copy("keep-apply-todo", 4);
    let (code, text) =
        learn(&["solution", "light_visible", "--apply", "--copy", &copy]);
    assert_eq!(code, 0, "{text}");
    assert!(!text.contains("kept"), "{text}");
    assert!(!root.join("replaced").exists());
}

#[test]
fn next_moves_on_only_from_a_passed_chapter_and_keeps_a_function_the_learner_changed()
 {
    let (root, copy) = new_copy("keep-next", 1);
    let (code, text) = learn(&["next", &copy]);
    assert_eq!(code, 2, "{text}");
    assert!(
        text.contains("chapter 1's check has not passed yet: run `cargo learn check`, or `cargo learn next --anyway`"),
        "{text}"
    );
    assert!(!root.join("stages/stage2_spheres").exists());
    // Chapter 14's Mesh::closest is in a file a chapter-13 copy has already.
    let (root, copy) = new_copy("keep-next-14", 13);
    let chapter14 = &CHAPTERS[13];
    let closest = chapter14
        .functions
        .iter()
        .find(|f| f.name == "Mesh::closest")
        .expect("chapter 14 writes Mesh::closest");
    assert!(
        root.join(closest.file).is_file()
            && !root.join("stages/stage14_bvh").exists(),
        "{}",
        closest.file
    );
    let marker = "// my own dispatch, written while at chapter 13\n            ";
    edit(
        &root,
        closest.file,
        "Some(faster) => faster.closest(ray, t_max),",
        &format!("{marker}Some(faster) => faster.closest(ray, t_max),"),
    );
    let (code, text) = learn(&["next", &copy, "--anyway"]);
    assert_eq!(code, 0, "{text}");
    assert!(
        text.contains(&format!(
            "Kept your own Mesh::closest in {}, which you had changed",
            closest.file
        )),
        "{text}"
    );
    assert!(read(&root.join(closest.file)).contains(marker));
    // Its other functions are chapter 14's to write.
    let (code, text) = learn(&["list", &copy]);
    assert_eq!(code, 0, "{text}");
    for function in chapter14
        .functions
        .iter()
        .filter(|f| f.name != closest.name)
    {
        let line = format!(
            "  {}  in {}  [todo]",
            unique_name(chapter14, function),
            function.file
        );
        assert!(text.contains(&line), "{line}: {text}");
    }
}

/// The processes whose command line names `program`.
fn running(program: &Path) -> Vec<u32> {
    let wanted = program.as_os_str().as_encoded_bytes().to_vec();
    let mut found = Vec::new();
    for entry in std::fs::read_dir("/proc").into_iter().flatten().flatten() {
        let Some(pid) = entry.file_name().to_str().and_then(|n| n.parse().ok())
        else {
            continue;
        };
        let cmdline =
            std::fs::read(entry.path().join("cmdline")).unwrap_or_default();
        if cmdline.split(|b| *b == 0).next() == Some(&wanted[..]) {
            found.push(pid);
        }
    }
    found
}

#[cfg(target_os = "linux")]
#[test]
fn ctrl_c_ends_a_stuck_check_and_the_learners_stage_within_a_second() {
    let (root, copy) = solved_copy("keep-interrupt");
    // A pixel that never ends.
    edit(
        &root,
        "stages/stage1_light/src/shading.rs",
        "let Some(hit) = scene.hit(ray) else {",
        "while ray.origin.x.is_finite() {\n        std::hint::spin_loop();\n    }\n    let Some(hit) = scene.hit(ray) else {",
    );
    let mut check = Command::new(env!("CARGO_BIN_EXE_learn"))
        .args(["check", &copy, "--size", "16"])
        .current_dir(env!("CARGO_TARGET_TMPDIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("learn runs");
    let stage = std::fs::canonicalize(&root)
        .expect("the copy")
        .join("target/debug/stage1_light");
    let start = Instant::now();
    while running(&stage).is_empty() {
        assert!(
            check.try_wait().expect("waits").is_none(),
            "the check ended before the stage ran"
        );
        assert!(
            start.elapsed() < Duration::from_secs(600),
            "the stage never ran"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(300)); // well into its first pixel
    let sent = Instant::now();
    let status = Command::new("kill")
        .args(["-INT", &check.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
    let code = loop {
        if let Some(status) = check.try_wait().expect("waits") {
            break status.code();
        }
        assert!(
            sent.elapsed() < Duration::from_secs(5),
            "learn is still running"
        );
        std::thread::sleep(Duration::from_millis(10));
    };
    let took = sent.elapsed();
    assert_eq!(code, Some(130));
    assert!(took < Duration::from_secs(1), "took {took:?}");
    assert_eq!(
        running(&stage),
        Vec::<u32>::new(),
        "the stage is left running"
    );
    eprintln!(
        "Ctrl-C ended the check in {:.0} ms",
        took.as_secs_f64() * 1e3
    );
}

#[test]
fn watch_checks_again_when_a_file_is_saved() {
    let (root, copy) = solved_copy("keep-watch");
    let mut watch = Command::new(env!("CARGO_BIN_EXE_learn"))
        .args(["watch", &copy, "--size", "16", "--rounds", "2"])
        .current_dir(env!("CARGO_TARGET_TMPDIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("learn runs");
    let mut stdout = watch.stdout.take().expect("piped");
    let seen = std::sync::Arc::new(std::sync::Mutex::new(String::new()));
    let reader = {
        let seen = seen.clone();
        std::thread::spawn(move || {
            let mut chunk = [0u8; 4096];
            while let Ok(n) = std::io::Read::read(&mut stdout, &mut chunk) {
                if n == 0 {
                    break;
                }
                let text = String::from_utf8_lossy(&chunk[..n]).into_owned();
                seen.lock().expect("lock").push_str(&text);
            }
        })
    };
    let start = Instant::now();
    while !seen.lock().expect("lock").contains("Watching") {
        assert!(start.elapsed() < Duration::from_secs(600), "no first check");
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(
        seen.lock()
            .expect("lock")
            .contains("cargo learn watch: agrees.")
    );
    edit(
        &root,
        "stages/stage1_light/src/shading.rs",
        "irradiance(&scene.light, hit.point, hit.normal) / PI",
        "irradiance(&scene.light, hit.point, hit.normal) * 2.0 / PI",
    );
    let status = watch.wait().expect("learn ends after two checks");
    reader.join().expect("reader");
    assert!(status.success());
    let text = seen.lock().expect("lock").clone();
    let second = text.rsplit("\x1b[2J\x1b[H").next().unwrap_or("");
    assert!(
        second.starts_with("cargo learn watch: DIFFERS."),
        "{second}"
    );
}
