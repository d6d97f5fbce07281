//! The console's state and everything that can be done to it, as methods: start or replace the
//! session, replace the scene (which restarts the session in it), drag a box, the live
//! operator's target and heartbeat, the E-STOP, the uploaded traces, and the one seat at a real
//! arm. The HTTP side ([`crate::api`]) extracts a request, calls one of these, and responds; it
//! never holds a lock of the station's. The control loops run on the session's threads; the
//! station only swaps sessions and hands them what they start from.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock};
use std::time::{Duration, Instant};

use nalgebra::{Point3, Vector3};
use tokio::sync::{broadcast, watch};

use super::traces::{StoreFull, TraceInfo, TraceStore};
use super::wire::{EstopAck, ServerMessage, SessionEvent};
use super::{
    LiveTick, Operator, Session, SessionContext, SessionError, SessionSpec, SessionStatus, SourceSpec, TickWatch,
};
use crate::config::{Profile, Setup};
use crate::control::{ControllerKind, Controllers};
use crate::link::{EstopEpoch, EstopLatch, LinkSpec};
use crate::record::store::RecordingStore;
use crate::reference::Trace;
use crate::scene::Scene;
use crate::sync::{lock, read, write};

/// How long starting a session waits for the last one's recording to be finished.
const RECORDING_FINISH_WAIT: Duration = Duration::from_secs(1);

/// How far (m) a dragged box's bottom may be below the table top (the paper's box stands on it).
const BOX_IN_TABLE_TOLERANCE_M: f64 = 0.001;

/// Frames buffered per websocket client before a slow one starts missing frames.
const FRAME_BUFFER: usize = 64;

/// What the station drives and keeps beyond its setup. The default: simulated arms, no
/// recordings, the shield on for live sessions (as `serve` starts), each session's profile its
/// own.
#[derive(Debug, Clone)]
pub struct StationOptions {
    /// A real arm (or `sim-robot`, or one on a ROS 2 graph) for the single lane of every
    /// session; `LinkSpec::Sim`: simulated arms.
    pub robot: LinkSpec,
    /// Where every session's Rerun recording goes; `None`: sessions are not recorded.
    pub recordings: Option<RecordingStore>,
    /// Live sessions' lanes, and every lane on a real arm, run under the safety shield
    /// (`serve --shield`, on by default).
    pub shield_live: bool,
    /// Every session's profile unless its spec names one (`serve --profile`); `None`: the
    /// operator's for live sessions and on a real arm, the paper's for traces.
    pub profile: Option<Profile>,
    /// On a real arm, scenes with moving boxes are accepted: they follow tracked objects
    /// (`serve --tracked-obstacles`). Otherwise a moving box would make the shield dodge an
    /// obstacle that is not there.
    pub tracked_obstacles: bool,
}

impl Default for StationOptions {
    fn default() -> Self {
        Self {
            robot: LinkSpec::Sim,
            recordings: None,
            shield_live: true,
            profile: None,
            tracked_obstacles: false,
        }
    }
}

/// Whether a session's lanes run under the safety shield when its spec does not say
/// ([`super::SessionSpec::shield`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct ShieldDefaults {
    /// Live teleop's lanes (`serve --shield`, on unless turned off).
    pub live: bool,
    /// A trace's lanes: raw on simulated arms, the paper's controllers as `run` and `eval`
    /// play them; shielded on a real arm.
    pub trace: bool,
    /// On a real arm the console sets the shield for every lane, and a session may only repeat it.
    pub fixed: bool,
}

/// Why the station refused.
#[derive(Debug, thiserror::Error)]
pub enum StationError {
    #[error(transparent)]
    Session(#[from] SessionError),
    #[error("no trace `{0}` (see GET /api/traces)")]
    UnknownTrace(String),
    #[error("no session {0} is running")]
    UnknownSession(u64),
    #[error(
        "box `{0}` moves: on a real arm the shield would move the arm out of the way of an obstacle that may not be there; the console accepts moving boxes when started with --tracked-obstacles"
    )]
    UntrackedMovingBox(String),
}

/// The console's state.
pub struct Station {
    setup: RwLock<Setup>,
    controllers: RwLock<Controllers>,
    traces: RwLock<TraceStore>,
    session: Mutex<Option<Session>>,
    operator: Arc<Mutex<Operator>>,
    frames: broadcast::Sender<Arc<str>>,
    ticks: TickWatch,
    started: Instant,
    next_session: AtomicU64,
    options: StationOptions,
    /// The E-STOP, tripped without a lock; every lane of every session reads it.
    estop: EstopLatch,
    /// Held by whichever lane is connected to the real arm.
    robot_seat: Arc<Mutex<()>>,
}

