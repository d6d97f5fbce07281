//! The MPC: its QP against known optima, its constraint linearisations against finite
//! differences, and the closed loop (no collision where `direct` collides, the ellipsoid margin
//! kept along every plan, a better J_n than `direct`, no jump when the solver fails).

use nalgebra::{DMatrix, DVector, Matrix3x6, Point3, RowVector6, Vector3};
use shared_control::config::Setup;
use shared_control::control::mpc::constraints::{Keepout, SphereConstraint, constraints_for};
use shared_control::control::mpc::predict::{PredictorKind, ReferencePredictor};
use shared_control::control::mpc::qp::{Margin, Qp, QpShape, StageModel};
use shared_control::control::{Controller, Mpc, Observation};
use shared_control::episode::{self, EpisodeLog};
use shared_control::link::SimLink;
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::robot::{DOF, JointVector};

use crate::common::{random_q, rng, setup, through_box_trace};

fn mpc(s: &Setup) -> Mpc {
    s.plant().mpc()
}

fn simulate(s: &Setup, controller: &mut dyn Controller, trace: &Trace) -> EpisodeLog {
    episode::run(s, trace, controller, &mut SimLink::at_home(&s.arm_setup()), &mut |_| {}).expect("episode runs")
}

fn shape(s: &Setup, horizon: usize, limit_acceleration: bool) -> QpShape {
    QpShape {
        horizon,
        slots: 1,
        period: s.period(),
        c1: s.params.reward.c1,
        c2: s.params.reward.c2,
        // Above the constraint multipliers of the tests below (2c2/τ² · 0.1 = 16 000).
        slack_penalty: 1e6,
        limits: s.arm.limits().clone(),
        limit_acceleration,
        max_iterations: 100,
        tolerance: 1e-10,
        time_limit_s: 10.0,
    }
}

/// A stage with a random Jacobian, error and linearisation speed, and no obstacle constraint
/// (its one slot holds a constraint that never binds).
fn free_stage(rng: &mut rand_chacha::ChaCha8Rng, q_bar: JointVector) -> StageModel {
    use rand::Rng;
    StageModel {
        q_bar,
        u_bar: JointVector::from_fn(|_, _| rng.random_range(-0.2..0.2)),
        p_bar: Point3::new(0.4, 0.1, 0.3),
        jacobian: Matrix3x6::from_fn(|_, _| rng.random_range(-0.5..0.5)),
        target: Point3::new(
            0.4 + rng.random_range(-0.02..0.02),
            0.1,
            0.3 + rng.random_range(-0.02..0.02),
        ),
        margins: vec![Margin {
            value: 10.0,
            gradient: RowVector6::zeros(),
            metres: 10.0,
        }],
    }
}

