//! The deployed policy μ(x) of NAF (eq. 35: the greedy action is μ), evaluated without the
//! training framework: an MLP forward pass over the trained weights in f32 with nalgebra, into
//! buffers allocated once, so that a control tick costs a microsecond or two and never
//! allocates. Stored as `policy.safetensors` (the weights, by layer) next to `policy.json`
//! (architecture, normalisation, action limits, provenance), with the policy's
//! out-of-distribution monitor where it has one ([`super::monitor`]).

use super::checkpoint::{Arrays, decode_arrays, encode_arrays};
use super::failure::FailureModel;
use super::features::FeatureLayout;
use super::monitor::{
    Component, MAX_COMPONENTS, MEANS, Mixture, MonitorConfig, OFFSETS, OodMonitor, WHITENING, tensor_name,
};
use super::scene_fit::{TrainedScenes, scene_notice};
use crate::control::Profile;
use crate::scene::Scene;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Why a policy could not be loaded or saved.
#[derive(Debug, thiserror::Error)]
pub enum PolicyError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: not a policy description: {message}")]
    Config { path: String, message: String },
    #[error("{path}: not a safetensors file: {message}")]
    Weights { path: String, message: String },
    #[error("{path}: tensor `{name}` {problem}")]
    Tensor {
        path: String,
        name: String,
        problem: String,
    },
}

/// The file a policy's description is stored in, next to its weights.
pub const POLICY_CONFIG_FILE: &str = "policy.json";
/// The file a policy's weights are stored in.
pub const POLICY_WEIGHTS_FILE: &str = "policy.safetensors";

/// A policy as the contents of its two files (see [`Policy::to_bytes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyBytes {
    pub config: String,
    pub weights: Vec<u8>,
}

/// What `policy.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolicyConfig {
    /// What an arm's policy sees of the state (`paper` when absent: every policy made before
    /// the scene-aware layout; [`Policy::check_arm_features`] checks it fits).
    #[serde(default)]
    pub features: FeatureLayout,
    /// The profile it was trained for (`paper` when absent: every policy made before issue 37).
    /// A `paper` policy commands u = μ(x) (eq. 35); a `teleop` one is a residual policy over
    /// the `direct` tracker, u = u_direct(x) + μ(x): the tracker follows the hand, the policy
    /// learns only the correction that keeps the arm off the obstacles.
    #[serde(default, skip_serializing_if = "is_paper")]
    pub profile: Profile,
    /// Input, hidden and output widths of the μ network, e.g. [18, 128, 128, 6].
    pub layers: Vec<usize>,
    /// Feature normalisation: x_n = (x − mean) / scale.
    pub feature_mean: Vec<f32>,
    pub feature_scale: Vec<f32>,
    /// μ = limit · tanh(output), per action dimension.
    pub action_limit: Vec<f32>,
    /// How the policy was made: command line, seed, episodes, final figures.
    #[serde(default)]
    pub provenance: serde_json::Value,
    /// The out-of-distribution monitor's figures (its tensors are in the weights file). Absent
    /// in policies made before issue 21: `shared-control calibrate` adds one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ood: Option<MonitorConfig>,
    /// The failure predictor and its calibrated threshold (issue 42; small enough to live here
    /// whole). Absent in policies made before it: `shared-control calibrate --failure` adds one,
    /// and the hybrid hands over on the out-of-distribution score meanwhile.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<FailureModel>,
}

fn is_paper(profile: &Profile) -> bool {
    *profile == Profile::Paper
}

impl PolicyConfig {
    /// Raw features normalised, x_n = (x − mean) / scale: what the network (and the monitor)
    /// takes, in training and in deployment alike.
    pub fn normalised<'a>(&'a self, raw: &'a [f32]) -> impl Iterator<Item = f32> + 'a {
        raw.iter()
            .zip(self.feature_mean.iter().zip(&self.feature_scale))
            .map(|(x, (m, s))| (x - m) / s)
    }
}

/// An MLP with tanh-bounded output: hidden layers use ReLU.
#[derive(Debug, Clone)]
pub struct Policy {
    config: PolicyConfig,
    /// (weight [out × in], bias [out]) per layer.
    layers: Vec<(DMatrix<f32>, DVector<f32>)>,
    buffers: Vec<DVector<f32>>,
    /// The normalised features of the last [`Policy::act`].
    input: DVector<f32>,
    monitor: Option<OodMonitor>,
}

