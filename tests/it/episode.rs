//! The closed loop: the baseline collides where the reference runs through the box, commands
//! stay within the limits, every record is self-consistent, and failures stop the arm.

use nalgebra::Point3;
use shared_control::control::{Controller, DirectIk, Observation};
use shared_control::episode::{self, EpisodeError, StepRecord};
use shared_control::link::{ArmState, LinkError, RobotLink, SimLink};
use shared_control::reference::{Trace, TraceSample};
use shared_control::robot::JointVector;

use crate::common::{setup, through_box_trace};

fn sim_link(s: &shared_control::config::Setup) -> SimLink {
    SimLink::at_home(&s.arm_setup())
}

fn direct(s: &shared_control::config::Setup) -> DirectIk {
    s.plant().direct()
}

#[test]
fn direct_collides_through_the_box_within_speed_and_acceleration_limits() {
    let s = setup();
    let trace = through_box_trace();
    let mut seen = 0;
    let log = episode::run(&s, &trace, &mut direct(&s), &mut sim_link(&s), &mut |_| seen += 1).expect("runs");
    assert_eq!(log.steps.len(), 260, "13 s at 50 ms");
    assert_eq!(seen, 260, "the observer sees every step");
    assert!(
        log.summary.collisions > 10,
        "direct must hit the box: {:?}",
        log.summary
    );
    assert_eq!(log.summary.min_distance_m, Some(0.0));
    let limits = s.arm.limits();
    let mut previous = JointVector::zeros();
    for row in &log.steps {
        for i in 0..6 {
            assert!(
                row.qd[i].abs() <= limits.velocity[i] + 1e-12,
                "joint {i} at {} s: {}",
                row.t,
                row.qd[i]
            );
            let dv = (row.qd[i] - previous[i]).abs();
            assert!(
                dv <= limits.acceleration[i] * s.period() + 1e-9,
                "joint {i} jumps by {dv} at {} s",
                row.t
            );
        }
        previous = row.qd;
    }
    // It does track: once the reference rests on the far side, the tool is close to it.
    let last = log.steps.last().expect("steps");
    assert!(
        (last.p_e - last.p_d).norm() < 0.02,
        "final error {}",
        (last.p_e - last.p_d).norm()
    );
}

#[test]
fn every_record_is_self_consistent_and_the_summary_adds_up() {
    let s = setup();
    let log = episode::run(
        &s,
        &through_box_trace(),
        &mut direct(&s),
        &mut sim_link(&s),
        &mut |_| {},
    )
    .expect("runs");
    let mut j_n = 0.0;
    for (k, row) in log.steps.iter().enumerate() {
        assert!((row.t - (k + 1) as f64 * 0.05).abs() < 1e-9);
        let terms = s.params.reward.reward(&row.p_e, &row.p_d, &row.qd, row.d_o);
        assert_eq!(terms, row.reward, "row {k}");
        assert_eq!(row.p_e, s.arm.tool_position(&row.q), "row {k}");
        assert_eq!(row.d_o, s.clearance.min_distance(&s.arm.pose(&row.q)), "row {k}");
        assert_eq!(row.collision, row.d_o <= 0.0);
        j_n += row.reward.r;
    }
    let summary = &log.summary;
    assert!((summary.returns.j_n - j_n).abs() < 1e-6 * j_n.abs());
    assert_eq!(summary.collisions, log.steps.iter().filter(|r| r.collision).count());
    assert_eq!(summary.steps, 260);
    assert!((summary.duration_s - 13.0).abs() < 1e-9);
    let rms_x = (log.steps.iter().map(|r| (r.p_e.x - r.p_d.x).powi(2)).sum::<f64>() / 260.0).sqrt();
    assert!((summary.tracking_rmse_m.x - rms_x).abs() < 1e-12);
    let n = summary.tracking_rmse_m;
    assert!((n.norm - (n.x * n.x + n.y * n.y + n.z * n.z).sqrt()).abs() < 1e-12);
    assert!(summary.compute_us.p50 <= summary.compute_us.p99 && summary.compute_us.p99 <= summary.compute_us.max);
}

