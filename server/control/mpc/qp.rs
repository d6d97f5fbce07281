//! The quadratic program of one Gauss–Newton SQP iteration of (38), solved by clarabel.
//!
//! Variables, per predicted step k = 1..N: the joint offsets d_k = q_k − q̄_k from the
//! linearisation point, and a slack σ_k ≥ 0 shared by that step's obstacle constraints (paid
//! for with an L1 penalty ρσ_k: with ρ above the constraints' multipliers the soft problem has
//! the hard one's solution, so σ is non-zero only when the hard problem is infeasible). The
//! speeds follow from the dynamics (38b)–(38c), u_k = (q_{k+1} − q_k)/τ with q_0 the measured
//! joints, so they need no variables of their own; the problem is a band of 7-wide stages.
//!
//! minimise  Σ_k ½c1‖p̄_k − p̂_k + J_k d_k‖² + c2 Σ_k ‖u_k‖² + ρ Σ_k σ_k      (36)–(37), Gauss–Newton
//! s.t.      g(q̄_k) + ∇g(q̄_k) d_k + σ_k ≥ 0 for the step's most critical constraints   (38d)
//!           |u_k| ≤ v_max (every k), |u_0 − u_prev| ≤ a_max τ, q_lo ≤ q_k ≤ q_hi
//!
//! Every obstacle constraint has the same sparsity (six entries on d_k, one on σ_k), so each
//! step has a fixed number of constraint *slots*, filled each iteration with the constraints of
//! smallest margin (unused slots hold 0 ≤ 1). Position limits are imposed on the joints that
//! can reach one within the horizon. The sparsity pattern therefore changes only when that set
//! of joints does: the solver is set up once and each iteration overwrites the numbers.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{Matrix3x6, Point3, RowVector6};

use crate::robot::{DOF, JointLimits, JointVector};

/// Width of one stage in the variable vector: d_k (6), σ_k (1).
const STAGE: usize = DOF + 1;

/// One linearised obstacle constraint g(q̄) + ∇g d ≥ 0 at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margin {
    /// g(q̄): positive when the sphere is clear.
    pub value: f64,
    /// ∂g/∂q at q̄.
    pub gradient: RowVector6<f64>,
    /// The margin in metres, roughly, to rank constraints across kinds.
    pub metres: f64,
}

/// The linearisation of one predicted step k around q̄_k.
#[derive(Debug, Clone, Default)]
pub struct StageModel {
    pub q_bar: JointVector,
    /// The speed ū_{k−1} that led to q̄_k along the linearisation.
    pub u_bar: JointVector,
    /// Tool position p_e(q̄_k) and its Jacobian.
    pub p_bar: Point3<f64>,
    pub jacobian: Matrix3x6<f64>,
    /// The reference predicted for this step.
    pub target: Point3<f64>,
    /// Every obstacle constraint at this step.
    pub margins: Vec<Margin>,
}

/// The weights and bounds that do not change between ticks.
#[derive(Debug, Clone)]
pub struct QpShape {
    pub horizon: usize,
    /// Obstacle-constraint slots per step.
    pub slots: usize,
    pub period: f64,
    pub c1: f64,
    pub c2: f64,
    pub slack_penalty: f64,
    pub limits: JointLimits,
    pub limit_acceleration: bool,
    pub max_iterations: u32,
    /// Clarabel's feasibility and duality-gap tolerance.
    pub tolerance: f64,
    /// Clarabel's time limit per solve (s): `f64::INFINITY` offline, where only the iteration
    /// limit bounds a solve, so that results never depend on how busy the machine is.
    pub time_limit_s: f64,
}

/// A solved QP: the planned speeds and what it cost to find them.
#[derive(Debug, Clone)]
pub struct QpSolution {
    pub u: Vec<JointVector>,
    /// Largest slack used (0 when no constraint had to be relaxed).
    pub max_slack: f64,
    pub iterations: u32,
}

/// Why a QP gave no usable plan.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QpError {
    #[error("clarabel could not be set up: {0}")]
    Setup(String),
    #[error("clarabel stopped with status {0:?}")]
    Status(SolverStatus),
    #[error("the solution is not finite")]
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
}