impl Station {
    /// A station over `setup` and its `controllers`. Starts the default session at once: the DRL
    /// policy following the live operator, held at home until an operator's heartbeat arrives,
    /// so that frames stream from the first moment.
    pub fn start(mut setup: Setup, controllers: Controllers, options: StationOptions) -> Result<Self, StationError> {
        // `[live] rate_hz` is the fastest the loop ticks: on a real arm, no faster than its
        // controller takes commands.
        if let Some(arm_rate) = options.robot.command_rate_hz()
            && arm_rate < setup.params.live.rate_hz
        {
            tracing::info!("the arm takes commands at {arm_rate} Hz: sessions tick at that rate");
            setup.params.live.rate_hz = arm_rate.max(1.0 / setup.scoring_period());
        }
        let home = setup.params.episode.home;
        let station = Self {
            operator: Arc::new(Mutex::new(Operator {
                target: setup.arm.tool_position(&home),
                target_at: None,
                target_age_ms: None,
                alive_until: None,
                placed: Default::default(),
            })),
            setup: RwLock::new(setup),
            controllers: RwLock::new(controllers),
            traces: RwLock::new(TraceStore::default()),
            session: Mutex::new(None),
            frames: broadcast::channel(FRAME_BUFFER).0,
            ticks: watch::channel(None).0,
            started: Instant::now(),
            next_session: AtomicU64::new(1),
            options,
            estop: EstopLatch::default(),
            robot_seat: Arc::new(Mutex::new(())),
        };
        station.start_session(SessionSpec {
            lanes: vec![ControllerKind::Drl],
            source: SourceSpec::Live,
            speed: 1.0,
            shield: None,
            profile: None,
        })?;
        Ok(station)
    }

    /// Replaces the running session with a new one: the explicit reset after an E-STOP. The
    /// old session is retired at once (its lanes can only stop their arms); this waits for its
    /// recording to be finished (a tick, up to a second on a stalled disk), not for its lanes,
    /// which finish on their own: neither this call nor an E-STOP waits for a slow arm.
    pub fn start_session(&self, spec: SessionSpec) -> Result<SessionStatus, StationError> {
        self.start_session_from(spec, self.estop.epoch())
    }

    /// [`Station::start_session`] for a request that arrived when the E-STOP latch was at
    /// `epoch`: an E-STOP pressed while the session was being started stops it too.
    pub fn start_session_from(&self, spec: SessionSpec, epoch: EstopEpoch) -> Result<SessionStatus, StationError> {
        let trace = match &spec.source {
            SourceSpec::Live => None,
            SourceSpec::Trace { id } => Some(
                read(&self.traces)
                    .get(id)
                    .ok_or_else(|| StationError::UnknownTrace(id.clone()))?,
            ),
        };
        // A session starts in the scene as the station holds it (drags that were let go are in
        // it): none of the last session's drags is replayed.
        lock(&self.operator).placed = Default::default();
        if let SourceSpec::Live = spec.source {
            // A new live session starts where the operator's target was left, at home.
            let setup = read(&self.setup);
            lock(&self.operator).target = setup.arm.tool_position(&setup.params.episode.home);
        }
        let context = SessionContext {
            setup: read(&self.setup).clone(),
            controllers: read(&self.controllers).clone(),
            shield_live: self.options.shield_live,
            profile: self.options.profile,
            operator: self.operator.clone(),
            frames: self.frames.clone(),
            ticks: self.ticks.clone(),
            started: self.started,
            robot: self.options.robot.clone(),
            recordings: self.options.recordings.clone(),
            estop: epoch,
            robot_seat: self.robot_seat.clone(),
        };
        let id = self.next_session.fetch_add(1, Ordering::SeqCst);
        let session = Session::start(id, spec, trace, &context)?;
        let status = session.status();
        // The lock is held for the swap only: an E-STOP or a status request never waits on it.
        let old = lock(&self.session).replace(session);
        if let Some(old) = old {
            old.retire();
            // Its recording is complete when this returns (a tick, a flush), unless the disk
            // stalls; its lanes may take longer (a slow arm), and are not waited for.
            old.wait_for_recording(RECORDING_FINISH_WAIT);
            let name = format!("session-{}-end", old.id());
            // Without a thread to wait on it, the retired session's threads still end by
            // themselves (its drop only retires it).
            if let Err(e) = std::thread::Builder::new().name(name).spawn(move || old.shutdown()) {
                tracing::warn!("the last session's threads end unwatched: {e}");
            }
        }
        let event = ServerMessage::Session {
            event: SessionEvent::Started,
            session: &status,
        };
        let _ = self.frames.send(event.to_text());
        Ok(status)
    }

    /// Runs `f` on session `id` (0: whichever is running).
    pub fn with_session<T>(
        &self,
        id: u64,
        f: impl FnOnce(&Session) -> Result<T, SessionError>,
    ) -> Result<T, StationError> {
        let current = lock(&self.session);
        match current.as_ref() {
            Some(s) if id == 0 || s.id() == id => Ok(f(s)?),
            _ => Err(StationError::UnknownSession(id)),
        }
    }

