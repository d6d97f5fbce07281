//! A learned policy's failure predictor (issue 42): a score that rises before the policy fails,
//! from what the scene itself says of the tick ([`FailureFeatures`]: the arm's clearance from
//! its sphere cover against every obstacle, so that one the policy does not observe counts), not
//! from the policy's own features alone. Logistic regression on standardised features,
//!
//!   score(x) = σ(w · (x − μ)/σ_x + b),
//!
//! fitted by Newton's method (iteratively reweighted least squares) with a small ridge, positives
//! weighted so that both classes count alike (failures are rare). A score per tick costs F
//! multiply–adds. The threshold is set apart, by conformal calibration ([`super::conformal`]);
//! predictor, threshold and what counted as failing are stored with the policy
//! ([`FailureModel`], `failure` in `policy.json`). What counts as failing is [`FailureParams`]
//! (`[failure]`), here below the episode that reads the events off a run
//! ([`crate::episode::failure`]) so that the configuration can hold it.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Point3};
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, within};
use crate::control::Observation;
use crate::robot::{Arm, SphereCover};

/// What counts as failing ([`crate::episode::failure`] reads the events off an episode): the
/// events' sizes and the predictor's horizon (`[failure]` in `urdf/params.toml`; these
/// defaults when it is absent).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FailureParams {
    /// How far ahead (s) an event makes a tick positive.
    pub horizon_s: f64,
    /// Over `compare_s` (s) from a tick, the policy's cost (−Σ r, (26)) above the MPC's by more
    /// than `cost_ratio`, and its mean tracking error above the MPC's by more than
    /// `tracking_margin_m` (m), is an event. The window is as long as the MPC stays in charge
    /// once handed over (`[hybrid] min_dwell_s`): what a hand-over buys is judged over what it
    /// commits to (over a shorter one the greedy MPC looks better nearly everywhere).
    pub compare_s: f64,
    pub cost_ratio: f64,
    pub tracking_margin_m: f64,
    /// A shield correction ‖u − u_nom‖ above this (rad/s) is an event.
    pub correction_rad_s: f64,
    /// A clearance d_O below this (m) is an event.
    pub clearance_m: f64,
}

impl Default for FailureParams {
    fn default() -> Self {
        Self {
            horizon_s: 0.5,
            compare_s: 3.0,
            cost_ratio: 0.25,
            tracking_margin_m: 0.02,
            correction_rad_s: 0.2,
            clearance_m: 0.02,
        }
    }
}

impl FailureParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        within("failure.horizon_s", self.horizon_s, 0.0..=10.0)?;
        within("failure.compare_s", self.compare_s, 0.0..=60.0)?;
        within("failure.cost_ratio", self.cost_ratio, 0.0..=100.0)?;
        within("failure.tracking_margin_m", self.tracking_margin_m, 0.0..=1.0)?;
        within("failure.correction_rad_s", self.correction_rad_s, 0.0..=10.0)?;
        within("failure.clearance_m", self.clearance_m, 0.0..=1.0)
    }
}

/// Which event a tick has (the first that holds, in this order; see [`crate::episode::failure`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FailureKind {
    NearObstacle,
    ShieldCorrection,
    WorseThanMpc,
}

/// How many features [`FailureFeatures`] gives a tick.
pub const FEATURES: usize = 10;

/// Distances are clipped here (m): beyond, an obstacle is as good as absent.
const FAR_M: f64 = 0.5;
/// The near range of the clearance (m), a feature of its own.
const NEAR_M: f64 = 0.1;

/// How a controller measures the arm's clearance for the failure features: its sphere cover
/// against every obstacle of the scene the tick observes (each box where it is now, and the
/// table for the spheres whose height can change; see [`SphereCover::height_fixed`]), and what
/// counts as failing for a policy without a predictor of its own (the features are then
/// computed for fitting one).
#[derive(Debug, Clone)]
pub struct FailureEye {
    cover: Arc<SphereCover>,
    against_table: Vec<bool>,
    pub params: FailureParams,
}

impl FailureEye {
    pub fn new(arm: &Arm, cover: Arc<SphereCover>, params: FailureParams) -> Self {
        let against_table = cover.height_fixed(arm).into_iter().map(|fixed| !fixed).collect();
        Self {
            cover,
            against_table,
            params,
        }
    }

    /// The smallest clearance of the cover at `obs` (m), at most [`FAR_M`].
    pub fn clearance(&self, arm: &Arm, obs: &Observation<'_>) -> f64 {
        let pose = arm.pose(&obs.q);
        let table = obs.scene.table.map(|t| t.height);
        let mut nearest = FAR_M;
        for ((c, r), against_table) in self.cover.world_spheres(&pose).zip(&self.against_table) {
            for b in &obs.scene.boxes {
                nearest = nearest.min(b.distance_and_direction(&c).0 - r);
            }
            if let (Some(height), true) = (table, against_table) {
                nearest = nearest.min(c.z - height - r);
            }
        }
        nearest
    }
}