/// A CSC matrix whose entries are produced as triplets in a fixed order.
struct Pattern {
    matrix: CscMatrix<f64>,
    /// For triplet i, its position in `matrix.nzval`.
    slot: Vec<usize>,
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

fn setup<E: std::fmt::Display>(e: E) -> QpError {
    QpError::Setup(e.to_string())
}

fn d_col(k: usize) -> usize {
    k * STAGE
}
fn slack_col(k: usize) -> usize {
    k * STAGE + DOF
}

/// The QP and its solver, reused from iteration to iteration.
pub struct Qp {
    shape: QpShape,
    /// Joints whose position limits are imposed (bit i: joint i).
    bounded: u8,
    n: usize,
    p: Triplets,
    a: Triplets,
    q: Vec<f64>,
    b: Vec<f64>,
    zeros: usize,
    solver: Option<(DefaultSolver<f64>, Pattern, Pattern)>,
    setups: usize,
    scratch: Vec<f64>,
    order: Vec<usize>,
}

impl Qp {
    /// Gives every solve from now on a wall-clock budget of `seconds` (see
    /// [`QpShape::time_limit_s`]); the solver is set up again with it.
    pub fn set_time_limit(&mut self, seconds: f64) {
        self.shape.time_limit_s = seconds;
        self.solver = None;
    }

    pub fn new(shape: QpShape) -> Self {
        Self {
            n: STAGE * shape.horizon,
            shape,
            bounded: 0,
            p: Triplets::default(),
            a: Triplets::default(),
            q: Vec::new(),
            b: Vec::new(),
            zeros: 0,
            solver: None,
            setups: 0,
            scratch: Vec::new(),
            order: Vec::new(),
        }
    }

    /// How many times the solver has been set up (once, plus once per change of the set of
    /// joints whose position limits are imposed).
    pub fn setups(&self) -> usize {
        self.setups
    }

    /// The joints that could reach a position limit within the horizon from `q`, at full
    /// speed.
    fn reachable_limits(&self, q: &JointVector) -> u8 {
        let l = &self.shape.limits;
        let reach = self.shape.horizon as f64 * self.shape.period;
        (0..DOF)
            .filter(|&i| {
                let room = (l.upper[i] - q[i]).min(q[i] - l.lower[i]);
                room < l.velocity[i] * reach
            })
            .fold(0u8, |mask, i| mask | (1 << i))
    }

    fn assemble(&mut self, u_prev: &JointVector, stages: &[StageModel]) {
        let s = &self.shape;
        let (n, tau) = (s.horizon, s.period);
        let w = 2.0 * s.c2 / (tau * tau);
        self.p.clear();
        self.a.clear();
        self.b.clear();
        self.q.clear();
        self.q.resize(self.n, 0.0);

        // Cost. Tracking: ½c1‖e + J d‖² → P += c1 JᵀJ, q += c1 Jᵀe. Effort: c2‖ū + (d_k − d_{k−1})/τ‖²
        // → P += (2c2/τ²) on the differences, q += (2c2/τ)(ū_{k} − ū_{k+1}) on d_k.
        for (k, stage) in stages.iter().enumerate() {
            let jtj = stage.jacobian.transpose() * stage.jacobian * s.c1;
            let linear = stage.jacobian.transpose() * (stage.p_bar - stage.target) * s.c1;
            let next_u = stages.get(k + 1).map_or(JointVector::zeros(), |next| next.u_bar);
            let diagonal = if k + 1 < n { 2.0 * w } else { w };
            for j in 0..DOF {
                for i in 0..j {
                    self.p.push(d_col(k) + i, d_col(k) + j, jtj[(i, j)]);
                }
                self.p.push(d_col(k) + j, d_col(k) + j, jtj[(j, j)] + diagonal);
                if k > 0 {
                    self.p.push(d_col(k - 1) + j, d_col(k) + j, -w);
                }
                self.q[d_col(k) + j] = linear[j] + 2.0 * s.c2 / tau * (stage.u_bar[j] - next_u[j]);
            }
            self.q[slack_col(k)] = s.slack_penalty;
        }

        // No equality constraints: the dynamics are eliminated.
        self.zeros = 0;
        let mut row = 0;
        let order = &mut self.order;
        for (k, stage) in stages.iter().enumerate() {
            // The most critical obstacle constraints: −∇g d − σ ≤ g(q̄).
            order.clear();
            order.extend(0..stage.margins.len());
            if order.len() > s.slots {
                order.select_nth_unstable_by(s.slots - 1, |&a, &b| {
                    stage.margins[a].metres.total_cmp(&stage.margins[b].metres)
                });
            }
            for slot in 0..s.slots {
                let margin = order.get(slot).map(|&c| &stage.margins[c]);
                for i in 0..DOF {
                    self.a.push(row, d_col(k) + i, margin.map_or(0.0, |m| -m.gradient[i]));
                }
                self.a
                    .push(row, slack_col(k), if margin.is_some() { -1.0 } else { 0.0 });
                self.b.push(margin.map_or(1.0, |m| m.value));
                row += 1;
            }
            self.a.push(row, slack_col(k), -1.0);
            self.b.push(0.0);
            row += 1;
        }
        let l = &s.limits;
        for (k, stage) in stages.iter().enumerate() {
            for i in 0..DOF {
                // Speed: u_k = ū_k + (d_k − d_{k−1})/τ within ±v_max (rows scaled by τ).
                for sign in [1.0, -1.0] {
                    self.a.push(row, d_col(k) + i, sign);
                    if k > 0 {
                        self.a.push(row, d_col(k - 1) + i, -sign);
                    }
                    self.b.push(tau * (l.velocity[i] - sign * stage.u_bar[i]));
                    row += 1;
                }
                // Acceleration of the command that is sent: |u_0 − u_prev| ≤ a τ.
                if k == 0 && s.limit_acceleration {
                    let step = l.acceleration[i] * tau;
                    for sign in [1.0, -1.0] {
                        self.a.push(row, d_col(0) + i, sign);
                        self.b.push(tau * (step + sign * (u_prev[i] - stage.u_bar[i])));
                        row += 1;
                    }
                }
                // Position limits of the joints that can reach one.
                if self.bounded & (1 << i) != 0 {
                    self.a.push(row, d_col(k) + i, 1.0);
                    self.b.push(l.upper[i] - stage.q_bar[i]);
                    self.a.push(row + 1, d_col(k) + i, -1.0);
                    self.b.push(stage.q_bar[i] - l.lower[i]);
                    row += 2;
                }
            }
        }
    }

