//! NAF: the parametrisation (argmax_u Q = μ, Q(x, μ) = V), the hand-written gradient against
//! finite differences, the deployed forward pass against the learner's, policy files and their errors, the Pendulum known-answer check of the trainer, and
//! the shipped policy in the loop.

use crate::pendulum::Pendulum;
use rand::Rng;
use shared_control::config::Setup;
use shared_control::config::load_policy;
use shared_control::control::naf::features::FEATURES;
use shared_control::control::naf::{NafParams, Policy, PolicyError, Trainer};
use shared_control::link::SimLink;
use shared_control::train::arm::ArmEnvironment;
use shared_control::train::files;

use crate::common::{rng, setup};

/// A trainer on the arm that has made a few hundred updates (so its weights are not the
/// initial ones).
fn trained_a_little(s: &Setup) -> Trainer {
    let params = NafParams {
        warmup_steps: 64,
        ..s.params.naf
    };
    let mut env = ArmEnvironment::new(s.clone(), 3);
    let mut trainer = Trainer::new(&env, params, 3);
    for _ in 0..2 {
        trainer.train_episode(&mut env);
    }
    trainer
}

fn random_features(rng: &mut rand_chacha::ChaCha8Rng) -> Vec<f32> {
    (0..FEATURES).map(|_| rng.random_range(-1.5f32..1.5)).collect()
}

#[test]
fn deployed_forward_pass_matches_the_learners() {
    let s = setup();
    let trainer = trained_a_little(&s);
    let mut policy = trainer.online_policy();
    let config = policy.config().clone();
    let mut rng = rng(40);
    let mut action = [0.0f32; 6];
    for _ in 0..200 {
        let raw = random_features(&mut rng);
        policy.act(&raw, &mut action);
        let normalised: Vec<f32> = raw
            .iter()
            .zip(config.feature_mean.iter().zip(&config.feature_scale))
            .map(|(x, (m, sc))| (x - m) / sc)
            .collect();
        let (mu, _) = trainer.learner().evaluate(&normalised);
        for i in 0..6 {
            assert!(
                (action[i] - mu[i]).abs() < 1e-5,
                "joint {i}: {} vs the learner's {}",
                action[i],
                mu[i]
            );
            assert!(action[i].abs() <= config.action_limit[i]);
        }
    }
}

#[test]
fn the_update_follows_the_gradient_of_the_loss() {
    // The hand-written backward pass against central differences of the loss (32), on a
    // minibatch of an arm episode's transitions, for a spread of V's, μ's and L's parameters.
    let s = setup();
    let trainer = trained_a_little(&s);
    let learner = trainer.learner();
    let mut rng = rng(41);
    let rows = 16;
    let batch = shared_control::control::naf::replay::Batch {
        size: rows,
        observations: (0..rows * FEATURES).map(|_| rng.random_range(-1.5f32..1.5)).collect(),
        // Actions near the policy's and rewards near the values: a loss of order 1, whose f32
        // differences resolve the derivatives.
        actions: (0..rows * 6).map(|_| rng.random_range(-0.3f32..0.3)).collect(),
        rewards: (0..rows).map(|_| rng.random_range(-0.2f32..0.0)).collect(),
        next_observations: (0..rows * FEATURES).map(|_| rng.random_range(-1.5f32..1.5)).collect(),
    };
    let (loss, gradient) = learner.loss_and_flat_gradient(&batch);
    assert!(loss < 10.0, "a loss of {loss} is too large to difference in f32");
    let theta = learner.flat_parameters();
    assert_eq!(theta.len(), gradient.len());
    let mut probe = learner.clone();
    let mut checked = 0;
    for index in (0..theta.len()).step_by(theta.len() / 300) {
        let h = 2e-3 * theta[index].abs().max(0.05);
        let mut at = |delta: f32| {
            let mut moved = theta.clone();
            moved[index] += delta;
            probe.set_flat_parameters(&moved);
            f64::from(probe.loss_and_flat_gradient(&batch).0)
        };
        let numeric = (at(h) - at(-h)) / (2.0 * f64::from(h));

        let analytic = f64::from(gradient[index]);
        // 5 %, and a floor for the f32 rounding of the loss and for ReLU kinks a step crosses.
        let tolerance = 0.05 * numeric.abs().max(analytic.abs()) + 3e-3;
        assert!(
            (numeric - analytic).abs() <= tolerance,
            "parameter {index}: numeric {numeric}, analytic {analytic}"
        );
        checked += usize::from(analytic.abs() > 3e-2);
    }
    assert!(
        checked > 50,
        "only {checked} parameters had a gradient large enough to check"
    );
}

