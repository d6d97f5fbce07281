//! The MPC: its QP against known optima, its constraint linearisations against finite
//! differences, and the closed loop (no collision where `direct` collides, the ellipsoid margin
//! kept along every plan, a better J_n than `direct`, no jump when the solver fails).

use nalgebra::{DMatrix, DVector, Matrix3x6, Point3, RowVector6, Vector3};
use shared_control::config::Setup;
use shared_control::control::mpc::constraints::{Keepout, MpcObstacle, SphereConstraint, constraints_for};
use shared_control::control::mpc::ipm::{Ipm, IpmSettings};
use shared_control::control::mpc::predict::{PredictorKind, ReferencePredictor};
use shared_control::control::mpc::problem::StagedQp;
use shared_control::control::mpc::qp::{ConstraintSelection, Margin, Qp, QpShape, QpSolver, StageModel};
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
        selection: ConstraintSelection::Smallest(1),
        period: s.period(),
        control_period: s.period(),
        c1: s.params.reward.c1,
        c2: s.params.reward.c2,
        approach_decay: None,
        // Above the constraint multipliers of the tests below (2c2/τ² · 0.1 = 16 000).
        slack_penalty: 1e6,
        limits: s.arm.limits().clone(),
        limit_acceleration,
        max_iterations: 100,
        tolerance: 1e-10,
        fixed_iterations: None,
        warm_start: false,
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

    for solver in SOLVERS {
        let mut qp = Qp::new(shape(&s, n, false), solver);
        let solution = qp
            .solve(&s.params.episode.home, &JointVector::zeros(), &stages)
            .expect("solves");
        for k in 0..n {
            for i in 0..DOF {
                let (got, want) = (solution.u[k][i], expected[DOF * k + i]);
                assert!(
                    (got - want).abs() < 1e-6,
                    "{solver:?}: u[{k}][{i}] = {got}, optimum {want}"
                );
            }
        }
        assert!(solution.max_slack < 1e-8, "{solver:?}");
    }
}

/// Both QP solvers: the stage-wise one, and clarabel, its reference.
const SOLVERS: [QpSolver; 2] = [QpSolver::Stagewise, QpSolver::Clarabel];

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
    for solver in SOLVERS {
        let mut free = Qp::new(shape(&s, 1, false), solver);
        let solution = free
            .solve(&stage.q_bar, &JointVector::zeros(), std::slice::from_ref(&stage))
            .expect("solves");
        assert!(
            (solution.u[0][0] - 0.1 / tau).abs() < 1e-6,
            "{solver:?}: {}",
            solution.u[0]
        );
        assert!(solution.u[0].rows(1, 5).norm() < 1e-6, "{solver:?}");
        assert!(
            solution.max_slack < 1e-7,
            "{solver:?}: feasible, so no relaxation; slack {}",
            solution.max_slack
        );

        // From rest, the acceleration bound allows only a·τ = 0.6 rad/s: the hard problem is
        // infeasible, and the slack takes exactly the rest, 0.1 − 0.6 τ = 0.07.
        let mut bounded = Qp::new(shape(&s, 1, true), solver);
        let solution = bounded
            .solve(&stage.q_bar, &JointVector::zeros(), std::slice::from_ref(&stage))
            .expect("solves");
        assert!((solution.u[0][0] - 0.6).abs() < 1e-6, "{solver:?}: {}", solution.u[0]);
        assert!(
            (solution.max_slack - 0.07).abs() < 1e-6,
            "{solver:?}: slack {}",
            solution.max_slack
        );
    }
}

