//! The one pipe to the arm (link/pipe.rs): whatever the filter between its clamps returns — a
//! command far past the speed limit, a jump, a NaN, a push through a position limit — what
//! leaves the pipe is inside the joint speed, acceleration and position limits, at the tick and
//! at every re-check between ticks, on every link that sends through it.

use shared_control::link::{CommandFilter, CommandPipe, FilterFigures, Intervention, RobotLink, SimLink, Window};
use shared_control::robot::{JointLimits, JointVector};
use shared_control::scene::Scene;

use crate::common::setup;

/// A filter gone wrong: it answers each check with something worse than the last.
struct Hostile {
    calls: usize,
}

impl CommandFilter for Hostile {
    fn filter(&mut self, _q: &JointVector, nominal: &JointVector, _last: &JointVector, _dt: f64) -> JointVector {
        self.calls += 1;
        match self.calls % 4 {
            0 => JointVector::repeat(100.0),
            1 => JointVector::repeat(-100.0),
            2 => JointVector::repeat(f64::NAN),
            _ => nominal * 50.0,
        }
    }
    fn begin_tick(&mut self) {}
    fn figures(&self) -> FilterFigures {
        FilterFigures::default()
    }
    fn intervention(&self) -> Intervention {
        Intervention::default()
    }
    fn observe_scene(&mut self, _now: &Scene) {}
}

/// `u` is a command that may follow `last` after `since_last` s, with the arm at `q`, running
/// for `runs_for` s.
fn assert_within(limits: &JointLimits, u: &JointVector, last: &JointVector, q: &JointVector, window: Window) {
    for j in 0..6 {
        assert!(u[j].is_finite(), "joint {j}: {u:?}");
        assert!(
            u[j].abs() <= limits.velocity[j],
            "joint {j} past its speed limit: {}",
            u[j]
        );
        let reach = limits.acceleration[j] * window.since_last;
        assert!(
            (u[j] - last[j]).abs() <= reach * (1.0 + 1e-12),
            "joint {j} changed by {} in {} s",
            u[j] - last[j],
            window.since_last
        );
        let ahead = q[j] + u[j] * window.runs_for;
        assert!(
            ahead <= limits.upper[j].max(q[j]) + 1e-12 && ahead >= limits.lower[j].min(q[j]) - 1e-12,
            "joint {j} driven past a position limit: {ahead}"
        );
    }
}

#[test]
fn what_a_filter_returns_is_clamped_again_at_the_tick_and_at_every_recheck() {
    let s = setup();
    let limits = s.arm.limits().clone();
    let mut pipe = CommandPipe::new(limits.clone(), Some(Box::new(Hostile { calls: 0 })));
    let mut q = s.params.episode.home;
    // The first joint a hair inside its upper limit: the pipe must not push it through.
    q[0] = limits.upper[0] - 1e-4;
    let tick = Window {
        since_last: 0.05,
        runs_for: 0.1,
        next_check: 0.008,
    };
    let packet = Window {
        since_last: 0.008,
        runs_for: 0.05,
        next_check: 0.008,
    };
    let mut last = JointVector::zeros();
    for n in 0..40 {
        let requested = JointVector::repeat(if n % 2 == 0 { 5.0 } else { -5.0 });
        let u = pipe.begin_tick(&requested, &q, tick);
        assert_within(&limits, &u, &last, &q, tick);
        last = u;
        for _ in 0..5 {
            if let Some(u) = pipe.recheck(&q, packet, 1e-4) {
                assert_within(&limits, &u, &last, &q, packet);
                last = u;
            }
            assert_eq!(pipe.sent(), last, "the pipe's last command is the one the link sent");
        }
    }
}

#[test]
fn a_simulated_arm_under_a_filter_gone_wrong_stays_inside_its_limits() {
    let s = setup();
    let limits = s.arm.limits().clone();
    let mut link = SimLink::filtered(&s.arm_setup(), Box::new(Hostile { calls: 0 }), 25);
    let mut last = JointVector::zeros();
    for n in 0..100 {
        let q = link.state().q;
        let requested = JointVector::repeat(if n % 3 == 0 { 9.0 } else { -9.0 });
        let sent = link.command(&requested).expect("a simulated arm takes commands");
        // 25 re-checks came between two ticks' commands, each within one sub-step's reach.
        let period = Window {
            since_last: 0.05,
            runs_for: 0.05 / 25.0,
            next_check: 0.05 / 25.0,
        };
        assert_within(&limits, &sent, &last, &q, period);
        last = sent;
        let state = link.tick().expect("ticks");
        for j in 0..6 {
            assert!(
                state.qd[j].abs() <= limits.velocity[j] + 1e-9,
                "joint {j} at {}",
                state.qd[j]
            );
            assert!(state.q[j] <= limits.upper[j] + 1e-9 && state.q[j] >= limits.lower[j] - 1e-9);
        }
    }
}
