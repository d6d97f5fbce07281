//! `drl`: the learned controller of the paper, continuous Q-learning with Normalized Advantage
//! Functions (eqs. (31)–(35); Gu et al. 2016). [`trainer`] learns it in our simulator with the
//! one reward; [`Policy`] runs the learnt μ in microseconds; [`NafController`] puts it in the
//! control loop.

pub mod arm;
pub mod features;
pub mod network;
pub mod noise;
pub mod pendulum;
pub mod policy;
pub mod replay;
pub mod trainer;

pub use policy::{Policy, PolicyConfig, PolicyError};
pub use trainer::{NafParams, Trainer};

use super::{Controller, Observation};
use crate::robot::JointVector;

/// The deployed NAF policy as a controller: u = μ(x) (eq. 35).
pub struct NafController {
    policy: Policy,
    action: Vec<f32>,
}

impl NafController {
    pub fn new(policy: Policy) -> Self {
        let outputs = policy.config().action_limit.len();
        Self {
            policy,
            action: vec![0.0; outputs],
        }
    }
}

impl Controller for NafController {
    fn name(&self) -> &str {
        "drl"
    }

    fn reset(&mut self) {}

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        self.policy.act(&features::of_observation(obs), &mut self.action);
        JointVector::from_iterator(self.action.iter().map(|v| f64::from(*v)))
    }
}