/// A horizon of stages like the MPC's, with random Jacobians, errors and speeds, and
/// `constraints` random obstacle constraints per step, some violated at the linearisation
/// point (so that they bind, or need their slack), near a joint's position limit.
fn random_horizon(s: &Setup, rng: &mut rand_chacha::ChaCha8Rng, horizon: usize, constraints: usize) -> Vec<StageModel> {
    use rand::Rng;
    let limits = s.arm.limits();
    let mut q = s.params.episode.home;
    // Joint 0 within reach of its upper limit over the horizon.
    q[0] = limits.upper[0] - 0.3;
    (0..horizon)
        .map(|_| {
            let u_bar = JointVector::from_fn(|i, _| rng.random_range(-0.6..0.6) * limits.velocity[i].min(1.0));
            q += u_bar * s.period();
            StageModel {
                q_bar: q,
                u_bar,
                p_bar: Point3::new(0.4, 0.1, 0.3),
                jacobian: Matrix3x6::from_fn(|_, _| rng.random_range(-0.6..0.6)),
                target: Point3::new(
                    0.4 + rng.random_range(-0.05..0.05),
                    0.1 + rng.random_range(-0.05..0.05),
                    0.3 + rng.random_range(-0.05..0.05),
                ),
                margins: (0..constraints)
                    .map(|_| {
                        let value = rng.random_range(-0.03..0.3);
                        Margin {
                            value,
                            gradient: RowVector6::from_fn(|_, _| rng.random_range(-1.0..1.0)),
                            metres: value * 0.2,
                        }
                    })
                    .collect(),
            }
        })
        .collect()
}

#[test]
fn the_stagewise_solver_finds_clarabels_optimum_on_random_horizons() {
    // The QPs of random linearisations, with every constraint or the smallest few, with and
    // without the acceleration bound: the two solvers plan the same speeds, to far below what a
    // servo could tell apart.
    let s = setup();
    let mut rng = rng(34);
    let mut worst = 0.0f64;
    let mut relaxed = 0;
    for case in 0..40 {
        let constraints = 1 + case % 13;
        let stages = random_horizon(&s, &mut rng, 20, constraints);
        let mut shape = shape(&s, 20, case % 2 == 0);
        shape.slack_penalty = 1e4;
        shape.tolerance = 1e-8;
        shape.selection = if case % 3 == 0 {
            ConstraintSelection::All
        } else {
            ConstraintSelection::Smallest(constraints.min(4))
        };
        let u_prev = stages[0].u_bar;
        let solve = |solver| {
            Qp::new(shape.clone(), solver)
                .solve(&stages[0].q_bar, &u_prev, &stages)
                .unwrap_or_else(|e| panic!("case {case}, {solver:?}: {e}"))
        };
        let (stagewise, reference) = (solve(QpSolver::Stagewise), solve(QpSolver::Clarabel));
        for (k, (a, b)) in stagewise.u.iter().zip(&reference.u).enumerate() {
            let difference = (a - b).amax();
            assert!(difference < 1e-4, "case {case}, step {k}: {a} vs clarabel {b}");
            worst = worst.max(difference);
        }
        assert!(
            (stagewise.max_slack - reference.max_slack).abs() < 1e-6,
            "case {case}: slack {} vs clarabel {}",
            stagewise.max_slack,
            reference.max_slack
        );
        relaxed += usize::from(reference.max_slack > 1e-6);
        assert!(
            stagewise.iterations <= 30,
            "case {case}: {} iterations",
            stagewise.iterations
        );
    }
    // The cases exercised the slack, and not only it.
    assert!((1..40).contains(&relaxed), "{relaxed} of 40 cases relaxed");
    eprintln!("largest difference in a planned speed: {worst:.2e} rad/s");
}

#[test]
fn the_fixed_iteration_mode_takes_its_iterations_and_keeps_its_best_point() {
    // K iterations past convergence: the best point met is clarabel's optimum; a K far too
    // small still gives a finite plan, never an error.
    let s = setup();
    let mut rng = rng(43);
    for case in 0..12 {
        let stages = random_horizon(&s, &mut rng, 20, 1 + case % 7);
        let mut shape = shape(&s, 20, case % 2 == 0);
        shape.slack_penalty = 1e4;
        shape.tolerance = 1e-8;
        shape.selection = ConstraintSelection::Smallest(4);
        let u_prev = stages[0].u_bar;
        let reference = Qp::new(shape.clone(), QpSolver::Clarabel)
            .solve(&stages[0].q_bar, &u_prev, &stages)
            .expect("clarabel solves");
        shape.fixed_iterations = Some(30);
        let fixed = Qp::new(shape.clone(), QpSolver::Stagewise)
            .solve(&stages[0].q_bar, &u_prev, &stages)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        assert!(fixed.iterations <= 30, "case {case}: {} iterations", fixed.iterations);
        for (k, (a, b)) in fixed.u.iter().zip(&reference.u).enumerate() {
            assert!((a - b).amax() < 1e-4, "case {case}, step {k}: {a} vs clarabel {b}");
        }
        shape.fixed_iterations = Some(2);
        let short = Qp::new(shape, QpSolver::Stagewise)
            .solve(&stages[0].q_bar, &u_prev, &stages)
            .unwrap_or_else(|e| panic!("case {case}, 2 iterations: {e}"));
        assert_eq!(short.iterations, 2, "case {case}");
        assert!(short.u.iter().all(|u| u.iter().all(|v| v.is_finite())), "case {case}");
    }
}