/// What the predictor sees of a tick, computed by the controller from the observation it acts on
/// (so that fitting, calibration and deployment see the same numbers): the clearance of the arm
/// ([`FailureEye::clearance`]), its rate and that clearance extrapolated over the horizon; the
/// tracking error ‖p_e − p_d‖ and its rate; the reference's clearance and speed; the policy's
/// out-of-distribution score in units of its threshold (0 without a monitor) and its excess over
/// 1; the clearance within its near range. The rates are over the ticks the policy acted at.
#[derive(Debug, Clone, Default)]
pub struct FailureFeatures {
    previous: Option<(f64, f64, f64, Point3<f64>)>,
}

impl FailureFeatures {
    pub fn reset(&mut self) {
        self.previous = None;
    }

    /// The features of `obs`, the arm `clearance` (m) from the obstacles and the policy's score
    /// at `ood_ratio` of its threshold.
    pub fn observe(
        &mut self,
        clearance: f64,
        obs: &Observation<'_>,
        ood_ratio: f64,
        horizon_s: f64,
    ) -> [f64; FEATURES] {
        let error = (obs.p_e - obs.p_d).norm();
        let ood = if ood_ratio.is_finite() { ood_ratio } else { 0.0 };
        let (t0, clearance0, error0, p_d0) = self.previous.unwrap_or((obs.t, clearance, error, obs.p_d));
        self.previous = Some((obs.t, clearance, error, obs.p_d));
        let dt = (obs.t - t0).max(1e-6);
        let closing = (clearance - clearance0) / dt;
        [
            clearance,
            closing,
            (clearance + closing * horizon_s).clamp(-FAR_M, FAR_M),
            error,
            (error - error0) / dt,
            obs.scene.distance_to_point(&obs.p_d).min(FAR_M),
            (obs.p_d - p_d0).norm() / dt,
            ood,
            // Out of distribution, and by how much: the ratio's excess over 1, which a linear
            // score cannot carve out of the ratio itself.
            (ood - 1.0).max(0.0),
            // Near an obstacle, where a centimetre matters more than at half a metre.
            clearance.min(NEAR_M),
        ]
    }
}

/// What a predictor's false-alarm rate is counted over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AlarmUnit {
    /// Successful episodes (none of the predictor's events): at most α of them raise an alarm at
    /// any tick. For the safety events, which a good run never has.
    Episode,
    /// Ticks with none of its events within the horizon: at most α of them raise an alarm. For
    /// tracking worse than the MPC, which comes and goes within nearly every episode of a policy
    /// that beats the MPC overall (a few seconds where the MPC would do better), so that a
    /// successful episode is rare and the alarm worth having is local.
    Tick,
}

/// One fitted predictor of a family of events and its calibrated threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibratedPredictor {
    pub events: Vec<FailureKind>,
    pub predictor: FailurePredictor,
    pub threshold: f64,
    pub unit: AlarmUnit,
}

impl CalibratedPredictor {
    /// The score of `x` in units of the threshold: above 1, it fires.
    pub fn ratio(&self, x: &[f64]) -> f64 {
        self.predictor.score(x) / self.threshold
    }
}

/// A policy's fitted failure predictors as stored with it (`failure` in `policy.json`): what
/// counted as failing, and per family of events (the safety events; tracking worse than the
/// MPC) a predictor with its threshold, conformally calibrated for a false-alarm rate of at most
/// `alpha` in its [`AlarmUnit`]. The policy's failure score is the larger of their scores in
/// units of their thresholds: above 1, a failure is predicted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailureModel {
    pub params: FailureParams,
    pub alpha: f64,
    pub predictors: Vec<CalibratedPredictor>,
    /// How it was fitted and calibrated: kinds of episode, traces, seeds, counts.
    #[serde(default)]
    pub calibration: serde_json::Value,
}

impl FailureModel {
    /// The failure score of features `x`: the largest of the predictors' ratios (above 1 fires).
    pub fn score(&self, x: &[f64]) -> f64 {
        self.predictors.iter().map(|p| p.ratio(x)).fold(0.0, f64::max)
    }

    /// Every event some predictor of it predicts.
    pub fn events(&self) -> Vec<FailureKind> {
        self.predictors.iter().flat_map(|p| p.events.iter().copied()).collect()
    }

    /// Whether the model is usable: its figures finite, as many weights as features.
    pub fn check(&self) -> Result<(), String> {
        if self.predictors.is_empty() {
            return Err("no predictor".into());
        }
        for (i, c) in self.predictors.iter().enumerate() {
            let p = &c.predictor;
            if [p.mean.len(), p.scale.len(), p.weights.len()] != [FEATURES; 3] {
                return Err(format!("predictor {i} has not {FEATURES} features"));
            }
            let finite = p.mean.iter().chain(&p.scale).chain(&p.weights).all(|v| v.is_finite())
                && p.bias.is_finite()
                && p.scale.iter().all(|s| *s > 0.0)
                && c.threshold.is_finite()
                && c.threshold > 0.0;
            if !finite {
                return Err(format!(
                    "a figure of predictor {i} is not finite (or a scale or its threshold not positive)"
                ));
            }
        }
        self.params.validate().map_err(|e| e.to_string())
    }
}

