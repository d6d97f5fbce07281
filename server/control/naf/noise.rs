//! Ornstein–Uhlenbeck exploration noise (Table 1: "noise type Ornstein–Uhlenbeck, noise scale
//! 1, noise decay factor 0.01"): temporally correlated, so that the arm explores whole motions
//! rather than jittering. x ← x − θx + σε, ε ~ N(0, 1), per action dimension; the trainer
//! multiplies the sample by `scale · e^(−decay · episode)`.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// OU process state, one value per action dimension.
#[derive(Debug, Clone)]
pub struct OrnsteinUhlenbeck {
    theta: f32,
    sigma: f32,
    state: Vec<f32>,
}

impl OrnsteinUhlenbeck {
    pub fn new(dim: usize, theta: f32, sigma: f32) -> Self {
        Self {
            theta,
            sigma,
            state: vec![0.0; dim],
        }
    }

    /// Back to zero, at the start of an episode.
    pub fn reset(&mut self) {
        self.state.fill(0.0);
    }

    /// Advances the process one step and returns its state.
    pub fn sample(&mut self, rng: &mut ChaCha8Rng) -> &[f32] {
        for x in &mut self.state {
            // Box–Muller: one standard normal from two uniforms.
            let (u1, u2): (f32, f32) = (rng.random::<f32>().max(1e-7), rng.random());
            let normal = (-2.0 * u1.ln()).sqrt() * (std::f32::consts::TAU * u2).cos();
            *x += -self.theta * *x + self.sigma * normal;
        }
        &self.state
    }
}
