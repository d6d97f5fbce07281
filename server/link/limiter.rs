//! The last safety gate before an arm: every joint-speed command is clamped to the joint speed
//! limit, to a change per period within the acceleration limit, and so that no joint is driven
//! past its position limit within one period. Non-finite commands become 0.

use crate::robot::{JointLimits, JointVector};

/// Clamps successive joint-speed commands, remembering the last one sent.
#[derive(Debug, Clone)]
pub struct CommandLimiter {
    limits: JointLimits,
    period: f64,
    last: JointVector,
}

impl CommandLimiter {
    /// A limiter for commands sent every `period` seconds, starting from rest.
    pub fn new(limits: JointLimits, period: f64) -> Self {
        Self {
            limits,
            period,
            last: JointVector::zeros(),
        }
    }

    /// The command to send instead of `requested`, with the arm at `q`.
    pub fn clamp(&mut self, requested: &JointVector, q: &JointVector) -> JointVector {
        let l = &self.limits;
        let mut out = JointVector::zeros();
        for i in 0..out.len() {
            let mut v = if requested[i].is_finite() { requested[i] } else { 0.0 };
            v = v.clamp(-l.velocity[i], l.velocity[i]);
            // Do not cross a position limit within one period.
            let room_up = ((l.upper[i] - q[i]) / self.period).max(0.0);
            let room_down = ((l.lower[i] - q[i]) / self.period).min(0.0);
            v = v.clamp(room_down, room_up);
            let max_dv = l.acceleration[i] * self.period;
            out[i] = v.clamp(self.last[i] - max_dv, self.last[i] + max_dv);
        }
        self.last = out;
        out
    }

    /// Forgets the last command, as after the arm has come to rest.
    pub fn reset(&mut self) {
        self.last = JointVector::zeros();
    }
}
