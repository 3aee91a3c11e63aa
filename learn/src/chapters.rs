//! The one table of what a learner writes: for each chapter, its stage, its functions (file,
//! name, and the section of the book that explains each) and how its figures are checked.
//!
//! A new chapter is a new row. `tests/table.rs` checks every row against the code and the book:
//! each function is in its file, each section is a heading of the chapter's page, each figure
//! is one of `figures::FIGURES`.

/// A chapter of the book, as the learner meets it.
#[derive(Clone, Copy, Debug)]
pub struct Chapter {
    /// The chapter's number, from 1.
    pub number: u32,
    /// Its title, as in the book.
    pub title: &'static str,
    /// The stage crate that is the chapter's code.
    pub stage: &'static str,
    /// The chapter's page in `book/src/`.
    pub page: &'static str,
    /// The functions the learner writes.
    pub functions: &'static [Function],
    /// How the chapter's figures are checked.
    pub checks: &'static [Check],
}

/// One function a learner writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Function {
    /// Its file, from the root of the workspace.
    pub file: &'static str,
    /// Its name: `name` for a free function, `Type::name` for a method.
    pub name: &'static str,
    /// The heading of the book's section that explains it.
    pub section: &'static str,
}

/// How one figure of a chapter is checked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// The figure of that file name (in `figures::FIGURES`), pixel by pixel, within the
    /// tolerance of `compare`.
    Figure(&'static str),
    /// A figure made of rounding noise (Figure 4): a correct answer draws other speckle, so it
    /// is checked against the clean figure: black speckle on lit surfaces, the rest the same.
    Speckle {
        /// The noisy figure.
        noisy: &'static str,
        /// The same scene without the noise.
        clean: &'static str,
    },
    /// A Monte Carlo estimate with these stage arguments, compared block by block with a
    /// converged reference of the same scene (`montecarlo`).
    Converged {
        /// What the check is called in the report.
        name: &'static str,
        /// Arguments for the stage, besides the size, samples and output.
        arguments: &'static str,
    },
}

const fn f(
    file: &'static str,
    name: &'static str,
    section: &'static str,
) -> Function {
    Function {
        file,
        name,
        section,
    }
}

