//! The sphere covers contain the whole moving arm: points sampled on and inside every moving
//! link's collision primitives, at random configurations, lie inside some sphere.

use nalgebra::{Point3, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use shared_control::config::{Setup, SetupFiles};
use shared_control::robot::{LinkShape, Primitive};

use crate::common::{random_q, rng};

/// Points on the surface and inside of a primitive, in its link frame.
fn sample_points(shape: &LinkShape, rng: &mut ChaCha8Rng, n: usize) -> Vec<Point3<f64>> {
    (0..n)
        .map(|k| {
            let on_surface = k % 2 == 0;
            let local = match shape.primitive {
                Primitive::Cylinder { radius, half_length } | Primitive::Capsule { radius, half_length } => {
                    let angle = rng.random_range(0.0..std::f64::consts::TAU);
                    let rho = if on_surface {
                        radius
                    } else {
                        radius * rng.random::<f64>().sqrt()
                    };
                    // A third of the surface samples go on the end caps.
                    let z = if on_surface && k % 3 == 0 {
                        if rng.random_bool(0.5) {
                            half_length
                        } else {
                            -half_length
                        }
                    } else {
                        rng.random_range(-half_length..=half_length)
                    };
                    Point3::new(rho * angle.cos(), rho * angle.sin(), z)
                }
                Primitive::Sphere { radius } => {
                    let v = Vector3::new(
                        rng.random::<f64>() - 0.5,
                        rng.random::<f64>() - 0.5,
                        rng.random::<f64>() - 0.5,
                    )
                    .normalize();
                    Point3::from(
                        v * if on_surface {
                            radius
                        } else {
                            radius * rng.random::<f64>()
                        },
                    )
                }
                Primitive::Box { half_extents } => Point3::from(half_extents.map(|h| rng.random_range(-h..=h))),
            };
            shape.origin * local
        })
        .collect()
}

/// The largest amount by which a sampled point lies outside every sphere (≤ 0 when covered).
fn worst_uncovered(setup: &Setup, seed: u64) -> (f64, String) {
    let arm = &setup.arm;
    let mut rng = rng(seed);
    let mut worst = (f64::NEG_INFINITY, String::new());
    for _ in 0..60 {
        let q = random_q(arm, &mut rng);
        let pose = arm.pose(&q);
        let spheres: Vec<_> = setup.cover.world_spheres(&pose).collect();
        for shape in arm.collision_shapes().iter().filter(|s| !arm.is_mounted(s.link)) {
            for p in sample_points(shape, &mut rng, 400) {
                let world = pose.link(shape.link) * p;
                let gap = spheres
                    .iter()
                    .map(|(c, r)| (world - c).norm() - r)
                    .fold(f64::INFINITY, f64::min);
                if gap > worst.0 {
                    worst = (gap, format!("{} point {p}", arm.link_name(shape.link)));
                }
            }
        }
    }
    worst
}

fn with_cover(name: &str) -> Setup {
    Setup::load(&SetupFiles {
        cover: Some(name.to_owned()),
        ..SetupFiles::default()
    })
    .expect("cover loads")
}

#[test]
fn paper_cover_has_seven_spheres_that_contain_the_moving_arm() {
    let setup = with_cover("paper");
    assert_eq!(setup.cover.spheres().len(), 7);
    let (gap, at) = worst_uncovered(&setup, 10);
    assert!(gap <= 1e-9, "{at} lies {:.1} mm outside every sphere", gap * 1e3);
}

#[test]
fn fine_cover_has_23_spheres_that_contain_the_moving_arm() {
    let setup = with_cover("fine");
    assert_eq!(setup.cover.spheres().len(), 23);
    let (gap, at) = worst_uncovered(&setup, 11);
    assert!(gap <= 1e-9, "{at} lies {:.1} mm outside every sphere", gap * 1e3);
}

#[test]
fn the_fine_cover_is_tighter() {
    let volume = |s: &Setup| s.cover.spheres().iter().map(|s| s.radius.powi(3)).sum::<f64>();
    assert!(volume(&with_cover("fine")) < 0.6 * volume(&with_cover("paper")));
}

#[test]
fn a_cover_naming_an_unknown_link_is_refused() {
    let setup = crate::common::setup();
    let text = "name = \"x\"\n[[sphere]]\nlink = \"elbow\"\ncenter = [0, 0, 0]\nradius = 0.1\n";
    let err = shared_control::robot::SphereCover::from_toml(text, &setup.arm).expect_err("unknown link");
    assert!(err.to_string().contains("elbow"), "{err}");
    let text = "name = \"x\"\n[[sphere]]\nlink = \"forearm_link\"\ncenter = [0, 0, 0]\nradius = -0.1\n";
    assert!(shared_control::robot::SphereCover::from_toml(text, &setup.arm).is_err());
}