    /// E-STOP: trips the latch (lock-free; every lane holds its arm from its next command on,
    /// within a tick), then announces it with the running session's status.
    pub fn estop(&self) -> EstopAck {
        self.estop.trip();
        let session = lock(&self.session);
        let status = session.as_ref().map(Session::status);
        // Every page is told once per stop: a repeat (a held button, a flood of them) latches
        // the same stop again and is acknowledged to its sender only, so that it costs the
        // other clients nothing (each broadcast is a frame to every client, ahead of the ticks).
        let first = session.as_ref().is_some_and(|s| s.first_estop());
        drop(session);
        if let Some(status) = status.as_ref().filter(|_| first) {
            let event = ServerMessage::Session {
                event: SessionEvent::Estop,
                session: status,
            };
            let _ = self.frames.send(event.to_text());
        }
        EstopAck {
            latched: true,
            session: status,
        }
    }

    /// An E-STOP repeated by a client that was just acknowledged: the latch is tripped again
    /// (lock-free, so a held button or a flood costs the loop nothing), and nothing else.
    pub fn estop_again(&self) {
        self.estop.trip();
    }

    /// The E-STOP latch now (a request that may start a session takes it when it arrives).
    pub fn estop_epoch(&self) -> EstopEpoch {
        self.estop.epoch()
    }

    /// Restarts the running session in the current setup (after a scene change), unless it is
    /// stopped or e-stopped: those stay stopped, and the new setup is the next session's.
    fn restart_session(&self, epoch: EstopEpoch) -> Result<Option<SessionStatus>, StationError> {
        let spec = match lock(&self.session).as_ref() {
            Some(s) if !s.is_stopped() => s.spec().clone(),
            _ => return Ok(None),
        };
        if epoch.tripped() {
            return Ok(None);
        }
        self.start_session_from(spec, epoch).map(Some)
    }

    /// Replaces the scene: the controllers are rebuilt for it, the running session restarts in
    /// it from home (unless it is stopped or e-stopped: it stays stopped), and every client is
    /// told, so that every page draws the scene the arms now run in.
    pub fn replace_scene(&self, scene: Scene, epoch: EstopEpoch) -> Result<Scene, StationError> {
        if self.options.robot.is_real_time()
            && !self.options.tracked_obstacles
            && let Some(moving) = scene.boxes.iter().find(|b| b.moves())
        {
            return Err(StationError::UntrackedMovingBox(moving.name.clone()));
        }
        let setup = read(&self.setup).with_scene(scene);
        let controllers = read(&self.controllers).with_plant(setup.plant());
        *write(&self.controllers) = controllers;
        *write(&self.setup) = setup;
        let restarted = self.restart_session(epoch)?;
        let scene = (*read(&self.setup).scene).clone();
        let event = ServerMessage::Scene {
            scene: &scene,
            restarted: restarted.as_ref(),
            placed: None,
        };
        let _ = self.frames.send(event.to_text());
        Ok(scene)
    }

    /// The operator drags box `name` to `center` in the running session (every lane sees it
    /// there from its next tick); `done`, the drag let go, also keeps it there in the station's
    /// scene for the next session, without restarting this one.
    pub fn move_box(&self, name: &str, center: Point3<f64>, done: bool, now: Instant) -> Result<(), String> {
        if !center
            .iter()
            .all(|c| c.is_finite() && c.abs() <= crate::scene::MAX_BOX_OFFSET_M)
        {
            return Err(format!(
                "box `{name}`: centre {:?} must be finite and within {} m of the base along each axis; ignored",
                center.coords.as_slice(),
                crate::scene::MAX_BOX_OFFSET_M
            ));
        }
        let setup = read(&self.setup).clone();
        let index = setup
            .scene
            .boxes
            .iter()
            .position(|b| b.name == name)
            .ok_or_else(|| format!("the scene has no box `{name}`; ignored"))?;
        // A box the operator drags stands on the table or above it: one pushed into the table
        // top would be a scene no arm can be in, and no policy was trained with.
        if let Some(table) = setup.scene.table {
            let bottom = center.z - setup.scene.boxes[index].size.z / 2.0;
            if bottom < table.height - BOX_IN_TABLE_TOLERANCE_M {
                return Err(format!(
                    "box `{name}`: its bottom would be {:.0} mm inside the table top (z = {:.3} m); a box stands on the table or above it; ignored",
                    (table.height - bottom) * 1000.0,
                    table.height
                ));
            }
        }
        // Nor into the arm's base, which nothing can move out of its way.
        let base = setup.arm.base_keepout();
        let half = setup.scene.boxes[index].half_extents();
        let off_axis = crate::scene::footprint_distance_from_axis(&center, &half);
        if off_axis < base.radius_m && center.z - half.z < base.top_m {
            return Err(format!(
                "box `{name}`: it would stand {:.0} mm into the arm's base (the base and shoulder take {:.0} mm round the base axis, up to z = {:.3} m); ignored",
                (base.radius_m - off_axis) * 1000.0,
                base.radius_m * 1000.0,
                base.top_m
            ));
        }
        lock(&self.operator).placed.place(index, center, now);
        if done {
            let mut scene = (*setup.scene).clone();
            let b = &mut scene.boxes[index];
            b.center = center;
            b.velocity = Vector3::zeros();
            b.path = None;
            let setup = setup.with_scene(scene);
            let controllers = read(&self.controllers).with_plant(setup.plant());
            if let Some(session) = lock(&self.session).as_ref() {
                session.scene_changed(&controllers, &setup);
            }
            *write(&self.controllers) = controllers;
            // Every page's scene editor shows where the box now is.
            let event = ServerMessage::Scene {
                scene: &setup.scene,
                restarted: None,
                placed: Some(name),
            };
            let _ = self.frames.send(event.to_text());
            *write(&self.setup) = setup;
        }
        Ok(())
    }

