//! A mesh in a scene: a model of triangles, where it stands, and what it is made
//! of.

use std::path::Path;
use std::sync::Arc;

use common::files::{self as read, LoadError, MAX_MODEL_BYTES};
use common::glam::DVec3;
use common::scene_file::{MeshFile, Model};
use common::{Material, Ray};

use crate::icosphere::icosphere;
use crate::obj;
use crate::teapot;
use crate::triangle::TriangleHit;
use crate::triangle_mesh::TriangleMesh;

/// The Stanford bunny as an OBJ file (3674 triangles, no normals, no texture
/// coordinates).
pub const BUNNY_OBJ: &str = include_str!("../../../common/models/bunny.obj");

// ANCHOR: mesh
/// A mesh of the scene: a model, scaled, turned about the vertical and moved into
/// place, and the material of all its triangles.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// A name for people reading the scene ("bunny"); the renderer ignores it.
    pub name: String,
    /// Where its triangles come from (a scene file's [`Model`]).
    pub model: Model,
    /// How much larger than the model it is.
    pub scale: f64,
    /// How far it is turned about the y axis, in degrees, anticlockwise seen from
    /// above.
    pub turn_degrees: f64,
    /// Where the model's origin goes, after scaling and turning.
    pub position: DVec3,
    /// What every triangle of it is made of.
    pub material: Material,
    /// The triangles where they stand in the scene, made by [`Mesh::load`].
    pub triangles: Arc<TriangleMesh>,
    /// A faster way to find what a ray meets among them, if a later chapter
    /// installs one (chapter 14's tree); without it every triangle is tested.
    pub accelerator: Option<Arc<dyn Accelerator>>,
}
// ANCHOR_END: mesh

/// Answers a mesh's two questions faster than testing every triangle, and with
/// exactly the same answers. Chapter 13 knows no such thing; chapter 14's tree is
/// one.
pub trait Accelerator: std::fmt::Debug + Send + Sync {
    /// What [`TriangleMesh::closest`] answers.
    fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)>;

    /// What [`TriangleMesh::any_closer`] answers.
    fn any_closer(&self, ray: &Ray, t_max: f64) -> bool;
}

/// Two meshes are the same when their descriptions and triangles are: an
/// accelerator changes how fast they answer, not what.
impl PartialEq for Mesh {
    fn eq(&self, other: &Mesh) -> bool {
        self.file() == other.file() && self.triangles == other.triangles
    }
}

impl Mesh {
    /// A mesh of `model` placed as given, its triangles made ([`Mesh::load`]) with
    /// files relative to the current folder.
    pub fn new(
        name: &str,
        model: Model,
        scale: f64,
        position: DVec3,
        material: Material,
    ) -> Result<Mesh, LoadError> {
        let file = MeshFile {
            name: name.to_string(),
            model,
            scale,
            turn_degrees: 0.0,
            position,
            material,
        };
        Mesh::of_file(&file, Path::new("."))
    }

    /// The mesh a scene file describes, its triangles made ([`Mesh::load`]) with
    /// files relative to the folder `base`.
    pub fn of_file(file: &MeshFile, base: &Path) -> Result<Mesh, LoadError> {
        let mut mesh = Mesh {
            name: file.name.clone(),
            model: file.model.clone(),
            scale: file.scale,
            turn_degrees: file.turn_degrees,
            position: file.position,
            material: file.material,
            triangles: Arc::default(),
            accelerator: None,
        };
        mesh.load(base)?;
        Ok(mesh)
    }

    /// The mesh as a scene file describes it.
    pub fn file(&self) -> MeshFile {
        MeshFile {
            name: self.name.clone(),
            model: self.model.clone(),
            scale: self.scale,
            turn_degrees: self.turn_degrees,
            position: self.position,
            material: self.material,
        }
    }

