//! The scene of chapter 13: chapter 12's, a mesh in place of the centre sphere.

use crate::Scene;
use clap::ValueEnum;
use common::scene_file::Model;
use common::{DVec3, Material};

use crate::mesh::Mesh;

/// Squares along each side of a teapot patch in the chapter's figure: 32 patches
/// of 4 x 4 squares, 992 triangles (some squares at the lid's top and the bottom's
/// centre are one triangle). Coarse, so that flat shading shows the facets.
pub const TEAPOT_STEPS: u32 = 4;

/// Subdivisions of the icosphere: 320 triangles.
pub const ICOSPHERE_SUBDIVISIONS: u32 = 2;

/// What stands in the middle of the room.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Centre {
    /// The Utah teapot, 15.75 units high (chapter 13's figure)
    #[default]
    Teapot,
    /// The Stanford bunny, 19.3 units high
    Bunny,
    /// The centre sphere made of triangles, radius 10
    Icosphere,
    /// Chapter 12's centre sphere itself: no mesh
    Sphere,
}

/// The chapter's scene: chapter 12's, with the teapot in place of the centre sphere.
pub fn scene() -> Scene {
    in_room(stage12_fresnel::scene(), Centre::Teapot, None)
}

// ANCHOR: in_room
/// Chapter 12's scene `room` with `centre` in place of its centre sphere, cut as
/// finely as `detail` says (steps for the teapot, subdivisions for the icosphere),
/// of that sphere's material.
pub fn in_room(
    room: stage9_antialiasing::Scene,
    centre: Centre,
    detail: Option<u32>,
) -> Scene {
    let mut room = Scene {
        earlier: room,
        meshes: Vec::new(),
    };
    if centre == Centre::Sphere {
        return room;
    }
    let mut spheres = room.spheres.to_vec();
    let ball = spheres.remove(0); // the centre sphere
    room.spheres = spheres.into();
    // On the floor, a little in front of where the centre sphere stood.
    let floor = DVec3::new(0.0, -10.0, 8.0);
    let (model, scale, turn, position) = match centre {
        Centre::Bunny => (Model::Bunny, 2.0, 0.0, floor),
        Centre::Icosphere => {
            let subdivisions = detail.unwrap_or(ICOSPHERE_SUBDIVISIONS);
            (Model::Icosphere { subdivisions }, 10.0, 0.0, ball.center)
        }
        _ => {
            let steps = detail.unwrap_or(TEAPOT_STEPS);
            (Model::Teapot { steps }, 5.0, -40.0, floor)
        }
    };
    // Chapter 11's lens focused on the model, not on the spheres behind it.
    let camera = &room.camera;
    let view = (camera.look_at - camera.position).normalize();
    room.camera.focus_distance = Some((position - camera.position).dot(view));
    room.meshes
        .push(placed(centre, model, scale, turn, position, ball.material));
    room
}
// ANCHOR_END: in_room

/// A built-in mesh, placed.
fn placed(
    centre: Centre,
    model: Model,
    scale: f64,
    turn_degrees: f64,
    position: DVec3,
    material: Material,
) -> Mesh {
    let mut mesh = Mesh {
        name: format!("{centre:?}").to_lowercase(),
        model,
        scale,
        turn_degrees,
        position,
        material,
        triangles: Default::default(),
        accelerator: None,
    };
    // Built-in models read no file: only a broken build could fail here.
    mesh.load(std::path::Path::new("."))
        .expect("the built-in models load (common's tests check them)");
    mesh
}
