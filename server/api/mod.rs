//! The browser console's server (axum): the static app and the robot description, a REST API
//! for the scene, controllers, traces and sessions, and one websocket (`/ws`) that streams a
//! frame every control tick and takes the operator's target, heartbeat, e-stop and session
//! commands. Handlers extract a request, call one method of the console's state
//! ([`crate::live::station::Station`]) and respond; the control loops run on their own threads
//! ([`crate::live`]), and this side only reads their frames from a broadcast channel, so no
//! client can slow a tick. The listener bounds
//! connections and their timing ([`listener`]), websockets take seats that no client can hold
//! the operator out of ([`seats`]); requests from other sites or under unknown host
//! names are refused ([`site`]); the E-STOP trips a latch without taking a lock.

mod assets;
pub mod authority;
pub mod bodies;
pub mod clock;
pub mod listener;
pub mod messages;
mod rest;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod seats;
pub mod site;
mod ws;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use axum::{Router, middleware};
use listener::Connections;
pub use listener::ListenerLimits;
use seats::Seats;
use site::SiteCheck;

use crate::config::Setup;
use crate::control::Controllers;
use crate::live::station::{Station, StationError, StationOptions};
use crate::reference::MAX_TRACE_BYTES;
use authority::{Access, Authority};
pub use messages::ClientMessage;

/// The console: the station (the state every request acts on) and what the HTTP side keeps
/// of its own — who may drive, which sites and hosts it answers, its listener's limits.
pub struct Console {
    station: Station,
    next_client: AtomicU64,
    urdf: String,
    meshcat: Option<String>,
    authority: Authority,
    site: SiteCheck,
    limits: ListenerLimits,
    connections: Arc<Connections>,
    /// The websocket seats: the longest-connected viewer makes room for a newcomer.
    seats: Arc<Seats>,
}

/// How a console is set up beyond its controllers. The default: simulated arms, no recordings,
/// open access, and the shield on (as `serve` starts).
#[derive(Debug, Clone, Default)]
pub struct ConsoleOptions {
    /// What the sessions drive and keep: the arm, recordings, the shield, the profile.
    pub station: StationOptions,
    /// A meshcat server (`tcp://host:port`) to mirror the arms and the scene to; see
    /// [`crate::record::meshcat`]. Needs the cargo feature `meshcat`.
    pub meshcat: Option<String>,
    /// Who may take control ([`authority`]); open by default.
    pub access: Access,
    /// Host names the console answers to besides IP addresses and `localhost` ([`site`]).
    pub allowed_hosts: Vec<String>,
    /// Connection cap and timeouts of the listener ([`listener`]).
    pub limits: ListenerLimits,
}

/// Why a request was refused (the HTTP status is chosen in [`rest`]).
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    #[error(transparent)]
    Station(#[from] StationError),
    #[error("the session thread could not be joined")]
    Internal,
}

impl Console {
    /// A console over `setup` and its `controllers`, drawing the arm from `urdf`, its station
    /// started with the default session.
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
            station,
            meshcat,
            access,
            allowed_hosts,
            limits,
        } = options;
        Ok(Arc::new(Self {
            station: Station::start(setup, controllers, station)?,
            next_client: AtomicU64::new(1),
            urdf,
            meshcat,
            authority: Authority::new(access),
            site: SiteCheck::new(allowed_hosts),
            seats: Seats::new(limits.max_websockets()),
            limits,
            connections: Arc::new(Connections::default()),
        }))
    }

    /// The state every request acts on.
    pub fn station(&self) -> &Station {
        &self.station
    }

    /// A number for the next websocket client's name (`client N`).
    pub fn next_client_number(&self) -> u64 {
        self.next_client.fetch_add(1, Ordering::Relaxed)
    }

    /// The websocket seats.
    pub fn seats(&self) -> &Arc<Seats> {
        &self.seats
    }

    /// Who holds control.
    pub fn authority(&self) -> &Authority {
        &self.authority
    }

    /// Stops every arm and thread (at shutdown).
    pub fn shutdown(&self) {
        self.station.shutdown();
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
        .route(
            "/api/scene",
            get(rest::get_scene)
                .put(rest::put_scene)
                .layer(DefaultBodyLimit::max(crate::scene::MAX_SCENE_BYTES)),
        )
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
        // Session requests and commands are small; scenes and trace uploads (above) may be large.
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
        let ticks = console.station.watch_ticks();
        let source = console.clone();
        tokio::spawn(crate::record::meshcat::mirror(
            url,
            move || source.station.setup(),
            ticks,
        ));
    }
    #[cfg(not(feature = "meshcat"))]
    if let Some(url) = &console.meshcat {
        tracing::warn!("not mirroring to meshcat at {url}: this build lacks the cargo feature `meshcat`");
    }
    let result = listener::serve(listener, app, console.limits, console.connections.clone(), shutdown).await;
    tokio::task::spawn_blocking(move || console.shutdown()).await.ok();
    result
}
