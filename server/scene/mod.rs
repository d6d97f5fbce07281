//! What is around the arm: the table top (a horizontal plane the base stands on) and any number
//! of axis-aligned boxes, in the world frame. Two views of it: the exact one, for the distance
//! d_O of the reward (29) and for counting collisions ([`Clearance`]), and the conservative one
//! the MPC constrains against (an ellipsoid over each box, [`BoxObstacle::ellipsoid`]). Boxes may
//! move ([`motion`]): every driver asks the scene where they are at each tick ([`Scene::at`]).

mod clearance;
pub mod motion;
pub mod random;

use std::path::Path;

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

pub use clearance::{Clearance, Nearest, Obstacle, ObstacleModel};
pub use motion::{BoxPath, MAX_BOX_SPEED_M_S, PathEnd, Waypoint};

/// Why a scene file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("cannot read scene file {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("scene {origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("scene {origin}: box `{name}`: {reason}")]
    InvalidBox {
        origin: String,
        name: String,
        reason: String,
    },
    #[error("scene {origin}: table height {height} m must be a number from {} to {} m (the arm stands on the table: its top is at or below the base)", TABLE_HEIGHT_M.start(), TABLE_HEIGHT_M.end())]
    InvalidTable { origin: String, height: f64 },
    #[error("scene {origin}: {count} boxes; at most {MAX_BOXES} are accepted (the box limit)")]
    TooManyBoxes { origin: String, count: usize },
}

/// Table heights accepted (m, world frame): from a pedestal 1.5 m tall to the base's own plane.
pub const TABLE_HEIGHT_M: std::ops::RangeInclusive<f64> = -1.5..=0.0;

/// Most boxes a scene may have: each adds constraints to every MPC step and shapes to every
/// distance query.
pub const MAX_BOXES: usize = 16;

/// Farthest a box's centre may be from the base along any axis (m): a UR5 reaches 0.85 m; a
/// box farther than this is a unit or frame mistake.
pub const MAX_BOX_OFFSET_M: f64 = 3.0;

/// Edge lengths accepted for a box (m).
pub const BOX_SIZE_M: std::ops::RangeInclusive<f64> = 0.001..=3.0;

/// Longest box name accepted.
pub const MAX_BOX_NAME: usize = 64;

/// The most a scene within the limits ([`MAX_BOXES`] boxes, each with a path of
/// [`motion::MAX_WAYPOINTS`]) takes as JSON, pretty-printed with every number at full
/// precision: a waypoint `{"t": …, "center": [x, y, z]}` so written is about 200 bytes (each
/// number on its own indented line), a box without its path under 1 KiB (a name of 64 four-byte
/// characters, centre, size, velocity); 256 and 1024 bytes leave room. About 1 MiB: the body
/// limit of `PUT /api/scene`, so that every valid scene can be sent.
pub const MAX_SCENE_BYTES: usize = 1024 + MAX_BOXES * (1024 + motion::MAX_WAYPOINTS * 256);

/// The table top: the half-space below the plane z = `height` is solid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table {
    pub height: f64,
}

/// An axis-aligned box obstacle, standing still or moving.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxObstacle {
    pub name: String,
    /// Where its centre is at t = 0.
    pub center: Point3<f64>,
    /// Edge lengths along x, y, z.
    pub size: Vector3<f64>,
    /// A constant velocity (m/s) from `center` at t = 0 (zero: it stands still). In a scene at
    /// one instant ([`Scene::at`]), the velocity the box has then.
    #[serde(default = "Vector3::zeros", skip_serializing_if = "is_zero")]
    pub velocity: Vector3<f64>,
    /// A scripted path from `center` instead (`velocity` must then be zero).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<BoxPath>,
}

fn is_zero(v: &Vector3<f64>) -> bool {
    *v == Vector3::zeros()
}

/// An axis-aligned ellipsoid {p : Σ ((p_i − c_i)/a_i)² ≤ 1}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    pub center: Point3<f64>,
    pub semi_axes: Vector3<f64>,
}

impl BoxObstacle {
    /// A box that stands still.
    pub fn fixed(name: impl Into<String>, center: Point3<f64>, size: Vector3<f64>) -> Self {
        Self {
            name: name.into(),
            center,
            size,
            velocity: Vector3::zeros(),
            path: None,
        }
    }

    /// Half the edge lengths.
    pub fn half_extents(&self) -> Vector3<f64> {
        self.size / 2.0
    }

    /// Distance from `point` to the box (m; inside, minus the depth below the nearest face)
    /// and the unit direction in which it grows fastest. Exact: the shield's barriers and the
    /// free-space test of the tracking error both measure with it.
    pub fn distance_and_direction(&self, point: &Point3<f64>) -> (f64, Vector3<f64>) {
        box_distance_and_direction(&self.center, &self.half_extents(), point)
    }

    /// The smallest axis-aligned ellipsoid through the box's corners with the box's aspect
    /// ratio: semi-axes = half-extents × √3, so that every corner h satisfies Σ (h_i/a_i)² = 1.
    /// This is the over-approximation the MPC avoids (paper, "Model predictive control design").
    pub fn ellipsoid(&self) -> Ellipsoid {
        Ellipsoid {
            center: self.center,
            semi_axes: self.half_extents() * 3f64.sqrt(),
        }
    }
}