/// Every chapter a learner can write, in order.
pub const CHAPTERS: &[Chapter] = &[
    Chapter {
        number: 1,
        title: "Light",
        stage: "stage1_light",
        page: "chapter1-light.md",
        functions: &[
            f(
                "common/src/camera.rs",
                "CameraRays::through",
                "A ray through each pixel",
            ),
            f(
                "common/src/camera.rs",
                "CameraRays::through_pixel",
                "A ray through each pixel",
            ),
            f(
                "common/src/sphere.rs",
                "Sphere::intersect",
                "Where a ray meets a sphere",
            ),
            f(
                "common/src/sphere.rs",
                "Sphere::normal",
                "The normal, and the hit",
            ),
            f(
                "common/src/hit.rs",
                "Hit::on_sphere",
                "The normal, and the hit",
            ),
            f(
                "stages/stage1_light/src/shading.rs",
                "flat",
                "The normal, and the hit",
            ),
            f(
                "stages/stage1_light/src/shading.rs",
                "irradiance",
                "Light from a point",
            ),
            f(
                "stages/stage1_light/src/shading.rs",
                "radiance",
                "Light from a point",
            ),
        ],
        checks: &[
            Check::Figure("fig00-flat.png"),
            Check::Figure("fig01-light.png"),
        ],
    },
    Chapter {
        number: 2,
        title: "Several spheres",
        stage: "stage2_spheres",
        page: "chapter2-spheres.md",
        functions: &[
            f(
                "common/src/scene.rs",
                "Scene::closest_hit",
                "The closest hit wins",
            ),
            f(
                "stages/stage2_spheres/src/scene.rs",
                "room",
                "Chapter 2: Several spheres",
            ),
            f(
                "stages/stage2_spheres/src/scene.rs",
                "scene",
                "Chapter 2: Several spheres",
            ),
        ],
        checks: &[Check::Figure("fig02-spheres.png")],
    },
    Chapter {
        number: 3,
        title: "Colours",
        stage: "stage3_colors",
        page: "chapter3-colors.md",
        functions: &[
            f(
                "stages/stage3_colors/src/shading.rs",
                "radiance",
                "Chapter 3: Colours",
            ),
            f(
                "stages/stage3_colors/src/scene.rs",
                "albedo_of",
                "Chapter 3: Colours",
            ),
            f(
                "stages/stage3_colors/src/scene.rs",
                "scene",
                "Chapter 3: Colours",
            ),
        ],
        checks: &[Check::Figure("fig03-colors.png")],
    },
    Chapter {
        number: 4,
        title: "Shadows",
        stage: "stage4_shadows",
        page: "chapter4-shadows.md",
        functions: &[
            f(
                "stages/stage4_shadows/src/shading.rs",
                "light_visible",
                "Chapter 4: Shadows",
            ),
            f(
                "stages/stage4_shadows/src/shading.rs",
                "direct_light",
                "Chapter 4: Shadows",
            ),
            f(
                "stages/stage4_shadows/src/shading.rs",
                "radiance",
                "Chapter 4: Shadows",
            ),
        ],
        checks: &[
            Check::Figure("fig05-shadows.png"),
            Check::Speckle {
                noisy: "fig04-shadow-acne.png",
                clean: "fig05-shadows.png",
            },
        ],
    },
    Chapter {
        number: 5,
        title: "A mirror",
        stage: "stage5_mirror",
        page: "chapter5-mirror.md",
        functions: &[
            f(
                "stages/stage5_mirror/src/reflect.rs",
                "reflect",
                "Chapter 5: A mirror",
            ),
            f(
                "stages/stage5_mirror/src/shading.rs",
                "radiance",
                "Chapter 5: A mirror",
            ),
        ],
        checks: &[Check::Figure("fig06-mirror.png")],
    },
    Chapter {
        number: 6,
        title: "Glass",
        stage: "stage6_refraction",
        page: "chapter6-refraction.md",
        functions: &[
            f(
                "stages/stage6_refraction/src/refract.rs",
                "refract",
                "The refracted direction",
            ),
            f(
                "stages/stage6_refraction/src/shading.rs",
                "through_glass",
                "Total internal reflection",
            ),
            f(
                "stages/stage6_refraction/src/shading.rs",
                "radiance",
                "Total internal reflection",
            ),
        ],
        checks: &[
            Check::Figure("fig07-refraction.png"),
            Check::Figure("ch6-bubble.png"),
        ],
    },
    Chapter {
        number: 7,
        title: "Gamma",
        stage: "stage7_gamma",
        page: "chapter7-gamma.md",
        functions: &[f("common/src/encode.rs", "channel", "Chapter 7: Gamma")],
        checks: &[
            Check::Figure("ch7-gamma-alone.png"),
            Check::Figure("fig08-gamma.png"),
        ],
    },
    Chapter {
        number: 8,
        title: "Indirect light",
        stage: "stage8_indirect",
        page: "chapter8-indirect.md",
        functions: &[
            f(
                "stages/stage8_indirect/src/sampling.rs",
                "cosine_direction",
                "Drawing a direction",
            ),
            f(
                "stages/stage8_indirect/src/path.rs",
                "radiance",
                "A path of light",
            ),
            f(
                "stages/stage8_indirect/src/path.rs",
                "Stage8::mean_radiance",
                "A path of light",
            ),
            f(
                "stages/stage8_indirect/src/roulette.rs",
                "survives",
                "A path of light",
            ),
        ],
        checks: &[
            Check::Converged {
                name: "Figures 9 to 12: the paths",
                arguments: "",
            },
            Check::Converged {
                name: "the paths with Russian roulette (--roulette)",
                arguments: "--roulette",
            },
        ],
    },
];
