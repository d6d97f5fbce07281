//! The arm as a NAF [`Environment`]: every training episode is one run of the episode loop
//! ([`crate::episode::run`]) on the simulated UR5 from its home configuration, scored with the
//! one reward, along an 18 s reference: 5 s idling at the start of a random segment of the
//! `train` set, then 13 s of that segment (the paper's training episodes). In the paper's scene
//! ([`TrainingScenes::Setup`]), or in a scene drawn per episode ([`TrainingScenes::Varied`]:
//! the setup's, random boxes and posts, random ones with a box crossing), which is what the
//! scene-aware policy learns from (issue 20).

use crate::link::SimLink;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::config::Setup;
use crate::control::naf::features::FeatureLayout;
use crate::control::naf::replay::Transition;
use crate::control::naf::trainer::{Environment, EpisodeResult};
use crate::control::{Controller, DirectIk, Observation, Profile};
use crate::episode;
use crate::reference::synth::{self, IDLE_S, TraceSet};
use crate::reference::{Trace, TraceSample};
use crate::robot::JointVector;
use crate::scene::random::RandomKind;

/// Length of each generated training trace (s): 112 of them hold ≈ 447 500 samples at 100 Hz,
/// the size of the paper's training set.
const TRAIN_TRACE_S: f64 = 40.0;
pub const TRAIN_TRACES: u32 = 112;

/// Which scenes training episodes run in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TrainingScenes {
    /// The setup's scene every episode (the paper's training), the paper's features.
    Setup,
    /// A scene per episode: the setup's in a [`SETUP_SHARE`], otherwise a random one
    /// ([`crate::scene::random`]), in [`MOVING_SHARE`] of those with its first box crossing;
    /// the `scene` features.
    Varied,
}

/// Of the varied episodes: the share in the setup's scene, and of the others the share with a
/// moving box.
pub const SETUP_SHARE: f64 = 0.2;
pub const MOVING_SHARE: f64 = 0.4;

/// Salt of the training scenes' random streams: never the scenes `eval` draws from its seed.
const SCENE_SALT: u64 = 0x7472_6169_6e73_6365;

/// The simulated arm and the training references.
pub struct ArmEnvironment {
    setup: Setup,
    scenes: TrainingScenes,
    /// What the policy sees: by default the paper's features in the setup's scene, the `scene`
    /// features in varied scenes.
    layout: FeatureLayout,
    seed: u64,
    traces: Vec<Trace>,
    rng: ChaCha8Rng,
}

impl ArmEnvironment {
    /// Generates the `train` set from `seed`; episodes in the setup's scene.
    pub fn new(setup: Setup, seed: u64) -> Self {
        Self::with_scenes(setup, seed, TrainingScenes::Setup)
    }

