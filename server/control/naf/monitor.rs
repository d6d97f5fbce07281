//! How far a state is from the states a policy was trained for: its out-of-distribution score
//! (issue 21). The learned controller beats the MPC on references like its training data and
//! loses to it on references it never saw (the paper's set 3); this score is what lets the
//! `hybrid` controller tell the two apart at every tick.
//!
//! The calibration states are modelled as a mixture of K Gaussians over the policy's normalised
//! features x (fitted by EM): the states a policy meets lie along curved sheets of joint and
//! tool positions, which one Gaussian covers only with a wide ellipsoid that takes in states
//! well outside them. The score is that mixture's Mahalanobis distance,
//!
//!   s(x)² = 2 (ℓ(x) − ℓ₀),  ℓ(x) = −log Σ_k π_k N(x; m_k, Σ_k),  ℓ₀ = −log Σ_k π_k N(m_k; m_k, Σ_k),
//!
//! zero at best and, for K = 1, exactly ‖L⁻¹(x − m)‖ with Σ = L Lᵀ. Each Σ_k has a small ridge ρ
//! added, so that a feature that never varied in training (the paper's fixed box) still gives a
//! finite and large score when it does. Per tick: K triangular products, about a microsecond.
//!
//! One such mixture is fitted per group of features (all of them, the arm, the reference, the
//! tracking error, the obstacles) and the monitor's score is the largest of them, each in units
//! of its own held-out quantile ([`OodMonitor`]): a reference higher than any trained stands out
//! in the reference's mixture, where the spread of the arm's joints would hide it in one over all.
//!
//! Calibrated on states of episodes like the training ones that the fit did not see: the
//! threshold is the `quantile` of their scores, so that a share 1 − quantile of in-distribution
//! states scores above it. Stored with the policy: the figures in `policy.json` (`ood`), the
//! mixtures in `policy.safetensors` (`ood.{group}.means`, `.whitening`, `.offsets`).

use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Why a monitor could not be fitted.
#[derive(Debug, thiserror::Error)]
pub enum MonitorError {
    #[error("cannot calibrate the monitor on {0} states: at least {1} are needed")]
    TooFewStates(usize, usize),
    #[error("calibration state {index} has {found} features, the policy {expected}")]
    Width {
        index: usize,
        found: usize,
        expected: usize,
    },
    #[error("calibration state {0} holds a non-finite feature")]
    NotFinite(usize),
    #[error("a covariance of the calibration states is not positive definite (ridge {0} too small)")]
    Singular(f64),
    #[error("quantile {0} is not in (0, 1)")]
    Quantile(f64),
}

/// The kind of score (`kind` in `policy.json`'s `ood`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MonitorKind {
    /// The Mahalanobis distance of a Gaussian mixture over the normalised features.
    GaussianMixture,
}

/// What `policy.json` says of the monitor (its `ood` object); the mixtures are in the weights
/// file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonitorConfig {
    pub kind: MonitorKind,
    /// ρ, added to each covariance's diagonal (normalised features: 1e-4 is 0.01 rad, 3 mm).
    pub ridge: f64,
    /// The share of held-out in-distribution states that score at most `threshold`.
    pub quantile: f64,
    /// Scores above this are out of distribution.
    pub threshold: f64,
    /// The mixture of each group of features, in the order they are stored.
    pub groups: Vec<GroupConfig>,
    /// How it was calibrated: states fitted and held out, episodes, scenes, seed.
    #[serde(default)]
    pub calibration: serde_json::Value,
}

/// One group of features with a mixture of its own (see [`OodMonitor`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroupConfig {
    /// What the features are (`all`, `arm`, `reference`, `error`, `obstacles`).
    pub name: String,
    /// Their indices in the feature vector, from `start` up to (not including) `end`.
    pub start: usize,
    pub end: usize,
    /// K, the mixture's Gaussians.
    pub components: usize,
    /// The `quantile` of the group's own held-out scores: its score is divided by this.
    pub threshold: f64,
}

/// How a policy's monitor is calibrated (`[ood]` in `urdf/params.toml`; `train` and
/// `calibrate` use it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationParams {
    /// Episodes like the training ones (the same scenes and references, other seeds), played by
    /// the policy: the even ones are fitted, the odd ones set the threshold.
    pub episodes: usize,
    /// The share of held-out states that are in distribution.
    pub quantile: f64,
    /// K, each mixture's Gaussians (1: one Gaussian, the plain Mahalanobis distance).
    pub components: usize,
    /// ρ, added to each covariance's diagonal.
    pub ridge: f64,
}

impl Default for CalibrationParams {
    fn default() -> Self {
        Self {
            episodes: 200,
            quantile: 0.999,
            components: 8,
            ridge: 1e-4,
        }
    }
}

