//! The book's diagrams, drawn as SVG by the project's own code: each from the
//! functions and numbers the chapters use (the camera's rays, `Sphere::intersect`,
//! `reflect`, `refract`, `cosine_direction`, a path traced through chapter 8's
//! scene), so a change to the code that changes a diagram shows in the test that
//! compares them with the committed files.

pub mod albedo;
pub mod barycentric;
pub mod bvh;
pub mod camera_fov;
pub mod camera_grid;
pub mod fresnel_curve;
pub mod gamma;
pub mod hemisphere;
pub mod lamp_cone;
pub mod lamp_once;
pub mod normal;
pub mod path;
pub mod penumbra;
pub mod pixel_filter;
pub mod ray_sphere;
pub mod reflection;
pub mod refraction;
pub mod room;
pub mod shadow_acne;
pub mod slab;
pub mod sphere_uv;
pub mod style;
pub mod svg;
pub mod thin_lens;

use std::path::Path;

/// One diagram of the book.
#[derive(Clone, Copy, Debug)]
pub struct Diagram {
    /// File name in `book/src/figures/diagrams/`.
    pub file: &'static str,
    /// The chapter it belongs to.
    pub chapter: u32,
    /// A one-line caption.
    pub caption: &'static str,
    /// Draws it: the whole SVG document.
    pub draw: fn() -> String,
}

/// The folder of the diagrams, inside the figures' folder.
pub const FOLDER: &str = "diagrams";

/// Every diagram, in the book's order.
pub const DIAGRAMS: [Diagram; 22] = [
    Diagram {
        file: "sphere-uv.svg",
        chapter: 15,
        caption: sphere_uv::CAPTION,
        draw: sphere_uv::draw,
    },
    Diagram {
        file: "lamp-once.svg",
        chapter: 10,
        caption: lamp_once::CAPTION,
        draw: lamp_once::draw,
    },
    Diagram {
        file: "slab.svg",
        chapter: 14,
        caption: slab::CAPTION,
        draw: slab::draw,
    },
    Diagram {
        file: "bvh.svg",
        chapter: 14,
        caption: bvh::CAPTION,
        draw: bvh::draw,
    },
    Diagram {
        file: "barycentric.svg",
        chapter: 13,
        caption: barycentric::CAPTION,
        draw: barycentric::draw,
    },
    Diagram {
        file: "fresnel.svg",
        chapter: 12,
        caption: fresnel_curve::CAPTION,
        draw: fresnel_curve::draw,
    },
    Diagram {
        file: "thin-lens.svg",
        chapter: 11,
        caption: thin_lens::CAPTION,
        draw: thin_lens::draw,
    },
    Diagram {
        file: "penumbra.svg",
        chapter: 10,
        caption: penumbra::CAPTION,
        draw: penumbra::draw,
    },
    Diagram {
        file: "lamp-cone.svg",
        chapter: 10,
        caption: lamp_cone::CAPTION,
        draw: lamp_cone::draw,
    },
    Diagram {
        file: "pixel-filter.svg",
        chapter: 9,
        caption: pixel_filter::CAPTION,
        draw: pixel_filter::draw,
    },
    Diagram {
        file: "path.svg",
        chapter: 8,
        caption: path::CAPTION,
        draw: path::draw,
    },
    Diagram {
        file: "hemisphere.svg",
        chapter: 8,
        caption: hemisphere::CAPTION,
        draw: hemisphere::draw,
    },
    Diagram {
        file: "gamma.svg",
        chapter: 7,
        caption: gamma::CAPTION,
        draw: gamma::draw,
    },
    Diagram {
        file: "refraction.svg",
        chapter: 6,
        caption: refraction::CAPTION,
        draw: refraction::draw,
    },
    Diagram {
        file: "reflection.svg",
        chapter: 5,
        caption: reflection::CAPTION,
        draw: reflection::draw,
    },
    Diagram {
        file: "shadow-acne.svg",
        chapter: 4,
        caption: shadow_acne::CAPTION,
        draw: shadow_acne::draw,
    },
    Diagram {
        file: "albedo.svg",
        chapter: 3,
        caption: albedo::CAPTION,
        draw: albedo::draw,
    },
    Diagram {
        file: "room.svg",
        chapter: 2,
        caption: room::CAPTION,
        draw: room::draw,
    },
    Diagram {
        file: "ray-sphere.svg",
        chapter: 1,
        caption: ray_sphere::CAPTION,
        draw: ray_sphere::draw,
    },
    Diagram {
        file: "normal.svg",
        chapter: 1,
        caption: normal::CAPTION,
        draw: normal::draw,
    },
    Diagram {
        file: "camera-fov.svg",
        chapter: 1,
        caption: camera_fov::CAPTION,
        draw: camera_fov::draw,
    },
    Diagram {
        file: "camera-grid.svg",
        chapter: 1,
        caption: camera_grid::CAPTION,
        draw: camera_grid::draw,
    },
];

/// Writes every diagram into `folder/diagrams/`, creating it if needed; returns the
/// files written.
pub fn write_all(folder: &Path) -> std::io::Result<Vec<String>> {
    let out = folder.join(FOLDER);
    std::fs::create_dir_all(&out)?;
    let mut written = Vec::new();
    for diagram in &DIAGRAMS {
        crate::write::atomically(
            &out.join(diagram.file),
            (diagram.draw)().as_bytes(),
        )?;
        written.push(diagram.file.to_string());
    }
    Ok(written)
}
