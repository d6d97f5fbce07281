//! Where a session is in its life, and where its reference is in the trace: the state the
//! metronome advances every tick and the API's commands change, as plain transitions (no
//! clock, no I/O). The session holds it behind a lock shared by both.

use serde::Serialize;

/// Where a session is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SessionState {
    Playing,
    Paused,
    /// The trace has ended; the arms are at rest.
    Finished,
    /// Stopped by the operator or an e-stop; the arms are at rest until a new session starts.
    Stopped,
    /// Every lane failed (its arm lost, its controller broken; each lane's error says how):
    /// nothing moves until a new session starts.
    Failed,
}

impl SessionState {
    /// As the wire and the recordings' events say it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Playing => "playing",
            Self::Paused => "paused",
            Self::Finished => "finished",
            Self::Stopped => "stopped",
            Self::Failed => "failed",
        }
    }
}

/// Playback state, shared between the metronome and the API.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Playback {
    pub state: SessionState,
    pub speed: f64,
    /// Reference time within the trace (s).
    pub ref_t: f64,
    /// The reference is on its way to the trace's point at `ref_t` (the start, or a seek's), at
    /// the speed limit, and the trace's time waits for it (issue 37). Once there it plays,
    /// falling behind a trace faster than the limit without stopping its clock.
    pub approaching: bool,
}

impl Playback {
    /// Plays from where it is; a finished trace, or one at its end (`duration`), starts over.
    pub fn play(&mut self, duration: Option<f64>) {
        if self.state == SessionState::Finished || duration.is_some_and(|d| self.ref_t >= d) {
            self.ref_t = 0.0;
            self.approaching = true;
        }
        self.state = SessionState::Playing;
    }

    /// Pauses a playing trace.
    pub fn pause(&mut self) {
        if self.state == SessionState::Playing {
            self.state = SessionState::Paused;
        }
    }

    /// Moves to `t` (checked by the caller to be inside the trace); a finished trace is paused
    /// there.
    pub fn seek(&mut self, t: f64) {
        self.ref_t = t;
        self.approaching = true;
        if self.state == SessionState::Finished {
            self.state = SessionState::Paused;
        }
    }

    /// One tick: a playing session moves its reference time by `step` (s); a trace of
    /// `duration` that reaches its end is finished there.
    pub fn advance(&mut self, step: f64, duration: Option<f64>) {
        if self.state != SessionState::Playing {
            return;
        }
        self.ref_t += step;
        if let Some(d) = duration
            && self.ref_t >= d
        {
            self.ref_t = d;
            self.state = SessionState::Finished;
        }
    }
}

/// A playback command, typed: what REST (`POST /api/sessions/{id}/{command}`, with `t` or
/// `speed` in the body) and the websocket (`{"type": "session", "command": …}`) ask for, once
/// their words are understood ([`SessionCommand::parse`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SessionCommand {
    Play,
    Pause,
    Stop,
    /// To `t` seconds into the trace.
    Seek {
        t: f64,
    },
    /// Playback at `speed` × real time.
    Speed {
        speed: f64,
    },
}

/// Words that are not a [`SessionCommand`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CommandError {
    #[error("unknown session action (expected play, pause, stop, seek or speed)")]
    Unknown,
    #[error("{0} needs the field `{1}`")]
    MissingField(&'static str, &'static str),
}

impl SessionCommand {
    /// The command named `name`, with the fields it needs.
    pub fn parse(name: &str, t: Option<f64>, speed: Option<f64>) -> Result<Self, CommandError> {
        match name {
            "play" => Ok(Self::Play),
            "pause" => Ok(Self::Pause),
            "stop" => Ok(Self::Stop),
            "seek" => Ok(Self::Seek {
                t: t.ok_or(CommandError::MissingField("seek", "t"))?,
            }),
            "speed" => Ok(Self::Speed {
                speed: speed.ok_or(CommandError::MissingField("speed", "speed"))?,
            }),
            _ => Err(CommandError::Unknown),
        }
    }
}
