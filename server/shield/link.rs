//! The shield under a simulated arm, at the rate a real arm is commanded: a [`RobotLink`] whose
//! every control period is `substeps` sub-steps of the simulated servo, each command the
//! controller's held command filtered by the [`Shield`] against the state reached at that
//! sub-step. The episode loop drives it like any link and never knows it is there; its figures
//! go into the episode's summary under `"shield"`. On a real arm the same [`Guard`] runs in the
//! RTDE link at every state packet ([`open`]).

use serde::{Deserialize, Serialize};

use super::{Shield, Verdict};
use crate::link::rtde::{CommandFilter, RtdeLink};
use crate::link::{ArmSetup, ArmState, Halt, Intervention, LinkError, LinkSpec, RobotLink, SimLink};
use crate::robot::JointVector;
use crate::scene::Scene;

/// Sub-steps per control period of the simulated arm: 25 × 2 ms at the paper's 50 ms, a
/// 500 Hz arm (UR e-Series).
pub const SUBSTEPS: usize = 25;

/// Compute-time buckets of 1 µs, up to 10 ms (calls beyond fall in the last one).
const BUCKETS: usize = 10_000;

/// The time of every shield call, in 1 µs buckets: bounded memory for a session of hours, and
/// histograms of several episodes add up.
#[derive(Debug, Clone)]
pub struct CallTimes {
    counts: Vec<u32>,
    calls: u64,
    sum_us: f64,
    max_us: f64,
}

impl Default for CallTimes {
    fn default() -> Self {
        Self {
            counts: vec![0; BUCKETS],
            calls: 0,
            sum_us: 0.0,
            max_us: 0.0,
        }
    }
}

impl CallTimes {
    pub fn record(&mut self, us: f64) {
        self.counts[(us as usize).min(BUCKETS - 1)] += 1;
        self.calls += 1;
        self.sum_us += us;
        self.max_us = self.max_us.max(us);
    }

    pub fn merge(&mut self, other: &CallTimes) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a += b;
        }
        self.calls += other.calls;
        self.sum_us += other.sum_us;
        self.max_us = self.max_us.max(other.max_us);
    }

    pub fn calls(&self) -> u64 {
        self.calls
    }

    pub fn mean_us(&self) -> f64 {
        self.sum_us / self.calls.max(1) as f64
    }

    pub fn max_us(&self) -> f64 {
        self.max_us
    }

    /// The `p`-quantile (nearest rank, to the bucket's upper edge, at most the worst); 0 with
    /// no calls.
    pub fn quantile_us(&self, p: f64) -> f64 {
        let wanted = ((p * self.calls as f64).ceil() as u64).max(1);
        let mut seen = 0u64;
        for (us, count) in self.counts.iter().enumerate() {
            seen += u64::from(*count);
            if seen >= wanted {
                return (us as f64 + 1.0).min(self.max_us);
            }
        }
        0.0
    }
}

/// The shield's figures over an episode (`shield` in a summary).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShieldFigures {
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
    /// The smallest h the shield saw at any sub-step (m): its own model's clearance, sphere to
    /// obstacle; `None` with nothing to collide with.
    pub min_h_m: Option<f64>,
    /// Time per call (µs): mean, median and 99th percentile (to 1 µs), worst.
    pub compute_mean_us: f64,
    pub compute_p50_us: f64,
    pub compute_p99_us: f64,
    pub compute_max_us: f64,
}

/// The shield with its figures: one filtered command at a time, wherever the state comes from
/// (a simulated arm's sub-step, a real arm's state packet).
pub struct Guard {
    shield: Shield,
    figures: Tally,
    /// What the shield did since the current period began.
    tick: Intervention,
}

#[derive(Debug, Clone, Default)]
struct Tally {
    modified: usize,
    modified_ticks: usize,
    relaxed: usize,
    stopped: usize,
    stalled_s: f64,
    correction_sum: f64,
    correction_max: f64,
    min_h: Option<f64>,
    times: CallTimes,
}

