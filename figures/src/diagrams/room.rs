//! Chapter 2: the room of huge spheres seen from above (the section at the camera's
//! height, y = 0), the camera's field of view, and one camera ray that meets two
//! spheres: each sphere's `intersect` gives a distance, and the closest wins
//! (`Scene::hit`).

use common::Ray;
use common::glam::{DVec2, DVec3};
use stage2_spheres::Scene;

use super::style::{
    BLUE, INK, LABEL, NOTE, OUTLINE, RAY, RED, SPHERE_FILL, WALL_FILL, WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The room from above: four of its six walls are caps of huge spheres; a ray meets the centre sphere and the back wall, and the closest hit wins";

/// The image size whose pixels give the rays.
pub const IMAGE: u32 = 512;

/// The pixel whose ray is followed (row 256, the middle).
pub const PIXEL: (u32, u32) = (226, 256);

/// What each sphere's `intersect` gives for the ray: its name and distance, nearest
/// first.
pub fn hits(scene: &Scene, ray: &Ray) -> Vec<(String, f64)> {
    let mut all: Vec<(String, f64)> = scene
        .spheres
        .iter()
        .filter_map(|s| s.intersect(ray).map(|t| (s.name.clone(), t)))
        .collect();
    all.sort_by(|a, b| a.1.total_cmp(&b.1));
    all
}

/// Chapter 2's scene and the ray through [`PIXEL`].
pub fn setup() -> (Scene, Ray) {
    let scene = stage2_spheres::scene();
    let ray = scene
        .camera
        .rays(IMAGE, IMAGE)
        .through_pixel(PIXEL.0, PIXEL.1);
    (scene, ray)
}

/// From above: x to the right, -z up the page.
fn top(p: DVec3) -> DVec2 {
    DVec2::new(p.x, -p.z)
}

/// The diagram.
pub fn draw() -> String {
    let (scene, ray) = setup();
    let (min, max) = (DVec2::new(-80.0, -84.0), DVec2::new(80.0, 78.0));
    let height = 640.0;
    let view = View::fit(min, max, DVec2::new(0.0, 0.0), DVec2::new(WIDTH, height));
    let at = |p: DVec3| view.at(top(p));
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    // The walls: the caps of the spheres that cross this section, filled on their
    // inside.
    for sphere in scene.spheres.iter().filter(|s| s.radius > 100.0) {
        let centre = top(sphere.center);
        let half_height = (sphere.radius * sphere.radius
            - sphere.center.y * sphere.center.y)
            .max(0.0);
        if half_height == 0.0 || sphere.center.y != 0.0 {
            continue; // the floor and the ceiling do not reach the camera's height
        }
        let r = half_height.sqrt();
        let towards_room = (-centre).normalize();
        let a0 = libm::atan2(towards_room.y, towards_room.x);
        let span = libm::asin(85.0 / r);
        let arc: Vec<DVec2> = (0..=48)
            .map(|k| a0 - span + 2.0 * span * f64::from(k) / 48.0)
            .map(|a| view.at(centre + r * DVec2::new(libm::cos(a), libm::sin(a))))
            .collect();
        let mut region = arc.clone();
        let outer = view.at(centre + (r - 60.0) * towards_room);
        region.push(outer + (arc[48] - arc[0]) / 2.0);
        region.push(outer - (arc[48] - arc[0]) / 2.0);
        svg.polygon(&region, WALL_FILL, None);
        svg.polyline(&arc, &OUTLINE);
        // Its name, along the wall, inside it.
        let mid = view.at(centre + (r - 9.0) * towards_room);
        let across = DVec2::new(-towards_room.y, towards_room.x);
        let turn = libm::atan2(across.y, across.x);
        let turn = if across.x < -1e-9 || (across.x.abs() < 1e-9 && across.y < 0.0)
        {
            turn + std::f64::consts::PI
        } else {
            turn
        };
        svg.text_turned(
            mid,
            turn,
            &format!(
                "{}: centre ({}, {}, {}), r = {}",
                sphere.name,
                sphere.center.x,
                sphere.center.y,
                sphere.center.z,
                sphere.radius
            ),
            &NOTE.anchor(Anchor::Middle),
        );
    }

    // The centre sphere.
    let centre_sphere = &scene.spheres[0];
    svg.id("sphere-centre").circle(
        at(centre_sphere.center),
        view.len(centre_sphere.radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    svg.text(
        at(centre_sphere.center) + DVec2::new(0.0, -50.0),
        "centre, r = 10",
        &LABEL.anchor(Anchor::Middle),
    );

    // The field of view: the rays through the image's left and right edges, to
    // their walls.
    let rays = scene.camera.rays(IMAGE, IMAGE);
    let eye = scene.camera.position;
    let mut angles = Vec::new();
    for u in [0.0, f64::from(IMAGE)] {
        let edge = rays.through(u, f64::from(IMAGE) / 2.0);
        if let Some(hit) = scene.closest_hit(&edge) {
            svg.line(at(eye), at(hit.point), &Pen::solid(INK, 1.6).dashed());
        }
        let d = top(edge.direction);
        angles.push(libm::atan2(d.y, d.x));
    }
    let radius = 70.0;
    svg.arc(at(eye), radius, angles[1], angles[0], &Pen::solid(INK, 1.6));
    svg.text(
        at(eye) + DVec2::new(56.0, -radius + 14.0),
        &format!("fov = {}°", scene.camera.fov_degrees),
        &NOTE,
    );

    // The ray, and what each sphere's intersect gives along it.
    let found = hits(&scene, &ray);
    let far = found.last().map_or(100.0, |h| h.1);
    svg.id("ray").arrow(at(eye), at(ray.at(far + 8.0)), &RAY);
    for (k, (name, t)) in found.iter().enumerate() {
        let p = at(ray.at(*t));
        let (colour, note) = if k == 0 {
            (RED, "the closest: it wins")
        } else {
            (BLUE, "further: ignored")
        };
        svg.id(&format!("hit-{name}")).dot(p, 6.0, colour);
        let below = if k == 0 { 0.0 } else { 34.0 };
        svg.text(
            p + DVec2::new(-14.0, below - 4.0),
            &format!("{name}: t = {t:.1}"),
            &LABEL.anchor(Anchor::End),
        );
        svg.text(
            p + DVec2::new(-14.0, below + 18.0),
            note,
            &NOTE.anchor(Anchor::End),
        );
    }

    // The camera.
    svg.id("camera").dot(at(eye), 6.0, INK);
    svg.text(
        at(eye) + DVec2::new(-14.0, 7.0),
        &format!("camera ({}, {}, {})", eye.x, eye.y, eye.z),
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 14.0),
        "floor (y = −10) and ceiling (y = 60): below and above this section",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
