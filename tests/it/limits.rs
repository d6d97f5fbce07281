//! Everything from outside is bounded before memory is spent, and refused with the limit: trace
//! durations and sample counts (over HTTP and on the command line), parameters (the field and
//! the reason), scenes (table height, box count and coordinates); live targets are slew-limited
//! and kept in the workspace above the table; eval shards merge only when their files match.

use std::time::Duration;

use nalgebra::Point3;
use serde_json::json;
use shared_control::config::{Params, Setup, SetupFiles, embedded};
use shared_control::reference::guard::{TargetParams, step_towards};
use shared_control::reference::{Location, MAX_TRACE_DURATION_S, Trace, TraceFormat, TraceProblem};
use shared_control::scene::Scene;

use crate::api::{http, next, send, start_server, websocket};
use crate::common::{setup, shared_control};

#[test]
fn a_trace_longer_than_an_hour_is_refused_where_it_goes_over() {
    let csv = "t,x,y,z\n0,0.4,0.1,0.3\n100000000,0.4,0.1,0.35\n";
    let e = Trace::parse(csv.as_bytes(), TraceFormat::Csv, "long.csv").expect_err("too long");
    assert_eq!(
        e.location,
        Location::Line {
            line: 3,
            column: Some(1)
        }
    );
    assert!(matches!(e.problem, TraceProblem::TooLong { .. }), "{e}");
    assert!(e.to_string().contains("at most 3600 s"), "{e}");
    let json = r#"[{"t":0,"x":0.4,"y":0.1,"z":0.3},{"t":1e9,"x":0.4,"y":0.1,"z":0.3}]"#;
    let e = Trace::parse(json.as_bytes(), TraceFormat::Json, "long.json").expect_err("too long");
    assert_eq!(e.location, Location::Sample(1));
    // An hour exactly is fine.
    let hour = format!("t,x,y,z\n0,0.4,0.1,0.3\n{MAX_TRACE_DURATION_S},0.4,0.1,0.35\n");
    let trace = Trace::parse(hour.as_bytes(), TraceFormat::Csv, "hour.csv").expect("an hour");
    assert_eq!(trace.resample(0.05).len(), 72_001);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_long_trace_is_refused_over_http_and_the_server_stays_up() {
    let addr = start_server().await;
    let (status, body) = http(
        addr,
        "POST",
        "/api/traces",
        "text/csv",
        b"t,x,y,z\n0,0.4,0.1,0.3\n100000000,0.4,0.1,0.35\n",
    )
    .await;
    assert_eq!(status, 400, "{body}");
    assert_eq!(body["error"]["line"], 3);
    assert!(
        body["error"]["reason"]
            .as_str()
            .is_some_and(|r| r.contains("duration limit")),
        "{body}"
    );
    let (status, _) = http(addr, "GET", "/api/traces", "text/plain", b"").await;
    assert_eq!(status, 200, "still serving");
    // A scene takes what the largest valid one needs (about 1 MiB): ten thousand boxes are read
    // and refused by the box limit, thirty thousand from their length.
    let scene = |count: usize| {
        let boxes: Vec<_> = (0..count)
            .map(|i| json!({ "name": format!("b{i}"), "center": [0.5, 0.0, 0.1], "size": [0.1, 0.1, 0.1] }))
            .collect();
        json!({ "table": { "height": 0.0 }, "box": boxes }).to_string()
    };
    let (status, reply) = http(addr, "PUT", "/api/scene", "application/json", scene(10_000).as_bytes()).await;
    assert_eq!(status, 400, "{reply}");
    assert!(reply.to_string().contains("at most 16"), "{reply}");
    let body = scene(30_000);
    assert!(body.len() > shared_control::scene::MAX_SCENE_BYTES);
    let (status, reply) = http(addr, "PUT", "/api/scene", "application/json", body.as_bytes()).await;
    assert_eq!(status, 413, "{reply}");
}

#[test]
fn the_command_line_refuses_endless_traces_and_files_that_are_not_files() {
    let dir = tempfile::tempdir().expect("temp dir");
    let long = dir.path().join("long.csv");
    std::fs::write(&long, "t,x,y,z\n0,0.4,0.1,0.3\n1000000,0.4,0.1,0.35\n").expect("write");
    let out = shared_control(&["run", "--controller", "direct", "--trace", long.to_str().expect("path")]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("duration limit"), "{stderr}");

    let fifo = dir.path().join("fifo.csv");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo");
    assert!(made.success());
    let started = std::time::Instant::now();
    let out = shared_control(&["run", "--controller", "direct", "--trace", fifo.to_str().expect("path")]);
    assert!(!out.status.success());
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "a FIFO does not block the command"
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("not a regular file"), "{stderr}");

    let params = dir.path().join("params.toml");
    std::fs::write(
        &params,
        embedded::PARAMS.replace("time_step_s = 0.05", "time_step_s = 1e300"),
    )
    .expect("write");
    let out = shared_control(&[
        "serve",
        "--addr",
        "127.0.0.1:0",
        "--params",
        params.to_str().expect("path"),
    ]);
    assert!(!out.status.success(), "serve refuses to start");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("episode.time_step_s = 1e300"), "{stderr}");
}

