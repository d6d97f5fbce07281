//! What the console sends its clients on the websocket, as one tagged enum: every message a page
//! can receive has its type here, `"type"` names its variant, and `web/src/protocol.ts` is its
//! TypeScript copy (`tests/it/protocol.rs` fails on any field added on one side only).

use std::sync::Arc;

use nalgebra::Point3;
use serde::Serialize;

use super::{LaneFrame, SessionStatus};
use crate::scene::Scene;

/// A message to websocket clients.
#[derive(Debug, Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum ServerMessage<'a> {
    /// Every control period of the running session: the reference and what each lane reached.
    Tick(TickFrame<'a>),
    /// The running session started, finished or was e-stopped.
    Session {
        event: SessionEvent,
        session: &'a SessionStatus,
    },
    /// The scene was replaced (`PUT /api/scene`), or a box dragged in the running session was
    /// let go (`move_box` with `done`): every page redraws it and its editor shows it.
    /// `restarted` is the session that restarted in it from home; `null` when none did (the
    /// running one was stopped and stays so, or it goes on after a drag).
    Scene {
        scene: &'a Scene,
        restarted: Option<&'a SessionStatus>,
        /// The box let go after a drag: the running session goes on with it there, and the next
        /// session's scene has it there. `null` for a replaced scene.
        placed: Option<&'a str>,
    },
    /// The acknowledgement of an E-STOP, to its sender.
    Estop(&'a EstopAck),
    /// The client's role, sent on connecting and whenever its lease changes.
    Authority {
        role: Role,
        /// The lease to send with changes (`X-Operator-Lease`); `null` for a viewer.
        lease: Option<&'a str>,
        token_required: bool,
        /// Who holds control now, if anyone.
        operator: Option<&'a str>,
    },
    /// What was wrong with a message the client sent.
    Error { message: &'a str },
    /// The server's clock (ms since the Unix epoch), sent on connecting and with every ping: the
    /// client answers with it and its own time, so that its targets' stamps can be aged.
    Clock { server_ms: f64 },
}

impl ServerMessage<'_> {
    /// The message as websocket text.
    pub fn to_text(&self) -> Arc<str> {
        match serde_json::to_string(self) {
            Ok(text) => text.into(),
            // Not reachable with these types (no map keys, no fallible fields); said rather
            // than dropped if it ever were.
            Err(e) => {
                tracing::error!("cannot encode a message for clients: {e}");
                Arc::from(r#"{"type":"error","message":"the server could not encode a message"}"#)
            }
        }
    }
}

/// One tick of a session, as clients receive it.
#[derive(Debug, Serialize)]
pub struct TickFrame<'a> {
    /// Seconds since the server started.
    pub t: f64,
    /// Tick number within the session.
    pub k: u64,
    pub session: &'a SessionStatus,
    /// The tick's reference p_d (m).
    pub p_d: Point3<f64>,
    /// Live sessions: whether the operator's heartbeat is current.
    pub operator_active: bool,
    pub lanes: &'a [LaneFrame],
}

/// What happened to a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SessionEvent {
    Started,
    Finished,
    Estop,
}

/// A client's role on the console.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// Holds the lease: may drive and change the console.
    Operator,
    /// Watches (and may press E-STOP).
    Viewer,
}

/// The E-STOP's acknowledgement: the latch is set, and the session it stopped (`POST
/// /api/estop`'s body, and the websocket's `estop` message).
#[derive(Debug, Clone, Serialize)]
pub struct EstopAck {
    /// Always true: the latch is set when this is sent.
    pub latched: bool,
    pub session: Option<SessionStatus>,
}
