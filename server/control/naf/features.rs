//! What the policy sees of the state x = {q, p_e, p_d, O} (eq. 24): the joints, the tool and
//! reference positions, their difference (redundant, but it spares the network learning a
//! subtraction), and the obstacle, as the box centre (the paper kept feeding the box centre
//! although its box did not move). 18 numbers, normalised with fixed statistics stored with the
//! policy.

use nalgebra::Point3;

use crate::control::Observation;
use crate::robot::JointVector;

/// Length of the feature vector.
pub const FEATURES: usize = 18;

/// The raw features of an observation; `obstacle` is the box centre (the origin with no box).
pub fn features(q: &JointVector, p_e: &Point3<f64>, p_d: &Point3<f64>, obstacle: &Point3<f64>) -> [f32; FEATURES] {
    let mut out = [0.0f32; FEATURES];
    let error = p_d - p_e;
    let values = q
        .iter()
        .chain(p_e.iter())
        .chain(p_d.iter())
        .chain(error.iter())
        .chain(obstacle.iter());
    for (slot, v) in out.iter_mut().zip(values) {
        *slot = *v as f32;
    }
    out
}

/// The features of a controller observation.
pub fn of_observation(obs: &Observation<'_>) -> [f32; FEATURES] {
    let obstacle = obs.scene.boxes.first().map_or(Point3::origin(), |b| b.center);
    features(&obs.q, &obs.p_e, &obs.p_d, &obstacle)
}

/// Fixed normalisation: joints around `home` with 1 rad scale, positions around the middle
/// of the workspace in front of the robot with 0.3 m scale, the tracking error with 0.1 m.
pub fn normalisation(home: &JointVector) -> (Vec<f32>, Vec<f32>) {
    let workspace = [0.45f32, 0.15, 0.25];
    let mut mean: Vec<f32> = home.iter().map(|v| *v as f32).collect();
    let mut scale = vec![1.0f32; 6];
    for (centre, spread) in [(workspace, 0.3f32), (workspace, 0.3), ([0.0; 3], 0.1), (workspace, 0.3)] {
        mean.extend(centre);
        scale.extend([spread; 3]);
    }
    (mean, scale)
}
