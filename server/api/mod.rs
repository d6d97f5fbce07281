//! The browser console's server (axum): the static app and the robot description, a REST API
//! for the scene, controllers, traces and sessions, and one websocket (`/ws`) that streams a
//! frame every control tick and takes the operator's target, heartbeat, e-stop and session
//! commands. The control loops run on their own threads ([`crate::live`]); this side only reads
//! their frames from a broadcast channel, so no client can slow a tick. The listener bounds
//! connections and their timing ([`listener`]); requests from other sites or under unknown host
//! names are refused ([`site`]); the E-STOP trips a latch without taking a lock.

mod assets;
pub mod authority;
pub mod bodies;
pub mod listener;
pub mod messages;
mod rest;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod site;
pub mod traces;
mod ws;

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock};
use std::time::Instant;

use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use axum::{Router, middleware};
use listener::{Connections, ListenerLimits};
use site::SiteCheck;
use tokio::sync::{broadcast, watch};

use crate::config::{Profile, Setup};
use crate::control::{ControllerKind, Controllers};
use crate::link::{EstopEpoch, EstopLatch, LinkSpec};
use crate::live::wire::{EstopAck, ServerMessage, SessionEvent};
use crate::live::{
    LiveTick, Operator, Session, SessionContext, SessionError, SessionSpec, SessionStatus, SourceSpec, TickWatch,
};
use crate::record::store::RecordingStore;
use crate::reference::MAX_TRACE_BYTES;
use crate::scene::Scene;
use crate::sync::{lock, read, write};
use authority::{Access, Authority};
pub use messages::ClientMessage;
use traces::TraceStore;

/// How long starting a session waits for the last one's recording to be finished.
const RECORDING_FINISH_WAIT: std::time::Duration = std::time::Duration::from_secs(1);

/// Frames buffered per websocket client before a slow one starts missing frames.
const FRAME_BUFFER: usize = 64;

/// The console's shared state.
pub struct Console {
    setup: RwLock<Setup>,
    controllers: RwLock<Controllers>,
    traces: RwLock<TraceStore>,
    session: Mutex<Option<Session>>,
    operator: Arc<Mutex<Operator>>,
    frames: broadcast::Sender<Arc<str>>,
    ticks: TickWatch,
    started: Instant,
    next_session: AtomicU64,
    next_client: AtomicU64,
    urdf: String,
    robot: LinkSpec,
    recordings: Option<RecordingStore>,
    meshcat: Option<String>,
    authority: Authority,
    /// The E-STOP, tripped without a lock; every lane of every session reads it.
    estop: EstopLatch,
    /// Held by whichever lane is connected to the real arm.
    robot_seat: Arc<Mutex<()>>,
    site: SiteCheck,
    limits: ListenerLimits,
    shield_live: bool,
    profile: Option<Profile>,
    connections: Arc<Connections>,
}

/// How a console is set up beyond its controllers. The default: simulated arms, no recordings,
/// open access, and the shield on (as `serve` starts).
#[derive(Debug, Clone)]
pub struct ConsoleOptions {
    /// A real arm (or `sim-robot`, or one on a ROS 2 graph) for the single lane of every
    /// session; `LinkSpec::Sim`: simulated arms.
    pub robot: LinkSpec,
    /// Where every session's Rerun recording goes; `None`: sessions are not recorded.
    pub recordings: Option<RecordingStore>,
    /// A meshcat server (`tcp://host:port`) to mirror the arms and the scene to; see
    /// [`crate::record::meshcat`]. Needs the cargo feature `meshcat`.
    pub meshcat: Option<String>,
    /// Who may take control ([`authority`]); open by default.
    pub access: Access,
    /// Host names the console answers to besides IP addresses and `localhost` ([`site`]).
    pub allowed_hosts: Vec<String>,
    /// Connection cap and timeouts of the listener ([`listener`]).
    pub limits: ListenerLimits,
    /// Live sessions' lanes, and every lane on a real arm, run under the safety shield
    /// (`serve --shield`, on by default).
    pub shield_live: bool,
    /// Every session's profile unless its spec names one (`serve --profile`); `None`: the
    /// operator's for live sessions and on a real arm, the paper's for traces.
    pub profile: Option<Profile>,
}

impl Default for ConsoleOptions {
    fn default() -> Self {
        Self {
            robot: LinkSpec::Sim,
            recordings: None,
            meshcat: None,
            access: Access::default(),
            allowed_hosts: Vec::new(),
            limits: ListenerLimits::default(),
            shield_live: true,
            profile: None,
        }
    }
}

/// Why a request was refused (the HTTP status is chosen in [`rest`]).
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    #[error(transparent)]
    Session(#[from] SessionError),
    #[error("no trace `{0}` (see GET /api/traces)")]
    UnknownTrace(String),
    #[error("no session {0} is running")]
    UnknownSession(u64),
    #[error("the session thread could not be joined")]
    Internal,
}

