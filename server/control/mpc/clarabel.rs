//! The reference QP solver: clarabel, a general sparse interior-point method, given the
//! [`StagedQp`] as compressed-column matrices (`[mpc] solver = "clarabel"`, and the tests'
//! cross-check of [`super::ipm`]).
//!
//! The sparsity pattern depends only on the rows' structure (how many rows each stage has,
//! which coordinates they touch), which changes only when the set of joints near a position
//! limit does, or with the number of constraints under `constraints = "all"`. So the solver is
//! set up once per pattern and each solve overwrites the numbers.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

use super::problem::{SLACK, STAGE, StageVector, StagedQp};

/// Why clarabel gave no point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ClarabelError {
    #[error("clarabel could not be set up: {0}")]
    Setup(String),
    #[error("clarabel stopped with status {0:?}")]
    Status(SolverStatus),
    #[error("clarabel's solution is not finite")]
    NotFinite,
}

#[derive(Default)]
struct Triplets {
    rows: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
}

impl Triplets {
    fn clear(&mut self) {
        self.rows.clear();
        self.cols.clear();
        self.vals.clear();
    }
    fn push(&mut self, row: usize, col: usize, val: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.vals.push(val);
    }
    /// Whether `other` has the same entries in the same order (only the values may differ).
    fn same_pattern(&self, other: &Triplets) -> bool {
        self.rows == other.rows && self.cols == other.cols
    }
}

/// A CSC matrix whose entries are produced as triplets in a fixed order.
struct Pattern {
    matrix: CscMatrix<f64>,
    /// For triplet i, its position in `matrix.nzval`.
    slot: Vec<usize>,
    /// The triplets' positions, to tell when the pattern changes.
    structure: Triplets,
}

impl Pattern {
    fn new(m: usize, n: usize, t: &Triplets) -> Self {
        let mut order: Vec<usize> = (0..t.vals.len()).collect();
        order.sort_by_key(|&i| (t.cols[i], t.rows[i]));
        let mut colptr = vec![0usize; n + 1];
        let mut slot = vec![0usize; order.len()];
        for (position, &i) in order.iter().enumerate() {
            colptr[t.cols[i] + 1] += 1;
            slot[i] = position;
        }
        for c in 0..n {
            colptr[c + 1] += colptr[c];
        }
        let rowval = order.iter().map(|&i| t.rows[i]).collect();
        let nzval = order.iter().map(|&i| t.vals[i]).collect();
        Self {
            matrix: CscMatrix::new(m, n, colptr, rowval, nzval),
            slot,
            structure: Triplets {
                rows: t.rows.clone(),
                cols: t.cols.clone(),
                vals: Vec::new(),
            },
        }
    }

    /// The values of `t` (same triplet order as at construction), in CSC order.
    fn values(&self, t: &Triplets, out: &mut Vec<f64>) {
        out.resize(self.slot.len(), 0.0);
        for (i, &v) in t.vals.iter().enumerate() {
            out[self.slot[i]] = v;
        }
    }
}

fn setup<E: std::fmt::Display>(e: E) -> ClarabelError {
    ClarabelError::Setup(e.to_string())
}

/// Clarabel and its matrices, reused from solve to solve.
pub struct ClarabelQp {
    settings: DefaultSettings<f64>,
    p: Triplets,
    a: Triplets,
    q: Vec<f64>,
    b: Vec<f64>,
    solver: Option<(DefaultSolver<f64>, Pattern, Pattern)>,
    setups: usize,
    scratch: Vec<f64>,
    z: Vec<StageVector>,
}

impl ClarabelQp {
    /// Clarabel with `max_iterations`, `tolerance` (feasibility and gap) and a time limit per
    /// solve. Presolve off and explicit zeros kept, so that data updates keep the pattern.
    /// Iterative refinement is off: it doubled the time per QP and changed no plan (`bench
    /// mpc`). Equilibration is off: it is computed once, from the first tick's data, and with
    /// the numbers changing every tick it cost iterations rather than saving them.
    pub fn new(max_iterations: u32, tolerance: f64, time_limit_s: f64) -> Self {
        Self {
            settings: DefaultSettings {
                verbose: false,
                max_iter: max_iterations,
                presolve_enable: false,
                input_sparse_dropzeros: false,
                iterative_refinement_enable: false,
                equilibrate_enable: false,
                tol_gap_abs: tolerance,
                tol_gap_rel: tolerance,
                tol_feas: tolerance,
                time_limit: time_limit_s,
                ..DefaultSettings::default()
            },
            p: Triplets::default(),
            a: Triplets::default(),
            q: Vec::new(),
            b: Vec::new(),
            solver: None,
            setups: 0,
            scratch: Vec::new(),
            z: Vec::new(),
        }
    }

