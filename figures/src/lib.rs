//! The figures of the book: which stage makes each, with which arguments, and how
//! to render them. The arguments are parsed by each stage's own command line
//! ([`StageCommand`]), so a figure is exactly what
//! `cargo run --release -p <stage> -- <arguments>` writes.

pub mod convergence;
pub mod diagrams;
pub mod listings;
pub mod manifest;
pub mod pages;
pub mod stages;
pub mod write;

use common::Image;

/// One figure of the book.
#[derive(Clone, Copy, Debug)]
pub struct Figure {
    /// File name in `book/src/figures/`.
    pub file: &'static str,
    /// The report's figure number, for the figures the report has.
    pub report: Option<u32>,
    /// The caption: the report's, for its figures.
    pub caption: &'static str,
    /// The stage that renders it.
    pub stage: &'static str,
    /// Its arguments, after `cargo run --release -p <stage> --`.
    pub arguments: &'static str,
    /// Quick enough (well under a second) for the tests to render again at full
    /// size.
    pub quick: bool,
}

impl Figure {
    /// The command that renders the figure.
    pub fn command(&self) -> String {
        let base = format!("cargo run --release -p {}", self.stage);
        if self.arguments.is_empty() {
            base
        } else {
            format!("{base} -- {}", self.arguments)
        }
    }

    /// How the book names it: "Figure 4" for the report's, its caption for the
    /// others.
    pub fn label(&self) -> String {
        match self.report {
            Some(number) => format!("Figure {number}"),
            None => self.caption.to_string(),
        }
    }

    /// Whether it is the picture of a mistake, for a chapter's "What goes wrong".
    pub fn is_mistake(&self) -> bool {
        self.arguments.contains("--mistake")
    }
}

/// A figure of the report, number `number`.
const fn report(
    file: &'static str,
    number: u32,
    caption: &'static str,
    stage: &'static str,
    arguments: &'static str,
    quick: bool,
) -> Figure {
    Figure {
        file,
        report: Some(number),
        caption,
        stage,
        arguments,
        quick,
    }
}

/// A figure of this course's own.
const fn extra(
    file: &'static str,
    caption: &'static str,
    stage: &'static str,
    arguments: &'static str,
    quick: bool,
) -> Figure {
    Figure {
        file,
        report: None,
        caption,
        stage,
        arguments,
        quick,
    }
}

