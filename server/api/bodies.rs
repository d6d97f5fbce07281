//! The REST bodies the console answers with, typed: one struct per body, as the page reads them
//! (`web/src/protocol.ts`, checked field for field by `tests/it/protocol.rs`). The handlers in
//! [`super::rest`] fill them in; nothing here knows HTTP.

use std::path::{Path, PathBuf};

use nalgebra::{Point3, Vector3};
use serde::Serialize;

use crate::config::Setup;
use crate::control::{ControllerKind, Rgb};
use crate::live::HEARTBEAT_TIMEOUT;
use crate::live::station::ShieldDefaults;
use crate::live::traces::UploadError;
use crate::record::store::RecordingEntry;
use crate::reference::Trace;
use crate::robot::JointVector;

/// Every error: `{"error": {"message": …}}`.
#[derive(Debug, Serialize)]
pub struct ErrorBody {
    pub error: ErrorMessage,
}

#[derive(Debug, Serialize)]
pub struct ErrorMessage {
    pub message: String,
}

impl ErrorBody {
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            error: ErrorMessage {
                message: message.into(),
            },
        }
    }
}

/// A refused trace upload: `{"error": {…the line, column and reason…}}`.
#[derive(Debug, Serialize)]
pub struct UploadErrorBody {
    pub error: UploadError,
}

/// One entry of `GET /api/controllers`.
#[derive(Debug, Serialize)]
pub struct ControllerInfo {
    pub name: &'static str,
    /// As figures and legends name it ("DRL", "MPC").
    pub label: &'static str,
    pub description: &'static str,
    /// Its colour (`#rrggbb`), the same in every view.
    pub colour: Rgb,
    /// Its ticks carry a learned policy's out-of-distribution score.
    pub watched: bool,
    /// It hands over between a policy and the MPC.
    pub hands_over: bool,
}

impl ControllerInfo {
    /// The registry's controllers, in its order.
    pub fn all() -> Vec<Self> {
        ControllerKind::ALL
            .iter()
            .map(|k| Self {
                name: k.name(),
                label: k.label(),
                description: k.description(),
                colour: k.colour(),
                watched: k.watched(),
                hands_over: k.hands_over(),
            })
            .collect()
    }
}

/// `GET /api/model`: what the browser needs to draw the scene and the MPC's model.
#[derive(Debug, Serialize)]
pub struct ModelBody {
    pub cover: CoverInfo,
    /// Each box's ellipsoid (the MPC's obstacle model).
    pub ellipsoids: Vec<EllipsoidInfo>,
    pub period_s: f64,
    pub home: JointVector,
    /// The link whose frame every streamed position is in (UR's `base`), and the tool's.
    pub world_link: String,
    pub tool_link: String,
    pub heartbeat_timeout_s: f64,
    /// Which lanes run under the shield when a session's spec names none.
    pub shield_default: ShieldDefaults,
}

/// The sphere cover: its name and spheres, each in its link's frame.
#[derive(Debug, Serialize)]
pub struct CoverInfo {
    pub name: String,
    pub spheres: Vec<SphereInfo>,
}

#[derive(Debug, Serialize)]
pub struct SphereInfo {
    pub link: String,
    pub center: Point3<f64>,
    pub radius: f64,
}

#[derive(Debug, Serialize)]
pub struct EllipsoidInfo {
    pub name: String,
    pub center: Point3<f64>,
    pub semi_axes: Vector3<f64>,
}

impl ModelBody {
    pub fn of(setup: &Setup, shield_default: ShieldDefaults) -> Self {
        let spheres = setup
            .cover
            .spheres()
            .iter()
            .map(|s| SphereInfo {
                link: setup.arm.link_name(s.link).to_owned(),
                center: s.center,
                radius: s.radius,
            })
            .collect();
        let ellipsoids = setup
            .scene
            .boxes
            .iter()
            .map(|b| {
                let e = b.ellipsoid();
                EllipsoidInfo {
                    name: b.name.clone(),
                    center: e.center,
                    semi_axes: e.semi_axes,
                }
            })
            .collect();
        Self {
            cover: CoverInfo {
                name: setup.cover.name().to_owned(),
                spheres,
            },
            ellipsoids,
            period_s: setup.period(),
            home: setup.params.episode.home,
            world_link: setup.arm.link_name(setup.arm.world_link()).to_owned(),
            tool_link: setup.arm.link_name(setup.arm.tool_link()).to_owned(),
            heartbeat_timeout_s: HEARTBEAT_TIMEOUT.as_secs_f64(),
            shield_default,
        }
    }
}

/// `GET /api/traces/{id}`: a trace's path at [`TracePath::RATE_HZ`], for drawing it.
#[derive(Debug, Serialize)]
pub struct TracePath {
    pub id: String,
    pub name: String,
    pub duration_s: f64,
    pub samples: Vec<PathPoint>,
}

#[derive(Debug, Serialize)]
pub struct PathPoint {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl TracePath {
    /// Samples per second of the drawn path.
    pub const RATE_HZ: f64 = 10.0;

    pub fn of(id: String, trace: &Trace) -> Self {
        let step = 1.0 / Self::RATE_HZ;
        let samples = trace
            .resample(step)
            .iter()
            .enumerate()
            .map(|(i, p)| PathPoint {
                t: i as f64 * step,
                x: p.x,
                y: p.y,
                z: p.z,
            })
            .collect();
        Self {
            id,
            name: trace.name().to_owned(),
            duration_s: trace.duration(),
            samples,
        }
    }
}

/// `GET /api/recordings`: the session recordings, newest first, and how to open them.
#[derive(Debug, Serialize)]
pub struct RecordingList {
    pub enabled: bool,
    /// Without a recordings directory: why the list is empty.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dir: Option<PathBuf>,
    /// The viewer that opens them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub viewer: Option<&'static str>,
    pub recordings: Vec<RecordingInfo>,
}

#[derive(Debug, Serialize)]
pub struct RecordingInfo {
    pub name: String,
    pub bytes: u64,
    pub modified_unix_s: u64,
    /// Where to download it.
    pub url: String,
    /// The command that opens it in the Rerun viewer.
    pub open_command: String,
}

impl RecordingList {
    /// A server that does not record.
    pub fn disabled() -> Self {
        Self {
            enabled: false,
            message: Some("this server does not record sessions"),
            dir: None,
            viewer: None,
            recordings: Vec::new(),
        }
    }

    /// The recordings `entries` of `dir`.
    pub fn of(dir: &Path, entries: Vec<RecordingEntry>) -> Self {
        let recordings = entries
            .into_iter()
            .map(|r| RecordingInfo {
                url: format!("/api/recordings/{}", r.name),
                open_command: format!("rerun {}", dir.join(&r.name).display()),
                name: r.name,
                bytes: r.bytes,
                modified_unix_s: r.modified_unix_s,
            })
            .collect();
        Self {
            enabled: true,
            message: None,
            dir: Some(dir.to_owned()),
            viewer: Some("the Rerun viewer, version 0.36 (pip install rerun-sdk==0.36.3)"),
            recordings,
        }
    }
}
