//! The operator's profile (issue 37): its MPC keeps the spheres off the boxes themselves (the
//! sphere-to-box distance and its gradient against finite differences), follows generated hand
//! traces in free space within a centimetre under the shield in the shipped and in random
//! scenes without touching anything or stalling, goes around the box on the trace through it;
//! the paper's profile builds the paper's controllers; and a trace session's reference starts at
//! the tool and moves to the trace at the speed limit, over the websocket of a live server.

use std::time::{Duration, Instant};

use nalgebra::{Point3, Vector3};
use serde_json::json;
use shared_control::config::{Profile, Setup};
use shared_control::control::ControllerKind;
use shared_control::control::mpc::constraints::{Keepout, MpcObstacle, SphereConstraint, constraints_for};
use shared_control::episode::{self, Summary};
use shared_control::eval::{Scenes, TraceId};
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};

use crate::api::{next, send_json, start_server, websocket};
use crate::common::{setup, through_box_trace};

/// One episode of `kind` in the operator's profile under the shield, from home.
fn shielded(s: &Setup, kind: ControllerKind, trace: &Trace) -> Summary {
    let s = s.with_profile(Profile::Teleop);
    let mut controller = s.controllers(&Default::default()).expect("policies").build(kind);
    let mut link = s.simulated_link(true);
    episode::run(&s, trace, controller.as_mut(), &mut link, &mut |_| {})
        .expect("episode")
        .summary
}

/// The setup of trace `ordinal` of set 1 in `scenes`, as `eval --scenes` plays it.
fn eval_scene(scenes: Scenes, ordinal: usize) -> Setup {
    let id = TraceId {
        ordinal,
        set: "set1".into(),
        index: ordinal,
    };
    scenes
        .setup_for(&setup(), &id)
        .expect("a scene the arm starts clear of")
        .expect("a random scene")
}

#[test]
fn the_papers_profile_builds_the_papers_mpc_and_the_operators_changes_only_its_cost_and_obstacles() {
    let s = setup();
    assert_eq!(s.profile, Profile::Paper);
    assert_eq!(s.plant().mpc, s.params.mpc);
    let teleop = s.with_profile(Profile::Teleop).plant().mpc;
    let t = s.params.profile.teleop.mpc;
    assert_eq!(teleop.obstacle, MpcObstacle::Box);
    assert_eq!(teleop.tracking_weight, Some(t.tracking_weight));
    assert_eq!(teleop.effort_weight, Some(t.effort_weight));
    assert_eq!(
        (teleop.horizon, teleop.solver),
        (s.params.mpc.horizon, s.params.mpc.solver)
    );
    // The reward every J_n is scored with is the paper's in both.
    assert_eq!(s.with_profile(Profile::Teleop).plant().reward, s.params.reward);
}

#[test]
fn the_box_keepout_is_the_exact_distance_and_its_gradient_that_of_finite_differences() {
    let s = setup();
    let b = &s.scene.boxes[0];
    let constraint = SphereConstraint {
        sphere: 0,
        keepout: Keepout::of_box(b),
        obstacle: Some(0),
    };
    let r = 0.05;
    let h = 1e-6;
    let mut rng = crate::common::rng(37);
    let mut checked = 0;
    while checked < 200 {
        use rand::Rng;
        let c = b.center + Vector3::from_fn(|_, _| rng.random_range(-0.4..0.4));
        let (exact, _) = b.distance_and_direction(&c);
        if exact < 0.01 {
            continue;
        }
        let (g, grad) = constraint.margin(&c, r);
        assert!((g - (exact - r)).abs() < 1e-12, "g {g} vs distance {exact} − r");
        for axis in 0..3 {
            let mut dc = Vector3::zeros();
            dc[axis] = h;
            let numeric = (constraint.margin(&(c + dc), r).0 - constraint.margin(&(c - dc), r).0) / (2.0 * h);
            assert!((grad[axis] - numeric).abs() < 1e-5, "∂g/∂c_{axis} at {c}");
        }
        checked += 1;
    }
    // A sphere outside the ellipsoid but near a face: the box lets it be there, the ellipsoid not.
    let near_face = Point3::new(b.center.x - b.size.x / 2.0 - 0.06, b.center.y, b.center.z);
    assert!(constraint.margin(&near_face, r).0 > 0.0);
    let ellipsoid = constraints_for(&s.arm, &s.cover, &s.scene, MpcObstacle::Ellipsoid)[0];
    assert!(ellipsoid.margin(&near_face, r).0 < 0.0);
}

