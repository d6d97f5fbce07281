//! The console's files: `static/` (the page, the built app bundle, and the vendored MediaPipe
//! Hand Landmarker files) embedded in the binary at build time, so the one binary is the whole
//! application, and the robot description with its meshes.

use std::sync::Arc;

use axum::extract::{Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use rust_embed::RustEmbed;

use super::Console;

#[derive(RustEmbed)]
#[folder = "static/"]
struct Static;

fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next() {
        Some("html") => "text/html; charset=utf-8",
        // `.mjs`: an ES module (MediaPipe's vision bundle), which a browser imports only with a
        // JavaScript type.
        Some("js") | Some("mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("map") | Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        // Streaming compilation (`WebAssembly.instantiateStreaming`) insists on this type.
        Some("wasm") => "application/wasm",
        _ => "application/octet-stream",
    }
}

fn file(path: &str) -> Response {
    match Static::get(path) {
        Some(f) => ([(header::CONTENT_TYPE, content_type(path))], f.data.into_owned()).into_response(),
        None => (StatusCode::NOT_FOUND, format!("no file {path}")).into_response(),
    }
}

pub async fn index() -> Response {
    file("index.html")
}

pub async fn app(Path(path): Path<String>) -> Response {
    file(&format!("app/{path}"))
}

/// Third-party files the page loads on demand (`static/vendor/`): MediaPipe's Hand Landmarker
/// (tasks-vision) module, wasm and models for the webcam hand tracking, served by the binary itself.
pub async fn vendor(Path(path): Path<String>) -> Response {
    file(&format!("vendor/{path}"))
}

/// The UR5's visual meshes (`urdf/meshes/`, embedded by [`crate::robot::mesh`]): the shipped
/// URDF's visuals name them (`meshes/ur5/*.glb`), and the page resolves those against `/urdf/`.
pub async fn mesh(Path(path): Path<String>) -> Response {
    match crate::robot::mesh::shipped_file(&path).filter(|_| path.ends_with(".glb")) {
        Some(f) => (
            [
                (header::CONTENT_TYPE, "model/gltf-binary"),
                // They change only with the binary.
                (header::CACHE_CONTROL, "public, max-age=86400"),
            ],
            f.into_owned(),
        )
            .into_response(),
        None => (StatusCode::NOT_FOUND, format!("no mesh {path}")).into_response(),
    }
}

pub async fn urdf(State(console): State<Arc<Console>>) -> Response {
    ([(header::CONTENT_TYPE, "application/xml")], console.urdf.clone()).into_response()
}
