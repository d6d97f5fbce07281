//! Operator authority: the lease itself (claims, renewal, lapse, release, REST checks), and a
//! console with a token: viewers watch but cannot drive, one operator at a time, REST changes
//! need the lease or the token, anyone may e-stop; the websocket refuses foreign origins and
//! rate-limits live targets.

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use serde_json::json;
use shared_control::api::ConsoleOptions;
use shared_control::api::authority::{Access, Authority, AuthorityError, LEASE_TIMEOUT};
use tokio_tungstenite::tungstenite::client::IntoClientRequest;

use crate::api::{Socket, http_with, next, send, start_console, websocket};
use crate::common::setup;

const TOKEN: &str = "correct-horse-battery";

#[test]
fn one_lease_at_a_time_renewed_lapsing_and_released() {
    let authority = Authority::new(Access::Token(TOKEN.into()));
    let t0 = Instant::now();
    assert_eq!(authority.claim(None, "a", t0), Err(AuthorityError::BadToken));
    assert_eq!(
        authority.claim(Some("wrong-token"), "a", t0),
        Err(AuthorityError::BadToken)
    );
    let a = authority
        .claim(Some(TOKEN), "the client at A", t0)
        .expect("A takes control");
    match authority.claim(Some(TOKEN), "b", t0 + Duration::from_millis(500)) {
        Err(AuthorityError::Held { holder, lapses_in_s }) => {
            assert_eq!(holder, "the client at A");
            assert!((lapses_in_s - 1.5).abs() < 1e-6, "{lapses_in_s}");
        }
        other => panic!("a second operator must be refused, got {other:?}"),
    }
    // Renewal keeps it; REST with the lease passes, without it is refused while held.
    let t1 = t0 + LEASE_TIMEOUT - Duration::from_millis(100);
    authority.renew(&a, t1).expect("renewed");
    assert_eq!(authority.check(Some(&a), None, t1), Ok(()));
    assert!(matches!(
        authority.check(None, Some(TOKEN), t1),
        Err(AuthorityError::Held { .. })
    ));
    assert_eq!(authority.check(None, None, t1), Err(AuthorityError::BadToken));
    // Not renewed for LEASE_TIMEOUT: it lapses, and B may take over; A's lease is gone.
    let t2 = t1 + LEASE_TIMEOUT;
    assert_eq!(authority.status(t2).operator, None);
    let b = authority.claim(Some(TOKEN), "b", t2).expect("B takes control");
    assert!(authority.renew(&a, t2).is_err());
    authority.release(&a);
    assert_eq!(
        authority.status(t2).operator.as_deref(),
        Some("b"),
        "A cannot release B's lease"
    );
    authority.release(&b);
    assert_eq!(
        authority.check(None, Some(TOKEN), t2),
        Ok(()),
        "free: the token suffices"
    );

    // Open access: no token needed, but still one operator.
    let open = Authority::new(Access::Open);
    let x = open.claim(None, "x", t0).expect("open claim");
    assert!(open.claim(None, "y", t0).is_err());
    assert!(open.check(None, None, t0).is_err());
    assert_eq!(open.check(Some(&x), None, t0), Ok(()));
}

async fn token_server() -> SocketAddr {
    let options = ConsoleOptions {
        access: Access::Token(TOKEN.into()),
        ..ConsoleOptions::default()
    };
    start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        options,
    )
    .await
}

