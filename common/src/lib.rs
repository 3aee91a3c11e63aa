//! What no chapter of the course is about, written once for every stage.
//!
//! The vector type (glam's [`DVec3`]), rays, spheres and their intersection, Part
//! I's scene of spheres and its closest hit, the course camera, the linear-RGB
//! image and its output, the parallel render loop, the command line every stage
//! shares, scene files ([`SceneFile`], read into a chapter's scene through
//! [`CourseScene`]), and a stable pixel hash. The shading, which is what each
//! chapter teaches, lives in the stage crates, and so do the scenes of Part II and
//! their geometry: chapter 9's scene adds a pixel filter, chapter 13's its meshes
//! (triangles, models, the hit on a triangle), chapter 14 its tree, chapter 15 its
//! textures and pictures. Scene files describe those parts ([`scene_file::MeshFile`],
//! [`scene_file::TextureFile`]); the chapters make them.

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
pub mod image;
pub mod light;
pub mod material;
pub mod output;
pub mod random;
pub mod ray;
pub mod rays;
pub mod render;
pub mod run;
pub mod scene;
pub mod scene_file;
pub mod sphere;
pub mod spheres;
pub mod stage;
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
pub use ray::Ray;
pub use run::{cli, run};
pub use scene::Scene;
pub use scene_file::SceneFile;
pub use sphere::Sphere;
pub use spheres::Spheres;
pub use stage::Stage;
