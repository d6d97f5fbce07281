//! What websocket clients may send the console (the README's protocol section), and its
//! parser. Kept free of the rest of the crate (serde only), so that the fuzz target compiles it
//! on its own.

use serde::Deserialize;

/// What a client may send.
#[derive(Debug, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum ClientMessage {
    /// The live reference p_d (m, robot base frame); also counts as a heartbeat. `sent_ms`: when
    /// the page sent it, on its own clock (ms since the Unix epoch): one older than the staleness
    /// limit when it arrives is refused. `input_ms`: when the input it comes from happened (a key,
    /// the pointer, a camera frame's capture), if before: the latency figures count from there,
    /// the staleness limit does not (a hand model's time on a frame is not the network lagging).
    Target {
        p: [f64; 3],
        #[serde(default)]
        sent_ms: Option<f64>,
        #[serde(default)]
        input_ms: Option<f64>,
    },
    /// The reply to the server's `clock` message: its `server_ms` back, with the client's own
    /// time when it answered (ms since the Unix epoch), from which the server estimates the
    /// offset between the two clocks.
    Clock { server_ms: f64, client_ms: f64 },
    /// "The operator is here": a live session holds its arms 0.5 s after the last one. (The
    /// variants without fields are written `{}`: serde would let a unit variant of an
    /// internally tagged enum pass unknown fields.)
    Heartbeat {},
    /// Stop every arm now.
    Estop {},
    /// Session control: `{"type": "session", "command": "play" | "pause" | "stop"}`,
    /// `{"type": "session", "command": "seek", "t": …}`, `{… "command": "speed", "speed": …}`.
    Session(SessionRequest),
    /// Take control: `{"type": "claim", "token": …, "name": …}` (the token may be left out when
    /// none is required; the name is what others see, `client N` without one).
    Claim {
        token: Option<String>,
        name: Option<String>,
    },
    /// Give control up.
    Release {},
    /// Drag a box of the scene while a session runs: `{"type": "move_box", "name": …, "center":
    /// [x, y, z]}`. Every lane sees it there from its next tick, moving at the drag's velocity;
    /// the session goes on. `done` (the drag let go) also keeps it there for the next session.
    #[serde(rename = "move_box")]
    MoveBox {
        name: String,
        center: [f64; 3],
        #[serde(default)]
        done: bool,
    },
}

/// A playback command as a client sends it: the command and exactly the fields it needs.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(tag = "command", rename_all = "lowercase", deny_unknown_fields)]
pub enum SessionRequest {
    Play {},
    Pause {},
    Stop {},
    /// To `t` seconds into the trace.
    Seek {
        t: f64,
    },
    /// Playback at `speed` × real time.
    Speed {
        speed: f64,
    },
}

impl ClientMessage {
    /// Parses one text message; the error says what is wrong with it.
    pub fn parse(text: &str) -> Result<Self, String> {
        serde_json::from_str(text).map_err(|e| format!("cannot understand the message: {e}"))
    }
}
