//! What no chapter of the course is about, written once for every stage.
//!
//! The vector type (glam's [`DVec3`]), rays, spheres and their intersection, Part
//! I's scene of spheres and its closest hit, the course camera, the linear-RGB
//! image and its output, the parallel render loop, the command line every stage
//! shares, scene files ([`SceneFile`], read into a chapter's scene through
//! [`CourseScene`]), and a stable pixel hash. The shading, which is what each
//! chapter teaches, lives in the stage crates, and so do the scenes of Part II:
//! chapter 9's adds a pixel filter, chapter 13's meshes (with its hit on a
//! triangle), chapter 15's textures. Some geometry of Part II is still here:
//! triangles and meshes with their models (chapter 13) and textures (chapter 15);
//! chapter 14's tree lives in its own crate, installed in a mesh as its
//! [`mesh::Accelerator`].

pub mod allocator;
pub mod camera;
pub mod cases;
pub mod course_scene;
pub mod encode;
pub mod feature;
pub mod files;
pub mod filter;
pub mod hash;
pub mod histogram;
pub mod hit;
pub mod icosphere;
pub mod image;
pub mod light;
pub mod material;
pub mod mesh;
pub mod obj;
pub mod output;
pub mod picture;
pub mod random;
pub mod ray;
pub mod rays;
pub mod render;
pub mod run;
pub mod scene;
pub mod scene_file;
pub mod side_by_side;
pub mod sphere;
pub mod spheres;
pub mod stage;
pub mod teapot;
pub mod texture;
pub mod triangle;
pub mod triangle_mesh;
pub mod turns;

pub use glam;
pub use glam::DVec3;

pub use camera::{Camera, CameraRays};
pub use course_scene::CourseScene;
pub use feature::Feature;
pub use filter::Filter;
pub use hit::Hit;
pub use image::Image;
pub use light::PointLight;
pub use material::Material;
pub use mesh::{Mesh, Model};
pub use ray::Ray;
pub use run::{cli, run};
pub use scene::Scene;
pub use scene_file::SceneFile;
pub use sphere::Sphere;
pub use spheres::Spheres;
pub use stage::Stage;
pub use texture::Texture;
pub use triangle_mesh::TriangleMesh;
