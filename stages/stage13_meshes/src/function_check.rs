//! `stage13_meshes --check-functions N`: the course's check of the chapter's
//! deterministic functions, run by the stage's own binary (so that `cargo learn
//! check` calls the learner's): N seeded triangles, rays, points of patches and
//! hits, a few OBJ files, and the teapot's vertices. Each function's inputs are made
//! here, with the book's formulas where they need one (the hit a ray makes), so that a
//! case checks its own function alone. Not part of the listings: the tool's.

use crate::Surface;
use crate::mesh::Mesh;
use crate::teapot::{patch_point, patches, tessellate};
use crate::triangle::{TriangleHit, intersect};
use crate::triangle_mesh::smooth_normals;
use crate::{Hit, Scene};
use common::cases::{
    self, Case, number, optional, pair, point, shown, stream, unit, vector,
};
use common::scene_file::Model;
use common::{DVec3, Material, Ray};

use crate::{above, leaves};

/// The book's ray and triangle test, written out here so that the cases of the
/// functions built on it do not depend on the learner's.
fn meets(ray: &Ray, [p0, p1, p2]: [DVec3; 3]) -> Option<TriangleHit> {
    let (e1, e2) = (p1 - p0, p2 - p0);
    let p = ray.direction.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 {
        return None;
    }
    let s = ray.origin - p0;
    let b1 = s.dot(p) / det;
    let q = s.cross(e1);
    let b2 = ray.direction.dot(q) / det;
    let t = e2.dot(q) / det;
    (b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0 && t > 0.0).then_some(TriangleHit {
        t,
        b1,
        b2,
    })
}

fn triangle_hit(hit: &TriangleHit) -> String {
    format!(
        "t {} b1 {} b2 {}",
        number(hit.t),
        number(hit.b1),
        number(hit.b2)
    )
}

/// A triangle and a ray aimed within 1.5 times its size of its centre.
fn triangle_and_ray(k: u32) -> ([DVec3; 3], Ray) {
    let mut rng = stream(1301, k);
    let centre = point(&mut rng, DVec3::ZERO, 20.0);
    let size = 0.1 + 10.0 * rng.uniform();
    let corners = [0, 1, 2].map(|_| centre + unit(&mut rng) * size);
    let origin = centre + unit(&mut rng) * size * (1.5 + 20.0 * rng.uniform());
    let target = centre + unit(&mut rng) * size * 1.5 * rng.uniform();
    (corners, Ray::new(origin, (target - origin).normalize()))
}

/// The icosphere of two subdivisions, radius 10, at the origin: a mesh of the
/// tool's, not built by the learner's code.
fn ball() -> Mesh {
    let grey = Material::Diffuse {
        albedo: DVec3::splat(0.8),
    };
    Mesh::new(
        "ball",
        Model::Icosphere { subdivisions: 2 },
        10.0,
        DVec3::ZERO,
        grey,
    )
    .unwrap_or_else(|e| panic!("the checks' icosphere: {e}"))
}

