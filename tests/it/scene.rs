//! The scene: file formats, the ellipsoid over-approximation, exact distances (checked against
//! closed forms and against sampled geometry) and collisions.

use nalgebra::{Point3, Vector3};
use shared_control::robot::{JointVector, Primitive};
use shared_control::scene::{BoxObstacle, Clearance, Obstacle, Scene};

use crate::common::{random_q, rng, setup};

#[test]
fn default_scene_is_the_papers() {
    let s = setup();
    assert_eq!(s.scene.table.map(|t| t.height), Some(0.0));
    assert_eq!(s.scene.boxes.len(), 1);
    let b = &s.scene.boxes[0];
    assert_eq!(b.center, Point3::new(0.45, 0.15, 0.15));
    assert_eq!(b.size, Vector3::new(0.20, 0.30, 0.30));
}

#[test]
fn ellipsoid_passes_through_the_box_corners() {
    let b = BoxObstacle::fixed("b", Point3::new(0.45, 0.15, 0.15), Vector3::new(0.2, 0.3, 0.3));
    let e = b.ellipsoid();
    assert!((e.semi_axes - Vector3::new(0.1, 0.15, 0.15) * 3f64.sqrt()).norm() < 1e-15);
    let h = b.half_extents();
    for corner in [Vector3::new(1.0, 1.0, 1.0), Vector3::new(-1.0, 1.0, -1.0)] {
        let p = b.center + h.component_mul(&corner);
        let level: f64 = ((p - e.center).component_div(&e.semi_axes)).norm_squared();
        assert!((level - 1.0).abs() < 1e-12);
    }
}

#[test]
fn scenes_parse_from_toml_and_json_and_bad_ones_say_what_is_wrong() {
    let toml = "[table]\nheight = -0.02\n[[box]]\nname = \"a\"\ncenter = [0.5, 0, 0.1]\nsize = [0.1, 0.1, 0.2]\n\
                [[box]]\nname = \"b\"\ncenter = [0.3, 0.4, 0.1]\nsize = [0.1, 0.2, 0.2]\n";
    let scene = Scene::parse(toml, "two.toml").expect("valid");
    assert_eq!(scene.boxes.len(), 2);
    let json =
        r#"{"table": {"height": 0.0}, "box": [{"name": "a", "center": [0.5, 0, 0.1], "size": [0.1, 0.1, 0.2]}]}"#;
    assert_eq!(Scene::parse(json, "one.json").expect("valid").boxes[0].name, "a");
    let no_table = Scene::parse("", "empty.toml").expect("an empty scene is valid");
    assert!(no_table.table.is_none() && no_table.boxes.is_empty());

    let flat = toml.replace("size = [0.1, 0.2, 0.2]", "size = [0.1, 0.0, 0.2]");
    let err = Scene::parse(&flat, "flat.toml").expect_err("zero size");
    assert!(
        err.to_string().contains("flat.toml") && err.to_string().contains("box `b`"),
        "{err}"
    );
    let err = Scene::parse("[[box]]\nname = 1\n", "typo.toml").expect_err("bad type");
    assert!(err.to_string().contains("typo.toml"), "{err}");
    let err = Scene::parse("[tabel]\nheight = 0\n", "typo.toml").expect_err("unknown key");
    assert!(err.to_string().contains("tabel"), "{err}");
}

/// Lowest point of a z-axis cylinder primitive in the world, in closed form.
fn lowest_z(world: &nalgebra::Isometry3<f64>, radius: f64, half_length: f64) -> f64 {
    let axis = world * Vector3::z();
    world.translation.z - half_length * axis.z.abs() - radius * (1.0 - axis.z * axis.z).max(0.0).sqrt()
}

#[test]
fn table_distance_equals_the_closed_form() {
    let s = setup();
    let table_only = Scene {
        table: s.scene.table,
        boxes: vec![],
    };
    let clearance = Clearance::new(&s.arm, &table_only);
    let mut rng = rng(20);
    let configurations: Vec<JointVector> = (0..300).map(|_| random_q(&s.arm, &mut rng)).collect();
    // Lowest point of every moving cylinder in every configuration, in closed form.
    let shapes: Vec<_> = s
        .arm
        .collision_shapes()
        .iter()
        .filter(|shape| !s.arm.is_mounted(shape.link))
        .collect();
    let heights: Vec<Vec<f64>> = shapes
        .iter()
        .map(|shape| {
            configurations
                .iter()
                .map(|q| match shape.primitive {
                    Primitive::Cylinder { radius, half_length } => {
                        lowest_z(&(s.arm.pose(q).link(shape.link) * shape.origin), radius, half_length)
                    }
                    other => panic!("the UR5 is made of cylinders, found {other:?}"),
                })
                .collect()
        })
        .collect();
    // Shapes that no motion lowers or raises (the shoulder housing, 29 mm above the mounting
    // surface, and the upper arm's housing about the shoulder-lift axis) are not counted.
    let invariant: Vec<bool> = heights
        .iter()
        .map(|h| {
            h.iter().fold(f64::NEG_INFINITY, |a, b| a.max(*b)) - h.iter().fold(f64::INFINITY, |a, b| a.min(*b)) < 1e-9
        })
        .collect();
    let invariant_links: Vec<&str> = shapes
        .iter()
        .zip(&invariant)
        .filter(|(_, i)| **i)
        .map(|(shape, _)| s.arm.link_name(shape.link))
        .collect();
    assert_eq!(invariant_links, vec!["shoulder_link", "upper_arm_link"]);
    for (k, q) in configurations.iter().enumerate() {
        let expected = heights
            .iter()
            .zip(&invariant)
            .filter(|(_, i)| !**i)
            .map(|(h, _)| h[k])
            .fold(f64::INFINITY, f64::min)
            .max(0.0);
        let nearest = clearance.nearest(&s.arm.pose(q)).expect("there is a table");
        assert_eq!(nearest.obstacle, Obstacle::Table);
        assert!(
            (nearest.distance - expected).abs() < 1e-6,
            "{} vs {expected}",
            nearest.distance
        );
    }
}

