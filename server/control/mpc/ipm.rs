//! A primal–dual interior-point solver for the MPC's [`StagedQp`] that works stage by stage:
//! Mehrotra's predictor–corrector method, whose Newton systems are solved by a block LDLᵀ
//! recursion over the horizon (the Riccati recursion of the condensed-free formulation).
//!
//! ```text
//! minimise ½zᵀPz + qᵀz   s.t.  Gz + s = h,  s ≥ 0          (multipliers λ ≥ 0)
//! ```
//!
//! Each Newton step eliminates s and λ and solves (P + GᵀWG) Δz = r with W = diag(λ/s). With
//! the stage structure of [`StagedQp`] that matrix is block tridiagonal, 7 × 7 blocks on the
//! diagonal and diagonal blocks D_k beside it, so its factorisation is N Cholesky
//! factorisations of 7 × 7 Schur complements S_k = M_kk − D_k S_{k−1}⁻¹ D_k: O(N·7³) work on
//! the stack, against a general sparse solver's symbolic analysis, permutations and indexing
//! of the same few hundred non-zeros. Why not a warm-started active-set method: with the
//! real-time iteration the QP is new every tick (a new linearisation), speed bounds become
//! active and inactive in bursts during a swerve, and an interior point's iteration count
//! hardly depends on how many rows are active, which keeps the worst tick close to the median.
//!
//! Start: Mehrotra's least-squares point (CVXOPT's `coneqp` default), from one factorisation
//! with W = I. Stop: primal and dual residuals and the duality gap within the tolerance
//! (relative to the data and the objective); at the iteration limit, or when five iterations in
//! a row found no better point (the normal equations lose accuracy as the multipliers of active
//! and inactive rows part by many orders of magnitude), the best point is still accepted when
//! it is within 100× the tolerance (clarabel's "almost solved").

use std::time::Instant;

use super::problem::{STAGE, StageMatrix, StageVector, StagedQp};

/// How long and how precisely to solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IpmSettings {
    pub max_iterations: u32,
    /// Relative feasibility and duality-gap tolerance.
    pub tolerance: f64,
    /// Wall-clock limit per solve (s); `f64::INFINITY` for none.
    pub time_limit_s: f64,
}

/// Why a solve gave no point.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum IpmError {
    #[error(
        "no convergence in {iterations} iterations (primal residual {primal:.1e}, dual residual {dual:.1e}, gap {gap:.1e}, relative)"
    )]
    IterationLimit {
        iterations: u32,
        primal: f64,
        dual: f64,
        gap: f64,
    },
    #[error("time limit of {limit_s} s reached after {iterations} iterations")]
    TimeLimit { limit_s: f64, iterations: u32 },
    #[error("the normal matrix is not positive definite at stage {stage} (iteration {iteration})")]
    NotPositiveDefinite { stage: usize, iteration: u32 },
    #[error("the problem's data are not finite")]
    NotFinite,
}

/// A point accepted at the iteration limit may be this many times off the tolerance.
const REDUCED_TOLERANCE_FACTOR: f64 = 100.0;
/// Iterations without a better point, once one is within 100× the tolerance, after which the
/// solve stops with the best.
const STALL_LIMIT: u32 = 5;
/// Fraction of the step to the boundary that is taken.
const STEP_TO_BOUNDARY: f64 = 0.99;
/// Added to the normal matrix's diagonal: keeps the factorisation defined when W spans many
/// orders of magnitude near the solution (the residuals are computed exactly, so it only
/// perturbs the direction, not the point the method converges to).
const REGULARISATION: f64 = 1e-11;
/// A pivot below this fraction of its diagonal entry is taken as lost to cancellation, and
/// replaced by `DYNAMIC_REGULARISATION` times the entry.
const PIVOT_TOLERANCE: f64 = 1e-13;
const DYNAMIC_REGULARISATION: f64 = 1e-9;