    /// Generates the `train` set from `seed`; episodes in `scenes`.
    pub fn with_scenes(setup: Setup, seed: u64, scenes: TrainingScenes) -> Self {
        let traces = (0..TRAIN_TRACES)
            .map(|i| synth::generate(TraceSet::Train, seed, i, TRAIN_TRACE_S))
            .collect();
        Self {
            setup,
            scenes,
            layout: match scenes {
                TrainingScenes::Setup => FeatureLayout::Paper,
                TrainingScenes::Varied => FeatureLayout::Scene,
            },
            seed,
            traces,
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x6172_6d65_6e76),
        }
    }

    /// The same environment, its policy seeing `layout`.
    pub fn with_features(self, layout: FeatureLayout) -> Self {
        Self { layout, ..self }
    }

    fn layout(&self) -> FeatureLayout {
        self.layout
    }

    /// The setup episode `index` runs in.
    fn episode_setup(&mut self, index: usize) -> Setup {
        if self.scenes == TrainingScenes::Setup || self.rng.random_bool(SETUP_SHARE) {
            return self.setup.clone();
        }
        let kind = if self.rng.random_bool(MOVING_SHARE) {
            RandomKind::Moving
        } else {
            RandomKind::Fixed
        };
        let table_height = self.setup.scene.table.map_or(0.0, |t| t.height);
        crate::scene::random::random_scene(self.seed ^ SCENE_SALT, index as u64, table_height, kind, |scene| {
            let candidate = self.setup.with_scene(scene);
            candidate.home_is_clear().then_some(candidate)
        })
        .unwrap_or_else(|| self.setup.clone())
    }

    /// Samples in the training set.
    pub fn training_samples(&self) -> usize {
        self.traces.iter().map(|t| t.samples().len()).sum()
    }

    /// An episode reference: idle at a random point of a random training trace, then follow.
    fn reference(&mut self, index: usize) -> Trace {
        let period = self.setup.period();
        let duration = self.setup.params.episode.training_steps as f64 * period;
        let moving = duration - IDLE_S;
        let trace = &self.traces[self.rng.random_range(0..self.traces.len())];
        let start = self.rng.random_range(0.0..(trace.duration() - moving).max(0.0));
        let rate = synth::SAMPLE_RATE_HZ;
        let samples = (0..=(duration * rate).round() as usize)
            .map(|k| {
                let t = k as f64 / rate;
                TraceSample {
                    t,
                    p: trace.position_at(start + (t - IDLE_S).max(0.0)),
                }
            })
            .collect();
        Trace::new(format!("train-episode-{index}"), samples)
            .unwrap_or_else(|_| synth::generate(TraceSet::Train, index as u64, 0, duration))
    }
}

/// Plays the trainer's exploring policy as a [`Controller`], keeping the features of every
/// observation the loop showed it: the x_t of the transitions learnt from. For an operator's
/// residual policy, the `direct` tracker's command is added to the policy's, and kept: the
/// action learnt from is what the arm was sent less the tracker's part.
struct Exploring<'a> {
    act: &'a mut (dyn FnMut(&[f32]) -> Vec<f32> + Send),
    arm: &'a crate::robot::Arm,
    layout: FeatureLayout,
    seen: Vec<Vec<f32>>,
    base: Option<DirectIk>,
    bases: Vec<JointVector>,
}

impl Controller for Exploring<'_> {
    fn name(&self) -> &str {
        "naf-exploring"
    }
    fn reset(&mut self) {
        if let Some(base) = &mut self.base {
            base.reset();
        }
    }
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let mut x = Vec::with_capacity(self.layout.width());
        self.layout.of_observation(self.arm, obs, &mut x);
        let u = (self.act)(&x);
        self.seen.push(x);
        let base = self.base.as_mut().map_or_else(JointVector::zeros, |b| b.act(obs));
        self.bases.push(base);
        base + JointVector::from_iterator(u.iter().map(|v| f64::from(*v)))
    }
}

/// The environment's own part of a checkpoint: where its random generator is.
#[derive(Debug, Serialize, Deserialize)]
struct EnvironmentState {
    /// The ChaCha8 position (a u128 as decimal text).
    rng_word_pos: String,
}

impl Environment for ArmEnvironment {
    fn observation_dim(&self) -> usize {
        self.layout().width()
    }

    fn feature_layout(&self) -> FeatureLayout {
        self.layout()
    }

    fn action_limit(&self) -> Vec<f32> {
        // A residual corrects the tracker by at most this share of each joint's speed limit.
        let share = match self.setup.profile {
            Profile::Paper => 1.0,
            Profile::Teleop => self.setup.params.profile.teleop.naf.residual_limit_share,
        };
        self.setup
            .arm
            .limits()
            .velocity
            .iter()
            .map(|v| (*v * share) as f32)
            .collect()
    }

    fn profile(&self) -> Profile {
        self.setup.profile
    }

    fn normalisation(&self) -> (Vec<f32>, Vec<f32>) {
        self.layout().normalisation(&self.setup.params.episode.home)
    }

    fn checkpoint(&self) -> serde_json::Value {
        let state = EnvironmentState {
            rng_word_pos: self.rng.get_word_pos().to_string(),
        };
        serde_json::to_value(state).unwrap_or_default()
    }

