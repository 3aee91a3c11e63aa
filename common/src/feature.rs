//! What a scene may ask of a stage besides its materials: a display's gamma, a
//! pixel filter, a lamp with a size, a lens, meshes. A stage that cannot render one of them refuses the scene,
//! as it refuses a material it cannot shade, rather than drawing it wrong.

use crate::scene_file::SceneFile;

/// A feature of a scene that only later chapters render.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Feature {
    /// Values encoded for a display of a gamma other than 1 (`gamma`): chapter 7.
    DisplayGamma,
    /// Paths spread over the pixel by a filter (`filter`): chapter 9.
    PixelFilter,
    /// A light with a radius, a spherical lamp (`light.radius`): chapter 10.
    SphericalLamp,
    /// A lens with an aperture (`camera.aperture_radius`): chapter 11.
    ThinLens,
    /// A mesh of triangles (`meshes`): chapter 13.
    TriangleMesh,
}

impl Feature {
    /// What the feature is called, in the plural, for messages ("pixel filters
    /// arrive in ...").
    pub fn name(&self) -> &'static str {
        match self {
            Feature::DisplayGamma => "display gammas",
            Feature::PixelFilter => "pixel filters",
            Feature::SphericalLamp => "spherical lamps",
            Feature::ThinLens => "thin lenses",
            Feature::TriangleMesh => "triangle meshes",
        }
    }

    /// The stage that first renders it.
    pub fn first_stage(&self) -> &'static str {
        match self {
            Feature::DisplayGamma => "stage7_gamma",
            Feature::PixelFilter => "stage9_antialiasing",
            Feature::SphericalLamp => "stage10_area_light",
            Feature::ThinLens => "stage11_depth_of_field",
            Feature::TriangleMesh => "stage13_meshes",
        }
    }
}

impl SceneFile {
    /// The features the scene uses, each with the field that asks for it as a scene
    /// file would show it (`light.radius is 5`).
    pub fn features(&self) -> Vec<(Feature, String)> {
        let mut used = Vec::new();
        if self.gamma != 1.0 {
            used.push((
                Feature::DisplayGamma,
                format!("gamma is {:?}", self.gamma),
            ));
        }
        if !self.filter.is_centre() {
            used.push((
                Feature::PixelFilter,
                format!("filter is {}", self.filter.name()),
            ));
        }
        if self.light.is_lamp() {
            used.push((
                Feature::SphericalLamp,
                format!("light.radius is {:?}", self.light.radius),
            ));
        }
        if self.camera.aperture_radius > 0.0 {
            used.push((
                Feature::ThinLens,
                format!(
                    "camera.aperture_radius is {:?}",
                    self.camera.aperture_radius
                ),
            ));
        }
        for (index, mesh) in self.meshes.iter().enumerate() {
            let model = mesh.model.name();
            used.push((
                Feature::TriangleMesh,
                format!("meshes[{index}] is {model}"),
            ));
        }
        used
    }
}