    /// Clarabel's settings. Presolve off and explicit zeros kept, so that data updates keep the
    /// pattern. Iterative refinement is off: it doubled the time per QP and changed no plan
    /// (`bench mpc`). Equilibration is off: it is computed once, from the first tick's data, and
    /// with the numbers changing every tick it cost iterations rather than saving them.
    fn settings(&self) -> DefaultSettings<f64> {
        let tol = self.shape.tolerance;
        DefaultSettings {
            verbose: false,
            max_iter: self.shape.max_iterations,
            presolve_enable: false,
            input_sparse_dropzeros: false,
            iterative_refinement_enable: false,
            equilibrate_enable: false,
            tol_gap_abs: tol,
            tol_gap_rel: tol,
            tol_feas: tol,
            time_limit: self.shape.time_limit_s,
            ..DefaultSettings::default()
        }
    }

    /// Assembles and solves the QP around `stages`, from the measured joints and the last
    /// command.
    pub fn solve(
        &mut self,
        q_meas: &JointVector,
        u_prev: &JointVector,
        stages: &[StageModel],
    ) -> Result<QpSolution, QpError> {
        let bounded = self.reachable_limits(q_meas);
        if bounded != self.bounded {
            self.bounded = bounded;
            self.solver = None;
        }
        self.assemble(u_prev, stages);
        let m = self.b.len();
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
                let p_pattern = Pattern::new(self.n, self.n, &self.p);
                let a_pattern = Pattern::new(m, self.n, &self.a);
                let cones = [
                    SupportedConeT::ZeroConeT(self.zeros),
                    SupportedConeT::NonnegativeConeT(m - self.zeros),
                ];
                let solver = DefaultSolver::new(
                    &p_pattern.matrix,
                    &self.q,
                    &a_pattern.matrix,
                    &self.b,
                    &cones,
                    self.settings(),
                )
                .map_err(setup)?;
                self.solver = Some((solver, p_pattern, a_pattern));
                self.setups += 1;
            }
        }
        let Some((solver, _, _)) = self.solver.as_mut() else {
            return Err(QpError::Setup("no solver".into()));
        };
        solver.solve();
        let solution = &solver.solution;
        if !matches!(solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            return Err(QpError::Status(solution.status));
        }
        let x = &solution.x;
        if !x.iter().all(|v| v.is_finite()) {
            return Err(QpError::NotFinite);
        }
        let tau = self.shape.period;
        let mut previous = JointVector::zeros();
        let u = stages
            .iter()
            .enumerate()
            .map(|(k, stage)| {
                let d = JointVector::from_column_slice(&x[d_col(k)..d_col(k) + DOF]);
                let u = stage.u_bar + (d - previous) / tau;
                previous = d;
                u
            })
            .collect();
        let max_slack = (0..self.shape.horizon).map(|k| x[slack_col(k)]).fold(0.0, f64::max);
        Ok(QpSolution {
            u,
            max_slack,
            iterations: solution.iterations,
        })
    }
}
