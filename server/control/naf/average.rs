//! The policy that is shipped: the average of μ's weights over the last episodes of training
//! (stochastic weight averaging, Izmailov et al. 2018), not μ as the last update left it.
//!
//! With Table 1's constant learning rate, μ keeps moving after the learning curve has levelled
//! off: policies 50 episodes apart differ in how close they take the wrist to the box. Their
//! average sits in the middle of that wander. On the validation traces, in every run tried, it
//! collided no more often than the final μ and scored a better J_n (closing note of issue 4).
//! Exploration and the learning curve are unaffected: episodes are played by the current μ.

use nalgebra::{DMatrix, DVector};

/// A running mean of μ's layers, one sample per episode.
#[derive(Debug, Clone, Default)]
pub struct PolicyAverage {
    layers: Vec<(DMatrix<f32>, DVector<f32>)>,
    samples: usize,
}

impl PolicyAverage {
    /// An average that continues from `layers`, the mean of `samples` policies.
    pub fn resume(layers: Vec<(DMatrix<f32>, DVector<f32>)>, samples: usize) -> Self {
        Self { layers, samples }
    }

    /// Adds one policy's weights (of the same architecture as the ones before).
    pub fn add(&mut self, layers: &[(DMatrix<f32>, DVector<f32>)]) {
        self.samples += 1;
        if self.samples == 1 {
            self.layers = layers.to_vec();
            return;
        }
        let weight = 1.0 / self.samples as f32;
        for ((w, b), (new_w, new_b)) in self.layers.iter_mut().zip(layers) {
            *w += (new_w - &*w) * weight;
            *b += (new_b - &*b) * weight;
        }
    }

    /// Policies averaged so far.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The mean weights, layer by layer; empty before the first sample.
    pub fn layers(&self) -> &[(DMatrix<f32>, DVector<f32>)] {
        &self.layers
    }
}