/// Why a predictor could not be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    #[error("{0} labelled ticks and {1} labels")]
    Lengths(usize, usize),
    #[error("the training ticks hold no {0} one: nothing to tell apart")]
    OneClass(&'static str),
    #[error("training tick {0} holds a non-finite feature")]
    NotFinite(usize),
}

/// The fitted predictor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailurePredictor {
    pub mean: Vec<f64>,
    pub scale: Vec<f64>,
    pub weights: Vec<f64>,
    pub bias: f64,
}

const RIDGE: f64 = 1e-3;
const ITERATIONS: usize = 25;

fn sigmoid(z: f64) -> f64 {
    1.0 / (1.0 + (-z).exp())
}

impl FailurePredictor {
    /// Fits the predictor to ticks `x` labelled `positive` (an event within the horizon).
    pub fn fit(x: &[Vec<f64>], positive: &[bool]) -> Result<Self, FitError> {
        if x.len() != positive.len() {
            return Err(FitError::Lengths(x.len(), positive.len()));
        }
        if let Some(i) = x.iter().position(|row| row.iter().any(|v| !v.is_finite())) {
            return Err(FitError::NotFinite(i));
        }
        let n_pos = positive.iter().filter(|p| **p).count();
        if n_pos == 0 {
            return Err(FitError::OneClass("positive"));
        }
        if n_pos == x.len() {
            return Err(FitError::OneClass("negative"));
        }
        let width = x[0].len();
        let n = x.len() as f64;
        let mean: Vec<f64> = (0..width).map(|j| x.iter().map(|r| r[j]).sum::<f64>() / n).collect();
        let scale: Vec<f64> = (0..width)
            .map(|j| {
                let var = x.iter().map(|r| (r[j] - mean[j]).powi(2)).sum::<f64>() / n;
                var.sqrt().max(1e-9)
            })
            .collect();
        // Design matrix with a column of ones for the bias.
        let rows = x.len();
        let design = DMatrix::from_fn(rows, width + 1, |i, j| {
            if j == width {
                1.0
            } else {
                (x[i][j] - mean[j]) / scale[j]
            }
        });
        let y = DVector::from_fn(rows, |i, _| f64::from(u8::from(positive[i])));
        // Each class weighs half.
        let (w_pos, w_neg) = (0.5 * n / n_pos as f64, 0.5 * n / (n - n_pos as f64));
        let sample_weight = DVector::from_fn(rows, |i, _| if positive[i] { w_pos } else { w_neg });
        let mut beta = DVector::zeros(width + 1);
        for _ in 0..ITERATIONS {
            let p = (&design * &beta).map(sigmoid);
            let gradient = design.transpose() * (sample_weight.component_mul(&(&p - &y))) + RIDGE * &beta;
            // Dᵀ diag(c) D, as (√c ∘ D)ᵀ (√c ∘ D): never an n × n matrix.
            let mut root = design.clone();
            for (i, mut row) in root.row_iter_mut().enumerate() {
                row *= (sample_weight[i] * p[i] * (1.0 - p[i])).sqrt();
            }
            let mut hessian = root.transpose() * &root;
            for j in 0..=width {
                hessian[(j, j)] += RIDGE;
            }
            let Some(step) = hessian.cholesky().map(|c| c.solve(&gradient)) else {
                break;
            };
            beta -= &step;
            if step.amax() < 1e-8 {
                break;
            }
        }
        Ok(Self {
            mean,
            scale,
            weights: beta.rows(0, width).iter().copied().collect(),
            bias: beta[width],
        })
    }

    /// The score of a tick's features, in (0, 1).
    pub fn score(&self, x: &[f64]) -> f64 {
        let z: f64 = x
            .iter()
            .zip(&self.mean)
            .zip(&self.scale)
            .zip(&self.weights)
            .map(|(((v, m), s), w)| w * (v - m) / s)
            .sum();
        sigmoid(z + self.bias)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn it_learns_which_feature_tells_failure_and_which_does_not() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        // Failure when the clearance (feature 0) is small; feature 1 is noise.
        let x: Vec<Vec<f64>> = (0..2000)
            .map(|_| vec![rng.random::<f64>() * 0.3, rng.random::<f64>()])
            .collect();
        let positive: Vec<bool> = x.iter().map(|r| r[0] < 0.03).collect();
        let p = FailurePredictor::fit(&x, &positive).unwrap();
        assert!(
            p.weights[0] < -1.0 && p.weights[1].abs() < 0.5 * p.weights[0].abs(),
            "{p:?}"
        );
        assert!(p.score(&[0.01, 0.5]) > 0.9 && p.score(&[0.2, 0.5]) < 0.1);
    }

    #[test]
    fn one_class_or_bad_input_is_refused() {
        assert_eq!(
            FailurePredictor::fit(&[vec![1.0]], &[false]),
            Err(FitError::OneClass("positive"))
        );
        assert_eq!(
            FailurePredictor::fit(&[vec![1.0], vec![f64::NAN]], &[false, true]),
            Err(FitError::NotFinite(1))
        );
        assert_eq!(
            FailurePredictor::fit(&[vec![1.0]], &[false, true]),
            Err(FitError::Lengths(1, 2))
        );
    }
}
