//! A console session: one reference source (a trace played back, or the live operator) and one
//! or more lanes, each lane one controller driving its own simulated arm on its own control
//! thread (DESIGN.md, "Real time"). A metronome thread ticks every control period: it decides
//! the reference p_d of the tick, hands it to every lane, and one period later publishes what
//! the lanes reached as one JSON frame on a broadcast channel. Nothing a client does can delay
//! a tick: frames are fire-and-forget, and a lane that is still busy simply misses the tick.
//!
//! Safety: a lane whose operator is lost (no heartbeat for [`HEARTBEAT_TIMEOUT`]), whose session
//! is paused, finished or e-stopped, or whose controller output is not finite, brings its arm to
//! rest through the link (decelerating within the limits) instead of stepping the controller.
//! The E-STOP is a latch ([`crate::link::EstopLatch`]) read by every lane before every command,
//! through a link that turns any motion command into a stop once it is tripped
//! ([`HaltedLink`]): an order queued before it, a lane that was still connecting to its arm, or a
//! session restarted for a new scene can never move an arm after it. Orders older than two periods
//! (queued while a lane was busy, e.g. connecting) are held, never executed late.

use std::sync::mpsc::{self, Receiver, SyncSender, TrySendError};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use nalgebra::Point3;
use serde::{Deserialize, Serialize};
use tokio::sync::broadcast;

use crate::config::{ControllerKind, Controllers};
use crate::control::RewardTerms;
use crate::control::reward::Returns;
use crate::episode::Episode;
use crate::link::rtde::{RobotAddress, RtdeLink};
use crate::link::{EstopEpoch, Halt, HaltedLink, RobotLink};
use crate::record::store::RecordingStore;
use crate::record::{LaneSample, Recording, RecordingTarget};
use crate::reference::Trace;
use crate::reference::guard::{TargetParams, step_towards};
use crate::robot::JointVector;

/// A live session holds its arms when the operator's last heartbeat is older than this.
pub const HEARTBEAT_TIMEOUT: Duration = Duration::from_millis(500);

/// Most lanes one session may have.
pub const MAX_LANES: usize = 4;

/// Locks a mutex, taking the data even if a thread panicked while holding it: every value
/// behind these locks is valid after any single update.
pub fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Where a session's reference comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum SourceSpec {
    /// The operator's target, sent over the websocket (teleoperation).
    Live,
    /// A trace from the store (uploaded, or a built-in one such as `set1:0`).
    Trace { id: String },
}

/// What a client asks for when it creates a session.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SessionSpec {
    /// One controller per lane; the same controller may appear twice.
    pub lanes: Vec<ControllerKind>,
    pub source: SourceSpec,
    /// Playback speed of a trace (1 = real time).
    #[serde(default = "one")]
    pub speed: f64,
}

fn one() -> f64 {
    1.0
}

/// The operator of live sessions: the latest target and heartbeat.
#[derive(Debug, Clone, Copy)]
pub struct Operator {
    pub target: Point3<f64>,
    pub last_heartbeat: Option<Instant>,
}

impl Operator {
    pub fn active(&self, now: Instant) -> bool {
        self.last_heartbeat
            .is_some_and(|t| now.saturating_duration_since(t) < HEARTBEAT_TIMEOUT)
    }
}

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
}

/// Playback state, shared between the metronome and the API.
#[derive(Debug, Clone, Copy)]
struct Playback {
    state: SessionState,
    speed: f64,
    /// Reference time within the trace (s).
    ref_t: f64,
}

/// What the session looks like to a client.
#[derive(Debug, Clone, Serialize)]
pub struct SessionStatus {
    pub id: u64,
    pub state: SessionState,
    pub source: SourceSpec,
    pub lanes: Vec<ControllerKind>,
    pub speed: f64,
    /// Reference time within the trace (s); for live sessions, time since the session started.
    pub ref_t: f64,
    /// Length of the trace (s); `null` for live sessions.
    pub duration_s: Option<f64>,
    /// An e-stop has stopped this session.
    pub estop: bool,
    /// File name of the session's Rerun recording (see `GET /api/recordings`); `null`: none.
    pub recording: Option<String>,
    /// Why the recording failed (it is then complete up to its last flush); `null`: it did not.
    pub recording_error: Option<String>,
}

