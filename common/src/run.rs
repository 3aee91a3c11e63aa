//! What a stage binary does, from its parsed options to the written file.
//!
//! Exit codes (the README says the same): 0 when the image was written (or the
//! scene described); 2 when the command or the scene is wrong; 1 when the system
//! could not do what was asked; 128 plus the signal's number when a signal stopped
//! the run, and 141 when standard output was closed by its reader. See [`failure`].

pub mod cli;
pub mod default_output;
pub mod failure;
pub mod stop;
pub mod streams;

use std::path::Path;
use std::process::ExitCode;
use std::sync::atomic::Ordering;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::cli::{CommonArgs, MAX_PIXELS, StageCommand};
use crate::course_scene::CourseScene;
use crate::encode::Display;
use crate::feature::Feature;
use crate::output::{self, WriteError, memory, target};
use crate::render::{self, RenderError, Watch};
use crate::scene_file::{self, LoadError, SceneFile};
use crate::stage::Stage;

use failure::Failure;
use stop::Signal;

/// The whole of a stage's binary: parses the command line into `C`, then [`run`]s
/// its stage.
pub fn main<C: StageCommand>() -> ExitCode {
    let command: C = crate::cli::parse();
    run_command(&command)
}

/// Runs a parsed command line: the chapter's function checks with
/// `--check-functions N` ([`StageCommand::cases`]), else the render ([`run`]).
pub fn run_command<C: StageCommand>(command: &C) -> ExitCode {
    match command.common().check_functions {
        Some(count) => crate::cases::main(|| C::cases(count)),
        None => run_noting(
            command.common(),
            &command.stage(),
            |file, folder| command.scene_from(file, folder),
            command.note(),
        ),
    }
}

/// Runs a stage as a command-line tool: reads or builds the scene, renders it and
/// writes the image, then prints one line saying what it wrote. Errors print one
/// line on stderr and give a non-zero exit code: 2 for a wrong command or scene, 1
/// when the system fails (a file cannot be read or written, memory runs out), 128 +
/// the signal's number when stopped by one.
pub fn run<S: Stage>(args: &CommonArgs, stage: &S) -> ExitCode {
    run_noting(args, stage, S::Scene::from_file, None)
}

/// [`run`], with the scene of a file made by `scene_from`, then `note`, if any, on
/// a line of its own after the image is written.
fn run_noting<S: Stage>(
    args: &CommonArgs,
    stage: &S,
    scene_from: impl FnOnce(SceneFile, &Path) -> Result<S::Scene, LoadError>,
    note: Option<String>,
) -> ExitCode {
    let default = default_output::default_output(S::NAME, std::env::args_os());
    match execute(args, stage, scene_from, &default, note) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            if let Some(message) = failure.message() {
                streams::error_line(&message);
            }
            ExitCode::from(failure.code())
        }
    }
}

fn execute<S: Stage>(
    args: &CommonArgs,
    stage: &S,
    scene_from: impl FnOnce(SceneFile, &Path) -> Result<S::Scene, LoadError>,
    default: &Path,
    note: Option<String>,
) -> Result<(), Failure> {
    // The scene as a file holds it, and the stage's own scene of it. A file's
    // models and pictures are read here, as the stage's chapters use them, so that
    // a file that cannot be rendered is not described either.
    let failed = |e: LoadError| match e {
        LoadError::Unreadable(why) => Failure::Environment(why),
        LoadError::Invalid(why) => Failure::Usage(why),
    };
    let (file, scene) = match &args.scene {
        Some(path) => {
            let file = scene_file::load(path).map_err(failed)?;
            let folder = scene_file::folder_of(path);
            let scene = scene_from(file.clone(), folder)
                .map_err(|e| failed(e.within(&path.display().to_string())))?;
            (file, scene)
        }
        None => {
            let scene = stage.scene();
            (scene.to_file(), scene)
        }
    };
    if args.describe {
        return streams::print(&scene_file::describe(&file), "--describe");
    }
    // From here on a signal no longer ends the process at once (which could leave
    // the probe file of the output's folder behind): the run stops at the next
    // pixel or write, removes its temporary file and exits with the signal's code.
    // Until here nothing was written, and reading the scene (from a terminal, a
    // pipe) stays stoppable by the signal's default.
    stop::watch().map_err(|e| {
        Failure::Environment(format!("cannot watch for Ctrl-C: {e}"))
    })?;
    check_scene(stage, &file).map_err(Failure::Usage)?;
    check_size(args.width, args.height)?;
    let display = Display::new(stage.channel(), file.gamma);
    let path = match &args.output {
        Some(path) => path.clone(),
        None => {
            let folder = default.parent().unwrap_or(Path::new("."));
            std::fs::create_dir_all(folder).map_err(|e| {
                Failure::Environment(format!(
                    "cannot make the folder {}: {e}",
                    folder.display()
                ))
            })?;
            default.to_path_buf()
        }
    };
    let format = target::check(&path).map_err(|e| match e {
        target::TargetError::Wrong(why) => Failure::Usage(why),
        target::TargetError::Refused(why) => Failure::Environment(why),
    })?;
    // The memory the encoding needs is taken now, and the image's and the encoder's
    // probed, so that a lack of it is said before the render rather than after.
    let need = memory::need(args.width, args.height, format);
    let short = || {
        Failure::Environment(format!(
            "not enough memory: {} x {} pixels written to {} need about {}",
            args.width,
            args.height,
            path.display(),
            memory::shown(need)
        ))
    };
    let reserved = output::Reserved::new(args.width, args.height, format)
        .map_err(|_| short())?;
    if !memory::available(need - reserved.bytes() as u64) {
        return Err(short());
    }
    let threads = match args.threads {
        Some(n) => usize::from(n),
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };

    let progress = progress_bar(args.height);
    let watch = Watch {
        cancel: Some(&stop::REQUESTED),
        progress: Some(&progress),
    };
    let start = Instant::now();
    let rendered =
        render::render(stage, &scene, args.width, args.height, threads, &watch);
    let elapsed = start.elapsed();
    progress.finish_and_clear();
    let rendered = rendered.map_err(|e| match e {
        RenderError::Cancelled => Failure::Stopped(stopped_by()),
        other => Failure::Environment(other.to_string()),
    })?;
    let rays = rendered.rays;

    output::write_until(&path, rendered.image, reserved, display, stop_requested)
        .map_err(|e| match e {
        WriteError::Stopped => Failure::Stopped(stopped_by()),
        other => Failure::Environment(format!(
            "cannot write {}: {other}",
            path.display()
        )),
    })?;
    let seconds = elapsed.as_secs_f64();
    let line = format!(
        "wrote {}: {} x {} pixels, rendered in {seconds:.3} s{}, {:.1} Mrays/s",
        path.display(),
        args.width,
        args.height,
        stage.summary(&scene, args.width, args.height, elapsed),
        rays as f64 / seconds.max(1e-9) / 1e6,
    );
    let written = format!("the image {} was written", path.display());
    streams::print(&line, &written)?;
    match note {
        Some(note) => streams::print(&note, &written),
        None => Ok(()),
    }
}

