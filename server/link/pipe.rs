//! The one pipe every command passes on its way to an arm, in every link (simulated, RTDE,
//! ROS 2): **clamp → filter → clamp**. The controller's command is first bounded to the joint
//! speed and position limits, so that the filter (the safety shield) never sees a command the arm
//! could not take; then filtered against the state the arm is in; and what the filter returns is
//! clamped again, against the command sent before it, so that nothing a filter does can leave the
//! speed, acceleration or position limits. Between ticks the link re-checks the tick's command
//! at every state it gets (a simulated arm's sub-step, a real arm's state packet):
//! [`CommandPipe::recheck`].

use serde::{Deserialize, Serialize};

use super::{CommandLimiter, Intervention};
use crate::robot::{JointLimits, JointVector};
use crate::scene::Scene;
use crate::timing::MicrosHistogram;

/// Re-checks the tick's command at every state of the arm: what the safety shield does (the
/// shield lives a layer above the links; this is the hook it fills).
pub trait CommandFilter: Send {
    /// The command to send with the arm at `q`: `nominal` is the tick's clamped command,
    /// `last` the one sent last, `dt` the time to the next check (s).
    fn filter(&mut self, q: &JointVector, nominal: &JointVector, last: &JointVector, dt: f64) -> JointVector;

    /// A new control period begins (its command is about to be filtered).
    fn begin_tick(&mut self);

    /// What it did over the episode so far.
    fn figures(&self) -> FilterFigures;

    /// What it did since the current period began.
    fn intervention(&self) -> Intervention;

    /// The obstacles where they are as the period begins (see [`super::RobotLink::observe_scene`]).
    fn observe_scene(&mut self, now: &Scene);
}

/// What a filter (the safety shield) did over an episode: `shield` in a summary's reports.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FilterFigures {
    /// Sub-steps filtered (each one shield call).
    pub calls: usize,
    /// Sub-steps whose command the shield changed, and the control periods with any.
    pub modified_substeps: usize,
    pub modified_ticks: usize,
    /// Of them: solved without the acceleration bounds, or stopped (no safe command found).
    pub relaxed_substeps: usize,
    pub stopped_substeps: usize,
    /// Time (s) the tool was held back: sub-steps where the controller's command would move
    /// the tool and the filtered one keeps under a tenth of that speed (no motion towards the
    /// reference is safe), times the sub-step.
    pub stalled_s: f64,
    /// ‖u − u_nom‖ over the modified sub-steps (rad/s).
    pub correction_mean: f64,
    pub correction_max: f64,
    /// The smallest h the filter saw at any sub-step (m): its own model's clearance, sphere to
    /// obstacle; `None` with nothing to collide with.
    pub min_h_m: Option<f64>,
    /// Time per call (µs): mean, median and 99th percentile (upper bounds within 2.3 %), worst.
    pub compute_mean_us: f64,
    pub compute_p50_us: f64,
    pub compute_p99_us: f64,
    pub compute_max_us: f64,
    /// The time of every call: histograms of several episodes add up (not in the summary's
    /// files, which carry the quantiles above).
    #[serde(skip)]
    pub call_times: MicrosHistogram,
}

/// The times one command is checked over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Since the command before it went out (s): the acceleration limit's reach.
    pub since_last: f64,
    /// How long it may run before another replaces it or it lapses (s): the position limits'.
    pub runs_for: f64,
    /// Until the next check (s): the filter's look-ahead.
    pub next_check: f64,
}

impl Window {
    /// A command sent every `period` s, each one running until the next.
    pub fn every(period: f64) -> Self {
        Self {
            since_last: period,
            runs_for: period,
            next_check: period,
        }
    }
}

/// The tick's command on its way to the arm, and the last command sent.
pub struct CommandPipe {
    limiter: CommandLimiter,
    filter: Option<Box<dyn CommandFilter>>,
    /// The tick's command, bounded.
    nominal: JointVector,
    sent: JointVector,
}

impl CommandPipe {
    /// The pipe to an arm of `limits`, with `filter` between the clamps (or none).
    pub fn new(limits: JointLimits, filter: Option<Box<dyn CommandFilter>>) -> Self {
        Self {
            limiter: CommandLimiter::new(limits),
            filter,
            nominal: JointVector::zeros(),
            sent: JointVector::zeros(),
        }
    }

    /// A tick begins with the controller's `requested` command and the arm at `q`: the command
    /// to send now.
    pub fn begin_tick(&mut self, requested: &JointVector, q: &JointVector, window: Window) -> JointVector {
        self.nominal = self.limiter.bound(requested, q, window.runs_for);
        if let Some(filter) = self.filter.as_mut() {
            filter.begin_tick();
        }
        self.sent = self.pass(q, window);
        self.sent
    }

    /// The tick's command re-checked with the arm at `q`: what to send instead of the last
    /// command, when it differs from it by more than `tolerance` (rad/s, any joint); `None`
    /// without a filter (the tick's command stands) or with nothing to change.
    pub fn recheck(&mut self, q: &JointVector, window: Window, tolerance: f64) -> Option<JointVector> {
        self.filter.as_ref()?;
        let u = self.pass(q, window);
        if (u - self.sent).amax() > tolerance {
            self.sent = u;
            Some(u)
        } else {
            None
        }
    }

    fn pass(&mut self, q: &JointVector, window: Window) -> JointVector {
        let filtered = match self.filter.as_mut() {
            Some(filter) => filter.filter(q, &self.nominal, &self.sent, window.next_check),
            None => self.nominal,
        };
        self.limiter
            .within_reach(&filtered, q, &self.sent, window.since_last, window.runs_for)
    }

    /// The arm is being stopped: the tick's command and the last one sent are rest. A stop is a
    /// stop; the filter never turns it into motion.
    pub fn stop(&mut self) {
        self.nominal = JointVector::zeros();
        self.sent = JointVector::zeros();
    }

    /// The last command sent.
    pub fn sent(&self) -> JointVector {
        self.sent
    }

    /// One step towards rest from the last command sent, within the acceleration limit over
    /// `period`: for an arm that holds its last command until told otherwise (ROS 2's forward
    /// controller), stopped by decreasing speeds.
    pub fn brake(&mut self, q: &JointVector, period: f64) -> JointVector {
        self.nominal = JointVector::zeros();
        self.sent = self
            .limiter
            .within_reach(&JointVector::zeros(), q, &self.sent, period, period);
        self.sent
    }

    /// What the filter did since the period began; `None` without one.
    pub fn intervention(&self) -> Option<Intervention> {
        self.filter.as_ref().map(|f| f.intervention())
    }

    pub fn observe_scene(&mut self, now: &Scene) {
        if let Some(filter) = self.filter.as_mut() {
            filter.observe_scene(now);
        }
    }

    /// What the filter did over the episode so far; `None` without one.
    pub fn figures(&self) -> Option<FilterFigures> {
        self.filter.as_ref().map(|f| f.figures())
    }
}
