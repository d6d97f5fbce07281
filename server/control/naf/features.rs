//! What the policy sees of the state x = {q, p_e, p_d, O} (eq. 24), in one of two layouts a
//! policy file names ([`FeatureLayout`]):
//!
//! - `paper` (18 numbers): the joints, the tool and reference positions, their difference
//!   (redundant, but it spares the network learning a subtraction), and the obstacle as the
//!   first box's centre (the paper kept feeding the box centre although its box did not move).
//!   A policy trained on the paper's scene; it cannot see a second box.
//! - `scene` (15 + 3 × 13 numbers): the same 15 of the arm and the reference, then
//!   [`BOX_SLOTS`] fixed slots for the boxes nearest the tool, each with a presence flag, the
//!   box's centre, half-extents and velocity, and the offset from its nearest point to the tool.
//!   Empty slots hold the normalisation's means (they normalise to zeros, flag 0). What the
//!   scene-aware policy (issue 20) is trained on: random scenes, some moving.
//! - `links` (`scene`'s 54 + 7 × 4 numbers): also, for [`ARM_POINTS`] points along the arm (the
//!   joints from the shoulder lift to the last wrist, and the middles of the upper arm and the
//!   forearm), the distance to the nearest box and the direction away from it: most contacts of a
//!   policy that sees only the tool's offsets are the elbow's and the wrists'.
//!
//! Normalised with fixed statistics stored with the policy ([`normalisation`]).

use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::control::Observation;
use crate::robot::{Arm, ArmPose, JointVector};
use crate::scene::Scene;

/// Which features a policy was trained on (`features` in `policy.json`; `paper` when absent, as
/// in every policy made before the scene-aware layout existed).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FeatureLayout {
    #[default]
    Paper,
    Scene,
    Links,
}

/// Numbers of the arm and the reference: q, p_e, p_d, p_d − p_e.
const ARM_FEATURES: usize = 15;
/// Box slots of the `scene` layout.
pub const BOX_SLOTS: usize = 3;
/// Numbers per slot: presence, centre, half-extents, velocity, tool offset from the box.
const SLOT_FEATURES: usize = 13;

/// Length of the paper's feature vector.
pub const FEATURES: usize = 18;

/// Points along the arm whose clearance the `links` layout holds, and numbers per point
/// (distance, direction).
pub const ARM_POINTS: usize = 7;
const POINT_FEATURES: usize = 4;
/// Distances are clipped to this (m): a box farther than it is as good as none.
const POINT_RANGE_M: f64 = 0.3;

/// The middle of the workspace in front of the robot (m) and the spread positions are scaled by.
const WORKSPACE: [f32; 3] = [0.45, 0.15, 0.25];
const POSITION_SCALE: f32 = 0.3;
/// Scales of the tracking error (m), of box half-extents (m), of box speeds (m/s) and of the
/// tool's offset from a box (m).
const ERROR_SCALE: f32 = 0.1;
const HALF_EXTENT_SCALE: f32 = 0.1;
const SPEED_SCALE: f32 = 0.2;
const OFFSET_SCALE: f32 = 0.3;

impl FeatureLayout {
    /// Length of the feature vector.
    pub const fn width(self) -> usize {
        match self {
            Self::Paper => FEATURES,
            Self::Scene => ARM_FEATURES + BOX_SLOTS * SLOT_FEATURES,
            Self::Links => ARM_FEATURES + BOX_SLOTS * SLOT_FEATURES + ARM_POINTS * POINT_FEATURES,
        }
    }

    /// The raw features of `arm` at `q` with its tool at `p_e`, the reference `p_d` and the
    /// scene `now` (at this instant), into `out` (cleared first; no allocation once it has grown).
    pub fn write(
        self,
        arm: &Arm,
        q: &JointVector,
        p_e: &Point3<f64>,
        p_d: &Point3<f64>,
        now: &Scene,
        out: &mut Vec<f32>,
    ) {
        out.clear();
        let error = p_d - p_e;
        let state = q.iter().chain(p_e.iter()).chain(p_d.iter()).chain(error.iter());
        out.extend(state.map(|v| *v as f32));
        match self {
            Self::Paper => {
                let obstacle = now.boxes.first().map_or(Point3::origin(), |b| b.center);
                out.extend(obstacle.iter().map(|v| *v as f32));
            }
            Self::Scene | Self::Links => {
                // The boxes nearest the tool, nearest first.
                let mut nearest: [(f64, usize); crate::scene::MAX_BOXES] =
                    [(f64::INFINITY, usize::MAX); crate::scene::MAX_BOXES];
                for (slot, (i, b)) in nearest.iter_mut().zip(now.boxes.iter().enumerate()) {
                    *slot = (b.distance_and_direction(p_e).0, i);
                }
                nearest.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
                for &(_, i) in nearest.iter().take(BOX_SLOTS) {
                    match now.boxes.get(i) {
                        Some(b) => {
                            let (distance, direction) = b.distance_and_direction(p_e);
                            let offset: Vector3<f64> = direction * distance;
                            out.push(1.0);
                            let half = b.half_extents();
                            let values = b
                                .center
                                .iter()
                                .chain(half.iter())
                                .chain(b.velocity.iter())
                                .chain(offset.iter());
                            out.extend(values.map(|v| *v as f32));
                        }
                        None => {
                            out.push(0.0);
                            out.extend(WORKSPACE);
                            out.extend([0.0; 9]);
                        }
                    }
                }
                if self == Self::Links {
                    for point in arm_points(arm, q) {
                        let nearest = now
                            .boxes
                            .iter()
                            .map(|b| b.distance_and_direction(&point))
                            .min_by(|a, b| a.0.total_cmp(&b.0));
                        let (distance, away) = match nearest {
                            Some((d, n)) if d < POINT_RANGE_M => (d, n),
                            _ => (POINT_RANGE_M, Vector3::zeros()),
                        };
                        out.push(distance as f32);
                        out.extend(away.iter().map(|v| *v as f32));
                    }
                }
            }
        }
    }

