//! The shield under a simulated arm, at the rate a real arm is commanded: a [`RobotLink`] whose
//! every control period is `substeps` sub-steps of the simulated servo, each command the
//! controller's held command filtered by the [`Shield`] against the state reached at that
//! sub-step. The episode loop drives it like any link and never knows it is there; its figures
//! go into the episode's summary under `"shield"`.

use serde::Serialize;

use super::{Shield, Verdict};
use crate::link::{ArmSetup, ArmState, LinkError, RobotLink, SimLink};
use crate::robot::JointVector;

/// Sub-steps per control period of the simulated arm: 25 × 2 ms at the paper's 50 ms, a
/// 500 Hz arm (UR e-Series).
pub const SUBSTEPS: usize = 25;

/// Compute-time buckets of 1 µs, up to 10 ms (calls beyond fall in the last one).
const BUCKETS: usize = 10_000;

/// The shield's figures over an episode.
#[derive(Debug, Clone, Serialize)]
pub struct ShieldFigures {
    /// Sub-steps filtered (each one shield call).
    pub calls: usize,
    /// Sub-steps whose command the shield changed, and the control periods with any.
    pub modified_substeps: usize,
    pub modified_ticks: usize,
    /// Of them: solved without the acceleration bounds, or stopped (no safe command found).
    pub relaxed_substeps: usize,
    pub stopped_substeps: usize,
    /// ‖u − u_nom‖ over the modified sub-steps (rad/s).
    pub correction_mean: f64,
    pub correction_max: f64,
    /// Time per call (µs): mean, median and 99th percentile (to 1 µs), worst.
    pub compute_mean_us: f64,
    pub compute_p50_us: f64,
    pub compute_p99_us: f64,
    pub compute_max_us: f64,
}

/// A simulated arm with the shield between the controller and the servo.
pub struct ShieldedLink {
    inner: SimLink,
    shield: Shield,
    substeps: usize,
    sub_period: f64,
    nominal: JointVector,
    sent: JointVector,
    stopping: bool,
    tick_modified: bool,
    figures: Tally,
}

#[derive(Debug, Clone)]
struct Tally {
    calls: usize,
    modified: usize,
    modified_ticks: usize,
    relaxed: usize,
    stopped: usize,
    correction_sum: f64,
    correction_max: f64,
    compute_sum: f64,
    compute_max: f64,
    histogram: Vec<u32>,
}

impl ShieldedLink {
    /// The simulated arm of `setup` at rest at home, shielded by `shield` every
    /// `τs / substeps`.
    pub fn simulated(setup: &ArmSetup, shield: Shield, substeps: usize) -> Self {
        let substeps = substeps.max(1);
        let sub_period = setup.period / substeps as f64;
        Self {
            inner: SimLink::new(setup.arm.limits().clone(), setup.servo, sub_period, setup.home),
            shield,
            substeps,
            sub_period,
            nominal: JointVector::zeros(),
            sent: JointVector::zeros(),
            stopping: false,
            tick_modified: false,
            figures: Tally {
                calls: 0,
                modified: 0,
                modified_ticks: 0,
                relaxed: 0,
                stopped: 0,
                correction_sum: 0.0,
                correction_max: 0.0,
                compute_sum: 0.0,
                compute_max: 0.0,
                histogram: vec![0; BUCKETS],
            },
        }
    }

    /// Filters the held command against the state now and sends it.
    fn send_filtered(&mut self) -> Result<(), LinkError> {
        let q = self.inner.state().q;
        let started = std::time::Instant::now();
        let out = self.shield.filter(&q, &self.nominal, &self.sent, self.sub_period);
        let us = started.elapsed().as_secs_f64() * 1e6;
        let f = &mut self.figures;
        f.calls += 1;
        f.compute_sum += us;
        f.compute_max = f.compute_max.max(us);
        f.histogram[(us as usize).min(BUCKETS - 1)] += 1;
        if !matches!(out.verdict, Verdict::Free | Verdict::Checked) {
            let correction = (out.u - self.nominal).norm();
            f.modified += 1;
            f.correction_sum += correction;
            f.correction_max = f.correction_max.max(correction);
            f.relaxed += usize::from(out.verdict == Verdict::Relaxed);
            f.stopped += usize::from(out.verdict == Verdict::Stopped);
            self.tick_modified = true;
        }
        self.sent = self.inner.command(&out.u)?;
        Ok(())
    }

    /// The figures so far.
    pub fn figures(&self) -> ShieldFigures {
        let f = &self.figures;
        let quantile = |p: f64| {
            let wanted = (p * f.calls as f64).ceil() as u64;
            let mut seen = 0u64;
            for (us, count) in f.histogram.iter().enumerate() {
                seen += u64::from(*count);
                if seen >= wanted.max(1) {
                    return us as f64 + 1.0;
                }
            }
            f.compute_max
        };
        ShieldFigures {
            calls: f.calls,
            modified_substeps: f.modified,
            modified_ticks: f.modified_ticks,
            relaxed_substeps: f.relaxed,
            stopped_substeps: f.stopped,
            correction_mean: f.correction_sum / f.modified.max(1) as f64,
            correction_max: f.correction_max,
            compute_mean_us: f.compute_sum / f.calls.max(1) as f64,
            compute_p50_us: if f.calls == 0 {
                0.0
            } else {
                quantile(0.5).min(f.compute_max)
            },
            compute_p99_us: if f.calls == 0 {
                0.0
            } else {
                quantile(0.99).min(f.compute_max)
            },
            compute_max_us: f.compute_max,
        }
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
        self.tick_modified = false;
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
        self.figures.modified_ticks += usize::from(self.tick_modified);
        self.tick_modified = false;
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

    fn report(&self) -> Option<(&'static str, serde_json::Value)> {
        serde_json::to_value(self.figures()).ok().map(|v| ("shield", v))
    }
}
