//! The NAF networks and their update, on nalgebra, forward and backward by hand, on both cores.
//!
//! Q(x, u) = V(x) + A(x, u) (31), A = −½(u − μ(x))ᵀ P(x) (u − μ(x)) (34), P = L Lᵀ with L
//! lower-triangular and an exp-positive diagonal, so P is positive definite and
//! argmax_u Q = μ (35). V, μ and L are three separate MLPs (a shared trunk did not learn
//! Pendulum with Table 1's settings in the reference run). μ is bounded by tanh to the action
//! limits. The loss is (32) with the target (33), y = r + γ V′(x′), where V′ is the V of a copy
//! of the networks that follows them slowly (soft update, τ of Table 1); Adam (its usual
//! β = 0.9, 0.999, ε = 10⁻⁵) steps the weights.
//!
//! Why by hand (issue 20): with burn (0.22, CPU backend) an update of these small networks cost
//! 0.79 ms on one core and splitting it over two made it slower (its per-operation overhead and
//! shared autodiff state, not arithmetic, bound it). Here the minibatch is split in two halves
//! whose forward and backward passes are independent, and their gradients are added in a fixed
//! order: the same numbers one after the other or at once, under any load. Whether at once is
//! the driver's to say ([`Split`]: control/ starts no threads); `train` runs them on two cores.

use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::checkpoint::{CheckpointError, StoredParam, decode_arrays, encode_arrays};
use super::replay::Batch;

/// The checkpoint part the networks are stored in.
pub const NETWORKS_PART: &str = "networks.safetensors";
/// The checkpoint part Adam's state is stored in.
pub const OPTIMIZER_PART: &str = "optimizer.safetensors";

/// Adam's constants (the common defaults).
const BETA1: f32 = 0.9;
const BETA2: f32 = 0.999;
const EPSILON: f32 = 1e-5;

/// The range the diagonal of L is exponentiated over (beyond it, exp(·) is held: no overflow).
const DIAGONAL_LOG_RANGE: (f32, f32) = (-8.0, 4.0);

/// One fully connected layer: weight (out × in), bias.
#[derive(Debug, Clone, PartialEq)]
struct Layer {
    w: DMatrix<f32>,
    b: DVector<f32>,
}

/// A fully connected network with ReLU between layers.
#[derive(Debug, Clone, PartialEq)]
struct Mlp {
    layers: Vec<Layer>,
}

/// The activations of a forward pass over a batch (one column per sample): the input of each
/// layer, and the output.
struct Pass {
    inputs: Vec<DMatrix<f32>>,
    output: DMatrix<f32>,
}

impl Mlp {
    /// Widths from input to output, e.g. [18, 64, 64, 6]; weights and biases uniform in
    /// ±1/√fan-in (the usual initialisation of a linear layer).
    fn new(widths: &[usize], rng: &mut ChaCha8Rng) -> Self {
        let layers = widths
            .windows(2)
            .map(|w| {
                let bound = 1.0 / (w[0] as f32).sqrt();
                Layer {
                    w: DMatrix::from_fn(w[1], w[0], |_, _| rng.random_range(-bound..bound)),
                    b: DVector::from_fn(w[1], |_, _| rng.random_range(-bound..bound)),
                }
            })
            .collect();
        Self { layers }
    }

    fn forward(&self, x: DMatrix<f32>) -> Pass {
        let last = self.layers.len() - 1;
        let mut inputs = Vec::with_capacity(self.layers.len());
        let mut h = x;
        for (k, layer) in self.layers.iter().enumerate() {
            let mut z = &layer.w * &h;
            for mut column in z.column_iter_mut() {
                column += &layer.b;
            }
            if k < last {
                z.apply(|v| *v = v.max(0.0));
            }
            inputs.push(h);
            h = z;
        }
        Pass { inputs, output: h }
    }

    /// Adds the gradient of Σ (d_output ⊙ output) to `grads`, from a pass's activations.
    fn backward(&self, pass: &Pass, mut d_output: DMatrix<f32>, grads: &mut Mlp) {
        for k in (0..self.layers.len()).rev() {
            let input = &pass.inputs[k];
            grads.layers[k].w.gemm(1.0, &d_output, &input.transpose(), 1.0);
            grads.layers[k].b += d_output.column_sum();
            if k == 0 {
                break;
            }
            let mut d_input = self.layers[k].w.transpose() * &d_output;
            // The input of layer k is the ReLU of layer k − 1: no gradient where it was cut.
            d_input.zip_apply(input, |d, h| {
                if h <= 0.0 {
                    *d = 0.0;
                }
            });
            d_output = d_input;
        }
    }