/// What one lane reached at the last tick (part of every tick frame).
#[derive(Debug, Clone, Serialize)]
pub struct LaneFrame {
    pub lane: usize,
    pub controller: ControllerKind,
    pub q: JointVector,
    pub qd: JointVector,
    pub p_e: Point3<f64>,
    /// The reference the reached state is scored against (p_d one period after the order's).
    pub p_d: Point3<f64>,
    pub reward: RewardTerms,
    /// d_O (m); `null` with no obstacles.
    pub d_o: Option<f64>,
    pub collision: bool,
    #[serde(rename = "J_n")]
    pub j_n: f64,
    #[serde(rename = "J_hat_n")]
    pub j_hat_n: f64,
    pub compute_us: f64,
    /// Controller steps taken (held ticks do not count).
    pub steps: usize,
    pub collision_steps: usize,
    /// Smallest d_O so far (m).
    pub min_distance_m: Option<f64>,
    /// RMS of ‖p_e − p_d‖ over the steps so far (m).
    pub tracking_rmse_m: f64,
    /// Largest compute time so far (µs).
    pub compute_max_us: f64,
    /// The arm is being held at rest this tick (operator lost, paused, finished, e-stop).
    pub held: bool,
    /// Ticks this lane missed because it was still busy with an earlier one.
    pub missed_ticks: u64,
    /// Commands computed too late for their tick, and replaced by a stop.
    pub overruns: usize,
    /// Set when the lane's link failed; the lane then stops.
    pub error: Option<String>,
}

/// One tick's instruction to a lane.
#[derive(Debug, Clone, Copy)]
struct TickOrder {
    p_d: Point3<f64>,
    /// p_d one period on, for scoring the state reached; `None` for live: read the operator's
    /// target after the tick.
    p_d_next: Option<Point3<f64>>,
    hold: bool,
    /// When the metronome gave the order: one found older than a period is stale.
    issued: Instant,
}

struct Lane {
    orders: SyncSender<TickOrder>,
    frame: Arc<Mutex<LaneFrame>>,
    missed: u64,
    thread: Option<JoinHandle<()>>,
}

/// Everything a session needs from the console.
pub struct SessionContext {
    pub controllers: Controllers,
    /// A real arm (or `sim-robot`) for the session's single lane; `None`: simulated arms.
    pub robot: Option<RobotAddress>,
    pub operator: Arc<Mutex<Operator>>,
    pub frames: broadcast::Sender<Arc<str>>,
    /// When the server started (frames carry time since then).
    pub started: Instant,
    /// Where the session's Rerun recording goes; `None`: not recorded.
    pub recordings: Option<RecordingStore>,
    /// The E-STOP latch as it was when the session was asked for: a trip since stops it.
    pub estop: EstopEpoch,
    /// Held by the lane connected to the real arm, so that a new session's lane connects only
    /// once the old one has let go of it.
    pub robot_seat: Arc<Mutex<()>>,
}

/// A running session; dropping it (or [`Session::shutdown`]) stops its arms and threads.
pub struct Session {
    id: u64,
    spec: SessionSpec,
    trace: Option<Arc<Trace>>,
    playback: Arc<Mutex<Playback>>,
    seed: StatusSeed,
    halt: Halt,
    metronome: Option<JoinHandle<()>>,
    /// Closed by the metronome once the session's recording is finished (its last tick is past).
    recorded: Receiver<()>,
}

/// A session request that cannot be honoured.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SessionError {
    #[error("a session needs 1 to {MAX_LANES} lanes, {0} were asked for")]
    LaneCount(usize),
    #[error("speed {0} must be finite and between 0.05 and 20")]
    Speed(f64),
    #[error("seek to {t} s is outside the trace (0 to {duration} s)")]
    Seek { t: f64, duration: f64 },
    #[error("a live session follows the operator; it cannot {0}")]
    Live(&'static str),
    #[error("the session is stopped; start a new one")]
    Stopped,
    #[error("one arm is connected: a session on it has exactly one lane, {0} were asked for")]
    OneLaneOnRealArm(usize),
    #[error("unknown session action (expected play, pause, stop, seek or speed)")]
    UnknownAction,
    #[error("{0} needs the field `{1}`")]
    MissingField(&'static str, &'static str),
    #[error("cannot start the session's threads ({0}); the server is out of resources")]
    Threads(String),
}

