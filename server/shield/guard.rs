//! The shield as the filter of the pipe to an arm ([`CommandFilter`]): the [`Guard`] filters the
//! tick's command against each state the link re-checks it at (a simulated arm's 2 ms sub-step, a
//! real arm's state packet) and keeps the figures of what it did; they go into the episode's
//! summary under `"shield"`. The links own the clamps on either side of it.

use super::{Shield, Verdict};
use crate::link::{CommandFilter, FilterFigures, Intervention};
use crate::robot::JointVector;
use crate::scene::Scene;
use crate::timing::MicrosHistogram;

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
    times: MicrosHistogram,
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
    pub fn figures(&self) -> FilterFigures {
        let f = &self.figures;
        FilterFigures {
            calls: f.times.count() as usize,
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
            call_times: f.times.clone(),
        }
    }
}

/// The guard is the filter between the pipe's clamps, on a simulated arm and a real one alike.
impl CommandFilter for Guard {
    fn filter(&mut self, q: &JointVector, nominal: &JointVector, last: &JointVector, dt: f64) -> JointVector {
        Guard::filter(self, q, nominal, last, dt)
    }

    fn begin_tick(&mut self) {
        Guard::begin_tick(self);
    }

    fn intervention(&self) -> Intervention {
        self.tick
    }

    fn observe_scene(&mut self, now: &Scene) {
        Guard::observe_scene(self, now);
    }

    fn figures(&self) -> FilterFigures {
        Guard::figures(self)
    }
}