/// The OBJ files of the cases: a quad, a triangle with normals and texture
/// coordinates, negative indices, and three with mistakes.
const OBJ_FILES: [&str; 6] = [
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
    "v 0 0 0\nv 2 0 0\nv 0 2 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 2\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1/1 2/2/2 3/3/3\n",
    "v 0 0 0\nv 0 0 1\nv 0 1 0\nf -3 -2 -1\n",
    "v 0 0 0\nv 1 0 0\nf 1 2 3\n",
    "v 0 0 zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
];

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for (k, text) in OBJ_FILES.iter().enumerate() {
        all.push(Case::of("read", format!("OBJ file {k}: {text:?}"), || {
            match crate::obj::read(text, "case.obj") {
                // An error's wording is the learner's own: only that there is one.
                Err(_) => "an error".to_string(),
                Ok(mesh) => {
                    let corners: Vec<String> = mesh
                        .triangles
                        .iter()
                        .flatten()
                        .map(u32::to_string)
                        .collect();
                    let mut words =
                        vec![format!("triangles {}", corners.join(" "))];
                    words.extend(mesh.positions.iter().map(|&p| vector(p)));
                    words.extend(mesh.normals.iter().map(|&n| vector(n)));
                    words.extend(mesh.uvs.iter().map(|&t| pair(t)));
                    words.join(" ")
                }
            }
        }));
    }
    for k in 0..count {
        let (corners, ray) = triangle_and_ray(k);
        all.push(Case::of(
            "intersect",
            format!(
                "{} and the triangle {}, {}, {}",
                cases::ray_inputs(&ray),
                shown(corners[0]),
                shown(corners[1]),
                shown(corners[2])
            ),
            || optional(intersect(&ray, corners), |hit| triangle_hit(&hit)),
        ));
    }
    let ball = ball();
    let mesh = &ball.triangles;
    let spheres = common::Scene::new(
        common::Camera::course(),
        common::PointLight::new(DVec3::new(0.0, 30.0, 0.0), 1e4),
        Vec::new(),
    );
    let scene = Scene {
        earlier: stage9_antialiasing::Scene {
            earlier: spheres.into(),
            filter: common::Filter::Centre,
        },
        meshes: vec![ball.clone()],
    };
    for k in 0..count {
        let mut rng = stream(1302, k);
        let origin = if k.is_multiple_of(4) {
            unit(&mut rng) * 9.0 * rng.uniform() // inside the ball
        } else {
            unit(&mut rng) * (12.0 + 30.0 * rng.uniform())
        };
        let target = unit(&mut rng) * 12.0 * rng.uniform();
        let ray = Ray::new(origin, (target - origin).normalize());
        let t_max = if k.is_multiple_of(3) {
            15.0
        } else {
            f64::INFINITY
        };
        let inputs = format!(
            "{} and an icosphere of 320 triangles, radius 10",
            cases::ray_inputs(&ray)
        );
        all.push(Case::of(
            "TriangleMesh::closest",
            format!("{inputs}, closer than {t_max}"),
            || {
                optional(mesh.closest(&ray, t_max), |(index, hit)| {
                    format!("triangle {index} {}", triangle_hit(&hit))
                })
            },
        ));
        // The book's closest triangle, found here, for the cases that take a hit.
        let found = (0..mesh.triangles.len())
            .filter_map(|i| meets(&ray, mesh.corners(i)).map(|hit| (i, hit)))
            .fold(
                None,
                |best: Option<(usize, TriangleHit)>, (i, hit)| match best {
                    Some((_, b)) if b.t <= hit.t => best,
                    _ => Some((i, hit)),
                },
            );
        // A sphere's hit before or beyond the mesh, or none.
        let before = if k.is_multiple_of(2) {
            None
        } else {
            Some(20.0 * rng.uniform())
        };
        let sphere_hit = before.map(|t| {
            Hit::of_sphere(common::Hit {
                t,
                point: ray.at(t),
                normal: -ray.direction,
                outside: true,
                material: &ball.material,
                name: "a sphere",
                index: 0,
            })
        });
        all.push(Case::of(
            "Scene::closer_mesh_hit",
            format!("{inputs}, a sphere's hit at {before:?}"),
            || {
                optional(scene.closer_mesh_hit(&ray, sphere_hit), |hit| {
                    cases::hit(&hit)
                })
            },
        ));
        let Some((index, at)) = found else {
            continue;
        };
        all.push(Case::of(
            "TriangleMesh::normal_at",
            format!(
                "triangle {index} of the icosphere at b1 = {}, b2 = {}",
                at.b1, at.b2
            ),
            || vector(mesh.normal_at(index, at.b1, at.b2)),
        ));
        all.push(Case::of(
            "Hit::on_triangle",
            format!("{inputs}, triangle {index} at {}", triangle_hit(&at)),
            || {
                let hit = Hit::on_triangle(&ray, at, 0, index, &ball);
                format!(
                    "{} geometric {}",
                    cases::hit(&hit),
                    vector(hit.geometric_normal)
                )
            },
        ));
        // A hit whose smooth normal leans from its plane's, and a direction leaving it.
        let geometric = unit(&mut rng);
        let smooth = (geometric + 0.5 * unit(&mut rng)).normalize_or(geometric);
        let hit = Hit {
            earlier: common::Hit {
                t: at.t,
                point: ray.at(at.t),
                normal: smooth,
                outside: true,
                material: &ball.material,
                name: "ball",
                index: 0,
            },
            geometric_normal: geometric,
            surface: Surface::Triangle {
                mesh: 0,
                index,
                b1: at.b1,
                b2: at.b2,
            },
        };
        let epsilon = 1e-4;
        let words = format!(
            "a hit at {} with the normal {} and the plane's normal {}",
            shown(hit.point),
            shown(smooth),
            shown(geometric)
        );
        all.push(Case::of(
            "above",
            format!("{words}, epsilon {epsilon}"),
            || vector(above(&hit, epsilon)),
        ));
        let direction = unit(&mut rng);
        let back = k % 2 == 1;
        all.push(Case::of(
            "leaves",
            format!(
                "{words}, the direction {}, going {}",
                shown(direction),
                if back {
                    "back (a bounce)"
                } else {
                    "through (a refraction)"
                }
            ),
            || leaves(&hit, direction, back).to_string(),
        ));
    }
    let teapot = patches();
    for k in 0..count {
        let mut rng = stream(1303, k);
        let index = (k as usize) % teapot.len();
        let (u, v) = (rng.uniform(), rng.uniform());
        all.push(Case::of(
            "patch_point",
            format!("patch {index} of the teapot at u = {u}, v = {v}"),
            || {
                let (p, du, dv) = patch_point(&teapot[index], u, v);
                format!("{} {} {}", vector(p), vector(du), vector(dv))
            },
        ));
    }
    // The teapot's mesh by what does not depend on the order its vertices and
    // triangles are made in: their counts, the vertices' centroid and mean normal
    // and texture coordinates, the surface's area, and the volume its triangles'
    // winding encloses (negative if they face inwards).
    for steps in [1, 2, 3, 4, 6] {
        all.push(Case::of(
            "tessellate",
            format!("the teapot cut into {steps} x {steps} squares per patch: counts, centroid, mean normal, mean uv, area, signed volume"),
            move || {
                let mesh = tessellate(steps);
                let count = mesh.positions.len().max(1) as f64;
                let sum = |values: &[DVec3]| values.iter().fold(DVec3::ZERO, |a, &b| a + b);
                let uv = mesh.uvs.iter().fold(common::glam::DVec2::ZERO, |a, &b| a + b);
                let (mut area, mut volume) = (0.0, 0.0);
                for index in 0..mesh.triangles.len() {
                    let [p0, p1, p2] = mesh.corners(index);
                    area += 0.5 * (p1 - p0).cross(p2 - p0).length();
                    volume += p0.dot(p1.cross(p2)) / 6.0;
                }
                format!(
                    "vertices {} triangles {} centroid {} normal {} uv {} area {} volume {}",
                    mesh.positions.len(),
                    mesh.triangles.len(),
                    vector(sum(&mesh.positions) / count),
                    vector(sum(&mesh.normals) / count),
                    pair(uv / count),
                    number(area),
                    number(volume)
                )
            },
        ));
    }
    // Smooth normals of the icosphere's corners, and of a random small mesh.
    for k in 0..count.min(200) {
        let mut rng = stream(1304, k);
        let positions: Vec<DVec3> =
            (0..6).map(|_| point(&mut rng, DVec3::ZERO, 5.0)).collect();
        let triangles: Vec<[u32; 3]> =
            vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [1, 5, 2], [3, 2, 5]];
        all.push(Case::of(
            "smooth_normals",
            format!("the corners {positions:?} and the triangles {triangles:?}"),
            || {
                smooth_normals(&positions, &triangles)
                    .into_iter()
                    .map(vector)
                    .collect::<Vec<_>>()
                    .join(" ")
            },
        ));
    }
    all
}