struct Broken;

impl Controller for Broken {
    fn name(&self) -> &str {
        "broken"
    }
    fn reset(&mut self) {}
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        if obs.t > 1.0 {
            JointVector::from_element(f64::NAN)
        } else {
            JointVector::repeat(0.3)
        }
    }
}

#[test]
fn a_non_finite_command_becomes_a_stop() {
    let s = setup();
    let log = episode::run(&s, &through_box_trace(), &mut Broken, &mut sim_link(&s), &mut |_| {}).expect("runs");
    assert!(
        log.steps
            .iter()
            .all(|r| r.q.iter().chain(r.qd.iter()).all(|v| v.is_finite()))
    );
    let late: Vec<&StepRecord> = log.steps.iter().filter(|r| r.t > 3.0).collect();
    assert!(
        late.iter().all(|r| r.qd == JointVector::zeros()),
        "commands after the failure are stops"
    );
    let q_late = late[0].q;
    assert!(late.iter().all(|r| (r.q - q_late).norm() < 1e-3), "the arm is at rest");
}

/// A link that loses its connection after a number of ticks, and records whether it was
/// stopped.
struct Dropping {
    inner: SimLink,
    ticks_left: usize,
    stopped: bool,
}

impl RobotLink for Dropping {
    fn state(&self) -> ArmState {
        self.inner.state()
    }
    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        self.inner.command(qd)
    }
    fn tick(&mut self) -> Result<ArmState, LinkError> {
        if self.ticks_left == 0 {
            return Err(LinkError::Disconnected("socket closed".into()));
        }
        self.ticks_left -= 1;
        self.inner.tick()
    }
    fn stop(&mut self) -> Result<(), LinkError> {
        self.stopped = true;
        self.inner.stop()
    }
}

#[test]
fn a_dropped_link_stops_the_arm_and_says_where() {
    let s = setup();
    let mut link = Dropping {
        inner: sim_link(&s),
        ticks_left: 10,
        stopped: false,
    };
    let mut seen = 0;
    let err =
        episode::run(&s, &through_box_trace(), &mut direct(&s), &mut link, &mut |_| seen += 1).expect_err("drops");
    assert!(matches!(err, EpisodeError::Link { step: 10, .. }), "{err}");
    assert!(
        err.to_string().contains("step 10") && err.to_string().contains("socket closed"),
        "{err}"
    );
    assert!(link.stopped, "the arm was told to stop");
    assert_eq!(seen, 10, "the steps before the failure were delivered");
}

#[test]
fn a_reference_shorter_than_a_period_is_refused() {
    let s = setup();
    let p = Point3::new(0.4, 0.1, 0.3);
    let short = Trace::new("short", vec![TraceSample { t: 0.0, p }, TraceSample { t: 0.01, p }]).expect("valid");
    let err = episode::run(&s, &short, &mut direct(&s), &mut sim_link(&s), &mut |_| {}).expect_err("too short");
    assert!(matches!(err, EpisodeError::EmptyReference));
}

/// A console lane's figures: contacts count runs of steps in contact, not ticks, and the mean
/// compute time is over the steps so far.
#[test]
fn running_figures_count_contacts_as_events_and_average_compute_times() {
    let s = setup();
    let trace = through_box_trace();
    let log = episode::run(&s, &trace, &mut direct(&s), &mut sim_link(&s), &mut |_| {}).expect("runs");
    let mut tally = episode::Tally::running();
    for row in &log.steps {
        tally.add(row);
    }
    let figures = tally.figures();
    let runs = log
        .steps
        .iter()
        .enumerate()
        .filter(|(i, row)| row.collision && (*i == 0 || !log.steps[i - 1].collision))
        .count();
    assert!(
        runs >= 1 && figures.collision_steps > runs,
        "{runs} contacts over {} ticks",
        figures.collision_steps
    );
    assert_eq!(figures.contact_events, runs);
    assert_eq!(figures.collision_steps, log.summary.collisions);
    let mean = log.steps.iter().map(|r| r.compute_us).sum::<f64>() / log.steps.len() as f64;
    assert!(
        (figures.compute_mean_us - mean).abs() < 1e-9,
        "{} vs {mean}",
        figures.compute_mean_us
    );
    assert!(figures.compute_max_us >= figures.compute_mean_us);
    assert_eq!(figures.returns, log.summary.returns);
}

