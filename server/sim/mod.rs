//! The simulated UR5: what a UR controller does with a joint-speed reference (URScript
//! `speedj`), at the level of detail the controllers can feel.
//!
//! Model, per joint i, integrated in sub-steps of `substep_s` (2 ms, the e-Series servo rate)
//! inside every control tick:
//! 1. the reference is clamped to the joint speed limit: r = clamp(q̇_d, ±v_max);
//! 2. a first-order lag with time constant `lag_s` stands for the controller's trajectory
//!    generator and communication delay: w ← w + (r − w)(1 − e^(−h/τ));
//! 3. the joint speed follows w with bounded acceleration: q̇ ← q̇ + clamp(w − q̇, ±a_max h);
//! 4. q ← q + q̇ h; at a position limit the joint stops (q̇ = 0 in the blocked direction).
//!
//! Joints are independent (speedj scales the other joints to the leading axis; with the
//! acceleration limit rarely active at teleoperation speeds the difference is small and this
//! keeps the model per-joint). No dynamics beyond that: UR's joint servos track speed
//! references stiffly, which is what speedj is for.

use serde::{Deserialize, Serialize};

use crate::robot::{JointLimits, JointVector};

/// Parameters of the servo model (defaults in `urdf/params.toml`, section `[servo]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ServoParams {
    /// Integration sub-step h (s).
    pub substep_s: f64,
    /// Time constant τ of the lag between reference and joint-speed target (s).
    pub lag_s: f64,
}

impl ServoParams {
    /// A sub-step that divides a control period of `period` s at least once, and a lag below a
    /// second.
    pub fn validate(&self, period: f64) -> Result<(), crate::checks::OutOfRange> {
        crate::checks::positive("servo.substep_s", self.substep_s, period)?;
        crate::checks::positive("servo.lag_s", self.lag_s, 1.0)
    }
}

/// The simulated arm's state and servo.
#[derive(Debug, Clone)]
pub struct Ur5Sim {
    limits: JointLimits,
    params: ServoParams,
    t: f64,
    q: JointVector,
    qd: JointVector,
    lagged: JointVector,
    reference: JointVector,
}

impl Ur5Sim {
    /// An arm at rest at `q` (brought inside the position limits), time 0.
    pub fn new(limits: JointLimits, params: ServoParams, q: JointVector) -> Self {
        let q = limits.clamp_position(&q);
        Self {
            limits,
            params,
            t: 0.0,
            q,
            qd: JointVector::zeros(),
            lagged: JointVector::zeros(),
            reference: JointVector::zeros(),
        }
    }

    /// An arm at `q` moving at `qd`, its servo settled on that speed (its reference and lagged
    /// speed both `qd`), time 0: a branch from another run's state.
    pub fn moving(limits: JointLimits, params: ServoParams, q: JointVector, qd: JointVector) -> Self {
        let qd = qd.zip_map(&limits.velocity, |v, limit| {
            if v.is_finite() { v.clamp(-limit, limit) } else { 0.0 }
        });
        Self {
            qd,
            lagged: qd,
            reference: qd,
            ..Self::new(limits, params, q)
        }
    }

    /// Sets the joint-speed reference q̇_d (rad/s) the servo tracks from now on, as `speedj`
    /// does. Non-finite components are taken as 0.
    pub fn set_speed_reference(&mut self, qd: &JointVector) {
        self.reference = qd.map(|v| if v.is_finite() { v } else { 0.0 });
    }

    /// Advances the simulation by `dt` seconds, in whole sub-steps (at least one).
    pub fn advance(&mut self, dt: f64) {
        let steps = (dt / self.params.substep_s).round().max(1.0) as usize;
        let h = dt / steps as f64;
        let blend = 1.0 - (-h / self.params.lag_s.max(1e-9)).exp();
        let target = self.reference.zip_map(&self.limits.velocity, |r, v| r.clamp(-v, v));
        for _ in 0..steps {
            self.lagged += (target - self.lagged) * blend;
            for i in 0..self.q.len() {
                let max_dv = self.limits.acceleration[i] * h;
                self.qd[i] += (self.lagged[i] - self.qd[i]).clamp(-max_dv, max_dv);
                self.q[i] += self.qd[i] * h;
                if self.q[i] <= self.limits.lower[i] {
                    self.q[i] = self.limits.lower[i];
                    self.qd[i] = self.qd[i].max(0.0);
                } else if self.q[i] >= self.limits.upper[i] {
                    self.q[i] = self.limits.upper[i];
                    self.qd[i] = self.qd[i].min(0.0);
                }
            }
        }
        self.t += dt;
    }

    /// Simulated time since start (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Measured joint positions (rad).
    pub fn q(&self) -> JointVector {
        self.q
    }

    /// Measured joint speeds (rad/s).
    pub fn qd(&self) -> JointVector {
        self.qd
    }
}