fn check_speed(speed: f64) -> Result<f64, SessionError> {
    if speed.is_finite() && (0.05..=20.0).contains(&speed) {
        Ok(speed)
    } else {
        Err(SessionError::Speed(speed))
    }
}

impl Session {
    /// Starts the lanes and the metronome. `trace` is the resolved trace of a trace source.
    pub fn start(
        id: u64,
        spec: SessionSpec,
        trace: Option<Arc<Trace>>,
        context: &SessionContext,
    ) -> Result<Self, SessionError> {
        if spec.lanes.is_empty() || spec.lanes.len() > MAX_LANES {
            return Err(SessionError::LaneCount(spec.lanes.len()));
        }
        if context.robot.is_some() && spec.lanes.len() != 1 {
            return Err(SessionError::OneLaneOnRealArm(spec.lanes.len()));
        }
        let speed = check_speed(spec.speed)?;
        let playback = Arc::new(Mutex::new(Playback {
            state: SessionState::Playing,
            speed,
            ref_t: 0.0,
        }));
        let halt = Halt::new(context.estop.clone());
        let mut lanes: Vec<Lane> = Vec::with_capacity(spec.lanes.len());
        for (index, &kind) in spec.lanes.iter().enumerate() {
            match spawn_lane(index, kind, context, &halt) {
                Ok(lane) => lanes.push(lane),
                Err(e) => {
                    // The lanes already running end with their closed order channels.
                    halt.retire();
                    return Err(SessionError::Threads(e.to_string()));
                }
            }
        }
        let recording_error = Arc::new(Mutex::new(None));
        let recorder = context
            .recordings
            .as_ref()
            .and_then(|store| match store.create_session_file(id) {
                Ok(path) => Some(SessionRecorder::spawn(
                    path,
                    id,
                    &spec.lanes,
                    context.controllers.setup(),
                    recording_error.clone(),
                )),
                Err(e) => {
                    let message = format!("cannot create a recording in {}: {e}", store.dir().display());
                    tracing::warn!("session {id} is not recorded: {message}");
                    *lock(&recording_error) = Some(message);
                    None
                }
            });
        let seed = StatusSeed {
            id,
            source: spec.source.clone(),
            lanes: spec.lanes.clone(),
            duration_s: trace.as_ref().map(|t| t.duration()),
            recording: recorder.as_ref().map(SessionRecorder::file_name),
            recording_error,
        };
        let (recorded_tx, recorded) = mpsc::channel();
        let metronome = {
            let playback = playback.clone();
            let metronome_halt = halt.clone();
            let trace = trace.clone();
            let operator = context.operator.clone();
            let frames = context.frames.clone();
            let started = context.started;
            let period = context.controllers.setup().period();
            let targets = context.controllers.setup().params.targets;
            let table_height = context.controllers.setup().scene.table.map(|t| t.height);
            let status = seed.clone();
            std::thread::Builder::new()
                .name(format!("session-{id}"))
                .spawn(move || {
                    Metronome {
                        lanes,
                        targets,
                        table_height,
                        reference: None,
                        playback,
                        halt: metronome_halt,
                        trace,
                        operator,
                        frames,
                        started,
                        period,
                        status,
                        recorder,
                        recorded: recorded_tx,
                    }
                    .run()
                })
                .map_err(|e| {
                    halt.retire();
                    SessionError::Threads(e.to_string())
                })?
        };
        Ok(Self {
            id,
            spec,
            trace,
            playback,
            seed,
            halt,
            metronome: Some(metronome),
            recorded,
        })
    }

    pub fn id(&self) -> u64 {
        self.id
    }

    pub fn spec(&self) -> &SessionSpec {
        &self.spec
    }

