//! The scene loader under mutation: valid scenes with numbers at the edges of
//! `f64`, fields removed and added, strings and nestings where numbers were, the
//! light moved onto a surface. No mutation may make it panic, and every scene it
//! accepts renders at 8 x 8 with finite pixels, with each stage that shades its
//! materials, in every format.

use common::output::{self, Format};
use common::render::{self, Watch};
use common::{CourseScene, SceneFile, Stage, scene_file};
use proptest::prelude::*;
use serde_json::{Value, json};
use stage2_spheres::Scene;

/// Numbers at the edges: of `f64`, and of the limits the loader sets.
const EDGES: [f64; 27] = [
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    1e-310,
    f64::MIN_POSITIVE,
    1e-300,
    1e-9,
    1e-6,
    0.000999,
    0.001,
    0.5,
    1.0,
    -1.0,
    1.0000001,
    10.0,
    100.0,
    100.01,
    179.0,
    179.0001,
    180.0,
    1e6,
    1000000.1,
    1e12,
    1.0001e12,
    1e300,
    f64::MAX,
];

/// How far off a surface, in radii, a mutation puts the light.
const OFFSETS: [f64; 8] = [0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-6, 2e-6, 1e-3];

/// One change to a scene's JSON, applied at the `at`-th node (modulo their number).
#[derive(Clone, Debug)]
enum Mutation {
    Number {
        at: usize,
        value: f64,
        negate: bool,
    },
    Remove {
        at: usize,
    },
    AddField {
        at: usize,
    },
    Replace {
        at: usize,
        with: u8,
    },
    Nest {
        at: usize,
        in_array: bool,
    },
    Duplicate {
        at: usize,
    },
    LightOnSurface {
        sphere: usize,
        offset: f64,
    },
    LightOnPixel {
        x: u32,
        y: u32,
        offset: f64,
    },
    SphereOnPixel {
        sphere: usize,
        x: u32,
        y: u32,
        distance: f64,
        radius: f64,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let at = 0usize..10_000;
    prop_oneof![
        4 => (at.clone(), prop::sample::select(EDGES.to_vec()), any::<bool>())
            .prop_map(|(at, value, negate)| Mutation::Number { at, value, negate }),
        1 => at.clone().prop_map(|at| Mutation::Remove { at }),
        1 => at.clone().prop_map(|at| Mutation::AddField { at }),
        1 => (at.clone(), 0u8..4).prop_map(|(at, with)| Mutation::Replace { at, with }),
        1 => (at.clone(), any::<bool>()).prop_map(|(at, in_array)| Mutation::Nest { at, in_array }),
        1 => at.prop_map(|at| Mutation::Duplicate { at }),
        2 => (0usize..16, prop::sample::select(OFFSETS.to_vec()))
            .prop_map(|(sphere, offset)| Mutation::LightOnSurface { sphere, offset }),
        3 => (0u32..8, 0u32..8, prop::sample::select(OFFSETS.to_vec()))
            .prop_map(|(x, y, offset)| Mutation::LightOnPixel { x, y, offset }),
        2 => (
            (0usize..16, 0u32..8, 0u32..8),
            prop::sample::select(vec![1.0, 10.0, 50.0]),
            prop::sample::select(EDGES.to_vec()),
        )
            .prop_map(|((sphere, x, y), distance, radius)| Mutation::SphereOnPixel {
                sphere,
                x,
                y,
                distance,
                radius,
            }),
    ]
}

/// Every node of the JSON, as a JSON pointer, in document order.
fn pointers(value: &Value, at: String, into: &mut Vec<String>) {
    match value {
        Value::Object(map) => {
            for (key, child) in map {
                pointers(child, format!("{at}/{key}"), into);
            }
        }
        Value::Array(list) => {
            for (index, child) in list.iter().enumerate() {
                pointers(child, format!("{at}/{index}"), into);
            }
        }
        _ => {}
    }
    into.push(at);
}

fn apply(json: &mut Value, mutation: &Mutation) {
    let mut all = Vec::new();
    pointers(json, String::new(), &mut all);
    let pick = |at: usize| all[at % all.len()].clone();
    match *mutation {
        Mutation::Number { at, value, negate } => {
            let value = if negate { -value } else { value };
            let numbers: Vec<&String> = all
                .iter()
                .filter(|p| json.pointer(p).is_some_and(Value::is_number))
                .collect();
            if let Some(&pointer) = numbers.get(at % numbers.len().max(1))
                && let (Some(node), Some(number)) =
                    (json.pointer_mut(pointer), json_number(value))
            {
                *node = number;
            }
        }
        Mutation::Remove { at } => {
            let pointer = pick(at);
            if let Some((parent, key)) = pointer.rsplit_once('/')
                && let Some(node) = json.pointer_mut(parent)
            {
                match node {
                    Value::Object(map) => {
                        map.remove(key);
                    }
                    Value::Array(list) => {
                        if let Ok(index) = key.parse::<usize>()
                            && index < list.len()
                        {
                            list.remove(index);
                        }
                    }
                    _ => {}
                }
            }
        }
        Mutation::AddField { at } => {
            if let Some(Value::Object(map)) = json.pointer_mut(&pick(at)) {
                map.insert("extra".to_string(), json!(1.0));
            }
        }
        Mutation::Replace { at, with } => {
            if let Some(node) = json.pointer_mut(&pick(at)) {
                *node = match with {
                    0 => json!("10"),
                    1 => Value::Null,
                    2 => json!(true),
                    _ => json!([]),
                };
            }
        }
        Mutation::Nest { at, in_array } => {
            if let Some(node) = json.pointer_mut(&pick(at)) {
                let inner = node.take();
                *node = if in_array {
                    json!([inner])
                } else {
                    json!({ "value": inner })
                };
            }
        }
        Mutation::Duplicate { at } => {
            if let Some(Value::Array(list)) = json.pointer_mut(&pick(at))
                && let Some(first) = list.first().cloned()
            {
                list.push(first);
            }
        }
        Mutation::LightOnSurface { sphere, offset } => {
            light_on_surface(json, sphere, offset)
        }
        Mutation::LightOnPixel { x, y, offset } => {
            light_on_pixel(json, x, y, offset)
        }
        Mutation::SphereOnPixel {
            sphere,
            x,
            y,
            distance,
            radius,
        } => sphere_on_pixel(json, sphere, (x, y), distance, radius),
    }
}

/// The scene the JSON says, if the loader takes it as it is: the camera of a scene
/// it refuses may have no rays to aim at.
fn accepted(json: &Value) -> Option<Scene> {
    scene_file::parse(&json.to_string())
        .ok()
        .map(course_tests::scene_of::<Scene>)
}

/// Puts the light exactly where the ray of pixel (x, y) of an 8 x 8 image meets a
/// surface (then `offset` times that sphere's radius off it, along the normal):
/// there `1 / d^2` is `1 / 0`.
fn light_on_pixel(json: &mut Value, x: u32, y: u32, offset: f64) {
    let Some(scene) = accepted(json) else {
        return;
    };
    let ray = scene.camera.rays(8, 8).through_pixel(x, y);
    let Some(hit) = scene.hit(&ray) else {
        return;
    };
    let index = hit.index; // the scenes mutated here have no meshes
    let point = hit.point + offset * scene.spheres[index].radius * hit.normal;
    set_vector(json, "/light/position", point.to_array());
}

/// Moves sphere `index` onto the ray of pixel (x, y) of an 8 x 8 image, `distance`
/// along it, with the given radius: a tiny sphere that a ray still meets.
fn sphere_on_pixel(
    json: &mut Value,
    index: usize,
    pixel: (u32, u32),
    distance: f64,
    radius: f64,
) {
    let Some(scene) = accepted(json) else {
        return;
    };
    let count = scene.spheres.len();
    if count == 0 {
        return;
    }
    let ray = scene.camera.rays(8, 8).through_pixel(pixel.0, pixel.1);
    let sphere = format!("/spheres/{}", index % count);
    set_vector(
        json,
        &format!("{sphere}/center"),
        ray.at(distance).to_array(),
    );
    if let (Some(node), Some(number)) = (
        json.pointer_mut(&format!("{sphere}/radius")),
        json_number(radius),
    ) {
        *node = number;
    }
}

fn set_vector(json: &mut Value, pointer: &str, vector: [f64; 3]) {
    if let Some(numbers) = vector
        .iter()
        .map(|&v| json_number(v))
        .collect::<Option<Vec<_>>>()
        && let Some(node) = json.pointer_mut(pointer)
    {
        *node = Value::Array(numbers);
    }
}

/// Puts the light on sphere `index`'s surface (then `offset` times its radius off
/// it), at the point that faces the camera.
fn light_on_surface(json: &mut Value, index: usize, offset: f64) {
    let count = json["spheres"].as_array().map_or(0, Vec::len);
    if count == 0 {
        return;
    }
    let sphere = json["spheres"][index % count].clone();
    let vector = |v: &Value| [0, 1, 2].map(|i| v[i].as_f64());
    let (
        Some([Some(cx), Some(cy), Some(cz)]),
        Some(radius),
        Some([Some(ex), Some(ey), Some(ez)]),
    ) = (
        Some(vector(&sphere["center"])),
        sphere["radius"].as_f64(),
        Some(vector(&json["camera"]["position"])),
    )
    else {
        return;
    };
    let toward = [ex - cx, ey - cy, ez - cz];
    let length = toward.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !length.is_normal() {
        return;
    }
    let reach = radius * (1.0 + offset);
    let on = [cx, cy, cz]
        .iter()
        .zip(toward)
        .map(|(c, t)| c + reach * t / length)
        .collect::<Vec<f64>>();
    if let Some(position) = on
        .iter()
        .map(|&v| json_number(v))
        .collect::<Option<Vec<_>>>()
        && let Some(Value::Object(light)) = json.get_mut("light")
    {
        light.insert("position".to_string(), Value::Array(position));
    }
}

fn json_number(value: f64) -> Option<Value> {
    serde_json::Number::from_f64(value).map(Value::Number)
}

/// Renders the scene with the stage, if it shades every material of it, and checks
/// that every pixel is finite, in the image and in each file format.
fn renders_finite<S: Stage>(stage: &S, file: &SceneFile, folder: &std::path::Path) {
    let scene = &course_tests::scene_of::<S::Scene>(file.clone());
    if !file.spheres.iter().all(|s| stage.shades(&s.material)) {
        return;
    }
    let image = render::render(stage, scene, 8, 8, 1, &Watch::default())
        .expect("render")
        .image;
    for (index, pixel) in image.pixels().iter().enumerate() {
        assert!(
            pixel.iter().all(|c| c.is_finite()),
            "{}: pixel {index} is {pixel:?} for {}",
            S::NAME,
            scene_file::describe(file)
        );
    }
    for (name, format) in [
        ("s.png", Format::Png),
        ("s.bmp", Format::Bmp),
        ("s.exr", Format::Exr),
    ] {
        let path = folder.join(name);
        let display = common::encode::Display::new(stage.channel(), file.gamma);
        output::write(&path, &image, format, display).expect("write");
        let read = image::open(&path).expect("read back");
        if format == Format::Exr {
            let linear = read.to_rgb32f();
            assert!(
                linear.as_raw().iter().all(|c| c.is_finite()),
                "{}: EXR",
                S::NAME
            );
        } else {
            assert_eq!((read.width(), read.height()), (8, 8));
        }
    }
}

fn bases() -> Vec<Value> {
    let scenes = [
        stage1_light::Stage1::default().scene().to_file(),
        stage2_spheres::Stage2::default().scene().to_file(),
        stage3_colors::Stage3::default().scene().to_file(),
        stage5_mirror::Stage5::default().scene().to_file(),
        stage6_refraction::Stage6::default().scene().to_file(),
        stage8_indirect::Stage8::default().scene().to_file(),
    ];
    scenes
        .iter()
        .map(|file| {
            serde_json::from_str(&scene_file::describe(file)).expect("JSON")
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenes_are_refused_or_render_finite(
        base in 0usize..6,
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut json = bases()[base].clone();
        for mutation in &mutations {
            apply(&mut json, mutation);
        }
        let text = json.to_string();
        if let Ok(scene) = scene_file::parse(&text) {
            let folder = tempfile::tempdir().expect("folder");
            let at = folder.path();
            renders_finite(&stage1_light::Stage1::default(), &scene, at);
            renders_finite(&stage3_colors::Stage3::default(), &scene, at);
            renders_finite(&stage4_shadows::Stage4::default(), &scene, at);
            renders_finite(&stage5_mirror::Stage5::default(), &scene, at);
            renders_finite(&stage6_refraction::Stage6::default(), &scene, at);
            renders_finite(&stage7_gamma::Stage7::default(), &scene, at);
            renders_finite(&stage8_indirect::Stage8::default(), &scene, at);
        }
    }
}

/// The mutations reach what they are meant to: a light on a surface is refused, one
/// just off it accepted, and some edge numbers get through to the render.
#[test]
fn the_mutations_hit_both_sides_of_the_limits() {
    let base = bases()[0].clone();
    let mut on = base.clone();
    light_on_surface(&mut on, 0, 0.0);
    let error = scene_file::parse(&on.to_string()).unwrap_err().0;
    assert!(
        error.contains("light.position must not lie on the surface"),
        "{error}"
    );
    let mut near = base.clone();
    light_on_surface(&mut near, 0, 2e-6);
    let scene = scene_file::parse(&near.to_string()).expect("just off the surface");
    let folder = tempfile::tempdir().expect("folder");
    renders_finite(&stage1_light::Stage1::default(), &scene, folder.path());
    let mut accepted = 0;
    for value in EDGES {
        let mut edited = base.clone();
        edited["camera"]["fov_degrees"] = json_number(value).expect("finite");
        if let Ok(scene) = scene_file::parse(&edited.to_string()) {
            renders_finite(&stage1_light::Stage1::default(), &scene, folder.path());
            accepted += 1;
        }
    }
    // 0.001, 0.5, 1, 1.0000001, 10, 100, 100.01 and 179 degrees.
    assert_eq!(accepted, 8);
}

/// The one number of the command line that enters the arithmetic, `--epsilon`, at
/// its edges: every pixel stays finite.
#[test]
fn every_accepted_epsilon_renders_finite() {
    let folder = tempfile::tempdir().expect("folder");
    let at = folder.path();
    for epsilon in [0.0, 5e-324, 1e-300, 1e-4, 1.0, 1e3, common::cli::MAX_OFFSET] {
        let shadows = stage4_shadows::Stage4 {
            epsilon,
            ..Default::default()
        };
        renders_finite(&shadows, &shadows.scene().to_file(), at);
        let mirror = stage5_mirror::Stage5 {
            epsilon,
            ..Default::default()
        };
        renders_finite(&mirror, &mirror.scene().to_file(), at);
        let glass = stage6_refraction::Stage6 {
            epsilon,
            ..Default::default()
        };
        renders_finite(&glass, &glass.scene().to_file(), at);
        let gamma = stage7_gamma::Stage7 {
            epsilon,
            ..Default::default()
        };
        renders_finite(&gamma, &gamma.scene().to_file(), at);
        let indirect = stage8_indirect::Stage8 {
            epsilon,
            samples: 4,
            ..stage8_indirect::Stage8::default()
        };
        renders_finite(&indirect, &indirect.scene().to_file(), at);
    }
}
