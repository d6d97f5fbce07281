//! `hybrid`: the learned policy where its state is like its training data, the MPC where it is
//! not (issue 21). The paper's finding, which our evaluation reproduces, is that the policy beats
//! the MPC on references like its training data (set 1) and loses to it on references it never
//! saw (set 3); its predecessor (Sangiovanni et al., L-CSS 2021) switched between the two by
//! hand-made rules. Here a monitor decides ([`super::naf::monitor`]): the policy's
//! out-of-distribution score, computed every tick.
//!
//! - The policy is in charge while the score is at most the monitor's threshold; the first tick
//!   above it hands over to the MPC (at once: out of distribution is where the policy cannot be
//!   trusted for even a few ticks).
//! - The MPC hands back once the score has fallen below `exit_ratio` of the threshold
//!   (hysteresis) and it has been in charge for `min_dwell_s` (no chatter).
//! - Hand-overs are bumpless. While the policy drives, the MPC shadows it ([`Mpc::shadow`]):
//!   it keeps predicting the reference and takes the policy's command as its last, so that its
//!   first command is within one acceleration step of the policy's and its first SQP is
//!   warm-started from where the policy was going. Handing back, the policy's command is
//!   approached at the joints' acceleration limits until it is within reach.
//!
//! A policy without a monitor (made before issue 21) is never trusted: the MPC drives
//! throughout, and the policy's loading says so.

use serde::{Deserialize, Serialize};

use super::naf::NafController;
use super::{Controller, ControllerReport, InCharge, Mpc, Observation, Watch};
use crate::checks::{OutOfRange, within};
use crate::robot::JointVector;

/// When the hybrid hands over (`[hybrid]` in `urdf/params.toml`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HybridParams {
    /// The MPC hands back once the score is below this share of the threshold.
    pub exit_ratio: f64,
    /// The shortest time (s) the MPC stays in charge once it has taken over.
    pub min_dwell_s: f64,
}

impl Default for HybridParams {
    fn default() -> Self {
        Self {
            exit_ratio: 0.9,
            min_dwell_s: 3.0,
        }
    }
}

impl HybridParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        within("hybrid.exit_ratio", self.exit_ratio, 0.0..=1.0)?;
        within("hybrid.min_dwell_s", self.min_dwell_s, 0.0..=60.0)
    }
}

/// Counters of an episode, for its summary (`"hybrid"`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HybridStats {
    pub ticks: usize,
    /// Ticks the MPC commanded, and their share of all.
    pub mpc_ticks: usize,
    pub handed_over_share: f64,
    /// Hand-overs, either way.
    pub switches: usize,
    /// The highest score met, and the monitor's threshold (`null` without a monitor).
    pub max_score: Option<f64>,
    pub threshold: Option<f64>,
}

/// The hybrid controller.
pub struct Hybrid {
    /// The policy as the `drl` controller runs it: μ(x) and its score every tick.
    policy: NafController,
    mpc: Mpc,
    params: HybridParams,
    /// The joints' acceleration limits times τs: the largest change of command in one tick.
    step: JointVector,
    period: f64,
    in_charge: InCharge,
    /// Ticks since the last hand-over.
    dwell: usize,
    /// Handing back: the policy's command is still beyond one acceleration step of the last.
    blending: bool,
    last: JointVector,
    watch: Option<Watch>,
    stats: HybridStats,
}

impl Hybrid {
    /// The hybrid of `policy` (with its monitor) and `mpc`, ticked every `period` seconds, the
    /// command changing by at most `acceleration` · period per tick at a hand-back.
    pub fn new(policy: NafController, mpc: Mpc, params: HybridParams, acceleration: JointVector, period: f64) -> Self {
        let threshold = policy.policy().monitor().map(|m| m.threshold());
        Self {
            policy,
            mpc,
            params,
            step: acceleration * period,
            period,
            in_charge: InCharge::Policy,
            dwell: 0,
            blending: false,
            last: JointVector::zeros(),
            watch: None,
            stats: HybridStats {
                ticks: 0,
                mpc_ticks: 0,
                handed_over_share: 0.0,
                switches: 0,
                max_score: None,
                threshold,
            },
        }
    }

    pub fn stats(&self) -> HybridStats {
        HybridStats {
            handed_over_share: self.stats.mpc_ticks as f64 / self.stats.ticks.max(1) as f64,
            ..self.stats
        }
    }

    /// Who is in charge after a tick with `score` (`None`: no monitor, never the policy).
    fn decide(&mut self, score: Option<f64>) -> InCharge {
        let (Some(score), Some(threshold)) = (score, self.stats.threshold) else {
            return InCharge::Mpc;
        };
        match self.in_charge {
            InCharge::Policy if score > threshold => InCharge::Mpc,
            InCharge::Mpc
                if score < self.params.exit_ratio * threshold
                    && self.dwell as f64 * self.period >= self.params.min_dwell_s - 1e-9 =>
            {
                InCharge::Policy
            }
            current => current,
        }
    }
}

impl Controller for Hybrid {
    fn name(&self) -> &str {
        "hybrid"
    }

    fn reset(&mut self) {
        self.mpc.reset();
        self.in_charge = InCharge::Policy;
        self.dwell = 0;
        self.blending = false;
        self.last = JointVector::zeros();
        self.watch = None;
        self.stats = HybridStats {
            ticks: 0,
            mpc_ticks: 0,
            handed_over_share: 0.0,
            switches: 0,
            max_score: None,
            threshold: self.stats.threshold,
        };
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        if self.stats.ticks == 0 {
            // The first command is measured from the arm's own motion.
            self.last = obs.qd;
        }
        self.stats.ticks += 1;
        let wanted = self.policy.act(obs);
        let score = self.policy.watch().and_then(|w| w.ood_score);
        if let Some(s) = score {
            self.stats.max_score = Some(self.stats.max_score.map_or(s, |m: f64| m.max(s)));
        }
        let next = self.decide(score);
        if next != self.in_charge {
            self.stats.switches += 1;
            self.dwell = 0;
            self.blending = next == InCharge::Policy;
            self.in_charge = next;
        }
        self.dwell += 1;
        let u = match self.in_charge {
            InCharge::Mpc => {
                self.stats.mpc_ticks += 1;
                self.mpc.act(obs)
            }
            InCharge::Policy => {
                let reachable = wanted.zip_zip_map(&self.last, &self.step, |u, last, s| u.clamp(last - s, last + s));
                if self.blending && reachable == wanted {
                    self.blending = false;
                }
                let u = if self.blending { reachable } else { wanted };
                self.mpc.shadow(obs.p_d, &u);
                u
            }
        };
        self.last = u;
        self.watch = Some(Watch {
            ood_score: score,
            threshold: self.stats.threshold,
            in_charge: self.in_charge,
        });
        u
    }

    fn fresh(&self) -> bool {
        match self.in_charge {
            InCharge::Mpc => self.mpc.fresh(),
            InCharge::Policy => self.policy.fresh(),
        }
    }

    fn watch(&self) -> Option<Watch> {
        self.watch
    }

    fn report(&self) -> ControllerReport {
        ControllerReport {
            hybrid: Some(self.stats()),
            ..self.mpc.report()
        }
    }
}