    fn zeros_like(&self) -> Self {
        Self {
            layers: self
                .layers
                .iter()
                .map(|l| Layer {
                    w: DMatrix::zeros(l.w.nrows(), l.w.ncols()),
                    b: DVector::zeros(l.b.len()),
                })
                .collect(),
        }
    }

    fn add(&mut self, other: &Mlp) {
        for (a, b) in self.layers.iter_mut().zip(&other.layers) {
            a.w += &b.w;
            a.b += &b.b;
        }
    }

    /// θ ← τ θ_source + (1 − τ) θ, layer by layer (the target network's soft update).
    fn follow(&mut self, source: &Mlp, tau: f32) {
        for (target, online) in self.layers.iter_mut().zip(&source.layers) {
            target.w.zip_apply(&online.w, |t, o| *t = (1.0 - tau) * *t + tau * o);
            target.b.zip_apply(&online.b, |t, o| *t = (1.0 - tau) * *t + tau * o);
        }
    }

    /// Every weight and bias, in a fixed order (for checkpoints, Adam and tests).
    fn tensors(&self) -> impl Iterator<Item = &[f32]> {
        self.layers.iter().flat_map(|l| [l.w.as_slice(), l.b.as_slice()])
    }

    fn tensors_mut(&mut self) -> impl Iterator<Item = &mut [f32]> {
        self.layers
            .iter_mut()
            .flat_map(|l| [l.w.as_mut_slice(), l.b.as_mut_slice()])
    }

    /// Every parameter for checkpoints: `{prefix}.{k}.weight` as [in, out] row-major (the
    /// layout of the checkpoints made with burn), `{prefix}.{k}.bias`.
    fn parameters(&self, prefix: &str, ids: &mut u64) -> Vec<StoredParam> {
        let mut out = Vec::new();
        for (k, layer) in self.layers.iter().enumerate() {
            let mut next_id = || {
                *ids += 1;
                *ids
            };
            out.push(StoredParam {
                name: format!("{prefix}.{k}.weight"),
                id: next_id(),
                shape: vec![layer.w.ncols(), layer.w.nrows()],
                // Column-major (out × in) is row-major (in × out).
                values: layer.w.as_slice().to_vec(),
            });
            out.push(StoredParam {
                name: format!("{prefix}.{k}.bias"),
                id: next_id(),
                shape: vec![layer.b.len()],
                values: layer.b.as_slice().to_vec(),
            });
        }
        out
    }

    /// Puts checkpointed parameters back; the name of the first one missing or of another
    /// shape otherwise.
    fn restore(&mut self, prefix: &str, stored: &[StoredParam]) -> Result<(), String> {
        let find = |name: String, shape: &[usize]| {
            stored
                .iter()
                .find(|p| p.name == name && p.shape == shape && p.values.len() == shape.iter().product::<usize>())
                .ok_or(name)
        };
        for (k, layer) in self.layers.iter_mut().enumerate() {
            let w = find(format!("{prefix}.{k}.weight"), &[layer.w.ncols(), layer.w.nrows()])?;
            layer.w.as_mut_slice().copy_from_slice(&w.values);
            let b = find(format!("{prefix}.{k}.bias"), &[layer.b.len()])?;
            layer.b.as_mut_slice().copy_from_slice(&b.values);
        }
        Ok(())
    }

    /// The weights (out × in) and biases, for the deployed forward pass.
    fn export(&self) -> Vec<(DMatrix<f32>, DVector<f32>)> {
        self.layers.iter().map(|l| (l.w.clone(), l.b.clone())).collect()
    }
}

/// V, μ and L: three separate MLPs.
#[derive(Debug, Clone, PartialEq)]
struct NafNetworks {
    v: Mlp,
    mu: Mlp,
    l: Mlp,
}

impl NafNetworks {
    fn zeros_like(&self) -> Self {
        Self {
            v: self.v.zeros_like(),
            mu: self.mu.zeros_like(),
            l: self.l.zeros_like(),
        }
    }

