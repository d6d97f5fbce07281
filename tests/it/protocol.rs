//! The page's copy of the wire protocol (`web/src/protocol.ts`) against what the server really
//! sends: every field of every message and REST body the page reads, no more and no fewer. A
//! field added on one side only fails here.

use std::collections::BTreeSet;

use serde_json::{Value, json};

use crate::api::{http, next, send, send_json, start_server, websocket};

/// The fields of `export interface NAME { … }` in protocol.ts (optional ones included).
fn interface(name: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/web/src/protocol.ts"))
        .expect("protocol.ts is readable");
    let start = text
        .find(&format!("export interface {name} {{"))
        .unwrap_or_else(|| panic!("protocol.ts has no interface {name}"));
    let body = &text[start..];
    let body = &body[body.find('{').expect("{") + 1..body.find("\n}").expect("}")];
    body.lines()
        .filter_map(|line| {
            let field = line.trim().split(':').next()?.trim().trim_end_matches('?');
            (!field.is_empty() && !field.starts_with("/*") && !field.starts_with("//") && !field.starts_with('*'))
                .then(|| field.to_owned())
        })
        .collect()
}

fn keys(value: &Value) -> BTreeSet<String> {
    value
        .as_object()
        .unwrap_or_else(|| panic!("an object: {value}"))
        .keys()
        .cloned()
        .collect()
}

fn same(name: &str, value: &Value) {
    assert_eq!(
        interface(name),
        keys(value),
        "protocol.ts `{name}` against the server's {value}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_pages_protocol_types_match_what_the_server_sends() {
    let addr = start_server().await;
    let mut socket = websocket(addr).await;
    same("AuthorityMessage", &next(&mut socket, "authority").await);
    let tick = next(&mut socket, "tick").await;
    same("TickFrame", &tick);
    same("SessionStatus", &tick["session"]);
    same("LaneFrame", &tick["lanes"][0]);
    same("RewardTerms", &tick["lanes"][0]["reward"]);
    send(&mut socket, json!({ "type": "nonsense" })).await;
    same("ErrorEvent", &next(&mut socket, "error").await);
    let (code, _) = send_json(
        addr,
        "POST",
        "/api/sessions",
        &json!({ "lanes": ["direct"], "source": { "kind": "trace", "id": "set1:0" } }),
    )
    .await;
    assert_eq!(code, 201);
    same("SessionEvent", &next(&mut socket, "session").await);
    let (code, _) = send_json(
        addr,
        "POST",
        "/api/sessions",
        &json!({ "lanes": ["direct"], "shield": [true], "source": { "kind": "trace", "id": "set1:0" } }),
    )
    .await;
    assert_eq!(code, 201);
    let intervention = loop {
        let tick = next(&mut socket, "tick").await;
        let lane = &tick["lanes"][0];
        if !lane["intervention"].is_null() {
            break lane["intervention"].clone();
        }
    };
    same("Intervention", &intervention);
    let (code, _) = send_json(
        addr,
        "POST",
        "/api/sessions",
        &json!({ "lanes": ["hybrid"], "source": { "kind": "trace", "id": "set1:0" } }),
    )
    .await;
    assert_eq!(code, 201);
    let watch = loop {
        let tick = next(&mut socket, "tick").await;
        let lane = &tick["lanes"][0];
        if !lane["watch"].is_null() {
            break lane["watch"].clone();
        }
    };
    same("Watch", &watch);
    send(&mut socket, json!({ "type": "estop" })).await;
    same("EstopAck", &next(&mut socket, "estop").await);

    let (_, model) = http(addr, "GET", "/api/model", "text/plain", b"").await;
    same("Model", &model);
    let (_, traces) = http(addr, "GET", "/api/traces", "text/plain", b"").await;
    same("TraceInfo", &traces[0]);
    let (_, controllers) = http(addr, "GET", "/api/controllers", "text/plain", b"").await;
    same("Controller", &controllers[0]);
    let (_, scene) = http(addr, "GET", "/api/scene", "text/plain", b"").await;
    same("Scene", &scene);
    let (code, _) = send_json(addr, "PUT", "/api/scene", &scene).await;
    assert_eq!(code, 200);
    let event = next(&mut socket, "scene").await;
    same("SceneEvent", &event);
    same("Scene", &event["scene"]);
    let (_, refused) = http(addr, "POST", "/api/traces", "text/csv", b"t,x,y\n").await;
    same("UploadError", &refused["error"]);
}