/// The next authority message.
async fn authority(socket: &mut Socket) -> serde_json::Value {
    next(socket, "authority").await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_a_token_viewers_watch_and_one_operator_drives() {
    let addr = token_server().await;
    let mut viewer = websocket(addr).await;
    let hello = authority(&mut viewer).await;
    assert_eq!(hello["role"], "viewer");
    assert_eq!(hello["token_required"], true);
    // Viewers get every frame but cannot drive.
    next(&mut viewer, "tick").await;
    send(&mut viewer, json!({ "type": "target", "p": [0.4, 0.1, 0.4] })).await;
    let refused = next(&mut viewer, "error").await;
    assert!(
        refused["message"].as_str().expect("text").contains("viewer"),
        "{refused}"
    );
    send(&mut viewer, json!({ "type": "claim", "token": "guess-guess" })).await;
    let refused = next(&mut viewer, "error").await;
    assert!(
        refused["message"].as_str().expect("text").contains("token"),
        "{refused}"
    );

    // The operator claims with the token.
    let mut operator = websocket(addr).await;
    authority(&mut operator).await;
    send(&mut operator, json!({ "type": "claim", "token": TOKEN })).await;
    let granted = authority(&mut operator).await;
    assert_eq!(granted["role"], "operator");
    let lease = granted["lease"].as_str().expect("lease").to_owned();
    // A second client with the token is refused while the lease is held, and told by whom.
    send(&mut viewer, json!({ "type": "claim", "token": TOKEN })).await;
    let refused = next(&mut viewer, "error").await;
    assert!(
        refused["message"].as_str().expect("text").contains("is the operator"),
        "{refused}"
    );

    // REST changes: refused without credentials, refused with the token while someone holds
    // control, accepted with the operator's lease.
    let spec = json!({ "lanes": ["mpc"], "source": { "kind": "trace", "id": "set1:0" } }).to_string();
    let post = |headers: Vec<(&'static str, String)>| {
        let spec = spec.clone();
        async move {
            let mut all: Vec<(&str, &str)> = vec![("Content-Type", "application/json")];
            all.extend(headers.iter().map(|(k, v)| (*k, v.as_str())));
            http_with(addr, "POST", "/api/sessions", &all, spec.as_bytes()).await
        }
    };
    assert_eq!(post(vec![]).await.0, 401);
    let bearer = format!("Bearer {TOKEN}");
    assert_eq!(post(vec![("Authorization", bearer.clone())]).await.0, 409);
    let (status, body) = post(vec![("X-Operator-Lease", lease.clone())]).await;
    assert_eq!(status, 201, "{body}");
    // Reading is open to all.
    let (status, _) = http_with(addr, "GET", "/api/sessions", &[], b"").await;
    assert_eq!(status, 200);

    // Anyone may stop the arms.
    send(&mut viewer, json!({ "type": "estop" })).await;
    let deadline = Instant::now() + Duration::from_secs(2);
    while next(&mut viewer, "session").await["event"] != "estop" {
        assert!(Instant::now() < deadline, "no e-stop event");
    }

    // The operator leaves: control is free at once, and the token alone works for REST again.
    drop(operator);
    let deadline = Instant::now() + Duration::from_secs(2);
    loop {
        let (_, status) = http_with(addr, "GET", "/api/authority", &[], b"").await;
        if status["operator"].is_null() {
            break;
        }
        assert!(Instant::now() < deadline, "the lease outlived its connection: {status}");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert_eq!(post(vec![("Authorization", bearer)]).await.0, 201);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn foreign_origins_are_refused_and_targets_are_rate_limited() {
    let addr = token_server().await;
    let foreign = {
        let mut request = format!("ws://{addr}/ws").into_client_request().expect("request");
        request
            .headers_mut()
            .insert("Origin", "http://evil.example".parse().expect("header"));
        tokio_tungstenite::connect_async(request).await
    };
    assert!(foreign.is_err(), "a page from another origin must not connect");
    let mut own = format!("ws://{addr}/ws").into_client_request().expect("request");
    own.headers_mut()
        .insert("Origin", format!("http://{addr}").parse().expect("header"));
    let (mut socket, _) = tokio_tungstenite::connect_async(own)
        .await
        .expect("same origin connects");
    authority(&mut socket).await;
    send(&mut socket, json!({ "type": "claim", "token": TOKEN })).await;
    assert_eq!(authority(&mut socket).await["role"], "operator");

    // 400 targets at once: the budget is 200 per second; one error, not 200.
    for i in 0..400 {
        let y = 0.1 + 0.0001 * f64::from(i);
        send(&mut socket, json!({ "type": "target", "p": [0.4, y, 0.4] })).await;
    }
    let limited = next(&mut socket, "error").await;
    assert!(
        limited["message"].as_str().expect("text").contains("per second"),
        "{limited}"
    );
    let mut more_errors = Vec::new();
    let until = Instant::now() + Duration::from_millis(300);
    while Instant::now() < until {
        use futures_util::StreamExt;
        if let Ok(Some(Ok(m))) = tokio::time::timeout(Duration::from_millis(50), socket.next()).await
            && let Ok(text) = m.to_text()
            && serde_json::from_str::<serde_json::Value>(text).is_ok_and(|v| v["type"] == "error")
        {
            more_errors.push(text.to_owned());
        }
    }
    assert!(
        more_errors.is_empty(),
        "one complaint per second at most: {more_errors:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_operator_is_named_as_it_asks_and_a_bad_name_is_refused() {
    let addr = token_server().await;
    let mut viewer = websocket(addr).await;
    authority(&mut viewer).await;
    let mut operator = websocket(addr).await;
    authority(&mut operator).await;
    // A name with a control character, or too long, is refused with what a name must be.
    for bad in ["Al\u{7}ice", &"x".repeat(41), "   "] {
        send(&mut operator, json!({ "type": "claim", "token": TOKEN, "name": bad })).await;
        let refused = next(&mut operator, "error").await;
        assert!(
            refused["message"]
                .as_str()
                .expect("text")
                .contains("printable characters"),
            "{refused}"
        );
    }
    send(
        &mut operator,
        json!({ "type": "claim", "token": TOKEN, "name": " Alice " }),
    )
    .await;
    assert_eq!(authority(&mut operator).await["role"], "operator");
    // The others read who drives by that name, and where from.
    let (_, status) = http_with(addr, "GET", "/api/authority", &[], b"").await;
    assert_eq!(status["operator"], "Alice at 127.0.0.1", "{status}");
    send(&mut viewer, json!({ "type": "claim", "token": TOKEN })).await;
    let refused = next(&mut viewer, "error").await;
    assert!(
        refused["message"]
            .as_str()
            .expect("text")
            .starts_with("Alice at 127.0.0.1 is the operator"),
        "{refused}"
    );
    // Without a name, a client is numbered.
    let mut third = websocket(addr).await;
    authority(&mut third).await;
    send(&mut operator, json!({ "type": "release" })).await;
    // The release is handled on the operator's connection; give it that moment.
    tokio::time::sleep(Duration::from_millis(200)).await;
    send(&mut third, json!({ "type": "claim", "token": TOKEN })).await;
    assert_eq!(authority(&mut third).await["role"], "operator");
    let (_, status) = http_with(addr, "GET", "/api/authority", &[], b"").await;
    let name = status["operator"].as_str().expect("a holder");
    assert!(name.starts_with("client ") && name.ends_with(" at 127.0.0.1"), "{name}");
}
