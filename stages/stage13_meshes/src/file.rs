//! Chapter 13's scene made of a scene file: chapter 12's, and the meshes it
//! describes, their triangles made and checked. Not part of the listings: the
//! tool's.

use std::path::Path;

use common::glam::DVec3;
use common::scene_file::{LIGHT_CLEARANCE, LoadError, MAX_COORDINATE};
use common::{CourseScene, SceneFile};

use crate::mesh::Mesh;
use crate::meshes::Scene;

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &common::Scene {
        self.earlier.spheres_scene()
    }

    fn from_file(mut file: SceneFile, folder: &Path) -> Result<Self, LoadError> {
        let described = std::mem::take(&mut file.meshes);
        let light = file.light.position;
        let earlier = stage9_antialiasing::Scene::from_file(file, folder)?;
        let mut meshes = Vec::with_capacity(described.len());
        for (index, mesh) in described.iter().enumerate() {
            let named = format!("meshes[{index}]");
            let mesh = Mesh::of_file(mesh, folder).map_err(|e| e.within(&named))?;
            placed(&mesh, index, light)?;
            meshes.push(mesh);
        }
        Ok(Scene { earlier, meshes })
    }

    fn to_file(&self) -> SceneFile {
        SceneFile {
            meshes: self.meshes.iter().map(Mesh::file).collect(),
            ..self.earlier.to_file()
        }
    }
}

/// Checks that mesh `index`, once placed, stays within the scene's coordinates and
/// keeps clear of the light at `light`: on a surface the light's `1 / d^2` has no
/// value, as for spheres.
fn placed(mesh: &Mesh, index: usize, light: DVec3) -> Result<(), LoadError> {
    let (min, max) = mesh.triangles.bounds();
    let reach = min.abs().max(max.abs()).max_element();
    if reach > MAX_COORDINATE {
        return Err(LoadError::Invalid(format!(
            "meshes[{index}] reaches {reach} from the origin once placed, {} beyond the {MAX_COORDINATE:e} a coordinate may be",
            reach - MAX_COORDINATE
        )));
    }
    let clearance = LIGHT_CLEARANCE * reach.max(1.0);
    let triangles = &mesh.triangles;
    let nearest = (0..triangles.triangles.len())
        .map(|t| distance_to_triangle(light, triangles.corners(t)))
        .fold(f64::INFINITY, f64::min);
    if nearest < clearance {
        return Err(LoadError::Invalid(format!(
            "light.position must not lie on the surface of meshes[{index}] (it is {nearest:.3e} from it; the least is {clearance:.3e})"
        )));
    }
    Ok(())
}

