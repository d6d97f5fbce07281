//! The REST half of the console API. Every error is JSON, `{"error": {"message": …}}`, with
//! the line, column and reason of a refused trace upload.

use std::sync::Arc;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Path, Request, State};
use axum::http::{Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use tokio::io::AsyncReadExt;

use super::authority::AuthorityError;
use super::bodies::{ControllerInfo, ErrorBody, ModelBody, RecordingList, TracePath, UploadErrorBody};
use super::{ApiError, Console};
use crate::live::station::StationError;
use crate::live::traces::UploadError;
use crate::live::{SessionCommand, SessionError, SessionSpec};
use crate::record::store::StoreError;
use crate::reference::{Trace, TraceFormat};
use crate::scene::Scene;

fn error(status: StatusCode, message: impl Into<String>) -> Response {
    (status, Json(ErrorBody::new(message))).into_response()
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let status = match &self {
            ApiError::Station(StationError::Session(SessionError::Stopped | SessionError::Failed)) => {
                StatusCode::CONFLICT
            }
            ApiError::Station(StationError::Session(SessionError::Threads(_))) => StatusCode::SERVICE_UNAVAILABLE,
            ApiError::Station(StationError::Session(_)) => StatusCode::BAD_REQUEST,
            ApiError::Station(StationError::UnknownTrace(_) | StationError::UnknownSession(_)) => StatusCode::NOT_FOUND,
            ApiError::Station(StationError::UntrackedMovingBox(_)) => StatusCode::UNPROCESSABLE_ENTITY,
            ApiError::Internal => StatusCode::INTERNAL_SERVER_ERROR,
        };
        error(status, self.to_string())
    }
}

pub async fn controllers() -> Response {
    Json(ControllerInfo::all()).into_response()
}

/// What the browser needs to draw the scene and the MPC's model: the sphere cover (per link,
/// in the link's frame), each box's ellipsoid, the period and the home configuration.
pub async fn model(State(console): State<Arc<Console>>) -> Response {
    let station = console.station();
    Json(ModelBody::of(&station.setup(), station.shield_defaults())).into_response()
}

pub async fn get_scene(State(console): State<Arc<Console>>) -> Response {
    Json(console.station().scene()).into_response()
}

/// Replaces the scene (JSON, the fields of `urdf/scene.toml`) and restarts the running session
/// in it, from home — unless that session is stopped or e-stopped: it stays stopped, and the
/// scene is the next session's (a scene change never undoes an E-STOP).
pub async fn put_scene(State(console): State<Arc<Console>>, body: Bytes) -> Response {
    let epoch = console.station().estop_epoch();
    let Ok(text) = std::str::from_utf8(&body) else {
        return error(StatusCode::BAD_REQUEST, "the scene must be UTF-8 JSON");
    };
    let scene = match Scene::parse(text, "request body") {
        Ok(scene) if text.trim_start().starts_with('{') => scene,
        Ok(_) => return error(StatusCode::BAD_REQUEST, "the scene must be a JSON object"),
        Err(e) => return error(StatusCode::BAD_REQUEST, e.to_string()),
    };
    let restart = tokio::task::spawn_blocking(move || console.station().replace_scene(scene, epoch)).await;
    match restart {
        Ok(Ok(scene)) => Json(scene).into_response(),
        Ok(Err(e)) => ApiError::from(e).into_response(),
        Err(_) => ApiError::Internal.into_response(),
    }
}

pub async fn list_traces(State(console): State<Arc<Console>>) -> Response {
    Json(console.station().traces()).into_response()
}

/// A trace's samples at 10 Hz (for drawing its path).
pub async fn get_trace(State(console): State<Arc<Console>>, Path(id): Path<String>) -> Response {
    let Some(trace) = console.station().trace(&id) else {
        return ApiError::from(StationError::UnknownTrace(id)).into_response();
    };
    Json(TracePath::of(id, &trace)).into_response()
}

pub async fn delete_trace(State(console): State<Arc<Console>>, Path(id): Path<String>) -> Response {
    if console.station().remove_trace(&id) {
        StatusCode::NO_CONTENT.into_response()
    } else {
        ApiError::from(StationError::UnknownTrace(id)).into_response()
    }
}

