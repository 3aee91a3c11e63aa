//! The scene of chapter 2: the centre sphere in a room of six huge spheres.

use common::{DVec3, Material, PointLight, Sphere};

use crate::Scene;

/// The light's power, lower than chapter 1's: the white floor comes close to the
/// light.
pub const POWER: f64 = 3.0e4;

// ANCHOR: room
/// The six walls of the room, white. Each is a sphere of radius 940 (990 for the
/// floor) whose centre is 1000 away from the middle of the room, so its surface
/// passes 60 units from the middle (10 below it for the floor, where the centre
/// sphere rests).
pub fn room() -> Vec<Sphere> {
    let white = Material::Diffuse { albedo: DVec3::ONE };
    vec![
        Sphere::new("left", DVec3::new(-1000.0, 0.0, 0.0), 940.0, white),
        Sphere::new("right", DVec3::new(1000.0, 0.0, 0.0), 940.0, white),
        Sphere::new("back", DVec3::new(0.0, 0.0, -1000.0), 940.0, white),
        Sphere::new("behind", DVec3::new(0.0, 0.0, 1000.0), 940.0, white),
        Sphere::new("ceiling", DVec3::new(0.0, 1000.0, 0.0), 940.0, white),
        Sphere::new("floor", DVec3::new(0.0, -1000.0, 0.0), 990.0, white),
    ]
}
// ANCHOR_END: room

// ANCHOR: scene
/// Chapter 1's sphere and light, inside the room.
pub fn scene() -> Scene {
    let alone = stage1_light::scene();
    let mut spheres = Vec::from(alone.spheres);
    spheres.extend(room());
    let earlier = common::Scene {
        spheres: spheres.into(),
        light: PointLight {
            power: POWER,
            ..alone.light
        },
        ..alone
    };
    Scene { earlier }
}
// ANCHOR_END: scene

#[cfg(test)]
mod tests {
    use super::*;
    use common::Ray;

    #[test]
    fn every_ray_from_inside_the_room_hits_a_wall() {
        let scene = scene();
        let origin = DVec3::new(0.0, 0.0, 30.0);
        let directions = [
            DVec3::X,
            DVec3::NEG_X,
            DVec3::Y,
            DVec3::NEG_Y,
            DVec3::Z,
            DVec3::NEG_Z,
        ];
        for direction in directions {
            let hit = scene.hit(&Ray::new(origin, direction));
            assert!(hit.is_some(), "{direction}");
        }
    }

    #[test]
    fn the_centre_sphere_rests_on_the_floor() {
        let scene = scene();
        let find =
            |name: &str| scene.spheres.iter().find(|s| s.name == name).unwrap();
        let (centre, floor) = (find("centre"), find("floor"));
        assert_eq!(
            floor.center.y + floor.radius,
            centre.center.y - centre.radius
        );
        assert_eq!(
            (floor.center.x, floor.center.z),
            (centre.center.x, centre.center.z)
        );
    }
}
