//! `hybrid`: the learned policy where it is predicted to do well, the MPC where it is predicted
//! to fail (issues 21, 42). The paper's finding, which our evaluation reproduces, is that the
//! policy beats the MPC on references like its training data (set 1) and loses to it on
//! references it never saw (set 3); its predecessor (Sangiovanni et al., L-CSS 2021) switched
//! between the two by hand-made rules. Here the policy's own predictors decide, computed every
//! tick:
//!
//! - **On its failure predictor** ([`super::naf::failure`]), when the policy has one: the first
//!   tick whose score passes the calibrated threshold hands over to the MPC; the MPC hands back
//!   once the score has stayed below `exit_ratio` of it for `quiet_s` (the policy predicted to do
//!   at least as well as the MPC, and safely, for that long) and the MPC has been in charge for
//!   `min_dwell_s`. The out-of-distribution score is still computed and shown, as a second
//!   signal, but does not trigger: novelty alone is often benign (real human motion is novel to
//!   a policy trained on synthetic sweeps, and it does well there), while a failure predictor
//!   sees from the scene itself what the policy does not observe (an extra obstacle).
//! - **On its out-of-distribution score** ([`super::naf::monitor`]), for a policy made before
//!   the failure predictor: above the monitor's threshold hands over at once; the MPC hands
//!   back once the score has fallen below `exit_ratio` of it (hysteresis), after `min_dwell_s`.
//! - Hand-overs are bumpless. While the policy drives, the MPC shadows it ([`Mpc::shadow`]):
//!   it keeps predicting the reference and takes the policy's command as its last, so that its
//!   first command is within one acceleration step of the policy's and its first SQP is
//!   warm-started from where the policy was going. Handing back, the policy's command is
//!   approached at the joints' acceleration limits until it is within reach.
//!
//! A policy with neither (made before issue 21) is never trusted: the MPC drives throughout,
//! and the policy's loading says so.

use serde::{Deserialize, Serialize};

use super::naf::NafController;
use super::{Controller, ControllerReport, InCharge, Mpc, Observation, Watch};
use crate::checks::{OutOfRange, within};
use crate::robot::JointVector;

/// When the hybrid hands over (`[hybrid]` in `urdf/params.toml`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HybridParams {
    /// The MPC hands back once the score is below this share of the threshold (on the failure
    /// predictor: for `quiet_s`).
    pub exit_ratio: f64,
    /// The shortest time (s) the MPC stays in charge once it has taken over.
    pub min_dwell_s: f64,
    /// On the failure predictor: how long (s) its score must have stayed below `exit_ratio` of
    /// the threshold before the MPC hands back.
    pub quiet_s: f64,
}

impl Default for HybridParams {
    fn default() -> Self {
        Self {
            exit_ratio: 0.9,
            min_dwell_s: 3.0,
            quiet_s: 3.0,
        }
    }
}

impl HybridParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        within("hybrid.exit_ratio", self.exit_ratio, 0.0..=1.0)?;
        within("hybrid.min_dwell_s", self.min_dwell_s, 0.0..=60.0)?;
        within("hybrid.quiet_s", self.quiet_s, 0.0..=60.0)
    }
}

/// What the hybrid hands over on: the policy's failure predictor, its out-of-distribution
/// score where it has no predictor, or nothing (the MPC drives throughout).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Trigger {
    Failure,
    Ood,
    None,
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
    /// What it handed over on.
    pub trigger: Trigger,
    /// The highest out-of-distribution score met, and the monitor's threshold (`null` without a
    /// monitor).
    pub max_score: Option<f64>,
    pub threshold: Option<f64>,
    /// The highest failure score met, in units of its threshold, and that threshold (1; `null`
    /// without a predictor).
    pub max_failure_score: Option<f64>,
    pub failure_threshold: Option<f64>,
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
    /// Ticks since the failure score was last above its threshold.
    quiet: usize,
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
        let failure_threshold = policy.predicts_failure().then_some(1.0);
        let trigger = match (failure_threshold, threshold) {
            (Some(_), _) => Trigger::Failure,
            (None, Some(_)) => Trigger::Ood,
            (None, None) => Trigger::None,
        };
        let stats = HybridStats {
            ticks: 0,
            mpc_ticks: 0,
            handed_over_share: 0.0,
            switches: 0,
            trigger,
            max_score: None,
            threshold,
            max_failure_score: None,
            failure_threshold,
        };
        Self {
            policy,
            mpc,
            params,
            step: acceleration * period,
            period,
            in_charge: InCharge::Policy,
            dwell: 0,
            quiet: 0,
            blending: false,
            last: JointVector::zeros(),
            watch: None,
            stats,
        }
    }

    pub fn stats(&self) -> HybridStats {
        HybridStats {
            handed_over_share: self.stats.mpc_ticks as f64 / self.stats.ticks.max(1) as f64,
            ..self.stats
        }
    }

    /// Who is in charge after a tick the policy watched as `watch`.
    fn decide(&mut self, watch: Option<&Watch>) -> InCharge {
        let dwelt = self.dwell as f64 * self.period >= self.params.min_dwell_s - 1e-9;
        match self.stats.trigger {
            Trigger::None => InCharge::Mpc,
            Trigger::Failure => {
                let fired = watch.is_some_and(Watch::failure_predicted);
                let calm = watch
                    .and_then(|w| Some(w.failure_score? < self.params.exit_ratio * w.failure_threshold?))
                    .unwrap_or(false);
                self.quiet = if calm { self.quiet + 1 } else { 0 };
                let quiet = self.quiet as f64 * self.period >= self.params.quiet_s - 1e-9;
                match self.in_charge {
                    InCharge::Policy if fired => InCharge::Mpc,
                    InCharge::Mpc if quiet && dwelt => InCharge::Policy,
                    current => current,
                }
            }
            Trigger::Ood => {
                let (Some(score), Some(threshold)) = (watch.and_then(|w| w.ood_score), self.stats.threshold) else {
                    return InCharge::Mpc;
                };
                match self.in_charge {
                    InCharge::Policy if score > threshold => InCharge::Mpc,
                    InCharge::Mpc if score < self.params.exit_ratio * threshold && dwelt => InCharge::Policy,
                    current => current,
                }
            }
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
        self.policy.reset();
        self.dwell = 0;
        self.quiet = 0;
        self.blending = false;
        self.last = JointVector::zeros();
        self.watch = None;
        self.stats = HybridStats {
            ticks: 0,
            mpc_ticks: 0,
            handed_over_share: 0.0,
            switches: 0,
            max_score: None,
            max_failure_score: None,
            ..self.stats
        };
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        if self.stats.ticks == 0 {
            // The first command is measured from the arm's own motion.
            self.last = obs.qd;
        }
        self.stats.ticks += 1;
        let wanted = self.policy.act(obs);
        let seen = self.policy.watch();
        let highest = |best: Option<f64>, s: Option<f64>| match (best, s) {
            (Some(b), Some(s)) => Some(b.max(s)),
            (b, s) => b.or(s),
        };
        self.stats.max_score = highest(self.stats.max_score, seen.and_then(|w| w.ood_score));
        self.stats.max_failure_score = highest(self.stats.max_failure_score, seen.and_then(|w| w.failure_score));
        let next = self.decide(seen.as_ref());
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
        self.watch = seen.map(|w| Watch {
            in_charge: self.in_charge,
            ..w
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