#[test]
fn unconstrained_qp_matches_the_normal_equations() {
    // Cost in the stacked speeds U = (u_0 … u_{N−1}): q_k = q̄_k + d_k with
    // d_k = τ Σ_{j<k} (u_j − ū_j); minimise Σ ½c1‖e_k + J_k d_k‖² + c2‖u_k‖². Built here
    // densely from the definition and solved as H U = −g.
    let s = setup();
    let (n, tau, c1, c2) = (4, s.period(), s.params.reward.c1, s.params.reward.c2);
    let mut rng = rng(30);
    let stages: Vec<StageModel> = (0..n).map(|_| free_stage(&mut rng, s.params.episode.home)).collect();
    let mut h = DMatrix::<f64>::zeros(DOF * n, DOF * n);
    let mut g = DVector::<f64>::zeros(DOF * n);
    let u_bar = DVector::from_iterator(DOF * n, stages.iter().flat_map(|st| st.u_bar.iter().copied()));
    for (k, st) in stages.iter().enumerate() {
        // d_{k+1} = τ S_k (U − Ū), S_k sums the blocks 0..=k.
        let mut sel = DMatrix::<f64>::zeros(DOF, DOF * n);
        for j in 0..=k {
            sel.view_mut((0, DOF * j), (DOF, DOF)).fill_with_identity();
        }
        let jac = DMatrix::from_iterator(3, DOF, st.jacobian.iter().copied());
        let a = &jac * &sel * tau;
        let e = DVector::from_iterator(3, (st.p_bar - st.target).iter().copied());
        let offset = &e - &a * &u_bar;
        h += a.transpose() * &a * c1;
        g += a.transpose() * offset * c1;
    }
    h += DMatrix::<f64>::identity(DOF * n, DOF * n) * (2.0 * c2);
    let expected = h.lu().solve(&(-g)).expect("positive definite");

    let mut qp = Qp::new(shape(&s, n, false));
    let solution = qp
        .solve(&s.params.episode.home, &JointVector::zeros(), &stages)
        .expect("solves");
    for k in 0..n {
        for i in 0..DOF {
            let (got, want) = (solution.u[k][i], expected[DOF * k + i]);
            assert!((got - want).abs() < 1e-6, "u[{k}][{i}] = {got}, optimum {want}");
        }
    }
    assert!(solution.max_slack < 1e-8);
}

#[test]
fn an_obstacle_constraint_binds_and_relaxes_exactly_when_it_must() {
    let s = setup();
    let tau = s.period();
    // One step, tracking already perfect: the optimum without constraints is u = 0. The
    // constraint −0.1 + d_1 ≥ 0 pushes joint 1 by 0.1 rad, i.e. u = 0.1/τ = 2 rad/s.
    let stage = StageModel {
        q_bar: s.params.episode.home,
        u_bar: JointVector::zeros(),
        p_bar: Point3::new(0.4, 0.1, 0.3),
        jacobian: Matrix3x6::zeros(),
        target: Point3::new(0.4, 0.1, 0.3),
        margins: vec![Margin {
            value: -0.1,
            gradient: RowVector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            metres: -0.1,
        }],
    };
    let mut free = Qp::new(shape(&s, 1, false));
    let solution = free
        .solve(&stage.q_bar, &JointVector::zeros(), std::slice::from_ref(&stage))
        .expect("solves");
    assert!((solution.u[0][0] - 0.1 / tau).abs() < 1e-6, "{}", solution.u[0]);
    assert!(solution.u[0].rows(1, 5).norm() < 1e-6);
    assert!(
        solution.max_slack < 1e-7,
        "feasible: no relaxation, slack {}",
        solution.max_slack
    );

    // From rest, the acceleration bound allows only a·τ = 0.6 rad/s: the hard problem is
    // infeasible, and the slack takes exactly the rest, 0.1 − 0.6 τ = 0.07.
    let mut bounded = Qp::new(shape(&s, 1, true));
    let solution = bounded
        .solve(&stage.q_bar, &JointVector::zeros(), std::slice::from_ref(&stage))
        .expect("solves");
    assert!((solution.u[0][0] - 0.6).abs() < 1e-6, "{}", solution.u[0]);
    assert!((solution.max_slack - 0.07).abs() < 1e-6, "slack {}", solution.max_slack);
}