#[test]
fn parameters_that_would_break_the_loop_are_refused_with_the_field() {
    for (from, to, field) in [
        ("time_step_s = 0.05", "time_step_s = 1e-9", "episode.time_step_s"),
        ("time_step_s = 0.05", "time_step_s = 1e300", "episode.time_step_s"),
        (
            "solver_time_limit_s = 0.03",
            "solver_time_limit_s = -1",
            "mpc.solver_time_limit_s",
        ),
        (
            "solver_time_limit_s = 0.03",
            "solver_time_limit_s = nan",
            "mpc.solver_time_limit_s",
        ),
        (
            "solver_time_limit_s = 0.03",
            "solver_time_limit_s = 0.2",
            "mpc.solver_time_limit_s",
        ),
        ("safety_margin_m = 0.01", "safety_margin_m = nan", "mpc.safety_margin_m"),
        ("constraint_slots = 6", "constraint_slots = 0", "mpc.constraint_slots"),
        ("substep_s = 0.002", "substep_s = 0.5", "servo.substep_s"),
        ("max_speed_m_s = 1.0", "max_speed_m_s = inf", "targets.max_speed_m_s"),
        ("gamma = 0.99", "gamma = 1.5", "naf.gamma"),
        ("alpha = 4.0", "alpha = nan", "shield.alpha"),
        ("margin_m = 0.02", "margin_m = 0.5", "shield.margin_m"),
        ("home = [3.3304,", "home = [1e10,", "episode.home[0]"),
    ] {
        let text = embedded::PARAMS.replace(from, to);
        assert_ne!(text, embedded::PARAMS, "{from} is in params.toml");
        let e = Params::parse(&text, "p.toml").expect_err(to);
        assert!(e.to_string().contains(field), "{to}: {e}");
    }
    // A home inside ±4π but outside a joint's limits needs the arm to be told apart.
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("params.toml");
    std::fs::write(&path, embedded::PARAMS.replace("home = [3.3304,", "home = [7.0,")).expect("write");
    let e = Setup::load(&SetupFiles {
        params: Some(path),
        ..SetupFiles::default()
    })
    .err()
    .expect("home outside the limits");
    assert!(
        e.to_string()
            .contains("episode.home[0] = 7 is outside joint 0's limits"),
        "{e}"
    );
}

