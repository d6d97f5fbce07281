//! Hostile input over the network: every bad trace of the parser's own tests, uploaded over
//! HTTP, is refused with the parser's reason and location; an upload over the size limit, an
//! oversized websocket message and a client that never reads cannot hurt the server or the
//! ticks; no request reaches a file outside what the server serves.

use std::time::{Duration, Instant};

use futures_util::SinkExt;
use shared_control::reference::{Location, Trace, TraceFormat};
use tokio::io::AsyncWriteExt;
use tokio_tungstenite::tungstenite::Message;

use crate::api::{http, next, start_server, websocket};

/// The bad traces of `tests/it/traces.rs`, in both formats.
const BAD: [(&str, &str); 14] = [
    ("text/csv", "t,x,y\n0,0,0\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,0.4,abc,0.3\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1\n"),
    ("text/csv", "t,x,y,z\n0.0,,0.1,0.2\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,NaN,0.1,0.3\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1,inf\n"),
    ("text/csv", "t,x,y,z\n-inf,0.4,0.1,0.2\n"),
    (
        "text/csv",
        "t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,0.4,0.1,0.3\n0.1,0.4,0.1,0.3\n",
    ),
    ("text/csv", "t,x,y,z\n1.0,0.4,0.1,0.3\n0.5,0.4,0.1,0.3\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1,0.3\n"),
    ("text/csv", "t,x,y,z\n0.0,0.4,0.1,0.3\n0.1,400,100,300\n"),
    (
        "application/json",
        r#"[{"t":0,"x":0.4,"y":0.1,"z":0.3},{"t":0.1,"x":0.4,"y":0.1,"#,
    ),
    (
        "application/json",
        r#"[{"t":0,"x":0.4,"y":0.1,"zz":0.3},{"t":0.1,"x":0.4,"y":0.1,"z":0.3}]"#,
    ),
    (
        "application/json",
        r#"[{"t":1,"x":0.4,"y":0.1,"z":0.3},{"t":0.5,"x":0.4,"y":0.1,"z":0.3}]"#,
    ),
];

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_bad_trace_is_refused_over_http_with_its_reason_and_place() {
    let addr = start_server().await;
    for (content_type, body) in BAD {
        let format = if content_type == "text/csv" {
            TraceFormat::Csv
        } else {
            TraceFormat::Json
        };
        let expected = Trace::parse(body.as_bytes(), format, "upload").expect_err("a bad trace");
        let (status, reply) = http(addr, "POST", "/api/traces", content_type, body.as_bytes()).await;
        assert_eq!(status, 400, "{body:?}: {reply}");
        let e = &reply["error"];
        assert_eq!(e["reason"], expected.problem.to_string(), "{body:?}");
        match expected.location {
            Location::Line { line, column } => {
                assert_eq!(e["line"], line, "{body:?}");
                assert_eq!(e["column"].as_u64(), column.map(|c| c as u64), "{body:?}");
            }
            Location::Sample(i) => assert_eq!(e["sample"], i, "{body:?}"),
            _ => {}
        }
    }
    // Nothing bad was stored; the server still answers.
    let (status, list) = http(addr, "GET", "/api/traces", "text/plain", b"").await;
    assert_eq!(status, 200);
    assert!(list.as_array().expect("list").iter().all(|t| t["kind"] == "builtin"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_upload_over_the_limit_is_refused_without_reading_it_all() {
    let addr = start_server().await;
    // Claim 60 MB (over the 50 MB limit) and send only the start: the answer comes at once.
    let mut stream = tokio::net::TcpStream::connect(addr).await.expect("connect");
    let head = format!(
        "POST /api/traces HTTP/1.1\r\nHost: {addr}\r\nContent-Type: text/csv\r\nContent-Length: 60000000\r\nConnection: close\r\n\r\nt,x,y,z\n"
    );
    stream.write_all(head.as_bytes()).await.expect("write");
    let mut response = vec![0u8; 4096];
    let n = tokio::time::timeout(
        Duration::from_secs(5),
        tokio::io::AsyncReadExt::read(&mut stream, &mut response),
    )
    .await
    .expect("an answer before the body is sent")
    .expect("read");
    let text = String::from_utf8_lossy(&response[..n]);
    assert!(text.starts_with("HTTP/1.1 413"), "{text}");
    assert!(text.contains("length limit"), "{text}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn oversized_messages_and_stalled_clients_leave_the_ticks_alone() {
    let addr = start_server().await;
    // A client that connects and never reads a frame.
    let stalled = websocket(addr).await;
    // A client that sends a message over the 16 KiB limit is disconnected.
    let mut rude = websocket(addr).await;
    let big = format!(r#"{{"type":"heartbeat","pad":"{}"}}"#, "x".repeat(20_000));
    rude.send(Message::text(big)).await.expect("send");
    let closed = tokio::time::timeout(Duration::from_secs(2), async {
        use futures_util::StreamExt;
        loop {
            match rude.next().await {
                None | Some(Err(_)) | Some(Ok(Message::Close(_))) => return true,
                Some(Ok(_)) => {}
            }
        }
    })
    .await;
    assert_eq!(closed, Ok(true), "the oversized sender is cut off");

    // Meanwhile a normal viewer gets every tick at the control rate for 3 s.
    let mut viewer = websocket(addr).await;
    let first = next(&mut viewer, "tick").await["k"].as_u64().expect("k");
    let started = Instant::now();
    let mut last = first;
    while started.elapsed() < Duration::from_secs(3) {
        last = next(&mut viewer, "tick").await["k"].as_u64().expect("k");
    }
    let ticks = last - first;
    let expected = 3.0 / crate::common::setup().live().period();
    assert!(
        (0.92 * expected..=1.04 * expected).contains(&(ticks as f64)),
        "{ticks} ticks in 3 s with a stalled client connected, not {expected}"
    );
    drop(stalled);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn no_path_leads_outside_what_is_served() {
    let addr = start_server().await;
    for path in [
        "/app/../../Cargo.toml",
        "/app/..%2F..%2FCargo.toml",
        "/app/%2e%2e/%2e%2e/etc/passwd",
        "/urdf/../Cargo.toml",
        "/api/recordings/..%2F..%2Fetc%2Fpasswd",
        "/api/traces/..%2F..%2Fetc%2Fpasswd",
    ] {
        let (status, body) = http(addr, "GET", path, "text/plain", b"").await;
        assert!(status == 400 || status == 404, "{path}: {status} {body}");
        let text = body.to_string();
        assert!(
            !text.contains("[package]") && !text.contains("root:"),
            "{path} leaked a file"
        );
    }
}

/// A console whose listener takes 64 connections, wants a request head within 1 s and a whole
/// request within 2 s.
async fn small_listener() -> std::net::SocketAddr {
    use shared_control::api::ConsoleOptions;
    use shared_control::api::listener::ListenerLimits;
    let options = ConsoleOptions {
        limits: ListenerLimits {
            max_connections: 64,
            header_timeout: Duration::from_secs(1),
            request_timeout: Duration::from_secs(2),
        },
        ..ConsoleOptions::default()
    };
    crate::api::start_console(
        crate::common::setup().controllers(&Default::default()).expect("policy"),
        options,
    )
    .await
}

/// Whether the server closed `stream` (a read returns end of file) within `within`.
async fn closed_by_server(stream: &mut tokio::net::TcpStream, within: Duration) -> bool {
    use tokio::io::AsyncReadExt;
    let mut buf = [0u8; 1024];
    let started = Instant::now();
    while started.elapsed() < within {
        match tokio::time::timeout(within, stream.read(&mut buf)).await {
            Ok(Ok(0)) | Ok(Err(_)) => return true,
            Ok(Ok(_)) => continue,
            Err(_) => return false,
        }
    }
    false
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn half_open_connections_cannot_lock_out_the_estop() {
    let addr = small_listener().await;
    // The operator's page holds its websocket before the flood.
    let mut page = websocket(addr).await;
    next(&mut page, "tick").await;
    let mut flood = Vec::new();
    for _ in 0..300 {
        let mut s = tokio::net::TcpStream::connect(addr).await.expect("connect");
        s.write_all(b"GET / HTTP/1.1\r\n").await.expect("half a request head");
        flood.push(s);
    }
    // The E-STOP over the page's websocket, and from a client that connects now.
    for socket in [&mut page, &mut websocket(addr).await] {
        let sent = Instant::now();
        crate::api::send(socket, serde_json::json!({ "type": "estop" })).await;
        let ack = next(socket, "estop").await;
        assert_eq!(ack["latched"], true);
        assert!(sent.elapsed() < Duration::from_millis(100), "{:?}", sent.elapsed());
    }
    let (status, body) = http(addr, "POST", "/api/estop", "application/json", b"").await;
    assert_eq!((status, body["latched"].as_bool()), (200, Some(true)), "{body}");
    // The server never held more than its cap, and a head that does not come is cut off.
    let last = flood.last_mut().expect("flood");
    assert!(closed_by_server(last, Duration::from_secs(3)).await, "header timeout");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_that_trickles_in_is_cut_off() {
    let addr = small_listener().await;
    let mut s = tokio::net::TcpStream::connect(addr).await.expect("connect");
    let head = format!(
        "POST /api/sessions HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{{"
    );
    s.write_all(head.as_bytes()).await.expect("head");
    let started = Instant::now();
    let mut response = Vec::new();
    use tokio::io::AsyncReadExt;
    loop {
        let mut buf = [0u8; 4096];
        tokio::select! {
            read = s.read(&mut buf) => match read {
                Ok(0) | Err(_) => break,
                Ok(n) => {
                    response.extend_from_slice(&buf[..n]);
                    if response.windows(4).any(|w| w == b"\r\n\r\n") { break; }
                }
            },
            () = tokio::time::sleep(Duration::from_millis(300)) => {
                let _ = s.write_all(b" ").await;
            }
        }
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "the request was not cut off"
        );
    }
    let text = String::from_utf8_lossy(&response);
    assert!(text.starts_with("HTTP/1.1 408"), "{text}");
    assert!(
        started.elapsed() >= Duration::from_millis(1900),
        "{:?}",
        started.elapsed()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn other_sites_and_rebound_names_cannot_drive_the_console() {
    use crate::api::http_with;
    let addr = start_server().await;
    let session = br#"{"lanes": ["direct"], "source": {"kind": "live"}}"#;
    // A cross-site "simple" request from a page on another origin.
    let (status, body) = http_with(
        addr,
        "POST",
        "/api/sessions",
        &[("Origin", "http://evil.example"), ("Content-Type", "text/plain")],
        session,
    )
    .await;
    assert_eq!(status, 403, "{body}");
    assert!(
        body["error"]["message"]
            .as_str()
            .is_some_and(|m| m.contains("own page")),
        "{body}"
    );
    // The console's own page may.
    let own = format!("http://{addr}");
    let (status, body) = http_with(
        addr,
        "POST",
        "/api/sessions",
        &[("Origin", own.as_str()), ("Content-Type", "application/json")],
        session,
    )
    .await;
    assert_eq!(status, 201, "{body}");
    // DNS rebinding: evil.example resolving to 127.0.0.1 is same-origin with itself, but the
    // console does not answer to that name, for REST or the websocket.
    let mut stream = tokio::net::TcpStream::connect(addr).await.expect("connect");
    let head = "GET /ws HTTP/1.1\r\nHost: evil.example:8080\r\nOrigin: http://evil.example:8080\r\n\
                Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n\
                Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n";
    stream.write_all(head.as_bytes()).await.expect("write");
    let mut reply = vec![0u8; 1024];
    use tokio::io::AsyncReadExt;
    let n = stream.read(&mut reply).await.expect("reply");
    let reply = String::from_utf8_lossy(&reply[..n]);
    assert!(reply.starts_with("HTTP/1.1 403"), "{reply}");
    assert!(reply.contains("--allow-host evil.example"), "{reply}");
    let (status, _) = http_with(addr, "GET", "/api/scene", &[("Host", "evil.example")], b"").await;
    assert_eq!(status, 403);
}

/// Reads `socket` until it closes; the reasons the server gave (its error messages and the close
/// frame's), or `None` if it stays open for `within`.
async fn closing_words(socket: &mut crate::api::Socket, within: Duration) -> Option<Vec<String>> {
    use futures_util::StreamExt;
    let mut words = Vec::new();
    let deadline = Instant::now() + within;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match tokio::time::timeout(left, socket.next()).await {
            Err(_) => return None,
            Ok(None | Some(Err(_))) => return Some(words),
            Ok(Some(Ok(Message::Close(frame)))) => {
                words.extend(frame.map(|f| f.reason.to_string()));
                return Some(words);
            }
            Ok(Some(Ok(Message::Text(text)))) => {
                let value: serde_json::Value = serde_json::from_str(text.as_str()).unwrap_or_default();
                if value["type"] == "error" {
                    words.push(value["message"].as_str().unwrap_or_default().to_owned());
                }
            }
            Ok(Some(Ok(_))) => {}
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn three_hundred_idle_sockets_never_keep_the_operator_out() {
    let addr = small_listener().await;
    // 300 websockets that never read nor send, opened one after the other (N1: 240 of them held
    // every seat, and the operator's page got 503).
    let mut idle = Vec::new();
    for _ in 0..300 {
        idle.push(websocket(addr).await);
    }
    // The operator's page connects, and gets ticks.
    let mut page = websocket(addr).await;
    next(&mut page, "tick").await;
    // Its seat came from the longest-connected viewer, which was told why.
    let words = closing_words(&mut idle[0], Duration::from_secs(2)).await;
    let words = words.expect("the oldest idle socket was closed");
    assert!(
        words.iter().any(|w| w.contains("gave its seat up to a new one")),
        "{words:?}"
    );
    // The newest idle ones still hold their seats.
    assert!(
        closing_words(&mut idle[299], Duration::from_millis(300))
            .await
            .is_none()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_file_name_of_a_megabyte_is_cut_and_the_list_stays_small() {
    let addr = start_server().await;
    let name = format!("{}.csv", "n".repeat(1 << 20));
    let mut body = Vec::new();
    body.extend_from_slice(b"--BOUNDARY\r\nContent-Disposition: form-data; name=\"file\"; filename=\"");
    body.extend_from_slice(name.as_bytes());
    body.extend_from_slice(
        b"\"\r\nContent-Type: text/csv\r\n\r\nt,x,y,z\n0,0.4,0.1,0.3\n1,0.4,0.1,0.3\n\r\n--BOUNDARY--\r\n",
    );
    let (status, reply) = http(
        addr,
        "POST",
        "/api/traces",
        "multipart/form-data; boundary=BOUNDARY",
        &body,
    )
    .await;
    assert!(
        status == 201 || status == 400,
        "a megabyte name is cut or refused: {status} {}",
        reply.to_string().len()
    );
    if status == 201 {
        let kept = reply["name"].as_str().expect("a name");
        assert!(kept.len() <= 255 && kept.starts_with("nnn"), "{} bytes", kept.len());
    }
    let (status, list) = http(addr, "GET", "/api/traces", "text/plain", b"").await;
    assert_eq!(status, 200);
    let bytes = list.to_string().len();
    assert!(bytes < 64 * 1024, "GET /api/traces is {bytes} bytes");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_estop_flood_costs_a_quiet_viewer_no_tick_and_the_ack_stays_fast() {
    let addr = start_server().await;
    let mut quiet = websocket(addr).await;
    let mut probe = websocket(addr).await;
    next(&mut quiet, "tick").await;
    // 50 viewers send E-STOPs as fast as their sockets take them (N3: each one was broadcast).
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let mut flooders = Vec::new();
    for _ in 0..50 {
        let mut socket = websocket(addr).await;
        let stop = stop.clone();
        flooders.push(tokio::spawn(async move {
            use futures_util::StreamExt;
            let estop = Message::text(r#"{"type":"estop"}"#);
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                if socket.send(estop.clone()).await.is_err() {
                    break;
                }
                // Take what comes back now and then, as a client would.
                while let Ok(Some(_)) = tokio::time::timeout(Duration::ZERO, socket.next()).await {}
            }
        }));
    }
    // Meanwhile: the quiet viewer's ticks, and the probe's E-STOP acknowledgements (each a
    // first, not a repeat the server answers from its last acknowledgement).
    let probing = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let counting = {
        let probing = probing.clone();
        tokio::spawn(async move {
            let stride = shared_control::live::viewer_stride(crate::common::setup().live().period());
            let first = next(&mut quiet, "tick").await["k"].as_u64().expect("k");
            let mut last = first;
            let mut gaps = 0;
            while probing.load(std::sync::atomic::Ordering::Relaxed) {
                let k = next(&mut quiet, "tick").await["k"].as_u64().expect("k");
                // A frame may wait up to a stride for the lanes; one more is a frame lost.
                gaps += usize::from(k >= last + 2 * stride);
                last = k;
            }
            (last - first, gaps)
        })
    };
    let mut acks = Vec::new();
    for _ in 0..40 {
        tokio::time::sleep(Duration::from_millis(260)).await;
        let sent = Instant::now();
        crate::api::send(&mut probe, serde_json::json!({ "type": "estop" })).await;
        next(&mut probe, "estop").await;
        acks.push(sent.elapsed());
    }
    probing.store(false, std::sync::atomic::Ordering::Relaxed);
    let (ticks, gaps) = counting.await.expect("counted");
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    for f in flooders {
        let _ = f.await;
    }
    acks.sort();
    let (median, p99) = (acks[acks.len() / 2], acks[acks.len() * 99 / 100]);
    eprintln!(
        "E-STOP under a flood of 50: ack median {median:?}, p99 {p99:?}; quiet viewer {ticks} ticks, {gaps} gaps"
    );
    assert_eq!(gaps, 0, "the quiet viewer lost ticks ({ticks} of them seen)");
    // The flood and this test's own clients share the machine's cores with the server (and
    // with the other tests): `bench estop --flood` measures it alone.
    assert!(median < Duration::from_millis(5), "ack median {median:?} (p99 {p99:?})");
    assert!(p99 < Duration::from_millis(50), "ack p99 {p99:?} (median {median:?})");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn thirty_thousand_let_go_drags_rebuild_the_controllers_at_the_limit_rate() {
    let addr = start_server().await;
    let mut viewer = websocket(addr).await;
    let mut dragger = websocket(addr).await;
    next(&mut viewer, "tick").await;
    let started = Instant::now();
    let drag = Message::text(r#"{"type":"move_box","name":"box","center":[0.45,0.1,0.15],"done":true}"#);
    for _ in 0..30_000 {
        dragger.send(drag.clone()).await.expect("send");
    }
    // The viewer's scene events over the flood and a second after it.
    let deadline = Instant::now() + Duration::from_secs(1);
    let mut scenes = 0;
    let mut ticks = 0;
    use futures_util::StreamExt;
    while let Ok(Some(Ok(message))) =
        tokio::time::timeout(deadline.saturating_duration_since(Instant::now()), viewer.next()).await
    {
        if let Message::Text(text) = message {
            let value: serde_json::Value = serde_json::from_str(text.as_str()).expect("JSON");
            scenes += usize::from(value["type"] == "scene");
            ticks += usize::from(value["type"] == "tick");
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    let limit = (5.0 * seconds).ceil() as usize + 5;
    assert!(
        scenes <= limit,
        "{scenes} scene events in {seconds:.1} s (at most {limit})"
    );
    assert!(scenes >= 1, "the first drag let go is applied");
    assert!(ticks > 0, "ticks go on");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_largest_valid_scene_is_accepted_over_rest() {
    use shared_control::scene::motion::MAX_WAYPOINTS;
    use shared_control::scene::{BoxObstacle, BoxPath, MAX_BOX_NAME, MAX_BOXES, PathEnd, Scene, Table, Waypoint};
    let addr = start_server().await;
    // 16 boxes of 64-character names (four bytes each), each along 256 waypoints, numbers at
    // full precision, pretty-printed.
    let boxes = (0..MAX_BOXES)
        .map(|i| {
            let name: String = std::iter::repeat_n('𝔅', MAX_BOX_NAME - 2)
                .chain(format!("{i:02}").chars())
                .collect();
            let x = 0.3 + 0.0271828182845904 * i as f64;
            let center = nalgebra::Point3::new(x, 0.3141592653589793, 0.1000000000000001);
            let waypoints = (1..=MAX_WAYPOINTS)
                .map(|k| Waypoint {
                    t: 0.1234567890123456 * k as f64,
                    center: nalgebra::Point3::new(
                        x,
                        0.3141592653589793 + 0.0001234567890123 * k as f64,
                        0.1000000000000001,
                    ),
                })
                .collect();
            BoxObstacle {
                name,
                center,
                size: nalgebra::Vector3::new(0.0512345678901234, 0.0512345678901234, 0.2000000000000001),
                velocity: nalgebra::Vector3::zeros(),
                path: Some(BoxPath {
                    waypoints,
                    then: PathEnd::BackAndForth,
                }),
            }
        })
        .collect();
    let scene = Scene {
        table: Some(Table { height: 0.0 }),
        boxes,
    };
    let body = serde_json::to_string_pretty(&scene).expect("JSON");
    assert!(body.len() > 64 * 1024, "{} bytes: over the old limit", body.len());
    let (status, reply) = http(addr, "PUT", "/api/scene", "application/json", body.as_bytes()).await;
    assert_eq!(status, 200, "{} bytes: {reply}", body.len());
}
