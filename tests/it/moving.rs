//! Moving obstacles (issue 20): scripted paths and velocities in scene files, the scene at each
//! tick in the loop (what the controller observes, what d_O is measured to), the operator's drag,
//! the scene features of the learned policy, and the MPC and the shield against boxes that cross
//! the arm's path.

use nalgebra::{Point3, Vector3};
use shared_control::control::naf::features::{ARM_POINTS, BOX_SLOTS, FeatureLayout};
use shared_control::control::{Controller, ControllerKind, Observation};
use shared_control::episode::{self, Episode};
use shared_control::eval::{Scenes, TraceId};
use shared_control::link::SimLink;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::robot::JointVector;
use shared_control::scene::{BoxObstacle, Obstacle, Scene};

use crate::common::{setup, through_box_trace};

const CROSSING: &str = r#"
[table]
height = 0.0

[[box]]
name = "cart"
center = [0.45, -0.30, 0.18]
size = [0.10, 0.10, 0.36]
[box.path]
waypoints = [{ t = 2.0, center = [0.45, 0.30, 0.18] }, { t = 3.0, center = [0.35, 0.30, 0.18] }]
then = "back-and-forth"

[[box]]
name = "slider"
center = [0.30, 0.40, 0.05]
size = [0.05, 0.05, 0.10]
velocity = [0.0, -0.1, 0.0]
"#;

fn close(a: &Point3<f64>, b: &Point3<f64>) -> bool {
    (a - b).norm() < 1e-12
}

