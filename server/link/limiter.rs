//! The clamp on either side of a command's filter ([`super::CommandPipe`]): every joint-speed
//! command is kept inside the joint speed limit, short of the position limits within the time it
//! covers, and (the second time, against the command sent before it) within one
//! acceleration-limited change. Non-finite commands become 0.

use crate::robot::{JointLimits, JointVector};

/// Clamps joint-speed commands to an arm's limits. It keeps no history: the command sent before
/// is the caller's ([`super::CommandPipe`] holds it).
#[derive(Debug, Clone)]
pub struct CommandLimiter {
    limits: JointLimits,
}

impl CommandLimiter {
    pub fn new(limits: JointLimits) -> Self {
        Self { limits }
    }

    /// `requested` inside the speed limits and short of the position limits within `dt` s, with
    /// the arm at `q`: the clamp before a filter, which needs no history.
    pub fn bound(&self, requested: &JointVector, q: &JointVector, dt: f64) -> JointVector {
        let l = &self.limits;
        JointVector::from_fn(|i, _| {
            let v = if requested[i].is_finite() { requested[i] } else { 0.0 };
            let v = v.clamp(-l.velocity[i], l.velocity[i]);
            // Do not cross a position limit within `dt`.
            let room_up = ((l.upper[i] - q[i]) / dt).max(0.0);
            let room_down = ((l.lower[i] - q[i]) / dt).min(0.0);
            v.clamp(room_down, room_up)
        })
    }

    /// [`CommandLimiter::bound`] over `runs_for` s, then within one acceleration-limited change
    /// over `since_last` s of `last`, the command sent before.
    pub fn within_reach(
        &self,
        requested: &JointVector,
        q: &JointVector,
        last: &JointVector,
        since_last: f64,
        runs_for: f64,
    ) -> JointVector {
        let bounded = self.bound(requested, q, runs_for);
        JointVector::from_fn(|i, _| {
            let max_dv = self.limits.acceleration[i] * since_last;
            bounded[i].clamp(last[i] - max_dv, last[i] + max_dv)
        })
    }
}
