//! Prediction of the operator's reference over the MPC horizon, p̂_d,t+k|t, k = 1..N. The
//! paper's choice is model-based: the hand keeps its current direction and speed, both
//! estimated from the last measured samples ("Model predictive control approach").

use std::collections::VecDeque;

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

/// How the reference is extrapolated over the horizon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PredictorKind {
    /// Rectilinear motion at the velocity fitted to the last samples (the paper's).
    ConstantVelocity,
    /// The hand stays where it is.
    Hold,
}

/// Extrapolates the reference from the samples seen so far.
#[derive(Debug, Clone)]
pub struct ReferencePredictor {
    kind: PredictorKind,
    window: usize,
    period: f64,
    recent: VecDeque<Point3<f64>>,
}

impl ReferencePredictor {
    /// A predictor fitting its velocity over the last `window` samples (≥ 2), one every
    /// `period` seconds.
    pub fn new(kind: PredictorKind, window: usize, period: f64) -> Self {
        let window = window.max(2);
        Self {
            kind,
            window,
            period,
            recent: VecDeque::with_capacity(window),
        }
    }

    /// Forgets the samples of the previous episode.
    pub fn reset(&mut self) {
        self.recent.clear();
    }

    /// Takes the reference measured at this tick.
    pub fn observe(&mut self, p_d: Point3<f64>) {
        if self.recent.len() == self.window {
            self.recent.pop_front();
        }
        self.recent.push_back(p_d);
    }

    /// The reference velocity: least-squares slope of the recent samples against time
    /// (which averages the tremor out better than a two-point difference).
    pub fn velocity(&self) -> Vector3<f64> {
        let n = self.recent.len();
        if self.kind == PredictorKind::Hold || n < 2 {
            return Vector3::zeros();
        }
        let mean_t = (n - 1) as f64 / 2.0;
        let mean_p = self.recent.iter().fold(Vector3::zeros(), |acc, p| acc + p.coords) / n as f64;
        let (mut num, mut den) = (Vector3::zeros(), 0.0);
        for (i, p) in self.recent.iter().enumerate() {
            let dt = i as f64 - mean_t;
            num += (p.coords - mean_p) * dt;
            den += dt * dt;
        }
        num / (den * self.period)
    }

    /// p̂_d `ahead_s` seconds after the latest sample.
    pub fn predict(&self, velocity: &Vector3<f64>, ahead_s: f64) -> Point3<f64> {
        let last = self.recent.back().copied().unwrap_or_else(Point3::origin);
        last + velocity * ahead_s
    }
}