/// `POST /api/traces`: the file as the body (`text/csv`, `application/json`, or anything else,
/// told apart by content), or as the first file field of a multipart form.
pub async fn upload_trace(State(console): State<Arc<Console>>, request: Request) -> Response {
    // Refused from its declared length, before a byte of the body is read.
    let declared = request
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let limit = crate::reference::MAX_TRACE_BYTES + UPLOAD_ENVELOPE_BYTES;
    if let Some(length) = declared.filter(|l| *l > limit) {
        return error(
            StatusCode::PAYLOAD_TOO_LARGE,
            format!(
                "the upload is {length} bytes; traces of at most {} bytes are accepted (length limit)",
                crate::reference::MAX_TRACE_BYTES
            ),
        );
    }
    let content_type = request
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_ascii_lowercase();
    let (bytes, name) = if content_type.starts_with("multipart/form-data") {
        let mut form = match Multipart::from_request(request, &()).await {
            Ok(form) => form,
            Err(e) => return error(StatusCode::BAD_REQUEST, format!("bad multipart form: {e}")),
        };
        match form.next_field().await {
            Ok(Some(field)) => {
                // Kept, listed to every client and put in every error about the file: bounded.
                let name = crate::checks::stored_name(field.file_name().unwrap_or("upload"));
                match field.bytes().await {
                    Ok(bytes) => (bytes, name),
                    Err(e) => return error(StatusCode::BAD_REQUEST, format!("cannot read the form's file: {e}")),
                }
            }
            Ok(None) => return error(StatusCode::BAD_REQUEST, "the form holds no file"),
            Err(e) => return error(StatusCode::BAD_REQUEST, format!("bad multipart form: {e}")),
        }
    } else {
        match Bytes::from_request(request, &()).await {
            Ok(bytes) => (bytes, "upload".to_owned()),
            Err(e) => return error(e.status(), format!("cannot read the trace: {}", e.body_text())),
        }
    };
    let format = if content_type.starts_with("text/csv") {
        TraceFormat::Csv
    } else if content_type.starts_with("application/json") {
        TraceFormat::Json
    } else {
        TraceFormat::sniff(&bytes)
    };
    match Trace::parse(&bytes, format, &name) {
        Ok(trace) => match console.station().add_trace(trace) {
            Ok(info) => (StatusCode::CREATED, Json(info)).into_response(),
            Err(full) => error(
                StatusCode::INSUFFICIENT_STORAGE,
                format!("{full}; DELETE /api/traces/ID one first"),
            ),
        },
        Err(e) => {
            let body = UploadErrorBody {
                error: UploadError::from(&e),
            };
            (StatusCode::BAD_REQUEST, Json(body)).into_response()
        }
    }
}

pub async fn get_session(State(console): State<Arc<Console>>) -> Response {
    match console.station().with_session(0, |s| Ok(s.status())) {
        Ok(status) => Json(status).into_response(),
        Err(e) => ApiError::from(e).into_response(),
    }
}

pub async fn get_session_by_id(State(console): State<Arc<Console>>, Path(id): Path<u64>) -> Response {
    match console.station().with_session(id, |s| Ok(s.status())) {
        Ok(status) => Json(status).into_response(),
        Err(e) => ApiError::from(e).into_response(),
    }
}

/// Starts a session (replacing the running one): `{"lanes": ["drl", "mpc"], "source": {"kind":
/// "trace", "id": "set1:0"}, "speed": 1}` or `{"lanes": ["mpc"], "source": {"kind": "live"}}`.
pub async fn create_session(State(console): State<Arc<Console>>, body: Bytes) -> Response {
    let spec: SessionSpec = match serde_json::from_slice(&body) {
        Ok(spec) => spec,
        Err(e) => return error(StatusCode::BAD_REQUEST, format!("bad session request: {e}")),
    };
    match tokio::task::spawn_blocking(move || console.station().start_session(spec)).await {
        Ok(Ok(status)) => (StatusCode::CREATED, Json(status)).into_response(),
        Ok(Err(e)) => ApiError::from(e).into_response(),
        Err(_) => ApiError::Internal.into_response(),
    }
}