/// Distance from a point to an axis-aligned box (0 inside).
fn point_box_distance(p: &Point3<f64>, b: &BoxObstacle) -> f64 {
    let d = (p - b.center).abs() - b.half_extents();
    d.map(|v| v.max(0.0)).norm()
}

#[test]
fn box_distance_agrees_with_sampled_link_surfaces() {
    let s = setup();
    let boxed = Scene {
        table: None,
        boxes: s.scene.boxes.clone(),
    };
    let clearance = Clearance::new(&s.arm, &boxed);
    let mut rng = rng(21);
    let mut checked = 0;
    for _ in 0..100 {
        let q = random_q(&s.arm, &mut rng);
        let pose = s.arm.pose(&q);
        // Dense samples of every cylinder's surface: their distance to the box bounds the exact
        // distance from above, within the sampling resolution.
        let mut sampled = f64::INFINITY;
        for shape in s.arm.collision_shapes() {
            let Primitive::Cylinder { radius, half_length } = shape.primitive else {
                continue;
            };
            let world = pose.link(shape.link) * shape.origin;
            for i in 0..=40 {
                let z = -half_length + 2.0 * half_length * i as f64 / 40.0;
                for k in 0..48 {
                    let a = std::f64::consts::TAU * k as f64 / 48.0;
                    for rho in [radius, 0.0] {
                        let p = world * Point3::new(rho * a.cos(), rho * a.sin(), z);
                        sampled = sampled.min(point_box_distance(&p, &s.scene.boxes[0]));
                    }
                }
            }
        }
        let exact = clearance.min_distance(&pose);
        assert!(
            exact <= sampled + 1e-9,
            "exact {exact} above a sampled distance {sampled}"
        );
        assert!(sampled - exact < 0.012, "exact {exact} far below sampled {sampled}");
        checked += usize::from(exact > 0.0);
    }
    assert!(checked > 20, "most random configurations are clear of the box");
}

#[test]
fn home_is_clear_and_a_stretched_arm_hits_the_table() {
    let s = setup();
    let home = s.arm.pose(&s.params.episode.home);
    let nearest = s.clearance.nearest(&home).expect("obstacles");
    // The upper arm's tube is the closest: 87 mm above the table, so r_O (29) is near zero at home.
    assert!(nearest.distance > 0.08, "home is {nearest:?}");
    assert!(
        s.params
            .reward
            .reward(
                &Point3::origin(),
                &Point3::origin(),
                &JointVector::zeros(),
                nearest.distance
            )
            .r_o
            < 0.01
    );
    // At q = 0 the arm lies horizontal with the wrist below the shoulder: the table is hit.
    let flat = s.arm.pose(&JointVector::zeros());
    let hit = s.clearance.nearest(&flat).expect("obstacles");
    assert_eq!((hit.distance, hit.obstacle), (0.0, Obstacle::Table));
    // The mounted base stands on the table without counting as a collision.
    let base = s.arm.link("base_link_inertia").expect("base");
    assert!(s.arm.is_mounted(base));
    assert_ne!(s.arm.link_name(nearest.link), "base_link_inertia");
}

#[test]
fn every_box_counts() {
    let s = setup();
    let q = s.params.episode.home;
    let p = s.arm.tool_position(&q);
    // A small second box right at the flange.
    let mut scene = (*s.scene).clone();
    scene
        .boxes
        .push(BoxObstacle::fixed("at the tool", p, Vector3::new(0.02, 0.02, 0.02)));
    let clearance = Clearance::new(&s.arm, &scene);
    let hit = clearance.nearest(&s.arm.pose(&q)).expect("obstacles");
    assert_eq!((hit.distance, hit.obstacle), (0.0, Obstacle::Box(1)));
    assert_eq!(
        Clearance::new(
            &s.arm,
            &Scene {
                table: None,
                boxes: vec![]
            }
        )
        .min_distance(&s.arm.pose(&q)),
        f64::INFINITY
    );
}

#[test]
fn the_ellipsoid_model_measures_to_a_larger_obstacle() {
    use shared_control::scene::ObstacleModel;
    let s = setup();
    let boxed = Scene {
        table: None,
        boxes: s.scene.boxes.clone(),
    };
    let exact = Clearance::new(&s.arm, &boxed);
    let ellipsoid = Clearance::with_model(&s.arm, &boxed, ObstacleModel::Ellipsoid);
    let mut rng = rng(22);
    let mut strictly_closer = 0;
    for _ in 0..100 {
        let pose = s.arm.pose(&random_q(&s.arm, &mut rng));
        let (d_box, d_ellipsoid) = (exact.min_distance(&pose), ellipsoid.min_distance(&pose));
        assert!(
            d_ellipsoid <= d_box + 1e-9,
            "ellipsoid {d_ellipsoid} farther than the box it contains {d_box}"
        );
        strictly_closer += usize::from(d_ellipsoid < d_box - 0.01);
    }
    assert!(
        strictly_closer > 30,
        "the ellipsoid reaches beyond the box: {strictly_closer}"
    );
    // At home the tool is 0.2 m above the box top but inside the ellipsoid's reach.
    let home = s.arm.pose(&s.params.episode.home);
    assert!(ellipsoid.min_distance(&home) < exact.min_distance(&home) - 0.05);
}
