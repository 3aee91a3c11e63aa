//! What every stage stands on, written once: chapter 1's ground and the tool shell.
//!
//! Chapter 1's ground: the vector type (glam's [`DVec3`]), rays, the course camera,
//! spheres and their intersection, the hit, and chapter 1's scene of spheres
//! ([`Scene`], whose hit is the first sphere a ray meets). The tool shell: the
//! linear-RGB image and its output, the parallel render loop, the command line
//! every stage shares, scene files ([`SceneFile`], read into a chapter's scene
//! through [`CourseScene`]; meshes and textures as [`scene_file::MeshFile`] and
//! [`scene_file::TextureFile`]), random numbers and a stable pixel hash. Every
//! later chapter's code lives in its stage crate: chapter 2's closest hit, the
//! shading, chapter 7's encoding, the scenes of Part II and their geometry, and
//! Appendix A's fast engine (beside chapter 8).

pub mod allocator;
pub mod camera;
pub mod cases;
pub mod course;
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