pub async fn stop_session(State(console): State<Arc<Console>>, Path(id): Path<u64>) -> Response {
    match console.station().with_session(id, |s| Ok(s.stop())) {
        Ok(status) => Json(status).into_response(),
        Err(e) => ApiError::from(e).into_response(),
    }
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ActionBody {
    t: Option<f64>,
    speed: Option<f64>,
}

/// `POST /api/sessions/{id}/{play|pause|stop|seek|speed}`; seek takes `{"t": s}`, speed
/// `{"speed": x}`.
pub async fn session_action(
    State(console): State<Arc<Console>>,
    Path((id, action)): Path<(u64, String)>,
    body: Bytes,
) -> Response {
    let body: ActionBody = if body.is_empty() {
        ActionBody::default()
    } else {
        match serde_json::from_slice(&body) {
            Ok(b) => b,
            Err(e) => return error(StatusCode::BAD_REQUEST, format!("bad {action} request: {e}")),
        }
    };
    let result = SessionCommand::parse(&action, body.t, body.speed)
        .map_err(SessionError::from)
        .map_err(StationError::from)
        .and_then(|command| console.station().with_session(id, |s| s.command(command)));
    match result {
        Ok(status) => Json(status).into_response(),
        Err(e) => ApiError::from(e).into_response(),
    }
}

/// The session recordings, newest first, each with its download URL and the command that opens
/// it in the Rerun viewer (the viewer reads a running session's file up to its last flush).
pub async fn list_recordings(State(console): State<Arc<Console>>) -> Response {
    let Some(store) = console.station().recordings() else {
        return Json(RecordingList::disabled()).into_response();
    };
    let store = store.clone();
    let listed = tokio::task::spawn_blocking(move || RecordingList::of(store.dir(), store.list())).await;
    match listed {
        Ok(list) => Json(list).into_response(),
        Err(_) => error(StatusCode::INTERNAL_SERVER_ERROR, "cannot list the recordings"),
    }
}

/// One recording's file, as a download.
pub async fn get_recording(State(console): State<Arc<Console>>, Path(name): Path<String>) -> Response {
    let Some(store) = console.station().recordings() else {
        return error(StatusCode::NOT_FOUND, "this server does not record sessions");
    };
    let (store, wanted) = (store.clone(), name.clone());
    let file = match tokio::task::spawn_blocking(move || store.open_recording(&wanted)).await {
        Ok(Ok(file)) => file,
        Ok(Err(e @ StoreError::BadName(_))) => return error(StatusCode::BAD_REQUEST, e.to_string()),
        Ok(Err(e @ StoreError::NotFound(_))) => return error(StatusCode::NOT_FOUND, e.to_string()),
        Err(_) => return error(StatusCode::INTERNAL_SERVER_ERROR, "cannot open the recording"),
    };
    // Streamed from disk, so a long session's file is never held in memory; one still being
    // written is served as far as it was flushed when asked for.
    let file = tokio::fs::File::from_std(file);
    let opened = file.metadata().await.map(|meta| (file, meta.len()));
    let (file, length) = match opened {
        Ok(opened) => opened,
        Err(e) => return error(StatusCode::INTERNAL_SERVER_ERROR, format!("cannot read {name}: {e}")),
    };
    let body = axum::body::Body::from_stream(tokio_util::io::ReaderStream::new(file.take(length)));
    (
        [
            (header::CONTENT_TYPE, "application/octet-stream".to_owned()),
            (header::CONTENT_DISPOSITION, format!("attachment; filename=\"{name}\"")),
            (header::CONTENT_LENGTH, length.to_string()),
        ],
        body,
    )
        .into_response()
}

/// Room for a multipart envelope around a trace file of the largest accepted size.
pub const UPLOAD_ENVELOPE_BYTES: u64 = 64 * 1024;

/// Largest body of any other request: a session request or command is well under 1 KB. Scenes
/// have their own limit ([`crate::scene::MAX_SCENE_BYTES`]).
pub const MAX_REQUEST_BYTES: usize = 64 * 1024;

/// `POST /api/estop`: the E-STOP for clients without a websocket (a script, a foot pedal).
/// Open to everyone, like the websocket's: stopping is always safe.
pub async fn estop(State(console): State<Arc<Console>>) -> Response {
    Json(console.station().estop()).into_response()
}

/// Refuses requests from other sites and under unknown host names ([`super::site`]).
pub async fn same_site(State(console): State<Arc<Console>>, request: Request, next: Next) -> Response {
    let changes = !matches!(*request.method(), Method::GET | Method::HEAD) || request.uri().path() == "/ws";
    match console.site.check(request.headers(), changes) {
        Ok(()) => next.run(request).await,
        Err(e) => error(StatusCode::FORBIDDEN, e.to_string()),
    }
}

/// Every request, its body included, is served within the listener's request timeout: a body
/// trickled in byte by byte cannot hold a connection (downloads stream after the response head,
/// and websockets after their upgrade, so neither is cut).
pub async fn within_time(State(console): State<Arc<Console>>, request: Request, next: Next) -> Response {
    let limit = console.limits.request_timeout;
    match tokio::time::timeout(limit, next.run(request)).await {
        Ok(response) => response,
        Err(_) => error(
            StatusCode::REQUEST_TIMEOUT,
            format!(
                "the request was not complete within {} s (the request timeout): send the body at once",
                limit.as_secs_f64()
            ),
        ),
    }
}

/// Who holds control, and whether a token is needed to take it.
pub async fn authority(State(console): State<Arc<Console>>) -> Response {
    Json(console.authority().status(std::time::Instant::now())).into_response()
}

/// Requests that change the console (anything but GET and HEAD under `/api/`) need control:
/// the operator's lease (`X-Operator-Lease`, as the page sends it), or, when nobody holds
/// control, the operator token (`Authorization: Bearer …`) if one is required.
pub async fn require_operator(State(console): State<Arc<Console>>, request: Request, next: Next) -> Response {
    let changes = !matches!(*request.method(), Method::GET | Method::HEAD);
    if !changes || !request.uri().path().starts_with("/api/") || request.uri().path() == "/api/estop" {
        return next.run(request).await;
    }
    let headers = request.headers();
    let lease = headers.get("x-operator-lease").and_then(|v| v.to_str().ok());
    let token = headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.strip_prefix("Bearer "));
    match console.authority().check(lease, token, std::time::Instant::now()) {
        Ok(()) => next.run(request).await,
        Err(e) => {
            let status = match e {
                AuthorityError::BadToken => StatusCode::UNAUTHORIZED,
                AuthorityError::Held { .. } => StatusCode::CONFLICT,
                AuthorityError::NotOperator => StatusCode::FORBIDDEN,
            };
            error(status, e.to_string())
        }
    }
}
