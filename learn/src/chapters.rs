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
    /// The functions whose right answers differ from the book's case by case, and so
    /// are checked by what they do, not by their cases: those that draw random
    /// numbers (the paths, the loops that follow them, the pixel's mean), checked by
    /// the chapter's converged and exact images, and chapter 14's tree, whose shape
    /// is the learner's own, checked by the tree check (same hits as every triangle).
    /// Every other function has its cases in a [`Check::Functions`] or a
    /// [`Check::Sampler`].
    pub by_what_they_do: &'static [&'static str],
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
    /// An image that draws no random number, rendered with these stage arguments and one
    /// path per pixel, compared pixel by pixel like a figure (within the tolerance of
    /// `compare`). Its scene (with the variant) has a pinhole, a point light, the pixel's
    /// centre and no bounce, so that the reference and a right answer, in whatever order it
    /// draws its random numbers, give the same pixels: a check of geometry (a triangle, a
    /// tree of boxes, a texture) that chapter 13's slow code can render in a second.
    Exact {
        /// What the check is called in the report.
        name: &'static str,
        /// Arguments for the stage, besides the size, samples and output; with a
        /// [`Variant`], those that make the scene, which is then changed.
        arguments: &'static str,
        /// The stage's scene changed (`variant`): no bounce, for one.
        variant: Option<Variant>,
    },
    /// A sampler of the chapter against the book's, by a chi-square test of the counts
    /// the learner's binary prints (`--check-sampler`).
    Sampler(Sampled),
    /// A deterministic function of the chapter against the book's, case by case, on
    /// what the learner's binary prints (`--check-functions`).
    Functions(Called),
    /// Chapter 14's tree against testing every triangle, by the learner's own binary
    /// (`--check-tree`): `rays` random rays through each mesh of the scene these
    /// arguments make, every answer the same to the bit.
    Tree {
        /// What the check is called in the report.
        name: &'static str,
        /// Arguments for the stage (the model).
        arguments: &'static str,
        /// Rays through each mesh.
        rays: u32,
    },
    /// A Monte Carlo estimate with these stage arguments, compared block by block with a
    /// converged reference of the same scene (`montecarlo`).
    Converged {
        /// What the check is called in the report.
        name: &'static str,
        /// Arguments for the stage, besides the size, samples and output. With a
        /// [`Variant`], those that make the scene (`--filter box`), which is then changed.
        arguments: &'static str,
        /// The stage's scene changed, to show one feature plainly (`variant`).
        variant: Option<Variant>,
        /// What the report suggests when the estimate is off.
        causes: &'static Causes,
    },
}

/// A sampler to check, and how to tell of it.
#[derive(Clone, Copy, Debug)]
pub struct Sampled {
    /// What the check is called in the report.
    pub name: &'static str,
    /// The function that draws.
    pub function: &'static str,
    /// Draws about each axis.
    pub draws: u32,
    /// The reference's counts for as many draws (the stage's own `sampler_check`).
    pub reference: fn(u32) -> Vec<u64>,
    /// Where each of its bins lies, in words.
    pub place: fn(usize) -> String,
    /// What the report suggests when it fails.
    pub causes: &'static str,
}

/// The deterministic functions of a chapter to check, and how to tell of them.
#[derive(Clone, Copy, Debug)]
pub struct Called {
    /// What the check is called in the report.
    pub name: &'static str,
    /// The functions, as in the chapter's list, each with what the report suggests
    /// when one of its cases differs.
    pub functions: &'static [(&'static str, &'static str)],
    /// How many cases of each.
    pub count: u32,
    /// The book's cases: inputs and answers (the stage's own `function_check`).
    pub reference: fn(u32) -> Vec<common::cases::Case>,
}

impl PartialEq for Called {
    fn eq(&self, other: &Called) -> bool {
        (self.name, self.functions, self.count)
            == (other.name, other.functions, other.count)
    }
}

impl Eq for Called {}

/// Two checks of samplers are the same when they check the same function the same way.
impl PartialEq for Sampled {
    fn eq(&self, other: &Sampled) -> bool {
        (self.name, self.function, self.draws)
            == (other.name, other.function, other.draws)
    }
}

impl Eq for Sampled {}

/// A change to the stage's scene for a Monte Carlo check, rendered from a scene file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    /// At most this many bounces: with none, the noise left is the chapter's own (the
    /// points of a pixel, of a lens, of a lamp), and an answer that draws them wrongly is
    /// off by far more than it.
    pub bounces: Option<u32>,
    /// The camera turned to the sphere of that name and narrowed to frame it, so that a
    /// small image shows it large.
    pub close_up: Option<&'static str>,
}

