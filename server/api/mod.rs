//! The browser console's server (axum): the static app and the robot description, a REST API
//! for the scene, controllers, traces and sessions, and one websocket (`/ws`) that streams a
//! frame every control tick and takes the operator's target, heartbeat, e-stop and session
//! commands. The control loops run on their own threads ([`session`]); this side only reads
//! their frames from a broadcast channel, so no client can slow a tick.

mod assets;
pub mod authority;
pub mod messages;
mod rest;
pub mod session;
pub mod traces;
mod ws;

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock};
use std::time::Instant;

use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use axum::{Router, middleware};
use tokio::sync::broadcast;

use crate::config::{ControllerKind, Controllers, Setup};
use crate::link::rtde::RobotAddress;
use crate::record::store::RecordingStore;
use crate::reference::MAX_TRACE_BYTES;
use authority::{Access, Authority};
pub use messages::ClientMessage;
use session::{Operator, Session, SessionContext, SessionError, SessionSpec, SessionStatus, SourceSpec, lock};
use traces::TraceStore;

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
    started: Instant,
    next_session: AtomicU64,
    urdf: String,
    robot: Option<RobotAddress>,
    recordings: Option<RecordingStore>,
    meshcat: Option<String>,
    authority: Authority,
}

/// How a console is set up beyond its controllers.
#[derive(Debug, Clone, Default)]
pub struct ConsoleOptions {
    /// A real arm (or `sim-robot`) for the single lane of every session; `None`: simulated arms.
    pub robot: Option<RobotAddress>,
    /// Where every session's Rerun recording goes; `None`: sessions are not recorded.
    pub recordings: Option<RecordingStore>,
    /// A meshcat server (`tcp://host:port`) to mirror the arms and the scene to; see
    /// [`crate::record::meshcat`]. Needs the cargo feature `meshcat`.
    pub meshcat: Option<String>,
    /// Who may take control ([`authority`]); open by default.
    pub access: Access,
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

/// Only `std::sync` locks here: a poisoned one still holds valid data (see [`lock`]).
fn read<T>(l: &RwLock<T>) -> std::sync::RwLockReadGuard<'_, T> {
    l.read().unwrap_or_else(|p| p.into_inner())
}

fn write<T>(l: &RwLock<T>) -> std::sync::RwLockWriteGuard<'_, T> {
    l.write().unwrap_or_else(|p| p.into_inner())
}

impl Console {
    /// A console over `controllers` (and their setup), drawing the arm from `urdf`. Starts the
    /// default session at once: the DRL policy following the live operator, held at home until
    /// an operator's heartbeat arrives, so that frames stream from the first moment.
    pub fn start(controllers: Controllers, urdf: String) -> Result<Arc<Self>, ApiError> {
        Self::start_with(controllers, urdf, ConsoleOptions::default())
    }

    /// A console with `options`: with a robot, every session's single lane drives that UR
    /// controller instead of a simulated arm (a lost connection or a stopped arm ends the lane
    /// with its reason shown; starting a new session reconnects); with a recordings directory,
    /// every session is recorded there.
    pub fn start_with(controllers: Controllers, urdf: String, options: ConsoleOptions) -> Result<Arc<Self>, ApiError> {
        let ConsoleOptions {
            robot,
            recordings,
            meshcat,
            access,
        } = options;
        let setup = controllers.setup().clone();
        let home = setup.params.episode.home;
        let (frames, _) = broadcast::channel(FRAME_BUFFER);
        let console = Arc::new(Self {
            operator: Arc::new(Mutex::new(Operator {
                target: setup.arm.tool_position(&home),
                last_heartbeat: None,
            })),
            setup: RwLock::new(setup),
            controllers: RwLock::new(controllers),
            traces: RwLock::new(TraceStore::default()),
            session: Mutex::new(None),
            frames,
            started: Instant::now(),
            next_session: AtomicU64::new(1),
            urdf,
            robot,
            recordings,
            meshcat,
            authority: Authority::new(access),
        });
        console.start_session(SessionSpec {
            lanes: vec![ControllerKind::Drl],
            source: SourceSpec::Live,
            speed: 1.0,
        })?;
        Ok(console)
    }

    /// Replaces the running session with a new one. Blocks for up to a control period while
    /// the old session's arms stop.
    pub fn start_session(&self, spec: SessionSpec) -> Result<SessionStatus, ApiError> {
        let trace = match &spec.source {
            SourceSpec::Live => None,
            SourceSpec::Trace { id } => Some(
                read(&self.traces)
                    .get(id)
                    .ok_or_else(|| ApiError::UnknownTrace(id.clone()))?,
            ),
        };
        if let SourceSpec::Live = spec.source {
            // A new live session starts where the operator's target was left, at home.
            let setup = read(&self.setup);
            lock(&self.operator).target = setup.arm.tool_position(&setup.params.episode.home);
        }
        let context = SessionContext {
            controllers: read(&self.controllers).clone(),
            operator: self.operator.clone(),
            frames: self.frames.clone(),
            started: self.started,
            robot: self.robot.clone(),
            recordings: self.recordings.clone(),
        };
        let mut current = lock(&self.session);
        let id = self.next_session.fetch_add(1, Ordering::SeqCst);
        let session = Session::start(id, spec, trace, &context)?;
        if let Some(old) = current.replace(session) {
            old.shutdown();
        }
        let status = current.as_ref().map(Session::status).ok_or(ApiError::Internal)?;
        let event = serde_json::json!({ "type": "session", "event": "started", "session": status });
        let _ = self.frames.send(event.to_string().into());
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

    /// E-stop: the running session stops and its arms come to rest.
    pub fn estop(&self) {
        if let Some(s) = lock(&self.session).as_ref() {
            let status = s.stop(true);
            let event = serde_json::json!({ "type": "session", "event": "estop", "session": status });
            let _ = self.frames.send(event.to_string().into());
        }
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
        .route("/urdf/ur5.urdf", get(assets::urdf))
        .route("/api/controllers", get(rest::controllers))
        .route("/api/model", get(rest::model))
        .route("/api/scene", get(rest::get_scene).put(rest::put_scene))
        .route("/api/traces", get(rest::list_traces).post(rest::upload_trace))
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
        .route("/ws", get(ws::upgrade))
        // Trace files up to the parser's limit, plus room for a multipart envelope.
        .layer(DefaultBodyLimit::max(
            (MAX_TRACE_BYTES + rest::UPLOAD_ENVELOPE_BYTES) as usize,
        ))
        .layer(middleware::from_fn_with_state(console.clone(), rest::require_operator))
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
    let result = axum::serve(
        listener,
        app.into_make_service_with_connect_info::<std::net::SocketAddr>(),
    )
    .with_graceful_shutdown(shutdown)
    .await;
    tokio::task::spawn_blocking(move || console.shutdown()).await.ok();
    result
}