#[test]
fn a_warm_started_sequence_finds_each_optimum_in_fewer_iterations() {
    // QPs one tick's motion apart, as the real-time iteration solves them: each warm-started
    // solve plans clarabel's speeds, and the sequence takes fewer iterations than cold starts.
    let s = setup();
    let mut rng = rng(44);
    let base = random_horizon(&s, &mut rng, 20, 6);
    let mut shape = shape(&s, 20, true);
    shape.slack_penalty = 1e4;
    shape.tolerance = 1e-8;
    shape.selection = ConstraintSelection::Smallest(6);
    let mut warm_shape = shape.clone();
    warm_shape.warm_start = true;
    let (mut warm, mut cold) = (
        Qp::new(warm_shape, QpSolver::Stagewise),
        Qp::new(shape.clone(), QpSolver::Stagewise),
    );
    let (mut warm_iterations, mut cold_iterations) = (0, 0);
    for tick in 0..15 {
        use rand::Rng;
        let stages: Vec<StageModel> = base
            .iter()
            .map(|stage| {
                let mut stage = stage.clone();
                stage.target += Vector3::new(0.002, -0.001, 0.001) * tick as f64;
                for margin in &mut stage.margins {
                    margin.value += rng.random_range(-0.002..0.002);
                }
                stage
            })
            .collect();
        let u_prev = stages[0].u_bar;
        let reference = Qp::new(shape.clone(), QpSolver::Clarabel)
            .solve(&stages[0].q_bar, &u_prev, &stages)
            .expect("clarabel solves");
        let from_warm = warm.solve(&stages[0].q_bar, &u_prev, &stages).expect("warm solve");
        let from_cold = cold.solve(&stages[0].q_bar, &u_prev, &stages).expect("cold solve");
        for (k, (a, b)) in from_warm.u.iter().zip(&reference.u).enumerate() {
            assert!((a - b).amax() < 1e-4, "tick {tick}, step {k}: {a} vs clarabel {b}");
        }
        warm_iterations += from_warm.iterations;
        cold_iterations += from_cold.iterations;
    }
    assert!(
        warm_iterations < cold_iterations,
        "{warm_iterations} iterations warm, {cold_iterations} cold"
    );
    eprintln!("{warm_iterations} iterations warm, {cold_iterations} cold over 15 QPs");
}

