//! The figures of an episode: one incremental [`Tally`] of its steps, read as it runs
//! ([`RunningFigures`], what a console lane shows) or at its end ([`Summary`], the `run --json`
//! contract, with J_n (39), Ĵ_n (40), collisions, the tracking error and the compute times).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::StepRecord;
use crate::control::reward::Returns;
use crate::control::{ControllerReport, InCharge};
use crate::link::LinkReport;

/// A [`Tally`]'s running figures, as a console lane shows them every tick.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct RunningFigures {
    /// J_n (39) and Ĵ_n (40) so far.
    #[serde(flatten)]
    pub returns: Returns,
    /// Controller steps taken.
    pub steps: usize,
    /// Steps with d_O ≤ 0.
    pub collision_steps: usize,
    /// Contacts: runs of steps with d_O ≤ 0, counted once each.
    pub contact_events: usize,
    /// Steps a `hybrid` handed over to the MPC (0 for every other controller).
    pub handed_over_steps: usize,
    /// Smallest d_O so far (m); `None` with no obstacles.
    pub min_distance_m: Option<f64>,
    /// RMS of ‖p_e − p_d‖ over the steps so far (m).
    pub tracking_rmse_m: f64,
    /// The operator's lag so far ([`FreeSpaceLag`]): its median and 90th percentile to the
    /// millimetre (m); `None` before the reference has settled in free space.
    pub free_space_lag_median_m: Option<f64>,
    pub free_space_lag_p90_m: Option<f64>,
    /// Time stalled so far (s; see [`Summary::stalled_s`]).
    pub stalled_s: f64,
    /// Mean compute time per step so far (µs).
    pub compute_mean_us: f64,
    /// Largest compute time so far (µs).
    pub compute_max_us: f64,
}

/// Per-axis root-mean-square tracking error ‖p_e − p_d‖ (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisRmse {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub norm: f64,
}

/// Distribution of the controller's compute time per tick (µs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimingStats {
    pub mean: f64,
    pub p50: f64,
    pub p99: f64,
    pub max: f64,
}

impl TimingStats {
    /// Mean, median, 99th percentile (nearest rank) and maximum of `samples`.
    pub fn from_samples(samples: &[f64]) -> Self {
        if samples.is_empty() {
            return Self {
                mean: 0.0,
                p50: 0.0,
                p99: 0.0,
                max: 0.0,
            };
        }
        let mut sorted = samples.to_vec();
        sorted.sort_by(f64::total_cmp);
        Self {
            mean: sorted.iter().sum::<f64>() / sorted.len() as f64,
            p50: Self::percentile(&sorted, 0.5),
            p99: Self::percentile(&sorted, 0.99),
            max: sorted[sorted.len() - 1],
        }
    }

    /// The `p`-quantile (nearest rank) of `sorted` (ascending); 0 when it is empty. The one
    /// percentile of the crate: summaries, benchmarks and reports all read theirs with it.
    pub fn percentile(sorted: &[f64], p: f64) -> f64 {
        if sorted.is_empty() {
            return 0.0;
        }
        sorted[((p * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
    }
}

/// A reference at least this far (m) from every obstacle is in free space: a controller has no
/// reason not to track it exactly (issue 19: `direct+shield` ≤ 1 cm there, as `direct`).
pub const FREE_SPACE_M: f64 = 0.10;

/// The tracking error ‖p_e − p_d‖ over the steps whose reference is in free space (at least
/// [`FREE_SPACE_M`] from every obstacle): what a shield must not cost, and what separates a
/// controller that tracks from one that keeps away from everything.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FreeSpaceError {
    pub steps: usize,
    pub median_m: f64,
    pub p95_m: f64,
    pub max_m: f64,
}

/// How long (s) the reference must have stayed in free space before its tracking error counts
/// as the operator's lag (issue 37): catching up after an obstacle held the arm back is not lag.
pub const SETTLE_S: f64 = 1.0;

/// A tool this far (m) from a reference in free space, and standing still, is stalled.
pub const STALL_ERROR_M: f64 = 0.05;

/// Below this tool speed (m/s) the tool counts as standing still.
pub const STALL_SPEED_M_S: f64 = 0.01;

/// The operator's figure of how well an arm follows the hand (issue 37): ‖p_e − p_d‖ over the
/// steps whose reference has been at least [`FREE_SPACE_M`] from every obstacle for the last
/// [`SETTLE_S`], so that only the lag the controller chose is counted, never the catching up
/// after an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FreeSpaceLag {
    pub steps: usize,
    pub median_m: f64,
    pub p90_m: f64,
    pub max_m: f64,
}

impl FreeSpaceError {
    /// Median, 95th percentile and maximum of `errors`; `None` when there are none.
    pub fn of(errors: &[f64]) -> Option<Self> {
        let sorted = sorted(errors);
        Some(Self {
            steps: sorted.len(),
            median_m: TimingStats::percentile(&sorted, 0.5),
            p95_m: TimingStats::percentile(&sorted, 0.95),
            max_m: *sorted.last()?,
        })
    }
}

impl FreeSpaceLag {
    /// Median, 90th percentile and maximum of `errors`; `None` when there are none.
    pub fn of(errors: &[f64]) -> Option<Self> {
        let sorted = sorted(errors);
        Some(Self {
            steps: sorted.len(),
            median_m: TimingStats::percentile(&sorted, 0.5),
            p90_m: TimingStats::percentile(&sorted, 0.9),
            max_m: *sorted.last()?,
        })
    }
}

fn sorted(values: &[f64]) -> Vec<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted
}