    /// How many times clarabel has been set up (once per sparsity pattern met in a row).
    pub fn setups(&self) -> usize {
        self.setups
    }

    /// P (upper triangle), q, A and b of `qp`, as triplets in a fixed order.
    fn triplets(&mut self, qp: &StagedQp) {
        let col = |k: usize, i: usize| k * STAGE + i;
        self.p.clear();
        self.a.clear();
        self.q.clear();
        self.b.clear();
        for k in 0..qp.horizon() {
            let block = &qp.hessian[k];
            for j in 0..STAGE {
                for i in 0..=j {
                    self.p.push(col(k, i), col(k, j), block[(i, j)]);
                }
                if k > 0 && qp.coupling[k][j] != 0.0 {
                    self.p.push(col(k - 1, j), col(k, j), qp.coupling[k][j]);
                }
            }
            self.q.extend(qp.linear[k].iter());
        }
        for (r, row) in qp.stage_rows.iter().enumerate() {
            for i in 0..STAGE {
                self.a.push(r, col(row.stage, i), row.a[i]);
            }
            self.b.push(row.bound);
        }
        let mut offset = qp.stage_rows.len();
        for k in 0..qp.horizon() {
            self.a.push(offset + k, col(k, SLACK), -1.0);
            self.b.push(0.0);
        }
        offset += qp.horizon();
        for (p, interval) in qp.intervals.iter().enumerate() {
            let here = col(interval.stage, interval.coordinate);
            for (r, sign, bound) in [(2 * p, 1.0, interval.upper), (2 * p + 1, -1.0, interval.lower)] {
                self.a.push(offset + r, here, sign);
                if interval.couples() {
                    self.a.push(offset + r, here - STAGE, -sign);
                }
                self.b.push(bound);
            }
        }
    }

    /// Solves `qp`: its solution, stage by stage, and clarabel's iteration count.
    pub fn solve(&mut self, qp: &StagedQp) -> Result<(&[StageVector], u32), ClarabelError> {
        self.triplets(qp);
        let (m, n) = (self.b.len(), STAGE * qp.horizon());
        let reusable = self.solver.as_ref().is_some_and(|(_, p, a)| {
            p.structure.same_pattern(&self.p) && a.structure.same_pattern(&self.a) && a.matrix.m == m
        });
        if !reusable {
            self.solver = None;
        }
        match &mut self.solver {
            Some((solver, p_pattern, a_pattern)) => {
                p_pattern.values(&self.p, &mut self.scratch);
                solver.update_P(&self.scratch).map_err(setup)?;
                a_pattern.values(&self.a, &mut self.scratch);
                solver.update_A(&self.scratch).map_err(setup)?;
                solver.update_q(&self.q).map_err(setup)?;
                solver.update_b(&self.b).map_err(setup)?;
            }
            None => {
                let p_pattern = Pattern::new(n, n, &self.p);
                let a_pattern = Pattern::new(m, n, &self.a);
                let cones = [SupportedConeT::NonnegativeConeT(m)];
                let solver = DefaultSolver::new(
                    &p_pattern.matrix,
                    &self.q,
                    &a_pattern.matrix,
                    &self.b,
                    &cones,
                    self.settings.clone(),
                )
                .map_err(setup)?;
                self.solver = Some((solver, p_pattern, a_pattern));
                self.setups += 1;
            }
        }
        let Some((solver, _, _)) = self.solver.as_mut() else {
            return Err(ClarabelError::Setup("no solver".into()));
        };
        solver.solve();
        let solution = &solver.solution;
        if !matches!(solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            return Err(ClarabelError::Status(solution.status));
        }
        let x = &solution.x;
        if !x.iter().all(|v| v.is_finite()) {
            return Err(ClarabelError::NotFinite);
        }
        self.z.clear();
        self.z
            .extend((0..qp.horizon()).map(|k| StageVector::from_column_slice(&x[k * STAGE..(k + 1) * STAGE])));
        Ok((&self.z, solution.iterations))
    }
}