#[test]
fn q_is_maximised_by_mu_and_equals_v_there() {
    let s = setup();
    let trainer = trained_a_little(&s);
    let learner = trainer.learner();
    let mut rng = rng(41);
    for _ in 0..50 {
        let x = random_features(&mut rng);
        let (mu, v) = learner.evaluate(&x);
        let at_mu = learner.q_values(&x, &mu)[0];
        assert!(
            (at_mu - v[0]).abs() < 1e-4 * (1.0 + v[0].abs()),
            "Q(x, μ) = {at_mu}, V = {}",
            v[0]
        );
        for _ in 0..10 {
            let u: Vec<f32> = mu.iter().map(|m| m + rng.random_range(-0.5f32..0.5)).collect();
            let q = learner.q_values(&x, &u)[0];
            assert!(
                q <= at_mu + 1e-5,
                "Q(x, u) = {q} above Q(x, μ) = {at_mu}: P is not positive definite"
            );
        }
    }
}

#[test]
fn policy_files_round_trip_and_bad_ones_say_what_is_wrong() {
    let s = setup();
    let mut policy = trained_a_little(&s).policy();
    let dir = tempfile::tempdir().expect("temp dir");
    files::write_policy(dir.path(), &policy).expect("saves");
    let mut loaded = load_policy(Some(dir.path())).expect("loads");
    let mut rng = rng(42);
    let (mut a, mut b) = ([0.0f32; 6], [0.0f32; 6]);
    for _ in 0..20 {
        let x = random_features(&mut rng);
        policy.act(&x, &mut a);
        loaded.act(&x, &mut b);
        assert_eq!(a, b);
    }
    let weights = std::fs::read(dir.path().join("policy.safetensors")).expect("read");
    let config = std::fs::read(dir.path().join("policy.json")).expect("read");
    assert!(weights.len() < 5 * 1024 * 1024);

    let err = Policy::from_bytes(&config, &weights[..weights.len() / 2], "cut").expect_err("truncated");
    assert!(matches!(err, PolicyError::Weights { .. }), "{err}");
    let err = Policy::from_bytes(b"{", &weights, "broken").expect_err("bad JSON");
    assert!(
        matches!(err, PolicyError::Config { .. }) && err.to_string().contains("broken/policy.json"),
        "{err}"
    );
    let mut wider: serde_json::Value = serde_json::from_slice(&config).expect("JSON");
    wider["layers"][1] = serde_json::json!(wider["layers"][1].as_u64().expect("width") + 1);
    let wider = serde_json::to_vec(&wider).expect("JSON");
    let err = Policy::from_bytes(&wider, &weights, "wider").expect_err("shape mismatch");
    assert!(err.to_string().contains("has shape"), "{err}");
    let err = load_policy(Some(&dir.path().join("absent"))).expect_err("missing");
    assert!(
        matches!(err, PolicyError::Io { .. }) && err.to_string().contains("absent"),
        "{err}"
    );
    // A NaN weight is refused, not run.
    let mut poisoned = weights.clone();
    let at = poisoned.len() - 4;
    poisoned[at..].copy_from_slice(&f32::NAN.to_le_bytes());
    let err = Policy::from_bytes(&config, &poisoned, "nan").expect_err("NaN weight");
    assert!(err.to_string().contains("non-finite"), "{err}");
}

#[test]
fn naf_learns_pendulum() {
    let s = setup();
    // Table 1's settings as they are (no reward scaling: Pendulum's rewards are small).
    let params = NafParams {
        reward_scale: 1.0,
        warmup_steps: 200,
        ..s.params.naf
    };
    let mut env = Pendulum::new(5);
    let mut trainer = Trainer::new(&env, params, 5);
    let mut scores = Vec::new();
    while scores.len() < 100 {
        scores.push(trainer.train_episode(&mut env).score);
        if scores.len() >= 10 && scores.iter().rev().take(10).sum::<f64>() / 10.0 > -400.0 {
            break;
        }
    }
    let last10 = scores.iter().rev().take(10).sum::<f64>() / 10.0;
    assert!(
        last10 > -400.0,
        "mean return of the last 10 of {} episodes: {last10:.1}",
        scores.len()
    );
}