/// What an episode amounts to. Serialises to the `run --json` contract.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub controller: String,
    pub trace: String,
    pub steps: usize,
    pub duration_s: f64,
    #[serde(flatten)]
    pub returns: Returns,
    /// Steps with d_O ≤ 0.
    pub collisions: usize,
    /// Smallest d_O over the episode (m); `null` when there is nothing to collide with.
    pub min_distance_m: Option<f64>,
    pub tracking_rmse_m: AxisRmse,
    /// The tracking error where the reference is in free space; `null` when it never is.
    #[serde(default)]
    pub free_space_error_m: Option<FreeSpaceError>,
    /// The operator's lag: the free-space error once the reference has settled there
    /// ([`FreeSpaceLag`]); `null` when it never has.
    #[serde(default)]
    pub free_space_lag_m: Option<FreeSpaceLag>,
    /// Time the tool stood still (below [`STALL_SPEED_M_S`]) more than [`STALL_ERROR_M`] from
    /// a reference in free space: the arm stalled where a safe way to the hand existed (s).
    #[serde(default)]
    pub stalled_s: f64,
    pub compute_us: TimingStats,
    /// The controller's own figures (`"mpc"`, `"hybrid"`; see
    /// [`crate::control::Controller::report`]).
    #[serde(flatten)]
    pub controller_report: ControllerReport,
    /// The link's own figures (`"shield"`, `"packets"`; see [`crate::link::RobotLink::report`]).
    #[serde(flatten)]
    pub link_report: LinkReport,
}

/// The running figures of an episode, a step at a time: what [`run`] sums into its
/// [`Summary`], what a console lane shows every tick, what a recording logs with each step. One
/// tally, so that all of them add up the same way.
#[derive(Debug, Clone)]
pub struct Tally {
    /// J_n (39) and Ĵ_n (40) so far.
    pub returns: Returns,
    squared: Vector3<f64>,
    steps: usize,
    collisions: usize,
    /// Contacts begun: steps in contact whose step before was not.
    contact_events: usize,
    in_contact: bool,
    handed_over: usize,
    min_distance: f64,
    compute_max_us: f64,
    compute_sum_us: f64,
    /// When the reference entered free space and has stayed there since (s); `None` while it
    /// is near an obstacle.
    free_since: Option<f64>,
    /// The last step's time and tool position, for the tool's speed.
    last: Option<(f64, nalgebra::Point3<f64>)>,
    stalled_s: f64,
    /// The settled free-space errors in millimetre bins: a console lane's running lag in
    /// constant memory.
    lag_bins: LagHistogram,
    /// Every compute time, and every free-space tracking error, for the percentiles of a
    /// summary; `None` for a tally that may run for hours (a console lane).
    samples: Option<Samples>,
}

/// Errors counted in 1 mm bins up to [`LagHistogram::BINS`] mm (the last bin holds the rest).
#[derive(Debug, Clone)]
struct LagHistogram {
    counts: Vec<u32>,
    total: u64,
}

impl LagHistogram {
    const BINS: usize = 1000;

    fn new() -> Self {
        Self {
            counts: vec![0; Self::BINS + 1],
            total: 0,
        }
    }

    fn add(&mut self, error_m: f64) {
        let bin = ((error_m * 1000.0).max(0.0) as usize).min(Self::BINS);
        self.counts[bin] = self.counts[bin].saturating_add(1);
        self.total += 1;
    }

    /// The upper edge of the bin holding the `p`-quantile (nearest rank), in metres.
    fn quantile(&self, p: f64) -> Option<f64> {
        if self.total == 0 {
            return None;
        }
        let rank = ((p * self.total as f64).ceil() as u64).clamp(1, self.total);
        let mut seen = 0u64;
        for (bin, &count) in self.counts.iter().enumerate() {
            seen += u64::from(count);
            if seen >= rank {
                return Some((bin + 1) as f64 / 1000.0);
            }
        }
        None
    }
}

#[derive(Debug, Clone, Default)]
struct Samples {
    compute_us: Vec<f64>,
    free_space_error_m: Vec<f64>,
    /// The free-space errors once the reference has settled there ([`FreeSpaceLag`]).
    settled_error_m: Vec<f64>,
}

