//! What the course says of each chapter: its title and page, the functions a learner
//! writes (file, name, and the section of the book that explains each), how
//! `cargo learn check` checks them, and the chapter's figures.
//!
//! Each stage crate fills one [`Chapter`] (its `chapter.rs`); the course's one list of
//! chapters, `figures::stages::STAGES`, has a row for each crate, and the figures, the
//! snapshots, the book's tests and `cargo learn` all read the chapters from there.
//! `learn/tests/table.rs` checks every chapter against the code and the book: each
//! function is in its file, each section is a heading of the chapter's page.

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
    /// The chapter's figures, in the book's order.
    pub figures: &'static [Figure],
    /// The files of the stage's `src/` that run behind the chapter, not in it: the fast
    /// engine of the book's Appendix A. `cargo learn diff` names them without showing
    /// them, as it does the crate's `chapter.rs`.
    pub behind: &'static [&'static str],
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
    /// The figure of that file name (one of a chapter's [`Chapter::figures`]), pixel by pixel, within the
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
    pub reference: fn(u32) -> Vec<crate::cases::Case>,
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

/// One function a learner writes: its file, its name and the book's section.
pub const fn function(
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

/// One figure of the book.
#[derive(Clone, Copy, Debug)]
pub struct Figure {
    /// File name in `book/src/figures/`.
    pub file: &'static str,
    /// The report's figure number, for the figures the report has.
    pub report: Option<u32>,
    /// The caption: the report's, for its figures.
    pub caption: &'static str,
    /// The stage that renders it: the crate of the chapter that shows it.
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

    /// A figure of the report, number `number`, rendered by `stage`.
    pub const fn report(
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
    pub const fn extra(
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
}
