//! What a reference may ask of the arm, enforced on the server whatever sent it. A live target
//! (the page's gizmo, keys, gamepad, later a webcam hand or a ROS topic) is clamped into the
//! reachable workspace above the table; every reference a console session follows, live or
//! played back, moves at most `max_speed_m_s`, so that a jump (a dropped packet, a seek, a
//! glitch in an uploaded trace) becomes a bounded sweep instead of a lunge.
//!
//! Traces keep their points below the table top: the paper's sets ask for them on purpose
//! (z from −0.10 m), to test how the controllers protect the arm, and evaluation scores them so.

use nalgebra::Point3;
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, positive, within};

/// The bounds on references (`urdf/params.toml`, `[targets]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TargetParams {
    /// Fastest a reference may move (m/s). The built-in traces stay below it at speed 1.
    pub max_speed_m_s: f64,
    /// Centre of the sphere a live target is kept in (m, base frame): the shoulder.
    pub workspace_center: Point3<f64>,
    /// Its radius (m): the UR5 reaches 0.85 m from the shoulder.
    pub workspace_radius_m: f64,
    /// Lowest a live target may be above the table top (m).
    pub min_height_above_table_m: f64,
    /// Oldest a stamped live target may be when it arrives (ms, on the server's clock once the
    /// connection's offset is known): an older one (a stalled network, a page that was frozen)
    /// would move the arm to where the hand was, not where it is, and is refused with why.
    pub max_age_ms: f64,
}

impl Default for TargetParams {
    fn default() -> Self {
        Self {
            max_speed_m_s: 1.0,
            workspace_center: Point3::new(0.0, 0.0, 0.0892),
            workspace_radius_m: 0.85,
            min_height_above_table_m: 0.05,
            max_age_ms: 150.0,
        }
    }
}

impl TargetParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        positive("targets.max_speed_m_s", self.max_speed_m_s, 10.0)?;
        for (i, c) in self.workspace_center.iter().enumerate() {
            within(&format!("targets.workspace_center[{i}]"), *c, -1.0..=1.0)?;
        }
        positive(
            "targets.workspace_radius_m",
            self.workspace_radius_m,
            super::MAX_REACH_M,
        )?;
        within(
            "targets.min_height_above_table_m",
            self.min_height_above_table_m,
            0.0..=1.0,
        )?;
        positive("targets.max_age_ms", self.max_age_ms, 10_000.0)
    }

    /// `target` moved into the workspace: onto the reach sphere if beyond it, up to the lowest
    /// allowed height above a table at `table_height` if below it. A non-finite target is
    /// replaced by the workspace centre (the callers refuse those before; this keeps the
    /// function total).
    pub fn clamp_to_workspace(&self, target: &Point3<f64>, table_height: Option<f64>) -> Point3<f64> {
        if !target.iter().all(|v| v.is_finite()) {
            return self.workspace_center;
        }
        let offset = target - self.workspace_center;
        let mut p = if offset.norm() > self.workspace_radius_m {
            self.workspace_center + offset.normalize() * self.workspace_radius_m
        } else {
            *target
        };
        if let Some(height) = table_height {
            p.z = p.z.max(height + self.min_height_above_table_m);
        }
        p
    }

    /// The live reference one period of `period` s after `from`, towards the operator's
    /// `target`: the target moved into the workspace above a table at `table_height`, reached at
    /// no more than the speed limit. The one shaping of a live target, wherever it is read (the
    /// metronome at the start of a tick; a lane scoring the state it reached against the target
    /// as it stands at the end of the tick).
    pub fn live_reference(
        &self,
        from: &Point3<f64>,
        target: &Point3<f64>,
        table_height: Option<f64>,
        period: f64,
    ) -> Point3<f64> {
        step_towards(
            from,
            &self.clamp_to_workspace(target, table_height),
            self.max_step(period),
        )
    }

    /// The farthest a reference may move in one period of `period` s (m).
    pub fn max_step(&self, period: f64) -> f64 {
        self.max_speed_m_s * period
    }
}

/// `to`, or the point `max_step` from `from` on the way to it.
pub fn step_towards(from: &Point3<f64>, to: &Point3<f64>, max_step: f64) -> Point3<f64> {
    let d = to - from;
    let length = d.norm();
    if !length.is_finite() {
        *from
    } else if length <= max_step {
        *to
    } else {
        from + d * (max_step / length)
    }
}
