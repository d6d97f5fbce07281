//! NAF training (Gu et al. 2016, Alg. 1), generic over an [`Environment`]: each episode is
//! played by the current policy plus Ornstein–Uhlenbeck noise, its transitions go into the
//! replay buffer, then `updates_per_step` minibatch updates per step of the episode are made.
//! (Updates after, not during, the episode keep the acting policy fixed within it, so the
//! environment can run its episode with the one episode loop; the number of updates is the same.)
//! What ships is not the last μ but its average over the last episodes ([`super::average`]).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::average::PolicyAverage;
use super::checkpoint::CheckpointError;
use super::features::FeatureLayout;
use super::network::{NafLearner, UpdateParams};
use super::noise::OrnsteinUhlenbeck;
use super::policy::{Policy, PolicyBytes, PolicyConfig};
use super::replay::{Batch, ReplayBuffer, Transition};

/// The checkpoint part the trainer's own state is stored in.
pub const STATE_PART: &str = "trainer.json";
/// The checkpoint part (a policy directory) the running average of μ is stored in.
pub const AVERAGE_PART: &str = "average";

/// The trainer's own state in a checkpoint ([`STATE_PART`]): where the episodes, the average
/// and the random generator are.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainerState {
    /// The next episode to play.
    pub next_episode: usize,
    /// Episodes whose μ the average holds.
    #[serde(default)]
    pub averaged_episodes: usize,
    /// The ChaCha8 generator's seed, as 64 hex digits.
    pub rng_seed: String,
    /// Its position in its stream (a u128, as decimal text: JSON numbers stop at 2⁵³).
    pub rng_word_pos: String,
    /// The environment's own state ([`Environment::checkpoint`]).
    pub environment: serde_json::Value,
}

/// Everything needed to continue a training run exactly where it stopped, as the contents of
/// the checkpoint's parts (`train::files` keeps them as files in a directory).
#[derive(Debug, Clone, PartialEq)]
pub struct TrainerCheckpoint {
    pub state: TrainerState,
    /// [`super::network::NETWORKS_PART`].
    pub networks: Vec<u8>,
    /// [`super::network::OPTIMIZER_PART`].
    pub optimizer: Vec<u8>,
    /// [`super::replay::REPLAY_PART`].
    pub replay: Vec<u8>,
    /// [`AVERAGE_PART`]: the running average of μ, once it holds an episode.
    pub average: Option<PolicyBytes>,
}

/// NAF hyperparameters (`urdf/params.toml`, `[naf]`); Table 1's where it gives them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NafParams {
    /// Training episodes (the paper: 700).
    pub episodes: usize,
    /// Width of each of the two hidden layers of V, μ and L.
    pub hidden_width: usize,
    /// γ, discount factor (Table 1: 0.99).
    pub gamma: f32,
    /// τ, soft-update factor of the target network (Table 1: 0.001).
    pub tau: f32,
    /// Adam learning rate (Table 1: 0.001).
    pub learning_rate: f64,
    /// Minibatch size of each update.
    pub batch_size: usize,
    /// Updates per environment step.
    pub updates_per_step: usize,
    /// Transitions kept for replay.
    pub replay_capacity: usize,
    /// Steps collected before the first update.
    pub warmup_steps: usize,
    /// Noise scale (Table 1: 1) and decay factor (Table 1: 0.01): the OU sample is multiplied
    /// by scale · e^(−decay · episode).
    pub noise_scale: f32,
    pub noise_decay: f32,
    /// OU mean reversion θ and volatility σ (per step, in action units).
    pub ou_theta: f32,
    pub ou_sigma: f32,
    /// Rewards are multiplied by this before learning (the paper's rewards reach −200 a step;
    /// Q-values of −10⁴ would make the first updates explode). It does not change the optimal
    /// policy; J_n is reported unscaled.
    pub reward_scale: f32,
    /// Clearance (m) the learning reward asks for: r_O (29) is evaluated at d_O − margin for
    /// the transitions learnt from, as the MPC adds a safety margin to its spheres. J_n and the
    /// learning curve are scored with the true d_O. 0 learns from (26)–(29) as they are.
    #[serde(default)]
    pub clearance_margin_m: f64,
    /// Subtracted from the learning reward of every step in contact (d_O ≤ 0): r_O (29) is at
    /// most 1, reached at contact, so without it a contact costs the learner little more than a
    /// near miss. J_n and every evaluation use (26)–(29) as they are. 0: the paper's reward.
    #[serde(default)]
    pub contact_penalty: f64,
    /// The shipped policy is the average of μ over this many last episodes of training
    /// (see [`super::average`]); 0 or 1 ships μ as the last update left it.
    #[serde(default)]
    pub average_last_episodes: usize,
}