impl CalibrationParams {
    pub fn validate(&self) -> Result<(), crate::checks::OutOfRange> {
        use crate::checks::{count, positive};
        count("ood.episodes", self.episodes, 2..=100_000)?;
        crate::checks::within("ood.quantile", self.quantile, 0.5..=0.99999)?;
        count("ood.components", self.components, 1..=MAX_COMPONENTS)?;
        positive("ood.ridge", self.ridge, 1.0)
    }
}

/// Names of a group's tensors in the policy's weights file, `ood.{group}.{part}`: the K means
/// (K × d), the K whitening matrices L_k⁻¹ (K × d × d, each row-major), and the K offsets
/// log π_k − log det L_k.
pub fn tensor_name(group: &str, part: &str) -> String {
    format!("ood.{group}.{part}")
}
pub const MEANS: &str = "means";
pub const WHITENING: &str = "whitening";
pub const OFFSETS: &str = "offsets";

/// One Gaussian of a mixture.
#[derive(Debug, Clone)]
pub struct Component {
    pub mean: DVector<f32>,
    /// W = L⁻¹, lower triangular (stored full: the product is a dense gemv, SIMD-friendly).
    pub whitening: DMatrix<f32>,
    /// log π − log det L: the component's log-density at its mean, less the shared constant.
    pub offset: f32,
}

/// EM iterations of the fit, and the states it is fitted on at most (a uniform sample of the
/// rest): enough for K Gaussians in d dimensions, and seconds of fitting, not minutes.
const EM_ITERATIONS: usize = 40;
const MAX_FIT_STATES: usize = 24_000;

/// A Gaussian mixture's Mahalanobis distance s(x) over one group of features, with buffers for
/// evaluating it without allocating.
#[derive(Debug, Clone)]
pub struct Mixture {
    components: Vec<Component>,
    /// log Σ_k exp(offset_k): −ℓ₀ less the shared constant.
    floor: f32,
    centred: DVector<f32>,
    whitened: DVector<f32>,
}

impl Mixture {
    /// A mixture of `components` (1 to [`MAX_COMPONENTS`], every one of one width).
    pub fn new(components: Vec<Component>) -> Self {
        let width = components.first().map_or(0, |c| c.mean.len());
        let floor = log_sum_exp(components.iter().map(|c| f64::from(c.offset))) as f32;
        Self {
            components,
            floor,
            centred: DVector::zeros(width),
            whitened: DVector::zeros(width),
        }
    }

    pub fn components(&self) -> &[Component] {
        &self.components
    }

    pub fn width(&self) -> usize {
        self.centred.len()
    }

    /// s(x) for the group's features `x`.
    pub fn score(&mut self, x: &[f32]) -> f32 {
        // log Σ_k exp(offset_k − ½ m_k²), by the largest term first.
        let mut terms = [0.0f32; MAX_COMPONENTS];
        for (term, c) in terms.iter_mut().zip(&self.components) {
            self.centred.copy_from_slice(x);
            self.centred -= &c.mean;
            self.whitened.gemv(1.0, &c.whitening, &self.centred, 0.0);
            *term = c.offset - 0.5 * self.whitened.norm_squared();
        }
        let terms = &terms[..self.components.len()];
        let top = terms.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        let log_density = top + terms.iter().map(|t| (t - top).exp()).sum::<f32>().ln();
        (2.0 * (self.floor - log_density)).max(0.0).sqrt()
    }
}

/// The monitor: a [`Mixture`] per group of features, and the score they give together,
///
///   s(x) = max_g s_g(x_g) / τ_g,
///
/// each group's score in units of its own held-out quantile τ_g. A policy's features are of
/// different things: the arm, the reference, the tracking error, the obstacles. One mixture over
/// all of them dilutes a shift in one group (a reference higher than any trained) among the
/// spread of the others; per group it stands out, and the mixture over `all` still sees
/// combinations never met (the arm folded one way for a reference it reached the other way).
#[derive(Debug, Clone)]
pub struct OodMonitor {
    config: MonitorConfig,
    mixtures: Vec<Mixture>,
}

impl OodMonitor {
    /// A monitor from its stored parts: one mixture per group of `config`, of its width.
    pub fn new(config: MonitorConfig, mixtures: Vec<Mixture>) -> Self {
        Self { config, mixtures }
    }

