//! Which surface each pixel shows, from the reference scene: the report says *where* an
//! image differs by naming them ("the floor", "the mirror").

use common::{CourseScene, Material, SceneFile};
use stage13_meshes::Surface;

/// The name of what a pixel's camera ray meets first, for every pixel.
#[derive(Clone, Debug)]
pub struct Surfaces {
    width: u32,
    names: Vec<String>,
    index: Vec<usize>,
    /// Which surfaces are meshes (chapter 13).
    meshes: Vec<bool>,
    /// Which surfaces wear a texture (chapter 15).
    textured: Vec<bool>,
}

/// What a pixel shows when its ray meets nothing.
pub const NOTHING: &str = "nothing (no hit)";

impl Surfaces {
    /// The surfaces of `scene` at `width` x `height`, through the reference's camera and
    /// closest hit: its spheres, then its meshes (each one surface, through a tree of
    /// boxes built here, so that a mesh of many triangles takes no longer than a sphere).
    pub fn of(scene: &SceneFile, width: u32, height: u32) -> Self {
        let camera = scene.camera.rays(width, height);
        let name = |name: &str, what: &str, i: usize| {
            if name.is_empty() {
                format!("{what} {i}")
            } else {
                name.to_string()
            }
        };
        let mut names: Vec<String> = scene
            .spheres
            .iter()
            .enumerate()
            .map(|(i, s)| name(&s.name, "sphere", i))
            .collect();
        let meshes = names.len();
        names.extend(
            scene
                .meshes
                .iter()
                .enumerate()
                .map(|(i, m)| name(&m.name, "mesh", i)),
        );
        let nothing = names.len();
        names.push(NOTHING.to_string());
        let mut meshes_of = vec![false; names.len()];
        meshes_of[meshes..nothing].fill(true);
        let is_textured = |m: &Material| matches!(m, Material::Textured { .. });
        let textured: Vec<bool> = scene
            .spheres
            .iter()
            .map(|s| is_textured(&s.material))
            .chain(scene.meshes.iter().map(|m| is_textured(&m.material)))
            .chain([false])
            .collect();
        // Chapter 14's trees: the same hits, sooner.
        // The reference's scenes name built-in models; a model that cannot be read
        // is left out, and its pixels are named by what lies behind it.
        let here = std::path::Path::new(".");
        let meshes_scene = stage13_meshes::Scene::from_file(scene.clone(), here)
            .unwrap_or_else(|_| {
                let spheres = SceneFile {
                    meshes: Vec::new(),
                    ..scene.clone()
                };
                stage13_meshes::Scene::from_file(spheres, here)
                    .expect("a scene of spheres reads no file")
            });
        let scene = stage14_bvh::Stage14::default().with_bvhs(&meshes_scene);
        let mut index = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                let hit = scene.hit(&camera.through_pixel(x, y));
                index.push(match hit.map(|h| h.surface) {
                    Some(Surface::Sphere { index }) => index,
                    Some(Surface::Triangle { mesh, .. }) => meshes + mesh,
                    None => nothing,
                });
            }
        }
        Surfaces {
            width,
            names,
            index,
            meshes: meshes_of,
            textured,
        }
    }

    /// The surface of pixel (x, y).
    pub fn at(&self, x: u32, y: u32) -> usize {
        self.index[y as usize * self.width as usize + x as usize]
    }

    /// The name of surface `surface`.
    pub fn name(&self, surface: usize) -> &str {
        &self.names[surface]
    }

    /// Whether surface `surface` is a mesh.
    pub fn is_mesh(&self, surface: usize) -> bool {
        self.meshes[surface]
    }

    /// Whether surface `surface` wears a texture.
    pub fn is_textured(&self, surface: usize) -> bool {
        self.textured[surface]
    }

    /// How many surfaces there are, "nothing" included.
    pub fn count(&self) -> usize {
        self.names.len()
    }

    /// Pixels per surface.
    pub fn sizes(&self) -> Vec<usize> {
        let mut sizes = vec![0; self.names.len()];
        for &i in &self.index {
            sizes[i] += 1;
        }
        sizes
    }
}