impl NafParams {
    /// Sizes that fit in memory and rates that are numbers in their ranges.
    pub fn validate(&self) -> Result<(), crate::checks::OutOfRange> {
        use crate::checks::{count, positive, within};
        count("naf.episodes", self.episodes, 1..=1_000_000)?;
        count("naf.hidden_width", self.hidden_width, 1..=4096)?;
        within("naf.gamma", f64::from(self.gamma), 0.0..=1.0)?;
        positive("naf.tau", f64::from(self.tau), 1.0)?;
        positive("naf.learning_rate", self.learning_rate, 1.0)?;
        count("naf.batch_size", self.batch_size, 1..=65_536)?;
        count("naf.updates_per_step", self.updates_per_step, 1..=1000)?;
        count("naf.replay_capacity", self.replay_capacity, 1..=100_000_000)?;
        count("naf.warmup_steps", self.warmup_steps, 0..=100_000_000)?;
        within("naf.noise_scale", f64::from(self.noise_scale), 0.0..=100.0)?;
        within("naf.noise_decay", f64::from(self.noise_decay), 0.0..=100.0)?;
        within("naf.ou_theta", f64::from(self.ou_theta), 0.0..=100.0)?;
        within("naf.ou_sigma", f64::from(self.ou_sigma), 0.0..=100.0)?;
        positive("naf.reward_scale", f64::from(self.reward_scale), 1e6)?;
        within("naf.clearance_margin_m", self.clearance_margin_m, 0.0..=0.5)?;
        within("naf.contact_penalty", self.contact_penalty, 0.0..=1e6)?;
        count(
            "naf.average_last_episodes",
            self.average_last_episodes,
            0..=self.episodes,
        )
    }
}

/// A finished episode, for the learning curve.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeResult {
    pub transitions: Vec<Transition>,
    /// The episode's score: J_n (39) for the arm, the return for Pendulum.
    pub score: f64,
    /// Steps in collision (0 where the environment has no obstacles).
    pub collisions: usize,
}

/// Something NAF can learn to control.
pub trait Environment {
    /// Length of the raw feature vector.
    fn observation_dim(&self) -> usize;
    /// |u_i| ≤ limit_i.
    fn action_limit(&self) -> Vec<f32>;
    /// Fixed normalisation of the features: (mean, scale).
    fn normalisation(&self) -> (Vec<f32>, Vec<f32>);

    /// The arm's features the observations are (the paper's for any other environment).
    fn feature_layout(&self) -> FeatureLayout {
        FeatureLayout::Paper
    }
    /// The profile the policy is learnt for (its actions are residuals over the `direct`
    /// tracker in the operator's; the paper's for any other environment).
    fn profile(&self) -> crate::control::Profile {
        crate::control::Profile::Paper
    }
    /// Plays episode `index`, asking `act` for the action from the raw features each step.
    /// Transitions hold raw features and the action actually applied.
    fn episode(&mut self, index: usize, act: &mut (dyn FnMut(&[f32]) -> Vec<f32> + Send)) -> EpisodeResult;

    /// The environment's own state (its random generator's position), for checkpoints.
    fn checkpoint(&self) -> serde_json::Value {
        serde_json::Value::Null
    }

    /// Restores what [`Environment::checkpoint`] returned, or says what is wrong with it.
    fn resume(&mut self, _state: &serde_json::Value) -> Result<(), String> {
        Ok(())
    }
}

