//! The quadratic program of one Gauss–Newton SQP iteration of (38), written in the horizon's
//! own structure: one 7-wide stage per predicted step, coupled only to its neighbours. Both QP
//! solvers read it ([`super::ipm`] exploits the structure, [`super::clarabel`] is the general
//! sparse reference).
//!
//! Variables, per predicted step k = 1..N: the joint offsets d_k = q_k − q̄_k from the
//! linearisation point, and a slack σ_k ≥ 0 shared by that step's obstacle constraints (paid
//! for with an L1 penalty ρσ_k: with ρ above the constraints' multipliers the soft problem has
//! the hard one's solution, so σ is non-zero only when the hard problem is infeasible). The
//! speeds follow from the dynamics (38b)–(38c), u_k = ū_k + (d_k − d_{k−1})/τ with d_0 = 0 at
//! the measured joints, so they need no variables of their own.
//!
//! ```text
//! minimise  Σ_k ½c1‖p̄_k − p̂_k + J_k d_k‖² + c2 Σ_k ‖u_k‖² + ρ Σ_k σ_k      (36)–(37), Gauss–Newton
//! s.t.      g(q̄_k) + ∇g(q̄_k) d_k + σ_k ≥ 0 for the step's imposed constraints      (38d)
//!           (the operator's profile: ≥ (1 − γ)·g(q̄_{k−1}) instead, g(q_now) before step 0)
//!           |u_k| ≤ v_max (every k), |u_0 − u_prev| ≤ a_max τc, q_lo ≤ q_k ≤ q_hi
//! ```
//!
//! The Hessian is block tridiagonal: a dense block per stage (c1 JᵀJ plus the effort band) and
//! a *diagonal* block between neighbours (the effort term couples d_k[i] with d_{k−1}[i] only).
//! Every constraint row touches one stage (the obstacle rows, dense; the bounds, one
//! coordinate) or one coordinate of two neighbouring stages (the speed rows). So the interior
//! point's normal matrix P + GᵀWG keeps the same block-tridiagonal shape with diagonal
//! off-diagonal blocks, and factors stage by stage.

use nalgebra::{Matrix3x6, Point3, RowVector6, SMatrix, SVector};

use crate::robot::{DOF, JointLimits, JointVector};

/// Width of one stage in the variable vector: d_k (6), σ_k (1).
pub const STAGE: usize = DOF + 1;
/// Index of the slack σ_k within a stage.
pub const SLACK: usize = DOF;
/// One stage's variables z_k = (d_k, σ_k).
pub type StageVector = SVector<f64, STAGE>;
/// One stage's block of the Hessian or of the normal matrix.
pub type StageMatrix = SMatrix<f64, STAGE, STAGE>;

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

/// Which of a step's obstacle constraints the QP imposes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConstraintSelection {
    /// Every one.
    All,
    /// The `n` of smallest margin (a fixed number of rows per step, so that a solver set up
    /// for one tick's sparsity serves the next; unused rows hold 0 ≤ 1).
    Smallest(usize),
}

/// The weights and bounds of the QP that do not change between ticks.
#[derive(Debug, Clone)]
pub struct QpShape {
    pub horizon: usize,
    /// Which obstacle constraints each step imposes.
    pub selection: ConstraintSelection,
    /// τ: the prediction step (s), the time each planned speed is held for in the model.
    pub period: f64,
    /// τc: the control period (s), the time the first planned speed is held for before the
    /// next plan; the acceleration bound on it is a_max τc. Equal to τ in the paper.
    pub control_period: f64,
    pub c1: f64,
    pub c2: f64,
    /// γ of the operator profile's barrier along the plan: every step keeps its obstacle
    /// margins g(q_k) ≥ (1 − γ)·g(q_{k−1}), so that a margin may shrink by at most this share
    /// per step (`None`: (38d) alone, the paper's).
    pub approach_decay: Option<f64>,
    pub slack_penalty: f64,
    pub limits: JointLimits,
    pub limit_acceleration: bool,
    pub max_iterations: u32,
    /// The solver's feasibility and duality-gap tolerance.
    pub tolerance: f64,
    /// The stage-wise solver's fixed-iteration mode and warm start ([`super::ipm::IpmSettings`]).
    pub fixed_iterations: Option<u32>,
    pub warm_start: bool,
    /// The solver's time limit per solve (s): `f64::INFINITY` offline, where only the
    /// iteration limit bounds a solve, so that results never depend on how busy the machine is.
    pub time_limit_s: f64,
}

