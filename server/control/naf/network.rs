//! The NAF networks and their update, in burn (autodiff on the CPU "flex" backend).
//!
//! Q(x, u) = V(x) + A(x, u) (31), A = −½(u − μ(x))ᵀ P(x) (u − μ(x)) (34), P = L Lᵀ with L
//! lower-triangular and an exp-positive diagonal, so P is positive definite and
//! argmax_u Q = μ (35). V, μ and L are three separate MLPs (a shared trunk did not learn
//! Pendulum with Table 1's settings in the reference run). μ is bounded by tanh to the action
//! limits. The loss is (32) with the target (33), y = r + γ V′(x′), where V′ is the V of a copy
//! of the networks that follows them slowly (soft update, τ of Table 1).

use burn::module::{Module, Param, ParamId};
use burn::nn::{Linear, LinearConfig};
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::activation::relu;
use burn::tensor::{Bytes, Device, Tensor, TensorData};
use nalgebra::{DMatrix, DVector};

use super::checkpoint::{CheckpointError, StoredParam};

/// The checkpoint part the networks are stored in.
pub const NETWORKS_PART: &str = "networks.safetensors";
/// The checkpoint part Adam's state is stored in.
pub const OPTIMIZER_PART: &str = "optimizer.bpk";
use super::replay::Batch;

/// A fully connected network with ReLU between layers.
#[derive(Module, Debug)]
pub struct Mlp {
    layers: Vec<Linear>,
}

impl Mlp {
    /// Widths from input to output, e.g. [18, 128, 128, 6].
    fn new(widths: &[usize], device: &Device) -> Self {
        Self {
            layers: widths
                .windows(2)
                .map(|w| LinearConfig::new(w[0], w[1]).init(device))
                .collect(),
        }
    }

    fn forward(&self, mut x: Tensor<2>) -> Tensor<2> {
        let last = self.layers.len() - 1;
        for (k, layer) in self.layers.iter().enumerate() {
            x = layer.forward(x);
            if k < last {
                x = relu(x);
            }
        }
        x
    }

    /// θ ← τ θ_source + (1 − τ) θ, layer by layer (the target network's soft update).
    fn follow(&mut self, source: &Mlp, tau: f32) {
        for (target, online) in self.layers.iter_mut().zip(&source.layers) {
            let w = (target.weight.val().mul_scalar(1.0 - tau) + online.weight.val().mul_scalar(tau)).detach();
            target.weight = Param::from_tensor(w);
            if let (Some(tb), Some(ob)) = (&target.bias, &online.bias) {
                let b = (tb.val().mul_scalar(1.0 - tau) + ob.val().mul_scalar(tau)).detach();
                target.bias = Some(Param::from_tensor(b));
            }
        }
    }

    /// Every parameter as (name suffix, id, shape, values), for checkpoints.
    fn parameters(&self, prefix: &str) -> Vec<StoredParam> {
        let mut out = Vec::new();
        for (k, layer) in self.layers.iter().enumerate() {
            let w = layer.weight.val();
            out.push(StoredParam {
                name: format!("{prefix}.{k}.weight"),
                id: layer.weight.id.val(),
                shape: w.dims().to_vec(),
                values: w.into_data().try_to_vec().unwrap_or_default(),
            });
            if let Some(b) = &layer.bias {
                let v = b.val();
                out.push(StoredParam {
                    name: format!("{prefix}.{k}.bias"),
                    id: b.id.val(),
                    shape: v.dims().to_vec(),
                    values: v.into_data().try_to_vec().unwrap_or_default(),
                });
            }
        }
        out
    }

    /// Puts checkpointed parameters back, with their ids (which the optimiser's state is keyed
    /// by). Returns the name of the first parameter missing or of the wrong shape.
    fn restore(&mut self, prefix: &str, stored: &[StoredParam], device: &Device) -> Result<(), String> {
        let find = |name: String, shape: &[usize]| {
            stored
                .iter()
                .find(|p| p.name == name && p.shape == shape && p.values.len() == shape.iter().product::<usize>())
                .ok_or(name)
        };
        for (k, layer) in self.layers.iter_mut().enumerate() {
            let dims = layer.weight.val().dims();
            let w = find(format!("{prefix}.{k}.weight"), &dims)?;
            let tensor = Tensor::<2>::from_data(TensorData::new(w.values.clone(), dims), device).require_grad();
            layer.weight = Param::initialized(ParamId::from(w.id), tensor);
            if let Some(bias) = &layer.bias {
                let dims = bias.val().dims();
                let b = find(format!("{prefix}.{k}.bias"), &dims)?;
                let tensor = Tensor::<1>::from_data(TensorData::new(b.values.clone(), dims), device).require_grad();
                layer.bias = Some(Param::initialized(ParamId::from(b.id), tensor));
            }
        }
        Ok(())
    }