    /// Makes `target` the live operator's (checked first: finite, within reach), with a heartbeat
    /// that lasts `heartbeat` (the operator is lost when it lapses); `age_ms`: how long it took
    /// from the page's input to the server, where the page stamped it. The caller holds the lease.
    pub fn set_live_target(
        &self,
        target: Point3<f64>,
        age_ms: Option<f64>,
        heartbeat: Duration,
        now: Instant,
    ) -> Result<(), String> {
        let target = crate::reference::checked_target(target)?;
        let mut operator = lock(&self.operator);
        operator.target = target;
        operator.target_at = Some(now);
        operator.target_age_ms = age_ms;
        operator.heartbeat(now, heartbeat);
        Ok(())
    }

    /// The live operator is still there, for `heartbeat` from `now`.
    pub fn heartbeat(&self, now: Instant, heartbeat: Duration) {
        lock(&self.operator).heartbeat(now, heartbeat);
    }

    /// Which lanes run under the shield when a session's spec names none: the one default the
    /// page, REST clients and the CLI's `serve` share.
    pub fn shield_defaults(&self) -> ShieldDefaults {
        let real = self.options.robot.is_real_time();
        ShieldDefaults {
            live: self.options.shield_live,
            trace: real && self.options.shield_live,
            fixed: real,
        }
    }

    /// The setup sessions run in now (the scene may have been replaced).
    pub fn setup(&self) -> Setup {
        read(&self.setup).clone()
    }

    /// The scene sessions run in now.
    pub fn scene(&self) -> Scene {
        (*read(&self.setup).scene).clone()
    }

    /// The traces a session can play: the built-in sets' and the uploaded ones.
    pub fn traces(&self) -> Vec<TraceInfo> {
        read(&self.traces).list()
    }

    /// Trace `id`, if there is one.
    pub fn trace(&self, id: &str) -> Option<Arc<Trace>> {
        read(&self.traces).get(id)
    }

    /// Keeps an uploaded trace (refused once the store is full).
    pub fn add_trace(&self, trace: Trace) -> Result<TraceInfo, StoreFull> {
        write(&self.traces).insert(trace)
    }

    /// Forgets uploaded trace `id`; false when there is none (the built-in ones stay).
    pub fn remove_trace(&self, id: &str) -> bool {
        write(&self.traces).remove(id)
    }

    /// Where session recordings go, if they are kept.
    pub fn recordings(&self) -> Option<&RecordingStore> {
        self.options.recordings.as_ref()
    }

    /// When the server started: tick frames carry their time (`t`) in seconds since then.
    pub fn started(&self) -> Instant {
        self.started
    }

    /// Whether the arm every session drives is itself on the ROS 2 graph (`--robot ros2`).
    pub fn drives_over_ros2(&self) -> bool {
        #[cfg(feature = "ros2")]
        {
            matches!(self.options.robot, LinkSpec::Ros2(_))
        }
        #[cfg(not(feature = "ros2"))]
        {
            false
        }
    }

    /// The running session's latest tick, as data.
    pub fn watch_ticks(&self) -> watch::Receiver<Option<Arc<LiveTick>>> {
        self.ticks.subscribe()
    }

    /// New frames from now on.
    pub fn subscribe(&self) -> broadcast::Receiver<Arc<str>> {
        self.frames.subscribe()
    }

    /// Stops every arm and thread (at shutdown).
    pub fn shutdown(&self) {
        if let Some(s) = lock(&self.session).take() {
            s.shutdown();
        }
    }
}
