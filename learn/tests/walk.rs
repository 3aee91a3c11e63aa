//! End to end, as a learner: `learn new 1`, then for each chapter the check of the `todo!()`
//! copy (it fails and names a function), the reference's bodies put back (`solution --apply`),
//! planted mistakes (each fails, says why and writes its picture), answers right in another
//! order (they pass), the reference's answer (it passes), and `next`. At each chapter the copy
//! is compared with a fresh `learn new N`, so every chapter's copy is the one that is built.
//!
//! One copy is compiled once and then incrementally; the renders are 64 x 64 (`--size`), 32 x 32
//! from chapter 13 on.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use learn::chapters::CHAPTERS;
use learn::lookup::unique_name;

/// A change to the learner's copy, and what the check must then say.
struct Plant {
    chapter: u32,
    file: &'static str,
    from: &'static str,
    to: &'static str,
    /// Words the check's output must contain.
    says: &'static [&'static str],
    /// Whether the check must pass (an answer right in another order).
    passes: bool,
    /// Whether the check must write a picture (not when the stage stops).
    picture: bool,
}

const PLANTS: &[Plant] = &[
    Plant {
        chapter: 1,
        file: "common/src/camera.rs",
        from: "+ (self.half_height - v) * self.up",
        to: "+ (v - self.half_height) * self.up",
        says: &["upside down"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 1,
        file: "stages/stage1_light/src/shading.rs",
        from: "hit.normal) / PI)",
        to: "hit.normal))",
        says: &["too bright by a factor pi"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 1,
        file: "common/src/sphere.rs",
        from: "        let oc = ray.origin - self.center;\n        let b = ray.direction.dot(oc);\n        let k = oc.length_squared() - self.radius * self.radius;\n        let discriminant = b * b - k;\n        if discriminant < 0.0 {\n            return None; // the line passes beside the sphere\n        }\n        let root = discriminant.sqrt();\n        let near = -b - root;\n        if near > 0.0 {\n            return Some(near); // the ray arrives from outside\n        }\n        let far = -b + root;\n        (far > 0.0).then_some(far) // inside the sphere, or the sphere is behind the ray",
        to: "        // The textbook quadratic a t^2 + b t + c = 0, another order of the same sums.\n        let oc = ray.origin - self.center;\n        let a = ray.direction.dot(ray.direction);\n        let b = 2.0 * oc.dot(ray.direction);\n        let c = oc.dot(oc) - self.radius * self.radius;\n        let discriminant = b * b - 4.0 * a * c;\n        if discriminant < 0.0 {\n            return None;\n        }\n        let roots = [(-b - discriminant.sqrt()) / (2.0 * a), (-b + discriminant.sqrt()) / (2.0 * a)];\n        roots.into_iter().find(|&t| t > 0.0)",
        says: &["All 3 checks of chapter 1 agree"],
        passes: true,
        picture: false,
    },
    Plant {
        // A ray through the pixel's corner, not its centre: the figures move by half a
        // pixel, within their tolerance in places; the camera's cases name it.
        chapter: 1,
        file: "common/src/camera.rs",
        from: "self.through(f64::from(x) + 0.5, f64::from(y) + 0.5)",
        to: "self.through(f64::from(x), f64::from(y))",
        says: &[
            "CameraRays::through_pixel: 2000 of 2000 cases differ",
            "likely cause: your CameraRays::through_pixel returned",
            "through(x + 0.5, y + 0.5)",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 2,
        file: "stages/stage2_spheres/src/closest.rs",
        from: "t < nearest",
        to: "t > nearest",
        says: &["likely cause"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 2,
        file: "stages/stage2_spheres/src/scene.rs",
        from: "DVec3::new(0.0, -1000.0, 0.0), 990.0",
        to: "DVec3::new(0.0, -1000.0, 0.0), 940.0",
        says: &["where: floor"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 3,
        file: "stages/stage3_colors/src/shading.rs",
        from: "albedo / PI * irradiance",
        to: "DVec3::ONE / PI * irradiance",
        says: &["times as bright"],
        passes: false,
        picture: true,
    },
    Plant {
        // The albedo applied twice: a factor the image shows only as a darker colour;
        // the cases of radiance name the function.
        chapter: 3,
        file: "stages/stage3_colors/src/shading.rs",
        from: "albedo / PI * irradiance",
        to: "albedo * albedo / PI * irradiance",
        says: &[
            "radiance: ",
            "likely cause: your radiance returned",
            "the surface's albedo / pi times the irradiance",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 3,
        file: "stages/stage3_colors/src/scene.rs",
        from: "\"left\" => DVec3::new(0.5, 0.8, 0.1),\n        \"right\" => DVec3::new(0.9, 0.2, 0.3),",
        to: "\"left\" => DVec3::new(0.9, 0.2, 0.3),\n        \"right\" => DVec3::new(0.5, 0.8, 0.1),",
        says: &["where: ", "left", "right"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 4,
        file: "stages/stage4_shadows/src/shading.rs",
        from: "let origin = hit.point + epsilon * hit.normal;",
        to: "let origin = hit.point;",
        says: &["black speckle"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 4,
        file: "stages/stage4_shadows/src/shading.rs",
        from: "let to_light = scene.light.position - origin;",
        to: "let to_light = origin - scene.light.position;",
        says: &["likely cause"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 5,
        file: "stages/stage5_mirror/src/reflect.rs",
        from: "i - 2.0 * i.dot(n) * n",
        to: "-(i - 2.0 * i.dot(n) * n)",
        says: &["where: mirror"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 5,
        file: "stages/stage5_mirror/src/reflect.rs",
        from: "i - 2.0 * i.dot(n) * n",
        to: "i + 2.0 * i.dot(n) * n",
        says: &["panicked: ray direction must be a unit vector"],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 5,
        file: "stages/stage5_mirror/src/shading.rs",
        from: "Ray::new(hit.point + epsilon * hit.normal, direction)",
        to: "Ray::new(hit.point, direction)",
        says: &["where: mirror", "black speckle"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 6,
        file: "stages/stage6_refraction/src/shading.rs",
        from: "if hit.outside { 1.0 / ior } else { ior }",
        to: "if hit.outside { ior } else { 1.0 / ior }",
        says: &["where: glass"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 6,
        file: "stages/stage6_refraction/src/refract.rs",
        from: "Some(eta * (i - cos_i * n) - (1.0 - sin2_t).sqrt() * n)",
        to: "Some(eta * (i - cos_i * n) + (1.0 - sin2_t).sqrt() * n)",
        says: &["where: glass"],
        passes: false,
        picture: true,
    },
    Plant {
        // No total internal reflection: Figure 7 cannot show it (no ray there meets the
        // glass past the critical angle); the function's own cases do.
        chapter: 6,
        file: "stages/stage6_refraction/src/refract.rs",
        from: "    if sin2_t > 1.0 {\n        // sin(theta2) would exceed 1: the light is reflected, not refracted.\n        return None;\n    }\n",
        to: "",
        says: &[
            "refract, through_glass and radiance against the book's, 3000 cases each: DIFFERS",
            "refract: 1125 of 3000 cases differ",
            "the book's gives nothing (None)",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 7,
        file: "stages/stage7_gamma/src/channel.rs",
        from: "libm::pow(clamped, 1.0 / gamma)",
        to: "libm::pow(libm::pow(clamped, 1.0 / gamma), 1.0 / gamma)",
        says: &["gamma is applied twice"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 7,
        file: "stages/stage7_gamma/src/channel.rs",
        from: "(encoded * 255.0).round() as u8",
        to: "(encoded * 255.0) as u8",
        says: &["truncated"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 8,
        file: "stages/stage8_indirect/src/path.rs",
        from: "                weight *= albedo;\n                if roulette && !survives(&mut weight, albedo, rng) {\n                    return radiance;\n                }\n                Ray::new(point + epsilon * normal, cosine_direction(normal, rng))",
        to: "                // Divided by the uniform density 1 / (2 pi), not by cos / pi.\n                let direction = cosine_direction(normal, rng);\n                weight *= 2.0 * albedo * direction.dot(normal);\n                if roulette && !survives(&mut weight, albedo, rng) {\n                    return radiance;\n                }\n                Ray::new(point + epsilon * normal, direction)",
        says: &["too bright overall"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 8,
        file: "stages/stage8_indirect/src/path.rs",
        from: "                weight *= albedo;\n",
        to: "",
        says: &["too bright overall", "colours drift"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 8,
        file: "stages/stage8_indirect/src/roulette.rs",
        from: "    *weight /= p;\n",
        to: "    let _ = weight;\n",
        says: &["Russian roulette (--roulette): DIFFERS", "too dark overall"],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 8,
        file: "stages/stage8_indirect/src/sampling.rs",
        from: "let (r1, r2) = (rng.uniform(), rng.uniform());",
        to: "let (r2, r1) = (rng.uniform(), rng.uniform());",
        says: &["All 3 checks of chapter 8 agree"],
        passes: true,
        picture: false,
    },
    Plant {
        // Right support, wrong density: directions spread evenly over the hemisphere.
        chapter: 8,
        file: "stages/stage8_indirect/src/sampling.rs",
        from: "    let across = (1.0 - r2).sqrt();\n    let (t1, t2) = tangent_frame(n);\n    (cos * across) * t1 + (sin * across) * t2 + r2.sqrt() * n",
        to: "    let across = (1.0 - r2 * r2).sqrt();\n    let (t1, t2) = tangent_frame(n);\n    (cos * across) * t1 + (sin * across) * t2 + r2 * n",
        says: &[
            "cosine_direction against the book's, 100 000 directions about each of 3 normals: DIFFERS",
            "times too often: the density must be cos(theta) / pi",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        // Right, and written otherwise: r2 and 1 - r2 swapped, the same density.
        chapter: 8,
        file: "stages/stage8_indirect/src/sampling.rs",
        from: "    let across = (1.0 - r2).sqrt();\n    let (t1, t2) = tangent_frame(n);\n    (cos * across) * t1 + (sin * across) * t2 + r2.sqrt() * n",
        to: "    let across = r2.sqrt();\n    let (t1, t2) = tangent_frame(n);\n    (cos * across) * t1 + (sin * across) * t2 + (1.0 - r2).sqrt() * n",
        says: &[
            "cosine_direction against the book's, 100 000 directions about each of 3 normals: agrees",
        ],
        passes: true,
        picture: false,
    },
    Plant {
        chapter: 9,
        file: "stages/stage9_antialiasing/src/filter.rs",
        from: "(width * (u1 - 0.5), width * (u2 - 0.5))",
        to: "(width * u1, width * u2)",
        says: &[
            "box filter's points, direct light only (--filter box, no bounce): DIFFERS",
            "times as noisy",
            "moved off the centre",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 9,
        file: "stages/stage9_antialiasing/src/lib.rs",
        from: "radiance(scene, camera.through(u, v), rng, epsilon, roulette)",
        to: "// The Gaussian's weight as well: the filter counted twice.
            let offset = (u - f64::from(x) - 0.5, v - f64::from(y) - 0.5);
            filter_weight(&scene.filter, offset)
                * radiance(scene, camera.through(u, v), rng, epsilon, roulette)",
        says: &[
            "the Gaussian filter: DIFFERS",
            "too dark overall",
            "the filter counted twice",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 9,
        file: "stages/stage9_antialiasing/src/pixel.rs",
        from: "(f64::from(x) + 0.5 + dx, f64::from(y) + 0.5 + dy)",
        to: "(f64::from(x) + dx, f64::from(y) + dy)",
        says: &[
            "Gaussian filter's points, direct light only (no bounce): DIFFERS",
            "times as noisy",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 9,
        file: "stages/stage9_antialiasing/src/filter.rs",
        from: "(distance * cos, distance * sin)",
        to: "(distance * sin, distance * cos)",
        says: &["All 6 checks of chapter 9 agree"],
        passes: true,
        picture: false,
    },
    Plant {
        // The wrong spread: a Gaussian of sigma / sqrt(2).
        chapter: 9,
        file: "stages/stage9_antialiasing/src/filter.rs",
        from: "(-2.0 * libm::log(1.0 - u1)).sqrt()",
        to: "(-libm::log(1.0 - u1)).sqrt()",
        says: &[
            "gaussian_offset against the book's, 100 000 offsets of a Gaussian of sigma 0.8: DIFFERS",
            "Box-Muller",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 10,
        file: "stages/stage10_area_light/src/path.rs",
        from: "lamp_counts = direct.is_none();",
        to: "lamp_counts = true;",
        says: &[
            "soft shadows, the lamp counted once: DIFFERS",
            "too bright overall",
            "the lamp counted twice",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 10,
        file: "stages/stage10_area_light/src/cone.rs",
        from: "2.0 * PI * self.one_minus_cos_max",
        to: "4.0 * PI * self.one_minus_cos_max",
        says: &[
            "soft shadows, the lamp counted once: DIFFERS",
            "too bright overall",
            "solid angle too large",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 10,
        file: "stages/stage10_area_light/src/cone.rs",
        from: "let one_minus_cos_max = sin2_max / (1.0 + cos_max);",
        to: "let one_minus_cos_max = 1.0 - cos_max;",
        says: &[
            "(--lamp-radius 1e-7, no bounce): DIFFERS",
            "too dark overall",
            "1 - cos theta_max computed as written",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        // Right cone, wrong density: directions crowd its axis. The images of the check
        // do not show it (the lamp's light is still divided by the right density's
        // solid angle, and the noise hides the rest); the sampler's counts do.
        chapter: 10,
        file: "stages/stage10_area_light/src/cone.rs",
        from: "let one_minus_cos = u1 * self.one_minus_cos_max;",
        to: "let one_minus_cos = u1 * u1 * self.one_minus_cos_max;",
        says: &[
            "Cone::sample against the book's, 100 000 directions from each of 3 points: DIFFERS",
            "in ring 1 of 8 of equal solid angle",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 11,
        file: "stages/stage11_depth_of_field/src/lens.rs",
        from: "+ lens.aperture_radius * (a * camera.right() + b * camera.up());",
        to: "+ (a * camera.right() + b * camera.up());",
        says: &[
            "a wide lens, direct light only (--aperture 6 --filter centre, no bounce): DIFFERS",
            "too dark overall",
            "scaled by the aperture radius",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 11,
        file: "stages/stage11_depth_of_field/src/lens.rs",
        from: "Ray::new(on_lens, (in_focus - on_lens).normalize())",
        to: "Ray::new(on_lens, towards.normalize())",
        says: &[
            "the chapter's figure: the lens: DIFFERS",
            "a wide lens, direct light only (--aperture 6 --filter centre, no bounce): DIFFERS",
            "aimed at the focus point",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        // Right disc, wrong density: the distance u1, not its square root, crowds the
        // centre.
        chapter: 11,
        file: "stages/stage11_depth_of_field/src/lens.rs",
        from: "let s = u1.sqrt();",
        to: "let s = u1;",
        says: &[
            "disc_point against the book's, 100 000 points of the lens: DIFFERS",
            "sqrt(u1)",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        // A `unit` that returns its direction as it is: the images cannot show it
        // (reflect and refract give directions within rounding of unit length); the
        // function's cases, stretched by a thousandth, do.
        chapter: 12,
        file: "stages/stage12_fresnel/src/glass.rs",
        from: "    direction.normalize()\n",
        to: "    direction\n",
        says: &[
            "unit: ",
            "likely cause: your unit returned",
            "divided by its length",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 12,
        file: "stages/stage12_fresnel/src/glass.rs",
        from: "fresnel(cos_i, eta)",
        to: "fresnel(cos_i, 1.0 / eta)",
        says: &[
            "the glass ball close up, without the lens (--aperture 0): DIFFERS",
            "the furnace (--furnace): agrees",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 12,
        file: "stages/stage12_fresnel/src/glass.rs",
        from: "if rng.uniform() < reflectance {",
        to: "if rng.uniform() >= reflectance {",
        says: &[
            "the glass ball close up, without the lens (--aperture 0): DIFFERS",
            "too bright overall",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 13,
        file: "stages/stage13_meshes/src/triangle.rs",
        from: "b2 >= 0.0 && b1 + b2 <= 1.0",
        to: "b2 >= 0.0",
        says: &[
            "the teapot, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "b1 + b2 <= 1",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 13,
        file: "stages/stage13_meshes/src/triangle_mesh.rs",
        from: "        blend
            .try_normalize()
            .unwrap_or_else(|| self.face_normal(index))",
        to: "        blend",
        says: &[
            "the teapot, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "only the mesh differs",
            "made unit length again",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        // Along the smooth normal: the images hardly show it (the book's Exercise 2 of
        // chapter 13 finds 1523 pixels of 262 144 that change, at 512 x 512); the
        // function's own cases do.
        chapter: 13,
        file: "stages/stage13_meshes/src/light.rs",
        from: "hit.point + epsilon * hit.geometric_normal",
        to: "hit.point + epsilon * hit.normal",
        says: &[
            "above: ",
            "cases differ from the book's",
            "likely cause: your above returned",
            "geometric normal",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 14,
        file: "stages/stage14_bvh/src/bvh.rs",
        from: "Boxes::AroundTriangles => bounds.padded(),",
        to: "Boxes::AroundTriangles => Aabb::around(items.iter().map(|i| i.centre)),",
        says: &[
            "the bunny through its tree, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "holds every corner of its triangles",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 14,
        file: "stages/stage14_bvh/src/aabb.rs",
        from: "direction.recip().clamp(-largest, largest)",
        to: "direction.clamp(-largest, largest)",
        says: &[
            "a fine teapot through its tree, no bounce (--model teapot --detail 16 --lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "with 1 / d",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        // A tree that stops at the first triangle it hits, not the nearest: the images of
        // the check's small renders can hide it; the rays of the tree check cannot.
        chapter: 14,
        file: "stages/stage14_bvh/src/bvh.rs",
        from: "                        closest = Some((index, hit));\n",
        to: "                        return Some((index, hit));\n",
        says: &[
            "the bunny's tree against every triangle, 2000 random rays: DIFFERS",
            "your tree's closest hit is",
            "likely cause: the walk must visit every box",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        // A strict comparison against the box's entry: the images cannot show it (a hit
        // exactly at a box's face, at the nearest distance so far, is rarer than a
        // pixel); the slab test's own cases, with flat boxes, do.
        chapter: 14,
        file: "stages/stage14_bvh/src/aabb.rs",
        from: "(near <= far).then_some(near)",
        to: "(near < far).then_some(near)",
        says: &[
            "Aabb::entry: ",
            "likely cause: your Aabb::entry returned nothing (None)",
            "a hit when near <= far",
        ],
        passes: false,
        picture: false,
    },
    Plant {
        chapter: 15,
        file: "stages/stage15_textures/src/texture.rs",
        from: "(1.0 - uv.y) * height as f64",
        to: "uv.y * height as f64",
        says: &[
            "the test card on the centre sphere, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "where: centre",
            "only the textured surface differs",
            "row (1 - v) height",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 15,
        file: "stages/stage15_textures/src/picture.rs",
        from: "libm::pow(f64::from(c) / 255.0, TEXTURE_GAMMA)",
        to: "f64::from(c) / 255.0",
        says: &[
            "the test card on the centre sphere, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre): DIFFERS",
            "(c / 255)^2.2",
        ],
        passes: false,
        picture: true,
    },
    Plant {
        chapter: 15,
        file: "stages/stage15_textures/src/path.rs",
        from: "                weight *= albedo;\n",
        to: "",
        says: &[
            "the test card in the room's light: DIFFERS",
            "too bright overall",
        ],
        passes: false,
        picture: true,
    },
];

/// Runs `learn` with `args`: its exit code and what it printed on stdout and stderr.
fn learn(args: &[&str]) -> (i32, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_learn"))
        .args(args)
        .output()
        .expect("learn runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    (output.status.code().unwrap_or(-1), text)
}

/// Every file of a copy that `new` or `next` writes, with its text (the copy's id masked).
fn tree(root: &Path) -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    let mut folders = vec![root.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("folder") {
            let path = entry.expect("entry").path();
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if path.is_dir() {
                if !matches!(name, "target" | "check" | "replaced") {
                    folders.push(path);
                }
            } else if !matches!(name, "learn.json" | "Cargo.lock") {
                // Models and pictures are bytes; their lossy text compares as well.
                let bytes = std::fs::read(&path).expect("file");
                let text = String::from_utf8_lossy(&bytes).into_owned();
                let masked = match text.find("-learner-") {
                    Some(at) => format!("{}{}", &text[..at], &text[at + 17..]),
                    None => text,
                };
                files.push((
                    path.strip_prefix(root).expect("inside").to_path_buf(),
                    masked,
                ));
            }
        }
    }
    files.sort();
    files
}

/// The renders are 64 x 64; from chapter 13 on, whose brute force is slow, 32 x 32.
fn check(copy: &str, chapter: u32) -> (i32, String) {
    let size = if chapter >= 13 { "32" } else { "64" };
    learn(&["check", copy, "--size", size])
}

fn plant(copy: &Path, plant: &Plant) -> String {
    let path = copy.join(plant.file);
    let text = std::fs::read_to_string(&path).expect("file");
    assert_eq!(
        text.matches(plant.from).count(),
        1,
        "{}: the text to change is not there once: {}",
        plant.file,
        plant.from
    );
    std::fs::write(&path, text.replacen(plant.from, plant.to, 1)).expect("write");
    text
}

#[test]
fn a_learner_writes_every_chapter_and_the_check_tells_right_from_wrong() {
    let start = Instant::now();
    let base = Path::new(env!("CARGO_TARGET_TMPDIR")).join("learn-walk");
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).expect("folder");
    let copy = base.join("copy");
    let copy_arg = copy.to_str().expect("utf-8 path");

    let (code, text) = learn(&["new", "1", copy_arg]);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("CameraRays::through_pixel"), "{text}");

    for chapter in CHAPTERS.iter() {
        let n = chapter.number;
        let chapter_start = Instant::now();
        if n > 1 {
            let (code, text) = learn(&["next", copy_arg]);
            assert_eq!(code, 0, "{text}");
        }
        let fresh = base.join(format!("fresh-{n}"));
        let (code, text) =
            learn(&["new", &n.to_string(), fresh.to_str().expect("utf-8")]);
        assert_eq!(code, 0, "{text}");
        assert!(
            tree(&copy) == tree(&fresh),
            "chapter {n}: the copy made by `next` is not what `new {n}` makes"
        );

        let (code, text) = check(copy_arg, n);
        assert_eq!(code, 1, "chapter {n}, all todo!(): {text}");
        let named = chapter.functions.iter().any(|f| {
            text.contains(&format!(
                "stopped at a todo!(): write {}",
                unique_name(chapter, f)
            ))
        });
        assert!(named, "chapter {n}: the todo!() is not named: {text}");

        for function in chapter.functions {
            let name = unique_name(chapter, function);
            let (code, text) =
                learn(&["solution", &name, "--apply", "--copy", copy_arg]);
            assert_eq!(code, 0, "{text}");
        }

        for planted in PLANTS.iter().filter(|p| p.chapter == n) {
            let before = plant(&copy, planted);
            let (code, text) = check(copy_arg, n);
            std::fs::write(copy.join(planted.file), before).expect("restore");
            assert_eq!(
                code,
                if planted.passes { 0 } else { 1 },
                "{}: {text}",
                planted.to
            );
            for words in planted.says {
                assert!(
                    text.contains(words),
                    "{} should say {words}: {text}",
                    planted.to
                );
            }
            if planted.picture {
                let picture = text
                    .lines()
                    .find_map(|l| l.trim().strip_prefix("picture: "))
                    .and_then(|l| l.split(" (").next())
                    .unwrap_or_else(|| panic!("no picture: {text}"));
                assert!(Path::new(picture).is_file(), "{picture}");
            }
        }

        let (code, text) = check(copy_arg, n);
        assert_eq!(code, 0, "chapter {n}, the reference's answers: {text}");
        assert!(!text.contains("picture:"), "{text}");
        eprintln!(
            "chapter {n}: {:.1} s",
            chapter_start.elapsed().as_secs_f64()
        );
    }
    let planted = PLANTS.len();
    eprintln!(
        "walked {} chapters with {planted} planted changes in {:.1} s",
        CHAPTERS.len(),
        start.elapsed().as_secs_f64()
    );
}
