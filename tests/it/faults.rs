//! Injected faults in a running console, each with a healthy MPC lane beside the faulty one:
//! a controller that panics, one that returns NaN, one that overruns its tick. In every case
//! the faulty arm is commanded to stop within one tick, the other lane goes on, and the server
//! stays up. (A disk that fills while recording: `record.rs`.)

use std::sync::Arc;
use std::time::{Duration, Instant};

use serde_json::{Value, json};
use shared_control::api::ConsoleOptions;
use shared_control::control::ControllerKind;
use shared_control::control::{Controller, Observation};
use shared_control::robot::JointVector;

use crate::api::{http, next, send_json, start_console, websocket};
use crate::common::setup;

/// How a [`Faulty`] controller misbehaves after its first good steps.
#[derive(Clone, Copy)]
enum Fault {
    Panic,
    NotANumber,
    /// Takes this long for every command.
    Slow(Duration),
}

/// Moves the arm (a constant, gentle joint speed) for its first `good_s` seconds, then fails
/// as told.
struct Faulty {
    fault: Fault,
    good_s: f64,
    steps: usize,
}

impl Controller for Faulty {
    fn name(&self) -> &str {
        "faulty"
    }

    fn reset(&mut self) {
        self.steps = 0;
    }

    fn act(&mut self, observation: &Observation<'_>) -> JointVector {
        self.steps += 1;
        let moving = JointVector::from_element(0.3);
        if observation.t < self.good_s {
            return moving;
        }
        match self.fault {
            Fault::Panic => panic!("injected fault at step {}", self.steps),
            Fault::NotANumber => JointVector::from_element(f64::NAN),
            Fault::Slow(d) => {
                std::thread::sleep(d);
                moving
            }
        }
    }
}

/// A console whose `direct` is the faulty controller, running `direct` beside `mpc` on a trace.
async fn faulty_console(fault: Fault) -> std::net::SocketAddr {
    let s = setup();
    let mut controllers = s.controllers(&Default::default()).expect("shipped policy");
    controllers.replace(
        ControllerKind::Direct,
        Arc::new(move |_| {
            Box::new(Faulty {
                fault,
                good_s: 0.5,
                steps: 0,
            })
        }),
    );
    let addr = start_console(controllers, ConsoleOptions::default()).await;
    let spec = json!({ "lanes": ["direct", "mpc"], "source": { "kind": "trace", "id": "set1:0" } });
    let (status, body) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{body}");
    addr
}

/// Tick frames of the session for `seconds`.
async fn ticks(addr: std::net::SocketAddr, seconds: f64) -> Vec<Value> {
    let mut socket = websocket(addr).await;
    let until = Instant::now() + Duration::from_secs_f64(seconds);
    let mut frames = Vec::new();
    while Instant::now() < until {
        let tick = next(&mut socket, "tick").await;
        if tick["session"]["id"] == 2 {
            frames.push(tick);
        }
    }
    frames
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn max_abs(v: &Value) -> f64 {
    numbers(v).into_iter().map(f64::abs).fold(0.0, f64::max)
}

/// The healthy MPC lane stepped through the whole window (scored every τs), and the server
/// answers.
async fn others_go_on(addr: std::net::SocketAddr, frames: &[Value]) {
    let at = |f: &Value| {
        (
            f["lanes"][1]["steps"].as_u64().expect("steps"),
            f["lanes"][1]["t"].as_f64().expect("t"),
        )
    };
    let (first, started) = at(frames.first().expect("frames"));
    let (last, ended) = at(frames.last().expect("frames"));
    let scored = ((ended - started) / setup().scoring_period()).floor() as u64;
    assert!(
        last + 2 >= first + scored && ended - started > 1.0,
        "the MPC lane went on: {first} → {last} steps over {started} → {ended} s"
    );
    assert!(frames.iter().all(|f| f["lanes"][1]["error"].is_null()));
    let (status, _) = http(addr, "GET", "/api/sessions", "text/plain", b"").await;
    assert_eq!(status, 200, "the server stays up");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_panicking_controller_stops_its_arm_and_the_other_lane_goes_on() {
    let addr = faulty_console(Fault::Panic).await;
    let frames = ticks(addr, 2.0).await;
    let failed = frames
        .iter()
        .position(|f| !f["lanes"][0]["error"].is_null())
        .expect("the lane reports the failure");
    let error = frames[failed]["lanes"][0]["error"].as_str().expect("text");
    assert!(
        error.contains("injected fault") && error.contains("arm was stopped"),
        "{error}"
    );
    // From that tick on the arm does not move.
    let q = numbers(&frames[failed]["lanes"][0]["q"]);
    for f in &frames[failed..] {
        assert_eq!(numbers(&f["lanes"][0]["q"]), q);
    }
    others_go_on(addr, &frames).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_nan_command_becomes_a_stop_within_the_limits() {
    let s = setup();
    let addr = faulty_console(Fault::NotANumber).await;
    let frames = ticks(addr, 2.0).await;
    // The last frame at the good steps' full speed.
    let moving = frames
        .iter()
        .rposition(|f| max_abs(&f["lanes"][0]["qd"]) > 0.3 - 1e-9)
        .expect("the arm moved first");
    // After the good steps the command falls to zero, within the acceleration limit between
    // the frames (a tick's step per tick).
    let acceleration = s.arm.limits().acceleration.max();
    let speeds: Vec<(f64, f64)> = frames[moving..]
        .iter()
        .map(|f| (f["lanes"][0]["t"].as_f64().expect("t"), max_abs(&f["lanes"][0]["qd"])))
        .collect();
    let rest = speeds
        .iter()
        .position(|(_, v)| *v == 0.0)
        .expect("the arm comes to rest");
    for w in speeds[..=rest].windows(2) {
        let ((t0, v0), (t1, v1)) = (w[0], w[1]);
        assert!(
            v1 <= v0 + 1e-12 && v0 - v1 <= acceleration * (t1 - t0) + 1e-9,
            "{speeds:?}"
        );
    }
    assert!(
        frames.iter().all(|f| f["lanes"][0]["error"].is_null()),
        "NaN is not a link failure"
    );
    others_go_on(addr, &frames).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_controller_that_overruns_its_tick_is_answered_with_a_stop() {
    let addr = faulty_console(Fault::Slow(Duration::from_millis(120))).await;
    let frames = ticks(addr, 2.5).await;
    let last = &frames.last().expect("frames")["lanes"][0];
    assert!(last["overruns"].as_u64().expect("overruns") >= 5, "{last}");
    assert!(last["missed_ticks"].as_u64().expect("missed") >= 5, "{last}");
    // Late commands are replaced by stops: the arm ends at rest, not at 0.3 rad/s.
    assert_eq!(max_abs(&last["qd"]), 0.0, "{last}");
    others_go_on(addr, &frames).await;
}