    pub fn status(&self) -> SessionStatus {
        self.seed.status(&lock(&self.playback), &self.halt)
    }

    /// The session is over or e-stopped: no command can move its arms again.
    pub fn is_stopped(&self) -> bool {
        self.halt.is_set() || lock(&self.playback).state == SessionState::Stopped
    }

    fn change(&self, f: impl FnOnce(&mut Playback) -> Result<(), SessionError>) -> Result<SessionStatus, SessionError> {
        {
            let mut p = lock(&self.playback);
            if p.state == SessionState::Stopped || self.halt.is_set() {
                return Err(SessionError::Stopped);
            }
            f(&mut p)?;
        }
        Ok(self.status())
    }

    pub fn play(&self) -> Result<SessionStatus, SessionError> {
        let duration = self.trace.as_ref().map(|t| t.duration());
        self.change(|p| {
            if p.state == SessionState::Finished {
                p.ref_t = 0.0;
            }
            if duration.is_some_and(|d| p.ref_t >= d) {
                p.ref_t = 0.0;
            }
            p.state = SessionState::Playing;
            Ok(())
        })
    }

    pub fn pause(&self) -> Result<SessionStatus, SessionError> {
        if self.trace.is_none() {
            return Err(SessionError::Live("pause"));
        }
        self.change(|p| {
            if p.state == SessionState::Playing {
                p.state = SessionState::Paused;
            }
            Ok(())
        })
    }

    pub fn seek(&self, t: f64) -> Result<SessionStatus, SessionError> {
        let duration = self
            .trace
            .as_ref()
            .map(|t| t.duration())
            .ok_or(SessionError::Live("seek"))?;
        if !(t.is_finite() && (0.0..=duration).contains(&t)) {
            return Err(SessionError::Seek { t, duration });
        }
        self.change(|p| {
            p.ref_t = t;
            if p.state == SessionState::Finished {
                p.state = SessionState::Paused;
            }
            Ok(())
        })
    }

    pub fn set_speed(&self, speed: f64) -> Result<SessionStatus, SessionError> {
        if self.trace.is_none() {
            return Err(SessionError::Live("change speed"));
        }
        let speed = check_speed(speed)?;
        self.change(|p| {
            p.speed = speed;
            Ok(())
        })
    }

    /// A named command, as REST and the websocket take it: `play`, `pause`, `stop`, `seek`
    /// (with `t`), `speed` (with `speed`).
    pub fn command(&self, action: &str, t: Option<f64>, speed: Option<f64>) -> Result<SessionStatus, SessionError> {
        match action {
            "play" => self.play(),
            "pause" => self.pause(),
            "stop" => Ok(self.stop()),
            "seek" => self.seek(t.ok_or(SessionError::MissingField("seek", "t"))?),
            "speed" => self.set_speed(speed.ok_or(SessionError::MissingField("speed", "speed"))?),
            _ => Err(SessionError::UnknownAction),
        }
    }

    /// Stops the session: every arm is brought to rest and stays there.
    pub fn stop(&self) -> SessionStatus {
        lock(&self.playback).state = SessionState::Stopped;
        self.status()
    }

    /// Ends the session without waiting: from now on its lanes may only stop their arms, and
    /// its threads finish on their own (within a tick, or when a lane's link gives up).
    /// Waits up to `timeout` for the session's recording to be finished (after [`Session::retire`],
    /// within a tick or a flush), so that a file is complete when the next session starts.
    pub fn wait_for_recording(&self, timeout: Duration) {
        let _ = self.recorded.recv_timeout(timeout);
    }

    pub fn retire(&self) {
        lock(&self.playback).state = SessionState::Stopped;
        self.halt.retire();
    }