    /// The weights as nalgebra matrices (out × in) and biases, for the deployed forward pass.
    fn export(&self) -> Vec<(DMatrix<f32>, DVector<f32>)> {
        self.layers
            .iter()
            .map(|layer| {
                let [n_in, n_out] = layer.weight.val().dims();
                let w: Vec<f32> = layer.weight.val().into_data().try_to_vec().unwrap_or_default();
                let b: Vec<f32> = layer
                    .bias
                    .as_ref()
                    .and_then(|b| b.val().into_data().try_to_vec().ok())
                    .unwrap_or_else(|| vec![0.0; n_out]);
                (
                    DMatrix::from_row_slice(n_in, n_out, &w).transpose(),
                    DVector::from_vec(b),
                )
            })
            .collect()
    }
}

/// V, μ and L: three separate MLPs.
#[derive(Module, Debug)]
pub struct NafNetworks {
    v: Mlp,
    mu: Mlp,
    l: Mlp,
}

/// Hyperparameters of the update (Table 1 where it gives them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateParams {
    pub gamma: f32,
    pub tau: f32,
    pub learning_rate: f64,
}

/// The learner: online networks, target V′, optimiser.
pub struct NafLearner {
    device: Device,
    nets: NafNetworks,
    /// V′, the target network of V for y (33).
    target_v: Mlp,
    optimizer: ModuleOptimizer,
    params: UpdateParams,
    observation_dim: usize,
    action_dim: usize,
    /// [1, A]: μ = limit · tanh(·).
    action_limit: Tensor<2>,
    /// [T, A·A]: places the T = A(A+1)/2 outputs of L into a row-major A × A matrix.
    placement: Tensor<2>,
    /// [1, T]: 1 where an output is on L's diagonal.
    diagonal: Tensor<2>,
}

impl NafLearner {
    /// A learner with `hidden`-wide networks for `observation_dim` inputs and actions bounded by
    /// `action_limit`.
    pub fn new(observation_dim: usize, action_limit: &[f32], hidden: usize, params: UpdateParams, seed: u64) -> Self {
        let device = Device::flex().autodiff();
        device.seed(seed);
        let a = action_limit.len();
        let entries = a * (a + 1) / 2;
        let widths = |out: usize| [observation_dim, hidden, hidden, out];
        let nets = NafNetworks {
            v: Mlp::new(&widths(1), &device),
            mu: Mlp::new(&widths(a), &device),
            l: Mlp::new(&widths(entries), &device),
        };
        let mut placement = vec![0.0f32; entries * a * a];
        let mut diagonal = vec![0.0f32; entries];
        let mut t = 0;
        for i in 0..a {
            for j in 0..=i {
                placement[t * a * a + i * a + j] = 1.0;
                if i == j {
                    diagonal[t] = 1.0;
                }
                t += 1;
            }
        }
        Self {
            target_v: nets.v.clone(),
            optimizer: AdamConfig::new().init(),
            action_limit: Tensor::from_data(TensorData::new(action_limit.to_vec(), [1, a]), &device),
            placement: Tensor::from_data(TensorData::new(placement, [entries, a * a]), &device),
            diagonal: Tensor::from_data(TensorData::new(diagonal, [1, entries]), &device),
            nets,
            params,
            observation_dim,
            action_dim: a,
            device,
        }
    }

    fn tensor(&self, values: &[f32], columns: usize) -> Tensor<2> {
        Tensor::from_data(
            TensorData::new(values.to_vec(), [values.len() / columns, columns]),
            &self.device,
        )
    }