#[test]
fn boxes_are_where_their_path_or_velocity_puts_them() {
    let scene = Scene::parse(CROSSING, "crossing.toml").expect("valid");
    assert!(scene.moves());
    let (cart, slider) = (&scene.boxes[0], &scene.boxes[1]);
    // Out along the first leg at 0.3 m/s, the second at 0.1 m/s, then back the same way.
    let (c, v) = cart.placement_at(1.0);
    assert!(close(&c, &Point3::new(0.45, 0.0, 0.18)) && (v - Vector3::new(0.0, 0.3, 0.0)).norm() < 1e-12);
    let (c, v) = cart.placement_at(2.5);
    assert!(close(&c, &Point3::new(0.40, 0.30, 0.18)) && (v - Vector3::new(-0.1, 0.0, 0.0)).norm() < 1e-12);
    let (c, v) = cart.placement_at(3.5);
    assert!(close(&c, &Point3::new(0.40, 0.30, 0.18)) && (v - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
    let (c, v) = cart.placement_at(5.0);
    assert!(close(&c, &Point3::new(0.45, 0.0, 0.18)) && (v - Vector3::new(0.0, -0.3, 0.0)).norm() < 1e-12);
    assert!(
        close(&cart.placement_at(6.0).0, &cart.center),
        "back at the start after a cycle"
    );
    assert!(close(&slider.placement_at(2.0).0, &Point3::new(0.30, 0.20, 0.05)));

    // The scene at an instant has no path and moves on at its velocity then (the MPC's
    // constant-velocity prediction).
    let now = scene.at(1.0);
    assert!(now.boxes[0].path.is_none() && now.boxes[0].velocity == Vector3::new(0.0, 0.3, 0.0));
    let ahead = now.at(0.5);
    assert!(close(&ahead.boxes[0].center, &Point3::new(0.45, 0.15, 0.18)));
    // A held path stops at its last waypoint.
    let held = CROSSING.replace("then = \"back-and-forth\"", "then = \"hold\"");
    let held = Scene::parse(&held, "held.toml").expect("valid");
    let (c, v) = held.boxes[0].placement_at(10.0);
    assert!(close(&c, &Point3::new(0.35, 0.30, 0.18)) && v == Vector3::zeros());
}

#[test]
fn bad_motions_are_refused_with_the_box_and_the_reason() {
    let cases = [
        (CROSSING.replace("{ t = 2.0,", "{ t = 0.0,"), "waypoint 0"),
        (CROSSING.replace("{ t = 3.0,", "{ t = 1.5,"), "waypoint 1"),
        (CROSSING.replace("{ t = 2.0,", "{ t = 0.1,"), "m/s"),
        (
            CROSSING.replace("velocity = [0.0, -0.1, 0.0]", "velocity = [0.0, -9.0, 0.0]"),
            "slider",
        ),
        (
            CROSSING.replace("[box.path]", "velocity = [0.1, 0.0, 0.0]\n[box.path]"),
            "not both",
        ),
        (
            CROSSING.replace("then = \"back-and-forth\"", "then = \"loop\""),
            "crossing.toml",
        ),
        (
            CROSSING.replace("velocity = [0.0, -0.1, 0.0]", "velocity = [nan, 0.0, 0.0]"),
            "slider",
        ),
    ];
    for (text, expected) in cases {
        let err = Scene::parse(&text, "crossing.toml").expect_err(expected);
        assert!(
            err.to_string().contains(expected) && err.to_string().contains("crossing.toml"),
            "{expected}: {err}"
        );
    }
}

/// Records what the controller was shown, and commands nothing.
struct Watching {
    seen: Vec<(f64, Point3<f64>, Vector3<f64>)>,
}

impl Controller for Watching {
    fn name(&self) -> &str {
        "watching"
    }
    fn reset(&mut self) {}
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let b = &obs.scene.boxes[0];
        self.seen.push((obs.t, b.center, b.velocity));
        JointVector::zeros()
    }
}

#[test]
fn the_loop_shows_and_measures_the_box_where_it_is_at_each_tick() {
    let base = setup();
    // No table: every distance is to a moving box.
    let mut scene = Scene::parse(CROSSING, "crossing.toml").expect("valid");
    scene.table = None;
    let s = base.with_scene(scene.clone());
    let mut watching = Watching { seen: Vec::new() };
    let mut link = SimLink::at_home(&s.arm_setup());
    let log = episode::run(&s, &through_box_trace(), &mut watching, &mut link, &mut |_| {}).expect("runs");
    for (t, center, velocity) in &watching.seen {
        let (c, v) = scene.boxes[0].placement_at(*t);
        assert!(close(center, &c) && (velocity - v).norm() < 1e-12, "at {t} s");
    }
    // The arm stands still, so every change of d_O is the boxes' motion; each is measured to the
    // boxes where they are at the record's time.
    let mut changed = false;
    for r in &log.steps {
        let pose = s.arm.pose(&r.q);
        let expected = s.clearance.min_distance_in(&pose, &scene.at(r.t));
        assert!(
            (r.d_o - expected).abs() < 1e-12,
            "at {} s: {} vs {expected}",
            r.t,
            r.d_o
        );
        changed |= (r.d_o - log.steps[0].d_o).abs() > 1e-3;
    }
    assert!(changed, "the moving boxes change d_O");
}

#[test]
fn a_dragged_box_stands_where_the_operator_put_it_and_moves_as_dragged() {
    let s = setup();
    let mut controller = Watching { seen: Vec::new() };
    let mut link = SimLink::at_home(&s.arm_setup());
    let mut episode = Episode::start(&s, &mut controller, &mut link);
    let p = Point3::new(0.45, 0.20, 0.25);
    episode.step(p, || p).expect("steps");
    let dragged = Point3::new(0.40, -0.10, 0.15);
    episode.place_box(0, dragged, Vector3::new(0.0, -0.2, 0.0));
    let record = episode.step(p, || p).expect("steps");
    assert!(close(&episode.scene_now().boxes[0].center, &dragged));
    let pose = s.arm.pose(&record.q);
    let mut moved = (*s.scene).clone();
    moved.boxes[0].center = dragged;
    assert!((record.d_o - s.clearance.min_distance_in(&pose, &moved)).abs() < 1e-12);
    for _ in 0..10 {
        episode.step(p, || p).expect("steps");
    }
    drop(episode);
    let shown = &controller.seen;
    assert_eq!(
        shown[1].2,
        Vector3::new(0.0, -0.2, 0.0),
        "the drag's velocity, while it holds"
    );
    assert!(close(&shown.last().expect("ticks").1, &dragged), "it stays put");
    assert_eq!(
        shown.last().expect("ticks").2,
        Vector3::zeros(),
        "and stops once the drag does"
    );
}

#[test]
fn the_scene_features_hold_the_nearest_boxes_first_and_empty_slots_normalise_to_zero() {
    let s = setup();
    let layout = FeatureLayout::Scene;
    let (mean, scale) = layout.normalisation(&s.params.episode.home);
    assert_eq!((mean.len(), scale.len()), (layout.width(), layout.width()));
    let p_e = Point3::new(0.45, 0.20, 0.45);
    let mut scene = Scene::parse(CROSSING, "crossing.toml").expect("valid").at(1.0);
    scene.boxes.push(BoxObstacle::fixed(
        "near",
        Point3::new(0.45, 0.20, 0.30),
        Vector3::repeat(0.1),
    ));
    let mut x = Vec::new();
    layout.write(&s.arm, &s.params.episode.home, &p_e, &p_e, &scene, &mut x);
    assert_eq!(x.len(), layout.width());
    let slot = |k: usize| &x[15 + 13 * k..15 + 13 * (k + 1)];
    // Nearest first: the box 10 cm under the tool, with its offset to the tool.
    assert_eq!(slot(0)[0], 1.0);
    assert!(
        (slot(0)[1..4]
            .iter()
            .zip([0.45, 0.20, 0.30])
            .all(|(a, b)| (a - b).abs() < 1e-6))
    );
    assert!(
        (slot(0)[12] - 0.10).abs() < 1e-6,
        "the tool is 10 cm above its top face"
    );
    // The cart's velocity is in its slot.
    let cart = (0..BOX_SLOTS).find(|&k| (slot(k)[8] - 0.3).abs() < 1e-6);
    assert!(cart.is_some(), "the cart's velocity is seen: {x:?}");
    // With one box, the other slots are absent and normalise to zeros.
    let one = Scene {
        table: scene.table,
        boxes: vec![scene.boxes[2].clone()],
    };
    layout.write(&s.arm, &s.params.episode.home, &p_e, &p_e, &one, &mut x);
    let normalised: Vec<f32> = x.iter().zip(&mean).zip(&scale).map(|((v, m), s)| (v - m) / s).collect();
    assert!(normalised[15 + 13..].iter().all(|v| v.abs() < 1e-6), "{normalised:?}");
}

/// The setup of set1 trace `ordinal` in `eval --scenes moving --seed 2026`: its own random scene,
/// the first box crossing.
fn crossing_scene(base: &shared_control::config::Setup, ordinal: usize) -> shared_control::config::Setup {
    let t = TraceId {
        ordinal,
        set: "set1".into(),
        index: ordinal,
    };
    Scenes::Moving { seed: 2026 }
        .setup_for(base, &t)
        .expect("a scene")
        .expect("a random one")
}

#[test]
fn the_mpc_with_prediction_and_the_shielded_baseline_keep_clear_of_crossing_boxes() {
    let base = setup();
    let controllers = base.controllers(&Default::default()).expect("policies");
    let mut crossings = 0;
    for ordinal in 0..4 {
        let s = crossing_scene(&base, ordinal);
        assert!(s.scene.boxes[0].moves());
        let trace = synth::generate(TraceSet::Set1, 2026, ordinal as u32, 20.0);
        let mut mpc = s
            .controllers(&Default::default())
            .expect("policies")
            .build(ControllerKind::Mpc);
        let mut box_contacts = 0;
        episode::run(
            &s,
            &trace,
            mpc.as_mut(),
            &mut SimLink::at_home(&s.arm_setup()),
            &mut |r| {
                let nearest = s.clearance.nearest_in(&s.arm.pose(&r.q), &s.scene.at(r.t));
                box_contacts += usize::from(r.collision && nearest.is_some_and(|n| n.obstacle != Obstacle::Table));
            },
        )
        .expect("runs");
        // The MPC's one slack per step relaxes the table with the box when a predicted box
        // leaves no way through (issue 26): what prediction guarantees is the box.
        assert_eq!(box_contacts, 0, "mpc touched a box in moving scene {ordinal}");
        let mut direct = controllers.build(ControllerKind::Direct);
        let mut link = s.simulated_link(true);
        let log = episode::run(&s, &trace, direct.as_mut(), &mut link, &mut |_| {}).expect("runs");
        assert_eq!(log.summary.collisions, 0, "direct+shield in moving scene {ordinal}");
        crossings += usize::from(log.summary.link_report.shield.is_some_and(|f| f.modified_ticks > 0));
    }
    assert!(crossings > 0, "the boxes came near enough for the shield to act");
}

#[test]
fn a_box_that_turns_back_does_not_catch_the_shielded_baseline() {
    // The two moving scenes of `eval --scenes moving` (seed 2026) where `direct` under the shield
    // trailed a box that then turned back at the end of its path, or was squeezed by one, and was
    // hit (before the shield met every moving box at its full speed): 29 and 32 steps in contact.
    let base = setup();
    for ordinal in [21, 28] {
        let s = crossing_scene(&base, ordinal);
        let trace = synth::generate(TraceSet::Set1, 2026, ordinal as u32, 40.0);
        let mut direct = s
            .controllers(&Default::default())
            .expect("policies")
            .build(ControllerKind::Direct);
        let mut link = s.simulated_link(true);
        let log = episode::run(&s, &trace, direct.as_mut(), &mut link, &mut |_| {}).expect("runs");
        assert_eq!(log.summary.collisions, 0, "direct+shield in moving scene {ordinal}");
        let figures = log.summary.link_report.shield.expect("shield figures");
        assert!(
            figures.modified_ticks > 0,
            "the box came near enough for the shield to act"
        );
        assert!(
            figures.min_h_m.is_some_and(|h| h > 0.0),
            "the shield kept its own spheres clear: {:?}",
            figures.min_h_m
        );
    }
}

#[test]
fn the_links_features_hold_how_near_each_part_of_the_arm_is_to_a_box() {
    let s = setup();
    let layout = FeatureLayout::Links;
    let (mean, scale) = layout.normalisation(&s.params.episode.home);
    assert_eq!((mean.len(), scale.len()), (layout.width(), layout.width()));
    assert_eq!(layout.width(), FeatureLayout::Scene.width() + 4 * ARM_POINTS);
    let q = s.params.episode.home;
    let p_e = s.arm.tool_position(&q);
    let points_of = |x: &[f32]| -> Vec<(f32, [f32; 3])> {
        x[FeatureLayout::Scene.width()..]
            .chunks(4)
            .map(|c| (c[0], [c[1], c[2], c[3]]))
            .collect()
    };
    // No box: every point as far as the range, no direction.
    let empty = Scene {
        table: s.scene.table,
        boxes: Vec::new(),
    };
    let mut x = Vec::new();
    layout.write(&s.arm, &q, &p_e, &p_e, &empty, &mut x);
    assert_eq!(x.len(), layout.width());
    assert!(
        points_of(&x)
            .iter()
            .all(|(d, n)| (*d - 0.3).abs() < 1e-6 && *n == [0.0; 3])
    );
    // A 4 cm cube whose lower face is 5 cm above the elbow: the elbow's point sees it 5 cm
    // away, the direction pointing from the box to the elbow; the scene features are the
    // `scene` layout's.
    let pose = s.arm.pose(&q);
    let elbow = s.arm.joint_axis(&pose, 2).0;
    let near = Scene {
        table: s.scene.table,
        boxes: vec![BoxObstacle::fixed(
            "near",
            elbow + Vector3::new(0.0, 0.0, 0.07),
            Vector3::repeat(0.04),
        )],
    };
    layout.write(&s.arm, &q, &p_e, &p_e, &near, &mut x);
    let mut scene_only = Vec::new();
    FeatureLayout::Scene.write(&s.arm, &q, &p_e, &p_e, &near, &mut scene_only);
    assert_eq!(&x[..scene_only.len()], &scene_only[..]);
    let points = points_of(&x);
    let (d, n) = points[1];
    assert!((d - 0.05).abs() < 1e-4, "the elbow is {d} m from the box");
    assert!((n[2] + 1.0).abs() < 1e-4, "away from the box is down: {n:?}");
    assert!(
        points.iter().all(|(other, _)| *other >= d - 1e-6),
        "the elbow is the nearest point: {points:?}"
    );
}