/// The likely causes a Monte Carlo check gives, in the chapter's terms, besides those every
/// chapter shares (NaN, colours that drift).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Causes {
    /// When the image is too bright overall.
    pub brighter: &'static str,
    /// When it is too dark overall.
    pub darker: &'static str,
    /// When its colours drift apart (one channel off more than the others).
    pub drift: &'static str,
    /// When it is noisier than the reference with as many paths.
    pub noisier: &'static str,
    /// When it is right on average but off in places.
    pub places: &'static str,
}

/// Chapter 8's causes: the weight of a bounce, the density, the streams.
pub const INDIRECT: Causes = Causes {
    brighter: "at a diffuse bounce the next ray's light is weighed by the albedo alone (f cos / p = albedo for the density p = cos / pi). A direction drawn with the density cos / pi but divided by the uniform one, 1 / (2 pi), weighs light by cos^2; a weight without the albedo, or a missing 1/pi, make it brighter too",
    darker: "a 1/pi too many in a bounce's weight (the BRDF's 1/pi cancels the pi of the density cos / pi), paths that stop early, or, with Russian roulette, a weight not divided by the probability of going on",
    drift: "the weight is multiplied by the albedo at each diffuse bounce, once",
    noisier: "are the paths of a pixel the same path? Each draws from its own stream, PixelRng::new(seed, x, y, sample)",
    places: "the picture shows where",
};

/// Chapter 9's causes: the filter and the points it draws.
pub const FILTER: Causes = Causes {
    brighter: "a pixel is the plain mean of its paths: the points are drawn with the filter's density, so no path is weighted again",
    darker: "the filter counted twice: points drawn in proportion to the filter and each path's light multiplied by its weight too (the Gaussian's mean weight is 1/2); or fewer paths summed than divided by",
    drift: "a pixel's paths follow chapter 8's path, its weight multiplied by the albedo at each diffuse bounce, once",
    noisier: "the points of the pixel are not the filter's: all at the centre (every edge a staircase), moved off the centre (an offset from 0 to 1 rather than centred on 0: the image shifts by half a pixel), or spread too narrow or too wide (the Gaussian's distance is sigma sqrt(-2 ln(1 - u1)))",
    places: "the edges are not where the filter puts them: is the offset centred on the pixel's centre, x + 0.5 + dx?",
};

/// Chapter 10's causes: the lamp, its cone and counting it once.
pub const LAMP: Causes = Causes {
    brighter: "the lamp counted twice: a diffuse bounce that meets it adds its radiance, although the shadow ray at that bounce counted it already (lamp_counts false after a diffuse hit); or the cone's solid angle too large, 2 pi (1 - cos theta_max) being its size",
    darker: "the lamp's light lost: its radiance P / (4 pi^2 r^2), the estimate (albedo / pi) L cos * solid_angle (multiplied by the cone's size, not divided), a lamp seen by the camera, a mirror or glass not counted, or 1 - cos theta_max computed as written, which a small lamp far away rounds to 0",
    drift: "the lamp's light is white, and the surfaces colour it by their albedo: (albedo / pi) L cos * solid_angle",
    noisier: "the directions are not spread evenly over the cone: cos theta uniform between cos theta_max and 1, the angle around the axis uniform",
    places: "shadows in other places: the shadow ray stops only at what lies before the lamp's surface (blocker.t < distance), from P + epsilon N",
};

/// Chapter 11's causes: the lens.
pub const LENS: Causes = Causes {
    brighter: "more of the scene's bright parts blurred into view than the lens sees: is every ray aimed at the focus point, e + t focus / depth, from its point of the lens?",
    darker: "less blur than the lens gives, or light lost: the lens point is the unit disc's point scaled by the aperture radius, along the camera's right and up",
    drift: "the coloured walls blurred into the view or out of it: is the lens the scene's, its rays aimed at the plane in focus?",
    noisier: "the lens is not the scene's: its point not scaled by the aperture, rays that keep the pinhole's direction (aimed at infinity), or points crowded at the lens's centre (the distance is sqrt(u1))",
    places: "the blur is not the lens's where the picture shows: what lies on the plane in focus must be sharp, the rest spread over the circle of confusion",
};

/// Chapter 12's causes: Fresnel glass.
pub const FRESNEL: Causes = Causes {
    brighter: "glass that makes light: a path follows one of the two rays, the reflected one with probability R, its weight unchanged, not both with the whole weight",
    darker: "glass that loses light: a path that stops at glass, or a weight multiplied by R or 1 - R as well as the ray drawn with that probability",
    drift: "the glass shows the coloured walls where it should not: it reflects where it should refract, or the other way",
    noisier: "the glass reflects in other proportions: R from the Fresnel equations with eta = n1 / n2 (1 / ior arriving from outside), the reflected ray when the random number is below R",
    places: "the glass reflects where it should refract, or the other way: swapped indices (a mirror ring at the rim), or the choice of reflect and refract inverted",
};