/// The solver's iterate and workspace, reused from solve to solve.
#[derive(Default)]
pub struct Ipm {
    z: Vec<StageVector>,
    best_z: Vec<StageVector>,
    s: Vec<f64>,
    lambda: Vec<f64>,
    dz: Vec<StageVector>,
    ds: Vec<f64>,
    dlambda: Vec<f64>,
    /// Residuals: dual r_d = Pz + q + Gᵀλ, primal r_p = Gz + s − h.
    dual: Vec<StageVector>,
    primal: Vec<f64>,
    /// W = λ/s per row.
    weight: Vec<f64>,
    /// S⁻¹r_c per row, the complementarity part of the right-hand side.
    centring: Vec<f64>,
    /// A row vector (G Δz, G z, …).
    rows: Vec<f64>,
    rhs: Vec<StageVector>,
    /// The inverses of the Schur complements S_k, and the off-diagonal D_k.
    inverses: Vec<StageMatrix>,
    off_diagonal: Vec<StageVector>,
    blocks: Vec<StageMatrix>,
}

/// The solution of the last solve.
pub struct IpmSolution<'a> {
    pub z: &'a [StageVector],
    pub iterations: u32,
}

fn infinity_norm(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

impl Ipm {
    pub fn new() -> Self {
        Self::default()
    }

    /// Solves `qp`.
    pub fn solve(&mut self, qp: &StagedQp, settings: &IpmSettings) -> Result<IpmSolution<'_>, IpmError> {
        let started = Instant::now();
        check_finite(qp)?;
        let (n, m) = (qp.horizon(), qp.rows());
        self.resize(n, m);
        let tol = settings.tolerance;
        let h_norm = infinity_norm(bounds(qp));
        let q_norm = infinity_norm(qp.linear.iter().flat_map(|q| q.iter().copied()));

        self.start(qp)?;
        let mut iteration = 0;
        // The best point within 100× the tolerance, by its largest relative residual: near the
        // optimum the normal equations' conditioning (W spans ever more orders of magnitude)
        // can make further iterations worse, and then the best is returned.
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        loop {
            self.residuals(qp);
            let gap: f64 = self.s.iter().zip(&self.lambda).map(|(s, l)| s * l).sum();
            let objective = self.objective(qp);
            let primal = infinity_norm(self.primal.iter().copied()) / (1.0 + h_norm);
            let dual = infinity_norm(self.dual.iter().flat_map(|r| r.iter().copied())) / (1.0 + q_norm);
            let relative_gap = gap / objective.abs().max(1.0);
            let merit = primal.max(dual).max(relative_gap);
            if merit <= tol {
                break;
            }
            if merit <= tol * REDUCED_TOLERANCE_FACTOR && merit < best {
                best = merit;
                self.best_z.clone_from(&self.z);
                since_best = 0;
            } else if best.is_finite() {
                since_best += 1;
            }
            if since_best >= STALL_LIMIT || iteration >= settings.max_iterations {
                if best.is_finite() {
                    self.z.clone_from(&self.best_z);
                    break;
                }
                return Err(IpmError::IterationLimit {
                    iterations: iteration,
                    primal,
                    dual,
                    gap: relative_gap,
                });
            }
            if settings.time_limit_s.is_finite() && started.elapsed().as_secs_f64() > settings.time_limit_s {
                return Err(IpmError::TimeLimit {
                    limit_s: settings.time_limit_s,
                    iterations: iteration,
                });
            }
            iteration += 1;
            let mu = gap / m.max(1) as f64;

            for (w, (s, l)) in self.weight.iter_mut().zip(self.s.iter().zip(&self.lambda)) {
                *w = l / s;
            }
            if let Err(e) = self.factor(qp, iteration) {
                // Lost to the conditioning of the end game: the best point, if good enough.
                if best.is_finite() {
                    self.z.clone_from(&self.best_z);
                    break;
                }
                return Err(e);
            }

            // Predictor (affine scaling): r_c = s∘λ, so S⁻¹r_c = λ.
            self.centring.copy_from_slice(&self.lambda);
            self.direction(qp);
            let alpha = self.step_length();
            let mu_affine = self
                .s
                .iter()
                .zip(&self.ds)
                .zip(self.lambda.iter().zip(&self.dlambda))
                .map(|((s, ds), (l, dl))| (s + alpha * ds) * (l + alpha * dl))
                .sum::<f64>()
                / m.max(1) as f64;
            let sigma = (mu_affine / mu).clamp(0.0, 1.0).powi(3);

            // Corrector: r_c = s∘λ + Δs_aff∘Δλ_aff − σμ.
            for i in 0..m {
                self.centring[i] = self.lambda[i] + (self.ds[i] * self.dlambda[i] - sigma * mu) / self.s[i];
            }
            self.direction(qp);
            let alpha = (STEP_TO_BOUNDARY * self.step_length()).min(1.0);
            for (z, dz) in self.z.iter_mut().zip(&self.dz) {
                *z += dz * alpha;
            }
            for i in 0..m {
                self.s[i] += alpha * self.ds[i];
                self.lambda[i] += alpha * self.dlambda[i];
            }
        }
        if !self.z.iter().all(|z| z.iter().all(|v| v.is_finite())) {
            return Err(IpmError::NotFinite);
        }
        Ok(IpmSolution {
            z: &self.z,
            iterations: iteration,
        })
    }

    fn resize(&mut self, n: usize, m: usize) {
        for v in [
            &mut self.z,
            &mut self.dz,
            &mut self.dual,
            &mut self.rhs,
            &mut self.off_diagonal,
        ] {
            v.clear();
            v.resize(n, StageVector::zeros());
        }
        for v in [
            &mut self.s,
            &mut self.lambda,
            &mut self.ds,
            &mut self.dlambda,
            &mut self.primal,
            &mut self.weight,
            &mut self.centring,
            &mut self.rows,
        ] {
            v.clear();
            v.resize(m, 0.0);
        }
    }

    /// Mehrotra's starting point: z minimising ½zᵀPz + qᵀz + ½‖Gz − h‖², s = h − Gz and λ = −s,
    /// each shifted into the interior when it is not in it.
    fn start(&mut self, qp: &StagedQp) -> Result<(), IpmError> {
        self.weight.fill(1.0);
        self.factor(qp, 0)?;
        for (rhs, q) in self.rhs.iter_mut().zip(&qp.linear) {
            *rhs = -q;
        }
        for (i, bound) in bounds(qp).enumerate() {
            self.rows[i] = bound;
        }
        mul_gt_add(qp, &self.rows, &mut self.rhs);
        self.back_substitute();
        self.z.copy_from_slice(&self.dz);
        mul_g(qp, &self.z, &mut self.rows);
        for (i, bound) in bounds(qp).enumerate() {
            self.s[i] = bound - self.rows[i];
            self.lambda[i] = -self.s[i];
        }
        for v in [&mut self.s, &mut self.lambda] {
            let deficit = v.iter().fold(f64::NEG_INFINITY, |m, x| m.max(-x));
            if deficit >= 0.0 {
                v.iter_mut().for_each(|x| *x += 1.0 + deficit);
            }
        }
        Ok(())
    }

    /// ½zᵀPz + qᵀz at the iterate.
    fn objective(&self, qp: &StagedQp) -> f64 {
        (0..qp.horizon())
            .map(|k| {
                let z = &self.z[k];
                let mut pz = qp.hessian[k] * z;
                if k > 0 {
                    pz += qp.coupling[k].component_mul(&self.z[k - 1]) * 2.0;
                }
                0.5 * z.dot(&pz) + qp.linear[k].dot(z)
            })
            .sum()
    }

    fn residuals(&mut self, qp: &StagedQp) {
        let n = qp.horizon();
        for k in 0..n {
            let mut r = qp.hessian[k] * self.z[k] + qp.linear[k];
            if k > 0 {
                r += qp.coupling[k].component_mul(&self.z[k - 1]);
            }
            if k + 1 < n {
                r += qp.coupling[k + 1].component_mul(&self.z[k + 1]);
            }
            self.dual[k] = r;
        }
        mul_gt_add(qp, &self.lambda, &mut self.dual);
        mul_g(qp, &self.z, &mut self.primal);
        for (i, bound) in bounds(qp).enumerate() {
            self.primal[i] += self.s[i] - bound;
        }
    }

    /// Factors M = P + GᵀWG + δI as block LDLᵀ: the inverses of S_k.
    fn factor(&mut self, qp: &StagedQp, iteration: u32) -> Result<(), IpmError> {
        let n = qp.horizon();
        self.blocks.clear();
        self.blocks
            .extend(qp.hessian.iter().map(|p| p + StageMatrix::identity() * REGULARISATION));
        self.off_diagonal.copy_from_slice(&qp.coupling);
        // Only the lower triangles are formed: the factorisation reads no other.
        for (row, w) in qp.stage_rows.iter().zip(&self.weight) {
            let block = &mut self.blocks[row.stage];
            for j in 0..STAGE {
                let wa = w * row.a[j];
                for i in j..STAGE {
                    block[(i, j)] += wa * row.a[i];
                }
            }
        }
        for (row, w) in qp.coupled_rows.iter().zip(&self.weight[qp.stage_rows.len()..]) {
            let (k, i) = (row.stage, row.coordinate);
            self.blocks[k][(i, i)] += w * row.here * row.here;
            if k > 0 && row.before != 0.0 {
                self.blocks[k - 1][(i, i)] += w * row.before * row.before;
                self.off_diagonal[k][i] += w * row.here * row.before;
            }
        }
        self.inverses.clear();
        for k in 0..n {
            let mut schur = self.blocks[k];
            if let Some(previous) = self.inverses.last() {
                let d = &self.off_diagonal[k];
                for j in 0..STAGE {
                    for i in j..STAGE {
                        schur[(i, j)] -= d[i] * previous[(i, j)] * d[j];
                    }
                }
            }
            let inverse = spd_inverse(&schur).ok_or(IpmError::NotPositiveDefinite { stage: k, iteration })?;
            self.inverses.push(inverse);
        }
        Ok(())
    }

    /// Solves M Δz = rhs with the factors, into `dz` (overwriting `rhs`): y_k = r_k −
    /// D_k S_{k−1}⁻¹ y_{k−1} forwards, then Δz_k = S_k⁻¹ (y_k − D_{k+1} Δz_{k+1}) backwards.
    fn back_substitute(&mut self) {
        let n = self.inverses.len();
        for k in 1..n {
            let carried = self.off_diagonal[k].component_mul(&(self.inverses[k - 1] * self.rhs[k - 1]));
            self.rhs[k] -= carried;
        }
        for k in (0..n).rev() {
            let mut y = self.rhs[k];
            if k + 1 < n {
                y -= self.off_diagonal[k + 1].component_mul(&self.dz[k + 1]);
            }
            self.dz[k] = self.inverses[k] * y;
        }
    }

    /// The Newton direction for the current `centring` (S⁻¹r_c): solves
    /// (P + GᵀWG) Δz = −r_d − Gᵀ(W r_p − S⁻¹r_c), then Δλ = W(GΔz + r_p) − S⁻¹r_c and
    /// Δs = −r_p − GΔz.
    fn direction(&mut self, qp: &StagedQp) {
        for (rhs, r) in self.rhs.iter_mut().zip(&self.dual) {
            *rhs = -r;
        }
        for i in 0..self.rows.len() {
            self.rows[i] = self.centring[i] - self.weight[i] * self.primal[i];
        }
        mul_gt_add(qp, &self.rows, &mut self.rhs);
        self.back_substitute();
        mul_g(qp, &self.dz, &mut self.rows);
        for i in 0..self.rows.len() {
            self.dlambda[i] = self.weight[i] * (self.rows[i] + self.primal[i]) - self.centring[i];
            self.ds[i] = -self.primal[i] - self.rows[i];
        }
    }

    /// The largest α ≤ 1 keeping s + αΔs and λ + αΔλ non-negative.
    fn step_length(&self) -> f64 {
        let ratio = |v: &[f64], dv: &[f64]| {
            v.iter()
                .zip(dv)
                .filter(|(_, d)| **d < 0.0)
                .map(|(x, d)| -x / d)
                .fold(1.0f64, f64::min)
        };
        ratio(&self.s, &self.ds).min(ratio(&self.lambda, &self.dlambda))
    }
}