    /// Retires the session and waits for its threads.
    pub fn shutdown(mut self) {
        self.retire();
        if let Some(thread) = self.metronome.take()
            && thread.join().is_err()
        {
            tracing::error!(session = self.id, "session thread panicked");
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        self.halt.retire();
    }
}

/// What a session's status is made of besides its playback state.
#[derive(Debug, Clone)]
struct StatusSeed {
    id: u64,
    source: SourceSpec,
    lanes: Vec<ControllerKind>,
    duration_s: Option<f64>,
    recording: Option<String>,
    /// Set by the recorder thread when the recording fails.
    recording_error: Arc<Mutex<Option<String>>>,
}

impl StatusSeed {
    fn status(&self, p: &Playback, halt: &Halt) -> SessionStatus {
        let estop = halt.estopped();
        SessionStatus {
            id: self.id,
            state: if estop { SessionState::Stopped } else { p.state },
            source: self.source.clone(),
            lanes: self.lanes.clone(),
            speed: p.speed,
            ref_t: p.ref_t,
            duration_s: self.duration_s,
            estop,
            recording: self.recording.clone(),
            recording_error: lock(&self.recording_error).clone(),
        }
    }
}

/// The tick frame, as clients receive it.
#[derive(Serialize)]
struct TickFrame<'a> {
    #[serde(rename = "type")]
    kind: &'static str,
    /// Seconds since the server started.
    t: f64,
    /// Tick number within the session.
    k: u64,
    session: SessionStatus,
    p_d: Point3<f64>,
    /// Live sessions: whether the operator's heartbeat is current.
    operator_active: bool,
    lanes: &'a [LaneFrame],
}

struct Metronome {
    lanes: Vec<Lane>,
    /// Bounds on the reference, and the table they keep live targets above.
    targets: TargetParams,
    table_height: Option<f64>,
    /// The reference of the last tick, and the trace time it was for.
    reference: Option<(f64, Point3<f64>)>,
    playback: Arc<Mutex<Playback>>,
    halt: Halt,
    trace: Option<Arc<Trace>>,
    operator: Arc<Mutex<Operator>>,
    frames: broadcast::Sender<Arc<str>>,
    started: Instant,
    period: f64,
    status: StatusSeed,
    recorder: Option<SessionRecorder>,
    /// Dropped when the recording is finished.
    recorded: mpsc::Sender<()>,
}

