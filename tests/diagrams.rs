//! The book's diagrams against the code: each committed SVG is what the code draws
//! now, is well-formed, and shows what it claims (the reflected angle equals the
//! incident one, the refracted ray obeys Snell, the path's hits lie on their
//! spheres, ...), measured on the drawing itself.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use common::glam::{DVec2, DVec3};
use common::random::PixelRng;
use figures::diagrams::{self, DIAGRAMS};

fn folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../book/src/figures")
        .join(diagrams::FOLDER)
}

fn drawn(file: &str) -> String {
    let diagram = DIAGRAMS
        .iter()
        .find(|d| d.file == file)
        .unwrap_or_else(|| panic!("no diagram {file}"));
    (diagram.draw)()
}

#[test]
fn every_committed_diagram_is_what_the_code_draws() {
    let mut stale = Vec::new();
    for diagram in &DIAGRAMS {
        let committed = std::fs::read_to_string(folder().join(diagram.file))
            .unwrap_or_default();
        if committed != (diagram.draw)() {
            stale.push(diagram.file);
        }
    }
    assert!(
        stale.is_empty(),
        "{stale:?} differ from what the code draws: make them again with \
         `cargo run -p figures -- --book --diagrams-only`"
    );
}

#[test]
fn the_folder_holds_the_diagrams_and_nothing_else() {
    let mut files: Vec<String> = std::fs::read_dir(folder())
        .expect("book/src/figures/diagrams")
        .map(|entry| {
            entry
                .expect("entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    files.sort();
    let mut expected: Vec<String> =
        DIAGRAMS.iter().map(|d| d.file.to_string()).collect();
    expected.sort();
    assert_eq!(files, expected);
}

#[test]
fn the_diagrams_are_deterministic() {
    for diagram in &DIAGRAMS {
        assert_eq!((diagram.draw)(), (diagram.draw)(), "{}", diagram.file);
    }
}

/// Checks that every tag is closed in order, and returns the number of elements.
fn balanced(svg: &str) -> Result<usize, String> {
    let mut open: Vec<&str> = Vec::new();
    let mut count = 0;
    let mut rest = svg;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').ok_or("a tag is not closed")? + start;
        let tag = &rest[start + 1..end];
        if let Some(name) = tag.strip_prefix('/') {
            match open.pop() {
                Some(opened) if opened == name => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
        } else {
            count += 1;
            let name = tag.split_whitespace().next().ok_or("an empty tag")?;
            if !tag.ends_with('/') {
                open.push(name);
            }
        }
        rest = &rest[end + 1..];
    }
    if open.is_empty() {
        Ok(count)
    } else {
        Err(format!("{open:?} never closed"))
    }
}

#[test]
fn every_diagram_is_a_well_formed_svg_that_scales() {
    for diagram in &DIAGRAMS {
        let svg = (diagram.draw)();
        let name = diagram.file;
        assert!(
            svg.starts_with(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "
            ),
            "{name}"
        );
        assert!(svg.ends_with("</svg>\n"), "{name}");
        assert!(svg.contains("font-family=\"sans-serif\""), "{name}");
        assert!(
            svg.contains("<title>"),
            "{name} has a title for screen readers"
        );
        for bad in ["NaN", "inf"] {
            assert!(!svg.contains(bad), "{name} contains {bad}");
        }
        let elements = balanced(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(elements > 10, "{name} has {elements} elements");
        let chapters = figures::stages::STAGES.len() as u32;
        assert!(
            diagram.chapter >= 1 && diagram.chapter <= chapters,
            "{name}"
        );
    }
    // Every chapter has at least one: one per stage of the course's list.
    for chapter in 1..=figures::stages::STAGES.len() as u32 {
        assert!(
            DIAGRAMS.iter().any(|d| d.chapter == chapter),
            "chapter {chapter} has no diagram"
        );
    }
}

// Reading the drawings back.

/// The attributes of the element of this id.
fn element(svg: &str, id: &str) -> HashMap<String, String> {
    let key = format!(" id=\"{id}\"");
    let at = svg.find(&key).unwrap_or_else(|| panic!("no element {id}"));
    let start = svg[..at].rfind('<').expect("tag start");
    let end = svg[at..].find('>').expect("tag end") + at;
    let tag = &svg[start + 1..end];
    let mut attributes = HashMap::new();
    let mut rest = tag;
    while let Some(eq) = rest.find("=\"") {
        let name = rest[..eq]
            .split_whitespace()
            .last()
            .unwrap_or_default()
            .to_string();
        let value_end = rest[eq + 2..].find('"').expect("closing quote") + eq + 2;
        attributes.insert(name, rest[eq + 2..value_end].to_string());
        rest = &rest[value_end + 1..];
    }
    attributes
}

fn number(attributes: &HashMap<String, String>, name: &str) -> f64 {
    attributes[name].parse().expect("a number")
}

/// A line's two ends.
fn line(svg: &str, id: &str) -> (DVec2, DVec2) {
    let a = element(svg, id);
    (
        DVec2::new(number(&a, "x1"), number(&a, "y1")),
        DVec2::new(number(&a, "x2"), number(&a, "y2")),
    )
}

/// A line's direction, a unit vector on the page (y down).
fn direction(svg: &str, id: &str) -> DVec2 {
    let (a, b) = line(svg, id);
    (b - a).normalize()
}

/// A circle's centre and radius.
fn circle(svg: &str, id: &str) -> (DVec2, f64) {
    let a = element(svg, id);
    (
        DVec2::new(number(&a, "cx"), number(&a, "cy")),
        number(&a, "r"),
    )
}

/// A polygon's or polyline's points.
fn points(svg: &str, id: &str) -> Vec<DVec2> {
    element(svg, id)["points"]
        .split_whitespace()
        .map(|pair| {
            let (x, y) = pair.split_once(',').expect("x,y");
            DVec2::new(x.parse().expect("x"), y.parse().expect("y"))
        })
        .collect()
}

/// Distance from `p` to the line through `a` and `b`.
fn off_line(p: DVec2, (a, b): (DVec2, DVec2)) -> f64 {
    (p - a).perp_dot((b - a).normalize()).abs()
}

fn degrees_between(a: DVec2, b: DVec2) -> f64 {
    a.angle_to(b).abs().to_degrees()
}

// What each diagram shows.

#[test]
fn the_camera_ray_passes_through_the_centre_of_its_pixel() {
    let svg = drawn("camera-grid.svg");
    let cell = points(&svg, "pixel");
    assert_eq!(cell.len(), 4);
    let centre = cell.iter().sum::<DVec2>() / 4.0;
    let distance = off_line(centre, line(&svg, "ray"));
    assert!(
        distance < 0.05,
        "the ray passes {distance} from the pixel's centre"
    );
}

#[test]
fn the_edges_of_the_field_of_view_are_half_of_it_off_the_axis() {
    let svg = drawn("camera-fov.svg");
    let half = common::Camera::course().fov_degrees / 2.0;
    let axis = direction(&svg, "axis");
    for edge in ["edge-left", "edge-right"] {
        let angle = degrees_between(axis, direction(&svg, edge));
        assert!((angle - half).abs() < 0.05, "{edge}: {angle} degrees");
    }
}

#[test]
fn both_roots_lie_on_the_sphere_and_on_the_ray() {
    use figures::diagrams::ray_sphere::{roots, setup};
    let (sphere, [hit, miss]) = setup();
    let (t1, t2) = roots(&sphere, &hit).expect("the first ray hits");
    assert_eq!(
        sphere.intersect(&hit),
        Some(t1),
        "the hit is the smaller root"
    );
    assert!(t1 < t2);
    assert_eq!(roots(&sphere, &miss), None);
    assert_eq!(sphere.intersect(&miss), None);

    let svg = drawn("ray-sphere.svg");
    let (centre, radius) = circle(&svg, "sphere");
    for root in ["t1", "t2"] {
        let (p, _) = circle(&svg, root);
        let from_centre = (p - centre).length();
        assert!(
            (from_centre - radius).abs() < 0.02,
            "{root} is {from_centre} from the centre"
        );
        assert!(
            off_line(p, line(&svg, "ray")) < 0.02,
            "{root} is off the ray"
        );
    }
}

#[test]
fn the_normal_leaves_the_surface_along_the_radius() {
    let g = figures::diagrams::normal::geometry();
    assert!((g.normal.length() - 1.0).abs() < 1e-12);
    assert!(((g.point - g.sphere.center).length() - g.sphere.radius).abs() < 1e-12);

    let svg = drawn("normal.svg");
    let (centre, radius) = circle(&svg, "sphere");
    let (start, _) = line(&svg, "normal");
    assert!(
        ((start - centre).length() - radius).abs() < 0.02,
        "N starts on the surface"
    );
    let radial = (start - centre).normalize();
    let angle = degrees_between(radial, direction(&svg, "normal"));
    assert!(angle < 0.05, "N is {angle} degrees off the radius");
    let lit = degrees_between(direction(&svg, "l"), direction(&svg, "normal"));
    let expected = g
        .normal
        .angle_between((g.light - g.point).normalize())
        .to_degrees();
    assert!(
        (lit - expected).abs() < 0.05,
        "θ drawn {lit}, computed {expected}"
    );
}

#[test]
fn the_closest_hit_is_drawn_on_the_centre_sphere_before_the_back_wall() {
    use figures::diagrams::room::{hits, setup};
    let (scene, ray) = setup();
    let found = hits(&scene, &ray);
    let names: Vec<&str> = found.iter().map(|(name, _)| name.as_str()).collect();
    assert_eq!(names, ["centre", "back"]);
    assert_eq!(scene.closest_hit(&ray).expect("a hit").name, "centre");

    let svg = drawn("room.svg");
    let (camera, _) = circle(&svg, "camera");
    let (centre, radius) = circle(&svg, "sphere-centre");
    let (near, _) = circle(&svg, "hit-centre");
    let (far, _) = circle(&svg, "hit-back");
    assert!(((near - centre).length() - radius).abs() < 0.02);
    assert!((near - camera).length() < (far - camera).length());
    for p in [near, far] {
        assert!(off_line(p, line(&svg, "ray")) < 0.02);
    }
}

#[test]
fn the_light_out_is_the_albedo_times_the_light_in_channel_by_channel() {
    let svg = drawn("albedo.svg");
    let height = |id: &str| {
        let p = points(&svg, id);
        let (low, high) = p
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), q| (l.min(q.y), h.max(q.y)));
        high - low
    };
    for wall in figures::diagrams::albedo::WALLS {
        let albedo = stage3_colors::albedo_of(wall);
        for (c, channel) in ["r", "g", "b"].iter().enumerate() {
            let ratio = height(&format!("out-{wall}-{channel}"))
                / height(&format!("in-{wall}-{channel}"));
            assert!(
                (ratio - albedo[c]).abs() < 1e-3,
                "{wall} {channel}: {ratio}"
            );
        }
    }
}

#[test]
fn the_acne_point_is_below_its_surface_and_the_offset_one_above() {
    let acne = figures::diagrams::shadow_acne::acne();
    assert!(
        acne.depth > 0.0 && acne.depth < 1e-12,
        "depth {}",
        acne.depth
    );
    assert!(acne.self_hit > 0.0 && acne.self_hit < 1e-12);

    let svg = drawn("shadow-acne.svg");
    let surface = |k: u32| line(&svg, &format!("surface-{k}")).0.y;
    let (p0, _) = circle(&svg, "p-0");
    assert!(p0.y > surface(0), "P is drawn below the surface");
    let (from, to) = line(&svg, "shadow-0");
    assert!(
        from.y > surface(0) && to.y <= surface(0) + 0.01,
        "the shadow ray crosses it"
    );
    let (origin, _) = circle(&svg, "origin-1");
    assert!(origin.y < surface(1), "P + εN is drawn above the surface");
    let (start, _) = line(&svg, "shadow-1");
    assert!(
        (start - origin).length() < 0.02,
        "the shadow ray leaves from P + εN"
    );
}

#[test]
fn the_reflected_ray_leaves_at_the_angle_the_incident_one_came_in() {
    let svg = drawn("reflection.svg");
    let (i, n, r) = (
        direction(&svg, "incident"),
        direction(&svg, "normal"),
        direction(&svg, "reflected"),
    );
    let (before, after) = (degrees_between(-i, n), degrees_between(r, n));
    assert!((before - after).abs() < 0.05, "{before} vs {after} degrees");
    assert!(before > 5.0, "not straight on: {before}");
    assert!(
        (-i).perp_dot(n) * r.perp_dot(n) < 0.0,
        "i and r are on either side of N"
    );
    let g = figures::diagrams::reflection::geometry();
    assert!((g.reflected.length() - 1.0).abs() < 1e-12);
}

#[test]
fn the_refracted_rays_obey_snell_and_the_steep_one_is_reflected() {
    let ior = stage6_refraction::IOR;
    let svg = drawn("refraction.svg");
    let normal = DVec2::new(0.0, 1.0); // the surfaces are horizontal
    let sin = |id: &str| direction(&svg, id).perp_dot(normal).abs();
    let entering = sin("incident") / sin("refracted");
    assert!(
        (entering - ior).abs() < 1e-3,
        "sin θ1 / sin θ2 = {entering}"
    );
    let leaving = sin("leave-out") / sin("leave-in");
    assert!((leaving - ior).abs() < 1e-3, "sin θ2 / sin θ1 = {leaving}");
    let grazing = direction(&svg, "critical-out");
    assert!(
        grazing.y.abs() < 1e-3,
        "at the critical angle the ray grazes: {grazing}"
    );
    let (tir_in, tir_out) = (direction(&svg, "tir-in"), direction(&svg, "tir-out"));
    assert!(
        tir_in.y < 0.0 && tir_out.y > 0.0,
        "the steep ray comes back down"
    );
    assert!(
        (tir_in.x - tir_out.x).abs() < 1e-3,
        "at the angle it came in"
    );
    let critical = figures::diagrams::refraction::critical_degrees();
    assert!((critical - 50.28).abs() < 0.01, "{critical}");
}

#[test]
fn the_gamma_curves_are_the_powers_of_the_code() {
    use figures::diagrams::gamma::{PLOT_CORNER, PLOT_SIDE};
    let gamma = stage7_gamma::GAMMA;
    let svg = drawn("gamma.svg");
    let value = |p: DVec2| {
        (
            (p.x - PLOT_CORNER.x) / PLOT_SIDE,
            1.0 - (p.y - PLOT_CORNER.y) / PLOT_SIDE,
        )
    };
    for (id, power) in [("encode", 1.0 / gamma), ("display", gamma)] {
        let curve = points(&svg, id);
        assert!(curve.len() > 50);
        for p in curve {
            let (v, w) = value(p);
            let expected = libm::pow(v.max(0.0), power);
            assert!(
                (w - expected).abs() < 0.01 / PLOT_SIDE * 100.0,
                "{id} at {v}: {w} vs {expected}"
            );
        }
    }
    let (written, _) = circle(&svg, "written");
    let expected = f64::from(stage7_gamma::channel(0.2, gamma)) / 255.0;
    assert!((value(written).1 - expected).abs() < 1e-4);
}

#[test]
fn both_views_show_the_same_unit_directions_above_the_surface() {
    use figures::diagrams::hemisphere::{
        COUNT, RADIUS, SIDE_ORIGIN, TOP_CENTRE, directions,
    };
    let svg = drawn("hemisphere.svg");
    for k in 0..COUNT {
        let (origin, tip) = line(&svg, &format!("side-{k}"));
        assert!((origin - SIDE_ORIGIN).length() < 0.01);
        let (dot, _) = circle(&svg, &format!("top-{k}"));
        let side = (tip - SIDE_ORIGIN) / RADIUS; // (x, -z)
        let top = (dot - TOP_CENTRE) / RADIUS; // (x, -y)
        assert!((side.x - top.x).abs() < 1e-4, "direction {k}: x differs");
        assert!(side.y <= 0.0, "direction {k} points below the surface");
        let length = (side.x * side.x + side.y * side.y + top.y * top.y).sqrt();
        assert!(
            (length - 1.0).abs() < 1e-3,
            "direction {k} has length {length}"
        );
    }
    assert!(!svg.contains(&format!("id=\"top-{COUNT}\"")));
    // And they follow the cosine law, roughly: the mean cosine is 2/3 (1/2 for
    // uniform).
    let mean = directions().iter().map(|d| d.z).sum::<f64>() / COUNT as f64;
    assert!((mean - 2.0 / 3.0).abs() < 0.05, "mean cos θ {mean}");
}

#[test]
fn the_path_is_the_one_chapter_8_traces_and_its_hits_lie_on_their_spheres() {
    use figures::diagrams::path::{PATH, path};
    let scene = stage8_indirect::scene();
    let drawn_path = path();
    let (x, y, sample) = PATH;
    let mut rng = PixelRng::new(0, x, y, sample);
    let traced = stage8_indirect::radiance(
        &scene,
        drawn_path.ray,
        &mut rng,
        stage4_shadows::EPSILON,
        false,
    );
    assert_eq!(
        drawn_path.radiance, traced,
        "the drawn path brings back what chapter 8 computes"
    );
    assert!(
        drawn_path.steps.len() >= 4,
        "{} hits",
        drawn_path.steps.len()
    );
    let mut weight = DVec3::ONE;
    for step in &drawn_path.steps {
        let sphere = scene
            .spheres
            .iter()
            .find(|s| s.name == step.name)
            .expect("a sphere of the scene");
        let off = ((step.point - sphere.center).length() - sphere.radius).abs();
        assert!(
            off < 1e-9 * sphere.radius,
            "{} is {off} off its sphere",
            step.name
        );
        assert_eq!(
            step.weight, weight,
            "the weight is the product of the albedos before"
        );
        if let Some(albedo) = step.albedo {
            weight *= albedo;
        }
    }
    let svg = drawn("path.svg");
    for k in 0..drawn_path.steps.len() {
        let (mark, _) = circle(&svg, &format!("hit-{k}"));
        let (_, end) = line(&svg, &format!("segment-{k}"));
        assert!((end - mark).length() < 40.0, "segment {k} ends at its hit");
    }
}

#[test]
fn the_pixels_paths_go_where_the_filters_put_them() {
    use figures::diagrams::pixel_filter::{CENTRES, COUNT, PIXEL, at, offsets};
    let svg = drawn("pixel-filter.svg");
    let (boxed, normal) = offsets();
    for k in 0..COUNT {
        let (dot, _) = circle(&svg, &format!("box-{k}"));
        let inside = (dot - CENTRES[1]).abs();
        assert!(
            inside.x <= PIXEL / 2.0 + 0.01 && inside.y <= PIXEL / 2.0 + 0.01,
            "box point {k} outside its pixel"
        );
        assert!((dot - at(CENTRES[1], boxed[k])).length() < 0.01);
        let (dot, _) = circle(&svg, &format!("gaussian-{k}"));
        assert!((dot - at(CENTRES[2], normal[k])).length() < 0.01);
    }
    let outside = normal
        .iter()
        .filter(|(x, y)| x.abs() > 0.5 || y.abs() > 0.5)
        .count();
    assert!(
        outside > 5,
        "the Gaussian reaches the neighbours: {outside} of {COUNT}"
    );
    let (centre, _) = circle(&svg, "centre");
    assert!((centre - CENTRES[0]).length() < 0.01);
}

#[test]
fn the_cone_touches_the_lamp_and_its_shadow_rays_end_on_the_lamp_or_the_ball() {
    use figures::diagrams::lamp_cone::{COUNT, lamp, shadow_rays};
    let svg = drawn("lamp-cone.svg");
    let (lamp_centre, lamp_radius) = circle(&svg, "lamp");
    let (ball_centre, ball_radius) = circle(&svg, "ball");
    for edge in ["edge-left", "edge-right"] {
        let distance = off_line(lamp_centre, line(&svg, edge));
        assert!(
            (distance - lamp_radius).abs() < 0.05,
            "{edge} passes {distance} from the lamp's centre"
        );
    }
    let lamp = lamp();
    let half_angle =
        libm::asin(lamp.ball.radius / lamp.ball.center.length()).to_degrees();
    let drawn_angle = degrees_between(
        direction(&svg, "edge-left"),
        direction(&svg, "edge-right"),
    );
    assert!(
        (drawn_angle - 2.0 * half_angle).abs() < 0.05,
        "{drawn_angle}"
    );
    let rays = shadow_rays();
    assert_eq!(rays.len(), COUNT);
    let blocked = rays.iter().filter(|r| r.blocked).count();
    assert!(
        blocked > 0 && blocked < COUNT,
        "{blocked} blocked: in the penumbra"
    );
    for (k, ray) in rays.iter().enumerate() {
        let (_, end) = line(&svg, &format!("ray-{k}"));
        let (centre, radius) = if ray.blocked {
            (ball_centre, ball_radius)
        } else {
            (lamp_centre, lamp_radius)
        };
        assert!(
            (end - centre).length() <= radius + 0.05,
            "ray {k} ends off its sphere"
        );
        // Seen in the plane, a direction of the cone is within the cone's edges.
        let seen = DVec2::new(ray.direction.x, ray.direction.y);
        let axis = DVec2::new(lamp.ball.center.x, lamp.ball.center.y);
        assert!(
            degrees_between(seen, axis) <= half_angle + 1e-9,
            "ray {k} outside the cone"
        );
    }
}

#[test]
fn the_lens_rays_meet_on_the_plane_in_focus_and_spread_as_predicted() {
    use figures::diagrams::thin_lens::{DEPTHS, FROM, LENS, spread};
    let svg = drawn("thin-lens.svg");
    let (focus, _) = circle(&svg, "in-focus");
    for k in 0..FROM.len() {
        let ray = line(&svg, &format!("ray-{k}"));
        assert!(
            off_line(focus, ray) < 0.05,
            "ray {k} misses the focus point"
        );
    }
    let lens = points(&svg, "lens");
    let lens_height = lens.iter().map(|p| p.y).fold(f64::MIN, f64::max)
        - lens.iter().map(|p| p.y).fold(f64::MAX, f64::min);
    let scale = lens_height / (2.0 * LENS.aperture_radius);
    for (k, z) in DEPTHS.iter().enumerate() {
        let (a, b) = line(&svg, &format!("spread-{k}"));
        let drawn_radius = (a - b).length() / 2.0 / scale;
        assert!(
            (drawn_radius - spread(*z)).abs() < 1e-3,
            "at z = {z}: {drawn_radius}"
        );
        // The same radius, in pixels, as the lens of chapter 11 computes it for an
        // image plane at depth 1: A |z - f| / (z f) times z.
        let pixels = LENS.circle_of_confusion(1.0, *z) * z;
        assert!((pixels - spread(*z)).abs() < 1e-12);
    }
}

#[test]
fn the_fresnel_curves_are_the_code_s_and_mark_brewster_and_the_critical_angle() {
    use figures::diagrams::fresnel_curve::{
        ETAS, PLOT_HEIGHT, PLOT_LEFT, PLOT_TOPS, PLOT_WIDTH,
    };
    use stage12_fresnel::{fresnel, schlick};
    let svg = drawn("fresnel.svg");
    for (k, eta) in ETAS.into_iter().enumerate() {
        let value = |p: DVec2| {
            (
                (p.x - PLOT_LEFT) / PLOT_WIDTH * 90.0,
                1.0 - (p.y - PLOT_TOPS[k]) / PLOT_HEIGHT,
            )
        };
        for (id, f) in [
            (
                "exact",
                &(|c: f64| fresnel(c, eta).unpolarised()) as &dyn Fn(f64) -> f64,
            ),
            ("schlick", &|c: f64| schlick(c, eta)),
        ] {
            let curve = points(&svg, &format!("{id}-{k}"));
            assert!(curve.len() > 300);
            for p in curve {
                let (degrees, r) = value(p);
                let expected = f(libm::cos(degrees.to_radians()));
                // Two decimals of the picture's units: 1/190 of the plot's height,
                // about.
                assert!(
                    (r - expected).abs() < 0.01,
                    "{id}-{k} at {degrees}: {r} vs {expected}"
                );
            }
        }
        let (brewster, _) = circle(&svg, &format!("brewster-{k}"));
        let (degrees, _) = value(brewster);
        let p = fresnel(libm::cos(degrees.to_radians()), eta).p;
        assert!(p < 1e-4, "R_p at the drawn Brewster angle {degrees}: {p}");
    }
    let (top, _) = line(&svg, "critical");
    let degrees = (top.x - PLOT_LEFT) / PLOT_WIDTH * 90.0;
    assert!((degrees - 50.28).abs() < 0.01, "{degrees}");
}

#[test]
fn the_slab_test_s_entry_is_the_later_entry_and_the_second_ray_misses() {
    use figures::diagrams::slab::{interval, setup};
    let (bounds, [hit, miss]) = setup();
    let inverse = |ray: &common::Ray| stage14_bvh::aabb::inverse(ray.direction);
    let (x, y) = (interval(&bounds, &hit, 0), interval(&bounds, &hit, 1));
    let entry = bounds
        .entry(&hit, inverse(&hit), f64::INFINITY)
        .expect("ray 1 meets the box");
    assert_eq!(entry, x.0.max(y.0));
    assert!(entry < x.1.min(y.1));
    // The point of entry is on the box's outline.
    let p = hit.at(entry);
    let on_side =
        |v: f64, a: f64, b: f64| (v - a).abs() < 1e-12 || (v - b).abs() < 1e-12;
    assert!(
        on_side(p.x, bounds.min.x, bounds.max.x)
            || on_side(p.y, bounds.min.y, bounds.max.y)
    );
    let (x, y) = (interval(&bounds, &miss, 0), interval(&bounds, &miss, 1));
    assert!(
        y.1 < x.0,
        "ray 2 leaves the y slab before it enters the x slab"
    );
    assert_eq!(bounds.entry(&miss, inverse(&miss), f64::INFINITY), None);
    let svg = drawn("slab.svg");
    assert!(svg.contains(r#"id="entry-0""#) && !svg.contains(r#"id="entry-1""#));
}

#[test]
fn the_lamp_is_met_by_the_bounce_and_by_the_mirror_s_reflection_and_the_camera_sees_p()
 {
    let s = figures::diagrams::lamp_once::setup();
    // The camera sees P past the mirror; P's shadow ray and bounce reach the lamp.
    let to_point = common::Ray::new(s.camera, (s.point - s.camera).normalize());
    assert_eq!(s.mirror.intersect(&to_point), None, "the mirror hides P");
    assert!(s.lamp.intersect(&s.bounce).is_some() && s.bounce.direction.y > 0.0);
    let to_lamp = common::Ray::new(s.point, (s.aimed - s.point).normalize());
    assert!(s.mirror.intersect(&to_lamp).is_none());
    // The mirror's ray is the code's reflection of the camera's, and meets the lamp.
    let t = s
        .mirror
        .intersect(&s.to_mirror)
        .expect("the camera's ray meets the mirror");
    let at = s.to_mirror.at(t);
    assert_eq!(s.reflected.origin, at);
    let reflected =
        stage5_mirror::reflect(s.to_mirror.direction, s.mirror.normal(at));
    assert_eq!(s.reflected.direction, reflected);
    assert!(s.lamp.intersect(&s.reflected).is_some());
    let svg = drawn("lamp-once.svg");
    for id in ["lamp", "mirror", "shadow", "bounce", "reflected"] {
        assert!(svg.contains(&format!(r#"id="{id}""#)), "{id}");
    }
}

#[test]
fn the_convergence_plot_is_drawn_from_its_measurements() {
    let figures = folder().join("..");
    let text = std::fs::read_to_string(figures.join("convergence.json"))
        .expect("book/src/figures/convergence.json");
    let measured: figures::convergence::Convergence =
        serde_json::from_str(&text).expect("convergence.json");
    let committed = std::fs::read_to_string(figures.join("convergence.svg"))
        .expect("book/src/figures/convergence.svg");
    assert_eq!(
        committed,
        figures::convergence::plot_svg(&measured),
        "convergence.svg is not what its measurements draw: make it again with \
         `cargo run -p figures -- --book --diagrams-only`"
    );
    // Every tick is labelled, on both axes, in text a reader can see.
    for label in ["1", "10", "1000", "0.001", "0.01", "0.1"] {
        assert!(
            committed.contains(&format!(">{label}</text>")),
            "no tick labelled {label}"
        );
    }
    assert!(!committed.contains("font-size=\"9"), "text below 12 px");
}

#[test]
fn the_penumbra_is_where_chapter_10s_shadow_rays_are_partly_stopped() {
    use common::{Material, PointLight, Ray, Sphere};
    use figures::diagrams::penumbra::{BALL, LAMP, ends, hidden, point_edges};
    use stage10_area_light::{Cone, Lamp};
    let svg = drawn("penumbra.svg");
    let (lamp_centre, lamp_radius) = circle(&svg, "lamp");
    let (ball_centre, ball_radius) = circle(&svg, "ball");
    // Each drawn edge touches both circles.
    for k in 0..4 {
        let edge = line(&svg, &format!("edge-{k}"));
        for (centre, radius, what) in [
            (lamp_centre, lamp_radius, "lamp"),
            (ball_centre, ball_radius, "ball"),
        ] {
            let distance = off_line(centre, edge);
            assert!(
                (distance - radius).abs() < 0.05,
                "edge-{k} passes {distance} from the {what}'s centre, radius {radius}"
            );
        }
    }
    let [a, b, c, d] = ends();
    assert!(a < b && b < c && c < d, "{a} {b} {c} {d}");
    // The point light's hard edges lie inside the penumbras, one on each side.
    let [p, q] = point_edges();
    let (p, q) = (p.min(q), p.max(q));
    assert!(a < p && p < b, "{p} not in the first penumbra ({a}, {b})");
    assert!(c < q && q < d, "{q} not in the second penumbra ({c}, {d})");
    // The chapter's own sampler, in 3-D: from the floor's points in the drawing's
    // plane, the share of shadow rays the ball stops is what the drawing says.
    let light = PointLight {
        position: DVec3::new(LAMP.0.x, LAMP.0.y, 0.0),
        power: 1.0,
        radius: LAMP.1,
    };
    let lamp = Lamp::of(&light).expect("a lamp");
    let grey = Material::Diffuse {
        albedo: DVec3::splat(0.5),
    };
    let ball =
        Sphere::new("ball", DVec3::new(BALL.0.x, BALL.0.y, 0.0), BALL.1, grey);
    let stopped = |x: f64| {
        let p = DVec3::new(x, 0.0, 0.0);
        let cone = Cone::towards(&lamp, p).expect("outside the lamp");
        let mut rng = PixelRng::new(0, 0, 0, 0);
        let draws = 4000;
        let blocked = (0..draws)
            .filter(|_| {
                let (direction, distance) = cone.sample(&mut rng);
                matches!(ball.intersect(&Ray::new(p, direction)), Some(t) if t < distance)
            })
            .count();
        blocked as f64 / f64::from(draws)
    };
    for (x, region) in [
        (0.5 * (b + c), "umbra"),
        (0.5 * (a + b), "first penumbra"),
        (0.5 * (c + d), "second penumbra"),
        (d + 5.0, "lit floor"),
        (a - 5.0, "lit floor under the ball"),
    ] {
        let share = stopped(x);
        let drawn = hidden(x);
        match region {
            "umbra" => {
                assert!(share == 1.0 && drawn == 1.0, "{region}: {share} {drawn}")
            }
            r if r.starts_with("lit") => {
                assert!(share == 0.0 && drawn == 0.0, "{region}: {share} {drawn}")
            }
            _ => assert!(
                share > 0.02 && share < 0.98 && drawn > 0.0 && drawn < 1.0,
                "{region}: {share} of the shadow rays stopped, {drawn} drawn hidden"
            ),
        }
    }
}