#[test]
fn constraint_gradients_equal_finite_differences() {
    let s = setup();
    let constraints = constraints_for(&s.arm, &s.cover, &s.scene, MpcObstacle::Ellipsoid);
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
    assert!((predictor.predict(&fitted, 1.0) - (now + v)).norm() < 1e-12);
    let mut hold = ReferencePredictor::new(PredictorKind::Hold, 4, 0.05);
    hold.observe(p0);
    hold.observe(now);
    assert_eq!(hold.predict(&hold.velocity(), 1.0), now);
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
    fn report(&self) -> shared_control::control::ControllerReport {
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
    let report = log.summary.controller_report.mpc.expect("mpc figures");
    assert_eq!(report.qp_iterations_mean, 1.0, "real-time iteration: one QP per tick");
    assert_eq!(report.fallback_ticks, 0);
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
        let constraints = constraints_for(&s.arm, &s.cover, &s.scene, MpcObstacle::Ellipsoid);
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
    assert_eq!(log.summary.controller_report.mpc.expect("mpc figures").relaxed_ticks, 0);
}

#[test]
fn a_solve_over_its_time_budget_is_abandoned_for_the_fallback_in_real_time_only() {
    for solver in SOLVERS {
        let mut shipped = setup();
        shipped.params.mpc.solver = solver;
        let mut s = shipped.clone();
        // A budget no solve can meet (1 µs). In real time every tick gives its QP up and falls
        // back, so an overrunning solver cannot hold the command past its tick.
        s.params.mpc.solver_time_limit_s = 1e-6;
        let trace = synth::generate(TraceSet::Set1, 4, 0, 8.0);
        let mut controller = mpc(&s).with_time_budget();
        let log = simulate(&s, &mut controller, &trace);
        let stats = controller.stats();
        assert_eq!(stats.fallback_ticks, log.steps.len(), "{solver:?}: {stats:?}");
        assert!(
            log.steps.iter().all(|r| r.qd == JointVector::zeros()),
            "{solver:?}: no plan, so the arm is held"
        );
        // Offline the budget is not applied: the same episode as with the shipped one, step
        // for step, however long the solves took.
        let mut offline = mpc(&s);
        let unbudgeted = simulate(&s, &mut offline, &trace);
        assert_eq!(offline.stats().fallback_ticks, 0, "{solver:?}");
        let mut reference = mpc(&shipped);
        let with_shipped = simulate(&shipped, &mut reference, &trace);
        let commands = |log: &EpisodeLog| log.steps.iter().map(|r| r.qd).collect::<Vec<_>>();
        assert_eq!(commands(&unbudgeted), commands(&with_shipped), "{solver:?}");
    }
}

#[test]
fn the_closed_loop_is_the_same_with_either_solver() {
    let mut s = setup();
    let trace = through_box_trace();
    let stagewise = simulate(&s, &mut mpc(&s), &trace);
    s.params.mpc.solver = QpSolver::Clarabel;
    let reference = simulate(&s, &mut mpc(&s), &trace);
    let (a, b) = (stagewise.summary.returns.j_hat_n, reference.summary.returns.j_hat_n);
    assert!((a - b).abs() <= 0.005 * b.abs(), "J_hat_n {a} vs clarabel {b}");
    assert_eq!(stagewise.summary.collisions, 0);
    assert_eq!(reference.summary.collisions, 0);
    for report in [&stagewise, &reference].map(|l| l.summary.controller_report.mpc.expect("mpc figures")) {
        assert_eq!(report.fallback_ticks, 0, "{report:?}");
    }
    assert_eq!(
        stagewise.summary.controller_report.mpc.map(|m| m.solver),
        Some(QpSolver::Stagewise)
    );
    assert_eq!(
        reference.summary.controller_report.mpc.map(|m| m.solver),
        Some(QpSolver::Clarabel)
    );
}

#[test]
fn every_constraint_of_the_fine_cover_at_every_step_avoids_the_box() {
    let mut s = Setup::load(&shared_control::config::SetupFiles {
        cover: Some("fine".to_owned()),
        ..Default::default()
    })
    .expect("cover loads");
    s.params.mpc.constraint_slots = ConstraintSelection::All;
    let mut controller = mpc(&s);
    let log = simulate(&s, &mut controller, &through_box_trace());
    assert_eq!(log.summary.collisions, 0);
    assert!(log.summary.min_distance_m.expect("obstacles") > 0.005);
    let stats = controller.stats();
    assert_eq!((stats.fallback_ticks, stats.relaxed_ticks), (0, 0), "{stats:?}");
    // 23 spheres against the box, and all but the ones of constant height against the table.
    assert!(
        controller.constraints().len() > 40,
        "{}",
        controller.constraints().len()
    );
}

#[test]
fn at_a_real_arms_500_hz_the_mpc_still_plans_a_second_ahead() {
    // A 2 ms loop with the model's step kept at 50 ms: the same 20-step horizon, planned again
    // every tick. The arm avoids the box, and tracks as well as at 20 Hz.
    let slow = setup();
    let mut fast = setup();
    fast.params.episode.time_step_s = 0.002;
    fast.params.mpc.prediction_step_s = Some(0.05);
    fast.params.mpc.solver_time_limit_s = 0.0015;
    fast.params.validate().expect("a valid 500 Hz set-up");
    let trace = through_box_trace();
    let at_20_hz = simulate(&slow, &mut mpc(&slow), &trace);
    let mut controller = mpc(&fast);
    let at_500_hz = simulate(&fast, &mut controller, &trace);
    let ratio = at_500_hz.steps.len() as f64 / at_20_hz.steps.len() as f64;
    assert!((ratio - 25.0).abs() < 0.1, "{ratio} times the ticks");
    assert_eq!(at_500_hz.summary.collisions, 0);
    assert!(at_500_hz.summary.min_distance_m.expect("obstacles") > 0.005);
    assert_eq!(controller.stats().fallback_ticks, 0);
    // The acceleration bound is per control period: no command jumps more than a·2 ms.
    let step = fast.arm.limits().acceleration * 0.002;
    for pair in at_500_hz.steps.windows(2) {
        for i in 0..DOF {
            assert!(
                (pair[1].qd[i] - pair[0].qd[i]).abs() <= step[i] + 1e-9,
                "jump at {} s",
                pair[1].t
            );
        }
    }
    let error =
        |log: &EpisodeLog| log.steps.iter().map(|r| (r.p_e - r.p_d).norm()).sum::<f64>() / log.steps.len() as f64;
    assert!(
        error(&at_500_hz) < 1.5 * error(&at_20_hz),
        "mean tracking error {} m at 500 Hz, {} m at 20 Hz",
        error(&at_500_hz),
        error(&at_20_hz)
    );
}

/// A horizon of `n` stages of the MPC's shape, written directly: random tracking blocks and
/// effort bands, four obstacle rows a stage (some broken at d = 0), speed intervals on every
/// joint.
fn random_staged_qp(rng: &mut rand_chacha::ChaCha8Rng, n: usize) -> StagedQp {
    use rand::Rng;
    use shared_control::control::mpc::problem::{Interval, SLACK, STAGE, StageRow, StageVector};
    let mut qp = StagedQp::default();
    for k in 0..n {
        let jacobian =
            nalgebra::SMatrix::<f64, 3, STAGE>::from_fn(
                |_, j| {
                    if j == SLACK { 0.0 } else { rng.random_range(-1.0..1.0) }
                },
            );
        let mut hessian = jacobian.transpose() * jacobian * 10.0;
        let mut coupling = StageVector::zeros();
        for i in 0..SLACK {
            hessian[(i, i)] += 4.0;
            if k > 0 {
                coupling[i] = -2.0;
            }
        }
        let mut linear = StageVector::from_fn(|_, _| rng.random_range(-1.0..1.0));
        linear[SLACK] = 1e3;
        qp.hessian.push(hessian);
        qp.coupling.push(coupling);
        qp.linear.push(linear);
        for _ in 0..4 {
            let mut a = StageVector::from_fn(|_, _| rng.random_range(-1.0..1.0));
            a[SLACK] = -1.0;
            qp.stage_rows.push(StageRow {
                stage: k,
                a,
                bound: rng.random_range(-0.05..0.3),
            });
        }
        for coordinate in 0..SLACK {
            qp.intervals.push(Interval {
                stage: k,
                coordinate,
                differenced: k > 0,
                upper: rng.random_range(0.02..0.2),
                lower: rng.random_range(0.02..0.2),
            });
        }
    }
    qp
}

#[test]
fn the_stagewise_solver_gives_the_same_bits_on_every_cpu() {
    // Where the CPU has AVX2 the iterations run a build for it: the same operations in the same
    // order, so bit for bit the portable build's answer (elsewhere both are the portable one).
    let mut rng = rng(45);
    let settings = IpmSettings {
        max_iterations: 50,
        tolerance: 1e-8,
        time_limit_s: f64::INFINITY,
        fixed_iterations: None,
        warm_start: false,
    };
    for case in 0..20 {
        let qp = random_staged_qp(&mut rng, 20);
        let (mut detected, mut portable) = (Ipm::new(), Ipm::new());
        let a = detected
            .solve(&qp, &settings)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        let b = portable
            .solve_portable(&qp, &settings)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        assert_eq!(a.iterations, b.iterations, "case {case}");
        for (x, y) in a.z.iter().zip(b.z) {
            for (u, v) in x.iter().zip(y.iter()) {
                assert_eq!(u.to_bits(), v.to_bits(), "case {case}: {u} vs {v}");
            }
        }
    }
}