impl Metronome {
    fn run(mut self) {
        let period = Duration::from_secs_f64(self.period);
        let mut deadline = Instant::now();
        let mut finished_announced = false;
        for k in 0u64.. {
            if self.halt.retired() {
                break;
            }
            let now = Instant::now();
            let operator = *lock(&self.operator);
            let operator_active = operator.active(now);
            // This tick's reference, and whether the arms are held.
            let (order, status) = {
                let mut p = lock(&self.playback);
                if self.halt.estopped() {
                    p.state = SessionState::Stopped;
                }
                let max_step = self.targets.max_step(self.period);
                let order = match &self.trace {
                    None => {
                        // Whoever sent it, the target is moved into the workspace and reached at
                        // no more than the speed limit.
                        let target = self.targets.clamp_to_workspace(&operator.target, self.table_height);
                        let from = self.reference.map_or(target, |(_, last)| last);
                        let p_d = step_towards(&from, &target, max_step);
                        self.reference = Some((p.ref_t, p_d));
                        TickOrder {
                            p_d,
                            p_d_next: None,
                            hold: !operator_active || p.state != SessionState::Playing,
                            issued: now,
                        }
                    }
                    Some(trace) => {
                        let playing = p.state == SessionState::Playing;
                        let step = if playing { p.speed * self.period } else { 0.0 };
                        let wanted = trace.position_at(p.ref_t);
                        // What the last tick promised for this time, unless a seek moved it:
                        // then the reference sweeps to the new point at the speed limit.
                        let p_d = match self.reference {
                            Some((t, promised)) if t == p.ref_t => promised,
                            Some((_, last)) => step_towards(&last, &wanted, max_step),
                            None => wanted,
                        };
                        let p_d_next = step_towards(&p_d, &trace.position_at(p.ref_t + step), max_step);
                        self.reference = Some((p.ref_t + step, p_d_next));
                        let order = TickOrder {
                            p_d,
                            p_d_next: Some(p_d_next),
                            hold: !playing,
                            issued: now,
                        };
                        if playing {
                            p.ref_t += step;
                            if p.ref_t >= trace.duration() {
                                p.ref_t = trace.duration();
                                p.state = SessionState::Finished;
                            }
                        }
                        order
                    }
                };
                if self.trace.is_none() && p.state == SessionState::Playing {
                    p.ref_t += self.period;
                }
                (order, self.status.status(&p, &self.halt))
            };
            for lane in &mut self.lanes {
                match lane.orders.try_send(order) {
                    Ok(()) => {}
                    Err(TrySendError::Full(_)) => lane.missed += 1,
                    Err(TrySendError::Disconnected(_)) => {}
                }
            }

            deadline += period;
            let now = Instant::now();
            if deadline > now {
                std::thread::sleep(deadline - now);
            } else if now - deadline > period {
                // Far behind (the machine stalled): start counting periods from now.
                deadline = now;
            }

            let lanes: Vec<LaneFrame> = self
                .lanes
                .iter()
                .map(|lane| {
                    let mut frame = lock(&lane.frame).clone();
                    frame.missed_ticks = lane.missed;
                    frame
                })
                .collect();
            if let Some(recorder) = &mut self.recorder {
                recorder.tick(k, k as f64 * self.period, order.p_d, &lanes);
            }
            let frame = TickFrame {
                kind: "tick",
                t: self.started.elapsed().as_secs_f64(),
                k,
                session: status.clone(),
                p_d: order.p_d,
                operator_active,
                lanes: &lanes,
            };
            if let Ok(json) = serde_json::to_string(&frame) {
                // No receiver is fine: nobody is watching.
                let _ = self.frames.send(json.into());
            }
            if status.state == SessionState::Finished && !finished_announced {
                finished_announced = true;
                let event = serde_json::json!({ "type": "session", "event": "finished", "session": status });
                let _ = self.frames.send(event.to_string().into());
            } else if status.state != SessionState::Finished {
                finished_announced = false;
            }
        }
        // The recording is finished off the control threads, and only after the last tick.
        drop(self.recorder.take());
        drop(self.recorded);
        // Closing the order channels ends the lane threads, which stop their arms.
        for lane in &mut self.lanes {
            let (dead, _) = mpsc::sync_channel(1);
            lane.orders = dead;
            if let Some(thread) = lane.thread.take()
                && thread.join().is_err()
            {
                tracing::error!("lane thread panicked");
            }
        }
    }
}

fn spawn_lane(index: usize, kind: ControllerKind, context: &SessionContext, halt: &Halt) -> std::io::Result<Lane> {
    let (orders, inbox) = mpsc::sync_channel::<TickOrder>(1);
    let setup = context.controllers.setup().clone();
    let home = setup.params.episode.home;
    let frame = Arc::new(Mutex::new(LaneFrame {
        lane: index,
        controller: kind,
        q: home,
        qd: JointVector::zeros(),
        p_e: setup.arm.tool_position(&home),
        p_d: setup.arm.tool_position(&home),
        reward: RewardTerms::default(),
        d_o: None,
        collision: false,
        j_n: 0.0,
        j_hat_n: 0.0,
        compute_us: 0.0,
        steps: 0,
        collision_steps: 0,
        min_distance_m: None,
        tracking_rmse_m: 0.0,
        compute_max_us: 0.0,
        held: true,
        missed_ticks: 0,
        overruns: 0,
        error: None,
    }));
    let controller = context.controllers.build_real_time(kind);
    let operator = context.operator.clone();
    let published = frame.clone();
    let robot = context.robot.clone();
    let seat = context.robot_seat.clone();
    let halt = halt.clone();
    let thread = std::thread::Builder::new()
        .name(format!("lane-{index}-{kind}"))
        .spawn(move || {
            let link: Box<dyn RobotLink> = match robot {
                None => Box::new(setup.sim_link()),
                Some(r) => {
                    // One lane at a time talks to the arm: wait until the last session's has let go.
                    let _seat = lock(&seat);
                    if halt.is_set() {
                        return;
                    }
                    match RtdeLink::connect(&r, setup.arm.limits().clone(), setup.period()) {
                        Ok(link) => {
                            let link = HaltedLink::new(Box::new(link), halt.clone());
                            return run_lane(setup, controller, Box::new(link), inbox, operator, published, halt);
                        }
                        Err(e) => {
                            lock(&published).error = Some(format!("cannot connect to the arm at {}: {e}", r.host));
                            return;
                        }
                    }
                }
            };
            let link = HaltedLink::new(link, halt.clone());
            run_lane(setup, controller, Box::new(link), inbox, operator, published, halt)
        })?;
    Ok(Lane {
        orders,
        frame,
        missed: 0,
        thread: Some(thread),
    })
}

