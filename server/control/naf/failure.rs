//! A learned policy's failure predictor (issue 42): a score that rises before the policy fails,
//! from what the exact scene says of the tick ([`crate::episode::failure::features`]), not from
//! the policy's own features alone. Logistic regression on standardised features,
//!
//!   score(x) = σ(w · (x − μ)/σ_x + b),
//!
//! fitted by Newton's method (iteratively reweighted least squares) with a small ridge, positives
//! weighted so that both classes count alike (failures are rare). A score per tick costs F
//! multiply–adds. The threshold is set apart, by conformal calibration ([`super::conformal`]).
//! What counts as failing is [`FailureParams`] (`[failure]`), here below the episode that reads the
//! events off a run ([`crate::episode::failure`]) so that the configuration can hold it.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, within};

/// What counts as failing ([`crate::episode::failure`] reads the events off an episode): the
/// events' sizes and the predictor's horizon (`[failure]` in `urdf/params.toml`; these
/// defaults when it is absent).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailureParams {
    /// How far ahead (s) an event makes a tick positive.
    pub horizon_s: f64,
    /// Over the horizon from a tick, the policy's cost (−Σ r, (26)) above the MPC's by more than
    /// this share, and its mean tracking error above the MPC's by more than `tracking_margin_m`
    /// (m), is an event.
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
        within("failure.cost_ratio", self.cost_ratio, 0.0..=100.0)?;
        within("failure.tracking_margin_m", self.tracking_margin_m, 0.0..=1.0)?;
        within("failure.correction_rad_s", self.correction_rad_s, 0.0..=10.0)?;
        within("failure.clearance_m", self.clearance_m, 0.0..=1.0)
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