impl Console {
    /// A console over `setup` and its `controllers`, drawing the arm from `urdf`. Starts the
    /// default session at once: the DRL policy following the live operator, held at home until
    /// an operator's heartbeat arrives, so that frames stream from the first moment.
    pub fn start(setup: Setup, controllers: Controllers, urdf: String) -> Result<Arc<Self>, ApiError> {
        Self::start_with(setup, controllers, urdf, ConsoleOptions::default())
    }

    /// A console with `options`: with a robot, every session's single lane drives that UR
    /// controller instead of a simulated arm (a lost connection or a stopped arm ends the lane
    /// with its reason shown; starting a new session reconnects); with a recordings directory,
    /// every session is recorded there.
    pub fn start_with(
        setup: Setup,
        controllers: Controllers,
        urdf: String,
        options: ConsoleOptions,
    ) -> Result<Arc<Self>, ApiError> {
        let ConsoleOptions {
            robot,
            recordings,
            meshcat,
            access,
            allowed_hosts,
            limits,
            shield_live,
            profile,
        } = options;
        let home = setup.params.episode.home;
        let (frames, _) = broadcast::channel(FRAME_BUFFER);
        let console = Arc::new(Self {
            operator: Arc::new(Mutex::new(Operator {
                target: setup.arm.tool_position(&home),
                alive_until: None,
                placed: Default::default(),
            })),
            setup: RwLock::new(setup),
            controllers: RwLock::new(controllers),
            traces: RwLock::new(TraceStore::default()),
            session: Mutex::new(None),
            frames,
            ticks: watch::channel(None).0,
            started: Instant::now(),
            next_session: AtomicU64::new(1),
            next_client: AtomicU64::new(1),
            urdf,
            robot,
            recordings,
            meshcat,
            authority: Authority::new(access),
            estop: EstopLatch::default(),
            robot_seat: Arc::new(Mutex::new(())),
            site: SiteCheck::new(allowed_hosts),
            limits,
            shield_live,
            profile,
            connections: Arc::new(Connections::default()),
        });
        console.start_session(SessionSpec {
            lanes: vec![ControllerKind::Drl],
            source: SourceSpec::Live,
            speed: 1.0,
            shield: None,
            profile: None,
        })?;
        Ok(console)
    }

    /// Replaces the running session with a new one: the explicit reset after an E-STOP. The
    /// old session is retired at once (its lanes can only stop their arms); this waits for its
    /// recording to be finished (a tick, up to a second on a stalled disk), not for its lanes,
    /// which finish on their own: neither this call nor an E-STOP waits for a slow arm.
    pub fn start_session(&self, spec: SessionSpec) -> Result<SessionStatus, ApiError> {
        self.start_session_from(spec, self.estop.epoch())
    }