#[test]
fn constraint_gradients_equal_finite_differences() {
    let s = setup();
    let constraints = constraints_for(&s.arm, &s.cover, &s.scene);
    // 7 spheres against the box, 6 against the table (the shoulder sphere never changes height).
    assert_eq!(constraints.len(), 13);
    assert_eq!(
        constraints
            .iter()
            .filter(|c| matches!(c.keepout, Keepout::Table(_)))
            .count(),
        6
    );
    let mut rng = rng(31);
    let h = 1e-6;
    for _ in 0..40 {
        let q = random_q(&s.arm, &mut rng);
        let pose = s.arm.pose(&q);
        for constraint in &constraints {
            let sphere = &s.cover.spheres()[constraint.sphere];
            let g_of = |q: &JointVector| {
                let c = s.arm.pose(q).link(sphere.link) * sphere.center;
                constraint.margin(&c, sphere.radius).0
            };
            let center = pose.link(sphere.link) * sphere.center;
            let (_, grad_c) = constraint.margin(&center, sphere.radius);
            // ∂g/∂c against finite differences in c.
            for axis in 0..3 {
                let mut dc = Vector3::zeros();
                dc[axis] = h;
                let numeric = (constraint.margin(&(center + dc), sphere.radius).0
                    - constraint.margin(&(center - dc), sphere.radius).0)
                    / (2.0 * h);
                assert!((grad_c[axis] - numeric).abs() < 1e-6, "∂g/∂c_{axis}");
            }
            // ∂g/∂q = ∂g/∂c · J_c against finite differences in q.
            let grad_q = grad_c.transpose() * s.arm.point_jacobian(&pose, sphere.link, &center);
            for i in 0..DOF {
                let (mut plus, mut minus) = (q, q);
                plus[i] += h;
                minus[i] -= h;
                let numeric = (g_of(&plus) - g_of(&minus)) / (2.0 * h);
                assert!(
                    (grad_q[i] - numeric).abs() < 1e-6,
                    "∂g/∂q_{i}: {} vs {numeric}",
                    grad_q[i]
                );
            }
        }
    }
}

#[test]
fn the_grown_ellipsoid_keeps_spheres_off_the_box() {
    // g ≥ 0 for a sphere means the sphere does not meet the box (the grown ellipsoid contains
    // the Minkowski sum of ellipsoid and sphere, which contains box ⊕ sphere).
    let s = setup();
    let b = &s.scene.boxes[0];
    let constraint = SphereConstraint {
        sphere: 0,
        keepout: Keepout::Ellipsoid(b.ellipsoid()),
        obstacle: Some(0),
    };
    let mut rng = rng(32);
    use rand::Rng;
    for _ in 0..20000 {
        let r = rng.random_range(0.02..0.16);
        let c = b.center + Vector3::from_fn(|_, _| rng.random_range(-0.8..0.8));
        if constraint.margin(&c, r).0 >= 0.0 {
            let outside = ((c - b.center).abs() - b.half_extents()).map(|v| v.max(0.0)).norm();
            assert!(
                outside >= r,
                "sphere r {r} at {c} is clear of the ellipsoid but {outside} from the box"
            );
        }
    }
}

#[test]
fn constant_velocity_prediction_extrapolates_a_straight_line() {
    let mut predictor = ReferencePredictor::new(PredictorKind::ConstantVelocity, 4, 0.05);
    let v = Vector3::new(0.2, -0.1, 0.05);
    let p0 = Point3::new(0.4, 0.1, 0.3);
    for k in 0..10 {
        predictor.observe(p0 + v * (k as f64 * 0.05));
    }
    let fitted = predictor.velocity();
    assert!((fitted - v).norm() < 1e-12, "{fitted}");
    let now = p0 + v * 0.45;
    assert!((predictor.predict(&fitted, 20) - (now + v)).norm() < 1e-12);
    let mut hold = ReferencePredictor::new(PredictorKind::Hold, 4, 0.05);
    hold.observe(p0);
    hold.observe(now);
    assert_eq!(hold.predict(&hold.velocity(), 20), now);
}

/// Wraps the MPC and checks every plan it makes: the planned configurations keep every
/// sphere outside the grown ellipsoid (nonlinear check of the linearised constraint).
struct Checked {
    mpc: Mpc,
    setup: Setup,
    worst: f64,
}