impl Tally {
    /// A tally of running figures only (no per-step memory).
    pub fn running() -> Self {
        Self {
            returns: Returns::default(),
            squared: Vector3::zeros(),
            steps: 0,
            collisions: 0,
            contact_events: 0,
            in_contact: false,
            handed_over: 0,
            min_distance: f64::INFINITY,
            compute_max_us: 0.0,
            compute_sum_us: 0.0,
            free_since: None,
            last: None,
            stalled_s: 0.0,
            lag_bins: LagHistogram::new(),
            samples: None,
        }
    }

    /// A tally that also keeps every compute time and free-space error, for [`Tally::summary`].
    pub fn with_timings() -> Self {
        Self {
            samples: Some(Samples::default()),
            ..Self::running()
        }
    }

    pub fn add(&mut self, step: &StepRecord) {
        self.returns.add(&step.reward);
        self.squared += (step.p_e - step.p_d).map(|e| e * e);
        self.steps += 1;
        self.collisions += usize::from(step.collision);
        self.contact_events += usize::from(step.collision && !self.in_contact);
        self.in_contact = step.collision;
        self.handed_over += usize::from(step.watch.is_some_and(|w| w.in_charge == InCharge::Mpc));
        self.compute_sum_us += step.compute_us;
        self.min_distance = self.min_distance.min(step.d_o);
        self.compute_max_us = self.compute_max_us.max(step.compute_us);
        let error = (step.p_e - step.p_d).norm();
        let free = step.reference_clearance_m >= FREE_SPACE_M;
        self.free_since = if free { self.free_since.or(Some(step.t)) } else { None };
        let settled = self.free_since.is_some_and(|since| step.t - since >= SETTLE_S - 1e-9);
        if let Some((t, p_e)) = self.last {
            let dt = step.t - t;
            let still = dt > 0.0 && (step.p_e - p_e).norm() < STALL_SPEED_M_S * dt;
            if free && still && error > STALL_ERROR_M {
                self.stalled_s += dt;
            }
        }
        self.last = Some((step.t, step.p_e));
        if settled {
            self.lag_bins.add(error);
        }
        if let Some(samples) = &mut self.samples {
            samples.compute_us.push(step.compute_us);
            if free {
                samples.free_space_error_m.push(error);
            }
            if settled {
                samples.settled_error_m.push(error);
            }
        }
    }

    /// Time stalled so far (s; see [`Summary::stalled_s`]).
    pub fn stalled_s(&self) -> f64 {
        self.stalled_s
    }

    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Steps with d_O ≤ 0.
    pub fn collisions(&self) -> usize {
        self.collisions
    }

    /// Smallest d_O so far (m); `None` with nothing to collide with.
    pub fn min_distance_m(&self) -> Option<f64> {
        self.min_distance.is_finite().then_some(self.min_distance)
    }

    /// Largest compute time so far (µs).
    pub fn compute_max_us(&self) -> f64 {
        self.compute_max_us
    }

    /// RMS of p_e − p_d per axis, and of its norm (m).
    pub fn tracking_rmse(&self) -> AxisRmse {
        let mean = self.squared / self.steps.max(1) as f64;
        AxisRmse {
            x: mean.x.sqrt(),
            y: mean.y.sqrt(),
            z: mean.z.sqrt(),
            norm: mean.sum().sqrt(),
        }
    }

    /// The figures so far.
    pub fn figures(&self) -> RunningFigures {
        RunningFigures {
            returns: self.returns,
            steps: self.steps,
            collision_steps: self.collisions,
            contact_events: self.contact_events,
            handed_over_steps: self.handed_over,
            min_distance_m: self.min_distance_m(),
            tracking_rmse_m: self.tracking_rmse().norm,
            free_space_lag_median_m: self.lag_bins.quantile(0.5),
            free_space_lag_p90_m: self.lag_bins.quantile(0.9),
            stalled_s: self.stalled_s,
            compute_mean_us: self.compute_sum_us / self.steps.max(1) as f64,
            compute_max_us: self.compute_max_us,
        }
    }

    /// The episode's summary (compute-time percentiles from a [`Tally::with_timings`]).
    pub fn summary(&self, controller: &str, trace: &str, period: f64) -> Summary {
        Summary {
            controller: controller.to_owned(),
            trace: trace.to_owned(),
            steps: self.steps,
            duration_s: self.steps as f64 * period,
            returns: self.returns,
            collisions: self.collisions,
            min_distance_m: self.min_distance_m(),
            tracking_rmse_m: self.tracking_rmse(),
            free_space_error_m: self
                .samples
                .as_ref()
                .and_then(|s| FreeSpaceError::of(&s.free_space_error_m)),
            free_space_lag_m: self.samples.as_ref().and_then(|s| FreeSpaceLag::of(&s.settled_error_m)),
            stalled_s: self.stalled_s,
            compute_us: TimingStats::from_samples(self.samples.as_ref().map_or(&[], |s| &s.compute_us)),
            controller_report: ControllerReport::default(),
            link_report: LinkReport::default(),
        }
    }
}