/// The distance from `p` to the nearest point of the triangle `[a, b, c]` (Ericson,
/// Real-Time Collision Detection, 5.1.5: which region of the triangle's plane `p`
/// projects to, a corner's, an edge's or the inside).
fn distance_to_triangle(p: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return p.distance(a);
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return p.distance(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return p.distance(a + ab * (d1 / (d1 - d3)));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return p.distance(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return p.distance(a + ac * (d2 / (d2 - d6)));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return p.distance(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    }
    let total = va + vb + vc;
    if total == 0.0 {
        // No area: the nearest of its three edges' ends will do.
        return p.distance(a).min(p.distance(b)).min(p.distance(c));
    }
    p.distance(a + ab * (vb / total) + ac * (vc / total))
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::Material;
    use common::scene_file::{MeshFile, Model, describe, load};

    /// A scene of spheres with one mirror mesh read from `obj.obj` in `folder`
    /// (written with `text`), and the path its scene file is to have there.
    fn with_obj(folder: &Path, text: &str) -> (SceneFile, std::path::PathBuf) {
        std::fs::write(folder.join("obj.obj"), text).unwrap();
        let mut scene = SceneFile::of(&stage8_indirect::scene());
        scene.meshes.push(MeshFile {
            name: String::new(),
            model: Model::Obj {
                file: "obj.obj".into(),
            },
            scale: 1.0,
            turn_degrees: 0.0,
            position: DVec3::ZERO,
            material: Material::Mirror,
        });
        (scene, folder.join("scene.json"))
    }

    /// The scene of the file at `path`, as chapter 13 makes it.
    fn read(path: &Path) -> Result<Scene, LoadError> {
        let file = load(path)?;
        let folder = common::scene_file::folder_of(path);
        Scene::from_file(file, folder).map_err(|e| e.within("scene.json"))
    }

    #[test]
    fn a_model_file_is_found_beside_the_scene_file_and_its_errors_say_where() {
        let folder = tempfile::tempdir().unwrap();
        let (mut scene, path) = with_obj(folder.path(), "");
        scene.meshes[0].model = Model::Obj {
            file: "models/tri.obj".into(),
        };
        scene.light.position = DVec3::new(0.0, 50.0, 0.0);
        std::fs::write(&path, describe(&scene)).unwrap();
        let error = read(&path).unwrap_err().to_string();
        assert!(error.contains("meshes[0]: cannot read model "), "{error}");
        assert!(error.ends_with("models/tri.obj: no such file"), "{error}");
        std::fs::create_dir(folder.path().join("models")).unwrap();
        let obj = folder.path().join("models/tri.obj");
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let loaded = read(&path).unwrap();
        assert_eq!(loaded.meshes[0].triangles.triangles.len(), 1);
        assert_eq!(loaded.to_file(), scene);
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap();
        let error = read(&path).unwrap_err().to_string();
        assert!(
            error.ends_with(
                "models/tri.obj: line 4: face corner \"4\" names a position 4, and 3 are defined above it"
            ),
            "{error}"
        );
        assert!(!error.contains('\n'));
    }

    #[test]
    fn a_light_on_a_triangle_of_a_mesh_is_refused_and_one_beside_it_is_not() {
        let folder = tempfile::tempdir().unwrap();
        let (mut scene, path) =
            with_obj(folder.path(), "v -5 0 -5\nv 5 0 -5\nv 0 0 5\nf 1 2 3\n");
        for (height, refused) in
            [(0.0, true), (1e-300, true), (1e-7, true), (1e-3, false)]
        {
            scene.light.position = DVec3::new(0.5, height, 0.5);
            std::fs::write(&path, describe(&scene)).unwrap();
            let result = read(&path);
            assert_eq!(result.is_err(), refused, "{height}: {result:?}");
            if let Err(error) = result {
                assert!(
                    error.to_string().contains(
                        ": light.position must not lie on the surface of meshes[0]"
                    ),
                    "{error}"
                );
            }
        }
    }

    #[test]
    fn the_distance_to_a_triangle_is_the_least_over_its_points() {
        let corners = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(1.0, 3.0, 0.0),
        ];
        let mut rng = common::random::PixelRng::new(1, 2, 3, 4);
        for _ in 0..200 {
            let p = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 10.0
                - 3.0;
            let mut least = f64::INFINITY;
            for i in 0..=100 {
                for j in 0..=(100 - i) {
                    let (u, v) = (f64::from(i) / 100.0, f64::from(j) / 100.0);
                    let q = corners[0]
                        + u * (corners[1] - corners[0])
                        + v * (corners[2] - corners[0]);
                    least = least.min(p.distance(q));
                }
            }
            let exact = distance_to_triangle(p, corners);
            assert!(
                exact <= least + 1e-12 && least - exact < 0.05,
                "{p}: {exact} {least}"
            );
        }
    }

    #[test]
    fn a_mesh_past_the_limit_says_by_how_much() {
        let folder = tempfile::tempdir().unwrap();
        let far = "v 1000000.5 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
        let (scene, path) = with_obj(folder.path(), far);
        std::fs::write(&path, describe(&scene)).unwrap();
        let error = read(&path).unwrap_err().to_string();
        assert!(
            error.ends_with("meshes[0] reaches 1000000.5 from the origin once placed, 0.5 beyond the 1e6 a coordinate may be"),
            "{error}"
        );
    }
}