impl Controller for Checked {
    fn name(&self) -> &str {
        "checked-mpc"
    }
    fn reset(&mut self) {
        self.mpc.reset();
    }
    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        let u = self.mpc.act(obs);
        let s = &self.setup;
        let mut q = obs.q + u * s.period();
        let plan: Vec<JointVector> = std::iter::once(u).chain(self.mpc.plan().copied()).collect();
        for (k, step) in plan.iter().enumerate() {
            if k > 0 {
                q += step * s.period();
            }
            let pose = s.arm.pose(&q);
            for c in self.mpc.constraints() {
                if let Keepout::Ellipsoid(_) = c.keepout {
                    let sphere = &s.cover.spheres()[c.sphere];
                    let g = c.margin(&(pose.link(sphere.link) * sphere.center), sphere.radius).0;
                    self.worst = self.worst.min(g);
                }
            }
        }
        u
    }
    fn report(&self) -> Option<(&'static str, serde_json::Value)> {
        self.mpc.report()
    }
}

#[test]
fn mpc_avoids_the_box_where_direct_collides_and_keeps_its_margin_along_every_plan() {
    let s = setup();
    let trace = through_box_trace();
    let direct = simulate(&s, &mut s.plant().direct(), &trace);
    let mut checked = Checked {
        mpc: mpc(&s),
        setup: s.clone(),
        worst: f64::INFINITY,
    };
    let log = simulate(&s, &mut checked, &trace);
    assert!(direct.summary.collisions > 0);
    assert_eq!(log.summary.collisions, 0, "{:?}", log.summary);
    assert!(log.summary.min_distance_m.expect("obstacles") > 0.005);
    // Plans are linearised, so their nonlinear margin may dip below zero by the linearisation
    // error; it stays within the safety margin the constraints add.
    assert!(
        checked.worst > -0.01,
        "a plan entered the ellipsoid: g = {}",
        checked.worst
    );
    // Collisions are what direct pays for: the MPC's return is better.
    assert!(
        log.summary.returns.j_n > direct.summary.returns.j_n,
        "mpc J_n {} vs direct {}",
        log.summary.returns.j_n,
        direct.summary.returns.j_n
    );
    let report = &log.summary.controller_report["mpc"];
    assert_eq!(
        report["qp_iterations_mean"], 1.0,
        "real-time iteration: one QP per tick"
    );
    assert_eq!(report["fallback_ticks"], 0);
}