    fn add(&mut self, other: &Self) {
        self.v.add(&other.v);
        self.mu.add(&other.mu);
        self.l.add(&other.l);
    }

    fn tensors(&self) -> impl Iterator<Item = &[f32]> {
        self.v.tensors().chain(self.mu.tensors()).chain(self.l.tensors())
    }

    fn tensors_mut(&mut self) -> impl Iterator<Item = &mut [f32]> {
        self.v
            .tensors_mut()
            .chain(self.mu.tensors_mut())
            .chain(self.l.tensors_mut())
    }
}

/// One half of a minibatch's loss and gradient (see [`Split`]).
pub struct HalfGradient {
    loss: f64,
    grads: NafNetworks,
}

/// How the two halves of a minibatch are computed: one after the other ([`Sequential`]), or at
/// once on two cores (the training driver's). Either gives the same numbers.
pub trait Split: Send + Sync {
    fn both(
        &self,
        first: &(dyn Fn() -> HalfGradient + Sync),
        second: &(dyn Fn() -> HalfGradient + Sync),
    ) -> (HalfGradient, HalfGradient);
}

/// The halves one after the other, on the caller's thread.
#[derive(Debug, Clone, Copy, Default)]
pub struct Sequential;

impl Split for Sequential {
    fn both(
        &self,
        first: &(dyn Fn() -> HalfGradient + Sync),
        second: &(dyn Fn() -> HalfGradient + Sync),
    ) -> (HalfGradient, HalfGradient) {
        (first(), second())
    }
}

/// Hyperparameters of the update (Table 1 where it gives them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateParams {
    pub gamma: f32,
    pub tau: f32,
    pub learning_rate: f64,
}

/// Adam's moments, shaped like the networks, and its step count.
#[derive(Debug, Clone, PartialEq)]
struct Adam {
    m: NafNetworks,
    v: NafNetworks,
    steps: u64,
}

/// The learner: online networks, target V′, optimiser.
#[derive(Clone)]
pub struct NafLearner {
    split: std::sync::Arc<dyn Split>,
    nets: NafNetworks,
    /// V′, the target network of V for y (33).
    target_v: Mlp,
    adam: Adam,
    params: UpdateParams,
    observation_dim: usize,
    action_limit: Vec<f32>,
}

/// What the forward pass of Q over (part of) a batch leaves for the backward pass.
struct QPass {
    v: Pass,
    mu: Pass,
    l: Pass,
    /// Per sample (columns): μ, δ = u − μ, the entries of L (exponentiated on the diagonal), z = Lᵀδ.
    mu_values: DMatrix<f32>,
    delta: DMatrix<f32>,
    entries: DMatrix<f32>,
    z: DMatrix<f32>,
    /// Q per sample.
    q: DVector<f32>,
}

