//! The console server on a random loopback port: REST uploads (good and bad), the websocket's
//! tick stream (rate, advancing time, moving joints), errors for bad messages, the e-stop, and a
//! live session that brings its arm to rest when the operator's heartbeats stop.

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use futures_util::{SinkExt, StreamExt};
use serde_json::{Value, json};
use shared_control::api::{self, Console, ConsoleOptions};
use shared_control::config::embedded;
use shared_control::control::Controllers;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio_tungstenite::tungstenite::Message;

use crate::common::setup;

/// A console with the shipped controllers serving on 127.0.0.1 at a free port, until the
/// runtime ends.
pub(crate) async fn start_server() -> SocketAddr {
    start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        ConsoleOptions::default(),
    )
    .await
}

/// A console over `controllers` with `options`, served like [`start_server`].
pub(crate) async fn start_console(controllers: Controllers, options: ConsoleOptions) -> SocketAddr {
    let console =
        Console::start_with(setup(), controllers, embedded::URDF.to_owned(), options).expect("console starts");
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let addr = listener.local_addr().expect("address");
    tokio::spawn(api::serve(console, listener, std::future::pending()));
    addr
}

/// One HTTP/1.1 request; returns the status and the body parsed as JSON (Null when empty).
pub(crate) async fn http(addr: SocketAddr, method: &str, path: &str, content_type: &str, body: &[u8]) -> (u16, Value) {
    http_with(addr, method, path, &[("Content-Type", content_type)], body).await
}

/// [`http`] with any headers.
pub(crate) async fn http_with(
    addr: SocketAddr,
    method: &str,
    path: &str,
    headers: &[(&str, &str)],
    body: &[u8],
) -> (u16, Value) {
    let mut stream = tokio::net::TcpStream::connect(addr).await.expect("connect");
    let extra: String = headers.iter().map(|(k, v)| format!("{k}: {v}\r\n")).collect();
    // The connected address is the Host, unless the caller names another.
    let host = if headers.iter().any(|(k, _)| k.eq_ignore_ascii_case("host")) {
        String::new()
    } else {
        format!("Host: {addr}\r\n")
    };
    let head = format!(
        "{method} {path} HTTP/1.1\r\n{host}{extra}Content-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes()).await.expect("write");
    stream.write_all(body).await.expect("write");
    let mut response = Vec::new();
    stream.read_to_end(&mut response).await.expect("read");
    let text = String::from_utf8_lossy(&response);
    let (head, body) = text.split_once("\r\n\r\n").expect("HTTP response");
    let status = head.split(' ').nth(1).and_then(|s| s.parse().ok()).expect("status");
    let body = if body.is_empty() {
        Value::Null
    } else {
        serde_json::from_str(body).unwrap_or(Value::String(body.to_owned()))
    };
    (status, body)
}

/// A JSON request body.
pub(crate) async fn send_json(addr: SocketAddr, method: &str, path: &str, body: &Value) -> (u16, Value) {
    http(addr, method, path, "application/json", body.to_string().as_bytes()).await
}

pub(crate) type Socket = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

pub(crate) async fn websocket(addr: SocketAddr) -> Socket {
    let (socket, _) = tokio_tungstenite::connect_async(format!("ws://{addr}/ws"))
        .await
        .expect("websocket");
    socket
}

/// The next message of `kind` ("tick", "error", "session"), within 2 s.
pub(crate) async fn next(socket: &mut Socket, kind: &str) -> Value {
    let deadline = Instant::now() + Duration::from_secs(2);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        let message = tokio::time::timeout(left, socket.next())
            .await
            .unwrap_or_else(|_| panic!("no {kind} message within 2 s"))
            .expect("open")
            .expect("message");
        if let Message::Text(text) = message {
            let value: Value = serde_json::from_str(text.as_str()).expect("server sends JSON");
            if value["type"] == kind {
                return value;
            }
        }
    }
}

pub(crate) async fn send(socket: &mut Socket, value: Value) {
    socket.send(Message::text(value.to_string())).await.expect("send");
}

/// Starts the session `spec` describes: its id and its first tick frame.
async fn start_session(addr: SocketAddr, socket: &mut Socket, spec: &Value) -> (Value, Value) {
    let (status, session) = send_json(addr, "POST", "/api/sessions", spec).await;
    assert_eq!(status, 201, "{session}");
    let id = session["id"].clone();
    let mut tick = next(socket, "tick").await;
    while tick["session"]["id"] != id {
        tick = next(socket, "tick").await;
    }
    (id, tick)
}

