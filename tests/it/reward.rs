//! The reward (26)–(29), r̂ (36) and the sums (39)–(40) against hand-computed values.

use nalgebra::Point3;
use shared_control::control::reward::{Returns, huber, obstacle_penalty};
use shared_control::control::{RewardParams, RewardTerms};
use shared_control::robot::JointVector;

fn table1() -> RewardParams {
    crate::common::setup().params.reward
}

#[test]
fn defaults_are_table_1() {
    let p = table1();
    assert_eq!(
        (p.c1, p.c2, p.c3, p.delta_t, p.g, p.delta_o),
        (1000.0, 200.0, 60.0, 0.1, 8.0, 0.1)
    );
    let setup = crate::common::setup();
    assert_eq!(setup.params.episode.time_step_s, 0.05);
    assert_eq!(setup.params.episode.training_steps, 360);
}

#[test]
fn one_step_by_hand() {
    // d = 0.05 (3-4-5 triangle) < δ_T: r_T = ½ 0.05² = 0.00125.
    // u = (0.1, 0.2, 0, …): r_U = 0.01 + 0.04 = 0.05.
    // d_O = 0.1 = δ_O: r_O = (0.1 / 0.2)^8 = 1/256.
    let terms = table1().reward(
        &Point3::new(0.0, 0.0, 0.0),
        &Point3::new(0.03, 0.04, 0.0),
        &JointVector::new(0.1, 0.2, 0.0, 0.0, 0.0, 0.0),
        0.1,
    );
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(terms.r_t, 0.00125), "{terms:?}");
    assert!(close(terms.r_u, 0.05), "{terms:?}");
    assert!(close(terms.r_o, 1.0 / 256.0), "{terms:?}");
    // r = −1000·0.00125 − 200·0.05 − 60/256 = −1.25 − 10 − 0.234375.
    assert!(close(terms.r, -11.484375), "{terms:?}");
    // r̂ = −1000·½·0.05² − 200·0.05 = −11.25.
    assert!(close(terms.r_hat, -11.25), "{terms:?}");
}

#[test]
fn huber_is_quadratic_then_linear_and_continuous() {
    assert!((huber(0.3, 0.1) - 0.1 * (0.3 - 0.05)).abs() < 1e-15);
    assert!((huber(0.04, 0.1) - 0.0008).abs() < 1e-15);
    let (below, above) = (huber(0.1 - 1e-9, 0.1), huber(0.1 + 1e-9, 0.1));
    assert!((below - above).abs() < 1e-9 && (huber(0.1, 0.1) - 0.005).abs() < 1e-15);
    // Far from the reference the reward grows linearly, not quadratically, with the error.
    let r = table1().reward(
        &Point3::origin(),
        &Point3::new(1.0, 0.0, 0.0),
        &JointVector::zeros(),
        f64::INFINITY,
    );
    assert!((r.r - (-1000.0 * 0.1 * 0.95)).abs() < 1e-9, "{r:?}");
    assert!((r.r_hat - (-500.0)).abs() < 1e-9, "{r:?}");
}

#[test]
fn obstacle_penalty_is_one_at_contact_and_vanishes_far_away() {
    assert_eq!(obstacle_penalty(0.0, 0.1, 8.0), 1.0);
    assert_eq!(obstacle_penalty(-0.05, 0.1, 8.0), 1.0, "penetration counts as contact");
    assert_eq!(obstacle_penalty(f64::INFINITY, 0.1, 8.0), 0.0);
    assert!((obstacle_penalty(0.3, 0.1, 8.0) - 0.25f64.powi(8)).abs() < 1e-18);
    assert!(obstacle_penalty(0.01, 0.1, 8.0) > obstacle_penalty(0.02, 0.1, 8.0));
}

#[test]
fn returns_sum_without_discount() {
    let mut returns = Returns::default();
    for r in [-1.0, -2.5, -0.5] {
        returns.add(&RewardTerms {
            r,
            r_hat: 2.0 * r,
            ..RewardTerms::default()
        });
    }
    assert_eq!((returns.j_n, returns.j_hat_n), (-4.0, -8.0));
}