/// A lane's control thread: one episode, a step per order, until the orders stop.
fn run_lane(
    setup: crate::config::Setup,
    mut controller: Box<dyn crate::control::Controller>,
    mut link: Box<dyn RobotLink>,
    inbox: Receiver<TickOrder>,
    operator: Arc<Mutex<Operator>>,
    frame: Arc<Mutex<LaneFrame>>,
    halt: Halt,
) {
    let period = setup.period();
    // An order is picked up within a period (the lane may be finishing the last tick); two mean
    // it waited in the channel while the lane could not take it.
    let stale_after = Duration::from_secs_f64(2.0 * period);
    let targets = setup.params.targets;
    let table_height = setup.scene.table.map(|t| t.height);
    let mut episode = Episode::start(&setup, controller.as_mut(), link.as_mut()).with_deadline(period);
    let mut returns = Returns::default();
    let mut squared_error = 0.0;
    while let Ok(order) = inbox.recv() {
        // A halted session only stops; an order that waited two periods (the lane was connecting,
        // or stalled) is out of date and is not executed late.
        if order.hold || halt.is_set() || order.issued.elapsed() > stale_after {
            match episode.hold() {
                Ok(state) => {
                    let mut f = lock(&frame);
                    f.q = state.q;
                    f.qd = JointVector::zeros();
                    f.p_e = episode.tool_position();
                    f.held = true;
                    f.reward = RewardTerms::default();
                }
                Err(e) => {
                    lock(&frame).error = Some(e.to_string());
                    break;
                }
            }
            continue;
        }
        // Live: the state reached is scored against the operator's target after the tick, bounded
        // as the metronome bounds it.
        let reached = || {
            order.p_d_next.unwrap_or_else(|| {
                let target = targets.clamp_to_workspace(&lock(&operator).target, table_height);
                step_towards(&order.p_d, &target, targets.max_step(period))
            })
        };
        let step = episode.step(order.p_d, reached);
        match step {
            Ok(record) => {
                returns.add(&record.reward);
                squared_error += (record.p_e - record.p_d).norm_squared();
                let mut f = lock(&frame);
                f.q = record.q;
                f.qd = record.qd;
                f.p_e = record.p_e;
                f.p_d = record.p_d;
                f.reward = record.reward;
                f.d_o = record.d_o.is_finite().then_some(record.d_o);
                f.collision = record.collision;
                f.j_n = returns.j_n;
                f.j_hat_n = returns.j_hat_n;
                f.compute_us = record.compute_us;
                f.compute_max_us = f.compute_max_us.max(record.compute_us);
                f.steps += 1;
                f.collision_steps += usize::from(record.collision);
                if let Some(d) = f.d_o {
                    f.min_distance_m = Some(f.min_distance_m.map_or(d, |m| m.min(d)));
                }
                f.tracking_rmse_m = (squared_error / f.steps as f64).sqrt();
                f.overruns = episode.overruns();
                f.held = false;
            }
            Err(e) => {
                lock(&frame).error = Some(e.to_string());
                break;
            }
        }
    }
    if let Err(e) = episode.stop() {
        tracing::error!("could not stop the arm of a lane: {e}");
    }
}

/// Ticks waiting for the recorder thread before new ones are dropped (5 s at 50 ms).
const RECORDER_BACKLOG: usize = 100;

/// One tick, as the recorder thread gets it.
struct RecordedTick {
    k: u64,
    t: f64,
    p_d: Point3<f64>,
    lanes: Vec<Option<LaneSample>>,
}

