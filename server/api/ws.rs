//! The websocket `/ws`. Server → client: every tick frame of the running session (JSON, see
//! the README's protocol section), session events, and errors about this client's own messages.
//! Client → server: the live target, heartbeats, e-stop and session commands. A message that
//! cannot be understood gets an error reply naming what was wrong; the connection stays open.

use std::sync::Arc;

use axum::extract::State;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::response::Response;
use nalgebra::Point3;
use serde::Deserialize;
use tokio::sync::broadcast::error::RecvError;

use super::Console;
use super::session::lock;
use crate::reference::MAX_REACH_M;

/// Largest client message accepted (bytes).
const MAX_MESSAGE_BYTES: usize = 16 * 1024;

/// What a client may send.
#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase")]
enum ClientMessage {
    /// The live reference p_d (m, robot base frame); also counts as a heartbeat.
    Target { p: [f64; 3] },
    /// "The operator is here": a live session holds its arms 0.5 s after the last one.
    Heartbeat,
    /// Stop every arm now.
    Estop,
    /// Session control: `{"type": "session", "command": "play" | "pause" | "stop" | "seek" |
    /// "speed", "t": …, "speed": …}`.
    Session {
        command: String,
        t: Option<f64>,
        speed: Option<f64>,
    },
}

pub async fn upgrade(State(console): State<Arc<Console>>, ws: WebSocketUpgrade) -> Response {
    ws.max_message_size(MAX_MESSAGE_BYTES)
        .on_upgrade(move |socket| connection(console, socket))
}

fn error_message(message: &str) -> Message {
    Message::text(serde_json::json!({ "type": "error", "message": message }).to_string())
}

async fn connection(console: Arc<Console>, mut socket: WebSocket) {
    let mut frames = console.subscribe();
    loop {
        tokio::select! {
            frame = frames.recv() => match frame {
                Ok(text) => {
                    if socket.send(Message::text(text.as_ref())).await.is_err() {
                        break;
                    }
                }
                // This client fell behind: it misses frames, the ticks do not wait for it.
                Err(RecvError::Lagged(_)) => continue,
                Err(RecvError::Closed) => break,
            },
            incoming = socket.recv() => match incoming {
                Some(Ok(Message::Text(text))) => {
                    if let Err(message) = handle(&console, text.as_str())
                        && socket.send(error_message(&message)).await.is_err()
                    {
                        break;
                    }
                }
                Some(Ok(Message::Binary(_))) => {
                    if socket.send(error_message("binary messages are not understood; send JSON text")).await.is_err() {
                        break;
                    }
                }
                Some(Ok(_)) => {}
                Some(Err(_)) | None => break,
            },
        }
    }
}

/// Applies one client message; the error text goes back to the client.
fn handle(console: &Console, text: &str) -> Result<(), String> {
    let message: ClientMessage =
        serde_json::from_str(text).map_err(|e| format!("cannot understand the message: {e}"))?;
    let now = std::time::Instant::now();
    match message {
        ClientMessage::Target { p } => {
            let target = Point3::from(p);
            if !target.iter().all(|v| v.is_finite()) {
                return Err(format!("target {p:?} is not finite; ignored"));
            }
            if target.coords.norm() > MAX_REACH_M {
                return Err(format!(
                    "target {p:?} is {:.2} m from the base, farther than {MAX_REACH_M} m; ignored",
                    target.coords.norm()
                ));
            }
            let mut operator = lock(&console.operator);
            operator.target = target;
            operator.last_heartbeat = Some(now);
        }
        ClientMessage::Heartbeat => lock(&console.operator).last_heartbeat = Some(now),
        ClientMessage::Estop => console.estop(),
        ClientMessage::Session { command, t, speed } => {
            console
                .with_session(0, |s| s.command(&command, t, speed))
                .map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}