#[test]
fn no_collisions_on_twenty_traces_of_each_set() {
    let s = setup();
    let traces: Vec<Trace> = [TraceSet::Set1, TraceSet::Set2, TraceSet::Set3]
        .into_iter()
        .flat_map(|set| (0..20).map(move |i| synth::generate(set, 2026, i, 40.0)))
        .collect();
    let collided: Vec<String> = std::thread::scope(|scope| {
        let workers: Vec<_> = traces
            .chunks(traces.len().div_ceil(2))
            .map(|chunk| {
                let s = s.clone();
                scope.spawn(move || {
                    chunk
                        .iter()
                        .filter_map(|t| {
                            let log = simulate(&s, &mut mpc(&s), t);
                            (log.summary.collisions > 0)
                                .then(|| format!("{}: {} steps", t.name(), log.summary.collisions))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers.into_iter().flat_map(|w| w.join().expect("worker")).collect()
    });
    assert!(collided.is_empty(), "collisions: {collided:?}");
}

#[test]
fn a_failing_solver_never_yields_a_jump_or_a_nan() {
    let mut s = setup();
    // Too few interior-point iterations: most QPs fail and the controller lives on its
    // fallbacks (the rest of the last plan, then a stop).
    s.params.mpc.solver_max_iterations = 5;
    let mut controller = mpc(&s);
    let log = simulate(&s, &mut controller, &synth::generate(TraceSet::Set2, 4, 0, 20.0));
    let stats = controller.stats();
    assert!(stats.fallback_ticks > 0, "{stats:?}");
    let step = s.arm.limits().acceleration * s.period();
    let mut previous = JointVector::zeros();
    for row in &log.steps {
        assert!(row.qd.iter().all(|v| v.is_finite()));
        for i in 0..DOF {
            assert!((row.qd[i] - previous[i]).abs() <= step[i] + 1e-9, "jump at {} s", row.t);
        }
        previous = row.qd;
    }
    // No solution at all: the arm is brought to rest.
    s.params.mpc.solver_max_iterations = 1;
    let mut hopeless = mpc(&s);
    let log = simulate(&s, &mut hopeless, &synth::generate(TraceSet::Set1, 4, 0, 8.0));
    assert_eq!(hopeless.stats().stop_ticks, log.steps.len());
    assert!(log.steps.iter().all(|r| r.qd == JointVector::zeros()));
}

#[test]
fn every_table_constraint_can_be_met_and_only_constant_ones_are_left_out() {
    for name in ["paper", "fine"] {
        let s = Setup::load(&shared_control::config::SetupFiles {
            cover: Some(name.to_owned()),
            ..Default::default()
        })
        .expect("cover loads");
        let constraints = constraints_for(&s.arm, &s.cover, &s.scene);
        let mut rng = rng(33);
        let configurations: Vec<JointVector> = (0..200).map(|_| random_q(&s.arm, &mut rng)).collect();
        for (index, sphere) in s.cover.spheres().iter().enumerate() {
            let heights: Vec<f64> = configurations
                .iter()
                .map(|q| (s.arm.pose(q).link(sphere.link) * sphere.center).z)
                .collect();
            let constant = heights.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
                - heights.iter().fold(f64::INFINITY, |a, &b| a.min(b))
                < 1e-9;
            let has_table = constraints
                .iter()
                .any(|c| c.sphere == index && matches!(c.keepout, Keepout::Table(_)));
            assert_eq!(
                has_table, !constant,
                "{name} sphere {index}: constant height {constant}, table constraint {has_table}"
            );
            if has_table {
                assert!(
                    heights.iter().any(|z| z - sphere.radius > 0.05),
                    "{name} sphere {index} can rise above the table"
                );
            }
        }
    }
}

#[test]
fn the_fine_cover_also_avoids_the_box() {
    let s = Setup::load(&shared_control::config::SetupFiles {
        cover: Some("fine".to_owned()),
        ..Default::default()
    })
    .expect("cover loads");
    let log = simulate(&s, &mut mpc(&s), &through_box_trace());
    assert_eq!(log.summary.collisions, 0);
    assert_eq!(log.summary.controller_report["mpc"]["relaxed_ticks"], 0);
}

#[test]
fn a_solve_over_its_time_budget_is_abandoned_for_the_fallback_in_real_time_only() {
    let mut s = setup();
    // A budget no solve can meet (1 µs). In real time every tick gives its QP up and falls
    // back, so an overrunning solver cannot hold the command past its tick.
    s.params.mpc.solver_time_limit_s = 1e-6;
    let trace = synth::generate(TraceSet::Set1, 4, 0, 8.0);
    let mut controller = mpc(&s).with_time_budget();
    let log = simulate(&s, &mut controller, &trace);
    let stats = controller.stats();
    assert_eq!(stats.fallback_ticks, log.steps.len(), "{stats:?}");
    assert!(
        log.steps.iter().all(|r| r.qd == JointVector::zeros()),
        "no plan: the arm is held"
    );
    // Offline the budget is not applied: the same episode as with the shipped one, step for
    // step, however long the solves took.
    let mut offline = mpc(&s);
    let unbudgeted = simulate(&s, &mut offline, &trace);
    assert_eq!(offline.stats().fallback_ticks, 0);
    let shipped = setup();
    let mut reference = mpc(&shipped);
    let with_shipped = simulate(&shipped, &mut reference, &trace);
    let commands = |log: &shared_control::episode::EpisodeLog| log.steps.iter().map(|r| r.qd).collect::<Vec<_>>();
    assert_eq!(commands(&unbudgeted), commands(&with_shipped));
}