/// Chapter 13's causes: the chapter's loop with meshes.
pub const MESHES: Causes = Causes {
    brighter: "the chapter's loop is chapter 12's: at a diffuse bounce the weight is multiplied by the albedo once, the lamp counted once (lamp_counts false after a shadow ray), glass reflecting or refracting with the whole weight",
    darker: "light lost in the chapter's loop: a bounce that stops early, a shadow ray that starts below the surface (above(hit, epsilon) lifts it along the geometric normal), or a direction worked out with a normal that is not unit",
    drift: "a pixel's paths follow chapter 12's loop, the weight multiplied by the albedo at each diffuse bounce, once",
    noisier: "the paths are not chapter 12's: a diffuse bounce drawn about the smooth normal (cosine_direction(hit.normal, rng)), the lamp's cone and the glass's choice as chapter 12 made them",
    places: "the mesh is shaded wrong where the picture shows: directions are worked out with the smooth normal, rays leave from above(hit, epsilon)",
};

/// Chapter 15's causes: a textured surface in the chapter's loop.
pub const TEXTURES: Causes = Causes {
    brighter: "the textured surface reflects more than its texture says: its albedo is the texture's at the hit, and the weight is multiplied by it once at a bounce, as by a diffuse albedo",
    darker: "the textured surface reflects less than its texture says: is it shaded as diffuse, with direct light and a bounce, the weight multiplied by the texture's albedo?",
    drift: "the texture's colours are not the ones that reach the image: the albedo looked up at the hit's (u, v), the same for the direct light and the bounce",
    noisier: "the paths are not chapter 13's: a textured surface is diffuse, its bounce drawn about the smooth normal, as chapter 13's loop does",
    places: "the texture is not where the picture shows: the hit's coordinates (uv) on the sphere it hit, and the picture looked up at them",
};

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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's functions against the book's, 2000 cases each",
                functions: &[
                    (
                        "CameraRays::through_pixel",
                        "the ray through the pixel's centre: through(x + 0.5, y + 0.5)",
                    ),
                    (
                        "CameraRays::through",
                        "the ray from the camera's position through (u, v) of the image plane: the direction (u - w/2) right + (h/2 - v) up + depth forward, made unit (rows go down)",
                    ),
                    (
                        "Sphere::intersect",
                        "t = -b -+ sqrt(b^2 - k) with b = <d, O - C>, k = |O - C|^2 - r^2: the nearer root if it is ahead (t > 0), else the farther (from inside), else none",
                    ),
                    (
                        "Sphere::normal",
                        "the unit normal (P - C) / r, pointing away from the centre",
                    ),
                    (
                        "Hit::on_sphere",
                        "the hit at ray.at(t), its normal the sphere's turned to face the ray, outside when the ray goes against the outward normal",
                    ),
                    (
                        "flat",
                        "white where the ray meets something (scene.hit), black elsewhere",
                    ),
                    (
                        "irradiance",
                        "I / (4 pi d^2) times max(0, <l, N>), l the unit vector to the light",
                    ),
                    (
                        "radiance",
                        "the irradiance at the hit divided by pi, the same in every channel; black where nothing is hit",
                    ),
                ],
                count: 2000,
                reference: stage1_light::function_check::cases,
            }),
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
                "stages/stage2_spheres/src/closest.rs",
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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's functions against the book's, 2000 rays",
                functions: &[
                    (
                        "Scene::closest_hit",
                        "of all the spheres a ray meets (intersect gives Some(t)), the smallest t wins, the first in the list on a tie; its hit is Hit::on_sphere",
                    ),
                    (
                        "room",
                        "six white walls, spheres of radius 940 (990 for the floor) whose centres lie 1000 from the middle of the room",
                    ),
                    (
                        "scene",
                        "chapter 1's sphere and light, the room around them, the light's power POWER",
                    ),
                ],
                count: 2000,
                reference: stage2_spheres::function_check::cases,
            }),
            Check::Figure("fig02-spheres.png"),
        ],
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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's functions against the book's, 2000 rays",
                functions: &[
                    (
                        "radiance",
                        "the surface's albedo / pi times the irradiance, channel by channel; black where nothing is hit",
                    ),
                    (
                        "albedo_of",
                        "each wall's colour by its name, and light grey (0.8) for any other name",
                    ),
                    (
                        "scene",
                        "chapter 2's scene with every sphere's material diffuse of albedo_of(its name), the light's power POWER",
                    ),
                ],
                count: 2000,
                reference: stage3_colors::function_check::cases,
            }),
            Check::Figure("fig03-colors.png"),
        ],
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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's functions against the book's, 2000 rays",
                functions: &[
                    (
                        "radiance",
                        "a diffuse surface's direct_light with the scene's epsilon; black where nothing is hit",
                    ),
                    (
                        "light_visible",
                        "a shadow ray from P + epsilon N towards the light, unit; the light is in sight unless what it meets lies before the light (blocker.t < distance)",
                    ),
                    (
                        "direct_light",
                        "albedo / pi times I / (4 pi d^2) <l, N>, black when the light is behind the surface or not in sight",
                    ),
                ],
                count: 2000,
                reference: stage4_shadows::function_check::cases,
            }),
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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's functions against the book's, 2000 cases each",
                functions: &[
                    ("reflect", "r = i - 2 <i, N> N"),
                    (
                        "radiance",
                        "a mirror sends on what its reflected ray (from P + epsilon N) brings, while bounces are left, black after; a diffuse surface is lit directly",
                    ),
                ],
                count: 2000,
                reference: stage5_mirror::function_check::cases,
            }),
            Check::Figure("fig06-mirror.png"),
        ],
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
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "refract, through_glass and radiance against the book's, 3000 cases each",
                functions: &[
                    (
                        "refract",
                        "the refracted direction is eta (i - <i, n> n) - sqrt(1 - eta^2 (1 - <i, n>^2)) n, and there is none (total internal reflection) when the square root's argument is negative",
                    ),
                    (
                        "through_glass",
                        "the ray that leaves the glass's surface: refracted with eta = 1 / ior from outside and ior from inside, starting epsilon below the surface (P - epsilon N), or reflected, from P + epsilon N, past the critical angle",
                    ),
                    (
                        "radiance",
                        "glass follows the ray through_glass gives while bounces are left; a mirror reflects as in chapter 5; a diffuse surface is lit directly, with shadows",
                    ),
                ],
                count: 3000,
                reference: stage6_refraction::function_check::cases,
            }),
            Check::Figure("fig07-refraction.png"),
            Check::Figure("ch6-bubble.png"),
        ],
    },
    Chapter {
        number: 7,
        title: "Gamma",
        stage: "stage7_gamma",
        page: "chapter7-gamma.md",
        functions: &[f(
            "stages/stage7_gamma/src/channel.rs",
            "channel",
            "Chapter 7: Gamma",
        )],
        by_what_they_do: &[],
        checks: &[
            Check::Functions(Called {
                name: "channel against the book's, 2000 values and the ends, with and without gamma",
                functions: &[(
                    "channel",
                    "clamp to [0, 1] (NaN to 0), raise to 1 / gamma, times 255, rounded to the nearest",
                )],
                count: 2000,
                reference: stage7_gamma::function_check::cases,
            }),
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
        by_what_they_do: &["radiance", "Stage8::mean_radiance", "survives"],
        checks: &[
            Check::Sampler(Sampled {
                name: "cosine_direction against the book's, 100 000 directions about each of 3 normals",
                function: "cosine_direction",
                draws: 100_000,
                reference: stage8_indirect::sampler_check::counts,
                place: crate::sampler::cosine_place,
                causes: "the density must be cos(theta) / pi: cos(theta) = sqrt(r2), the angle around the normal 2 pi r1, each from its own uniform number, turned to the normal by the tangent frame",
            }),
            Check::Converged {
                name: "Figures 9 to 12: the paths",
                arguments: "",
                variant: None,
                causes: &INDIRECT,
            },
            Check::Converged {
                name: "the paths with Russian roulette (--roulette)",
                arguments: "--roulette",
                variant: None,
                causes: &INDIRECT,
            },
        ],
    },
    Chapter {
        number: 9,
        title: "Anti-aliasing",
        stage: "stage9_antialiasing",
        page: "chapter9-antialiasing.md",
        functions: &[
            f(
                "stages/stage9_antialiasing/src/filter.rs",
                "box_offset",
                "Drawing the points",
            ),
            f(
                "stages/stage9_antialiasing/src/filter.rs",
                "gaussian_offset",
                "Drawing the points",
            ),
            f(
                "stages/stage9_antialiasing/src/filter.rs",
                "filter_offset",
                "Drawing the points",
            ),
            f(
                "stages/stage9_antialiasing/src/camera_stream.rs",
                "camera_stream",
                "Two streams of random numbers",
            ),
            f(
                "stages/stage9_antialiasing/src/pixel.rs",
                "Paths::mean",
                "A pixel",
            ),
            f(
                "stages/stage9_antialiasing/src/pixel.rs",
                "pixel_point",
                "A pixel",
            ),
            f(
                "stages/stage9_antialiasing/src/lib.rs",
                "Stage9::mean_radiance",
                "A pixel",
            ),
            f(
                "stages/stage9_antialiasing/src/scene.rs",
                "scene",
                "A pixel",
            ),
        ],
        by_what_they_do: &[
            "filter_offset",
            "Paths::mean",
            "pixel_point",
            "Stage9::mean_radiance",
        ],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's deterministic functions against the book's, 2000 cases",
                functions: &[
                    (
                        "camera_stream",
                        "the camera's stream is another stream than the path's: the path's seed mixed with the CAMERA constant, PixelRng::seeded(mix(path_seed(seed, x, y, sample) ^ CAMERA))",
                    ),
                    (
                        "scene",
                        "chapter 8's scene with the Gaussian filter of sigma 0.5",
                    ),
                ],
                count: 2000,
                reference: stage9_antialiasing::function_check::cases,
            }),
            Check::Sampler(Sampled {
                name: "box_offset against the book's, 100 000 offsets of a box 1.5 pixels wide",
                function: "box_offset",
                draws: 100_000,
                reference: stage9_antialiasing::sampler_check::box_counts,
                place: crate::sampler::grid_place,
                causes: "a box filter's offsets spread evenly over the square of its width, centred on the pixel: (u - 0.5) times the width, each way",
            }),
            Check::Sampler(Sampled {
                name: "gaussian_offset against the book's, 100 000 offsets of a Gaussian of sigma 0.8",
                function: "gaussian_offset",
                draws: 100_000,
                reference: stage9_antialiasing::sampler_check::gaussian_counts,
                place: crate::sampler::grid_place,
                causes: "a Gaussian's offsets are sigma times a pair of standard normal numbers (Box-Muller: sqrt(-2 ln u1) times the cosine and sine of 2 pi u2)",
            }),
            Check::Converged {
                name: "the chapter's figure: paths through the Gaussian filter",
                arguments: "",
                variant: None,
                causes: &FILTER,
            },
            Check::Converged {
                name: "the Gaussian filter's points, direct light only (no bounce)",
                arguments: "",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
                causes: &FILTER,
            },
            Check::Converged {
                name: "the box filter's points, direct light only (--filter box, no bounce)",
                arguments: "--filter box",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
                causes: &FILTER,
            },
        ],
    },
    Chapter {
        number: 10,
        title: "A spherical lamp",
        stage: "stage10_area_light",
        page: "chapter10-area-light.md",
        functions: &[
            f(
                "stages/stage10_area_light/src/lamp.rs",
                "Lamp::of",
                "A glowing ball",
            ),
            f(
                "stages/stage10_area_light/src/lamp.rs",
                "Lamp::met_first",
                "A glowing ball",
            ),
            f(
                "stages/stage10_area_light/src/cone.rs",
                "Cone::towards",
                "Drawing a direction in the cone",
            ),
            f(
                "stages/stage10_area_light/src/cone.rs",
                "Cone::solid_angle",
                "Drawing a direction in the cone",
            ),
            f(
                "stages/stage10_area_light/src/cone.rs",
                "Cone::sample",
                "Drawing a direction in the cone",
            ),
            f(
                "stages/stage10_area_light/src/direct.rs",
                "direct_from_lamp",
                "Drawing a direction in the cone",
            ),
            f(
                "stages/stage10_area_light/src/path.rs",
                "radiance",
                "Counting the lamp once",
            ),
            f(
                "stages/stage10_area_light/src/lib.rs",
                "Stage10::mean_radiance",
                "Counting the lamp once",
            ),
            f(
                "stages/stage10_area_light/src/lib.rs",
                "Stage10::mean_of",
                "Counting the lamp once",
            ),
            f(
                "stages/stage10_area_light/src/scene.rs",
                "scene",
                "Counting the lamp once",
            ),
            f(
                "stages/stage10_area_light/src/chance.rs",
                "radiance_by_chance",
                "The figures",
            ),
        ],
        by_what_they_do: &[
            "direct_from_lamp",
            "radiance",
            "Stage10::mean_radiance",
            "Stage10::mean_of",
            "radiance_by_chance",
        ],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's deterministic functions against the book's, 2000 lamps and points",
                functions: &[
                    (
                        "Lamp::of",
                        "None for a point light (radius 0); else a black ball at the light's position and radius, its radiance P / (4 pi^2 r^2)",
                    ),
                    (
                        "Lamp::met_first",
                        "whether the ray meets the lamp's ball (intersect) before the surface at `surface`, or at all when there is none",
                    ),
                    (
                        "Cone::towards",
                        "None from inside the lamp; else the unit axis to its centre, the distance, the radius and 1 - cos theta_max computed as sin^2 / (1 + cos), sin^2 = r^2 / d^2",
                    ),
                    ("Cone::solid_angle", "2 pi (1 - cos theta_max)"),
                    (
                        "scene",
                        "chapter 9's scene with the light a lamp of radius LAMP_RADIUS",
                    ),
                ],
                count: 2000,
                reference: stage10_area_light::function_check::cases,
            }),
            Check::Sampler(Sampled {
                name: "Cone::sample against the book's, 100 000 directions from each of 3 points",
                function: "Cone::sample",
                draws: 100_000,
                reference: stage10_area_light::sampler_check::counts,
                place: crate::sampler::cone_place,
                causes: "directions must spread evenly over the cone's solid angle: 1 - cos(theta) uniform between 0 and 1 - cos(theta_max), not theta itself, and the angle around the axis 2 pi u2",
            }),
            Check::Converged {
                name: "the chapter's figure: soft shadows, the lamp counted once",
                arguments: "",
                variant: None,
                causes: &LAMP,
            },
            Check::Converged {
                name: "the lamp found by chance (--by-chance)",
                arguments: "--by-chance",
                variant: None,
                causes: &LAMP,
            },
            Check::Converged {
                name: "a lamp of radius 1e-7, direct light only (--lamp-radius 1e-7, no bounce)",
                arguments: "--lamp-radius 1e-7",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
                causes: &LAMP,
            },
        ],
    },
    Chapter {
        number: 11,
        title: "Depth of field",
        stage: "stage11_depth_of_field",
        page: "chapter11-depth-of-field.md",
        functions: &[
            f(
                "stages/stage11_depth_of_field/src/lens.rs",
                "disc_point",
                "A thin lens",
            ),
            f(
                "stages/stage11_depth_of_field/src/lens.rs",
                "through_lens",
                "A thin lens",
            ),
            f(
                "stages/stage11_depth_of_field/src/lib.rs",
                "Stage11::mean_radiance",
                "A pixel",
            ),
            f(
                "stages/stage11_depth_of_field/src/lib.rs",
                "Stage11::mean_of",
                "A pixel",
            ),
            f(
                "stages/stage11_depth_of_field/src/scene.rs",
                "scene",
                "A pixel",
            ),
        ],
        by_what_they_do: &[
            "through_lens",
            "Stage11::mean_radiance",
            "Stage11::mean_of",
        ],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's scene against the book's",
                functions: &[(
                    "scene",
                    "chapter 10's scene through a lens: the camera's aperture_radius APERTURE_RADIUS and focus_distance FOCUS_DISTANCE",
                )],
                count: 2000,
                reference: stage11_depth_of_field::function_check::cases,
            }),
            Check::Sampler(Sampled {
                name: "disc_point against the book's, 100 000 points of the lens",
                function: "disc_point",
                draws: 100_000,
                reference: stage11_depth_of_field::sampler_check::counts,
                place: crate::sampler::grid_place,
                causes: "points must spread evenly over the disc: a distance of sqrt(u1) from the centre (the area within s grows as s^2) and a uniform angle",
            }),
            Check::Converged {
                name: "the chapter's figure: the lens",
                arguments: "",
                variant: None,
                causes: &LENS,
            },
            Check::Converged {
                name: "a wide lens, direct light only (--aperture 6 --filter centre, no bounce)",
                arguments: "--aperture 6 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
                causes: &LENS,
            },
        ],
    },
    Chapter {
        number: 12,
        title: "Fresnel",
        stage: "stage12_fresnel",
        page: "chapter12-fresnel.md",
        functions: &[
            f(
                "stages/stage12_fresnel/src/fresnel.rs",
                "fresnel",
                "The Fresnel equations",
            ),
            f(
                "stages/stage12_fresnel/src/glass.rs",
                "fresnel_glass",
                "Reflect or refract",
            ),
            f(
                "stages/stage12_fresnel/src/glass.rs",
                "unit",
                "Reflect or refract",
            ),
            f(
                "stages/stage12_fresnel/src/path.rs",
                "radiance",
                "Reflect or refract",
            ),
            f(
                "stages/stage12_fresnel/src/lib.rs",
                "Stage12::mean_radiance",
                "Reflect or refract",
            ),
            f(
                "stages/stage12_fresnel/src/scene.rs",
                "furnace",
                "The furnace",
            ),
        ],
        by_what_they_do: &["fresnel_glass", "radiance", "Stage12::mean_radiance"],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's deterministic functions against the book's, 2000 cases",
                functions: &[
                    (
                        "fresnel",
                        "r_s = (eta cos_i - cos_t) / (eta cos_i + cos_t), r_p = (cos_i - eta cos_t) / (cos_i + eta cos_t), squared, cos_t from Snell; both 1 past the critical angle",
                    ),
                    ("unit", "the direction divided by its length"),
                    (
                        "furnace",
                        "a glass ball inside a lamp of radius FURNACE_RADIUS whose surface has the radiance FURNACE_RADIANCE, the camera inside too",
                    ),
                ],
                count: 2000,
                reference: stage12_fresnel::function_check::cases,
            }),
            Check::Converged {
                name: "the chapter's figure: Fresnel glass",
                arguments: "",
                variant: None,
                causes: &FRESNEL,
            },
            Check::Converged {
                name: "the glass ball close up, without the lens (--aperture 0)",
                arguments: "--aperture 0",
                variant: Some(Variant {
                    bounces: None,
                    close_up: Some("glass"),
                }),
                causes: &FRESNEL,
            },
            Check::Converged {
                name: "the furnace (--furnace)",
                arguments: "--furnace",
                variant: None,
                causes: &FRESNEL,
            },
        ],
    },
    Chapter {
        number: 13,
        title: "Triangle meshes",
        stage: "stage13_meshes",
        page: "chapter13-meshes.md",
        functions: &[
            f(
                "stages/stage13_meshes/src/obj.rs",
                "read",
                "A mesh, and where it comes from",
            ),
            f(
                "stages/stage13_meshes/src/triangle.rs",
                "intersect",
                "Where a ray meets a triangle",
            ),
            f(
                "stages/stage13_meshes/src/triangle_mesh.rs",
                "TriangleMesh::closest",
                "Every triangle, after the spheres",
            ),
            f(
                "stages/stage13_meshes/src/meshes.rs",
                "Scene::closer_mesh_hit",
                "Every triangle, after the spheres",
            ),
            f(
                "stages/stage13_meshes/src/triangle_mesh.rs",
                "TriangleMesh::normal_at",
                "Smooth normals",
            ),
            f(
                "stages/stage13_meshes/src/teapot.rs",
                "patch_point",
                "Smooth normals",
            ),
            f(
                "stages/stage13_meshes/src/teapot.rs",
                "tessellate",
                "Smooth normals",
            ),
            f(
                "stages/stage13_meshes/src/triangle_mesh.rs",
                "smooth_normals",
                "Smooth normals",
            ),
            f(
                "stages/stage13_meshes/src/hit.rs",
                "Hit::on_triangle",
                "Smooth normals",
            ),
            f(
                "stages/stage13_meshes/src/light.rs",
                "above",
                "Leaving the surface along the geometric normal",
            ),
            f(
                "stages/stage13_meshes/src/side.rs",
                "leaves",
                "A ray through the plane carries no light",
            ),
            f(
                "stages/stage13_meshes/src/path.rs",
                "path",
                "A ray through the plane carries no light",
            ),
        ],
        by_what_they_do: &["path"],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's deterministic functions against the book's, 2000 cases",
                functions: &[
                    (
                        "read",
                        "each face a fan of triangles from its first corner, indices from 1 (negative ones from the end), normals made unit, an error for a bad line",
                    ),
                    (
                        "intersect",
                        "Moller-Trumbore: b1 and b2 by Cramer's rule, the point inside when b1 >= 0, b2 >= 0, b1 + b2 <= 1, and t > 0",
                    ),
                    (
                        "TriangleMesh::closest",
                        "every triangle tested, the nearest closer than t_max kept, the first on a tie",
                    ),
                    (
                        "Scene::closer_mesh_hit",
                        "a triangle of a mesh if one is strictly closer than the spheres' hit, that hit otherwise",
                    ),
                    (
                        "TriangleMesh::normal_at",
                        "(1 - b1 - b2) n0 + b1 n1 + b2 n2, made unit",
                    ),
                    (
                        "patch_point",
                        "the Bernstein polynomials of u and v weigh the 16 control points, their derivatives give dP/du and dP/dv",
                    ),
                    (
                        "tessellate",
                        "each patch cut into steps x steps squares of two triangles facing outwards, triangles of no area left out, its vertices at patch_point with their (u, v), their normals dP/du x dP/dv made unit",
                    ),
                    (
                        "smooth_normals",
                        "each vertex gets the sum of its triangles' area normals (e1 x e2), made unit",
                    ),
                    (
                        "Hit::on_triangle",
                        "the smooth normal from normal_at and the plane's, both turned to face the ray, outside on the side the vertices' normals face",
                    ),
                    (
                        "above",
                        "P + epsilon times the geometric normal (the plane's), not the smooth one",
                    ),
                    (
                        "leaves",
                        "a bounce leaves to the side the ray came from (<d, geometric normal> > 0), a refraction to the other",
                    ),
                ],
                count: 2000,
                reference: stage13_meshes::function_check::cases,
            }),
            Check::Exact {
                name: "the teapot, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
            Check::Exact {
                name: "the bunny, its normals computed, no bounce (--model bunny --lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--model bunny --lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
            Check::Converged {
                name: "the chapter's loop: a ball of 20 triangles in the room (--model icosphere --detail 0)",
                arguments: "--model icosphere --detail 0",
                variant: None,
                causes: &MESHES,
            },
        ],
    },
    Chapter {
        number: 14,
        title: "A bounding volume hierarchy",
        stage: "stage14_bvh",
        page: "chapter14-bvh.md",
        functions: &[
            f(
                "stages/stage14_bvh/src/aabb.rs",
                "inverse",
                "Boxes inside boxes",
            ),
            f(
                "stages/stage14_bvh/src/aabb.rs",
                "Aabb::entry",
                "Boxes inside boxes",
            ),
            f(
                "stages/stage14_bvh/src/bvh.rs",
                "split",
                "Building the tree",
            ),
            f(
                "stages/stage14_bvh/src/bvh.rs",
                "Bvh::build_with",
                "Building the tree",
            ),
            f(
                "stages/stage14_bvh/src/bvh.rs",
                "Bvh::grow",
                "Building the tree",
            ),
            f(
                "stages/stage14_bvh/src/lib.rs",
                "Stage14::with_bvhs",
                "Building the tree",
            ),
            f(
                "stages/stage14_bvh/src/bvh.rs",
                "Bvh::closest",
                "Walking the tree",
            ),
            f(
                "stages/stage14_bvh/src/bvh.rs",
                "Bvh::any_closer",
                "Walking the tree",
            ),
            f(
                "stages/stage13_meshes/src/mesh.rs",
                "Mesh::closest",
                "Walking the tree",
            ),
            f(
                "stages/stage13_meshes/src/mesh.rs",
                "Mesh::any_closer",
                "Walking the tree",
            ),
        ],
        by_what_they_do: &[
            "split",
            "Bvh::build_with",
            "Bvh::grow",
            "Stage14::with_bvhs",
            "Bvh::closest",
            "Bvh::any_closer",
            "Mesh::closest",
            "Mesh::any_closer",
        ],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's box functions against the book's, 2000 cases",
                functions: &[
                    (
                        "inverse",
                        "1 / d on each axis, clamped to +-f64::MAX so that a zero component gives a huge number, not an infinity",
                    ),
                    (
                        "Aabb::entry",
                        "the slab test: t0 = (min - o) / d, t1 = (max - o) / d, near = the largest of the smaller ones and 0, far = the smallest of the larger ones and t_max; a hit when near <= far",
                    ),
                ],
                count: 2000,
                reference: stage14_bvh::function_check::cases,
            }),
            Check::Tree {
                name: "the bunny's tree against every triangle, 2000 random rays",
                arguments: "",
                rays: 2000,
            },
            Check::Tree {
                name: "a fine teapot's tree against every triangle, 1000 random rays (--model teapot --detail 16)",
                arguments: "--model teapot --detail 16",
                rays: 1000,
            },
            Check::Exact {
                name: "the bunny through its tree, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
            Check::Exact {
                name: "a fine teapot through its tree, no bounce (--model teapot --detail 16 --lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--model teapot --detail 16 --lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
        ],
    },
    Chapter {
        number: 15,
        title: "Textures",
        stage: "stage15_textures",
        page: "chapter15-textures.md",
        functions: &[
            f(
                "stages/stage15_textures/src/uv.rs",
                "sphere_uv",
                "Texture coordinates",
            ),
            f(
                "stages/stage15_textures/src/uv.rs",
                "uv",
                "Texture coordinates",
            ),
            f(
                "stages/stage15_textures/src/texture.rs",
                "Texture::albedo",
                "Two textures",
            ),
            f(
                "stages/stage15_textures/src/picture.rs",
                "Picture::bilinear",
                "Two textures",
            ),
            f(
                "stages/stage15_textures/src/picture.rs",
                "Picture::decode",
                "A picture's values are not albedos",
            ),
            f(
                "stages/stage15_textures/src/path.rs",
                "path",
                "The textured surface",
            ),
        ],
        by_what_they_do: &["path"],
        checks: &[
            Check::Functions(Called {
                name: "the chapter's deterministic functions against the book's, 2000 cases",
                functions: &[
                    (
                        "sphere_uv",
                        "u = 0.5 + atan2(n.x, n.z) / (2 pi), v = 1 - acos(n.y) / pi, n the unit normal",
                    ),
                    (
                        "uv",
                        "a sphere's hit: sphere_uv of its point; a triangle's: its corners' uvs blended by (1 - b1 - b2, b1, b2)",
                    ),
                    (
                        "Texture::albedo",
                        "a checker: even where floor(u squares_u) + floor(v squares_v) is even; a picture: bilinear at (u width, (1 - v) height)",
                    ),
                    (
                        "Picture::bilinear",
                        "the four texels around (x - 0.5, y - 0.5) blended by how far past their centres, columns wrapping, rows stopping at the edges",
                    ),
                    (
                        "Picture::decode",
                        "the PNG's 8-bit channels c as (c / 255)^2.2, rows from the top; an error for what is not a PNG",
                    ),
                ],
                count: 2000,
                reference: stage15_textures::function_check::cases,
            }),
            Check::Exact {
                name: "the test card on the centre sphere, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
            Check::Exact {
                name: "a checker on the teapot, no bounce (--model teapot --detail 16 --texture checker --lamp-radius 0 --aperture 0 --filter centre)",
                arguments: "--model teapot --detail 16 --texture checker --lamp-radius 0 --aperture 0 --filter centre",
                variant: Some(Variant {
                    bounces: Some(0),
                    close_up: None,
                }),
            },
            Check::Converged {
                name: "the chapter's figure: the test card in the room's light",
                arguments: "",
                variant: None,
                causes: &TEXTURES,
            },
        ],
    },
];
