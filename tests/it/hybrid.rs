//! The out-of-distribution monitor and the `hybrid` controller (issues 21, 42): the hybrid hands
//! set 3 to the MPC and keeps set 1 with the policy (on the shipped policy's failure predictor;
//! its own tests are in `failure.rs`), hand-overs do not jump, a policy without a monitor is never
//! trusted, and the monitor survives its file and `shared-control calibrate`.

use shared_control::config::{Setup, load_policy};
use shared_control::control::naf::{NafController, Policy, PolicyError};
use shared_control::control::{Controller, ControllerKind, Hybrid, InCharge, Observation, Watch};
use shared_control::episode::{self, EpisodeLog};
use shared_control::link::SimLink;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::robot::JointVector;

use crate::common::{setup, shared_control};

/// Plays `controller` along the first 20 s trace of `set`.
fn play(s: &Setup, controller: &mut dyn Controller, set: TraceSet) -> EpisodeLog {
    let trace = synth::generate(set, 2026, 3, 20.0);
    episode::run(
        s,
        &trace,
        controller,
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("episode runs")
}

fn hybrid_of(s: &Setup, policy: Policy) -> Hybrid {
    let plant = s.plant();
    Hybrid::new(
        NafController::new(policy, plant.arm.clone()),
        plant.mpc(),
        plant.hybrid,
        plant.arm.limits().acceleration,
        plant.period,
    )
}

fn share(log: &EpisodeLog) -> f64 {
    log.summary
        .controller_report
        .hybrid
        .expect("the summary carries the hybrid's share")
        .handed_over_share
}

#[test]
fn the_hybrid_hands_set3_to_the_mpc_and_keeps_set1_with_the_policy() {
    let s = setup();
    let controllers = s.controllers(&Default::default()).expect("policies load");
    let mut hybrid = controllers.build(ControllerKind::Hybrid);
    let high = play(&s, hybrid.as_mut(), TraceSet::Set3);
    let like_training = play(&s, hybrid.as_mut(), TraceSet::Set1);
    assert!(share(&high) > 0.7, "set 3: {} of the ticks handed over", share(&high));
    assert!(
        share(&like_training) < 0.2,
        "set 1: {} of the ticks handed over",
        share(&like_training)
    );
    assert_eq!(high.summary.collisions + like_training.summary.collisions, 0);
    // Every step says who commanded, and the tally counts the MPC's.
    let mpc_steps = high
        .steps
        .iter()
        .filter(|st| st.watch.is_some_and(|w| w.in_charge == InCharge::Mpc))
        .count();
    assert_eq!(mpc_steps as f64 / high.steps.len() as f64, share(&high));
    // On set 3 the MPC does better than the policy alone, and the hybrid is close to it.
    let mut drl = controllers.build(ControllerKind::Drl);
    let mut mpc = controllers.build(ControllerKind::Mpc);
    let (drl, mpc) = (
        play(&s, drl.as_mut(), TraceSet::Set3),
        play(&s, mpc.as_mut(), TraceSet::Set3),
    );
    let (j_drl, j_mpc, j_hybrid) = (
        drl.summary.returns.j_n,
        mpc.summary.returns.j_n,
        high.summary.returns.j_n,
    );
    assert!(j_mpc > j_drl, "set 3: MPC {j_mpc} against DRL {j_drl}");
    assert!(
        j_hybrid > j_drl + 0.8 * (j_mpc - j_drl),
        "hybrid {j_hybrid}, DRL {j_drl}, MPC {j_mpc}"
    );
}

/// The hybrid, recording what it commanded and who was in charge at every tick.
struct Watched {
    inner: Hybrid,
    commands: Vec<(JointVector, Watch)>,
}

impl Controller for Watched {
    fn name(&self) -> &str {
        "watched"
    }
    fn reset(&mut self) {
        self.inner.reset();
        self.commands.clear();
    }
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let u = self.inner.act(obs);
        self.commands
            .push((u, self.inner.watch().expect("the hybrid always watches")));
        u
    }
}

#[test]
fn hand_overs_do_not_jump_beyond_one_acceleration_step() {
    let s = setup();
    let policy = load_policy(None).expect("the shipped policy loads");
    let mut watched = Watched {
        inner: hybrid_of(&s, policy),
        commands: Vec::new(),
    };
    // A set 3 trace begins out of distribution and comes back near the training range.
    for set in [TraceSet::Set3, TraceSet::Set1] {
        play(&s, &mut watched, set);
        let step = s.arm.limits().acceleration * s.period();
        let mut switches = 0;
        for pair in watched.commands.windows(2) {
            let ((before, was), (after, now)) = (pair[0], pair[1]);
            if was.in_charge != now.in_charge {
                switches += 1;
                let jump = (after - before).abs();
                assert!(
                    jump.iter().zip(step.iter()).all(|(j, s)| *j <= s + 1e-9),
                    "{set}: a hand-over from {:?} to {:?} jumps by {jump:?} (limit {step:?})",
                    was.in_charge,
                    now.in_charge
                );
            }
        }
        if set == TraceSet::Set3 {
            assert!(switches >= 1, "set 3 hands over at least once");
        }
    }
}

#[test]
fn a_policy_without_a_monitor_shows_no_score_and_the_hybrid_over_it_runs_the_mpc() {
    let s = setup();
    let shipped = load_policy(None).expect("the shipped policy loads");
    assert!(shipped.monitor().is_some(), "the shipped policy carries its monitor");
    let bare = Policy::new(shipped.config().clone(), shipped.layers().to_vec());
    assert!(bare.monitor().is_none() && bare.config().ood.is_none());
    let mut drl = NafController::new(bare.clone(), s.arm.clone());
    let log = play(&s, &mut drl, TraceSet::Set1);
    assert!(
        log.steps
            .iter()
            .all(|st| st.watch.is_some_and(|w| w.ood_score.is_none()))
    );
    let mut hybrid = hybrid_of(&s, bare);
    let log = play(&s, &mut hybrid, TraceSet::Set1);
    assert_eq!(share(&log), 1.0);
}