/// One row of the learning curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpisodeReport {
    pub episode: usize,
    pub score: f64,
    pub collisions: usize,
    pub loss: f32,
    pub noise: f32,
    /// Environment steps played, and the wall time the episode took to play (s).
    pub steps: usize,
    pub play_s: f64,
    /// Minibatch updates made after it, and their wall time (s).
    pub updates: usize,
    pub update_s: f64,
}

/// The trainer: learner, replay, noise, and the policy it has learnt so far.
pub struct Trainer {
    params: NafParams,
    learner: NafLearner,
    replay: ReplayBuffer,
    noise: OrnsteinUhlenbeck,
    rng: ChaCha8Rng,
    config: PolicyConfig,
    next_episode: usize,
    average: PolicyAverage,
}

impl Trainer {
    pub fn new(env: &dyn Environment, params: NafParams, seed: u64) -> Self {
        let limit = env.action_limit();
        let (mean, scale) = env.normalisation();
        let dim = env.observation_dim();
        let hidden = [params.hidden_width, params.hidden_width];
        Self {
            learner: NafLearner::new(
                dim,
                &limit,
                params.hidden_width,
                UpdateParams {
                    gamma: params.gamma,
                    tau: params.tau,
                    learning_rate: params.learning_rate,
                },
                seed,
            ),
            replay: ReplayBuffer::new(dim, limit.len(), params.replay_capacity),
            noise: OrnsteinUhlenbeck::new(limit.len(), params.ou_theta, params.ou_sigma),
            rng: ChaCha8Rng::seed_from_u64(seed),
            config: PolicyConfig {
                features: env.feature_layout(),
                profile: env.profile(),
                layers: [&[dim][..], &hidden, &[limit.len()]].concat(),
                feature_mean: mean,
                feature_scale: scale,
                action_limit: limit,
                provenance: serde_json::Value::Null,
                ood: None,
                failure: None,
            },
            params,
            next_episode: 0,
            average: PolicyAverage::default(),
        }
    }

    /// The same trainer with its updates' halves computed as `split` does (on two cores in
    /// `train`; one after the other by default). The numbers are the same either way.
    pub fn with_split(self, split: std::sync::Arc<dyn super::network::Split>) -> Self {
        Self {
            learner: self.learner.with_split(split),
            ..self
        }
    }

    /// Episodes trained so far.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// The whole training state, to continue exactly from here with [`Trainer::restore`].
    pub fn checkpoint(&self, env: &dyn Environment) -> Result<TrainerCheckpoint, CheckpointError> {
        let average = if self.average.samples() > 0 {
            Some(
                Policy::new(self.config.clone(), self.average.layers().to_vec())
                    .to_bytes()
                    .map_err(|e| CheckpointError::new(AVERAGE_PART, e))?,
            )
        } else {
            None
        };
        Ok(TrainerCheckpoint {
            state: TrainerState {
                next_episode: self.next_episode,
                averaged_episodes: self.average.samples(),
                rng_seed: self.rng.get_seed().iter().map(|b| format!("{b:02x}")).collect(),
                rng_word_pos: self.rng.get_word_pos().to_string(),
                environment: env.checkpoint(),
            },
            networks: self.learner.networks_bytes()?,
            optimizer: self.learner.optimizer_bytes()?,
            replay: self.replay.to_bytes()?,
            average,
        })
    }