/// The inverse of a symmetric positive definite stage block (its lower triangle is read),
/// through its Cholesky factor L:
/// S⁻¹ = L⁻ᵀL⁻¹; `None` when S is not positive definite. Written out for the fixed 7 × 7 size
/// rather than taken from nalgebra's `Cholesky`, whose generic triangular solves were 40 % of
/// the solver's time here (perf, `bench mpc`); with the inverse every solve of the recursion is
/// a 7 × 7 product, and the Schur complement's D S⁻¹ D needs it anyway.
fn spd_inverse(s: &StageMatrix) -> Option<StageMatrix> {
    let mut l = [[0.0f64; STAGE]; STAGE];
    for j in 0..STAGE {
        let row_j = l[j];
        let entry = s[(j, j)];
        let mut diagonal = entry - row_j[..j].iter().map(|v| v * v).sum::<f64>();
        if !diagonal.is_finite() || entry.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        // Dynamic regularisation (as QDLDL's and clarabel's): a pivot lost to cancellation,
        // when W spans many orders of magnitude in the last iterations, is replaced by a small
        // one instead of failing the solve; the direction is then slightly inexact, which the
        // exact residuals of the next iteration correct.
        if diagonal <= PIVOT_TOLERANCE * entry {
            diagonal = DYNAMIC_REGULARISATION * entry;
        }
        let pivot = diagonal.sqrt();
        l[j][j] = pivot;
        for i in j + 1..STAGE {
            let dot: f64 = l[i][..j].iter().zip(&row_j[..j]).map(|(a, b)| a * b).sum();
            l[i][j] = (s[(i, j)] - dot) / pivot;
        }
    }
    // L⁻¹, lower triangular, column by column.
    let mut inverse_l = [[0.0f64; STAGE]; STAGE];
    for j in 0..STAGE {
        inverse_l[j][j] = 1.0 / l[j][j];
        for i in j + 1..STAGE {
            let mut v = 0.0;
            for p in j..i {
                v -= l[i][p] * inverse_l[p][j];
            }
            inverse_l[i][j] = v / l[i][i];
        }
    }
    // S⁻¹ = L⁻ᵀ L⁻¹: entry (i, j) = Σ_{p ≥ max(i, j)} L⁻¹[p][i] L⁻¹[p][j].
    let mut out = StageMatrix::zeros();
    for j in 0..STAGE {
        for i in 0..=j {
            let mut v = 0.0;
            for row in &inverse_l[j..] {
                v += row[i] * row[j];
            }
            out[(i, j)] = v;
            out[(j, i)] = v;
        }
    }
    Some(out)
}

