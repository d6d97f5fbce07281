//! A stop stays a stop: the E-STOP is acknowledged within 100 ms however slow the arm, and
//! after it no speed line goes out and no joint moves — not from an order queued while a lane
//! was connecting (the arm's controller stopped with SIGSTOP, or answering slowly), not after
//! sessions pile up on a slow arm, not after a scene change. Only a new session moves it again.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde_json::{Value, json};
use shared_control::api::ConsoleOptions;
use shared_control::link::LinkSpec;
use shared_control::link::rtde::{Direction, Package, Recipe, RobotAddress, RtdeLink, Value as RtdeValue, decode};
use shared_control::live::station::StationOptions;
use shared_control::robot::JointVector;

use crate::api::{Socket, next, send, send_json, start_console, websocket};
use crate::common::setup;

/// A port free at the moment of asking.
fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

/// `shared-control sim-robot` as its own process, so that it can be stopped with SIGSTOP; its
/// debug log lists every speed and stop line it received.
struct SimRobotProcess {
    child: Child,
    address: RobotAddress,
    log: std::path::PathBuf,
    _dir: tempfile::TempDir,
}

impl SimRobotProcess {
    fn start() -> Self {
        let dir = tempfile::tempdir().expect("temp dir");
        let log = dir.path().join("sim-robot.log");
        let (rtde, dashboard, script) = (free_port(), free_port(), free_port());
        let child = Command::new(env!("CARGO_BIN_EXE_shared-control"))
            .args([
                "sim-robot",
                "--rtde-port",
                &rtde.to_string(),
                "--dashboard-port",
                &dashboard.to_string(),
                "--script-port",
                &script.to_string(),
            ])
            .env("RUST_LOG", "shared_control=debug")
            .stderr(Stdio::from(std::fs::File::create(&log).expect("log file")))
            .spawn()
            .expect("sim-robot starts");
        let deadline = Instant::now() + Duration::from_secs(10);
        while TcpStream::connect(("127.0.0.1", script)).is_err() {
            assert!(Instant::now() < deadline, "sim-robot listens within 10 s");
            std::thread::sleep(Duration::from_millis(20));
        }
        Self {
            child,
            address: RobotAddress {
                host: "127.0.0.1".into(),
                rtde_port: rtde,
                script_port: script,
            },
            log,
            _dir: dir,
        }
    }

