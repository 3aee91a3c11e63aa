//! Which surface each pixel shows, from the reference scene: the report says *where* an
//! image differs by naming them ("the floor", "the mirror").

use common::{Scene, Surface};

/// The name of what a pixel's camera ray meets first, for every pixel.
#[derive(Clone, Debug)]
pub struct Surfaces {
    width: u32,
    names: Vec<String>,
    index: Vec<usize>,
}

/// What a pixel shows when its ray meets nothing.
pub const NOTHING: &str = "nothing (no hit)";

impl Surfaces {
    /// The surfaces of `scene` at `width` x `height`, through the reference's camera and
    /// closest hit.
    pub fn of(scene: &Scene, width: u32, height: u32) -> Self {
        let camera = scene.camera.rays(width, height);
        let mut names: Vec<String> = scene
            .spheres
            .iter()
            .enumerate()
            .map(|(i, s)| {
                if s.name.is_empty() {
                    format!("sphere {i}")
                } else {
                    s.name.clone()
                }
            })
            .collect();
        let nothing = names.len();
        names.push(NOTHING.to_string());
        let mut index = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                let hit = scene.closest_hit(&camera.through_pixel(x, y));
                index.push(match hit.map(|h| h.surface) {
                    Some(Surface::Sphere { index }) => index,
                    None => nothing,
                });
            }
        }
        Surfaces {
            width,
            names,
            index,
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