    /// The groups of features of different things, by name and indices: what the
    /// out-of-distribution monitor fits a mixture to each of ([`super::monitor::OodMonitor`]),
    /// `all` of them together first.
    pub fn groups(self) -> [(&'static str, std::ops::Range<usize>); 5] {
        [
            ("all", 0..self.width()),
            ("arm", 0..9),
            ("reference", 9..12),
            ("error", 12..ARM_FEATURES),
            ("obstacles", ARM_FEATURES..self.width()),
        ]
    }

    /// The raw features of a controller observation of `arm`.
    pub fn of_observation(self, arm: &Arm, obs: &Observation<'_>, out: &mut Vec<f32>) {
        self.write(arm, &obs.q, &obs.p_e, &obs.p_d, obs.scene, out);
    }

    /// Fixed normalisation (mean, scale): joints around `home` with 1 rad scale, positions
    /// around the middle of the workspace with 0.3 m, the tracking error with 0.1 m; a slot's
    /// flag as it is, half-extents with 0.1 m, speeds with 0.2 m/s, offsets with 0.3 m.
    pub fn normalisation(self, home: &JointVector) -> (Vec<f32>, Vec<f32>) {
        let mut mean: Vec<f32> = home.iter().map(|v| *v as f32).collect();
        let mut scale = vec![1.0f32; 6];
        let mut add = |centre: &[f32], spread: f32| {
            mean.extend(centre);
            scale.extend(std::iter::repeat_n(spread, centre.len()));
        };
        add(&WORKSPACE, POSITION_SCALE);
        add(&WORKSPACE, POSITION_SCALE);
        add(&[0.0; 3], ERROR_SCALE);
        match self {
            Self::Paper => add(&WORKSPACE, POSITION_SCALE),
            Self::Scene | Self::Links => {
                for _ in 0..BOX_SLOTS {
                    // The presence flag, as it is.
                    add(&[0.0], 1.0);
                    add(&WORKSPACE, POSITION_SCALE);
                    add(&[0.0; 3], HALF_EXTENT_SCALE);
                    add(&[0.0; 3], SPEED_SCALE);
                    add(&[0.0; 3], OFFSET_SCALE);
                }
                if self == Self::Links {
                    for _ in 0..ARM_POINTS {
                        // Distances around the middle of their range, directions as they are.
                        add(&[(POINT_RANGE_M / 2.0) as f32], (POINT_RANGE_M / 2.0) as f32);
                        add(&[0.0; 3], 1.0);
                    }
                }
            }
        }
        (mean, scale)
    }
}

/// The [`ARM_POINTS`] points of `arm` at `q` whose clearance the `links` layout holds: the
/// joints from the shoulder lift to the last wrist, then the middles of the upper arm (shoulder
/// lift to elbow) and the forearm (elbow to the first wrist).
fn arm_points(arm: &Arm, q: &JointVector) -> [Point3<f64>; ARM_POINTS] {
    thread_local! {
        /// The pose the points are read from, kept per thread: a learned lane computes them
        /// every control tick, and its thread should not allocate one each time.
        static POSE: std::cell::RefCell<ArmPose> = std::cell::RefCell::new(ArmPose::default());
    }
    let [lift, elbow, wrist_1, wrist_2, wrist_3] = POSE.with_borrow_mut(|pose| {
        arm.pose_into(q, pose);
        [1, 2, 3, 4, 5].map(|dof| arm.joint_axis(pose, dof).0)
    });
    [
        lift,
        elbow,
        wrist_1,
        wrist_2,
        wrist_3,
        nalgebra::center(&lift, &elbow),
        nalgebra::center(&elbow, &wrist_1),
    ]
}
