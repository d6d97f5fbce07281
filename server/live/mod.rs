//! The live driver: a console session. One reference source (a trace played back, or the live
//! operator) and one or more lanes, each lane one controller driving its own arm (simulated in
//! this process, or the one real arm the session is pointed at) on its own control thread
//! (ARCHITECTURE.md, "Real time"). A metronome thread ticks at the loop's rate (`[live]
//! rate_hz`, 500 Hz, never faster than a real arm's own): it decides the reference p_d of the
//! tick and hands it to every lane; every few ticks (at most 60 Hz, [`viewer_stride`]), once
//! every lane has carried out a tick, it publishes what they reached as one JSON frame on a
//! broadcast channel, and every τs it records them (the scoring grid, [`ScoringGrid`]). Nothing
//! a client does can delay a tick: frames are fire-and-forget, and a lane that is still busy
//! takes its queued orders in turn (a command's life of them), further behind it misses ticks.
//!
//! Safety: a lane whose operator is lost (no heartbeat for [`HEARTBEAT_TIMEOUT`]), whose session
//! is paused, finished or e-stopped, or whose controller output is not finite, brings its arm to
//! rest through the link (decelerating within the limits) instead of stepping the controller.
//! The E-STOP is a latch ([`crate::link::EstopLatch`]) read by every lane before every command,
//! through a link that turns any motion command into a stop once it is tripped
//! ([`HaltedLink`]): an order queued before it, a lane that was still connecting to its arm, or a
//! session restarted for a new scene can never move an arm after it. Orders older than two periods
//! and 20 ms (queued while a lane was busy, e.g. connecting) are held, never executed late.

mod lane;
mod metronome;
mod operator;
mod playback;
pub mod station;
pub mod traces;
pub mod wire;

pub use operator::{BoxPlacements, Operator, Placement};

use std::sync::mpsc::{self, Receiver};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use nalgebra::Point3;
use serde::{Deserialize, Serialize};
use tokio::sync::{broadcast, watch};

use crate::config::{Profile, Setup};
use crate::control::{ControllerKind, Controllers, Rgb, lane_colours};
use crate::episode::ScoringGrid;
use crate::link::{EstopEpoch, Halt, LinkSpec};
use crate::record::sink::SessionRecorder;
use crate::record::store::RecordingStore;
use crate::reference::Trace;
use crate::sync::lock;
use crate::timing::MicrosHistogram;
pub use lane::LaneFrame;
use lane::{Lane, spawn_lane};
use metronome::Metronome;
pub use playback::Playback;
pub use playback::{CommandError, SessionCommand, SessionState};

/// A live session holds its arms when the operator's last heartbeat is older than this.
pub const HEARTBEAT_TIMEOUT: Duration = Duration::from_millis(500);

/// Viewers get the latest tick at most this often (a 500 Hz loop publishes every 9th tick):
/// a browser draws at its display's rate, and a frame it cannot draw is only a backlog.
pub const MAX_VIEWER_RATE_HZ: f64 = 60.0;

/// Every how many ticks viewers get one, for a loop ticking every `period` seconds: the most
/// that stays within [`MAX_VIEWER_RATE_HZ`] (every 9th at 500 Hz, every one at 20 Hz).
pub fn viewer_stride(period: f64) -> u64 {
    (1.0 / (period * MAX_VIEWER_RATE_HZ) - 1e-9).ceil().max(1.0) as u64
}

/// Most lanes one session may have.
pub const MAX_LANES: usize = 4;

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
    /// The safety shield under each lane (one per lane), on simulated arms; absent: the
    /// console's default (`serve --shield`: live lanes shielded, trace lanes raw). On a real
    /// arm the shield is the console's to set, never a client's: a spec may only repeat it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shield: Option<Vec<bool>>,
    /// Whose cost the lanes' controllers optimise; absent: the console's default (the
    /// operator's for live sessions and on a real arm, the paper's for traces on simulated
    /// arms, as `eval` plays them; `serve --profile` sets it for every session).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<Profile>,
}

fn one() -> f64 {
    1.0
}

