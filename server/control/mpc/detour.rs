//! Over a box rather than round it (the operator profile, issue 37). A hand that passes through
//! a box leaves the MPC a reference it cannot reach; tracking it locally, the plan slides along
//! whichever face is nearest, and when that is the face towards the base the arm winds round
//! behind the box until its base and elbow joints reach their limits, far from the hand when it
//! comes out on the other side. Lifting each predicted reference p̂_d,t+k|t (the targets of
//! (36)) that lies over a box's footprint and below its top to just above the top makes the
//! detour one choice, the same whichever way the hand goes through: over the box, down again
//! where the hand leaves it. Only the MPC's targets move; the hand's reference, and every
//! figure scored against it, stay as they are.

use nalgebra::{Point3, Vector2};
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, positive, within};
use crate::scene::Scene;

/// How the operator profile's MPC goes over boxes (`[profile.teleop.mpc.over_boxes]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverBoxes {
    /// Height (m) of a lifted target above a box's top, and how near (horizontally) its
    /// footprint a target counts as over it: the tool's sphere and the MPC's clearance.
    pub clearance_m: f64,
    /// Width (m) of the band at the edge of that grown footprint, inside it, across which the
    /// lift fades from whole to none, so that the targets move continuously with the hand.
    pub fade_m: f64,
    /// A box whose lifted target would stand higher than this (m, base frame) is left to the
    /// local plan: a tall post is gone round, not over.
    pub highest_m: f64,
}

impl OverBoxes {
    pub fn validate(&self, section: &str) -> Result<(), OutOfRange> {
        within(&format!("{section}.clearance_m"), self.clearance_m, 0.0..=0.5)?;
        positive(&format!("{section}.fade_m"), self.fade_m, self.clearance_m.max(1e-3))?;
        within(&format!("{section}.highest_m"), self.highest_m, -2.0..=2.0)
    }

    /// The target the MPC tracks for the reference `p`, `ahead` seconds from `now` (each box
    /// where its velocity in `now` takes it then, as the constraints predict it).
    pub fn lift(&self, p: Point3<f64>, now: &Scene, ahead: f64) -> Point3<f64> {
        let mut target = p;
        for b in &now.boxes {
            let center = b.center + b.velocity * ahead;
            let half = b.half_extents();
            let over = center.z + half.z + self.clearance_m;
            if over > self.highest_m || target.z >= over {
                continue;
            }
            // How far outside the footprint grown by (clearance − fade) the target is.
            let grown = Vector2::new(half.x, half.y).add_scalar(self.clearance_m - self.fade_m);
            let offset = (target.xy() - center.xy()).abs() - grown;
            let outside = offset.map(|v| v.max(0.0)).norm();
            let share = (1.0 - outside / self.fade_m).clamp(0.0, 1.0);
            target.z += (over - target.z) * share;
        }
        target
    }
}