fn lane_q(tick: &Value, lane: usize) -> Vec<f64> {
    tick["lanes"][lane]["q"]
        .as_array()
        .expect("q")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect()
}

fn moved(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn uploads_are_checked_and_listed() {
    let addr = start_server().await;
    let good = "t,x,y,z\n0,0.4,0.1,0.3\n1,0.45,0.1,0.3\n2,0.5,0.0,0.35\n";
    let (status, info) = http(addr, "POST", "/api/traces", "text/csv", good.as_bytes()).await;
    assert_eq!(status, 201, "{info}");
    let id = info["id"].as_str().expect("id").to_owned();
    assert_eq!(info["samples"], 3);
    let (status, list) = http(addr, "GET", "/api/traces", "text/plain", b"").await;
    assert_eq!(status, 200);
    let ids: Vec<&str> = list
        .as_array()
        .expect("list")
        .iter()
        .filter_map(|t| t["id"].as_str())
        .collect();
    assert!(ids.contains(&id.as_str()) && ids.contains(&"set1:0") && ids.contains(&"set3:9"));

    let bad = "t,x,y,z\n0,0.4,0.1,0.3\n0.1,0.4,oops,0.3\n";
    let (status, body) = http(addr, "POST", "/api/traces", "text/csv", bad.as_bytes()).await;
    assert_eq!(status, 400);
    assert_eq!(body["error"]["line"], 3);
    assert_eq!(body["error"]["column"], 3);
    assert!(body["error"]["reason"].as_str().expect("reason").contains("oops"));
    let json_bad = r#"[{"t":0,"x":0.4,"y":0.1,"z":0.3},{"t":0,"x":0.4,"y":0.1,"z":0.3}]"#;
    let (status, body) = http(addr, "POST", "/api/traces", "application/json", json_bad.as_bytes()).await;
    assert_eq!(status, 400);
    assert_eq!(body["error"]["sample"], 1, "{body}");

    // Multipart, as a browser's form sends it.
    let form = format!(
        "--XyZ\r\nContent-Disposition: form-data; name=\"file\"; filename=\"hand.csv\"\r\nContent-Type: text/csv\r\n\r\n{good}\r\n--XyZ--\r\n"
    );
    let (status, info) = http(
        addr,
        "POST",
        "/api/traces",
        "multipart/form-data; boundary=XyZ",
        form.as_bytes(),
    )
    .await;
    assert_eq!(status, 201, "{info}");
    assert_eq!(info["name"], "hand.csv");

    // A session on a trace that does not exist, and one with no lanes, are refused.
    let spec = json!({ "lanes": ["drl"], "source": { "kind": "trace", "id": "upload:999" } });
    let (status, body) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 404, "{body}");
    let spec = json!({ "lanes": [], "source": { "kind": "live" } });
    let (status, _) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 400);
    let (status, urdf) = http(addr, "GET", "/urdf/ur5.urdf", "text/plain", b"").await;
    assert_eq!(status, 200);
    assert!(urdf.as_str().is_some_and(|u| u.contains("shoulder_pan_joint")));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_websocket_streams_ticks_at_the_control_rate_with_moving_arms() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    // Frames flow from the start, with the default live session idle at home.
    let idle = next(&mut socket, "tick").await;
    assert_eq!(idle["session"]["source"]["kind"], "live");
    assert_eq!(idle["lanes"][0]["held"], true);

    let spec = json!({ "lanes": ["drl", "mpc"], "source": { "kind": "trace", "id": "set1:0" } });
    let (status, session) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{session}");
    let id = session["id"].as_u64().expect("id");
    let mut ticks = Vec::new();
    while ticks.len() < 30 {
        let tick = next(&mut socket, "tick").await;
        // After the reference has come from the tool to the trace's start.
        if tick["session"]["id"] == id && tick["session"]["approaching"] != true {
            ticks.push((Instant::now(), tick));
        }
    }
    let span = ticks[29].0 - ticks[0].0;
    // 29 frames, each `viewer_stride` ticks of the live loop on (at 500 Hz, 18 ms: 60 Hz at
    // most), received on a busy 2-core machine.
    let period = setup().live().period();
    let stride = shared_control::live::viewer_stride(period);
    let expected = 29.0 * stride as f64 * period;
    assert!(
        (0.8 * expected..1.8 * expected).contains(&span.as_secs_f64()),
        "30 frames over {span:?}, not {expected} s"
    );
    for pair in ticks.windows(2) {
        let (a, b) = (&pair[0].1, &pair[1].1);
        // A frame waits up to a stride for every lane to have carried out its tick.
        let gap = b["k"].as_u64().zip(a["k"].as_u64()).map(|(b, a)| b - a);
        assert!(
            gap.is_some_and(|g| (1..2 * stride).contains(&g)),
            "frames {gap:?} ticks apart"
        );
        assert!(b["t"].as_f64() > a["t"].as_f64());
        assert!(b["session"]["ref_t"].as_f64() > a["session"]["ref_t"].as_f64());
    }
    let (first, last) = (&ticks[0].1, &ticks[29].1);
    assert_eq!(last["lanes"].as_array().map(Vec::len), Some(2));
    for lane in 0..2 {
        assert!(
            moved(&lane_q(first, lane), &lane_q(last, lane)) > 0.01,
            "lane {lane} moves"
        );
        assert_eq!(last["lanes"][lane]["held"], false);
        assert!(last["lanes"][lane]["J_n"].as_f64().expect("J_n") < 0.0);
    }
    assert_eq!(last["lanes"][0]["controller"], "drl");
    assert_eq!(last["lanes"][1]["controller"], "mpc");

    // Pause and seek over REST; the status says so.
    let (status, paused) = http(
        addr,
        "POST",
        &format!("/api/sessions/{id}/pause"),
        "application/json",
        b"",
    )
    .await;
    assert_eq!((status, paused["state"].as_str()), (200, Some("paused")));
    let (status, sought) = http(
        addr,
        "POST",
        &format!("/api/sessions/{id}/seek"),
        "application/json",
        br#"{"t": 12.5}"#,
    )
    .await;
    assert_eq!((status, sought["ref_t"].as_f64()), (200, Some(12.5)));
    let (status, _) = http(
        addr,
        "POST",
        &format!("/api/sessions/{id}/seek"),
        "application/json",
        br#"{"t": 99}"#,
    )
    .await;
    assert_eq!(status, 400);

    // Broken messages get an error; the stream goes on.
    socket.send(Message::text("{not json")).await.expect("send");
    let error = next(&mut socket, "error").await;
    assert!(
        error["message"]
            .as_str()
            .expect("message")
            .contains("cannot understand")
    );
    send(&mut socket, json!({ "type": "target", "p": [9.0, 0.0, 0.0] })).await;
    let error = next(&mut socket, "error").await;
    assert!(error["message"].as_str().expect("message").contains("farther than"));
    next(&mut socket, "tick").await;

    // E-stop: the session stops and every arm is held.
    send(&mut socket, json!({ "type": "estop" })).await;
    let mut stopped = next(&mut socket, "tick").await;
    while stopped["session"]["state"] != "stopped" {
        stopped = next(&mut socket, "tick").await;
    }
    assert_eq!(stopped["session"]["estop"], true);
    let held = next(&mut socket, "tick").await;
    assert!(
        held["lanes"]
            .as_array()
            .expect("lanes")
            .iter()
            .all(|l| l["held"] == true)
    );
    let (status, _) = http(
        addr,
        "POST",
        &format!("/api/sessions/{id}/play"),
        "application/json",
        b"",
    )
    .await;
    assert_eq!(status, 409, "a stopped session stays stopped");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_live_session_stops_the_arm_when_heartbeats_stop() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    let spec = json!({ "lanes": ["mpc"], "source": { "kind": "live" } });
    let (_, mut tick) = start_session(addr, &mut socket, &spec).await;
    let start = lane_q(&tick, 0);
    // Drive: a target away from home, with heartbeats, for a second.
    let driving = Instant::now();
    while driving.elapsed() < Duration::from_secs(1) {
        send(&mut socket, json!({ "type": "target", "p": [0.35, -0.2, 0.45] })).await;
        send(&mut socket, json!({ "type": "heartbeat" })).await;
        tick = next(&mut socket, "tick").await;
    }
    assert_eq!(tick["operator_active"], true);
    assert_eq!(tick["lanes"][0]["held"], false);
    assert!(moved(&start, &lane_q(&tick, 0)) > 0.05, "the arm follows the operator");
    // Silence: within the 0.5 s timeout plus the deceleration the arm is held and at rest.
    let silent = Instant::now();
    loop {
        tick = next(&mut socket, "tick").await;
        if tick["lanes"][0]["held"] == true {
            break;
        }
        assert!(
            silent.elapsed() < Duration::from_secs(1),
            "still driving after {:?}",
            silent.elapsed()
        );
    }
    assert_eq!(tick["operator_active"], false);
    assert!(
        silent.elapsed() >= Duration::from_millis(400),
        "held after {:?}",
        silent.elapsed()
    );
    let settling = Instant::now();
    while settling.elapsed() < Duration::from_millis(600) {
        next(&mut socket, "tick").await;
    }
    let a = lane_q(&next(&mut socket, "tick").await, 0);
    let b = lane_q(&next(&mut socket, "tick").await, 0);
    assert!(moved(&a, &b) < 1e-9, "the arm is at rest");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_scene_can_be_replaced_and_a_bad_one_is_refused() {
    let addr = start_server().await;
    let (status, scene) = http(addr, "GET", "/api/scene", "text/plain", b"").await;
    assert_eq!(status, 200);
    assert_eq!(scene["box"][0]["center"], json!([0.45, 0.15, 0.15]));
    let (_, before) = http(addr, "GET", "/api/sessions", "text/plain", b"").await;
    let moved = json!({ "table": { "height": 0.0 }, "box": [
        { "name": "box", "center": [0.5, -0.2, 0.15], "size": [0.2, 0.3, 0.3] },
        { "name": "post", "center": [0.3, 0.4, 0.2], "size": [0.1, 0.1, 0.4] } ] });
    let (status, replaced) = send_json(addr, "PUT", "/api/scene", &moved).await;
    assert_eq!(status, 200, "{replaced}");
    let (_, scene) = http(addr, "GET", "/api/scene", "text/plain", b"").await;
    assert_eq!(scene["box"].as_array().map(Vec::len), Some(2));
    let (_, model) = http(addr, "GET", "/api/model", "text/plain", b"").await;
    assert_eq!(model["ellipsoids"].as_array().map(Vec::len), Some(2));
    // The running session was restarted in the new scene.
    let (_, after) = http(addr, "GET", "/api/sessions", "text/plain", b"").await;
    assert!(after["id"].as_u64() > before["id"].as_u64(), "{before} then {after}");
    for bad in [
        r#"{"box": [{"name": "x", "center": [0, 0, 0], "size": [-1, 1, 1]}]}"#,
        r#"{"boxes": []}"#,
        "not json",
    ] {
        let (status, body) = http(addr, "PUT", "/api/scene", "application/json", bad.as_bytes()).await;
        assert_eq!(status, 400, "{bad}: {body}");
        assert!(body["error"]["message"].as_str().is_some_and(|m| !m.is_empty()));
    }
    let (_, scene) = http(addr, "GET", "/api/scene", "text/plain", b"").await;
    assert_eq!(
        scene["box"].as_array().map(Vec::len),
        Some(2),
        "a refused scene changes nothing"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_box_dragged_during_a_session_moves_in_it_without_a_restart() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    let spec = json!({ "lanes": ["mpc", "drl"], "source": { "kind": "trace", "id": "set1:0" } });
    let (id, mut tick) = start_session(addr, &mut socket, &spec).await;
    let home = json!([0.45, 0.15, 0.15]);
    assert_eq!(tick["lanes"][0]["box_centers"][0], home);
    assert_eq!(
        tick["session"]["lane_notices"],
        json!([null, null]),
        "the scene drl was trained in: no notice"
    );
    // Dragged in two moves, then let go: every lane has it there, the session goes on.
    for (center, done) in [([0.45, 0.05, 0.15], false), ([0.45, -0.05, 0.15], true)] {
        send(
            &mut socket,
            json!({ "type": "move_box", "name": "box", "center": center, "done": done }),
        )
        .await;
    }
    let wanted = json!([0.45, -0.05, 0.15]);
    let dragged = Instant::now();
    // Let go, the box is placed: every page is told, so that its scene editor shows it there.
    let placed = next(&mut socket, "scene").await;
    assert_eq!(placed["placed"], "box", "{placed}");
    assert_eq!(placed["scene"]["box"][0]["center"], wanted, "{placed}");
    assert!(placed["restarted"].is_null(), "the session goes on: {placed}");
    // Each lane takes the drag at its own next tick: within a second, both have it.
    while (0..2).any(|lane| tick["lanes"][lane]["box_centers"][0] != wanted) {
        assert!(
            dragged.elapsed() < Duration::from_secs(1),
            "the drag never arrived: {tick}"
        );
        tick = next(&mut socket, "tick").await;
    }
    assert_eq!(tick["session"]["id"], id, "the same session");
    // The box is no longer where the paper's policy learnt it: its lane says so, the MPC's not.
    let notices = &tick["session"]["lane_notices"];
    assert!(notices[0].is_null(), "{notices}");
    assert!(
        notices[1].as_str().is_some_and(
            |n| n.contains("box `box` is at (0.45, -0.05, 0.15) m, it was trained with it at (0.45, 0.15, 0.15) m")
        ),
        "{notices}"
    );
    let (_, scene) = http(addr, "GET", "/api/scene", "text/plain", b"").await;
    assert_eq!(
        scene["box"][0]["center"], wanted,
        "let go: the next session's scene too"
    );
    // Bad drags are refused with what and why; the box stays.
    for (bad, says) in [
        (
            json!({ "type": "move_box", "name": "nothing", "center": [0.4, 0.0, 0.1] }),
            "no box `nothing`",
        ),
        (
            json!({ "type": "move_box", "name": "box", "center": [40.0, 0.0, 0.1] }),
            "within 3 m",
        ),
        (
            json!({ "type": "move_box", "name": "box", "center": "here" }),
            "cannot understand",
        ),
        (
            // 0.30 m tall: its bottom 77 mm under the table top.
            json!({ "type": "move_box", "name": "box", "center": [0.45, -0.05, 0.073], "done": true }),
            "77 mm inside the table top",
        ),
        (
            // Its footprint over the base axis, its bottom on the table: into the base.
            json!({ "type": "move_box", "name": "box", "center": [0.05, 0.0, 0.15], "done": true }),
            "into the arm's base",
        ),
    ] {
        send(&mut socket, bad).await;
        let error = next(&mut socket, "error").await;
        assert!(error["message"].as_str().is_some_and(|m| m.contains(says)), "{error}");
    }
    let tick = next(&mut socket, "tick").await;
    assert_eq!(tick["lanes"][0]["box_centers"][0], wanted);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_target_older_than_the_staleness_limit_is_refused_with_its_age() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    // The page's clock runs 5 s ahead of the server's: it answers the clock message so.
    let clock = next(&mut socket, "clock").await;
    let server_ms = clock["server_ms"].as_f64().expect("the server's time");
    let ahead = 5000.0;
    let now_ms = || {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .expect("after 1970")
            .as_secs_f64()
            * 1e3
    };
    send(
        &mut socket,
        json!({ "type": "clock", "server_ms": server_ms, "client_ms": now_ms() + ahead }),
    )
    .await;
    // A target stamped 400 ms ago on the page's clock: refused, with its age and the limit.
    send(
        &mut socket,
        json!({ "type": "target", "p": [0.4, 0.1, 0.4], "sent_ms": now_ms() + ahead - 400.0 }),
    )
    .await;
    let refused = next(&mut socket, "error").await;
    let message = refused["message"].as_str().expect("a message");
    assert!(
        message.contains("max_age_ms = 150") && message.contains("ms after it was sent"),
        "{message}"
    );
    let age: f64 = message
        .split("arrived ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .expect("the age in the message");
    assert!((380.0..=450.0).contains(&age), "{message}");
    // A fresh one is applied: the reference goes towards it.
    let before = next(&mut socket, "tick").await["p_d"].clone();
    let started = Instant::now();
    loop {
        send(
            &mut socket,
            json!({ "type": "target", "p": [0.4, 0.1, 0.4], "sent_ms": now_ms() + ahead }),
        )
        .await;
        let tick = next(&mut socket, "tick").await;
        assert!(tick["lanes"].is_array());
        if tick["p_d"] != before {
            break;
        }
        assert!(
            started.elapsed() < Duration::from_secs(2),
            "a fresh target never moved the reference"
        );
    }
    // Sent fresh from an input 400 ms before (a camera frame the hand model took that long on):
    // applied, its latency counted from the input.
    let started = Instant::now();
    loop {
        let sent = now_ms() + ahead;
        send(
            &mut socket,
            json!({ "type": "target", "p": [0.42, 0.1, 0.4], "sent_ms": sent, "input_ms": sent - 400.0 }),
        )
        .await;
        let tick = next(&mut socket, "tick").await;
        let from_input = tick["lanes"][0]["latency"]["input_to_server_ms"].as_f64();
        if from_input.is_some_and(|ms| ms >= 400.0) {
            assert!(from_input.is_some_and(|ms| ms < 600.0), "{tick}");
            break;
        }
        assert!(
            started.elapsed() < Duration::from_secs(2),
            "no latency from the input 400 ms before: {tick}"
        );
    }
    // An input after the target was sent is another clock's stamp: refused, saying which field.
    let sent = now_ms() + ahead;
    send(
        &mut socket,
        json!({ "type": "target", "p": [0.42, 0.1, 0.4], "sent_ms": sent, "input_ms": sent + 50.0 }),
    )
    .await;
    let refused = next(&mut socket, "error").await;
    assert!(
        refused["message"].as_str().is_some_and(|m| m.contains("input_ms")),
        "{refused}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_live_targets_way_to_the_arm_is_stamped_stage_by_stage() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    let started = Instant::now();
    let latency = loop {
        send(&mut socket, json!({ "type": "target", "p": [0.45, 0.15, 0.45] })).await;
        let tick = next(&mut socket, "tick").await;
        let latency = tick["lanes"][0]["latency"].clone();
        if !latency.is_null() {
            break latency;
        }
        assert!(
            started.elapsed() < Duration::from_secs(3),
            "no latency stamps in 3 s: {tick}"
        );
    };
    let stage = |name: &str| latency[name].as_f64().unwrap_or_else(|| panic!("{name} in {latency}"));
    let period_ms = setup().period() * 1e3;
    // Read at the next tick (within a period), taken by the lane at once, and handed to the link
    // after the controller: the stages add up to the total.
    assert!(
        (0.0..=period_ms + 5.0).contains(&stage("target_to_tick_ms")),
        "{latency}"
    );
    let sum = stage("target_to_tick_ms") + stage("tick_to_lane_ms") + stage("controller_ms") + stage("link_ms");
    assert!((sum - stage("total_ms")).abs() < 0.05, "{latency}");
    assert!(stage("total_ms") < 2.0 * period_ms, "{latency}");
    // Then the simulated arm's sub-step on the command, the shield in it: no wait, a little work.
    assert!((0.0..5.0).contains(&stage("link_to_arm_ms")), "{latency}");
}

/// At the console's 500 Hz, a target is read by the next tick (2 ms) and reaches the link in
/// that tick with `direct` and with the MPC (which plans again every tick), shield on: the
/// median from the target's arrival to its command on the link is a few milliseconds, where at
/// 20 Hz it would be half a period (25 ms). A learned lane waits for its next τs tick.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn at_500_hz_a_target_reaches_the_link_within_a_tick() {
    let addr = start_server().await;
    let spec = json!({ "lanes": ["direct", "mpc", "drl"], "source": { "kind": "live" } });
    let (status, body) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{body}");
    let mut socket = websocket(addr).await;
    let period_ms = setup().live().period() * 1e3;
    assert_eq!(period_ms, 2.0);
    let mut totals: Vec<Vec<f64>> = vec![Vec::new(); 3];
    let mut reads: Vec<f64> = Vec::new();
    let mut seen: Vec<Option<f64>> = vec![None; 3];
    let started = Instant::now();
    let mut k = 0.0_f64;
    while started.elapsed() < Duration::from_secs(3) {
        // A new target every frame: the hand sweeps 10 cm back and forth in free space.
        k += 1.0;
        let x = 0.45 + 0.05 * (k * 0.2).sin();
        send(&mut socket, json!({ "type": "target", "p": [x, 0.15, 0.45] })).await;
        let tick = next(&mut socket, "tick").await;
        for (lane, frame) in tick["lanes"].as_array().expect("lanes").iter().enumerate().take(3) {
            let latency = &frame["latency"];
            let Some(total) = latency["total_ms"].as_f64() else {
                continue;
            };
            // Each new stamp once.
            if seen[lane] != Some(total) {
                seen[lane] = Some(total);
                totals[lane].push(total);
                if lane < 2 {
                    reads.push(latency["target_to_tick_ms"].as_f64().expect("stage"));
                }
            }
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (lane, name) in ["direct", "mpc"].iter().enumerate() {
        assert!(totals[lane].len() > 20, "{name}: {} stamps", totals[lane].len());
        let m = median(&mut totals[lane]);
        // The bench (`bench latency`, alone on the machine) measures 1.7 and 2.9 ms.
        assert!(m <= 4.0 * period_ms, "{name}: median {m} ms from target to link");
    }
    let read = median(&mut reads);
    assert!(read <= period_ms + 1.0, "a target waited {read} ms (median) for a tick");
    // The policy acts every τs: its stamps are up to a τs later.
    let drl = median(&mut totals[2]);
    assert!(drl <= 50.0 + 4.0 * period_ms, "drl: median {drl} ms");
}
