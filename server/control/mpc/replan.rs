//! When the MPC, ticking faster than its model step τ (a console's 500 Hz loop), may follow its
//! last plan by time instead of solving again (`[mpc.replan]`), and what it remembers of the
//! moment it planned to judge that.

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::control::Observation;

/// When an MPC ticking faster than its model step plans again (`[mpc.replan]`): at the latest
/// `max_age_s` after its last plan (the measured state fed back at that rate at least), and at
/// once when the reference or a box leaves where that plan predicted it by more than
/// `tolerance_m` (a new target, a dragged box). In between it follows the plan by time, each
/// command within one acceleration step of the last: the same plan a solve would mostly
/// return, at a fraction of 500 solves a second.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Replan {
    pub tolerance_m: f64,
    /// The reference's speed from one tick to the next changed by more than this (m/s) since
    /// the plan: a new target turned it (solving at that tick, not a few ticks on, when its
    /// path has left the prediction by `tolerance_m`).
    pub turn_m_s: f64,
    pub max_age_s: f64,
}

/// Where the reference and the boxes were, and were going, when the last plan was made.
#[derive(Debug, Clone, Default)]
pub(super) struct PlanOrigin {
    p_d: Point3<f64>,
    velocity: Vector3<f64>,
    /// The reference's velocity from the tick before to the plan's.
    stepping: Vector3<f64>,
    boxes: Vec<(Point3<f64>, Vector3<f64>)>,
}

impl PlanOrigin {
    /// Remembers where the reference (`p_d`, predicted at `velocity`, having stepped at
    /// `stepping` since the tick before) and the boxes are as a plan is made.
    pub(super) fn remember(&mut self, obs: &Observation<'_>, velocity: Vector3<f64>, stepping: Vector3<f64>) {
        self.p_d = obs.p_d;
        self.velocity = velocity;
        self.stepping = stepping;
        self.boxes.clear();
        self.boxes
            .extend(obs.scene.boxes.iter().map(|b| (b.center, b.velocity)));
    }

    /// Whether the plan made here `age` seconds ago still holds under `rule`: not too old, the
    /// reference within `tolerance_m` of where it was going (predicted `ahead` seconds on) and not
    /// turned, and every box where it was going.
    pub(super) fn still_predicts(
        &self,
        rule: &Replan,
        obs: &Observation<'_>,
        stepping: &Vector3<f64>,
        age: f64,
        ahead: f64,
    ) -> bool {
        if age > rule.max_age_s + 1e-9 || obs.scene.boxes.len() != self.boxes.len() {
            return false;
        }
        let reference = self.p_d + self.velocity * ahead;
        (obs.p_d - reference).norm() <= rule.tolerance_m
            && (stepping - self.stepping).norm() <= rule.turn_m_s
            && obs
                .scene
                .boxes
                .iter()
                .zip(&self.boxes)
                .all(|(b, (center, velocity))| (b.center - (center + velocity * age)).norm() <= rule.tolerance_m)
    }
}
