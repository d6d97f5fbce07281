//! The reward, in one place: eqs. (26)–(29) for every step, the MPC's purely quadratic
//! r̂ (36), and their a-posteriori sums J_n (39) and Ĵ_n (40). Training, evaluation and the
//! live console all score with these functions.

use nalgebra::Point3;
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, positive};

use crate::robot::JointVector;

/// Weights and shape parameters of the reward (paper Table 1; `urdf/params.toml`, `[reward]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RewardParams {
    /// c1: weight of the tracking term r_T.
    pub c1: f64,
    /// c2: weight of the control-effort term r_U.
    pub c2: f64,
    /// c3: weight of the obstacle term r_O.
    pub c3: f64,
    /// δ_T: where the Huber loss (27) turns from quadratic to linear (m).
    pub delta_t: f64,
    /// g: exponent of the obstacle penalty (29).
    pub g: f64,
    /// δ_O: distance scale of the obstacle penalty (29) (m).
    pub delta_o: f64,
}

impl RewardParams {
    /// Every weight and scale positive and finite.
    pub fn validate(&self) -> Result<(), OutOfRange> {
        positive("reward.c1", self.c1, 1e9)?;
        positive("reward.c2", self.c2, 1e9)?;
        positive("reward.c3", self.c3, 1e9)?;
        positive("reward.delta_t", self.delta_t, 10.0)?;
        positive("reward.g", self.g, 100.0)?;
        positive("reward.delta_o", self.delta_o, 10.0)
    }
}

/// The terms of one step's reward.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct RewardTerms {
    /// r = −c1 r_T − c2 r_U − c3 r_O (26).
    pub r: f64,
    /// r_T: Huber loss of the tracking distance (27).
    pub r_t: f64,
    /// r_U = ‖u‖² (28).
    pub r_u: f64,
    /// r_O = (δ_O / (δ_O + d_O))^g (29).
    pub r_o: f64,
    /// r̂ = −c1 ½d² − c2 ‖u‖² (36): the MPC's reward, for Ĵ_n (40).
    pub r_hat: f64,
}

/// r_T (27): ½d² for d < δ_T, δ_T (d − ½δ_T) beyond.
pub fn huber(d: f64, delta_t: f64) -> f64 {
    if d < delta_t {
        0.5 * d * d
    } else {
        delta_t * (d - 0.5 * delta_t)
    }
}

/// r_O (29): 1 at contact (a negative or zero d_O counts as contact), → 0 far away.
pub fn obstacle_penalty(d_o: f64, delta_o: f64, g: f64) -> f64 {
    (delta_o / (delta_o + d_o.max(0.0))).powf(g)
}

impl RewardParams {
    /// The reward r(x_t, u_{t−1}) (26) of reaching `p_e` with reference `p_d` after command
    /// `u`, at distance `d_o` from the nearest obstacle; with r̂ (36) alongside.
    pub fn reward(&self, p_e: &Point3<f64>, p_d: &Point3<f64>, u: &JointVector, d_o: f64) -> RewardTerms {
        let d = (p_e - p_d).norm();
        let r_t = huber(d, self.delta_t);
        let r_u = u.norm_squared();
        let r_o = obstacle_penalty(d_o, self.delta_o, self.g);
        RewardTerms {
            r: -self.c1 * r_t - self.c2 * r_u - self.c3 * r_o,
            r_t,
            r_u,
            r_o,
            r_hat: -self.c1 * 0.5 * d * d - self.c2 * r_u,
        }
    }
}

impl RewardParams {
    /// The reward (26) with r_O (29) evaluated at d_O − `margin` instead: what the NAF learner
    /// is taught with, so that it keeps that much clearance (`[naf] clearance_margin_m`), as the
    /// MPC pads its spheres. J_n and every evaluation score (26) as it is.
    pub fn with_clearance_margin(&self, terms: &RewardTerms, d_o: f64, margin: f64) -> f64 {
        terms.r - self.c3 * (obstacle_penalty(d_o - margin, self.delta_o, self.g) - terms.r_o)
    }
}

/// Running sums J_n = Σ r_t (39) and Ĵ_n = Σ r̂_t (40), undiscounted.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Returns {
    #[serde(rename = "J_n")]
    pub j_n: f64,
    #[serde(rename = "J_hat_n")]
    pub j_hat_n: f64,
}

impl Returns {
    /// Adds one step.
    pub fn add(&mut self, terms: &RewardTerms) {
        self.j_n += terms.r;
        self.j_hat_n += terms.r_hat;
    }
}