#[test]
fn scenes_that_would_give_wrong_answers_are_refused() {
    let scene = |table: f64, boxes: &str| format!(r#"{{"table": {{"height": {table}}}, "box": [{boxes}]}}"#);
    let one = r#"{"name": "a", "center": [0.5, 0, 0.1], "size": [0.1, 0.1, 0.2]}"#;
    for (text, expected) in [
        (scene(1.0, one), "table height 1 m"),
        (scene(-2.0, one), "table height -2 m"),
        (
            scene(
                0.0,
                r#"{"name": "far", "center": [1e200, 0, 0], "size": [0.1, 0.1, 0.1]}"#,
            ),
            "within 3 m",
        ),
        (
            scene(
                0.0,
                r#"{"name": "huge", "center": [0.5, 0, 0], "size": [10, 0.1, 0.1]}"#,
            ),
            "from 0.001 to 3 m",
        ),
        (scene(0.0, &[one, one].join(",")), "same name"),
        (
            scene(
                0.0,
                &(0..17)
                    .map(|i| format!(r#"{{"name": "b{i}", "center": [0.5, 0, 0.1], "size": [0.1, 0.1, 0.1]}}"#))
                    .collect::<Vec<_>>()
                    .join(","),
            ),
            "at most 16",
        ),
    ] {
        let e = Scene::parse(&text, "s.json").expect_err(expected);
        assert!(e.to_string().contains(expected), "{expected}: {e}");
    }
    Scene::parse(&scene(-0.5, one), "pedestal.json").expect("a table below the base is fine");
}

#[test]
fn the_target_bounds_clamp_and_slew() {
    let t = TargetParams::default();
    assert_eq!(t.max_speed_m_s, 1.0);
    let below = t.clamp_to_workspace(&Point3::new(0.4, 0.1, -0.3), Some(0.0));
    assert_eq!(below, Point3::new(0.4, 0.1, 0.05));
    let far = t.clamp_to_workspace(&Point3::new(1.4, 0.0, 0.0892), Some(0.0));
    assert!((far - Point3::new(0.85, 0.0, 0.0892)).norm() < 1e-12, "{far}");
    let inside = Point3::new(0.4, 0.1, 0.3);
    assert_eq!(t.clamp_to_workspace(&inside, Some(0.0)), inside);
    let step = step_towards(&inside, &Point3::new(0.4, 1.1, 0.3), t.max_step(0.05));
    assert!((step - Point3::new(0.4, 0.15, 0.3)).norm() < 1e-12, "{step}");
    assert_eq!(
        step_towards(&inside, &Point3::new(0.41, 0.1, 0.3), 0.05),
        Point3::new(0.41, 0.1, 0.3)
    );
}

#[test]
fn the_built_in_traces_play_back_unchanged_under_the_speed_limit() {
    use shared_control::reference::synth::{self, TraceSet};
    let s = setup();
    let limit = s.params.targets.max_step(s.period());
    let mut fastest: f64 = 0.0;
    for set in [TraceSet::Set1, TraceSet::Set2, TraceSet::Set3] {
        for index in 0..10 {
            let points = synth::generate(set, 2026, index, 40.0).resample(s.period());
            for w in points.windows(2) {
                fastest = fastest.max((w[1] - w[0]).norm());
            }
        }
    }
    assert!(
        fastest <= limit,
        "a built-in trace moves {fastest} m in a tick, over {limit}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn live_targets_are_slew_limited_and_kept_above_the_table() {
    let addr = start_server().await;
    let mut operator = websocket(addr).await;
    let home = next(&mut operator, "tick").await["p_d"].clone();
    let home: Vec<f64> = serde_json::from_value(home).expect("p_d");
    // A step of a metre and a point under the table top, in one message.
    let target = [home[0], home[1] - 1.0, -0.3];
    let mut last = home.clone();
    let mut last_k = None;
    let mut lowest = f64::INFINITY;
    let s = crate::common::setup().live();
    let per_tick = s.params.targets.max_step(s.period());
    let mut frames = 0;
    while frames < 40 || last[2] > 0.05 + 1e-6 {
        assert!(frames < 4000, "the reference never reached the floor: {last:?}");
        frames += 1;
        send(&mut operator, json!({ "type": "target", "p": target })).await;
        let tick = next(&mut operator, "tick").await;
        let k = tick["k"].as_u64().expect("k");
        let p: Vec<f64> = serde_json::from_value(tick["p_d"].clone()).expect("p_d");
        let moved = p.iter().zip(&last).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        // At 1 m/s, at most one tick's step per tick between the frames.
        if let Some(before) = last_k {
            let bound = (k - before) as f64 * per_tick;
            assert!(
                moved <= bound + 1e-9,
                "the reference moved {moved} m in {} ticks",
                k - before
            );
        }
        last_k = Some(k);
        lowest = lowest.min(p[2]);
        for lane in tick["lanes"].as_array().expect("lanes") {
            if let Some(scored) = lane["p_d"].as_array() {
                let z = scored[2].as_f64().expect("z");
                assert!(z >= 0.05 - 1e-9, "a lane was scored against z = {z}");
            }
        }
        last = p;
    }
    assert!(lowest >= 0.05 - 1e-9, "the reference went down to z = {lowest}");
    assert!(
        (last[2] - 0.05).abs() < 1e-6,
        "it ends on the floor of the workspace: {last:?}"
    );
}

#[test]
fn uploads_together_hold_a_bounded_number_of_samples() {
    use shared_control::live::traces::{MAX_STORED_SAMPLES, StoreFull, TraceStore};
    use shared_control::reference::{MAX_TRACE_SAMPLES, TraceSample};
    let big = || {
        let samples = (0..MAX_TRACE_SAMPLES)
            .map(|i| TraceSample {
                t: i as f64 * 1e-3,
                p: Point3::new(0.4, 0.1, 0.3),
            })
            .collect();
        Trace::new("big", samples).expect("a trace at the sample limit")
    };
    let mut store = TraceStore::default();
    for _ in 0..MAX_STORED_SAMPLES / MAX_TRACE_SAMPLES {
        store.insert(big()).expect("room for it");
    }
    let refused = store.insert(big()).expect_err("the store is full");
    assert_eq!(
        refused,
        StoreFull::Samples {
            stored: MAX_STORED_SAMPLES,
            adding: MAX_TRACE_SAMPLES
        }
    );
    assert!(refused.to_string().contains("may hold 8000000"), "{refused}");
}
