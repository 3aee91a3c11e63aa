//! The fast engine of chapters 14 and 15 (Appendix A, part two): the same paths as
//! chapter 13's loop ([`stage13_meshes::path`]) and chapter 15's, sixteen of a pixel
//! followed side by side, their rays' closest spheres asked four at a time (chapter
//! 8's packed spheres), the meshes through their trees.
//!
//! Every operation that decides a pixel is the chapters' own, in the same order:
//! the same camera and lens points, the same random numbers drawn in the same
//! order by each path, the same hit for every ray (the packed spheres give chapter
//! 2's closest hit and chapter 1's shadow answer, to the bit), the same light, and
//! the paths' light summed in the order of their samples. So the two give the same
//! pixels; `tests/engines.rs` renders every figure of both stages both ways and
//! compares them. `--plain` runs the chapters' code.
//!
//! The book's figure job also renders most figures of chapters 9 to 13 by this
//! engine (`figures/src/sooner.rs`): chapter 12's scene is chapter 13's without a
//! mesh, and chapters 9 to 11's differ from it only by their glass
//! ([`BeforeFresnel`]).

mod behind_spheres;
mod light_path;
mod queries;

use common::random::PixelRng;
use common::{CameraRays, DVec3, Material, Ray, rays};
use stage9_antialiasing::{camera_stream, pixel_point};
use stage10_area_light::Lamp;
use stage11_depth_of_field::{Lens, Stage11, through_lens};
use stage13_meshes::{Hit, Scene};

use light_path::{Along, LightPath};
use queries::Queries;

/// How many paths of a pixel are followed side by side, a multiple of four.
pub const SIDE_BY_SIDE: usize = 16;

/// What the fast engine needs of a scene beyond chapter 13's: how a diffuse
/// surface reflects at a hit (chapter 15's textures answer it their way).
pub trait Surfaces: Sync {
    /// Chapter 13's scene: spheres, meshes with their trees, light, camera.
    fn meshes(&self) -> &Scene;

    /// The albedo of the surface at `hit` if it is diffuse (`None` for a mirror,
    /// glass, or a material the stage does not shade).
    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3>;

    /// The ray a path goes on along from glass of index `ior` at `hit`, if it goes
    /// on: chapter 12's Fresnel glass ([`stage13_meshes::glass`]), unless the scene
    /// is of a chapter before it ([`BeforeFresnel`]).
    fn glass(
        &self,
        ray: &Ray,
        hit: &Hit,
        ior: f64,
        epsilon: f64,
        rng: &mut PixelRng,
    ) -> Option<Ray> {
        stage13_meshes::glass(ray, hit, ior, epsilon, rng)
    }
}

/// Chapter 13's scene shades its diffuse materials with their albedo.
impl Surfaces for Scene {
    fn meshes(&self) -> &Scene {
        self
    }

    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3> {
        match *hit.material {
            Material::Diffuse { albedo } => Some(albedo),
            _ => None,
        }
    }
}

// ANCHOR: before_fresnel
/// A scene of spheres of chapters 9 to 11, whose glass refracts without Fresnel's
/// reflection (chapter 6's `through_glass`): with it the engine follows chapter
/// 10's loop (chapter 11's, chapter 9's with a point light and a pinhole), which
/// is chapter 13's but for the glass. The book's figure job renders those chapters'
/// figures so (Appendix B); `tests/engines.rs` compares them with the chapters'.
pub struct BeforeFresnel<'a>(pub &'a Scene);

impl Surfaces for BeforeFresnel<'_> {
    fn meshes(&self) -> &Scene {
        self.0
    }

    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3> {
        self.0.diffuse_albedo(hit)
    }

    fn glass(
        &self,
        ray: &Ray,
        hit: &Hit,
        ior: f64,
        epsilon: f64,
        _rng: &mut PixelRng,
    ) -> Option<Ray> {
        Some(stage6_refraction::through_glass(ray, hit, ior, epsilon))
    }
}
// ANCHOR_END: before_fresnel

// ANCHOR: mean_radiance
/// The mean of the pixel's paths, as chapter 11's `Stage11::mean_of` takes it: each
/// through its point of the pixel and of the lens, then chapter 15's loop; the
/// paths followed [`SIDE_BY_SIDE`] at a time.
pub fn mean_radiance<S: Surfaces>(
    chapter11: &Stage11,
    surfaces: &S,
    camera: &CameraRays,
    x: u32,
    y: u32,
) -> DVec3 {
    let scene = surfaces.meshes();
    let queries = Queries::of(scene);
    let paths = chapter11.paths;
    let lens = Lens::of(&scene.camera);
    let along = Along {
        queries: &queries,
        surfaces,
        lamp: Lamp::of(&scene.light),
        epsilon: paths.epsilon,
        roulette: paths.roulette,
    };
    let start = |sample: u32| {
        let mut camera_rng = camera_stream(paths.seed, x, y, sample);
        let rng = PixelRng::new(paths.seed, x, y, sample);
        let (u, v) = pixel_point(&scene.filter, x, y, &mut camera_rng);
        let ray = match &lens {
            Some(lens) => through_lens(camera, lens, u, v, &mut camera_rng),
            None => camera.through(u, v),
        };
        LightPath::new(ray, scene.bounces, rng)
    };
    let mut sum = DVec3::ZERO;
    let mut first = 0;
    while first < paths.samples {
        let count = (paths.samples - first).min(SIDE_BY_SIDE as u32);
        let mut batch: [Option<LightPath>; SIDE_BY_SIDE] =
            std::array::from_fn(|i| {
                (i < count as usize).then(|| start(first + i as u32))
            });
        follow(&along, &mut batch);
        for path in batch.iter().flatten() {
            sum += path.radiance; // in the order of the samples, as the plain mean
        }
        first += count;
    }
    sum / f64::from(paths.samples)
}
// ANCHOR_END: mean_radiance

// ANCHOR: follow
/// Follows the paths to their ends, a bounce of each in turn: the closest hits of
/// all their rays, four at once, then what each path does at its hit.
fn follow<S: Surfaces>(
    along: &Along<'_, '_, S>,
    paths: &mut [Option<LightPath>; SIDE_BY_SIDE],
) {
    let Some(first) = paths.iter().flatten().find_map(|path| path.ray) else {
        return;
    };
    // A lane without a live path repeats a live ray; its answer is not used.
    let mut rays: [Ray; SIDE_BY_SIDE] = [first; SIDE_BY_SIDE];
    loop {
        let mut live = 0;
        let mut going = [false; SIDE_BY_SIDE];
        for (lane, path) in paths.iter().enumerate() {
            if let Some(ray) = path.as_ref().and_then(|path| path.ray) {
                rays[lane] = ray;
                going[lane] = true;
                live += 1;
            }
        }
        if live == 0 {
            return;
        }
        rays::count_many(live);
        for chunk in 0..SIDE_BY_SIDE / 4 {
            let lanes = 4 * chunk..4 * chunk + 4;
            if !going[lanes.clone()].contains(&true) {
                continue;
            }
            let four: &[Ray; 4] =
                rays[lanes.clone()].try_into().expect("four lanes");
            let spheres = along.queries.spheres_of_four(four);
            for (lane, sphere) in lanes.zip(spheres) {
                if going[lane]
                    && let Some(path) = &mut paths[lane]
                {
                    let hit = along.queries.with_meshes(&rays[lane], sphere);
                    path.bounce(along, hit);
                }
            }
        }
    }
}
// ANCHOR_END: follow