/// A generated trace's figures, with what they are asserted against in the message (the p90
/// where it is asked for).
fn follows(summary: &Summary, median_m: f64, p90_m: Option<f64>) {
    let lag = summary.free_space_lag_m.expect("the reference settles in free space");
    assert!(
        lag.median_m <= median_m && p90_m.is_none_or(|p90| lag.p90_m <= p90),
        "{} on {}: free-space lag median {:.1} mm, p90 {:.1} mm",
        summary.controller,
        summary.trace,
        lag.median_m * 1e3,
        lag.p90_m * 1e3
    );
    assert_eq!(summary.collisions, 0, "{} on {}", summary.controller, summary.trace);
    assert!(
        summary.stalled_s <= 0.02 * summary.duration_s,
        "{} on {} stalled {:.2} s",
        summary.controller,
        summary.trace,
        summary.stalled_s
    );
}

#[test]
fn the_operators_mpc_follows_the_hand_in_free_space_under_the_shield() {
    let s = setup();
    for (set, seed) in [(TraceSet::Set1, 1371), (TraceSet::Set3, 1372)] {
        let trace = synth::generate(set, seed, 0, 20.0);
        follows(&shielded(&s, ControllerKind::Mpc, &trace), 0.01, Some(0.03));
    }
}

#[test]
fn the_operators_mpc_follows_the_hand_in_a_random_scene_it_was_not_tuned_on() {
    let scene_setup = eval_scene(Scenes::Random { seed: 1373 }, 0);
    let trace = synth::generate(TraceSet::Set1, 1374, 0, 20.0);
    follows(&shielded(&scene_setup, ControllerKind::Mpc, &trace), 0.01, None);
}

