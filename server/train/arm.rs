//! The arm as a NAF [`Environment`]: every training episode is one run of the episode loop
//! ([`crate::episode::run`]) on the simulated UR5 from its home configuration, scored with the
//! one reward, along an 18 s reference: 5 s idling at the start of a random segment of the
//! `train` set, then 13 s of that segment (the paper's training episodes).

use crate::link::SimLink;
use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::config::Setup;
use crate::control::naf::features::{self, FEATURES};
use crate::control::naf::replay::Transition;
use crate::control::naf::trainer::{Environment, EpisodeResult};
use crate::control::{Controller, Observation};
use crate::episode;
use crate::reference::synth::{self, IDLE_S, TraceSet};
use crate::reference::{Trace, TraceSample};
use crate::robot::JointVector;

/// Length of each generated training trace (s): 112 of them hold ≈ 447 500 samples at 100 Hz,
/// the size of the paper's training set.
const TRAIN_TRACE_S: f64 = 40.0;
pub const TRAIN_TRACES: u32 = 112;

/// The simulated arm and the training references.
pub struct ArmEnvironment {
    setup: Setup,
    traces: Vec<Trace>,
    rng: ChaCha8Rng,
}

impl ArmEnvironment {
    /// Generates the `train` set from `seed`.
    pub fn new(setup: Setup, seed: u64) -> Self {
        let traces = (0..TRAIN_TRACES)
            .map(|i| synth::generate(TraceSet::Train, seed, i, TRAIN_TRACE_S))
            .collect();
        Self {
            setup,
            traces,
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x6172_6d65_6e76),
        }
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

/// Plays the trainer's exploring policy as a [`Controller`].
struct Exploring<'a> {
    act: &'a mut (dyn FnMut(&[f32]) -> Vec<f32> + Send),
}

impl Controller for Exploring<'_> {
    fn name(&self) -> &str {
        "naf-exploring"
    }
    fn reset(&mut self) {}
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let u = (self.act)(&features::of_observation(obs));
        JointVector::from_iterator(u.iter().map(|v| f64::from(*v)))
    }
}

impl Environment for ArmEnvironment {
    fn observation_dim(&self) -> usize {
        FEATURES
    }

    fn action_limit(&self) -> Vec<f32> {
        self.setup.arm.limits().velocity.iter().map(|v| *v as f32).collect()
    }

    fn normalisation(&self) -> (Vec<f32>, Vec<f32>) {
        features::normalisation(&self.setup.params.episode.home)
    }

    fn checkpoint(&self) -> serde_json::Value {
        serde_json::json!({ "rng_word_pos": self.rng.get_word_pos().to_string() })
    }

    fn resume(&mut self, state: &serde_json::Value) {
        if let Some(pos) = state["rng_word_pos"].as_str().and_then(|v| v.parse::<u128>().ok()) {
            self.rng.set_word_pos(pos);
        }
    }

    fn episode(&mut self, index: usize, act: &mut (dyn FnMut(&[f32]) -> Vec<f32> + Send)) -> EpisodeResult {
        let reference = self.reference(index);
        let setup = self.setup.clone();
        let obstacle = setup.scene.boxes.first().map_or(Point3::origin(), |b| b.center);
        let home = setup.params.episode.home;
        let mut previous = features::features(
            &home,
            &setup.arm.tool_position(&home),
            &reference.samples()[0].p,
            &obstacle,
        );
        let mut transitions = Vec::with_capacity(setup.params.episode.training_steps);
        let (reward, margin) = (setup.params.reward, setup.params.naf.clearance_margin_m);
        let mut record = |row: &episode::StepRecord| {
            let next = features::features(&row.q, &row.p_e, &row.p_d, &obstacle);
            let learnt = reward.with_clearance_margin(&row.reward, row.d_o, margin);
            transitions.push(Transition {
                observation: previous.to_vec(),
                action: row.qd.iter().map(|v| *v as f32).collect(),
                reward: learnt as f32,
                next_observation: next.to_vec(),
            });
            previous = next;
        };
        let mut controller = Exploring { act };
        match episode::run(
            &setup,
            &reference,
            &mut controller,
            &mut SimLink::at_home(&setup),
            &mut record,
        ) {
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