    /// [`Console::start_session`] for a request that arrived when the E-STOP latch was at
    /// `epoch`: an E-STOP pressed while the session was being started stops it too.
    fn start_session_from(&self, spec: SessionSpec, epoch: EstopEpoch) -> Result<SessionStatus, ApiError> {
        let trace = match &spec.source {
            SourceSpec::Live => None,
            SourceSpec::Trace { id } => Some(
                read(&self.traces)
                    .get(id)
                    .ok_or_else(|| ApiError::UnknownTrace(id.clone()))?,
            ),
        };
        // A session starts in the scene as the console holds it (drags that were let go are in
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
            shield_live: self.shield_live,
            profile: self.profile,
            operator: self.operator.clone(),
            frames: self.frames.clone(),
            ticks: self.ticks.clone(),
            started: self.started,
            robot: self.robot.clone(),
            recordings: self.recordings.clone(),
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
    pub fn with_session<T>(&self, id: u64, f: impl FnOnce(&Session) -> Result<T, SessionError>) -> Result<T, ApiError> {
        let current = lock(&self.session);
        match current.as_ref() {
            Some(s) if id == 0 || s.id() == id => Ok(f(s)?),
            _ => Err(ApiError::UnknownSession(id)),
        }
    }

    /// E-STOP: trips the latch (lock-free; every lane holds its arm from its next command on,
    /// within a tick), then announces it with the running session's status.
    pub fn estop(&self) -> EstopAck {
        self.estop.trip();
        let status = lock(&self.session).as_ref().map(Session::status);
        if let Some(status) = &status {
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

    /// The E-STOP latch now (a request that may start a session takes it when it arrives).
    pub fn estop_epoch(&self) -> EstopEpoch {
        self.estop.epoch()
    }

    /// Restarts the running session in the current setup (after a scene change), unless it is
    /// stopped or e-stopped: those stay stopped, and the new setup is the next session's.
    fn restart_session(&self, epoch: EstopEpoch) -> Result<Option<SessionStatus>, ApiError> {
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
    pub fn replace_scene(&self, scene: Scene, epoch: EstopEpoch) -> Result<Scene, ApiError> {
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
    /// there from its next tick); `done`, the drag let go, also keeps it there in the console's
    /// scene for the next session, without restarting this one.
    pub fn move_box(&self, name: &str, center: nalgebra::Point3<f64>, done: bool, now: Instant) -> Result<(), String> {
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
        lock(&self.operator).placed.place(index, center, now);
        if done {
            let mut scene = (*setup.scene).clone();
            let b = &mut scene.boxes[index];
            b.center = center;
            b.velocity = nalgebra::Vector3::zeros();
            b.path = None;
            let setup = setup.with_scene(scene);
            let controllers = read(&self.controllers).with_plant(setup.plant());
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

    /// A number for the next websocket client's name (`client N`).
    pub fn next_client_number(&self) -> u64 {
        self.next_client.fetch_add(1, Ordering::Relaxed)
    }

    /// Who holds control.
    pub fn authority(&self) -> &Authority {
        &self.authority
    }

    /// The setup sessions run in now (the scene may have been replaced).
    pub fn setup(&self) -> Setup {
        read(&self.setup).clone()
    }

    /// Where session recordings go, if they are kept.
    pub fn recordings(&self) -> Option<&RecordingStore> {
        self.recordings.as_ref()
    }

    /// When the server started: tick frames carry their time (`t`) in seconds since then.
    pub fn started(&self) -> Instant {
        self.started
    }

    /// Makes `target` the live operator's (checked first: finite, within reach), with a heartbeat
    /// that lasts `heartbeat` (the operator is lost when it lapses). The caller holds the lease.
    pub fn set_live_target(
        &self,
        target: nalgebra::Point3<f64>,
        heartbeat: std::time::Duration,
        now: Instant,
    ) -> Result<(), String> {
        let target = crate::reference::checked_target(target)?;
        let mut operator = lock(&self.operator);
        operator.target = target;
        operator.heartbeat(now, heartbeat);
        Ok(())
    }

    /// The arm every session drives (`LinkSpec::Sim`: simulated arms).
    pub fn robot(&self) -> &LinkSpec {
        &self.robot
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

/// The console's routes over `console`.
pub fn router(console: Arc<Console>) -> Router {
    Router::new()
        .route("/", get(assets::index))
        .route("/app/{*path}", get(assets::app))
        .route("/vendor/{*path}", get(assets::vendor))
        .route("/urdf/ur5.urdf", get(assets::urdf))
        .route("/urdf/meshes/{*path}", get(assets::mesh))
        .route("/api/controllers", get(rest::controllers))
        .route("/api/model", get(rest::model))
        .route("/api/scene", get(rest::get_scene).put(rest::put_scene))
        .route(
            "/api/traces",
            get(rest::list_traces)
                .post(rest::upload_trace)
                .layer(DefaultBodyLimit::max(
                    (MAX_TRACE_BYTES + rest::UPLOAD_ENVELOPE_BYTES) as usize,
                )),
        )
        .route("/api/traces/{id}", get(rest::get_trace).delete(rest::delete_trace))
        .route("/api/sessions", get(rest::get_session).post(rest::create_session))
        .route(
            "/api/sessions/{id}",
            get(rest::get_session_by_id).delete(rest::stop_session),
        )
        .route("/api/sessions/{id}/{action}", post(rest::session_action))
        .route("/api/recordings", get(rest::list_recordings))
        .route("/api/recordings/{name}", get(rest::get_recording))
        .route("/api/authority", get(rest::authority))
        .route("/api/estop", post(rest::estop))
        .route("/ws", get(ws::upgrade))
        // Scenes, session requests and commands are small; trace uploads (above) may be large.
        .layer(DefaultBodyLimit::max(rest::MAX_REQUEST_BYTES))
        .layer(middleware::from_fn_with_state(console.clone(), rest::require_operator))
        .layer(middleware::from_fn_with_state(console.clone(), rest::same_site))
        .layer(middleware::from_fn_with_state(console.clone(), rest::within_time))
        .with_state(console)
}

/// Serves the console on `listener` until ctrl-c (or the future `shutdown` completes).
pub async fn serve(
    console: Arc<Console>,
    listener: tokio::net::TcpListener,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let app = router(console.clone());
    #[cfg(feature = "meshcat")]
    if let Some(url) = console.meshcat.clone() {
        let frames = console.subscribe();
        let source = console.clone();
        tokio::spawn(crate::record::meshcat::mirror(url, move || source.setup(), frames));
    }
    #[cfg(not(feature = "meshcat"))]
    if let Some(url) = &console.meshcat {
        tracing::warn!("not mirroring to meshcat at {url}: this build lacks the cargo feature `meshcat`");
    }
    let result = listener::serve(listener, app, console.limits, console.connections.clone(), shutdown).await;
    tokio::task::spawn_blocking(move || console.shutdown()).await.ok();
    result
}