impl NafLearner {
    /// A learner with `hidden`-wide networks for `observation_dim` inputs and actions bounded by
    /// `action_limit`, initialised from `seed`.
    pub fn new(observation_dim: usize, action_limit: &[f32], hidden: usize, params: UpdateParams, seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6e61_665f_6e65_7473);
        let a = action_limit.len();
        let widths = |out: usize| [observation_dim, hidden, hidden, out];
        let nets = NafNetworks {
            v: Mlp::new(&widths(1), &mut rng),
            mu: Mlp::new(&widths(a), &mut rng),
            l: Mlp::new(&widths(a * (a + 1) / 2), &mut rng),
        };
        Self {
            split: std::sync::Arc::new(Sequential),
            target_v: nets.v.clone(),
            adam: Adam {
                m: nets.zeros_like(),
                v: nets.zeros_like(),
                steps: 0,
            },
            nets,
            params,
            observation_dim,
            action_limit: action_limit.to_vec(),
        }
    }

    /// The same learner computing the halves of each minibatch as `split` does.
    pub fn with_split(self, split: std::sync::Arc<dyn Split>) -> Self {
        Self { split, ..self }
    }

    fn action_dim(&self) -> usize {
        self.action_limit.len()
    }

    /// Row-major `values` (one sample per row of `width`) as columns.
    fn columns(values: &[f32], width: usize) -> DMatrix<f32> {
        DMatrix::from_column_slice(width, values.len() / width.max(1), values)
    }

    /// Q(x, u) (31), (34) for a batch of columns, keeping what the backward pass needs.
    fn q_pass(&self, x: DMatrix<f32>, u: &DMatrix<f32>) -> QPass {
        let a = self.action_dim();
        let v = self.nets.v.forward(x.clone());
        let mu = self.nets.mu.forward(x.clone());
        let l = self.nets.l.forward(x);
        let rows = u.ncols();
        let mut mu_values = DMatrix::zeros(a, rows);
        let mut delta = DMatrix::zeros(a, rows);
        let mut entries = l.output.clone();
        let mut z = DMatrix::zeros(a, rows);
        let mut q = DVector::zeros(rows);
        for s in 0..rows {
            for i in 0..a {
                mu_values[(i, s)] = self.action_limit[i] * mu.output[(i, s)].tanh();
                delta[(i, s)] = u[(i, s)] - mu_values[(i, s)];
            }
            // L's entries row by row (i, j ≤ i); the diagonal exponentiated.
            let mut t = 0;
            for i in 0..a {
                for j in 0..=i {
                    if i == j {
                        let raw = entries[(t, s)].clamp(DIAGONAL_LOG_RANGE.0, DIAGONAL_LOG_RANGE.1);
                        entries[(t, s)] = raw.exp();
                    }
                    // z_j = Σ_i L_ij δ_i
                    z[(j, s)] += entries[(t, s)] * delta[(i, s)];
                    t += 1;
                }
            }
            let advantage = -0.5 * z.column(s).norm_squared();
            q[s] = v.output[(0, s)] + advantage;
        }
        QPass {
            v,
            mu,
            l,
            mu_values,
            delta,
            entries,
            z,
            q,
        }
    }

    /// Adds to `grads` the gradient of Σ_s w_s Q(x_s, u_s) (w: one weight per sample).
    fn q_backward(&self, pass: &QPass, weights: &DVector<f32>, grads: &mut NafNetworks) {
        let a = self.action_dim();
        let rows = weights.len();
        let d_v = DMatrix::from_row_slice(1, rows, weights.as_slice());
        let mut d_mu = DMatrix::<f32>::zeros(a, rows);
        let mut d_l = DMatrix::zeros(pass.entries.nrows(), rows);
        // A = −½‖z‖²: dA/dz_j = −z_j, weighted per sample.
        let mut d_z = -&pass.z;
        for (mut column, w) in d_z.column_iter_mut().zip(weights.iter()) {
            column *= *w;
        }
        let mut d_delta = DMatrix::<f32>::zeros(a, rows);
        for s in 0..rows {
            let mut t = 0;
            for i in 0..a {
                for j in 0..=i {
                    let entry = pass.entries[(t, s)];
                    let mut d_entry = d_z[(j, s)] * pass.delta[(i, s)];
                    d_delta[(i, s)] += entry * d_z[(j, s)];
                    if i == j {
                        // d exp(clamp(raw)) / d raw: the exponential inside the range, 0 outside.
                        let raw = pass.l.output[(t, s)];
                        d_entry = if (DIAGONAL_LOG_RANGE.0..=DIAGONAL_LOG_RANGE.1).contains(&raw) {
                            d_entry * entry
                        } else {
                            0.0
                        };
                    }
                    d_l[(t, s)] = d_entry;
                    t += 1;
                }
            }
        }
        // δ = u − μ, μ = limit · tanh(raw).
        for ((i, s), d) in (0..rows).flat_map(|s| (0..a).map(move |i| (i, s))).zip(d_mu.iter_mut()) {
            let limit = self.action_limit[i];
            let tanh = pass.mu_values[(i, s)] / limit;
            *d = -d_delta[(i, s)] * limit * (1.0 - tanh * tanh);
        }
        self.nets.v.backward(&pass.v, d_v, &mut grads.v);
        self.nets.mu.backward(&pass.mu, d_mu, &mut grads.mu);
        self.nets.l.backward(&pass.l, d_l, &mut grads.l);
    }

    /// The loss (32) summed (not averaged) over the samples `range` of `batch`, and its
    /// gradient, each sample weighted 1/`rows` (the whole minibatch's size).
    fn half(&self, batch: &Batch, range: std::ops::Range<usize>, rows: usize) -> HalfGradient {
        let (d, a) = (self.observation_dim, self.action_dim());
        let x = Self::columns(&batch.observations[range.start * d..range.end * d], d);
        let u = Self::columns(&batch.actions[range.start * a..range.end * a], a);
        let x_next = Self::columns(&batch.next_observations[range.start * d..range.end * d], d);
        let v_next = self.target_v.forward(x_next).output;
        let pass = self.q_pass(x, &u);
        let mut loss = 0.0f64;
        let weights = DVector::from_fn(range.len(), |s, _| {
            let y = batch.rewards[range.start + s] + self.params.gamma * v_next[(0, s)];
            let residual = pass.q[s] - y;
            loss += f64::from(residual * residual);
            2.0 * residual / rows as f32
        });
        let mut grads = self.nets.zeros_like();
        self.q_backward(&pass, &weights, &mut grads);
        HalfGradient { loss, grads }
    }

    /// The loss (32) of a minibatch (observations already normalised) and its gradient, the
    /// two halves of the batch as the learner's [`Split`] computes them.
    fn loss_and_gradient(&self, batch: &Batch) -> (f32, NafNetworks) {
        let rows = batch.rewards.len();
        let middle = rows / 2;
        let (mut first, second) = self.split.both(&|| self.half(batch, 0..middle, rows), &|| {
            self.half(batch, middle..rows, rows)
        });
        first.grads.add(&second.grads);
        (((first.loss + second.loss) / rows.max(1) as f64) as f32, first.grads)
    }

    /// One gradient step on a minibatch (observations already normalised); returns the loss.
    pub fn update(&mut self, batch: &Batch) -> f32 {
        let (loss, grads) = self.loss_and_gradient(batch);
        let adam = &mut self.adam;
        adam.steps += 1;
        let t = adam.steps as i32;
        // PyTorch's Adam: θ −= (lr / c1) · m / (√v / √c2 + ε), c_i = 1 − β_iᵗ. Written over
        // zipped slices so that the loop has no bounds checks and vectorises (it was a third of
        // an update as indexed loops).
        let step = self.params.learning_rate as f32 / (1.0 - BETA1.powi(t));
        let root_correct2 = (1.0 - BETA2.powi(t)).sqrt();
        let moments = adam.m.tensors_mut().zip(adam.v.tensors_mut());
        for ((theta, g), (m, v)) in self.nets.tensors_mut().zip(grads.tensors()).zip(moments) {
            for (((theta, g), m), v) in theta.iter_mut().zip(g).zip(m.iter_mut()).zip(v.iter_mut()) {
                *m = BETA1 * *m + (1.0 - BETA1) * g;
                *v = BETA2 * *v + (1.0 - BETA2) * g * g;
                *theta -= step * *m / (v.sqrt() / root_correct2 + EPSILON);
            }
        }
        self.target_v.follow(&self.nets.v, self.params.tau);
        loss
    }

    /// The networks ([`NETWORKS_PART`], safetensors).
    pub fn networks_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let mut ids = 0;
        let mut params = self.nets.v.parameters("v", &mut ids);
        params.extend(self.nets.mu.parameters("mu", &mut ids));
        params.extend(self.nets.l.parameters("l", &mut ids));
        params.extend(self.target_v.parameters("target_v", &mut ids));
        super::checkpoint::encode_params(&params).map_err(|e| CheckpointError::new(NETWORKS_PART, e))
    }

    /// Adam's state ([`OPTIMIZER_PART`], safetensors): each moment as `m.{name}` and `v.{name}`,
    /// the step count in the metadata.
    pub fn optimizer_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let mut ids = 0;
        let mut arrays: Vec<(String, Vec<usize>, &[f32])> = Vec::new();
        let names: Vec<StoredParam> = [("v", &self.nets.v), ("mu", &self.nets.mu), ("l", &self.nets.l)]
            .iter()
            .flat_map(|(prefix, net)| net.parameters(prefix, &mut ids))
            .collect();
        for (moment, tensors) in [("m", self.adam.m.tensors()), ("v", self.adam.v.tensors())]
            .into_iter()
            .map(|(m, t)| (m, t.collect::<Vec<_>>()))
        {
            for (param, values) in names.iter().zip(tensors) {
                arrays.push((format!("{moment}.{}", param.name), vec![values.len()], values));
            }
        }
        let metadata = [("steps".to_owned(), self.adam.steps.to_string())]
            .into_iter()
            .collect();
        encode_arrays(&arrays, Some(metadata)).map_err(|e| CheckpointError::new(OPTIMIZER_PART, e))
    }

    /// Puts what [`NafLearner::networks_bytes`] and [`NafLearner::optimizer_bytes`] made into
    /// this (same-architecture) learner.
    pub fn restore(&mut self, networks: &[u8], optimizer: &[u8]) -> Result<(), CheckpointError> {
        let params = super::checkpoint::decode_params(networks).map_err(|e| CheckpointError::new(NETWORKS_PART, e))?;
        let missing = |name: String| {
            CheckpointError::new(
                NETWORKS_PART,
                format!("parameter `{name}` is missing or has another shape"),
            )
        };
        self.nets.v.restore("v", &params).map_err(missing)?;
        self.nets.mu.restore("mu", &params).map_err(missing)?;
        self.nets.l.restore("l", &params).map_err(missing)?;
        self.target_v.restore("target_v", &params).map_err(missing)?;

        let fail = |message: String| CheckpointError::new(OPTIMIZER_PART, message);
        let (mut arrays, metadata) = decode_arrays(optimizer).map_err(fail)?;
        let steps = metadata.get("steps").and_then(|s| s.parse().ok()).ok_or_else(|| {
            fail("no step count (a checkpoint made before issue 20's update cannot be resumed)".into())
        })?;
        let mut ids = 0;
        let names: Vec<String> = [("v", &self.nets.v), ("mu", &self.nets.mu), ("l", &self.nets.l)]
            .iter()
            .flat_map(|(prefix, net)| net.parameters(prefix, &mut ids))
            .map(|p| p.name)
            .collect();
        for (moment, target) in [("m", &mut self.adam.m), ("v", &mut self.adam.v)] {
            for (name, values) in names.iter().zip(target.tensors_mut()) {
                let key = format!("{moment}.{name}");
                match arrays.remove(&key) {
                    Some((_, stored)) if stored.len() == values.len() => values.copy_from_slice(&stored),
                    _ => return Err(fail(format!("`{key}` is missing or has another shape"))),
                }
            }
        }
        self.adam.steps = steps;
        Ok(())
    }

    /// The μ network's weights, for [`super::Policy`].
    pub fn export_mu(&self) -> Vec<(DMatrix<f32>, DVector<f32>)> {
        self.nets.mu.export()
    }

    /// μ(x) and V(x) for normalised observations (checks of the deployed pass).
    pub fn evaluate(&self, observations: &[f32]) -> (Vec<f32>, Vec<f32>) {
        let x = Self::columns(observations, self.observation_dim);
        let u = DMatrix::zeros(self.action_dim(), x.ncols());
        let pass = self.q_pass(x, &u);
        (pass.mu_values.as_slice().to_vec(), pass.v.output.as_slice().to_vec())
    }

    /// Q(x, u), for tests of the parametrisation.
    pub fn q_values(&self, observations: &[f32], actions: &[f32]) -> Vec<f32> {
        let x = Self::columns(observations, self.observation_dim);
        let u = Self::columns(actions, self.action_dim());
        self.q_pass(x, &u).q.as_slice().to_vec()
    }

    /// The loss (32) of a minibatch and its gradient, every parameter in one vector (V's, μ's,
    /// L's layers in order, each weight column-major then its bias): for the gradient check.
    pub fn loss_and_flat_gradient(&self, batch: &Batch) -> (f32, Vec<f32>) {
        let (loss, grads) = self.loss_and_gradient(batch);
        (loss, grads.tensors().flatten().copied().collect())
    }

    /// The parameters in the order of [`NafLearner::loss_and_flat_gradient`].
    pub fn flat_parameters(&self) -> Vec<f32> {
        self.nets.tensors().flatten().copied().collect()
    }

    /// Sets the parameters from [`NafLearner::flat_parameters`]' order.
    pub fn set_flat_parameters(&mut self, values: &[f32]) {
        let mut values = values.iter();
        for tensor in self.nets.tensors_mut() {
            for (slot, v) in tensor.iter_mut().zip(&mut values) {
                *slot = *v;
            }
        }
    }
}