    /// Q(x, u) (31), (34), V(x) and μ(x) for a batch.
    fn q(&self, x: Tensor<2>, u: Tensor<2>) -> (Tensor<2>, Tensor<2>, Tensor<2>) {
        let b = x.dims()[0];
        let a = self.action_dim;
        let v = self.nets.v.forward(x.clone());
        let mu = self.nets.mu.forward(x.clone()).tanh() * self.action_limit.clone();
        let raw = self.nets.l.forward(x);
        // exp on the diagonal (clamped, so that exp cannot overflow), as-is below it.
        let diag = self.diagonal.clone();
        let entries = raw.clone() * diag.clone().neg().add_scalar(1.0) + raw.clamp(-8.0, 4.0).exp() * diag;
        let l = entries.matmul(self.placement.clone()).reshape([b, a, a]);
        // (u − μ)ᵀ L Lᵀ (u − μ) = ‖Lᵀ (u − μ)‖², (Lᵀδ)_j = Σ_i L_ij δ_i: a broadcast product
        // summed over i (cheaper here than B tiny matmuls).
        let delta = (u - mu.clone()).reshape([b, a, 1]);
        let z = (l * delta).sum_dim(1).reshape([b, a]);
        (v.clone() - z.powi_scalar(2).sum_dim(1).mul_scalar(0.5), v, mu)
    }

    /// One gradient step on a minibatch (observations already normalised); returns the loss.
    pub fn update(&mut self, batch: &Batch) -> f32 {
        let (d, a) = (self.observation_dim, self.action_dim);
        let x = self.tensor(&batch.observations, d);
        let u = self.tensor(&batch.actions, a);
        let r = self.tensor(&batch.rewards, 1);
        let x_next = self.tensor(&batch.next_observations, d);
        let v_next = self.target_v.forward(x_next);
        let y = (r + v_next.mul_scalar(self.params.gamma)).detach();
        let loss = (self.q(x, u).0 - y).powi_scalar(2).mean();
        let value: f32 = loss
            .clone()
            .into_data()
            .try_to_vec()
            .ok()
            .and_then(|v: Vec<f32>| v.first().copied())
            .unwrap_or(f32::NAN);
        let grads = GradientsParams::from_grads(loss.backward(), &self.nets);
        self.nets = self.optimizer.step(self.params.learning_rate, self.nets.clone(), grads);
        self.target_v.follow(&self.nets.v, self.params.tau);
        value
    }

    /// The networks with their parameter ids (safetensors bytes: [`NETWORKS_PART`]).
    pub fn networks_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let mut params = self.nets.v.parameters("v");
        params.extend(self.nets.mu.parameters("mu"));
        params.extend(self.nets.l.parameters("l"));
        params.extend(self.target_v.parameters("target_v"));
        super::checkpoint::encode_params(&params).map_err(|e| CheckpointError::new(NETWORKS_PART, e))
    }

    /// Adam's state (burnpack bytes: [`OPTIMIZER_PART`]).
    pub fn optimizer_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let bytes = self
            .optimizer
            .into_bytes()
            .map_err(|e| CheckpointError::new(OPTIMIZER_PART, e))?;
        Ok(bytes.to_vec())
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
        self.nets.v.restore("v", &params, &self.device).map_err(missing)?;
        self.nets.mu.restore("mu", &params, &self.device).map_err(missing)?;
        self.nets.l.restore("l", &params, &self.device).map_err(missing)?;
        self.target_v
            .restore("target_v", &params, &self.device)
            .map_err(missing)?;
        self.optimizer = AdamConfig::new()
            .init()
            .from_bytes(Bytes::from_bytes_vec(optimizer.to_vec()))
            .map_err(|e| CheckpointError::new(OPTIMIZER_PART, e))?;
        Ok(())
    }

    /// The μ network's weights, for [`super::Policy`].
    pub fn export_mu(&self) -> Vec<(DMatrix<f32>, DVector<f32>)> {
        self.nets.mu.export()
    }

    /// μ(x) and V(x) computed by burn for normalised observations (checks of the deployed pass).
    pub fn evaluate(&self, observations: &[f32]) -> (Vec<f32>, Vec<f32>) {
        let x = self.tensor(observations, self.observation_dim);
        let u = Tensor::zeros(
            [observations.len() / self.observation_dim, self.action_dim],
            &self.device,
        );
        let (_, v, mu) = self.q(x, u);
        (
            mu.into_data().try_to_vec().unwrap_or_default(),
            v.into_data().try_to_vec().unwrap_or_default(),
        )
    }

    /// Q(x, u) computed by burn, for tests of the parametrisation.
    pub fn q_values(&self, observations: &[f32], actions: &[f32]) -> Vec<f32> {
        let x = self.tensor(observations, self.observation_dim);
        let u = self.tensor(actions, self.action_dim);
        self.q(x, u).0.into_data().try_to_vec().unwrap_or_default()
    }
}
