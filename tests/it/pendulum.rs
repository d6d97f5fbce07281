//! The classic Pendulum swing-up (OpenAI gym `Pendulum-v1` dynamics), the known-answer check
//! of the NAF trainer: θ̈ = 3g/(2l) sin θ + 3/(ml²) u, dt = 0.05 s, |θ̇| ≤ 8, |u| ≤ 2,
//! reward −(θ² + 0.1 θ̇² + 0.001 u²) with θ wrapped to [−π, π], 200 steps, random start.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use shared_control::control::naf::replay::Transition;
use shared_control::control::naf::trainer::{Environment, EpisodeResult};

const G: f32 = 10.0;
const DT: f32 = 0.05;
const MAX_SPEED: f32 = 8.0;
const MAX_TORQUE: f32 = 2.0;
const STEPS: usize = 200;

/// The pendulum environment.
pub struct Pendulum {
    rng: ChaCha8Rng,
}

impl Pendulum {
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }
}

fn observe(theta: f32, speed: f32) -> Vec<f32> {
    vec![theta.cos(), theta.sin(), speed]
}

fn wrap(theta: f32) -> f32 {
    (theta + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI
}

impl Environment for Pendulum {
    fn observation_dim(&self) -> usize {
        3
    }

    fn action_limit(&self) -> Vec<f32> {
        vec![MAX_TORQUE]
    }

    fn normalisation(&self) -> (Vec<f32>, Vec<f32>) {
        (vec![0.0; 3], vec![1.0, 1.0, MAX_SPEED])
    }

    fn episode(&mut self, _index: usize, act: &mut (dyn FnMut(&[f32]) -> Vec<f32> + Send)) -> EpisodeResult {
        let mut theta = self.rng.random_range(-std::f32::consts::PI..std::f32::consts::PI);
        let mut speed = self.rng.random_range(-1.0..1.0);
        let mut transitions = Vec::with_capacity(STEPS);
        let mut score = 0.0;
        for _ in 0..STEPS {
            let observation = observe(theta, speed);
            let u = act(&observation)
                .first()
                .copied()
                .unwrap_or(0.0)
                .clamp(-MAX_TORQUE, MAX_TORQUE);
            let reward = -(wrap(theta).powi(2) + 0.1 * speed * speed + 0.001 * u * u);
            speed = (speed + (3.0 * G / 2.0 * theta.sin() + 3.0 * u) * DT).clamp(-MAX_SPEED, MAX_SPEED);
            theta += speed * DT;
            score += f64::from(reward);
            transitions.push(Transition {
                observation,
                action: vec![u],
                reward,
                next_observation: observe(theta, speed),
            });
        }
        EpisodeResult {
            transitions,
            score,
            collisions: 0,
        }
    }
}
