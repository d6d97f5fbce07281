//! `direct`: the "no shared control" baseline. Tracks p_d with the end-effector as closely as
//! the joint speed limits allow, ignoring every obstacle: damped least squares on the position
//! Jacobian, u = Jᵀ(JJᵀ + λ²I)⁻¹ (ṗ_d + k (p_d − p_e)), scaled down uniformly when a joint would
//! exceed its speed limit (so that the Cartesian direction is kept).

use std::sync::Arc;

use nalgebra::{Matrix3, Point3};
use serde::{Deserialize, Serialize};

use super::{Controller, Observation};
use crate::robot::{Arm, JointVector};

/// Gains of the baseline (`urdf/params.toml`, `[direct]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectParams {
    /// k: proportional gain on the position error (1/s).
    pub gain: f64,
    /// λ: damping of the least-squares inverse (m), which keeps speeds bounded near
    /// singularities.
    pub damping: f64,
}

impl DirectParams {
    pub fn validate(&self) -> Result<(), crate::checks::OutOfRange> {
        crate::checks::positive("direct.gain", self.gain, 1e3)?;
        crate::checks::positive("direct.damping", self.damping, 10.0)
    }
}

/// Damped-least-squares tracking that ignores obstacles.
pub struct DirectIk {
    arm: Arc<Arm>,
    params: DirectParams,
    period: f64,
    previous_reference: Option<Point3<f64>>,
}

impl DirectIk {
    /// The baseline for `arm`, ticked every `period` seconds.
    pub fn new(arm: Arc<Arm>, params: DirectParams, period: f64) -> Self {
        Self {
            arm,
            params,
            period,
            previous_reference: None,
        }
    }
}

impl Controller for DirectIk {
    fn name(&self) -> &str {
        "direct"
    }

    fn reset(&mut self) {
        self.previous_reference = None;
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        // Feed-forward of the reference velocity, estimated from the last two samples.
        let feed_forward = self
            .previous_reference
            .map_or(nalgebra::Vector3::zeros(), |p| (obs.p_d - p) / self.period);
        self.previous_reference = Some(obs.p_d);
        let v = feed_forward + (obs.p_d - obs.p_e) * self.params.gain;

        let j = self.arm.jacobian(&obs.q);
        let damped = j * j.transpose() + Matrix3::identity() * self.params.damping.powi(2);
        let Some(inverse) = damped.try_inverse() else {
            return JointVector::zeros();
        };
        let u = j.transpose() * (inverse * v);
        let limits = &self.arm.limits().velocity;
        let excess = (0..u.len()).map(|i| u[i].abs() / limits[i]).fold(1.0, f64::max);
        u / excess
    }
}