    fn resume(&mut self, state: &serde_json::Value) -> Result<(), String> {
        let state = EnvironmentState::deserialize(state).map_err(|e| e.to_string())?;
        let position = state
            .rng_word_pos
            .parse::<u128>()
            .map_err(|_| format!("rng_word_pos `{}` is not a number", state.rng_word_pos))?;
        self.rng.set_word_pos(position);
        Ok(())
    }

    /// One episode of the loop; transition k is (x_k, u_k, r_k, x_{k+1}) with x_k the features of
    /// the observation the policy acted on at tick k (the last x_{k+1}, which no tick observes,
    /// from the state the last step reached), u_k the command the arm was sent and r_k the
    /// learning reward of the step (eqs. (26)–(29) with the clearance margin, less the contact
    /// penalty in contact).
    fn episode(&mut self, index: usize, act: &mut (dyn FnMut(&[f32]) -> Vec<f32> + Send)) -> EpisodeResult {
        let reference = self.reference(index);
        let setup = self.episode_setup(index);
        let layout = self.layout();
        let steps = setup.params.episode.training_steps;
        let mut taken: Vec<(JointVector, f64)> = Vec::with_capacity(steps);
        let mut last_reached = None;
        let (reward, margin) = (setup.params.reward, setup.params.naf.clearance_margin_m);
        let contact_penalty = setup.params.naf.contact_penalty;
        let residual = setup.profile == Profile::Teleop;
        let mut record = |row: &episode::StepRecord| {
            let mut learnt = reward.with_clearance_margin(&row.reward, row.d_o, margin)
                - if row.collision { contact_penalty } else { 0.0 };
            if residual {
                // The tracker's speed is the operator's to ask for: only the correction is priced
                // (below, once the tracker's part of the command is known).
                learnt += reward.c2 * row.reward.r_u;
            }
            taken.push((row.qd, learnt));
            last_reached = Some((row.q, row.p_e, row.p_d, row.t));
        };
        let arm = setup.arm.clone();
        let mut controller = Exploring {
            act,
            arm: &arm,
            layout,
            seen: Vec::with_capacity(steps + 1),
            base: residual.then(|| setup.plant().direct()),
            bases: Vec::with_capacity(steps),
        };
        let played = episode::run(
            &setup,
            &reference,
            &mut controller,
            &mut SimLink::at_home(&setup.arm_setup()),
            &mut record,
        );
        let mut seen = controller.seen;
        let bases = controller.bases;
        let limit = self.action_limit();
        let correction_weight = setup.params.profile.teleop.naf.correction_weight;
        // The last x_{k+1}, in the scene as it is at that time (offline, the scene's clock is the
        // steps').
        seen.extend(last_reached.map(|(q, p_e, p_d, t)| {
            let mut x = Vec::with_capacity(layout.width());
            layout.write(&setup.arm, &q, &p_e, &p_d, &setup.scene.at(t), &mut x);
            x
        }));
        let transitions = taken
            .into_iter()
            .zip(seen.windows(2))
            .enumerate()
            .map(|(k, ((sent, reward), pair))| {
                let (action, reward) = match bases.get(k).filter(|_| residual) {
                    Some(base) => {
                        let correction = sent - base;
                        let reward = reward - correction_weight * correction.norm_squared();
                        let action = correction
                            .iter()
                            .zip(&limit)
                            .map(|(c, l)| (*c as f32).clamp(-l, *l))
                            .collect();
                        (action, reward)
                    }
                    None => (sent.iter().map(|v| *v as f32).collect(), reward),
                };
                Transition {
                    observation: pair[0].to_vec(),
                    action,
                    reward: reward as f32,
                    next_observation: pair[1].to_vec(),
                }
            })
            .collect();
        match played {
            Ok(log) => EpisodeResult {
                transitions,
                score: log.summary.returns.j_n,
                collisions: log.summary.collisions,
            },
            Err(e) => {
                tracing::warn!("training episode {index} failed: {e}");
                EpisodeResult {
                    transitions,
                    score: f64::NAN,
                    collisions: 0,
                }
            }
        }
    }
}