/// Every figure, in the book's order: the report's, this course's own, and the
/// pictures of the chapters' classic mistakes.
#[rustfmt::skip]
pub const FIGURES: &[Figure] = &[
    extra("fig00-flat.png", "The step before lighting: a flat disc", "stage1_light", "--flat", true),
    report("fig01-light.png", 1, "Light", "stage1_light", "", true),
    report("fig02-spheres.png", 2, "Light with multiple spheres", "stage2_spheres", "", true),
    report("fig03-colors.png", 3, "Light with multiple spheres with different colors",
        "stage3_colors", "", true),
    report("fig04-shadow-acne.png", 4, "Cast shadows (the noisy one)", "stage4_shadows",
        "--epsilon 0", true),
    report("fig05-shadows.png", 5, "Cast shadows without noise", "stage4_shadows", "", true),
    report("fig06-mirror.png", 6, "Specular surface", "stage5_mirror", "", true),
    report("fig07-refraction.png", 7, "Transparent surface", "stage6_refraction", "", true),
    extra("ch6-bubble.png", "An air bubble in the glass: total internal reflection",
        "stage6_refraction", "--bubble", true),
    extra("ch7-gamma-alone.png", "Gamma correction alone, with chapter 6's light",
        "stage7_gamma", "--power 5e4", true),
    report("fig08-gamma.png", 8, "Transparent surface with gamma correction", "stage7_gamma",
        "", true),
    report("fig09-indirect-1.png", 9, "Indirect lighting, n = 1", "stage8_indirect",
        "--samples 1", false),
    report("fig10-indirect-10.png", 10, "Indirect lighting, n = 10", "stage8_indirect",
        "--samples 10", false),
    report("fig11-indirect-100.png", 11, "Indirect lighting, n = 100", "stage8_indirect",
        "--samples 100", false),
    report("fig12-indirect-1000.png", 12, "Indirect lighting, n = 1000", "stage8_indirect",
        "--samples 1000", false),
    extra("mistakes/ch1-no-cosine.png", "Irradiance without the cosine", "stage1_light",
        "--mistake no-cosine", true),
    extra("mistakes/ch1-no-pi.png", "The pixel without the BRDF's 1/pi", "stage1_light",
        "--mistake no-pi", true),
    extra("mistakes/ch1-unnormalised-ray.png", "A camera ray 443 units long", "stage1_light",
        "--mistake unnormalised-ray", true),
    extra("mistakes/ch2-first-hit.png", "The first sphere of the list, not the closest",
        "stage2_spheres", "--mistake first-hit", true),
    extra("mistakes/ch3-albedo255.png", "Colours from 0 to 255", "stage3_colors",
        "--mistake albedo255", true),
    extra("mistakes/ch4-reversed-shadow-ray.png", "The shadow ray along P - L",
        "stage4_shadows", "--mistake reversed-shadow-ray", true),
    extra("mistakes/ch5-mirror-no-offset.png", "The reflected ray without the offset",
        "stage5_mirror", "--mistake mirror-no-offset", true),
    extra("mistakes/ch6-offset-wrong-side.png", "The refracted ray started outside the glass",
        "stage6_refraction", "--mistake offset-wrong-side", true),
    extra("mistakes/ch6-no-total-reflection.png",
        "Refraction without total internal reflection: NaN, drawn magenta",
        "stage6_refraction", "--bubble --mistake no-total-reflection", true),
    extra("mistakes/ch7-gamma-twice.png", "Gamma encoding applied twice", "stage7_gamma",
        "--mistake gamma-twice", true),
    extra("mistakes/ch8-uniform-density.png",
        "Cosine-distributed directions divided by the uniform density", "stage8_indirect",
        "--samples 100 --mistake uniform-density", false),
    extra("mistakes/ch8-no-albedo-weight.png", "The path's weight without the albedo",
        "stage8_indirect", "--samples 100 --mistake no-albedo-weight", false),
    // Part II
    extra("ch9-antialiasing.png", "Each path through its own point of the pixel, Gaussian filter",
        "stage9_antialiasing", "", false),
    extra("ch9-magnified-centre.png", "Every path through the pixel's centre, magnified 8 times",
        "stage9_antialiasing", "--filter centre --magnify 8 --magnify-at 0.29,0.39", false),
    extra("ch9-magnified-box.png", "The box filter, magnified 8 times",
        "stage9_antialiasing", "--filter box --magnify 8 --magnify-at 0.29,0.39", false),
    extra("ch9-magnified-gaussian.png", "The Gaussian filter, magnified 8 times",
        "stage9_antialiasing", "--magnify 8 --magnify-at 0.29,0.39", false),
    extra("ch10-area-light.png", "A spherical lamp: soft shadows", "stage10_area_light", "",
        false),
    extra("ch10-by-chance.png", "The lamp's light found only by chance, without shadow rays",
        "stage10_area_light", "--by-chance", false),
    extra("ch10-tiny-lamp.png", "A lamp of radius 1e-7: the point light again",
        "stage10_area_light", "--lamp-radius 1e-7", false),
    extra("ch10-shadows-point.png", "A point light behind three diffuse spheres: hard shadows in front of them",
        "stage10_area_light", "--scene stages/stage10_area_light/scenes/point-behind.json",
        false),
    extra("ch10-shadows-lamp.png", "A lamp of radius 4 at the same place: soft shadows",
        "stage10_area_light", "--scene stages/stage10_area_light/scenes/lamp-behind.json",
        false),
    extra("ch11-depth-of-field.png", "A thin lens focused on the spheres",
        "stage11_depth_of_field", "", false),
    extra("ch11-focus-far.png", "The same lens focused on the back wall",
        "stage11_depth_of_field", "--focus 115", false),
    extra("ch11-small-aperture.png", "A lens of radius 0.25", "stage11_depth_of_field",
        "--aperture 0.25", false),
    extra("ch12-fresnel.png", "Glass that reflects and refracts by the Fresnel equations",
        "stage12_fresnel", "", false),
    extra("ch12-furnace.png", "A glass ball inside a furnace: it vanishes", "stage12_fresnel",
        "--furnace", false),
    extra("mistakes/ch9-weighted-twice.png", "The filter's weight on top of its sampling",
        "stage9_antialiasing", "--mistake weighted-twice", false),
    extra("mistakes/ch10-counted-twice.png", "The lamp counted twice",
        "stage10_area_light", "--mistake counted-twice", false),
    extra("mistakes/ch10-one-minus-cos.png", "1 - cos(theta_max) for a lamp of radius 1e-7",
        "stage10_area_light", "--lamp-radius 1e-7 --mistake one-minus-cos", false),
    extra("mistakes/ch11-pinhole-direction.png", "Rays from the lens in the pinhole's direction",
        "stage11_depth_of_field", "--mistake pinhole-direction", false),
    extra("mistakes/ch11-unscaled-lens.png", "A lens of radius 0.25 drawn as one of radius 1",
        "stage11_depth_of_field", "--aperture 0.25 --mistake unscaled-lens", false),
    extra("mistakes/ch12-swapped-indices.png", "Fresnel with the indices swapped",
        "stage12_fresnel", "--mistake swapped-indices", false),
    extra("mistakes/ch12-both-unweighted.png",
        "Both rays followed at glass, each with the whole weight, in the furnace",
        "stage12_fresnel", "--furnace --samples 4 --mistake both-unweighted", false),
    extra("ch13-teapot.png", "The teapot in the room, 992 triangles, every one tested for every ray",
        "stage13_meshes", "--samples 16", false),
    extra("ch13-smooth.png", "The teapot shaded with smooth normals, under a point light",
        "stage13_meshes", "--lamp-radius 0 --aperture 0 --samples 8", false),
    extra("mistakes/ch13-flat-normals.png", "The teapot shaded with each triangle's own normal",
        "stage13_meshes", "--lamp-radius 0 --aperture 0 --samples 8 --mistake flat-normals",
        false),
    extra("mistakes/ch13-no-offset.png", "The teapot with no offset: shadow acne on triangles",
        "stage13_meshes", "--lamp-radius 0 --aperture 0 --samples 8 --epsilon 0", false),
    extra("ch14-bunny.png", "The Stanford bunny in the room, through its BVH",
        "stage14_bvh", "", false),
    extra("ch14-fine-teapot.png", "The teapot cut into 260 000 triangles, through its BVH",
        "stage14_bvh", "--model teapot --detail 64", false),
    extra("mistakes/ch14-centre-boxes.png", "A BVH whose boxes hold only the triangles' centres",
        "stage14_bvh", "--mistake centre-boxes", false),
    extra("ch15-test-card.png", "The centre sphere wearing the test card",
        "stage15_textures", "", false),
    extra("ch15-checker-teapot.png", "The teapot wearing a checker, 4 x 4 squares on each patch",
        "stage15_textures", "--model teapot --detail 16 --texture checker", false),
    extra("mistakes/ch15-upside-down.png", "The picture's rows read from the top",
        "stage15_textures", "--mistake upside-down", false),
    extra("mistakes/ch15-not-decoded.png", "The picture's values used without decoding",
        "stage15_textures", "--mistake not-decoded", false),
];