    /// Fits a mixture of `params.components` Gaussians per group of `groups` (name, feature
    /// range) on `fit` by EM (seeded by k-means++ from `seed`); sets each group's τ_g and the
    /// threshold at `params.quantile` of the scores of `held_out`. All are normalised feature
    /// vectors of one width; `calibration` says how they were made.
    pub fn fit(
        fit: &[Vec<f32>],
        held_out: &[Vec<f32>],
        groups: &[(&str, std::ops::Range<usize>)],
        params: &CalibrationParams,
        seed: u64,
        calibration: serde_json::Value,
    ) -> Result<Self, MonitorError> {
        let (ridge, quantile, k) = (params.ridge, params.quantile, params.components.max(1));
        if !(quantile > 0.0 && quantile < 1.0) {
            return Err(MonitorError::Quantile(quantile));
        }
        let width = fit.first().map_or(0, Vec::len);
        let needed = 2 * width.max(1) * k;
        if fit.len() < needed || held_out.is_empty() {
            return Err(MonitorError::TooFewStates(fit.len().min(held_out.len()), needed));
        }
        for (index, x) in fit.iter().chain(held_out).enumerate() {
            if x.len() != width {
                return Err(MonitorError::Width {
                    index,
                    found: x.len(),
                    expected: width,
                });
            }
            if x.iter().any(|v| !v.is_finite()) {
                return Err(MonitorError::NotFinite(index));
            }
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let stride = fit.len().div_ceil(MAX_FIT_STATES);
        let sample: Vec<&Vec<f32>> = fit.iter().step_by(stride).collect();
        let mut mixtures = Vec::new();
        let mut group_configs = Vec::new();
        for (name, range) in groups {
            let range = range.start.min(width)..range.end.min(width);
            let data = DMatrix::<f64>::from_fn(sample.len(), range.len(), |i, j| f64::from(sample[i][range.start + j]));
            let mut mixture = Mixture::new(em(&data, k, ridge, &mut rng)?);
            let mut scores: Vec<f32> = held_out.iter().map(|x| mixture.score(&x[range.clone()])).collect();
            group_configs.push(GroupConfig {
                name: (*name).to_owned(),
                start: range.start,
                end: range.end,
                components: mixture.components().len(),
                threshold: f64::from(quantile_of(&mut scores, quantile)).max(MIN_GROUP_THRESHOLD),
            });
            mixtures.push(mixture);
        }
        let mut monitor = Self::new(
            MonitorConfig {
                kind: MonitorKind::GaussianMixture,
                ridge,
                quantile,
                threshold: f64::INFINITY,
                groups: group_configs,
                calibration,
            },
            mixtures,
        );
        let mut scores: Vec<f32> = held_out
            .iter()
            .map(|x| monitor.score(&DVector::from_column_slice(x)))
            .collect();
        monitor.config.threshold = f64::from(quantile_of(&mut scores, quantile));
        Ok(monitor)
    }

    pub fn config(&self) -> &MonitorConfig {
        &self.config
    }

    pub fn threshold(&self) -> f64 {
        self.config.threshold
    }

    /// The mixture of each group of [`MonitorConfig::groups`].
    pub fn mixtures(&self) -> &[Mixture] {
        &self.mixtures
    }

    /// s(x) for normalised features `x` (of the policy's width). Allocates nothing.
    pub fn score(&mut self, x: &DVector<f32>) -> f32 {
        let x = x.as_slice();
        self.mixtures
            .iter_mut()
            .zip(&self.config.groups)
            .map(|(mixture, group)| mixture.score(&x[group.start..group.end]) / group.threshold as f32)
            .fold(0.0, f32::max)
    }
}

/// The least τ_g of a group. A group whose held-out states all score about zero (features that
/// never varied in training, such as the paper's fixed box) is scored in units of one ridge σ
/// (0.01 normalised, 3 mm of a position) rather than of a vanishing quantile: a box moved by
/// 3 mm is not a new scene, one moved by 3 cm is.
const MIN_GROUP_THRESHOLD: f64 = 1.0;

/// The `quantile` (nearest rank) of `scores`, sorting them.
fn quantile_of(scores: &mut [f32], quantile: f64) -> f32 {
    scores.sort_by(f32::total_cmp);
    let rank = ((quantile * scores.len() as f64).ceil() as usize).clamp(1, scores.len().max(1)) - 1;
    scores.get(rank).copied().unwrap_or(0.0)
}

/// The most Gaussians a mixture may have.
pub const MAX_COMPONENTS: usize = 32;

fn log_sum_exp(values: impl Iterator<Item = f64> + Clone) -> f64 {
    let top = values.clone().fold(f64::NEG_INFINITY, f64::max);
    top + values.map(|v| (v - top).exp()).sum::<f64>().ln()
}

/// A Gaussian while fitting: weight, mean, whitening L⁻¹ and log det L.
struct Fitting {
    weight: f64,
    mean: DVector<f64>,
    whitening: DMatrix<f64>,
    log_det: f64,
}

impl Fitting {
    /// The Gaussian of the rows of `data` weighted by `r` (summing to `mass`).
    fn of(data: &DMatrix<f64>, r: &[f64], mass: f64, total: f64, ridge: f64) -> Result<Self, MonitorError> {
        let width = data.ncols();
        let mut mean = DVector::<f64>::zeros(width);
        for (i, row) in data.row_iter().enumerate() {
            mean.axpy(r[i] / mass, &row.transpose(), 1.0);
        }
        let weighted = DMatrix::<f64>::from_fn(data.nrows(), width, |i, j| (data[(i, j)] - mean[j]) * r[i].sqrt());
        let mut covariance = weighted.tr_mul(&weighted) / mass;
        for j in 0..width {
            covariance[(j, j)] += ridge;
        }
        let cholesky = nalgebra::Cholesky::new(covariance).ok_or(MonitorError::Singular(ridge))?;
        let l = cholesky.l();
        let log_det = l.diagonal().iter().map(|d| d.ln()).sum();
        let whitening = l
            .solve_lower_triangular(&DMatrix::identity(width, width))
            .ok_or(MonitorError::Singular(ridge))?;
        Ok(Self {
            weight: mass / total,
            mean,
            whitening,
            log_det,
        })
    }

