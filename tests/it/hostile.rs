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
    assert!(
        (55..=62).contains(&ticks),
        "{ticks} ticks in 3 s with a stalled client connected"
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