/// A row `a · z_k ≤ bound` on one stage's variables (an obstacle constraint).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageRow {
    pub stage: usize,
    pub a: StageVector,
    pub bound: f64,
}

/// An interval on one coordinate of a stage, or on its change from the stage before:
/// `−lower ≤ v ≤ upper` with v = z_k[i] − z_{k−1}[i] when `differenced` (a speed, (38b)–(38c)),
/// else v = z_k[i] (a position limit, the acceleration of the sent command). Two rows of G
/// (v ≤ upper, then −v ≤ lower) that share v: solvers form v once for both, and add the pair's
/// weights into one diagonal entry of the normal matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    pub stage: usize,
    pub coordinate: usize,
    pub differenced: bool,
    pub upper: f64,
    pub lower: f64,
}

impl Interval {
    /// Whether v reaches into the stage before (its sparsity, for a sparse solver).
    pub fn couples(&self) -> bool {
        self.stage > 0 && self.differenced
    }
}

/// minimise ½zᵀPz + qᵀz s.t. Gz ≤ h, over z = (z_0 … z_{N−1}), in stage blocks.
#[derive(Debug, Clone, Default)]
pub struct StagedQp {
    /// P_kk, symmetric.
    pub hessian: Vec<StageMatrix>,
    /// The diagonal of P_{k,k−1} (zero at k = 0).
    pub coupling: Vec<StageVector>,
    /// q_k.
    pub linear: Vec<StageVector>,
    /// The rows of G on one stage, in stage order; then one row −σ_k ≤ 0 per stage (not
    /// stored: every stage has it); then
    pub stage_rows: Vec<StageRow>,
    /// the intervals, two rows each (upper, then lower).
    pub intervals: Vec<Interval>,
    /// Scratch: the ranking of a step's constraints.
    order: Vec<usize>,
    /// Scratch: the barrier's floor of each of a step's margins.
    floors: Vec<f64>,
}

impl StagedQp {
    /// The number of stages.
    pub fn horizon(&self) -> usize {
        self.hessian.len()
    }

    /// The number of constraint rows (stage rows first, then coupled rows).
    pub fn rows(&self) -> usize {
        self.stage_rows.len() + self.horizon() + 2 * self.intervals.len()
    }

    /// Builds the QP of one SQP iteration around `stages`, from the last command `u_prev`,
    /// imposing the position limits of the joints in the bit mask `bounded`. Reuses the
    /// buffers of the last one.
    pub fn assemble(&mut self, shape: &QpShape, bounded: u8, u_prev: &JointVector, stages: &[StageModel]) {
        let s = shape;
        let (n, tau) = (stages.len(), s.period);
        let w = 2.0 * s.c2 / (tau * tau);
        self.hessian.clear();
        self.coupling.clear();
        self.linear.clear();
        self.stage_rows.clear();
        self.intervals.clear();

        // Cost. Tracking: ½c1‖e + J d‖² → P += c1 JᵀJ, q += c1 Jᵀe. Effort: c2‖ū + (d_k − d_{k−1})/τ‖²
        // → P += (2c2/τ²) on the differences, q += (2c2/τ)(ū_k − ū_{k+1}) on d_k.
        for (k, stage) in stages.iter().enumerate() {
            let jtj = stage.jacobian.transpose() * stage.jacobian * s.c1;
            let linear = stage.jacobian.transpose() * (stage.p_bar - stage.target) * s.c1;
            let next_u = stages.get(k + 1).map_or(JointVector::zeros(), |next| next.u_bar);
            let band = if k + 1 < n { 2.0 * w } else { w };
            let mut block = StageMatrix::zeros();
            block.fixed_view_mut::<DOF, DOF>(0, 0).copy_from(&jtj);
            let mut q = StageVector::zeros();
            for j in 0..DOF {
                block[(j, j)] += band;
                q[j] = linear[j] + 2.0 * s.c2 / tau * (stage.u_bar[j] - next_u[j]);
            }
            let mut coupling = StageVector::zeros();
            if k > 0 {
                coupling.fixed_rows_mut::<DOF>(0).fill(-w);
            }
            q[SLACK] = s.slack_penalty;
            self.hessian.push(block);
            self.coupling.push(coupling);
            self.linear.push(q);
        }

        for (k, stage) in stages.iter().enumerate() {
            let floors = s.approach_decay.map(|decay| {
                // The margins before step k: step k−1's along the linearisation; before step 0,
                // the arm's now, q_now = q̄_0 − ū_0 τ.
                self.floors.clear();
                match k.checked_sub(1).and_then(|before| stages.get(before)) {
                    Some(before) => self.floors.extend(before.margins.iter().map(|m| m.value)),
                    None => self.floors.extend(
                        stage
                            .margins
                            .iter()
                            .map(|m| m.value - (m.gradient * stage.u_bar)[0] * tau),
                    ),
                }
                for floor in &mut self.floors {
                    *floor = (1.0 - decay) * floor.max(0.0);
                }
            });
            self.push_obstacle_rows(k, stage, s.selection, floors.is_some());
        }

        let l = &s.limits;
        for (k, stage) in stages.iter().enumerate() {
            for i in 0..DOF {
                // Speed: u_k = ū_k + (d_k − d_{k−1})/τ within ±v_max (rows scaled by τ). The sent
                // command may stay above v_max by what one acceleration step cannot take off a
                // last command above it (one another controller sent: the hybrid's policy at a
                // hand-over), so that the QP is feasible and its first command slows down as
                // fast as the limit allows; the MPC's own commands are within v_max already.
                let speed = if k == 0 && s.limit_acceleration {
                    l.velocity[i].max(u_prev[i].abs() - l.acceleration[i] * s.control_period)
                } else {
                    l.velocity[i]
                };
                self.intervals.push(Interval {
                    stage: k,
                    coordinate: i,
                    differenced: k > 0,
                    upper: tau * (speed - stage.u_bar[i]),
                    lower: tau * (speed + stage.u_bar[i]),
                });
                // Acceleration of the command that is sent: |u_0 − u_prev| ≤ a τc.
                if k == 0 && s.limit_acceleration {
                    let step = l.acceleration[i] * s.control_period;
                    self.intervals.push(Interval {
                        stage: 0,
                        coordinate: i,
                        differenced: false,
                        upper: tau * (step + (u_prev[i] - stage.u_bar[i])),
                        lower: tau * (step - (u_prev[i] - stage.u_bar[i])),
                    });
                }
                // Position limits of the joints that can reach one.
                if bounded & (1 << i) != 0 {
                    self.intervals.push(Interval {
                        stage: k,
                        coordinate: i,
                        differenced: false,
                        upper: l.upper[i] - stage.q_bar[i],
                        lower: stage.q_bar[i] - l.lower[i],
                    });
                }
            }
        }
    }

