//! The shield's dedicated QP solver against clarabel (the interior-point solver the MPC uses) on
//! random problems of the shield's shape: W = I + β JᵀJ, the unconstrained minimum at u_nom,
//! barrier rows, and box bounds; including dependent and duplicate rows and infeasible sets.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{SMatrix, SVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shared_control::shield::qp::{self, QpFailure, Row};

/// clarabel's answer: `Some(x)` when solved, `None` when it proves the rows infeasible.
fn reference<const N: usize>(w: &SMatrix<f64, N, N>, c: &SVector<f64, N>, rows: &[Row<N>]) -> Option<SVector<f64, N>> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for col in 0..N {
        for row in 0..=col {
            rowval.push(row);
            nzval.push(w[(row, col)]);
        }
        colptr.push(rowval.len());
    }
    let p = CscMatrix::new(N, N, colptr, rowval, nzval);
    // a·x ≥ b as −a·x ≤ −b in the nonnegative cone.
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for col in 0..N {
        for (i, (a, _)) in rows.iter().enumerate() {
            rowval.push(i);
            nzval.push(-a[col]);
        }
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(rows.len(), N, colptr, rowval, nzval);
    let b: Vec<f64> = rows.iter().map(|(_, b)| -b).collect();
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        ..DefaultSettings::default()
    };
    let cones = [SupportedConeT::NonnegativeConeT(rows.len())];
    let mut solver = DefaultSolver::new(&p, c.as_slice(), &a, &b, &cones, settings).unwrap();
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Some(SVector::from_column_slice(&solver.solution.x)),
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => None,
        other => panic!("clarabel stopped with {other:?}"),
    }
}

fn objective<const N: usize>(w: &SMatrix<f64, N, N>, c: &SVector<f64, N>, x: &SVector<f64, N>) -> f64 {
    0.5 * (x.transpose() * w * x)[0] + c.dot(x)
}

/// A problem of the shield's shape with `barriers` random rows; some rows repeat or are
/// multiples of others, and some make the set empty.
fn problem<const N: usize>(
    rng: &mut ChaCha8Rng,
    barriers: usize,
) -> (SMatrix<f64, N, N>, SVector<f64, N>, Vec<Row<N>>) {
    let jacobian = SMatrix::<f64, 3, N>::from_fn(|_, _| rng.random_range(-1.0..1.0));
    let w = SMatrix::<f64, N, N>::identity() + 50.0 * jacobian.transpose() * jacobian;
    let u_nom = SVector::<f64, N>::from_fn(|_, _| rng.random_range(-3.0..3.0));
    let c = -(w * u_nom);
    let mut rows: Vec<Row<N>> = Vec::new();
    for _ in 0..barriers {
        let row = match rng.random_range(0..10) {
            0 if !rows.is_empty() => rows[rng.random_range(0..rows.len())],
            1 if !rows.is_empty() => {
                let (a, b) = rows[rng.random_range(0..rows.len())];
                (a * 2.0, b * 2.0)
            }
            _ => (
                SVector::from_fn(|_, _| rng.random_range(-1.0..1.0)),
                rng.random_range(-0.5..0.5),
            ),
        };
        rows.push(row);
    }
    for j in 0..N {
        let lo = rng.random_range(-3.2..0.5);
        let hi = lo + rng.random_range(0.0..3.0);
        let e = SVector::<f64, N>::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
        rows.push((e, lo));
        rows.push((-e, -hi));
    }
    (w, c, rows)
}

/// Our solver's answer is clarabel's: the same optimum, every row met (`true`), or both find
/// the rows infeasible (`false`); panics otherwise.
fn same_answer_as_clarabel<const N: usize>(
    case: usize,
    w: &SMatrix<f64, N, N>,
    c: &SVector<f64, N>,
    rows: &[Row<N>],
) -> bool {
    match (reference(w, c, rows), qp::solve(w, c, rows)) {
        (Some(x_ref), Ok(x)) => {
            for (i, (a, b)) in rows.iter().enumerate() {
                assert!(
                    a.dot(&x) >= b - 1e-9,
                    "case {case}: row {i} broken by {:e}",
                    b - a.dot(&x)
                );
            }
            let (f, f_ref) = (objective(w, c, &x), objective(w, c, &x_ref));
            assert!(
                f <= f_ref + 1e-6 * (1.0 + f_ref.abs()),
                "case {case}: objective {f} above clarabel's {f_ref}"
            );
            assert!((x - x_ref).norm() < 1e-4, "case {case}: {x} vs clarabel's {x_ref}");
            true
        }
        (None, Err(QpFailure::Infeasible { .. })) => false,
        (expected, got) => panic!("case {case}: clarabel {expected:?}, ours {got:?}"),
    }
}