/// Writes a session's recording on its own thread, from what the metronome hands over: disk
/// I/O can never delay a tick. Ticks that find the backlog full are counted and dropped.
struct SessionRecorder {
    ticks: Option<SyncSender<RecordedTick>>,
    thread: Option<JoinHandle<()>>,
    path: std::path::PathBuf,
    /// Controller steps of each lane at the last tick: a lane is recorded when it stepped.
    steps: Vec<usize>,
    dropped: u64,
}

impl SessionRecorder {
    /// Starts the recorder thread; a failure (to start, to create the file, to write) is put in
    /// `error`, which the session's status shows.
    fn spawn(
        path: std::path::PathBuf,
        id: u64,
        lanes: &[ControllerKind],
        setup: &crate::config::Setup,
        error: Arc<Mutex<Option<String>>>,
    ) -> Self {
        let (ticks, inbox) = mpsc::sync_channel::<RecordedTick>(RECORDER_BACKLOG);
        // Lane entity names: the controller, numbered when it appears more than once.
        let names: Vec<String> = lanes
            .iter()
            .enumerate()
            .map(|(i, kind)| {
                let before = lanes[..i].iter().filter(|k| *k == kind).count();
                if before == 0 {
                    kind.to_string()
                } else {
                    format!("{kind}_{}", before + 1)
                }
            })
            .collect();
        let setup = setup.clone();
        let file = path.clone();
        let failed = error.clone();
        let fail = move |message: String| {
            tracing::warn!("session {id}: {message}");
            *lock(&failed) = Some(message);
        };
        let thread = std::thread::Builder::new().name(format!("record-{id}")).spawn(move || {
            let target = RecordingTarget::new(format!("session-{id}"));
            let mut recording = match Recording::create(&file, &target, &setup, &names) {
                Ok(r) => r,
                Err(e) => return fail(format!("not recorded: {e}")),
            };
            while let Ok(tick) = inbox.recv() {
                if let Err(e) = recording.step(tick.k, tick.t, tick.p_d, &tick.lanes) {
                    return fail(format!("recording stopped at tick {}: {e}", tick.k));
                }
            }
            if let Err(e) = recording.finish() {
                fail(e.to_string());
            }
        });
        let thread = match thread {
            Ok(thread) => Some(thread),
            Err(e) => {
                *lock(&error) = Some(format!("not recorded: no thread for the recorder ({e})"));
                None
            }
        };
        Self {
            ticks: Some(ticks),
            thread,
            path,
            steps: vec![0; lanes.len()],
            dropped: 0,
        }
    }

    fn file_name(&self) -> String {
        self.path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }

    /// Hands tick `k` (at session time `t`) to the recorder: every lane that stepped since the
    /// last tick, with the reference it was scored against.
    fn tick(&mut self, k: u64, t: f64, p_d: Point3<f64>, lanes: &[LaneFrame]) {
        let mut reference = p_d;
        let samples = lanes
            .iter()
            .zip(&mut self.steps)
            .map(|(frame, steps)| {
                let stepped = frame.steps > *steps;
                *steps = frame.steps;
                stepped.then(|| {
                    reference = frame.p_d;
                    LaneSample {
                        q: frame.q,
                        qd: frame.qd,
                        p_e: frame.p_e,
                        reward: frame.reward,
                        d_o: frame.d_o,
                        j_n: frame.j_n,
                        j_hat_n: frame.j_hat_n,
                        compute_us: frame.compute_us,
                    }
                })
            })
            .collect();
        let tick = RecordedTick {
            k,
            t,
            p_d: reference,
            lanes: samples,
        };
        if let Some(ticks) = &self.ticks
            && let Err(TrySendError::Full(_)) = ticks.try_send(tick)
        {
            self.dropped += 1;
        }
    }
}

impl Drop for SessionRecorder {
    fn drop(&mut self) {
        drop(self.ticks.take());
        if let Some(thread) = self.thread.take()
            && thread.join().is_err()
        {
            tracing::error!("the recorder thread panicked");
        }
        if self.dropped > 0 {
            tracing::warn!(
                "{}: {} ticks were not recorded (the disk was too slow)",
                self.path.display(),
                self.dropped
            );
        }
    }
}
