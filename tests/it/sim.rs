//! The simulated UR5 servo and the command limiter in front of it.

use shared_control::link::{CommandLimiter, RobotLink, SimLink};
use shared_control::robot::JointVector;
use shared_control::sim::Ur5Sim;

use crate::common::setup;

#[test]
fn servo_reaches_the_reference_with_bounded_acceleration_and_a_lag() {
    let s = setup();
    let limits = s.arm.limits().clone();
    let mut sim = Ur5Sim::new(limits.clone(), s.params.servo, s.params.episode.home);
    let reference = JointVector::new(1.0, -0.5, 0.8, 0.0, 0.3, -2.0);
    sim.set_speed_reference(&reference);
    let mut previous = sim.qd();
    let h = s.params.servo.substep_s;
    let mut first_tick = None;
    for k in 0..500 {
        sim.advance(h);
        let dv = (sim.qd() - previous).abs();
        for i in 0..6 {
            assert!(
                dv[i] <= limits.acceleration[i] * h + 1e-12,
                "joint {i} accelerated by {} in one sub-step",
                dv[i]
            );
        }
        if first_tick.is_none() && (sim.qd() - reference).norm() < 1e-3 {
            first_tick = Some(k + 1);
        }
        previous = sim.qd();
    }
    let reached = first_tick.expect("the reference speed is reached") as f64 * h;
    // Joint 6 changes by 2 rad/s: at 12 rad/s² that takes 1/6 s, and the lag hides under it.
    assert!(
        (2.0 / 12.0 - 1e-9..0.25).contains(&reached),
        "reached after {reached} s"
    );
    assert!((sim.qd() - reference).norm() < 1e-6);

    // A small step does not touch the acceleration bound: a first-order lag, 63 % after τ.
    let mut sim = Ur5Sim::new(limits, s.params.servo, s.params.episode.home);
    sim.set_speed_reference(&JointVector::repeat(0.01));
    sim.advance(s.params.servo.lag_s);
    let fraction = sim.qd()[0] / 0.01;
    assert!(
        (fraction - (1.0 - (-1.0f64).exp())).abs() < 0.08,
        "{fraction} of the step after one time constant"
    );
}

#[test]
fn servo_clamps_speed_and_stops_at_position_limits() {
    let s = setup();
    let limits = s.arm.limits().clone();
    let mut start = s.params.episode.home;
    start[2] = limits.upper[2] - 0.05;
    let mut sim = Ur5Sim::new(limits.clone(), s.params.servo, start);
    sim.set_speed_reference(&JointVector::new(10.0, f64::NAN, 1.0, 0.0, 0.0, 0.0));
    for _ in 0..50 {
        sim.advance(0.05);
        assert!(sim.qd()[0] <= limits.velocity[0] + 1e-12);
        assert!(sim.q()[2] <= limits.upper[2]);
        assert!(sim.q().iter().all(|v| v.is_finite()));
    }
    assert_eq!(sim.q()[2], limits.upper[2]);
    assert_eq!(sim.qd()[2], 0.0);
    assert_eq!(sim.qd()[1], 0.0, "NaN reference is taken as 0");
    assert!((sim.time() - 2.5).abs() < 1e-9);
}

#[test]
fn limiter_clamps_speed_acceleration_and_position() {
    let s = setup();
    let limits = s.arm.limits().clone();
    let period = 0.05;
    let limiter = CommandLimiter::new(limits.clone());
    let q = s.params.episode.home;
    let rest = JointVector::zeros();
    let first = limiter.within_reach(&JointVector::repeat(100.0), &q, &rest, period, period);
    // From rest the first command may change by a·τs = 0.6 rad/s.
    assert!((first - JointVector::repeat(12.0 * period)).norm() < 1e-12, "{first}");
    let mut sent = first;
    for _ in 0..20 {
        sent = limiter.within_reach(&JointVector::repeat(-100.0), &q, &sent, period, period);
    }
    assert!((sent - -limits.velocity).norm() < 1e-12, "{sent}");
    // Next to the elbow's upper limit, a positive speed is cut to what one period leaves.
    let mut near = q;
    near[2] = limits.upper[2] - 0.01;
    let cut = limiter.within_reach(
        &JointVector::new(0.0, 0.0, 0.5, 0.0, 0.0, 0.0),
        &near,
        &rest,
        period,
        period,
    );
    assert!((cut[2] - 0.2).abs() < 1e-9, "{cut}");
    let stopped = limiter.within_reach(&JointVector::from_element(f64::NAN), &near, &cut, period, period);
    assert!(stopped.iter().all(|v| v.is_finite()));
}

#[test]
fn sim_link_sends_only_clamped_commands_and_stops() {
    let s = setup();
    let mut link = SimLink::new(s.arm.limits().clone(), s.params.servo, 0.05, s.params.episode.home);
    let sent = link.command(&JointVector::repeat(5.0)).expect("sim link accepts");
    assert!(sent.iter().all(|v| (v - 0.6).abs() < 1e-12), "{sent}");
    for _ in 0..10 {
        link.command(&JointVector::repeat(5.0)).expect("accepts");
        link.tick().expect("ticks");
    }
    link.stop().expect("stops");
    for _ in 0..20 {
        link.tick().expect("ticks");
    }
    assert!(
        link.state().qd.norm() < 1e-6,
        "at rest after a stop: {}",
        link.state().qd
    );
}