/// h, in row order.
fn bounds(qp: &StagedQp) -> impl Iterator<Item = f64> + '_ {
    qp.stage_rows
        .iter()
        .map(|r| r.bound)
        .chain(qp.coupled_rows.iter().map(|r| r.bound))
}

/// out = G z.
fn mul_g(qp: &StagedQp, z: &[StageVector], out: &mut [f64]) {
    let (stage_out, coupled_out) = out.split_at_mut(qp.stage_rows.len());
    for (o, row) in stage_out.iter_mut().zip(&qp.stage_rows) {
        *o = row.a.dot(&z[row.stage]);
    }
    for (o, row) in coupled_out.iter_mut().zip(&qp.coupled_rows) {
        let (k, i) = (row.stage, row.coordinate);
        *o = row.here * z[k][i] + if k > 0 { row.before * z[k - 1][i] } else { 0.0 };
    }
}

/// out += Gᵀ v.
fn mul_gt_add(qp: &StagedQp, v: &[f64], out: &mut [StageVector]) {
    let (stage_v, coupled_v) = v.split_at(qp.stage_rows.len());
    for (row, v) in qp.stage_rows.iter().zip(stage_v) {
        out[row.stage] += row.a * *v;
    }
    for (row, v) in qp.coupled_rows.iter().zip(coupled_v) {
        let (k, i) = (row.stage, row.coordinate);
        out[k][i] += row.here * v;
        if k > 0 {
            out[k - 1][i] += row.before * v;
        }
    }
}

fn check_finite(qp: &StagedQp) -> Result<(), IpmError> {
    let finite = qp.hessian.iter().all(|m| m.iter().all(|v| v.is_finite()))
        && qp
            .coupling
            .iter()
            .chain(&qp.linear)
            .all(|v| v.iter().all(|x| x.is_finite()))
        && qp
            .stage_rows
            .iter()
            .all(|r| r.bound.is_finite() && r.a.iter().all(|x| x.is_finite()))
        && qp
            .coupled_rows
            .iter()
            .all(|r| r.bound.is_finite() && r.here.is_finite() && r.before.is_finite());
    if finite { Ok(()) } else { Err(IpmError::NotFinite) }
}
