//! What a live session's recording writes in its events log besides contacts: the session
//! playing, pausing, finishing or being stopped, an E-STOP, the operator lost and back, each
//! lane held at rest and moving again, ticks a lane missed, commands computed too late, and a
//! lane's error. The metronome hands over a [`SessionMoment`] with every tick; [`SessionEvents`]
//! turns the changes between two of them into lines of text. No Rerun here: the recording logs
//! the lines.

/// How a line is shown (the viewer's text-log levels).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Info,
    Warn,
    Error,
}

/// One line of the events log.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Event {
    pub level: Level,
    pub text: String,
}

impl Event {
    pub fn new(level: Level, text: impl Into<String>) -> Self {
        Self {
            level,
            text: text.into(),
        }
    }
}

/// A live session at one tick, as far as its events log cares.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SessionMoment {
    /// `playing`, `paused`, `finished` or `stopped`.
    pub state: &'static str,
    pub estop: bool,
    /// Live sessions: whether the operator's heartbeat is current; `None` for a trace.
    pub operator_active: Option<bool>,
    /// Per lane, in the recording's order.
    pub lanes: Vec<LaneMoment>,
    /// Ticks the recorder dropped so far because it fell behind (a slow disk).
    pub unrecorded_ticks: u64,
}

/// One lane at one tick.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaneMoment {
    /// Held at rest this tick (operator lost, paused, finished, E-STOP).
    pub held: bool,
    /// Ticks missed so far because the lane was still busy with an earlier one.
    pub missed_ticks: u64,
    /// Commands so far computed too late for their tick, and replaced by a stop.
    pub overruns: usize,
    /// The lane's link or controller failed; the lane then stops.
    pub error: Option<String>,
}

/// Missed ticks and overruns are reported at most this often per lane (s): a lane that misses
/// every tick would otherwise write twenty lines a second.
const COUNT_REPORT_EVERY_S: f64 = 1.0;

/// Turns the changes between successive [`SessionMoment`]s into events.
#[derive(Debug, Default)]
pub struct SessionEvents {
    last: Option<SessionMoment>,
    /// Per lane: (time, missed ticks, overruns) as last reported.
    reported: Vec<(f64, u64, usize)>,
    /// Ticks the recorder dropped, as last reported.
    unrecorded: u64,
}

impl SessionEvents {
    /// The events of the tick at `t` (s) whose session is `now`, for lanes named `lanes`.
    pub fn changes(&mut self, t: f64, now: &SessionMoment, lanes: &[String]) -> Vec<Event> {
        let mut events = Vec::new();
        let first = self.last.is_none();
        let last = self.last.take().unwrap_or_else(|| SessionMoment {
            state: "",
            estop: false,
            operator_active: now.operator_active.map(|_| true),
            lanes: vec![LaneMoment::default(); now.lanes.len()],
            unrecorded_ticks: 0,
        });
        if now.estop && !last.estop {
            events.push(Event::new(Level::Error, "E-STOP: every arm is stopped and held"));
        }
        if now.state != last.state && !(first && now.state == "playing") {
            let text = match now.state {
                "playing" => "the session plays",
                "paused" => "the session is paused: the arms hold",
                "finished" => "the session's reference has ended: the arms hold",
                "stopped" => "the session is stopped",
                other => other,
            };
            events.push(Event::new(Level::Info, text));
        }
        match (last.operator_active, now.operator_active) {
            (Some(true), Some(false)) => {
                events.push(Event::new(Level::Warn, "operator lost (no heartbeat): the arms hold"))
            }
            (Some(false), Some(true)) => events.push(Event::new(Level::Info, "operator back")),
            _ => {}
        }
        self.reported.resize(now.lanes.len(), (f64::NEG_INFINITY, 0, 0));
        for (i, lane) in now.lanes.iter().enumerate() {
            let name = lanes.get(i).map_or("?", String::as_str);
            let before = last.lanes.get(i).cloned().unwrap_or_default();
            // A lane starts held until its first order: that is no event.
            if lane.held != before.held && !(first && lane.held) {
                let text = if lane.held { "held at rest" } else { "moving" };
                events.push(Event::new(Level::Info, format!("{name}: {text}")));
            }
            if lane.error != before.error
                && let Some(error) = &lane.error
            {
                events.push(Event::new(Level::Error, format!("{name}: {error}")));
            }
            let (at, missed, overruns) = &mut self.reported[i];
            if (lane.missed_ticks > *missed || lane.overruns > *overruns) && t - *at >= COUNT_REPORT_EVERY_S {
                let mut parts = Vec::new();
                if lane.missed_ticks > *missed {
                    parts.push(format!(
                        "missed {} tick(s) while busy with an earlier one ({} in all)",
                        lane.missed_ticks - *missed,
                        lane.missed_ticks
                    ));
                }
                if lane.overruns > *overruns {
                    parts.push(format!(
                        "{} command(s) too late for their tick, replaced by a stop ({} in all)",
                        lane.overruns - *overruns,
                        lane.overruns
                    ));
                }
                events.push(Event::new(Level::Warn, format!("{name}: {}", parts.join("; "))));
                *at = t;
                *missed = lane.missed_ticks;
                *overruns = lane.overruns;
            }
        }
        if now.unrecorded_ticks > self.unrecorded {
            events.push(Event::new(
                Level::Warn,
                format!(
                    "{} tick(s) not recorded: the recorder fell behind (a slow disk?)",
                    now.unrecorded_ticks - self.unrecorded
                ),
            ));
            self.unrecorded = now.unrecorded_ticks;
        }
        self.last = Some(now.clone());
        events
    }
}
