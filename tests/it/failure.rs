//! The failure predictor (issue 42): it fires before the policy reaches an obstacle it cannot
//! see, survives the policy's files (and a broken one is refused by name), its calibrated
//! threshold keeps its false-alarm promise on held-out episodes, and the hybrid hands over on
//! it — keeping the policy where it does well on real human motion, falling back to the
//! out-of-distribution score for a policy without one.

use nalgebra::{Point3, Vector3};
use shared_control::config::{Setup, load_policy};
use shared_control::control::hybrid::Trigger;
use shared_control::control::naf::failure::FailureKind;
use shared_control::control::naf::{NafController, Policy, PolicyError};
use shared_control::control::{Controller, ControllerKind, Hybrid};
use shared_control::episode::{self, EpisodeLog};
use shared_control::eval::Scenes;
use shared_control::eval::failure::{self as fitting, EpisodeKind, RolloutPlan};
use shared_control::link::SimLink;
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::scene::BoxObstacle;

use crate::common::{setup, shared_control};

fn play(s: &Setup, controller: &mut dyn Controller, trace: &Trace) -> EpisodeLog {
    episode::run(s, trace, controller, &mut SimLink::at_home(&s.arm_setup()), &mut |_| {}).expect("episode runs")
}

#[test]
fn the_shipped_policy_carries_a_calibrated_predictor() {
    let policy = load_policy(None).expect("the shipped policy loads");
    let model = policy.failure().expect("the shipped policy has a failure predictor");
    assert!(
        model.predictors.iter().all(|p| p.threshold > 0.0 && p.threshold < 1.0),
        "{:?}",
        model.predictors.iter().map(|p| p.threshold).collect::<Vec<_>>()
    );
    assert_eq!(model.params, setup().params.failure);
    assert_eq!(
        model.events(),
        [
            FailureKind::NearObstacle,
            FailureKind::ShieldCorrection,
            FailureKind::WorseThanMpc
        ]
    );
}

/// A post the paper's policy cannot see (it observes one box) stands where the tool passes
/// on a set 1 trace: the policy drives into it, and the predictor, measuring the clearance from
/// the scene itself, fires before the arm comes within the safety margin.
#[test]
fn the_predictor_fires_before_the_policy_reaches_a_post_in_its_path() {
    let s = setup();
    let controllers = s.controllers(&Default::default()).expect("policies load");
    let trace = synth::generate(TraceSet::Set1, 2026, 3, 20.0);
    let free = play(&s, controllers.build(ControllerKind::Drl).as_mut(), &trace);
    let table = s.scene.table.expect("the paper's scene has a table").height;
    let params = s.params.failure;
    let home = s.arm.pose(&s.params.episode.home);
    let clear_of_home = |post: &BoxObstacle| {
        let cover = s.cover.world_spheres(&home);
        cover
            .into_iter()
            .all(|(c, r)| post.distance_and_direction(&c).0 - r > 0.1)
    };
    // The first place along the policy's free run (after 2 s) where a 6 cm post reaching 10 cm
    // above the tool stands clear of the arm at home.
    let post = free
        .steps
        .iter()
        .filter(|st| st.t > 2.0)
        .map(|st| {
            let top = st.p_e.z + 0.1;
            BoxObstacle::fixed(
                "post",
                Point3::new(st.p_e.x, st.p_e.y, 0.5 * (table + top)),
                Vector3::new(0.06, 0.06, top - table),
            )
        })
        .find(|post| clear_of_home(post))
        .expect("some place on the way is clear of home");
    let mut scene = (*s.scene).clone();
    scene.boxes.push(post);
    let with_post = s.with_scene(scene);
    let controllers = controllers.with_plant(with_post.plant());
    let log = play(&with_post, controllers.build(ControllerKind::Drl).as_mut(), &trace);
    let contact = log
        .steps
        .iter()
        .position(|st| st.d_o < params.clearance_m)
        .expect("the policy, blind to the post, comes within the margin of it");
    let fired = log.steps[..contact]
        .iter()
        .position(|st| st.watch.is_some_and(|w| w.failure_predicted()))
        .expect("the predictor fired before");
    let lead = log.steps[contact].t - log.steps[fired].t;
    assert!(lead >= 0.1, "fired only {lead:.2} s before the margin");
}

#[test]
fn the_predictor_survives_the_policys_files_and_a_broken_one_is_refused_by_name() {
    let shipped = load_policy(None).expect("the shipped policy loads");
    let files = shipped.to_bytes().expect("encodes");
    let back = Policy::from_bytes(files.config.as_bytes(), &files.weights, "round trip").expect("decodes");
    assert_eq!(back.failure(), shipped.failure());
    let model = shipped.failure().expect("a predictor");
    let x = [0.05, -0.2, -0.05, 0.1, 0.3, 0.2, 0.5, 0.4, 0.0, 0.05];
    assert_eq!(back.failure().map(|m| m.score(&x)), Some(model.score(&x)));
    // A weight that is not a number.
    let mut broken: serde_json::Value = serde_json::from_str(&files.config).expect("JSON");
    broken["failure"]["predictors"][0]["predictor"]["weights"][2] = serde_json::Value::Null;
    let text = serde_json::to_string(&broken).expect("JSON");
    let err = Policy::from_bytes(text.as_bytes(), &files.weights, "dir").expect_err("refused");
    assert!(matches!(err, PolicyError::Config { .. }), "{err}");
    // One with too few weights says so.
    broken["failure"]["predictors"][0]["predictor"]["weights"] = serde_json::json!([1.0, 2.0]);
    let text = serde_json::to_string(&broken).expect("JSON");
    let err = Policy::from_bytes(text.as_bytes(), &files.weights, "dir").expect_err("refused");
    assert!(err.to_string().contains("failure:"), "{err}");
}

