//! Controllers: what turns an observation x = {q, p_e, p_d, O} (eq. 24) into a joint-speed
//! reference u = q̇_d (eq. 25), the one reward (26)–(29) every driver scores them with, and the
//! registry of controllers by name ([`registry`]). Nothing here does I/O.

pub mod direct;
pub mod hybrid;
pub mod mpc;
pub mod naf;
pub mod profile;
pub mod registry;
pub mod reward;

use nalgebra::Point3;
use serde::{Deserialize, Serialize};

use crate::robot::JointVector;
use crate::scene::Scene;

pub use direct::{DirectIk, DirectParams};
pub use hybrid::{Hybrid, HybridParams, HybridStats};
pub use mpc::{Mpc, MpcParams, MpcStats};
pub use profile::Profile;
pub use registry::{ControllerFactory, ControllerKind, Controllers, Plant, Policies, Rgb, Timing, lane_colours};
pub use reward::{RewardParams, RewardTerms};

/// The state x_t a controller sees at one tick (eq. 24).
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// Time since the episode started (s).
    pub t: f64,
    /// Measured joint positions q (rad).
    pub q: JointVector,
    /// Measured joint speeds (rad/s).
    pub qd: JointVector,
    /// End-effector position p_e (m, world frame).
    pub p_e: Point3<f64>,
    /// Reference position p_d from the operator (m, world frame).
    pub p_d: Point3<f64>,
    /// The obstacles O.
    pub scene: &'a Scene,
}

/// A controller's own figures over an episode, each under its name in a summary's reports.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ControllerReport {
    /// The MPC's solver counters (the hybrid's MPC's too).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mpc: Option<MpcStats>,
    /// The hybrid's hand-overs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hybrid: Option<HybridStats>,
}

/// A shared-control law: one joint-speed reference per tick.
///
/// Deterministic given the sequence of observations since the last [`Controller::reset`]; it
/// may keep state between ticks (a warm start, a reference history). The episode loop measures
/// the time `act` takes, and replaces a non-finite output with a stop.
pub trait Controller: Send {
    /// Short name, as on the command line (`direct`, `mpc`, `drl`).
    fn name(&self) -> &str;

    /// Forgets everything from the previous episode.
    fn reset(&mut self);

    /// The joint-speed reference u_t = q̇_d (rad/s) for observation x_t.
    fn act(&mut self, observation: &Observation<'_>) -> JointVector;

    /// Whether the last [`Controller::act`] computed its command from that observation, rather
    /// than holding an earlier one (a learned policy between its τs ticks in a faster loop):
    /// the live latency is measured to the first fresh command.
    fn fresh(&self) -> bool {
        true
    }

    /// Figures of this controller's own for the episode summary (the MPC's solver counters,
    /// the hybrid's hand-overs); none for the others.
    fn report(&self) -> ControllerReport {
        ControllerReport::default()
    }

    /// What a learned controller knows of the tick it just computed: how far its state was from
    /// its training data, and who commanded (see [`Watch`]). `None` for the others.
    fn watch(&self) -> Option<Watch> {
        None
    }
}

/// Who computed a tick's command: the learned policy, or the MPC it handed over to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum InCharge {
    Policy,
    Mpc,
}

/// A learned controller's tick, for the console, the recordings and the summaries (issue 21).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Watch {
    /// The policy's out-of-distribution score s(x) at this tick (`None`: its policy has no
    /// monitor), and the monitor's threshold: above it the state is out of distribution.
    pub ood_score: Option<f64>,
    pub threshold: Option<f64>,
    pub in_charge: InCharge,
    /// The policy's failure score at this tick, in units of its calibrated threshold, and that
    /// threshold (1): above it the policy is predicted to fail within the predictor's horizon
    /// (`None`: its policy has no predictor; see [`naf::failure::FailureModel`]).
    pub failure_score: Option<f64>,
    pub failure_threshold: Option<f64>,
    /// What the predictor saw at this tick (kept for fitting it, not streamed).
    #[serde(skip)]
    pub failure_features: Option<[f64; naf::failure::FEATURES]>,
}

impl Watch {
    /// The score is above the threshold.
    pub fn out_of_distribution(&self) -> bool {
        matches!((self.ood_score, self.threshold), (Some(s), Some(t)) if s > t)
    }

    /// The failure predictor's score is above its threshold.
    pub fn failure_predicted(&self) -> bool {
        matches!((self.failure_score, self.failure_threshold), (Some(s), Some(t)) if s > t)
    }
}