#[test]
fn the_monitor_survives_its_files_and_a_broken_one_says_which_tensor() {
    let shipped = load_policy(None).expect("the shipped policy loads");
    let files = shipped.to_bytes().expect("encodes");
    let mut back = Policy::from_bytes(files.config.as_bytes(), &files.weights, "round trip").expect("decodes");
    let mut original = shipped.clone();
    let features: Vec<f32> = shipped.config().feature_mean.iter().map(|m| m + 0.2).collect();
    let mut action = vec![0.0; 6];
    original.act(&features, &mut action);
    back.act(&features, &mut action);
    assert_eq!(original.ood_score(), back.ood_score());
    assert!(original.ood_score().is_some_and(|v| v.is_finite() && v > 0.0));
    // The description promises a monitor whose tensors are not there.
    let bare = Policy::new(shipped.config().clone(), shipped.layers().to_vec())
        .to_bytes()
        .expect("encodes");
    let err = Policy::from_bytes(files.config.as_bytes(), &bare.weights, "dir").expect_err("tensors are missing");
    match err {
        PolicyError::Tensor { name, problem, .. } => {
            assert_eq!(name, "ood.all.means");
            assert_eq!(problem, "is missing");
        }
        other => panic!("unexpected error {other}"),
    }
    // An older policy (no `ood`) loads, without a monitor.
    let older = Policy::from_bytes(bare.config.as_bytes(), &bare.weights, "older").expect("loads");
    assert!(older.monitor().is_none());
}

#[test]
fn calibrate_gives_an_older_policy_a_monitor_and_leaves_its_weights() {
    let shipped = load_policy(None).expect("the shipped policy loads");
    let dir = tempfile::tempdir().expect("temporary directory");
    let older = Policy::new(shipped.config().clone(), shipped.layers().to_vec());
    shared_control::train::files::write_policy(dir.path(), &older).expect("written");
    let path = dir.path().to_str().expect("utf-8 path");
    let out = shared_control(&["calibrate", "--policy", path]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("out of distribution above"), "{stderr}");
    let calibrated = load_policy(Some(dir.path())).expect("loads");
    let monitor = calibrated.monitor().expect("it has a monitor now");
    assert_eq!(monitor.config().quantile, setup().params.ood.quantile);
    let names: Vec<&str> = monitor.config().groups.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["all", "arm", "reference", "error", "obstacles"]);
    assert_eq!(calibrated.layers(), older.layers());
}

#[test]
fn eval_reports_where_the_hybrid_handed_over() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir.path().to_str().expect("utf-8 path");
    let out = shared_control(&[
        "eval",
        "--controllers",
        "hybrid,drl",
        "--sets",
        "set1,set3",
        "--trajectories",
        "2",
        "--duration",
        "15",
        "--out",
        path,
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let aggregate: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let group = |set: &str, controller: &str| {
        aggregate["groups"]
            .as_array()
            .expect("groups")
            .iter()
            .find(|g| g["set"] == set && g["controller"] == controller)
            .cloned()
            .expect("the group is there")
    };
    let share = |set: &str| {
        group(set, "hybrid")["hand_over"]["handed_over_share"]
            .as_f64()
            .expect("a share")
    };
    assert!(share("set3") > 0.5, "set 3: {}", share("set3"));
    assert!(share("set1") < 0.3, "set 1: {}", share("set1"));
    assert!(group("set1", "drl")["hand_over"].is_null(), "drl never hands over");
    let report = std::fs::read_to_string(dir.path().join("report.md")).expect("report written");
    let table = report
        .split("## The hybrid's hand-overs")
        .nth(1)
        .expect("the report has the hand-over table");
    assert!(table.contains("| set3 | hybrid |"), "{table}");
}

/// At the arm's 500 Hz an acceleration step is small: the MPC taking over from a command above
/// its speed limit (the policy's, at a hand-over) must still find a plan — its first command
/// slowing down by one acceleration step — rather than fail every QP and hold the policy's
/// command (each failed solve also took longer than a tick: the console's hybrid lane missed
/// ticks so).
#[test]
fn at_500_hz_the_mpc_takes_over_a_command_above_its_speed_limit() {
    let s = setup().ticking_at(500.0);
    let plant = s.plant();
    let mut mpc = plant.mpc();
    let limits = plant.arm.limits();
    let step = limits.acceleration * s.period();
    let q = s.params.episode.home;
    let p_e = s.arm.tool_position(&q);
    // The policy drove joint 1 at 1.5 × its limit, the others at rest.
    let mut applied = JointVector::zeros();
    applied[0] = 1.5 * limits.velocity[0];
    mpc.shadow(p_e, &applied);
    let observation = Observation {
        t: 0.0,
        q,
        qd: applied,
        p_e,
        p_d: p_e,
        scene: &s.scene,
    };
    let u = mpc.act(&observation);
    let stats = mpc.stats();
    assert_eq!(stats.fallback_ticks, 0, "the QP failed: {stats:?}");
    assert!(
        (u[0] - (applied[0] - step[0])).abs() < 1e-6,
        "joint 1 slows by one acceleration step: {} from {}",
        u[0],
        applied[0]
    );
    assert!((u - applied).abs().iter().zip(step.iter()).all(|(d, s)| *d <= s + 1e-9));
}