fn hybrid_of(s: &Setup, policy: Policy) -> Hybrid {
    let plant = s.plant();
    Hybrid::new(
        NafController::new(policy, plant.arm.clone()).watching_failure(plant.cover.clone(), plant.failure),
        plant.mpc(),
        plant.hybrid,
        plant.arm.limits().acceleration,
        plant.period,
    )
}

#[test]
fn an_older_policy_without_a_predictor_loads_with_a_warning_and_the_hybrid_uses_its_ood_score() {
    let s = setup();
    let shipped = load_policy(None).expect("the shipped policy loads");
    let older = shipped.clone().with_failure(None);
    let hybrid = hybrid_of(&s, older.clone());
    assert_eq!(hybrid.stats().trigger, Trigger::Ood);
    assert_eq!(hybrid_of(&s, shipped).stats().trigger, Trigger::Failure);
    // Set 3 starts out of distribution: on its OOD score the hybrid hands over.
    let mut hybrid = hybrid;
    let log = play(&s, &mut hybrid, &synth::generate(TraceSet::Set3, 2026, 3, 20.0));
    let stats = log.summary.controller_report.hybrid.expect("hybrid figures");
    assert!(stats.handed_over_share > 0.5, "{stats:?}");
    assert_eq!(stats.failure_threshold, None);
    // Loaded from a directory, it says what that means.
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir.path().join("policy");
    shared_control::train::files::write_policy(&path, &older).expect("written");
    let path = path.to_str().expect("utf-8 path");
    let results = dir.path().join("results");
    let out = shared_control(&[
        "eval",
        "--out",
        results.to_str().expect("utf-8 path"),
        "--controllers",
        "hybrid",
        "--sets",
        "set1",
        "--trajectories",
        "1",
        "--duration",
        "6",
        "--policy",
        path,
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("has no failure predictor") && stderr.contains("out-of-distribution score"),
        "{stderr}"
    );
}

/// On the real set, a trace where `drl` beats `mpc`: the hybrid keeps the policy in charge most
/// of the time (the OOD monitor, fitted on synthetic sweeps, finds real motion novel).
#[test]
fn on_real_motion_where_the_policy_beats_the_mpc_the_hybrid_keeps_the_policy() {
    let s = setup();
    let controllers = s.controllers(&Default::default()).expect("policies load");
    let trace = (0..40)
        .map(|i| synth::generate(TraceSet::Real, 0, i, 40.0))
        .find(|trace| {
            let drl = play(&s, controllers.build(ControllerKind::Drl).as_mut(), trace);
            let mpc = play(&s, controllers.build(ControllerKind::Mpc).as_mut(), trace);
            drl.summary.returns.j_n > 1.05 * mpc.summary.returns.j_n
        })
        .expect("a real trace where drl beats mpc by 5 %");
    let log = play(&s, controllers.build(ControllerKind::Hybrid).as_mut(), &trace);
    let stats = log.summary.controller_report.hybrid.expect("hybrid figures");
    assert_eq!(stats.trigger, Trigger::Failure);
    assert!(stats.handed_over_share < 0.5, "{}: {stats:?}", trace.name());
}

/// Calibrated on successful episodes of its own kinds, the threshold's false-alarm rate on
/// held-out episodes (other traces and scenes) stays within the conformal bound plus the
/// sampling spread of so few episodes.
#[test]
fn the_calibrated_threshold_keeps_its_false_alarm_rate_on_held_out_episodes() {
    let s = setup();
    let controllers = s.controllers(&Default::default()).expect("policies load");
    let counted = vec![FailureKind::NearObstacle];
    let alpha = 0.1;
    let model = fitting::fit_for_policy(&s, &controllers, 20, 5, 20.0, alpha, counted.clone()).expect("fits");
    let plan = RolloutPlan {
        traces: 0..30,
        seed: 77,
        duration_s: 20.0,
        params: model.params,
        counted,
    };
    let mut successful = 0;
    let mut alarms = 0;
    for kind in [
        EpisodeKind {
            name: "set2",
            set: TraceSet::Set2,
            scenes: Scenes::Setup,
        },
        EpisodeKind {
            name: "random",
            set: TraceSet::Set1,
            scenes: Scenes::Random { seed: 77 },
        },
    ] {
        for r in fitting::rollouts(&s, &controllers, &kind, &plan).expect("rollouts") {
            if !r.failed() {
                successful += 1;
                alarms += usize::from(r.scores(&model).iter().any(|v| *v > 1.0));
            }
        }
    }
    assert!(successful >= 20, "{successful} successful held-out episodes");
    let rate = alarms as f64 / successful as f64;
    // α plus two standard errors of a rate from this many episodes.
    let spread = 2.0 * (alpha * (1.0 - alpha) / successful as f64).sqrt();
    assert!(
        rate <= alpha + spread,
        "false alarms on {alarms} of {successful} held-out episodes"
    );
}