    /// Makes the triangles of the model, placed in the scene: reads the OBJ file
    /// (relative to the folder `base`, at most [`MAX_MODEL_BYTES`]), or makes a
    /// built-in model. Drops any accelerator, which was for the old triangles. An error is
    /// one line: the file, and what is wrong with it.
    pub fn load(&mut self, base: &Path) -> Result<(), LoadError> {
        let model = match &self.model {
            Model::Bunny => obj::read(BUNNY_OBJ, "the built-in bunny")
                .map_err(LoadError::Invalid)?,
            Model::Teapot { steps } => teapot::tessellate(*steps),
            Model::Icosphere { subdivisions } => icosphere(*subdivisions),
            Model::Obj { file } => {
                let path = base.join(file);
                let name = path.display().to_string();
                let bytes = read::bytes(&path, "model", MAX_MODEL_BYTES)?;
                let text = String::from_utf8(bytes).map_err(|e| {
                    let at = e.utf8_error().valid_up_to();
                    LoadError::Invalid(format!(
                        "{name}: not text (byte {at} is not UTF-8)"
                    ))
                })?;
                obj::read(&text, &name).map_err(LoadError::Invalid)?
            }
        };
        let placed = model.placed(self.scale, self.turn_degrees, self.position);
        self.triangles = Arc::new(placed);
        self.accelerator = None;
        Ok(())
    }

    // ANCHOR: closest
    /// The triangle the ray meets first, closer than `t_max`: by testing every
    /// triangle, or through the accelerator a later chapter installed, which gives
    /// the same answer.
    pub fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        match &self.accelerator {
            Some(faster) => faster.closest(ray, t_max),
            None => self.triangles.closest(ray, t_max),
        }
    }

    /// Whether the ray meets a triangle closer than `t_max`.
    pub fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        match &self.accelerator {
            Some(faster) => faster.any_closer(ray, t_max),
            None => self.triangles.any_closer(ray, t_max),
        }
    }
    // ANCHOR_END: closest
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn grey() -> Material {
        Material::Diffuse {
            albedo: DVec3::splat(0.5),
        }
    }

    #[test]
    fn the_built_in_bunny_has_its_vertices_and_triangles() {
        let bunny =
            Mesh::new("bunny", Model::Bunny, 1.0, DVec3::ZERO, grey()).unwrap();
        assert_eq!(bunny.triangles.positions.len(), 1839);
        assert_eq!(bunny.triangles.triangles.len(), 3674);
        let (min, max) = bunny.triangles.bounds();
        assert!((max.y - 9.654748).abs() < 1e-12 && min.y > -0.01);
        // Its triangles face outwards: the normal at the top of the head points up.
        let top = (0..1839)
            .max_by(|&a, &b| {
                bunny.triangles.positions[a]
                    .y
                    .total_cmp(&bunny.triangles.positions[b].y)
            })
            .unwrap();
        assert!(bunny.triangles.normals[top].y > 0.5);
    }

    #[test]
    fn a_mesh_is_placed_where_the_scene_says() {
        let mut mesh = Mesh::new(
            "",
            Model::Icosphere { subdivisions: 1 },
            2.0,
            DVec3::Y * 5.0,
            grey(),
        )
        .unwrap();
        let (min, max) = mesh.triangles.bounds();
        assert!((max.y - 7.0).abs() < 1e-12 && (min.y - 3.0).abs() < 1e-12);
        mesh.turn_degrees = 90.0;
        mesh.load(Path::new(".")).unwrap();
        assert!((mesh.triangles.bounds().1.y - 7.0).abs() < 1e-12);
    }

    #[test]
    fn a_missing_file_is_one_line_naming_it() {
        let model = Model::Obj {
            file: PathBuf::from("no/such.obj"),
        };
        let error = Mesh::new("", model, 1.0, DVec3::ZERO, grey())
            .unwrap_err()
            .to_string();
        assert_eq!(error, "cannot read model ./no/such.obj: no such file");
        assert!(!error.contains('\n'));
    }
}