impl Policy {
    /// A policy from its configuration and weights (`layers[i]`: weight out × in, bias), without
    /// a monitor (whatever `config.ood` said: [`Policy::with_monitor`] adds one).
    pub fn new(mut config: PolicyConfig, layers: Vec<(DMatrix<f32>, DVector<f32>)>) -> Self {
        let buffers = layers.iter().map(|(w, _)| DVector::zeros(w.nrows())).collect();
        let input = DVector::zeros(config.layers.first().copied().unwrap_or(0));
        config.ood = None;
        Self {
            config,
            layers,
            buffers,
            input,
            monitor: None,
        }
    }

    /// The same policy scored by `monitor` (of the policy's input width), or by none.
    pub fn with_monitor(mut self, monitor: Option<OodMonitor>) -> Self {
        self.config.ood = monitor.as_ref().map(|m| m.config().clone());
        self.monitor = monitor;
        self
    }

    /// The same policy with `failure` as its failure predictor (or none).
    pub fn with_failure(mut self, failure: Option<FailureModel>) -> Self {
        self.config.failure = failure;
        self
    }

    /// Its failure predictor, if it has one.
    pub fn failure(&self) -> Option<&FailureModel> {
        self.config.failure.as_ref()
    }

    /// The same policy with another provenance (how it was made), its monitor kept.
    pub fn with_provenance(mut self, provenance: serde_json::Value) -> Self {
        self.config.provenance = provenance;
        self
    }

    /// The scenes it was trained in, as its provenance records them (`scenes`, and for one
    /// scene `training_scene`).
    pub fn trained_scenes(&self) -> TrainedScenes {
        let provenance = &self.config.provenance;
        if provenance.get("scenes").and_then(|s| s.as_str()) == Some("varied") {
            return TrainedScenes::Varied;
        }
        provenance
            .get("training_scene")
            .and_then(|scene| serde_json::from_value(scene.clone()).ok())
            .map_or(TrainedScenes::Unknown, TrainedScenes::Setup)
    }

    /// Why `scene` is not one this policy was trained in (see [`super::scene_fit`]); `None`
    /// when it is.
    pub fn scene_notice(&self, scene: &Scene) -> Option<String> {
        scene_notice(self.config.features, &self.trained_scenes(), scene)
    }

    pub fn monitor(&self) -> Option<&OodMonitor> {
        self.monitor.as_ref()
    }

    /// The out-of-distribution score s(x) (see [`super::monitor`]) of the features of the last
    /// [`Policy::act`]; `None` for a policy without a monitor.
    pub fn ood_score(&mut self) -> Option<f32> {
        let input = &self.input;
        self.monitor.as_mut().map(|m| m.score(input))
    }

    pub fn config(&self) -> &PolicyConfig {
        &self.config
    }

    /// That the policy was trained for `profile`: a paper policy run as an operator's residual
    /// (or the other way round) would command something it never learnt.
    pub fn check_profile(&self, profile: Profile, origin: &str) -> Result<(), PolicyError> {
        let trained = self.config.profile;
        if trained == profile {
            return Ok(());
        }
        Err(PolicyError::Config {
            path: format!("{origin}/{POLICY_CONFIG_FILE}"),
            message: format!(
                "the policy was trained for the `{trained}` profile, but it is asked to run in the `{profile}` profile: \
                 train one with `shared-control train --profile {profile}`, or run with `--profile {trained}`"
            ),
        })
    }

    /// That the network takes the features its configuration names, as a policy for the arm
    /// must (another environment's policy, e.g. Pendulum's, does not).
    pub fn check_arm_features(&self, origin: &str) -> Result<(), PolicyError> {
        let (layout, inputs) = (self.config.features, self.config.layers[0]);
        if inputs == layout.width() {
            return Ok(());
        }
        Err(PolicyError::Config {
            path: format!("{origin}/{POLICY_CONFIG_FILE}"),
            message: format!(
                "the {layout:?} features are {} numbers; the network takes {inputs}",
                layout.width()
            ),
        })
    }