/// What the session looks like to a client.
#[derive(Debug, Clone, Serialize)]
pub struct SessionStatus {
    pub id: u64,
    /// Whose cost the lanes' controllers optimise.
    pub profile: Profile,
    pub state: SessionState,
    pub source: SourceSpec,
    pub lanes: Vec<ControllerKind>,
    /// Each lane's colour (`#rrggbb`): its controller's, shaded for a controller's second lane.
    pub lane_colours: Vec<Rgb>,
    pub speed: f64,
    /// Reference time within the trace (s); for live sessions, time since the session started.
    pub ref_t: f64,
    /// Length of the trace (s); `null` for live sessions.
    pub duration_s: Option<f64>,
    /// A trace session's reference is moving to the trace's point at `ref_t` (the start, or a
    /// seek's) at the speed limit, from where the tool stands; the trace's time waits for it.
    pub approaching: bool,
    /// An e-stop has stopped this session.
    pub estop: bool,
    /// File name of the session's Rerun recording (see `GET /api/recordings`); `null`: none.
    pub recording: Option<String>,
    /// Why the recording failed (it is then complete up to its last flush); `null`: it did not.
    pub recording_error: Option<String>,
    /// Per lane, why the scene is not one its learned policy was trained in (a box moved,
    /// another added); `null` where it is, or the lane has no policy.
    pub lane_notices: Vec<Option<String>>,
}

/// One tick of the running session as data (the websocket's tick frame is its JSON): for
/// in-process consumers that want the latest state, not every frame, such as the ROS 2 bridge.
#[derive(Debug, Clone)]
pub struct LiveTick {
    pub session: u64,
    pub state: SessionState,
    /// Tick number within the session.
    pub k: u64,
    /// The tick's reference p_d (m).
    pub p_d: Point3<f64>,
    /// Live sessions: whether the operator's heartbeat is current.
    pub operator_active: bool,
    pub estop: bool,
    pub lanes: Vec<LaneFrame>,
}

/// The meshcat mirror draws the console's ticks as they are, typed.
#[cfg(feature = "meshcat")]
impl crate::record::meshcat::MirroredTick for LiveTick {
    fn session(&self) -> u64 {
        self.session
    }

    fn p_d(&self) -> Point3<f64> {
        self.p_d
    }

    fn arms(&self) -> Vec<(ControllerKind, crate::robot::JointVector)> {
        self.lanes.iter().map(|l| (l.controller, l.reached.q)).collect()
    }
}

/// The latest tick of whichever session runs; `None` before the first.
pub type TickWatch = watch::Sender<Option<Arc<LiveTick>>>;