/// [`BoxObstacle::distance_and_direction`] of the axis-aligned box at `center` with
/// `half_extents`, for callers that hold only its geometry (the MPC's keep-outs, predicted
/// along the horizon).
pub fn box_distance_and_direction(
    center: &Point3<f64>,
    half_extents: &Vector3<f64>,
    point: &Point3<f64>,
) -> (f64, Vector3<f64>) {
    let d = point - center;
    let outside = d.abs() - half_extents;
    if outside.max() > 0.0 {
        let nearest = center + d.zip_map(half_extents, |v, h| v.clamp(-h, h));
        let v = point - nearest;
        let dist = v.norm();
        if dist > 1e-12 {
            return (dist, v / dist);
        }
    }
    // Inside (or on the surface): out through the nearest face.
    let axis = outside.imax();
    let mut n = Vector3::zeros();
    n[axis] = if d[axis] >= 0.0 { 1.0 } else { -1.0 };
    (outside[axis], n)
}

/// Horizontal distance (m) from the base's vertical axis (x = y = 0) to the footprint of the
/// axis-aligned box at `center` with `half_extents`: 0 when the footprint covers the axis.
pub fn footprint_distance_from_axis(center: &Point3<f64>, half_extents: &Vector3<f64>) -> f64 {
    let dx = (center.x.abs() - half_extents.x).max(0.0);
    let dy = (center.y.abs() - half_extents.y).max(0.0);
    dx.hypot(dy)
}

/// Table and boxes around the arm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// `None`: no table (the arm hangs free).
    #[serde(default)]
    pub table: Option<Table>,
    #[serde(default, rename = "box")]
    pub boxes: Vec<BoxObstacle>,
}

impl Scene {
    /// Parses a scene from TOML (`[table] height`, `[[box]] name, center, size`), or from JSON
    /// with the same fields when the text starts with `{`. `origin` names the source in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, SceneError> {
        let parse_error = |message: String| SceneError::Parse {
            origin: origin.to_owned(),
            message,
        };
        let scene: Scene = if text.trim_start().starts_with('{') {
            serde_json::from_str(text).map_err(|e| parse_error(e.to_string()))?
        } else {
            toml::from_str(text).map_err(|e| parse_error(e.to_string()))?
        };
        scene.validate(origin)?;
        Ok(scene)
    }

    /// Distance from `point` to the nearest obstacle, the table's plane or a box (m; negative
    /// inside one), +∞ with none.
    pub fn distance_to_point(&self, point: &Point3<f64>) -> f64 {
        let table = self.table.map(|t| point.z - t.height);
        let boxes = self.boxes.iter().map(|b| b.distance_and_direction(point).0);
        table.into_iter().chain(boxes).fold(f64::INFINITY, f64::min)
    }

    /// Reads and parses a scene file (see [`Scene::parse`]).
    pub fn load(path: &Path) -> Result<Self, SceneError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
            path: origin.clone(),
            source,
        })?;
        Self::parse(&text, &origin)
    }

    /// Every number finite and inside the bounds above, names short and distinct: a scene that
    /// passes gives exact distances and a solvable MPC.
    fn validate(&self, origin: &str) -> Result<(), SceneError> {
        if let Some(table) = self.table
            && !(table.height.is_finite() && TABLE_HEIGHT_M.contains(&table.height))
        {
            return Err(SceneError::InvalidTable {
                origin: origin.to_owned(),
                height: table.height,
            });
        }
        if self.boxes.len() > MAX_BOXES {
            return Err(SceneError::TooManyBoxes {
                origin: origin.to_owned(),
                count: self.boxes.len(),
            });
        }
        for (i, b) in self.boxes.iter().enumerate() {
            let invalid = |reason: String| SceneError::InvalidBox {
                origin: origin.to_owned(),
                name: b.name.clone(),
                reason,
            };
            if b.name.is_empty() || b.name.chars().count() > MAX_BOX_NAME || b.name.chars().any(char::is_control) {
                return Err(invalid(format!(
                    "a box needs a name of 1 to {MAX_BOX_NAME} printable characters"
                )));
            }
            if self.boxes[..i].iter().any(|other| other.name == b.name) {
                return Err(invalid("another box has the same name".into()));
            }
            if b.center.iter().any(|c| !(c.is_finite() && c.abs() <= MAX_BOX_OFFSET_M)) {
                return Err(invalid(format!(
                    "centre {:?} must be finite and within {MAX_BOX_OFFSET_M} m of the base along each axis",
                    b.center.coords.as_slice()
                )));
            }
            if b.size.iter().any(|s| !(s.is_finite() && BOX_SIZE_M.contains(s))) {
                return Err(invalid(format!(
                    "size {:?} must be from {} to {} m in x, y and z",
                    b.size.as_slice(),
                    BOX_SIZE_M.start(),
                    BOX_SIZE_M.end()
                )));
            }
            let speed = b.velocity.norm();
            if !(speed.is_finite() && speed <= MAX_BOX_SPEED_M_S) {
                return Err(invalid(format!(
                    "velocity {:?} must be finite and at most {MAX_BOX_SPEED_M_S} m/s",
                    b.velocity.as_slice()
                )));
            }
            if let Some(path) = &b.path {
                if speed > 0.0 {
                    return Err(invalid("a box moves along a path or at a velocity, not both".into()));
                }
                path.check(&b.center, MAX_BOX_OFFSET_M).map_err(invalid)?;
            }
        }
        Ok(())
    }
}