    /// That the policy can drive an arm whose joints go at most `velocity` (rad/s, the URDF's):
    /// its action limits within them (asking for more, it would be cut by the limiter at every
    /// tick it saturates, and never do what it learnt), and its forward pass finite at every
    /// layer on the inputs it was normalised for (the feature means, and each feature three
    /// scales to either side): weights that overflow there command saturated or NaN actions,
    /// which the limiter would hide.
    pub fn check_deployable(&self, velocity: &[f64], origin: &str) -> Result<(), PolicyError> {
        let refuse = |message: String| PolicyError::Config {
            path: format!("{origin}/{POLICY_CONFIG_FILE}"),
            message,
        };
        for (joint, (&limit, &speed)) in self.config.action_limit.iter().zip(velocity).enumerate() {
            if f64::from(limit) > speed + 1e-6 {
                return Err(refuse(format!(
                    "action_limit[{joint}] = {limit} rad/s is above joint {}'s speed limit of {speed} rad/s in the robot description",
                    joint + 1
                )));
            }
        }
        let mut probe = self.clone();
        let mut action = vec![0.0; self.config.action_limit.len()];
        let mean = &self.config.feature_mean;
        let mut inputs = vec![mean.clone()];
        for (i, scale) in self.config.feature_scale.iter().enumerate() {
            for side in [-3.0, 3.0] {
                let mut x = mean.clone();
                x[i] += side * scale;
                inputs.push(x);
            }
        }
        for x in &inputs {
            probe.act(x, &mut action);
            let layer = probe.buffers.iter().position(|b| b.iter().any(|v| !v.is_finite()));
            if let Some(layer) = layer {
                return Err(refuse(format!(
                    "the network's layer {} overflows (a value that is not finite) on the inputs it was normalised for: its weights cannot be deployed",
                    layer + 1
                )));
            }
        }
        Ok(())
    }

    /// The weights, layer by layer.
    pub fn layers(&self) -> &[(DMatrix<f32>, DVector<f32>)] {
        &self.layers
    }

    /// μ(x) for raw (unnormalised) features; writes the action into `action`.
    pub fn act(&mut self, features: &[f32], action: &mut [f32]) {
        for (input, x) in self.input.iter_mut().zip(self.config.normalised(features)) {
            *input = x;
        }
        let last = self.layers.len() - 1;
        for (k, (w, b)) in self.layers.iter().enumerate() {
            let (before, after) = self.buffers.split_at_mut(k);
            let input = if k == 0 { &self.input } else { &before[k - 1] };
            let out = &mut after[0];
            out.copy_from(b);
            out.gemv(1.0, w, input, 1.0);
            if k < last {
                out.apply(|v| *v = v.max(0.0));
            }
        }
        for (a, (o, limit)) in action
            .iter_mut()
            .zip(self.buffers[last].iter().zip(&self.config.action_limit))
        {
            *a = limit * o.tanh();
        }
    }

    /// The contents of the policy's two files, [`POLICY_CONFIG_FILE`] (pretty JSON) and
    /// [`POLICY_WEIGHTS_FILE`] (safetensors, each layer's weight row-major `[out, in]` as
    /// PyTorch's `nn.Linear` stores it): what [`Policy::from_bytes`] reads back.
    pub fn to_bytes(&self) -> Result<PolicyBytes, PolicyError> {
        let row_major: Vec<Vec<f32>> = self
            .layers
            .iter()
            .map(|(w, _)| w.transpose().iter().copied().collect())
            .collect();
        let mut arrays: Vec<(String, Vec<usize>, &[f32])> = Vec::new();
        for (k, ((w, b), data)) in self.layers.iter().zip(&row_major).enumerate() {
            arrays.push((format!("mu.{k}.weight"), vec![w.nrows(), w.ncols()], data));
            arrays.push((format!("mu.{k}.bias"), vec![b.len()], b.as_slice()));
        }
        // The monitor's mixtures, group by group: means, whitening matrices (row-major), offsets.
        let mut monitor_arrays: Vec<(String, Vec<usize>, Vec<f32>)> = Vec::new();
        if let Some(monitor) = &self.monitor {
            for (group, mixture) in monitor.config().groups.iter().zip(monitor.mixtures()) {
                let (k, width) = (mixture.components().len(), mixture.width());
                let components = mixture.components();
                let means = components.iter().flat_map(|c| c.mean.iter().copied()).collect();
                let whitening = components
                    .iter()
                    .flat_map(|c| c.whitening.transpose().iter().copied().collect::<Vec<_>>())
                    .collect();
                let offsets = components.iter().map(|c| c.offset).collect();
                monitor_arrays.push((tensor_name(&group.name, MEANS), vec![k, width], means));
                monitor_arrays.push((tensor_name(&group.name, WHITENING), vec![k, width, width], whitening));
                monitor_arrays.push((tensor_name(&group.name, OFFSETS), vec![k], offsets));
            }
        }
        arrays.extend(
            monitor_arrays
                .iter()
                .map(|(n, shape, v)| (n.clone(), shape.clone(), v.as_slice())),
        );
        let weights = encode_arrays(&arrays, None).map_err(|message| PolicyError::Weights {
            path: POLICY_WEIGHTS_FILE.to_owned(),
            message,
        })?;
        let config = serde_json::to_string_pretty(&self.config).map_err(|e| PolicyError::Config {
            path: POLICY_CONFIG_FILE.to_owned(),
            message: e.to_string(),
        })?;
        Ok(PolicyBytes {
            config: config + "\n",
            weights,
        })
    }

