//! What a stage binary does, from its parsed options to the written file.

use std::fmt;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::cli::{CommonArgs, MAX_PIXELS, StageCommand};
use crate::output::{self, Format};
use crate::render::{self, RenderError, Watch};
use crate::scene::Scene;
use crate::scene_file;
use crate::stage::Stage;

/// Set by Ctrl-C (or SIGTERM); the render loop stops at the next pixel.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Why a run failed, and the exit code that says so.
#[derive(Debug)]
enum Failure {
    /// A bad option or a bad scene: exit 2.
    Usage(String),
    /// Reading or writing a file failed: exit 1.
    Io(String),
    /// The render did not finish.
    Render(RenderError),
}

impl Failure {
    fn code(&self) -> u8 {
        match self {
            Failure::Usage(_) => 2,
            Failure::Io(_) | Failure::Render(RenderError::OutOfMemory { .. }) => 1,
            Failure::Render(RenderError::Threads(_)) => 1,
            Failure::Render(RenderError::Cancelled) => 130,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Usage(why) | Failure::Io(why) => f.write_str(why),
            Failure::Render(why) => write!(f, "{why}"),
        }
    }
}

/// The whole of a stage's binary: parses the command line into `C`, then [`run`]s its stage.
pub fn main<C: StageCommand>() -> ExitCode {
    let command: C = crate::cli::parse();
    run(command.common(), &command.stage())
}

/// Runs a stage as a command-line tool: reads or builds the scene, renders it and writes the
/// image, then prints one line saying what it wrote. Errors print one line on stderr and give a
/// non-zero exit code: 2 for bad options or scenes, 1 for I/O failures, 130 when interrupted.
pub fn run<S: Stage>(args: &CommonArgs, stage: &S) -> ExitCode {
    match execute(args, stage) {
        Ok(Some(line)) => {
            println!("{line}");
            ExitCode::SUCCESS
        }
        Ok(None) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {failure}");
            ExitCode::from(failure.code())
        }
    }
}

fn execute<S: Stage>(args: &CommonArgs, stage: &S) -> Result<Option<String>, Failure> {
    let scene = match &args.scene {
        Some(path) => scene_file::load(path).map_err(|e| Failure::Usage(e.to_string()))?,
        None => stage.scene(),
    };
    if args.describe {
        println!("{}", scene_file::describe(&scene));
        return Ok(None);
    }
    check_scene(stage, &scene).map_err(Failure::Usage)?;
    check_size(args.width, args.height)?;
    let path = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.png", S::NAME)));
    let format = check_output(&path)?;
    let threads = match args.threads {
        Some(n) => usize::from(n),
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };

    // Without a handler Ctrl-C would kill the process at once; with it, the render stops
    // cleanly at the next pixel and no file is written. (It can only be installed once.)
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    let progress = progress_bar(args.height);
    let watch = Watch {
        cancel: Some(&INTERRUPTED),
        progress: Some(&progress),
    };
    let start = Instant::now();
    let image = render::render(stage, &scene, args.width, args.height, threads, &watch);
    let elapsed = start.elapsed();
    progress.finish_and_clear();
    let rendered = image.map_err(Failure::Render)?;

    output::write(&path, &rendered.image, format, scene.gamma)
        .map_err(|e| Failure::Io(format!("cannot write {}: {e}", path.display())))?;
    let seconds = elapsed.as_secs_f64();
    Ok(Some(format!(
        "wrote {}: {} x {} pixels, rendered in {seconds:.3} s{}, {:.1} Mrays/s",
        path.display(),
        args.width,
        args.height,
        stage.summary(&scene, args.width, args.height, elapsed),
        rendered.rays as f64 / seconds.max(1e-9) / 1e6,
    )))
}

/// Whether the stage can render the scene: every material one it shades, every feature (a pixel
/// filter, a lamp, a lens) one it renders. If not, the one-line reason, naming the stage where
/// what it lacks arrives.
pub fn check_scene<S: Stage>(stage: &S, scene: &Scene) -> Result<(), String> {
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
    for (feature, field) in scene.features() {
        if !stage.renders(feature) {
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

fn check_size(width: u32, height: u32) -> Result<(), Failure> {
    let pixels = u64::from(width) * u64::from(height);
    if pixels > MAX_PIXELS {
        return Err(Failure::Usage(format!(
            "--width {width} x --height {height} is {pixels} pixels, more than the {MAX_PIXELS} (8192 x 8192) allowed"
        )));
    }
    Ok(())
}

/// Checks, before any rendering, that the image can be written where it is asked for.
fn check_output(path: &Path) -> Result<Format, Failure> {
    let shown = path.display();
    let format =
        Format::from_path(path).map_err(|e| Failure::Usage(format!("--output {shown}: {e}")))?;
    if path.is_dir() {
        return Err(Failure::Usage(format!(
            "--output {shown} is a folder, not a file"
        )));
    }
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        return Err(Failure::Usage(format!(
            "--output {shown}: the folder {} does not exist",
            folder.display()
        )));
    }
    // Try a file in that folder now rather than after a long render.
    tempfile::Builder::new()
        .prefix(".probe-")
        .tempfile_in(folder)
        .map_err(|e| {
            Failure::Io(format!(
                "cannot write in {}: {}",
                folder.display(),
                e.kind()
            ))
        })?;
    Ok(format)
}

/// A bar of rows done, drawn on stderr when it is a terminal and hidden when it is not.
fn progress_bar(rows: u32) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(u64::from(rows)), ProgressDrawTarget::stderr());
    let style =
        ProgressStyle::with_template("{elapsed_precise} [{wide_bar}] {pos}/{len} rows, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}
