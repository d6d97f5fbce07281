//! The QP of one SQP iteration of (38): assembles the [`StagedQp`] of a linearisation and
//! solves it with the chosen solver ([`QpSolver`]), giving the planned speeds.

use serde::{Deserialize, Serialize};

use super::clarabel::{ClarabelError, ClarabelQp};
pub use super::ipm::WarmStart;
use super::ipm::{Ipm, IpmError, IpmSettings};
use super::problem::StageVector;
pub use super::problem::StagedQp;
pub use super::problem::{ConstraintSelection, Margin, QpShape, StageModel};
use crate::robot::{DOF, JointVector};

/// Which solver solves the MPC's QPs (`[mpc] solver`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum QpSolver {
    /// The interior point that factors the horizon stage by stage ([`super::ipm`]).
    #[default]
    Stagewise,
    /// Clarabel, the general sparse interior point: the reference the tests hold the
    /// stage-wise solver to.
    Clarabel,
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
    #[error(transparent)]
    Stagewise(#[from] IpmError),
    #[error(transparent)]
    Clarabel(#[from] ClarabelError),
}

/// A solver and its workspace (on the heap: the two differ much in size).
enum Backend {
    Stagewise(Box<Ipm>),
    Clarabel(Box<ClarabelQp>),
}

impl Backend {
    fn new(solver: QpSolver, shape: &QpShape) -> Self {
        match solver {
            QpSolver::Stagewise => Self::Stagewise(Box::new(Ipm::new())),
            QpSolver::Clarabel => Self::Clarabel(Box::new(ClarabelQp::new(
                shape.max_iterations,
                shape.tolerance,
                shape.time_limit_s,
            ))),
        }
    }
}

/// The QP and its solver, reused from iteration to iteration.
pub struct Qp {
    shape: QpShape,
    solver: QpSolver,
    problem: StagedQp,
    backend: Backend,
}

impl Qp {
    pub fn new(shape: QpShape, solver: QpSolver) -> Self {
        Self {
            backend: Backend::new(solver, &shape),
            problem: StagedQp::default(),
            solver,
            shape,
        }
    }

    /// Gives every solve from now on a wall-clock budget of `seconds` (see
    /// [`QpShape::time_limit_s`]).
    pub fn set_time_limit(&mut self, seconds: f64) {
        self.shape.time_limit_s = seconds;
        self.backend = Backend::new(self.solver, &self.shape);
    }

    /// The solver in use.
    pub fn solver(&self) -> QpSolver {
        self.solver
    }

    /// How many times a sparse solver has been set up (clarabel: once per sparsity pattern;
    /// the stage-wise solver has no set-up).
    pub fn setups(&self) -> usize {
        match &self.backend {
            Backend::Stagewise(_) => 0,
            Backend::Clarabel(c) => c.setups(),
        }
    }

    /// Time the stage-wise solver spent forming and factoring normal matrices since the last
    /// call (zero for clarabel).
    pub fn take_factor_time(&mut self) -> std::time::Duration {
        match &mut self.backend {
            Backend::Stagewise(ipm) => ipm.take_factor_time(),
            Backend::Clarabel(_) => std::time::Duration::ZERO,
        }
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

    /// Builds the QP around `stages` from the measured joints and the last command (the
    /// set-up part of a tick; [`Qp::solve_assembled`] solves it).
    pub fn assemble(&mut self, q_meas: &JointVector, u_prev: &JointVector, stages: &[StageModel]) {
        let bounded = self.reachable_limits(q_meas);
        self.problem.assemble(&self.shape, bounded, u_prev, stages);
    }

    /// Forgets the stage-wise solver's warm start (a new episode).
    pub fn forget_warm_start(&mut self) {
        if let Backend::Stagewise(ipm) = &mut self.backend {
            ipm.forget_warm_start();
        }
    }

    /// The stage-wise solver's warm start for the next solve (`None` for clarabel).
    pub fn warm_start(&self) -> Option<WarmStart> {
        match &self.backend {
            Backend::Stagewise(ipm) => Some(ipm.warm_start()),
            Backend::Clarabel(_) => None,
        }
    }

    /// Puts back a warm start taken with [`Qp::warm_start`].
    pub fn restore_warm_start(&mut self, warm: &WarmStart) {
        if let Backend::Stagewise(ipm) = &mut self.backend {
            ipm.restore_warm_start(warm);
        }
    }

    /// The QP last assembled.
    pub fn problem(&self) -> &StagedQp {
        &self.problem
    }

    /// Solves `problem` (one recorded from [`Qp::problem`]) with this solver and its settings,
    /// giving its iteration count: `bench mpc` replays an episode's QPs with it, each many times.
    pub fn solve_problem(&mut self, problem: &StagedQp) -> Result<u32, QpError> {
        let settings = self.settings();
        Ok(match &mut self.backend {
            Backend::Stagewise(ipm) => ipm.solve(problem, &settings)?.iterations,
            Backend::Clarabel(clarabel) => clarabel.solve(problem)?.1,
        })
    }

    fn settings(&self) -> IpmSettings {
        let s = &self.shape;
        IpmSettings {
            max_iterations: s.max_iterations,
            tolerance: s.tolerance,
            time_limit_s: s.time_limit_s,
            fixed_iterations: s.fixed_iterations,
            warm_start: s.warm_start,
        }
    }

    /// Solves the QP last assembled from `stages`.
    pub fn solve_assembled(&mut self, stages: &[StageModel]) -> Result<QpSolution, QpError> {
        let settings = self.settings();
        let (z, iterations): (&[StageVector], u32) = match &mut self.backend {
            Backend::Stagewise(ipm) => {
                let solution = ipm.solve(&self.problem, &settings)?;
                (solution.z, solution.iterations)
            }
            Backend::Clarabel(clarabel) => clarabel.solve(&self.problem)?,
        };
        let (u, max_slack) = StagedQp::plan(z, stages, self.shape.period);
        Ok(QpSolution {
            u,
            max_slack,
            iterations,
        })
    }

    /// Assembles and solves the QP around `stages`.
    pub fn solve(
        &mut self,
        q_meas: &JointVector,
        u_prev: &JointVector,
        stages: &[StageModel],
    ) -> Result<QpSolution, QpError> {
        self.assemble(q_meas, u_prev, stages);
        self.solve_assembled(stages)
    }
}
