//! How a box moves (issue 20): at a constant velocity, or along a scripted path of timed
//! waypoints. A scene is a description for every time; [`Scene::at`] is what it is at one
//! instant — each box where it is then, with the velocity it has then and no path — which is
//! itself a scene: started at that instant, it moves on at constant velocity, exactly the
//! constant-velocity prediction O_{t+k|t} the MPC's constraints (38d) use.

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use super::{BoxObstacle, Scene};

/// Fastest a box may move (m/s): a person walking briskly; faster is a unit mistake.
pub const MAX_BOX_SPEED_M_S: f64 = 2.0;

/// Most waypoints a path may have.
pub const MAX_WAYPOINTS: usize = 256;

/// One point of a scripted path: the box's centre `t` seconds after the episode started.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    pub t: f64,
    pub center: Point3<f64>,
}

/// What a box does after its path's last waypoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PathEnd {
    /// It stays there.
    #[default]
    Hold,
    /// It goes back along the path to its centre, and out again, for ever.
    BackAndForth,
}

/// A scripted path: from the box's `center` at t = 0 through each waypoint in turn, in straight
/// lines at constant speed between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxPath {
    pub waypoints: Vec<Waypoint>,
    #[serde(default)]
    pub then: PathEnd,
}

impl BoxPath {
    /// Centre and velocity at `t` of a path starting from `start`.
    fn placement(&self, start: &Point3<f64>, t: f64) -> (Point3<f64>, Vector3<f64>) {
        let Some(last) = self.waypoints.last() else {
            return (*start, Vector3::zeros());
        };
        let duration = last.t;
        let (t, direction) = match self.then {
            PathEnd::Hold if t >= duration => return (last.center, Vector3::zeros()),
            PathEnd::Hold => (t.max(0.0), 1.0),
            PathEnd::BackAndForth => {
                let phase = t.max(0.0).rem_euclid(2.0 * duration);
                if phase <= duration {
                    (phase, 1.0)
                } else {
                    (2.0 * duration - phase, -1.0)
                }
            }
        };
        let mut from = Waypoint { t: 0.0, center: *start };
        for to in &self.waypoints {
            if t <= to.t {
                let span = to.t - from.t;
                let velocity = (to.center - from.center) / span;
                return (from.center + velocity * (t - from.t), velocity * direction);
            }
            from = *to;
        }
        (last.center, Vector3::zeros())
    }

    /// Times increasing from above 0, centres finite and near the base, speeds below
    /// [`MAX_BOX_SPEED_M_S`]; the reason otherwise.
    pub(super) fn check(&self, start: &Point3<f64>, max_offset: f64) -> Result<(), String> {
        if self.waypoints.is_empty() || self.waypoints.len() > MAX_WAYPOINTS {
            return Err(format!("a path needs 1 to {MAX_WAYPOINTS} waypoints"));
        }
        let mut from = Waypoint { t: 0.0, center: *start };
        for (i, w) in self.waypoints.iter().enumerate() {
            if !(w.t.is_finite() && w.t > from.t) {
                return Err(format!(
                    "waypoint {i}: t = {} s must come after {} s (times increase from the start at 0)",
                    w.t, from.t
                ));
            }
            if w.center.iter().any(|c| !(c.is_finite() && c.abs() <= max_offset)) {
                return Err(format!(
                    "waypoint {i}: centre {:?} must be finite and within {max_offset} m of the base along each axis",
                    w.center.coords.as_slice()
                ));
            }
            let speed = (w.center - from.center).norm() / (w.t - from.t);
            if speed > MAX_BOX_SPEED_M_S {
                return Err(format!(
                    "waypoint {i}: reaching it takes {speed:.2} m/s, faster than {MAX_BOX_SPEED_M_S} m/s"
                ));
            }
            from = *w;
        }
        Ok(())
    }
}

impl BoxObstacle {
    /// Whether the box ever moves.
    pub fn moves(&self) -> bool {
        self.path.is_some() || self.velocity != Vector3::zeros()
    }

    /// The box's centre and velocity at `t` (s since the start).
    pub fn placement_at(&self, t: f64) -> (Point3<f64>, Vector3<f64>) {
        match &self.path {
            Some(path) => path.placement(&self.center, t),
            None => (self.center + self.velocity * t, self.velocity),
        }
    }

    /// The box as it is at `t`: there, with its velocity then, and no path.
    fn place_at(&self, t: f64, out: &mut BoxObstacle) {
        let (center, velocity) = self.placement_at(t);
        out.center = center;
        out.velocity = velocity;
        out.path = None;
    }
}

impl Scene {
    /// Whether any box moves.
    pub fn moves(&self) -> bool {
        self.boxes.iter().any(BoxObstacle::moves)
    }

    /// The scene as it is at `t` (s since the start): every box where it is then, with the
    /// velocity it has then and no path.
    pub fn at(&self, t: f64) -> Scene {
        let mut out = self.clone();
        self.place_at(t, &mut out);
        out
    }

    /// [`Scene::at`] into `out`, reusing its memory (the per-tick form: nothing allocated when
    /// `out` already has this scene's boxes).
    pub fn place_at(&self, t: f64, out: &mut Scene) {
        if out.boxes.len() != self.boxes.len() || out.table != self.table {
            out.clone_from(self);
        }
        for (b, o) in self.boxes.iter().zip(&mut out.boxes) {
            if o.name != b.name || o.size != b.size {
                o.clone_from(b);
            }
            b.place_at(t, o);
        }
    }
}