    /// The obstacle rows of step `k`: −∇g d − σ ≤ g(q̄) − floor for the selected constraints
    /// (the floor 0, or with `floored` the barrier's of `self.floors`, one per margin).
    fn push_obstacle_rows(&mut self, k: usize, stage: &StageModel, selection: ConstraintSelection, floored: bool) {
        let floors = &self.floors;
        let row = |c: usize| {
            let margin = &stage.margins[c];
            let mut a = StageVector::zeros();
            for i in 0..DOF {
                a[i] = -margin.gradient[i];
            }
            a[SLACK] = -1.0;
            let floor = if floored {
                floors.get(c).copied().unwrap_or(0.0)
            } else {
                0.0
            };
            StageRow {
                stage: k,
                a,
                bound: margin.value - floor,
            }
        };
        match selection {
            ConstraintSelection::All => self.stage_rows.extend((0..stage.margins.len()).map(row)),
            ConstraintSelection::Smallest(slots) => {
                let order = &mut self.order;
                order.clear();
                order.extend(0..stage.margins.len());
                if order.len() > slots && slots > 0 {
                    order.select_nth_unstable_by(slots - 1, |&a, &b| {
                        stage.margins[a].metres.total_cmp(&stage.margins[b].metres)
                    });
                }
                for slot in 0..slots {
                    self.stage_rows.push(match order.get(slot) {
                        Some(&c) => row(c),
                        None => StageRow {
                            stage: k,
                            a: StageVector::zeros(),
                            bound: 1.0,
                        },
                    });
                }
            }
        }
    }

    /// The speeds a solution `z` plans, u_k = ū_k + (d_k − d_{k−1})/τ, and its largest slack.
    pub fn plan(z: &[StageVector], stages: &[StageModel], period: f64) -> (Vec<JointVector>, f64) {
        let mut previous = JointVector::zeros();
        let mut max_slack = 0.0f64;
        let u = stages
            .iter()
            .zip(z)
            .map(|(stage, z)| {
                let d: JointVector = z.fixed_rows::<DOF>(0).into_owned();
                let u = stage.u_bar + (d - previous) / period;
                previous = d;
                max_slack = max_slack.max(z[SLACK]);
                u
            })
            .collect();
        (u, max_slack)
    }
}