/// A problem of a crowded scene's shape: `barriers` rows like the shield's, ∇h·u ≥ −α(h −
/// margin) with α = 4 and h from 1.5 cm to 1 m (most far from binding, some binding, a few broken at
/// u = 0), among them repeated rows, multiples of rows, and in `infeasible` cases a row whose
/// opposite is also there, shifted so that no u meets both.
fn crowded_problem(
    rng: &mut ChaCha8Rng,
    barriers: usize,
    infeasible: bool,
) -> (SMatrix<f64, 6, 6>, SVector<f64, 6>, Vec<Row<6>>) {
    let (w, c, _) = problem::<6>(rng, 0);
    let mut rows: Vec<Row<6>> = Vec::with_capacity(barriers + 13);
    for _ in 0..barriers {
        let row = match rng.random_range(0..20) {
            0 if !rows.is_empty() => rows[rng.random_range(0..rows.len())],
            1 if !rows.is_empty() => {
                let (a, b) = rows[rng.random_range(0..rows.len())];
                (a * 3.0, b * 3.0)
            }
            _ => {
                let h: f64 = rng.random_range(0.015..1.0);
                (SVector::from_fn(|_, _| rng.random_range(-0.6..0.6)), -4.0 * (h - 0.02))
            }
        };
        rows.push(row);
    }
    if infeasible {
        let (a, b) = rows[rng.random_range(0..rows.len())];
        rows.push((-a, -b + 0.05));
    }
    // Speed bounds around u = 0, as the shield's (within the limits, and one acceleration step
    // of the last command).
    for j in 0..6 {
        let e = SVector::<f64, 6>::ith(j, 1.0);
        rows.push((e, rng.random_range(-3.0..-0.5)));
        rows.push((-e, -rng.random_range(0.5..3.0)));
    }
    (w, c, rows)
}

#[test]
fn the_dedicated_solver_is_exact_on_crowded_problems_of_400_rows() {
    let mut rng = ChaCha8Rng::seed_from_u64(43);
    let (mut solved, mut infeasible) = (0, 0);
    for case in 0..60 {
        let (w, c, rows) = crowded_problem(&mut rng, 400, case % 4 == 3);
        assert!(rows.len() >= 400);
        if same_answer_as_clarabel(case, &w, &c, &rows) {
            solved += 1;
        } else {
            infeasible += 1;
        }
    }
    assert!(
        solved >= 30 && infeasible >= 10,
        "{solved} solved, {infeasible} infeasible"
    );
}

fn agree<const N: usize>(seed: u64) -> (usize, usize) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut solved, mut infeasible) = (0, 0);
    for case in 0..400 {
        let (w, c, rows) = problem::<N>(&mut rng, case % 24);
        if same_answer_as_clarabel(case, &w, &c, &rows) {
            solved += 1;
        } else {
            infeasible += 1;
        }
    }
    (solved, infeasible)
}

#[test]
fn the_dedicated_solver_finds_clarabels_optimum_and_its_infeasibility() {
    let (solved, infeasible) = agree::<6>(19);
    // Both outcomes must have been exercised, many times.
    assert!(
        solved > 100 && infeasible > 20,
        "{solved} solved, {infeasible} infeasible"
    );
    let (solved, infeasible) = agree::<7>(20);
    assert!(
        solved > 100 && infeasible > 20,
        "{solved} solved, {infeasible} infeasible"
    );
}

#[test]
fn the_unconstrained_minimum_is_returned_when_no_row_binds() {
    let w = SMatrix::<f64, 6, 6>::identity() * 2.0;
    let u_nom = SVector::<f64, 6>::from_fn(|i, _| i as f64 * 0.1);
    let rows = [(SVector::<f64, 6>::ith(0, 1.0), -1.0)];
    let u = qp::solve(&w, &(-(w * u_nom)), &rows).unwrap();
    assert!((u - u_nom).norm() < 1e-15, "{u} vs {u_nom}");
}

#[test]
fn bad_input_is_refused_not_solved() {
    let w = SMatrix::<f64, 6, 6>::identity();
    let c = SVector::<f64, 6>::zeros();
    let nan = [(SVector::<f64, 6>::ith(0, f64::NAN), 0.0)];
    assert_eq!(qp::solve(&w, &c, &nan), Err(QpFailure::NotFinite));
    assert_eq!(qp::solve(&(-w), &c, &[]), Err(QpFailure::NotConvex));
}