fn stop_requested() -> bool {
    stop::REQUESTED.load(Ordering::SeqCst)
}

fn stopped_by() -> Signal {
    stop::requested().unwrap_or(Signal::Interrupt)
}

/// Whether the stage can render the scene: every material one it shades, every
/// feature (a pixel filter, a lamp, a lens, a mesh) one it renders. If not, the
/// one-line reason, naming the stage where what it lacks arrives.
pub fn check_scene<S: Stage>(stage: &S, scene: &SceneFile) -> Result<(), String> {
    for (index, sphere) in scene.spheres.iter().enumerate() {
        let material = &sphere.material;
        if !stage.shades(material) {
            return Err(format!(
                "spheres[{index}] is {}, which {} cannot shade ({} surfaces arrive in {})",
                material.name(),
                S::NAME,
                material.name(),
                material.first_stage(),
            ));
        }
    }
    for (index, mesh) in scene.meshes.iter().enumerate() {
        let material = &mesh.material;
        if !stage.shades(material) {
            return Err(format!(
                "meshes[{index}] is {}, which {} cannot shade ({} surfaces arrive in {})",
                material.name(),
                S::NAME,
                material.name(),
                material.first_stage(),
            ));
        }
    }
    for (feature, field) in scene.features() {
        if !renders::<S>(feature) {
            return Err(format!(
                "{field}, which {} cannot render ({} arrive in {})",
                S::NAME,
                feature.name(),
                feature.first_stage(),
            ));
        }
    }
    Ok(())
}

/// Whether the stage renders the feature: a feature arrives with a chapter, and
/// every later chapter keeps it, so a stage renders those of its chapter and the
/// ones before.
fn renders<S: Stage>(feature: Feature) -> bool {
    chapter(S::NAME) >= chapter(feature.first_stage())
}

/// The chapter of a stage's name: 10 for `stage10_area_light` (0 for a name that
/// is not a stage's).
fn chapter(name: &str) -> u32 {
    let digits = name.trim_start_matches("stage");
    let end = digits.find(|c: char| !c.is_ascii_digit());
    digits[..end.unwrap_or(digits.len())].parse().unwrap_or(0)
}

fn check_size(width: u32, height: u32) -> Result<(), Failure> {
    let pixels = u64::from(width) * u64::from(height);
    if pixels > MAX_PIXELS {
        return Err(Failure::Usage(format!(
            "--width {width} x --height {height} is {pixels} pixels, more than the {MAX_PIXELS} (8192 x 8192) allowed"
        )));
    }
    Ok(())
}

/// A bar of rows done, drawn on stderr when it is a terminal and hidden when it is
/// not.
fn progress_bar(rows: u32) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(
        Some(u64::from(rows)),
        ProgressDrawTarget::stderr(),
    );
    let style = ProgressStyle::with_template(
        "{elapsed_precise} [{wide_bar}] {pos}/{len} rows, {eta} left",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}