    /// Continues from a [`Trainer::checkpoint`] of a trainer with the same parameters.
    pub fn restore(
        &mut self,
        checkpoint: &TrainerCheckpoint,
        env: &mut dyn Environment,
    ) -> Result<(), CheckpointError> {
        let state = &checkpoint.state;
        let fail = |message: &str| CheckpointError::new(STATE_PART, message);
        let mut seed = [0u8; 32];
        for (i, byte) in seed.iter_mut().enumerate() {
            *byte = state
                .rng_seed
                .get(2 * i..2 * i + 2)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| fail("rng_seed is not 64 hex digits"))?;
        }
        let word_pos: u128 = state
            .rng_word_pos
            .parse()
            .map_err(|_| fail("rng_word_pos is not a number"))?;
        self.learner.restore(&checkpoint.networks, &checkpoint.optimizer)?;
        self.replay.restore(&checkpoint.replay)?;
        self.average = match (&checkpoint.average, state.averaged_episodes) {
            (Some(files), averaged) if averaged > 0 => {
                let policy = Policy::from_bytes(files.config.as_bytes(), &files.weights, AVERAGE_PART)
                    .map_err(|e| CheckpointError::new(AVERAGE_PART, e))?;
                PolicyAverage::resume(policy.layers().to_vec(), averaged)
            }
            (None, averaged) if averaged > 0 => {
                return Err(CheckpointError::new(AVERAGE_PART, "is missing"));
            }
            _ => PolicyAverage::default(),
        };
        self.rng = ChaCha8Rng::from_seed(seed);
        self.rng.set_word_pos(word_pos);
        self.next_episode = state.next_episode;
        env.resume(&state.environment)
            .map_err(|e| CheckpointError::new(STATE_PART, format!("environment: {e}")))
    }

    /// The policy to ship: μ averaged over the episodes of `average_last_episodes` played so
    /// far, or μ as it is now before the first of them.
    pub fn policy(&self) -> Policy {
        if self.average.samples() == 0 {
            return self.online_policy();
        }
        Policy::new(self.config.clone(), self.average.layers().to_vec())
    }

    /// The greedy policy μ as the last update left it: the one that explores.
    pub fn online_policy(&self) -> Policy {
        Policy::new(self.config.clone(), self.learner.export_mu())
    }

    /// Episodes whose final μ the shipped policy averages so far.
    pub fn averaged_episodes(&self) -> usize {
        self.average.samples()
    }

    /// The learner, for checks against the deployed policy.
    pub fn learner(&self) -> &NafLearner {
        &self.learner
    }

    fn normalise(&self, raw: &[f32], out: &mut Vec<f32>) {
        out.extend(self.config.normalised(raw));
    }

    /// Plays one exploring episode and learns from it.
    pub fn train_episode(&mut self, env: &mut dyn Environment) -> EpisodeReport {
        let episode = self.next_episode;
        self.next_episode += 1;
        let noise_level = self.params.noise_scale * (-self.params.noise_decay * episode as f32).exp();
        let mut policy = self.online_policy();
        self.noise.reset();
        let (noise, rng, limit) = (&mut self.noise, &mut self.rng, self.config.action_limit.clone());
        let mut action = vec![0.0; limit.len()];
        let played = std::time::Instant::now();
        let result = env.episode(episode, &mut |features| {
            policy.act(features, &mut action);
            let n = noise.sample(rng);
            action
                .iter()
                .zip(n)
                .zip(&limit)
                .map(|((a, n), l)| (a + noise_level * n).clamp(-l, *l))
                .collect()
        });

        let play_s = played.elapsed().as_secs_f64();
        let mut obs = Vec::with_capacity(self.config.feature_mean.len());
        let mut next = Vec::with_capacity(obs.capacity());
        for t in &result.transitions {
            obs.clear();
            next.clear();
            self.normalise(&t.observation, &mut obs);
            self.normalise(&t.next_observation, &mut next);
            self.replay.push(&Transition {
                observation: obs.clone(),
                action: t.action.clone(),
                reward: t.reward * self.params.reward_scale,
                next_observation: next.clone(),
            });
        }
        let mut loss = 0.0;
        let updating = std::time::Instant::now();
        let mut updates = 0;
        if self.replay.len() >= self.params.warmup_steps.max(self.params.batch_size) {
            updates = result.transitions.len() * self.params.updates_per_step;
            let mut batch = Batch::default();
            for _ in 0..updates {
                self.replay.sample(&mut self.rng, self.params.batch_size, &mut batch);
                loss = self.learner.update(&batch);
            }
        }
        let averaging_from = self
            .params
            .episodes
            .saturating_sub(self.params.average_last_episodes.max(1));
        if episode >= averaging_from {
            self.average.add(&self.learner.export_mu());
        }
        EpisodeReport {
            episode,
            score: result.score,
            collisions: result.collisions,
            loss,
            noise: noise_level,
            steps: result.transitions.len(),
            play_s,
            updates,
            update_s: updating.elapsed().as_secs_f64(),
        }
    }
}