/// A loop ticking at 500 Hz (a console session's, `eval --rate-hz 500`) is scored on the τs
/// grid: the same number of records as at 20 Hz, each a state one τs after the last, and every
/// command within the limits a tick (2 ms) apart; the arm tracks at least as closely.
#[test]
fn a_loop_at_500_hz_is_scored_every_tau_s_and_tracks_as_closely() {
    let paper = setup();
    let fast = paper.ticking_at(500.0);
    assert_eq!(fast.period(), 0.002);
    assert_eq!(fast.scoring_period(), paper.period());
    let trace = through_box_trace();
    let slow_log = episode::run(&paper, &trace, &mut direct(&paper), &mut sim_link(&paper), &mut |_| ()).expect("runs");
    let mut link = fast.simulated_link(false);
    let fast_log = episode::run(&fast, &trace, &mut direct(&fast), &mut link, &mut |_| ()).expect("runs");
    assert_eq!(fast_log.steps.len(), slow_log.steps.len(), "one record per τs");
    for pair in fast_log.steps.windows(2) {
        assert!(
            (pair[1].t - pair[0].t - 0.05).abs() < 1e-9,
            "{} → {}",
            pair[0].t,
            pair[1].t
        );
    }
    assert_eq!(fast_log.summary.duration_s, slow_log.summary.duration_s);
    let rmse = |log: &episode::EpisodeLog| log.summary.tracking_rmse_m.norm;
    assert!(
        rmse(&fast_log) <= rmse(&slow_log) + 1e-3,
        "500 Hz tracks worse: {} against {} m",
        rmse(&fast_log),
        rmse(&slow_log)
    );
}

/// A learned policy in a 500 Hz loop acts every τs, the period it was trained at: its command
/// is held for the 24 ticks between, and only the tick that computed it counts as fresh (the
/// live latency is measured to it).
#[test]
fn a_policy_in_a_500_hz_loop_acts_every_tau_s_and_holds_its_command_between() {
    let s = setup().ticking_at(500.0);
    let controllers = s.controllers(&Default::default()).expect("shipped policies");
    let mut drl = controllers.build(shared_control::control::ControllerKind::Drl);
    let tool = s.arm.tool_position(&s.params.episode.home);
    let scene = s.scene.as_ref().clone();
    drl.reset();
    let mut fresh_ticks = Vec::new();
    let mut commands = Vec::new();
    for k in 0..100 {
        let observation = Observation {
            t: k as f64 * s.period(),
            q: s.params.episode.home,
            qd: JointVector::zeros(),
            p_e: tool,
            // A reference that moves every tick: a policy that acted every tick would change.
            p_d: tool + nalgebra::Vector3::new(0.001 * k as f64, 0.0, 0.0),
            scene: &scene,
        };
        commands.push(drl.act(&observation));
        if drl.fresh() {
            fresh_ticks.push(k);
        }
    }
    assert_eq!(fresh_ticks, vec![0, 25, 50, 75]);
    for (k, u) in commands.iter().enumerate() {
        assert_eq!(
            *u,
            commands[k - k % 25],
            "tick {k} holds the command of tick {}",
            k - k % 25
        );
    }
    assert_ne!(commands[0], commands[25], "the policy saw the reference move");
}
