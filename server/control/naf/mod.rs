//! `drl`: the learned controller of the paper, continuous Q-learning with Normalized Advantage
//! Functions (eqs. (31)–(35); Gu et al. 2016). [`trainer`] learns it in our simulator with the
//! one reward; [`Policy`] runs the learnt μ in microseconds; [`NafController`] puts it in the
//! control loop.

pub mod average;
pub mod checkpoint;
pub mod conformal;
pub mod failure;
pub mod features;
pub mod monitor;
pub mod network;
pub mod noise;
pub mod policy;
pub mod replay;
pub mod scene_fit;
pub mod trainer;

pub use checkpoint::CheckpointError;
pub use policy::{POLICY_CONFIG_FILE, POLICY_WEIGHTS_FILE, Policy, PolicyBytes, PolicyConfig, PolicyError};
pub use trainer::{NafParams, Trainer, TrainerCheckpoint, TrainerState};

use super::{Controller, DirectIk, InCharge, Observation, Profile, Watch};
use std::sync::Arc;

use crate::robot::{Arm, JointVector, SphereCover};
use failure::{FEATURES, FailureEye, FailureFeatures, FailureParams};

/// The deployed NAF policy as a controller: u = μ(x) (eq. 35); for an operator-profile policy,
/// u = u_direct(x) + μ(x) (see [`PolicyConfig::profile`]).
pub struct NafController {
    name: &'static str,
    policy: Policy,
    /// The tracker a residual policy corrects; `None` for a paper policy.
    base: Option<DirectIk>,
    /// The arm the policy's features are of.
    arm: Arc<Arm>,
    features: Vec<f32>,
    action: Vec<f32>,
    /// The out-of-distribution score of the last tick.
    score: Option<f64>,
    /// The period it acts at (s), as it was trained (τs); `None`: at every call.
    acts_every: Option<f64>,
    /// The grid index (observation time over `acts_every`) it last acted at, and what it
    /// commanded then: held until the next grid point.
    last: Option<(i64, JointVector)>,
    /// The last call computed its command (rather than holding one).
    fresh: bool,
    /// How the failure features measure the arm's clearance; `None`: no failure features.
    failure_eye: Option<FailureEye>,
    failure_features: FailureFeatures,
    /// The last tick's failure features, and the failure score of them (in units of the
    /// threshold).
    failure_tick: Option<([f64; FEATURES], Option<f64>)>,
}

impl NafController {
    /// The policy driving `arm`.
    pub fn new(mut policy: Policy, arm: Arc<Arm>) -> Self {
        let outputs = policy.config().action_limit.len();
        let mut action = vec![0.0; outputs];
        // One pass now, so that the first control tick does not pay for cold buffers (measured:
        // 0.3 ms cold against 0.8 µs warm).
        let inputs = policy.config().feature_mean.clone();
        policy.act(&inputs, &mut action);
        Self {
            name: "drl",
            base: None,
            features: inputs,
            policy,
            arm,
            action,
            score: None,
            acts_every: None,
            last: None,
            fresh: false,
            failure_eye: None,
            failure_features: FailureFeatures::default(),
            failure_tick: None,
        }
    }
}

impl NafController {
    /// The policy it deploys.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// Its policy has a failure predictor and it computes the features for it
    /// ([`NafController::watching_failure`]): a score every tick.
    pub fn predicts_failure(&self) -> bool {
        self.failure_eye.is_some() && self.policy.failure().is_some()
    }

    /// The same controller with `tracker` under it when its policy is an operator-profile
    /// residual (a paper policy is left as it is).
    pub fn over(self, tracker: DirectIk) -> Self {
        match self.policy.config().profile {
            Profile::Teleop => Self {
                base: Some(tracker),
                ..self
            },
            Profile::Paper => self,
        }
    }

    /// The same controller acting once every `period` seconds of observation time (the τs it
    /// was trained at), its command held in between: a loop that ticks faster than τs (the
    /// console's, 500 Hz) asks it every tick and gets the policy at the rate it learnt at; a
    /// loop at τs gets it every tick, as before.
    pub fn acting_every(self, period: f64) -> Self {
        Self {
            acts_every: Some(period),
            ..self
        }
    }

    /// The same controller computing its failure features every tick (the arm's clearance
    /// measured with `cover`) and, when its policy has a failure predictor, its score
    /// ([`failure`]); `params` says what counts as failing for a policy without one.
    pub fn watching_failure(self, cover: Arc<SphereCover>, params: FailureParams) -> Self {
        Self {
            failure_eye: Some(FailureEye::new(&self.arm, cover, params)),
            ..self
        }
    }

    /// The same controller under another name (`drl-scene` for the scene-aware policy).
    pub fn named(self, name: &'static str) -> Self {
        Self { name, ..self }
    }
}

impl Controller for NafController {
    fn name(&self) -> &str {
        self.name
    }

    fn reset(&mut self) {
        if let Some(base) = &mut self.base {
            base.reset();
        }
        self.last = None;
        self.fresh = false;
        self.failure_features.reset();
        self.failure_tick = None;
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let grid = self
            .acts_every
            .map_or(0, |period| (obs.t / period + 1e-6).floor() as i64);
        if let Some((acted, held)) = self.last
            && self.acts_every.is_some()
            && acted == grid
        {
            self.fresh = false;
            return held;
        }
        let u = self.compute(obs);
        self.last = Some((grid, u));
        self.fresh = true;
        u
    }

    fn fresh(&self) -> bool {
        self.fresh
    }

    fn watch(&self) -> Option<Watch> {
        Some(Watch {
            ood_score: self.score,
            threshold: self.policy.monitor().map(|m| m.threshold()),
            in_charge: InCharge::Policy,
            failure_score: self.failure_tick.and_then(|(_, score)| score),
            failure_threshold: self.policy.failure().map(|_| 1.0),
            failure_features: self.failure_tick.map(|(features, _)| features),
        })
    }
}

impl NafController {
    /// u = μ(x) (35), over the tracker for a residual policy.
    fn compute(&mut self, obs: &Observation<'_>) -> JointVector {
        let layout = self.policy.config().features;
        layout.of_observation(&self.arm, obs, &mut self.features);
        self.policy.act(&self.features, &mut self.action);
        self.score = self.policy.ood_score().map(f64::from);
        if let Some(eye) = &self.failure_eye {
            let model = self.policy.failure();
            let horizon_s = model.map_or(eye.params.horizon_s, |m| m.params.horizon_s);
            let threshold = self.policy.monitor().map(|m| m.threshold());
            let ood_ratio = match (self.score, threshold) {
                (Some(s), Some(t)) => s / t.max(1e-9),
                _ => 0.0,
            };
            let clearance = eye.clearance(&self.arm, obs);
            let features = self.failure_features.observe(clearance, obs, ood_ratio, horizon_s);
            self.failure_tick = Some((features, model.map(|m| m.score(&features))));
        }
        let correction = JointVector::from_iterator(self.action.iter().map(|v| f64::from(*v)));
        match &mut self.base {
            Some(base) => base.act(obs) + correction,
            None => correction,
        }
    }
}
