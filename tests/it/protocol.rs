//! The page's copy of the wire protocol (`web/src/protocol.ts`) against what the server really
//! sends: every field of every message and REST body the page reads, no more and no fewer. A
//! field added on one side only fails here.

use std::collections::BTreeSet;

use serde_json::{Value, json};

use crate::api::{http, next, send, send_json, start_server, websocket};

/// The lines of `export interface NAME { … }` in protocol.ts that declare a field, without
/// the comments between them.
fn interface_lines(name: &str) -> Vec<String> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/web/src/protocol.ts"))
        .expect("protocol.ts is readable");
    let start = text
        .find(&format!("export interface {name} {{"))
        .unwrap_or_else(|| panic!("protocol.ts has no interface {name}"));
    let body = &text[start..];
    let body = &body[body.find('{').expect("{") + 1..body.find("\n}").expect("}")];
    body.lines()
        .map(str::trim)
        .filter(|line| !line.is_empty() && !line.starts_with("/*") && !line.starts_with("//") && !line.starts_with('*'))
        .map(str::to_owned)
        .collect()
}

/// The fields of `export interface NAME { … }` in protocol.ts (optional ones included).
fn interface(name: &str) -> BTreeSet<String> {
    typed_fields(name).into_iter().map(|(field, _, _)| field).collect()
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
    same("ClockEvent", &next(&mut socket, "clock").await);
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

/// The fields of protocol.ts's interface `name` with their TypeScript types, and whether each is
/// optional.
fn typed_fields(name: &str) -> Vec<(String, String, bool)> {
    interface_lines(name)
        .iter()
        .filter_map(|line| {
            let (field, ty) = line.split_once(':')?;
            let field = field.trim();
            Some((
                field.trim_end_matches('?').to_owned(),
                ty.trim().trim_end_matches(';').to_owned(),
                field.ends_with('?'),
            ))
        })
        .collect()
}

/// Every value protocol.ts's type `ty` allows, one per literal of a union of string literals.
fn examples(ty: &str) -> Vec<Value> {
    match ty {
        "Vec3" => vec![json!([0.4, 0.1, 0.3])],
        "number" => vec![json!(1.5)],
        "string" => vec![json!("box")],
        "boolean" => vec![json!(true)],
        literals => literals
            .split('|')
            .map(|l| {
                let l = l.trim();
                assert!(
                    l.starts_with('"') && l.ends_with('"'),
                    "type `{ty}` has no example here"
                );
                json!(l.trim_matches('"'))
            })
            .collect(),
    }
}

/// What the page may send (protocol.ts's `ClientMessage`) is exactly what the server's parser
/// takes: each message with all its fields parses, with only its required ones too, without any
/// required one it is refused, and so is it with a field protocol.ts does not name.
#[test]
fn what_the_page_may_send_is_what_the_server_parses() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/web/src/protocol.ts"))
        .expect("protocol.ts is readable");
    let union = &text[text
        .find("export type ClientMessage =")
        .expect("the ClientMessage union")..];
    let union = &union[..union.find(';').expect(";")];
    let names: Vec<&str> = union
        .trim_start_matches("export type ClientMessage =")
        .split('|')
        .map(str::trim)
        .filter(|name| !name.is_empty())
        .collect();
    assert!(names.len() >= 9, "{names:?}");
    let parses = |message: &Value| shared_control::api::ClientMessage::parse(&message.to_string());
    let mut types = BTreeSet::new();
    for name in names {
        let fields = typed_fields(name);
        let variants: Vec<Value> = fields.iter().fold(vec![json!({})], |messages, (field, ty, _)| {
            messages
                .iter()
                .flat_map(|m| {
                    examples(ty).into_iter().map(move |v| {
                        let mut m = m.clone();
                        m[field.as_str()] = v;
                        m
                    })
                })
                .collect()
        });
        for full in variants {
            types.insert(full["type"].as_str().expect("a type").to_owned());
            assert!(parses(&full).is_ok(), "{name}: {full} is refused: {:?}", parses(&full));
            let mut required = full.clone();
            for (field, _, optional) in &fields {
                if *optional {
                    required.as_object_mut().expect("an object").remove(field);
                }
            }
            assert!(parses(&required).is_ok(), "{name}: {required} is refused");
            for (field, _, optional) in &fields {
                if !optional {
                    let mut short = full.clone();
                    short.as_object_mut().expect("an object").remove(field);
                    assert!(parses(&short).is_err(), "{name}: {short} is taken without `{field}`");
                }
            }
            let mut extra = full.clone();
            extra["unknown_field"] = json!(1);
            assert!(
                parses(&extra).is_err(),
                "{name}: {extra} is taken with a field protocol.ts lacks"
            );
        }
    }
    assert_eq!(
        types,
        [
            "claim",
            "clock",
            "estop",
            "heartbeat",
            "move_box",
            "release",
            "session",
            "target"
        ]
        .map(str::to_owned)
        .into(),
        "every kind of message the server takes is in protocol.ts"
    );
}