#[test]
fn the_operators_mpc_goes_around_the_box_without_touching_it_or_its_shield() {
    let s = setup().with_profile(Profile::Teleop);
    let trace = through_box_trace();
    // Unshielded: the MPC's own constraints keep the arm off the box.
    let mut mpc = s.plant().mpc();
    let raw = episode::run(
        &s,
        &trace,
        &mut mpc,
        &mut shared_control::link::SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("episode")
    .summary;
    assert_eq!(raw.collisions, 0, "{raw:?}");
    assert!(raw.min_distance_m.expect("a box") > 0.0);
    let paper = episode::run(
        &setup(),
        &trace,
        &mut setup().plant().mpc(),
        &mut shared_control::link::SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("episode")
    .summary;
    // Closer to the hand than the paper's, which waits outside the ellipsoid.
    assert!(
        raw.tracking_rmse_m.norm < paper.tracking_rmse_m.norm,
        "teleop RMSE {:.3} m vs paper {:.3} m",
        raw.tracking_rmse_m.norm,
        paper.tracking_rmse_m.norm
    );
}

#[test]
fn a_reference_through_a_box_is_lifted_over_its_top_continuously_and_left_alone_elsewhere() {
    let s = setup();
    let over = s
        .params
        .profile
        .teleop
        .mpc
        .over_boxes
        .expect("the operator's MPC goes over boxes");
    let b = &s.scene.boxes[0];
    let top = b.center.z + b.size.z / 2.0;
    let lifted_to = top + over.clearance_m;
    let lift = |p: Point3<f64>| over.lift(p, &s.scene, 0.0);
    // Inside the box, and over its footprint below the top: just over the top.
    for p in [b.center, Point3::new(b.center.x + 0.09, b.center.y - 0.14, 0.05)] {
        assert!((lift(p).z - lifted_to).abs() < 1e-12, "{p} → {}", lift(p));
        assert_eq!(lift(p).xy(), p.xy());
    }
    // Above the top, beside the box beyond the clearance, behind it towards the base: as is.
    let beside = Point3::new(b.center.x, b.center.y + b.size.y / 2.0 + over.clearance_m + 1e-6, 0.1);
    let behind = Point3::new(b.center.x - b.size.x / 2.0 - over.clearance_m - 0.01, b.center.y, 0.1);
    for p in [Point3::new(b.center.x, b.center.y, lifted_to + 0.01), beside, behind] {
        assert_eq!(lift(p), p);
    }
    // A hand sweeping through it at table height: the target rises and falls without a jump.
    let (z, dy) = (0.05, 1e-3);
    let slope = (lifted_to - z) / over.fade_m;
    let mut last = lift(Point3::new(b.center.x, -0.4, z));
    for i in 1..=1000 {
        let now = lift(Point3::new(b.center.x, -0.4 + i as f64 * dy, z));
        assert!((now.z - last.z).abs() <= slope * dy + 1e-9, "a jump at y = {}", now.y);
        last = now;
    }
    // A box that moves is gone over where it will be.
    let mut moving = (*s.scene).clone();
    moving.boxes[0].velocity = Vector3::new(0.0, 0.2, 0.0);
    let ahead = Point3::new(b.center.x, b.center.y + b.size.y / 2.0 + 0.15, z);
    assert_eq!(over.lift(ahead, &moving, 0.0), ahead);
    assert!((over.lift(ahead, &moving, 1.0).z - lifted_to).abs() < 1e-12);
    // A post too tall to go over is left to the plan.
    let mut tall = (*s.scene).clone();
    tall.boxes[0].size.z = 2.0 * over.highest_m;
    tall.boxes[0].center.z = over.highest_m;
    assert_eq!(over.lift(b.center, &tall, 0.0), b.center);
}

#[test]
fn the_operators_mpc_goes_over_the_box_instead_of_winding_round_behind_it() {
    // set1 trace 95 of `eval --seed 2026`: sliding round the box's face towards the base, the
    // MPC wound its base joint to 2π and its elbow to π and lagged 57 cm for 3 s once the hand
    // was out on the far side. (Its first point is out of safe reach: the arm stretched to it
    // touches the table, so the first seconds keep a few centimetres of lag.)
    let trace = synth::generate(TraceSet::Set1, 2026, 95, 40.0);
    let summary = shielded(&setup(), ControllerKind::Mpc, &trace);
    follows(&summary, 0.01, None);
    let worst = summary.free_space_lag_m.expect("free-space ticks").max_m;
    assert!(worst < 0.12, "the worst free-space lag is {:.0} mm", worst * 1e3);
}

#[test]
fn the_operators_mpc_does_not_reach_for_an_extrapolation_out_of_reach() {
    // set3 trace 44 of `eval --seed 2026`: on the ramp to the trace's start (1 m/s), a second of
    // straight extrapolation put the far targets out of reach; reaching for them the plan
    // turned the base the long way round, flipped the shoulder over it, and then lagged 16 cm
    // (median) for the whole episode, base joint at its limit.
    let trace = synth::generate(TraceSet::Set3, 2026, 44, 40.0);
    follows(&shielded(&setup(), ControllerKind::Mpc, &trace), 0.01, Some(0.03));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_trace_session_moves_from_the_tool_to_the_trace_at_the_speed_limit_then_plays() {
    let s = setup();
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    let (code, status) = send_json(
        addr,
        "POST",
        "/api/sessions",
        &json!({ "lanes": ["direct"], "source": { "kind": "trace", "id": "set1:0" } }),
    )
    .await;
    assert_eq!(code, 201, "{status}");
    assert_eq!(
        status["profile"], "paper",
        "traces on simulated arms play the paper's profile by default"
    );
    let id = status["id"].as_u64().expect("id");
    let tool = s.arm.tool_position(&s.params.episode.home);
    let first = shared_control::live::traces::builtin("set1:0")
        .expect("built-in")
        .position_at(0.0);
    let limit = s.params.targets.max_step(s.period());
    assert!(
        (first - tool).norm() > 5.0 * limit,
        "the trace starts far from the tool"
    );
    let point =
        |v: &serde_json::Value| Point3::new(v[0].as_f64().unwrap(), v[1].as_f64().unwrap(), v[2].as_f64().unwrap());
    let (mut last, mut approached, mut played) = (tool, 0, false);
    let deadline = Instant::now() + Duration::from_secs(5);
    while !played {
        assert!(Instant::now() < deadline, "the trace did not start playing within 5 s");
        let tick = next(&mut socket, "tick").await;
        if tick["session"]["id"].as_u64() != Some(id) {
            continue;
        }
        let p_d = point(&tick["p_d"]);
        let step = (p_d - last).norm();
        assert!(step <= limit + 1e-9, "p_d moved {step} m in a tick (limit {limit})");
        if tick["session"]["approaching"] == true {
            assert_eq!(
                tick["session"]["ref_t"], 0.0,
                "the trace's time waits for the reference"
            );
            approached += 1;
        } else {
            assert!(
                (p_d - first).norm() < 0.05,
                "playing starts at the trace's first sample"
            );
            played = true;
        }
        last = p_d;
    }
    // About ‖first − tool‖ / (max speed × τs) ticks of approach.
    let expected = ((first - tool).norm() / limit).floor() as usize;
    assert!(
        approached + 2 >= expected,
        "{approached} approaching ticks, {expected} expected"
    );
}

#[test]
fn a_policy_trained_for_one_profile_is_refused_in_the_other_naming_both() {
    let dir = std::env::temp_dir().join(format!("teleop-policy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for file in ["policy.json", "policy.safetensors"] {
        std::fs::copy(format!("urdf/naf-policy/{file}"), dir.join(file)).expect("copy the paper's policy");
    }
    let dirs = shared_control::config::PolicyDirs {
        paper: Some(dir.clone()),
        scene: None,
    };
    let refused = dirs
        .load(Some(Profile::Teleop), setup().arm.limits().velocity.as_slice())
        .expect_err("a paper policy in the operator profile");
    let message = refused.to_string();
    assert!(
        message.contains("`paper` profile") && message.contains("`teleop` profile") && message.contains("policy.json"),
        "{message}"
    );
    // In its own profile it loads, in the paper's slot.
    let loaded = dirs
        .load(Some(Profile::Paper), setup().arm.limits().velocity.as_slice())
        .expect("in its own profile");
    assert_eq!(loaded.of(Profile::Paper).paper.config().profile, Profile::Paper);
    assert_eq!(loaded.of(Profile::Teleop).paper.config().profile, Profile::Teleop);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_operators_learned_lanes_follow_the_hand_under_the_shield() {
    let s = setup();
    let trace = synth::generate(TraceSet::Set1, 1375, 0, 20.0);
    for kind in [ControllerKind::Drl, ControllerKind::DrlScene, ControllerKind::Hybrid] {
        let summary = shielded(&s, kind, &trace);
        let lag = summary.free_space_lag_m.expect("free-space ticks");
        assert!(
            lag.median_m <= 0.02,
            "{kind:?}: free-space median lag {:.4} m",
            lag.median_m
        );
        assert_eq!(summary.collisions, 0, "{kind:?}");
    }
}

#[test]
fn a_residual_lane_under_the_shield_stays_off_a_box_crossing_its_path() {
    // Moving scene 21 of `eval --scenes moving --seed 2026`, with its trace: with the relaxed
    // shield's slack priced at 1e4 against ‖u − u_nom‖, the operator's `drl` (out of
    // distribution there, pushing into the crossing box) bought slack and touched it for 70
    // steps.
    let scene_setup = eval_scene(Scenes::Moving { seed: 2026 }, 21);
    let trace = synth::generate(TraceSet::Set1, 2026, 21, 40.0);
    let summary = shielded(&scene_setup, ControllerKind::Drl, &trace);
    assert_eq!(summary.collisions, 0, "{summary:?}");
}