    fn signal(&self, signal: &str) {
        let status = Command::new("kill")
            .args([signal, &self.child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success(), "kill {signal}");
    }

    /// The speedj lines the simulated controller has received so far.
    fn speed_lines(&self) -> Vec<String> {
        std::fs::read_to_string(&self.log)
            .unwrap_or_default()
            .lines()
            .filter(|l| l.contains("sim-robot script: speedj"))
            .map(str::to_owned)
            .collect()
    }

    /// The joint positions, read over RTDE.
    fn q(&self) -> JointVector {
        let s = setup();
        let link =
            RtdeLink::connect(&self.address, s.arm.limits().clone(), s.period(), None, None).expect("RTDE connects");
        shared_control::link::RobotLink::state(&link).q
    }
}

impl Drop for SimRobotProcess {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A UR controller that takes its time: every RTDE handshake reply comes `delay` late (as a
/// loaded or distant controller's would), then it streams a still arm at 125 Hz. Every script
/// line is kept with the moment it arrived.
struct SlowController {
    address: RobotAddress,
    lines: Arc<Mutex<Vec<(Instant, String)>>>,
}

impl SlowController {
    fn start(delay: Duration) -> Self {
        let rtde = TcpListener::bind("127.0.0.1:0").expect("bind");
        let script = TcpListener::bind("127.0.0.1:0").expect("bind");
        let address = RobotAddress {
            host: "127.0.0.1".into(),
            rtde_port: rtde.local_addr().expect("addr").port(),
            script_port: script.local_addr().expect("addr").port(),
        };
        std::thread::spawn(move || {
            for stream in rtde.incoming().flatten() {
                std::thread::spawn(move || slow_rtde(stream, delay));
            }
        });
        let lines = Arc::new(Mutex::new(Vec::new()));
        let kept = lines.clone();
        std::thread::spawn(move || {
            for stream in script.incoming().flatten() {
                let kept = kept.clone();
                std::thread::spawn(move || {
                    for line in BufReader::new(stream).lines().map_while(Result::ok) {
                        kept.lock().expect("lines").push((Instant::now(), line));
                    }
                });
            }
        });
        Self { address, lines }
    }

    /// speedj lines received after `t`.
    fn speed_lines_after(&self, t: Instant) -> Vec<String> {
        self.lines
            .lock()
            .expect("lines")
            .iter()
            .filter(|(at, line)| *at > t && line.starts_with("speedj"))
            .map(|(_, line)| line.clone())
            .collect()
    }

    /// When the first stopj line after `t` arrived.
    fn first_stop_after(&self, t: Instant) -> Option<Instant> {
        self.lines
            .lock()
            .expect("lines")
            .iter()
            .find(|(at, line)| *at >= t && line.starts_with("stopj"))
            .map(|(at, _)| *at)
    }

    fn speed_lines(&self) -> usize {
        self.lines
            .lock()
            .expect("lines")
            .iter()
            .filter(|(_, line)| line.starts_with("speedj"))
            .count()
    }
}

fn slow_rtde(mut stream: TcpStream, delay: Duration) {
    let mut buffer = Vec::new();
    let mut chunk = [0u8; 4096];
    let mut recipe = None;
    loop {
        let package = loop {
            if let Ok((p, used)) = decode(&buffer, Direction::ToController) {
                buffer.drain(..used);
                break p;
            }
            match stream.read(&mut chunk) {
                Ok(0) | Err(_) => return,
                Ok(n) => buffer.extend_from_slice(&chunk[..n]),
            }
        };
        std::thread::sleep(delay);
        let reply = match package {
            Package::RequestProtocolVersion { .. } => Package::ProtocolVersionReply { accepted: true },
            Package::GetUrcontrolVersion => Package::UrcontrolVersion {
                major: 3,
                minor: 15,
                bugfix: 7,
                build: 106_331,
            },
            Package::SetupOutputs { names, .. } => {
                let types: Vec<String> = names
                    .iter()
                    .map(|n| match n.as_str() {
                        "timestamp" | "speed_scaling" => "DOUBLE",
                        "actual_q" | "actual_qd" => "VECTOR6D",
                        "robot_mode" | "safety_mode" => "INT32",
                        _ => "UINT32",
                    })
                    .map(String::from)
                    .collect();
                recipe = Some(Recipe::from_type_names(1, &types).expect("types"));
                Package::SetupOutputsReply { recipe_id: 1, types }
            }
            Package::Start => {
                let _ = stream.write_all(&Package::StartReply { accepted: true }.encode().expect("encodes"));
                let Some(recipe) = recipe else { return };
                let home = setup().params.episode.home;
                let q: [f64; 6] = home.into();
                let started = Instant::now();
                loop {
                    let values = [
                        RtdeValue::Double(started.elapsed().as_secs_f64()),
                        RtdeValue::Vector6d(q),
                        RtdeValue::Vector6d([0.0; 6]),
                        RtdeValue::Int32(7),
                        RtdeValue::Int32(1),
                        RtdeValue::Uint32(2),
                        RtdeValue::Double(1.0),
                    ];
                    let package = recipe.encode(&values).expect("state encodes");
                    if stream.write_all(&package.encode().expect("encodes")).is_err() {
                        return;
                    }
                    std::thread::sleep(Duration::from_millis(8));
                }
            }
            _ => continue,
        };
        if stream.write_all(&reply.encode().expect("encodes")).is_err() {
            return;
        }
    }
}

async fn robot_console(address: RobotAddress) -> SocketAddr {
    let options = ConsoleOptions {
        station: StationOptions {
            robot: LinkSpec::Rtde(address),
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        options,
    )
    .await
}

fn trace_session(controller: &str) -> Value {
    json!({ "lanes": [controller], "source": { "kind": "trace", "id": "set1:0" } })
}

/// Sends the E-STOP over `socket`; returns how long its acknowledgement took, and when it came.
async fn estop(socket: &mut Socket) -> (Duration, Instant) {
    let sent = Instant::now();
    send(socket, json!({ "type": "estop" })).await;
    let ack = next(socket, "estop").await;
    assert_eq!(ack["latched"], true, "{ack}");
    (sent.elapsed(), Instant::now())
}

/// The status the console reports now.
async fn status(addr: SocketAddr) -> Value {
    let (code, status) = crate::api::http(addr, "GET", "/api/sessions", "application/json", b"").await;
    assert_eq!(code, 200, "{status}");
    status
}

fn moved(a: &JointVector, b: &JointVector) -> f64 {
    (a - b).amax()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_order_queued_while_the_arm_was_stopped_never_runs_after_the_estop() {
    let robot = SimRobotProcess::start();
    let addr = robot_console(robot.address.clone()).await;
    let mut socket = websocket(addr).await;
    // The default session's lane connects and holds the arm.
    tokio::time::sleep(Duration::from_millis(800)).await;
    let q0 = tokio::task::block_in_place(|| robot.q());

    robot.signal("-STOP");
    // Session A, then B, on the stopped arm: neither request waits for it.
    for _ in 0..2 {
        let started = Instant::now();
        let (code, created) = send_json(addr, "POST", "/api/sessions", &trace_session("direct")).await;
        assert_eq!(code, 201, "{created}");
        assert_eq!(created["state"], "playing");
        assert!(
            started.elapsed() < Duration::from_millis(500),
            "a new session waits for no arm"
        );
    }
    tokio::time::sleep(Duration::from_millis(300)).await;
    let (latency, _) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    tokio::time::sleep(Duration::from_millis(700)).await;
    robot.signal("-CONT");

    // The lane finishes connecting, finds the latch tripped, and only stops the arm.
    tokio::time::sleep(Duration::from_secs(3)).await;
    let q1 = tokio::task::block_in_place(|| robot.q());
    assert!(
        moved(&q0, &q1) < 1e-6,
        "the joints moved {} rad after the E-STOP",
        moved(&q0, &q1)
    );
    assert_eq!(
        robot.speed_lines(),
        Vec::<String>::new(),
        "no speed line after the E-STOP"
    );
    let now = status(addr).await;
    assert_eq!(
        (now["state"].as_str(), now["estop"].as_bool()),
        (Some("stopped"), Some(true)),
        "{now}"
    );
    // Playing again is refused: only a new session resets the E-STOP.
    let (code, refused) = send_json(addr, "POST", &format!("/api/sessions/{}/play", now["id"]), &json!({})).await;
    assert_eq!(code, 409, "{refused}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_piled_on_a_slow_arm_neither_delay_the_estop_nor_move_it() {
    // Every handshake reply 0.6 s late: a lane takes 2.4 s to connect.
    let robot = SlowController::start(Duration::from_millis(600));
    let addr = robot_console(robot.address.clone()).await;
    let mut socket = websocket(addr).await;
    // Session A, then B, while the default session's lane is still in the handshake.
    for _ in 0..2 {
        let started = Instant::now();
        let (code, created) = send_json(addr, "POST", "/api/sessions", &trace_session("direct")).await;
        assert_eq!(code, 201, "{created}");
        assert!(
            started.elapsed() < Duration::from_millis(500),
            "a new session waits for no arm"
        );
    }
    let (latency, _) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );

    // The reset, C, whose lane connects once the default one lets go of the arm (2.4 s to
    // 4.8 s); the E-STOP comes in the middle of that handshake, with C's first order queued.
    let (code, _) = send_json(addr, "POST", "/api/sessions", &trace_session("direct")).await;
    assert_eq!(code, 201);
    tokio::time::sleep(Duration::from_millis(3500)).await;
    let (latency, acknowledged) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    tokio::time::sleep(Duration::from_secs(4)).await;
    assert_eq!(robot.speed_lines_after(acknowledged), Vec::<String>::new());
    assert_eq!(robot.speed_lines(), 0, "no lane commanded motion");

    // The explicit reset: a new session drives the arm; an E-STOP while it does ends that.
    let (code, _) = send_json(addr, "POST", "/api/sessions", &trace_session("direct")).await;
    assert_eq!(code, 201);
    let deadline = Instant::now() + Duration::from_secs(10);
    while robot.speed_lines() < 10 {
        assert!(Instant::now() < deadline, "the new session commands the arm");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let sent = Instant::now();
    let (latency, acknowledged) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    // The lane stops its arm within a tick (plus scheduling).
    tokio::time::sleep(Duration::from_millis(200)).await;
    let stopped = robot.first_stop_after(sent).expect("a stop line after the E-STOP");
    let within = stopped.saturating_duration_since(sent);
    assert!(
        within < Duration::from_millis(120),
        "the stop line came {within:?} after the E-STOP"
    );
    // Nor does a scene change undo it.
    let (code, scene) = crate::api::http(addr, "GET", "/api/scene", "application/json", b"").await;
    assert_eq!(code, 200);
    let (code, _) = send_json(addr, "PUT", "/api/scene", &scene).await;
    assert_eq!(code, 200);
    tokio::time::sleep(Duration::from_secs(1)).await;
    assert_eq!(robot.speed_lines_after(acknowledged), Vec::<String>::new());
    let now = status(addr).await;
    assert_eq!(
        (now["state"].as_str(), now["estop"].as_bool()),
        (Some("stopped"), Some(true)),
        "{now}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_scene_change_does_not_undo_an_estop() {
    let robot = SimRobotProcess::start();
    let addr = robot_console(robot.address.clone()).await;
    let mut socket = websocket(addr).await;
    let (code, _) = send_json(addr, "POST", "/api/sessions", &trace_session("mpc")).await;
    assert_eq!(code, 201);
    let deadline = Instant::now() + Duration::from_secs(10);
    while robot.speed_lines().len() < 20 {
        assert!(Instant::now() < deadline, "the session drives the arm");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let (latency, _) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    tokio::time::sleep(Duration::from_millis(300)).await;
    let lines = robot.speed_lines().len();
    let q0 = tokio::task::block_in_place(|| robot.q());

    let (code, scene) = crate::api::http(addr, "GET", "/api/scene", "application/json", b"").await;
    assert_eq!(code, 200);
    let (code, replaced) = send_json(addr, "PUT", "/api/scene", &scene).await;
    assert_eq!(code, 200, "{replaced}");
    tokio::time::sleep(Duration::from_secs(2)).await;
    let q1 = tokio::task::block_in_place(|| robot.q());
    assert!(
        moved(&q0, &q1) < 1e-6,
        "the joints moved {} rad after the scene change",
        moved(&q0, &q1)
    );
    assert_eq!(robot.speed_lines().len(), lines, "no speed line after the E-STOP");
    let now = status(addr).await;
    assert_eq!(
        (now["state"].as_str(), now["estop"].as_bool()),
        (Some("stopped"), Some(true)),
        "{now}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn on_the_simulator_the_estop_holds_every_lane_from_the_next_tick() {
    let addr = crate::api::start_server().await;
    let mut socket = websocket(addr).await;
    let (code, _) = send_json(
        addr,
        "POST",
        "/api/sessions",
        // The hybrid too: whoever of its two controllers is in charge, the E-STOP is the lane's.
        &json!({ "lanes": ["direct", "mpc", "hybrid"], "source": { "kind": "trace", "id": "set1:0" }, "speed": 2 }),
    )
    .await;
    assert_eq!(code, 201);
    // The arms are moving.
    let deadline = Instant::now() + Duration::from_secs(5);
    loop {
        let tick = next(&mut socket, "tick").await;
        if tick["lanes"]
            .as_array()
            .is_some_and(|l| l.iter().all(|l| l["held"] == false))
        {
            break;
        }
        assert!(Instant::now() < deadline, "the lanes never stepped");
    }
    let (latency, _) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    // The first frame after the E-STOP may still show the order given before it; the next one
    // is the tick after: every lane held, the session stopped by the E-STOP, and it stays so.
    next(&mut socket, "tick").await;
    for _ in 0..10 {
        let tick = next(&mut socket, "tick").await;
        assert_eq!(tick["session"]["state"], "stopped", "{tick}");
        assert_eq!(tick["session"]["estop"], true, "{tick}");
        for lane in tick["lanes"].as_array().expect("lanes") {
            assert_eq!(lane["held"], true, "{lane}");
        }
    }
    let (code, refused) = send_json(addr, "POST", "/api/sessions/0/play", &json!({})).await;
    assert_eq!(code, 409, "play after the E-STOP: {refused}");
}

/// The q of every lane in a frame.
fn lane_qs(tick: &Value) -> Vec<JointVector> {
    tick["lanes"]
        .as_array()
        .expect("lanes")
        .iter()
        .map(|l| {
            let q: Vec<f64> = serde_json::from_value(l["q"].clone()).expect("six angles");
            JointVector::from_column_slice(&q)
        })
        .collect()
}

/// Live lanes under the safety shield (as `serve` runs them): the operator drives them, the
/// E-STOP holds every one from the next tick while the operator keeps sending targets, and the
/// arms come to rest within the acceleration limits (the shield never turns a stop into motion).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn under_the_shield_the_estop_holds_every_live_lane_from_the_next_tick() {
    let options = ConsoleOptions {
        station: StationOptions {
            shield_live: true,
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    let addr = start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        options,
    )
    .await;
    let mut socket = websocket(addr).await;
    let live = json!({ "lanes": ["direct", "mpc"], "source": { "kind": "live" } });
    let (code, session) = send_json(addr, "POST", "/api/sessions", &live).await;
    assert_eq!(code, 201, "{session}");
    // The operator moves the target away from home until both lanes step.
    let deadline = Instant::now() + Duration::from_secs(5);
    let mut k = 0.0;
    loop {
        k += 1.0;
        send(
            &mut socket,
            json!({ "type": "target", "p": [0.45, 0.10 + 0.002 * k, 0.45] }),
        )
        .await;
        let tick = next(&mut socket, "tick").await;
        let lanes = tick["lanes"].as_array().expect("lanes");
        assert!(lanes.iter().all(|l| l["shielded"] == true), "{tick}");
        if tick["session"]["id"] == session["id"] && lanes.iter().all(|l| l["held"] == false) && k > 10.0 {
            break;
        }
        assert!(Instant::now() < deadline, "the lanes never stepped");
    }
    let (latency, _) = estop(&mut socket).await;
    assert!(
        latency < Duration::from_millis(100),
        "E-STOP acknowledged after {latency:?}"
    );
    // The frame in flight may show the order before it; every one after is held and stopped,
    // though targets and heartbeats keep coming.
    next(&mut socket, "tick").await;
    let mut previous = lane_qs(&next(&mut socket, "tick").await);
    let mut last_step = f64::INFINITY;
    for i in 0..20 {
        send(&mut socket, json!({ "type": "target", "p": [0.45, 0.30, 0.45] })).await;
        let tick = next(&mut socket, "tick").await;
        assert_eq!(tick["session"]["estop"], true, "{tick}");
        for lane in tick["lanes"].as_array().expect("lanes") {
            assert_eq!(lane["held"], true, "{lane}");
        }
        let qs = lane_qs(&tick);
        last_step = qs.iter().zip(&previous).map(|(a, b)| moved(a, b)).fold(0.0, f64::max);
        previous = qs;
        if i >= 10 {
            assert!(
                last_step < 1e-6,
                "the arms rest half a second after the E-STOP: moved {last_step} rad in a tick"
            );
        }
    }
    assert!(last_step < 1e-6);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_console_paused_and_resumed_keeps_its_arm() {
    // `serve --robot` as its own process, paused with SIGSTOP and resumed (N6: the RTDE read came
    // back with EINTR, taken for a lost arm, and the session played on with a dead lane).
    let robot = SimRobotProcess::start();
    let port = free_port();
    let dir = tempfile::tempdir().expect("temp dir");
    let mut serve = Command::new(env!("CARGO_BIN_EXE_shared-control"))
        .args([
            "serve",
            "--addr",
            &format!("127.0.0.1:{port}"),
            "--robot",
            "ur://127.0.0.1",
        ])
        .args(["--rtde-port", &robot.address.rtde_port.to_string()])
        .args(["--script-port", &robot.address.script_port.to_string()])
        .args(["--recordings", dir.path().to_str().expect("utf-8")])
        .env("SHARED_CONTROL_TOKEN", "a-token-of-at-least-sixteen-characters")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("serve starts");
    let addr: SocketAddr = format!("127.0.0.1:{port}").parse().expect("address");
    let deadline = Instant::now() + Duration::from_secs(10);
    while TcpStream::connect(addr).is_err() {
        assert!(Instant::now() < deadline, "serve listens within 10 s");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let connected = |status: &Value| status["state"] == "playing";
    tokio::time::sleep(Duration::from_secs(1)).await;
    let before = status(addr).await;
    assert!(connected(&before), "{before}");
    let pid = serve.id().to_string();
    for signal in ["-STOP", "-CONT"] {
        assert!(
            Command::new("kill")
                .args([signal, &pid])
                .status()
                .expect("kill")
                .success()
        );
        tokio::time::sleep(Duration::from_millis(1000)).await;
    }
    let mut socket = websocket(addr).await;
    let tick = next(&mut socket, "tick").await;
    let _ = serve.kill();
    let _ = serve.wait();
    assert_eq!(
        tick["session"]["state"], "playing",
        "{} {}",
        tick["session"], tick["lanes"][0]["error"]
    );
    assert_eq!(tick["session"]["id"], before["id"], "the same session");
    assert!(tick["lanes"][0]["error"].is_null(), "{}", tick["lanes"][0]);
}