/// Everything a session needs from the console.
pub struct SessionContext {
    /// The arm, scene and parameters the session runs on.
    pub setup: Setup,
    /// Its controllers (built for the same setup).
    pub controllers: Controllers,
    /// Lanes run under the safety shield: live sessions' lanes, and every lane on a real arm.
    pub shield_live: bool,
    /// Every session's profile unless its spec names one (`serve --profile`); `None`: the
    /// operator's for live sessions and on a real arm, the paper's for traces on simulated arms.
    pub profile: Option<Profile>,
    /// A real arm (or `sim-robot`, or one on a ROS 2 graph) for the session's single lane;
    /// `LinkSpec::Sim`: simulated arms.
    pub robot: LinkSpec,
    pub operator: Arc<Mutex<Operator>>,
    pub frames: broadcast::Sender<Arc<str>>,
    pub ticks: TickWatch,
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
    /// Every client has been told of the E-STOP that stopped this session.
    estop_told: std::sync::atomic::AtomicBool,
    /// How regularly the metronome ticks (see [`Session::take_tick_jitter`]).
    jitter: Arc<Mutex<MicrosHistogram>>,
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
    #[error("the session failed (each lane's error is in its frames); start a new one")]
    Failed,
    #[error("one arm is connected: a session on it has exactly one lane, {0} were asked for")]
    OneLaneOnRealArm(usize),
    #[error("`shield` names {given} lanes, the session has {lanes}: one true/false per lane")]
    ShieldCount { given: usize, lanes: usize },
    #[error("the shield on the real arm is set when the console starts (`serve --shield`), not by a session")]
    ShieldOnRealArm,
    #[error(transparent)]
    Command(#[from] CommandError),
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
    /// Which lanes run under the shield: the spec's choice on simulated arms, checked; the
    /// console's on a real arm (every lane, unless `serve --shield off`).
    fn shielded_lanes(spec: &SessionSpec, context: &SessionContext) -> Result<Vec<bool>, SessionError> {
        let lanes = spec.lanes.len();
        if context.robot.is_real_time() {
            return match &spec.shield {
                Some(given) if given.iter().any(|&on| on != context.shield_live) => Err(SessionError::ShieldOnRealArm),
                _ => Ok(vec![context.shield_live; lanes]),
            };
        }
        match &spec.shield {
            Some(given) if given.len() != lanes => Err(SessionError::ShieldCount {
                given: given.len(),
                lanes,
            }),
            Some(given) => Ok(given.clone()),
            None => Ok(vec![
                context.shield_live && matches!(spec.source, SourceSpec::Live);
                lanes
            ]),
        }
    }

    /// The profile the session's controllers run in (see [`SessionSpec::profile`]).
    fn profile(spec: &SessionSpec, context: &SessionContext) -> Profile {
        spec.profile.or(context.profile).unwrap_or(
            if context.robot.is_real_time() || matches!(spec.source, SourceSpec::Live) {
                Profile::Teleop
            } else {
                Profile::Paper
            },
        )
    }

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
        if context.robot.is_real_time() && spec.lanes.len() != 1 {
            return Err(SessionError::OneLaneOnRealArm(spec.lanes.len()));
        }
        let shielded = Self::shielded_lanes(&spec, context)?;
        let speed = check_speed(spec.speed)?;
        let playback = Arc::new(Mutex::new(Playback {
            state: SessionState::Playing,
            speed,
            ref_t: 0.0,
            approaching: trace.is_some(),
        }));
        let profile = Self::profile(&spec, context);
        // The session's loop ticks at `[live] rate_hz`; everything offline stays at τs.
        let setup = context.setup.live();
        let controllers = context.controllers.with_plant(setup.with_profile(profile).plant());
        let halt = Halt::new(context.estop.clone());
        let mut lanes: Vec<Lane> = Vec::with_capacity(spec.lanes.len());
        for (index, (&kind, &shielded)) in spec.lanes.iter().zip(&shielded).enumerate() {
            match spawn_lane(index, kind, &controllers, &setup, context, &halt, shielded) {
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
                Ok(file) => Some(SessionRecorder::spawn(
                    file,
                    id,
                    &spec.lanes,
                    &match &spec.source {
                        SourceSpec::Live => "live teleop".to_owned(),
                        SourceSpec::Trace { id } => format!("trace {id}"),
                    },
                    &context.setup,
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
            profile,
            source: spec.source.clone(),
            lanes: spec.lanes.clone(),
            duration_s: trace.as_ref().map(|t| t.duration()),
            recording: recorder.as_ref().map(SessionRecorder::file_name),
            recording_error,
            lane_notices: Arc::new(Mutex::new(controllers.scene_notices(&spec.lanes, &context.setup.scene))),
        };
        let (recorded_tx, recorded) = mpsc::channel();
        let jitter = Arc::new(Mutex::new(MicrosHistogram::default()));
        let lane_count = spec.lanes.len();
        let metronome = {
            let playback = playback.clone();
            let metronome_halt = halt.clone();
            let trace = trace.clone();
            let operator = context.operator.clone();
            let frames = context.frames.clone();
            let ticks = context.ticks.clone();
            let started = context.started;
            let period = setup.period();
            let scoring = ScoringGrid::every(setup.scoring_period());
            let publish_every = viewer_stride(period);
            let ticking_jitter = jitter.clone();
            let targets = context.setup.params.targets;
            let table_height = context.setup.scene.table.map(|t| t.height);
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
                        ticks,
                        started,
                        period,
                        scoring,
                        publish_every,
                        jitter: ticking_jitter,
                        status,
                        recorder,
                        recorded_steps: vec![0; lane_count],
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
            estop_told: Default::default(),
            jitter,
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

    /// How far each interval between two ticks strayed from the period (µs) since the last
    /// call (or the start), and a fresh count from now: `bench serve`'s tick jitter.
    pub fn take_tick_jitter(&self) -> MicrosHistogram {
        std::mem::take(&mut *lock(&self.jitter))
    }

    /// Whether an E-STOP now is the first to stop this session (every client is to be told),
    /// not a repeat of one they were told of.
    pub fn first_estop(&self) -> bool {
        !self.estop_told.swap(true, std::sync::atomic::Ordering::SeqCst)
    }

    /// The session's arms now run in `scene` (a dragged box let go): each lane's notice says
    /// whether its policy was trained in such a scene.
    pub fn scene_changed(&self, controllers: &Controllers, setup: &Setup) {
        let ours = controllers.with_plant(setup.with_profile(self.seed.profile).plant());
        *lock(&self.seed.lane_notices) = ours.scene_notices(&self.spec.lanes, &setup.scene);
    }

    /// The session is over or e-stopped: no command can move its arms again.
    pub fn is_stopped(&self) -> bool {
        self.halt.is_set() || matches!(lock(&self.playback).state, SessionState::Stopped | SessionState::Failed)
    }

    fn change(&self, f: impl FnOnce(&mut Playback) -> Result<(), SessionError>) -> Result<SessionStatus, SessionError> {
        {
            let mut p = lock(&self.playback);
            if p.state == SessionState::Failed {
                return Err(SessionError::Failed);
            }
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
            p.play(duration);
            Ok(())
        })
    }

    pub fn pause(&self) -> Result<SessionStatus, SessionError> {
        if self.trace.is_none() {
            return Err(SessionError::Live("pause"));
        }
        self.change(|p| {
            p.pause();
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
            p.seek(t);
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

    /// Carries out a playback command.
    pub fn command(&self, command: SessionCommand) -> Result<SessionStatus, SessionError> {
        match command {
            SessionCommand::Play => self.play(),
            SessionCommand::Pause => self.pause(),
            SessionCommand::Stop => Ok(self.stop()),
            SessionCommand::Seek { t } => self.seek(t),
            SessionCommand::Speed { speed } => self.set_speed(speed),
        }
    }

    /// Stops the session: every arm is brought to rest and stays there.
    pub fn stop(&self) -> SessionStatus {
        lock(&self.playback).state = SessionState::Stopped;
        self.status()
    }

    /// Waits up to `timeout` for the session's recording to be finished (after [`Session::retire`],
    /// within a tick or a flush), so that a file is complete when the next session starts.
    pub fn wait_for_recording(&self, timeout: Duration) {
        let _ = self.recorded.recv_timeout(timeout);
    }

    /// Ends the session without waiting: from now on its lanes may only stop their arms, and
    /// its threads finish on their own (within a tick, or when a lane's link gives up).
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
    profile: Profile,
    source: SourceSpec,
    lanes: Vec<ControllerKind>,
    duration_s: Option<f64>,
    recording: Option<String>,
    /// Set by the recorder thread when the recording fails.
    recording_error: Arc<Mutex<Option<String>>>,
    /// Set when a box is let go elsewhere ([`Session::scene_changed`]).
    lane_notices: Arc<Mutex<Vec<Option<String>>>>,
}

impl StatusSeed {
    fn status(&self, p: &Playback, halt: &Halt) -> SessionStatus {
        let estop = halt.estopped();
        SessionStatus {
            id: self.id,
            profile: self.profile,
            state: if estop { SessionState::Stopped } else { p.state },
            source: self.source.clone(),
            lane_colours: lane_colours(&self.lanes),
            lanes: self.lanes.clone(),
            speed: p.speed,
            ref_t: p.ref_t,
            duration_s: self.duration_s,
            approaching: p.approaching,
            estop,
            recording: self.recording.clone(),
            recording_error: lock(&self.recording_error).clone(),
            lane_notices: lock(&self.lane_notices).clone(),
        }
    }
}