impl Guard {
    pub fn new(shield: Shield) -> Self {
        Self {
            shield,
            figures: Tally::default(),
            tick: Intervention::default(),
        }
    }

    /// The command to send at `q`: `nominal` filtered, `last` the one sent last, the next
    /// check `dt` s away.
    pub fn filter(&mut self, q: &JointVector, nominal: &JointVector, last: &JointVector, dt: f64) -> JointVector {
        let started = std::time::Instant::now();
        let out = self.shield.filter(q, nominal, last, dt);
        self.shield.age_scene(dt);
        let us = started.elapsed().as_secs_f64() * 1e6;
        let (f, tick) = (&mut self.figures, &mut self.tick);
        f.times.record(us);
        tick.checks += 1;
        if out.min_h.is_finite() {
            f.min_h = Some(f.min_h.map_or(out.min_h, |h| h.min(out.min_h)));
            tick.min_h_m = Some(tick.min_h_m.map_or(out.min_h, |h| h.min(out.min_h)));
        }
        if !matches!(out.verdict, Verdict::Free | Verdict::Checked) {
            let correction = (out.u - nominal).norm();
            f.modified += 1;
            f.correction_sum += correction;
            f.correction_max = f.correction_max.max(correction);
            f.relaxed += usize::from(out.verdict == Verdict::Relaxed);
            f.stopped += usize::from(out.verdict == Verdict::Stopped);
            if out.held_back {
                f.stalled_s += dt;
            }
            tick.modified += 1;
            tick.correction_max = tick.correction_max.max(correction);
            tick.held_back |= out.held_back;
            tick.constraining |= out.constraining;
        }
        out.u
    }

    /// The obstacles as the period begins: each later check sees the boxes moved on at their
    /// velocity by the time since.
    pub fn observe_scene(&mut self, now: &Scene) {
        self.shield.set_scene(now);
    }

    /// A control period begins: the last one counts as modified if any of its commands was.
    pub fn begin_tick(&mut self) {
        self.figures.modified_ticks += usize::from(self.tick.modified > 0);
        self.tick = Intervention::default();
    }

    /// What the shield did since the current period began.
    pub fn intervention(&self) -> Intervention {
        self.tick
    }

    /// The figures so far.
    pub fn figures(&self) -> ShieldFigures {
        let f = &self.figures;
        ShieldFigures {
            calls: f.times.calls() as usize,
            modified_substeps: f.modified,
            modified_ticks: f.modified_ticks + usize::from(self.tick.modified > 0),
            relaxed_substeps: f.relaxed,
            stopped_substeps: f.stopped,
            stalled_s: f.stalled_s,
            correction_mean: f.correction_sum / f.modified.max(1) as f64,
            correction_max: f.correction_max,
            min_h_m: f.min_h,
            compute_mean_us: f.times.mean_us(),
            compute_p50_us: f.times.quantile_us(0.5),
            compute_p99_us: f.times.quantile_us(0.99),
            compute_max_us: f.times.max_us(),
        }
    }

    /// The time of every call so far.
    pub fn call_times(&self) -> &CallTimes {
        &self.figures.times
    }
}

/// On a real arm, the guard re-checks the command at every RTDE state packet.
impl CommandFilter for Guard {
    fn filter(&mut self, q: &JointVector, nominal: &JointVector, last: &JointVector, dt: f64) -> JointVector {
        Guard::filter(self, q, nominal, last, dt)
    }

    fn new_tick(&mut self) {
        self.begin_tick();
    }

    fn intervention(&self) -> Option<Intervention> {
        Some(self.tick)
    }

    fn observe_scene(&mut self, now: &Scene) {
        Guard::observe_scene(self, now);
    }

    fn report(&self) -> Option<(&'static str, serde_json::Value)> {
        serde_json::to_value(self.figures()).ok().map(|v| ("shield", v))
    }
}