/// A rendered figure.
#[derive(Debug)]
pub struct Rendered {
    /// The linear image.
    pub image: Image,
    /// The gamma it is written for.
    pub gamma: f64,
    /// The hash of its 8-bit pixels.
    pub hash: String,
    /// Render time, seconds (the rendering alone, as the stage's binary reports
    /// it).
    pub seconds: f64,
    /// Rays traced.
    pub rays: u64,
}

/// Why a figure could not be rendered.
#[derive(Debug)]
pub struct FigureError(pub String);

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FigureError {}

/// Renders the figure on `threads` threads, as its stage's binary would with its
/// arguments.
pub fn render(figure: &Figure, threads: usize) -> Result<Rendered, FigureError> {
    let arguments: Vec<&str> = figure.arguments.split_whitespace().collect();
    stages::render(figure.stage, &arguments, threads)
        .map_err(|FigureError(why)| FigureError(format!("{}: {why}", figure.file)))
}

/// A short description of this machine: its processor, the threads used, the build.
pub fn machine() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "an unknown processor".to_string());
    format!("{model}, {} threads, release build", cores())
}

/// A count as the book writes it: digits in groups of three, a space between, from
/// five digits on (`4176`, `16 702`, `262 144`).
pub fn spaced(n: u64) -> String {
    let text = n.to_string();
    if text.len() < 5 {
        return text;
    }
    let mut out = String::new();
    for (k, c) in text.chars().enumerate() {
        if k > 0 && (text.len() - k).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// The number of cores, the figures' number of threads.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