    /// Parses a policy from the contents of its two files; `origin` names them in errors.
    pub fn from_bytes(config: &[u8], weights: &[u8], origin: &str) -> Result<Self, PolicyError> {
        let config: PolicyConfig = serde_json::from_slice(config).map_err(|e| PolicyError::Config {
            path: format!("{origin}/{POLICY_CONFIG_FILE}"),
            message: e.to_string(),
        })?;
        let path = format!("{origin}/{POLICY_WEIGHTS_FILE}");
        let bad_config = |message: String| PolicyError::Config {
            path: format!("{origin}/{POLICY_CONFIG_FILE}"),
            message,
        };
        let widths = &config.layers;
        if widths.len() < 2 {
            return Err(bad_config("needs at least an input and an output width".into()));
        }
        let (inputs, outputs) = (widths[0], widths[widths.len() - 1]);
        if config.feature_mean.len() != inputs || config.feature_scale.len() != inputs {
            return Err(bad_config(format!("normalisation must have {inputs} entries")));
        }
        if config.action_limit.len() != outputs {
            return Err(bad_config(format!("action_limit must have {outputs} entries")));
        }
        if config.feature_scale.iter().any(|s| !(s.is_finite() && *s > 0.0))
            || config
                .feature_mean
                .iter()
                .chain(&config.action_limit)
                .any(|v| !v.is_finite())
        {
            return Err(bad_config(
                "normalisation and limits must be finite, scales positive".into(),
            ));
        }
        if let Some(failure) = &config.failure {
            failure
                .check()
                .map_err(|problem| bad_config(format!("failure: {problem}")))?;
        }
        let (mut tensors, _) = decode_arrays(weights).map_err(|message| PolicyError::Weights {
            path: path.clone(),
            message,
        })?;
        let mut layers = Vec::new();
        for k in 0..widths.len() - 1 {
            let (n_in, n_out) = (widths[k], widths[k + 1]);
            let weight = take_tensor(&mut tensors, &path, &format!("mu.{k}.weight"), &[n_out, n_in])?;
            let bias = take_tensor(&mut tensors, &path, &format!("mu.{k}.bias"), &[n_out])?;
            layers.push((DMatrix::from_row_slice(n_out, n_in, &weight), DVector::from_vec(bias)));
        }
        let monitor = match config.ood.clone() {
            None => None,
            Some(ood) => {
                if !(ood.threshold.is_finite() && ood.threshold > 0.0) {
                    return Err(bad_config(format!(
                        "ood.threshold must be a positive number, not {}",
                        ood.threshold
                    )));
                }
                let mut mixtures = Vec::new();
                for group in &ood.groups {
                    let (k, width) = (group.components, group.end.saturating_sub(group.start));
                    if !(1..=MAX_COMPONENTS).contains(&k) || group.end > inputs || width == 0 {
                        return Err(bad_config(format!(
                            "ood group `{}` needs 1 to {MAX_COMPONENTS} components over features within 0..{inputs}",
                            group.name
                        )));
                    }
                    if !(group.threshold.is_finite() && group.threshold > 0.0) {
                        return Err(bad_config(format!(
                            "ood group `{}` has no positive threshold",
                            group.name
                        )));
                    }
                    let mut take = |part: &str, shape: &[usize]| {
                        take_tensor(&mut tensors, &path, &tensor_name(&group.name, part), shape)
                    };
                    let means = take(MEANS, &[k, width])?;
                    let whitening = take(WHITENING, &[k, width, width])?;
                    let offsets = take(OFFSETS, &[k])?;
                    let square = width * width;
                    let components = (0..k)
                        .map(|c| Component {
                            mean: DVector::from_column_slice(&means[c * width..(c + 1) * width]),
                            whitening: DMatrix::from_row_slice(width, width, &whitening[c * square..(c + 1) * square]),
                            offset: offsets[c],
                        })
                        .collect();
                    mixtures.push(Mixture::new(components));
                }
                Some(OodMonitor::new(ood, mixtures))
            }
        };
        Ok(Self::new(config, layers).with_monitor(monitor))
    }
}

/// Takes tensor `name` out of `tensors`, checking its shape and values.
fn take_tensor(tensors: &mut Arrays, path: &str, name: &str, shape: &[usize]) -> Result<Vec<f32>, PolicyError> {
    let fail = |problem: String| PolicyError::Tensor {
        path: path.to_owned(),
        name: name.to_owned(),
        problem,
    };
    let (found, values) = tensors.remove(name).ok_or_else(|| fail("is missing".into()))?;
    if found != shape {
        return Err(fail(format!("has shape {found:?}, expected {shape:?}")));
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err(fail("holds a non-finite value".into()));
    }
    Ok(values)
}