/// Opens the link `spec` names with the shield under it (`Some`), or without: a simulated arm
/// shielded at [`SUBSTEPS`] sub-steps per period, a real one at every state packet. Once `halt`
/// is set the shield sends nothing of its own between ticks (the caller's [`HaltedLink`]
/// stops the arm).
///
/// [`HaltedLink`]: crate::link::HaltedLink
pub fn open(
    spec: &LinkSpec,
    setup: &ArmSetup,
    shield: Option<Shield>,
    halt: Option<&Halt>,
) -> Result<Box<dyn RobotLink>, LinkError> {
    match (spec, shield) {
        (_, None) => spec.open(setup),
        (LinkSpec::Sim, Some(shield)) => Ok(Box::new(ShieldedLink::simulated(setup, shield, SUBSTEPS))),
        (LinkSpec::Rtde(address), Some(shield)) => Ok(Box::new(RtdeLink::connect_filtered(
            address,
            setup.arm.limits().clone(),
            setup.period,
            Some(Box::new(Guard::new(shield))),
            halt.cloned(),
        )?)),
        #[cfg(feature = "ros2")]
        (LinkSpec::Ros2(options), Some(shield)) => Ok(Box::new(crate::link::ros2::Ros2Link::connect(
            options,
            setup.arm.joint_names(),
            setup.arm.limits().clone(),
            setup.period,
            Some(Box::new(Guard::new(shield))),
            halt.cloned(),
        )?)),
    }
}

/// A simulated arm with the shield between the controller and the servo.
pub struct ShieldedLink {
    inner: SimLink,
    guard: Guard,
    substeps: usize,
    sub_period: f64,
    nominal: JointVector,
    sent: JointVector,
    stopping: bool,
}

impl ShieldedLink {
    /// The simulated arm of `setup` at rest at home, shielded by `shield` every
    /// `τs / substeps`.
    pub fn simulated(setup: &ArmSetup, shield: Shield, substeps: usize) -> Self {
        let substeps = substeps.max(1);
        let sub_period = setup.period / substeps as f64;
        Self {
            inner: SimLink::new(setup.arm.limits().clone(), setup.servo, sub_period, setup.home),
            guard: Guard::new(shield),
            substeps,
            sub_period,
            nominal: JointVector::zeros(),
            sent: JointVector::zeros(),
            stopping: false,
        }
    }

    /// Filters the held command against the state now and sends it.
    fn send_filtered(&mut self) -> Result<(), LinkError> {
        let q = self.inner.state().q;
        let u = self.guard.filter(&q, &self.nominal, &self.sent, self.sub_period);
        self.sent = self.inner.command(&u)?;
        Ok(())
    }

    /// The figures so far.
    pub fn figures(&self) -> ShieldFigures {
        self.guard.figures()
    }

    /// The time of every call so far.
    pub fn call_times(&self) -> &CallTimes {
        self.guard.call_times()
    }
}

impl RobotLink for ShieldedLink {
    fn state(&self) -> ArmState {
        self.inner.state()
    }

    /// The controller's command is held for the period; what goes out now is its first
    /// sub-step's filtered version.
    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        self.nominal = *qd;
        self.stopping = false;
        self.guard.begin_tick();
        self.send_filtered()?;
        Ok(self.sent)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        for i in 0..self.substeps {
            if i > 0 && !self.stopping {
                self.send_filtered()?;
            }
            self.inner.tick()?;
        }
        Ok(self.inner.state())
    }

    /// A stop is a stop: the servo decelerates within its limits, and the shield stands aside
    /// (it never turns a stop into motion).
    fn stop(&mut self) -> Result<(), LinkError> {
        self.stopping = true;
        self.nominal = JointVector::zeros();
        self.sent = JointVector::zeros();
        self.inner.stop()
    }

    fn intervention(&self) -> Option<Intervention> {
        Some(self.guard.intervention())
    }

    fn observe_scene(&mut self, now: &Scene) {
        self.guard.observe_scene(now);
    }

    fn report(&self) -> Option<(&'static str, serde_json::Value)> {
        serde_json::to_value(self.figures()).ok().map(|v| ("shield", v))
    }
}