    /// log π − log det L − ½‖L⁻¹(x − m)‖² for every row of `data` (the shared −d/2 log 2π left out).
    fn log_densities(&self, data: &DMatrix<f64>) -> Vec<f64> {
        let mut centred = data.clone();
        for mut row in centred.row_iter_mut() {
            row -= self.mean.transpose();
        }
        let whitened = centred * self.whitening.transpose();
        let offset = self.weight.ln() - self.log_det;
        whitened
            .row_iter()
            .map(|row| offset - 0.5 * row.norm_squared())
            .collect()
    }
}

/// EM for a mixture of `k` Gaussians over the rows of `data`, from k-means++ seeds; components
/// that end up holding fewer than 2d states are dropped.
fn em(data: &DMatrix<f64>, k: usize, ridge: f64, rng: &mut ChaCha8Rng) -> Result<Vec<Component>, MonitorError> {
    let (n, width) = (data.nrows(), data.ncols());
    let k = k.min(MAX_COMPONENTS);
    // k-means++: each seed drawn with probability ∝ its squared distance to the nearest so far.
    let mut seeds = vec![rng.random_range(0..n)];
    let mut nearest: Vec<f64> = vec![f64::INFINITY; n];
    while seeds.len() < k {
        let last = data.row(seeds[seeds.len() - 1]);
        for (i, d) in nearest.iter_mut().enumerate() {
            *d = d.min((data.row(i) - last).norm_squared());
        }
        let total: f64 = nearest.iter().sum();
        if total <= 0.0 {
            break;
        }
        let mut pick = rng.random_range(0.0..total);
        let chosen = nearest.iter().position(|d| {
            pick -= d;
            pick <= 0.0
        });
        seeds.push(chosen.unwrap_or(n - 1));
    }
    // Hard assignment to the nearest seed starts EM.
    let mut responsibilities: Vec<Vec<f64>> = vec![vec![0.0; n]; seeds.len()];
    for (i, row) in data.row_iter().enumerate() {
        let distance = |seed: usize| (row - data.row(seed)).norm_squared();
        let closest = (0..seeds.len())
            .min_by(|a, b| distance(seeds[*a]).total_cmp(&distance(seeds[*b])))
            .unwrap_or(0);
        responsibilities[closest][i] = 1.0;
    }
    let minimum_mass = 2.0 * width as f64;
    let mut gaussians = Vec::new();
    for iteration in 0..=EM_ITERATIONS {
        gaussians.clear();
        for r in &responsibilities {
            let mass: f64 = r.iter().sum();
            if mass >= minimum_mass {
                gaussians.push(Fitting::of(data, r, mass, n as f64, ridge)?);
            }
        }
        if gaussians.is_empty() {
            return Err(MonitorError::TooFewStates(n, width * 2));
        }
        if iteration == EM_ITERATIONS {
            break;
        }
        let densities: Vec<Vec<f64>> = gaussians.iter().map(|g| g.log_densities(data)).collect();
        responsibilities = vec![vec![0.0; n]; gaussians.len()];
        for i in 0..n {
            let total = log_sum_exp(densities.iter().map(|d| d[i]));
            for (r, d) in responsibilities.iter_mut().zip(&densities) {
                r[i] = (d[i] - total).exp();
            }
        }
    }
    Ok(gaussians
        .into_iter()
        .map(|g| Component {
            mean: g.mean.map(|v| v as f32),
            whitening: g.whitening.map(|v| v as f32),
            offset: (g.weight.ln() - g.log_det) as f32,
        })
        .collect())
}