#[test]
fn the_shipped_policy_loads_and_drives_within_limits() {
    let s = setup();
    let policy = load_policy(None).expect("shipped policy loads");
    assert_eq!(policy.config().layers.first(), Some(&FEATURES));
    assert!(
        policy.config().provenance["command"]
            .as_str()
            .is_some_and(|c| c.contains("train"))
    );
    let mut controller = shared_control::control::naf::NafController::new(policy, s.arm.clone());
    let log = shared_control::episode::run(
        &s,
        &crate::common::through_box_trace(),
        &mut controller,
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("runs");
    let limits = s.arm.limits();
    assert!(
        log.steps
            .iter()
            .all(|r| (0..6).all(|i| r.qd[i].abs() <= limits.velocity[i] + 1e-12))
    );
}

#[test]
fn the_shipped_policy_never_touches_what_direct_hits_on_twenty_set1_traces_and_beats_it() {
    use shared_control::reference::synth::{self, TraceSet};
    let s = setup();
    let (mut drl, mut direct, mut collisions, mut direct_collisions) = (0.0, 0.0, 0, 0);
    for i in 0..20 {
        let trace = synth::generate(TraceSet::Set1, 2026, i, 40.0);
        let mut naf =
            shared_control::control::naf::NafController::new(load_policy(None).expect("loads"), s.arm.clone());
        let log =
            shared_control::episode::run(&s, &trace, &mut naf, &mut SimLink::at_home(&s.arm_setup()), &mut |_| {})
                .expect("runs");
        drl += log.summary.returns.j_n;
        collisions += log.summary.collisions;
        let baseline = shared_control::episode::run(
            &s,
            &trace,
            &mut s.plant().direct(),
            &mut SimLink::at_home(&s.arm_setup()),
            &mut |_| {},
        )
        .expect("runs")
        .summary;
        direct += baseline.returns.j_n;
        direct_collisions += baseline.collisions;
    }
    assert!(
        collisions == 0 && direct_collisions > 1000,
        "collision steps over 20 set1 traces: DRL {collisions}, direct {direct_collisions}"
    );
    assert!(
        drl > direct,
        "DRL J_n {drl:.0} vs direct {direct:.0} over 20 set1 traces"
    );
}

#[test]
fn training_resumes_exactly_from_a_checkpoint() {
    let s = setup();
    // The shipped average starts in episode 1, before the checkpoint, and goes on after it.
    let params = NafParams {
        warmup_steps: 64,
        episodes: 4,
        average_last_episodes: 3,
        ..s.params.naf
    };
    let mut env = ArmEnvironment::new(s.clone(), 9);
    let mut straight = Trainer::new(&env, params, 9);
    for _ in 0..4 {
        straight.train_episode(&mut env);
    }

    let dir = tempfile::tempdir().expect("temp dir");
    let mut env = ArmEnvironment::new(s.clone(), 9);
    let mut first = Trainer::new(&env, params, 9);
    for _ in 0..2 {
        first.train_episode(&mut env);
    }
    let checkpoint = first.checkpoint(&env).expect("checkpoint made");
    files::write_checkpoint(dir.path(), &checkpoint).expect("checkpoint written");
    drop(first);
    let mut env = ArmEnvironment::new(s.clone(), 9);
    let mut resumed = Trainer::new(&env, params, 9);
    let read = files::read_checkpoint(dir.path()).expect("checkpoint read");
    assert_eq!(read, checkpoint, "a checkpoint reads back as it was written");
    resumed.restore(&read, &mut env).expect("checkpoint restored");
    assert_eq!(resumed.episodes_done(), 2);
    for _ in 0..2 {
        resumed.train_episode(&mut env);
    }

    assert_eq!(resumed.averaged_episodes(), 3);
    let pairs = [
        (straight.policy(), resumed.policy()),
        (straight.online_policy(), resumed.online_policy()),
    ];
    let mut rng = rng(43);
    let (mut ua, mut ub) = ([0.0f32; 6], [0.0f32; 6]);
    for (mut a, mut b) in pairs {
        for _ in 0..20 {
            let x = random_features(&mut rng);
            a.act(&x, &mut ua);
            b.act(&x, &mut ub);
            for i in 0..6 {
                assert!((ua[i] - ub[i]).abs() < 1e-6, "resumed run differs: {ua:?} vs {ub:?}");
            }
        }
    }
    // A damaged checkpoint is refused with the file it came from.
    let mut damaged = checkpoint.clone();
    damaged.replay = b"not a checkpoint".to_vec();
    let mut env = ArmEnvironment::new(s.clone(), 9);
    let err = Trainer::new(&env, params, 9)
        .restore(&damaged, &mut env)
        .expect_err("damaged");
    assert!(err.to_string().contains("replay.safetensors"), "{err}");
    // An environment state without its generator's position is refused, not ignored.
    let mut damaged = checkpoint.clone();
    damaged.state.environment = serde_json::json!({});
    let err = Trainer::new(&env, params, 9)
        .restore(&damaged, &mut env)
        .expect_err("no position");
    assert!(
        err.to_string().contains("environment") && err.to_string().contains("rng_word_pos"),
        "{err}"
    );
    // A checkpoint directory missing a part names the file.
    std::fs::remove_file(dir.path().join("optimizer.safetensors")).expect("removed");
    let err = files::read_checkpoint(dir.path()).expect_err("incomplete");
    assert!(err.to_string().contains("optimizer.safetensors"), "{err}");
}

#[test]
fn the_clearance_margin_shapes_the_learnt_reward_but_not_the_score() {
    use shared_control::control::naf::trainer::{Environment, EpisodeResult};
    use shared_control::control::reward::obstacle_penalty;
    let base = setup();
    // The arm held at home for a whole training episode, 8.7 cm above the box: the same episode
    // whatever the margin, so only the rewards learnt from can differ.
    let play = |margin: f64| {
        let mut s = base.clone();
        s.params.naf.clearance_margin_m = margin;
        let mut env = ArmEnvironment::new(s, 9);
        env.episode(0, &mut |_| vec![0.0; 6])
    };
    let (exact, shaped) = (play(0.0), play(0.04));
    assert_eq!(exact.score, shaped.score, "J_n is scored with the true d_O");
    let learnt = |r: &EpisodeResult| r.transitions.iter().map(|t| f64::from(t.reward)).sum::<f64>();
    assert!(
        (learnt(&exact) - exact.score).abs() < 1e-4 * exact.score.abs(),
        "without a margin the agent learns J_n itself: {} vs {}",
        learnt(&exact),
        exact.score
    );
    let home = base.params.episode.home;
    let d_o = base.clearance.min_distance(&base.arm.pose(&home));
    let r = base.params.reward;
    let per_step = r.c3 * (obstacle_penalty(d_o - 0.04, r.delta_o, r.g) - obstacle_penalty(d_o, r.delta_o, r.g));
    let expected = exact.score - per_step * exact.transitions.len() as f64;
    assert!(
        per_step > 1.0 && (learnt(&shaped) - expected).abs() < 1e-4 * expected.abs(),
        "with a 4 cm margin each step costs {per_step:.2} more: learnt {} vs {expected}",
        learnt(&shaped)
    );
}

#[test]
fn the_shipped_policy_is_the_mean_of_the_last_episodes_mus() {
    let s = setup();
    let params = NafParams {
        warmup_steps: 64,
        episodes: 4,
        average_last_episodes: 2,
        ..s.params.naf
    };
    let mut env = ArmEnvironment::new(s.clone(), 5);
    let mut trainer = Trainer::new(&env, params, 5);
    let mut mus = Vec::new();
    for _ in 0..4 {
        trainer.train_episode(&mut env);
        mus.push(trainer.online_policy());
    }
    assert_eq!(trainer.averaged_episodes(), 2);
    let shipped = trainer.policy();
    let mut moved = 0.0f32;
    for (k, (w, b)) in shipped.layers().iter().enumerate() {
        let (w2, b2) = &mus[2].layers()[k];
        let (w3, b3) = &mus[3].layers()[k];
        let mean_w = (w2 + w3) * 0.5;
        let mean_b = (b2 + b3) * 0.5;
        assert!((w - &mean_w).amax() < 1e-6 && (b - &mean_b).amax() < 1e-6, "layer {k}");
        moved = moved.max((w3 - w2).amax());
    }
    // The two averaged policies differ, so the mean is neither of them.
    assert!(moved > 1e-4, "μ did not change between the averaged episodes ({moved})");
}

#[test]
fn a_policy_asking_more_than_the_joints_give_or_overflowing_is_refused_at_load() {
    use shared_control::config::PolicyDirs;
    use shared_control::control::naf::PolicyConfig;
    let s = setup();
    let shipped = load_policy(None).expect("shipped");
    let velocity = s.arm.limits().velocity;
    let with = |config: PolicyConfig, layers: Vec<_>| {
        let dir = tempfile::tempdir().expect("temp dir");
        files::write_policy(dir.path(), &Policy::new(config, layers)).expect("saves");
        let dirs = PolicyDirs {
            paper: Some(dir.path().to_path_buf()),
            scene: None,
        };
        let refused = dirs.load(None, velocity.as_slice()).map(|_| ()).expect_err("refused");
        (refused.to_string(), dir)
    };
    // `action_limit` 1e9 rad/s: named, with the joint's limit.
    let mut fast = shipped.config().clone();
    fast.action_limit[2] = 1e9;
    let (message, _dir) = with(fast, shipped.layers().to_vec());
    assert!(
        message.contains("action_limit[2] = 1000000000 rad/s") && message.contains("speed limit of 3.14 rad/s"),
        "{message}"
    );
    assert!(message.contains("policy.json"), "{message}");
    // Every weight 3e38: finite numbers, but the forward pass overflows.
    let huge = shipped
        .layers()
        .iter()
        .map(|(w, b)| (w.map(|_| 3e38f32), b.map(|_| 3e38f32)))
        .collect();
    let (message, _dir) = with(shipped.config().clone(), huge);
    assert!(message.contains("overflows"), "{message}");
    // The shipped one deploys.
    shipped
        .check_deployable(velocity.as_slice(), "shipped")
        .expect("the shipped policy deploys");
}
