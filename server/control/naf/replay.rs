//! Experience replay: a ring buffer of transitions (x, u, r, x′), sampled uniformly in
//! minibatches, so that updates see decorrelated experience (Gu et al. 2016, Alg. 1).

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::checkpoint::{CheckpointError, decode_arrays, encode_arrays};

/// The checkpoint part the replay buffer is stored in.
pub const REPLAY_PART: &str = "replay.safetensors";

/// One transition, as the learner stores it.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    pub observation: Vec<f32>,
    pub action: Vec<f32>,
    pub reward: f32,
    pub next_observation: Vec<f32>,
}

/// A minibatch in row-major arrays, ready to become tensors.
#[derive(Debug, Clone, Default)]
pub struct Batch {
    pub size: usize,
    pub observations: Vec<f32>,
    pub actions: Vec<f32>,
    pub rewards: Vec<f32>,
    pub next_observations: Vec<f32>,
}

/// Fixed-capacity transition store; the oldest are overwritten first.
#[derive(Debug, Clone)]
pub struct ReplayBuffer {
    observation_dim: usize,
    action_dim: usize,
    capacity: usize,
    len: usize,
    next: usize,
    observations: Vec<f32>,
    actions: Vec<f32>,
    rewards: Vec<f32>,
    next_observations: Vec<f32>,
}

impl ReplayBuffer {
    pub fn new(observation_dim: usize, action_dim: usize, capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            observation_dim,
            action_dim,
            capacity,
            len: 0,
            next: 0,
            observations: vec![0.0; capacity * observation_dim],
            actions: vec![0.0; capacity * action_dim],
            rewards: vec![0.0; capacity],
            next_observations: vec![0.0; capacity * observation_dim],
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Stores a transition (its vectors must have the buffer's dimensions).
    pub fn push(&mut self, t: &Transition) {
        let (o, a, i) = (self.observation_dim, self.action_dim, self.next);
        self.observations[i * o..(i + 1) * o].copy_from_slice(&t.observation);
        self.actions[i * a..(i + 1) * a].copy_from_slice(&t.action);
        self.rewards[i] = t.reward;
        self.next_observations[i * o..(i + 1) * o].copy_from_slice(&t.next_observation);
        self.next = (self.next + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// The stored transitions as safetensors bytes ([`REPLAY_PART`]).
    pub fn to_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        let (o, a, n) = (self.observation_dim, self.action_dim, self.capacity);
        let meta = [
            ("len", self.len),
            ("next", self.next),
            ("capacity", n),
            ("observation_dim", o),
            ("action_dim", a),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_owned(), v.to_string()))
        .collect();
        encode_arrays(
            &[
                ("observations".into(), vec![n, o], &self.observations),
                ("actions".into(), vec![n, a], &self.actions),
                ("rewards".into(), vec![n], &self.rewards),
                ("next_observations".into(), vec![n, o], &self.next_observations),
            ],
            Some(meta),
        )
        .map_err(|e| CheckpointError::new(REPLAY_PART, e))
    }

    /// Puts the transitions of [`ReplayBuffer::to_bytes`] into this buffer; its dimensions must
    /// match this one's.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), CheckpointError> {
        let fail = |message: String| CheckpointError::new(REPLAY_PART, message);
        let (mut arrays, meta) = decode_arrays(bytes).map_err(fail)?;
        let number = |key: &str| {
            meta.get(key)
                .and_then(|v| v.parse::<usize>().ok())
                .ok_or_else(|| fail(format!("no `{key}`")))
        };
        if number("capacity")? != self.capacity
            || number("observation_dim")? != self.observation_dim
            || number("action_dim")? != self.action_dim
        {
            return Err(fail(
                "the replay buffer has other dimensions than this trainer's".into(),
            ));
        }
        let mut take = |name: &str, len: usize| match arrays.remove(name) {
            Some((_, values)) if values.len() == len => Ok(values),
            _ => Err(fail(format!("`{name}` is missing or has another length"))),
        };
        let (n, o, a) = (self.capacity, self.observation_dim, self.action_dim);
        self.observations = take("observations", n * o)?;
        self.actions = take("actions", n * a)?;
        self.rewards = take("rewards", n)?;
        self.next_observations = take("next_observations", n * o)?;
        self.len = number("len")?.min(n);
        self.next = number("next")?.min(n.saturating_sub(1));
        Ok(())
    }

    /// `size` transitions drawn uniformly with replacement into `batch`.
    pub fn sample(&self, rng: &mut ChaCha8Rng, size: usize, batch: &mut Batch) {
        let (o, a) = (self.observation_dim, self.action_dim);
        batch.size = size;
        batch.observations.clear();
        batch.actions.clear();
        batch.rewards.clear();
        batch.next_observations.clear();
        for _ in 0..size {
            let i = rng.random_range(0..self.len.max(1));
            batch
                .observations
                .extend_from_slice(&self.observations[i * o..(i + 1) * o]);
            batch.actions.extend_from_slice(&self.actions[i * a..(i + 1) * a]);
            batch.rewards.push(self.rewards[i]);
            batch
                .next_observations
                .extend_from_slice(&self.next_observations[i * o..(i + 1) * o]);
        }
    }
}
