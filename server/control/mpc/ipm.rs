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
//! diagonal and diagonal blocks D_k beside it, so its factorisation is N LDLᵀ factorisations
//! of 7 × 7 Schur complements S_k = M_kk − D_k S_{k−1}⁻¹ D_k ([`super::stage_algebra`]): O(N·7³) work on
//! the stack, against a general sparse solver's symbolic analysis, permutations and indexing
//! of the same few hundred non-zeros. Why not a warm-started active-set method: with the
//! real-time iteration the QP is new every tick (a new linearisation), speed bounds become
//! active and inactive in bursts during a swerve, and an interior point's iteration count
//! hardly depends on how many rows are active, which keeps the worst tick close to the median.
//!
//! Start: from the last solve's [`WarmStart`] when there is one, else Mehrotra's least-squares
//! point (CVXOPT's `coneqp` default), from one factorisation with W = I. Stop: primal and dual residuals and the duality gap within the tolerance
//! (relative to the data and the objective); at the iteration limit, or when five iterations in
//! a row found no better point (the normal equations lose accuracy as the multipliers of active
//! and inactive rows part by many orders of magnitude), the best point is still accepted when
//! it is within 100× the tolerance (clarabel's "almost solved").
//!
//! This file is the method alone (its start, iterate, step and warm start are one state
//! machine over one workspace, which is why it is over 650 lines); its linear algebra is
//! [`super::stage_algebra`], its operation counts [`super::flops`].

use std::time::{Duration, Instant};

pub use super::flops::FlopCount;
use super::problem::{SLACK, STAGE, StageMatrix, StageVector, StagedQp};
use super::stage_algebra::{
    back_substitute, dot, infinity_norm, middle, mul_g, mul_gt_add, schur_subtract, spd_inverse, spread,
    step_to_boundary,
};

/// How long and how precisely to solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IpmSettings {
    pub max_iterations: u32,
    /// Relative feasibility and duality-gap tolerance.
    pub tolerance: f64,
    /// Wall-clock limit per solve (s); `f64::INFINITY` for none.
    pub time_limit_s: f64,
    /// The fixed-iteration mode: exactly this many iterations, whether the tolerance is reached
    /// sooner or not, the best point met kept — a time per solve that hardly varies, for a real
    /// arm's loop (fewer only when the normal matrix breaks down in the end game, which ends a
    /// solve with its best point). `None`: iterate to the tolerance.
    pub fixed_iterations: Option<u32>,
    /// Start from the last solve's warm start ([`WarmStart`]) when there is one.
    pub warm_start: bool,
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
    #[error("the stage rows are not in stage order (row {row})")]
    RowsOutOfOrder { row: usize },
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
/// The warm start is kept at this share of the cold start's μ (1e-3 … 1e-4 took 7.4–8
/// iterations per QP on `bench mpc`'s episode, 1e-2 8.8, 1e-5 10.6, kept from cold solves).
const WARM_START_SHARE: f64 = 5e-4;
/// The spread of the weights W (largest over smallest) beyond which each direction gets a step
/// of iterative refinement: near the optimum W spans many orders of magnitude, the normal
/// matrix's small entries are lost beside its large ones, and the unrefined directions let the
/// dual residual grow from iteration to iteration.
const REFINE_SPREAD: f64 = 1e16;

/// The solver's iterate and workspace, reused from solve to solve. Row quantities are flat
/// arrays in G's row order (the stage rows, then each interval's upper and lower row), so that
/// every per-row update is one pass over contiguous memory.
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
    /// h, in row order.
    bound: Vec<f64>,
    /// W = λ/s per row.
    weight: Vec<f64>,
    /// 1/s and 1/λ per row, once per iteration: the weights, the corrector's centring and both
    /// step lengths multiply by them instead of dividing.
    inverse_s: Vec<f64>,
    inverse_lambda: Vec<f64>,
    /// S⁻¹r_c per row, the complementarity part of the right-hand side.
    centring: Vec<f64>,
    /// A row vector (G Δz, G z, …).
    rows: Vec<f64>,
    rhs: Vec<StageVector>,
    /// With `refine`: the right-hand side kept, and the correction solved for.
    target: Vec<StageVector>,
    correction: Vec<StageVector>,
    /// Whether this iteration's directions are refined: once the weights span more than
    /// [`REFINE_SPREAD`].
    refine: bool,
    /// The normal matrix's diagonal blocks M_kk, reduced in place to the twisted recursion's
    /// Schur complements; their inverses (S_k⁻¹ before the middle stage, T_k⁻¹ after it, Z_p⁻¹
    /// at it; see [`super::stage_algebra::middle`]), and the off-diagonal D_k.
    blocks: Vec<StageMatrix>,
    inverses: Vec<StageMatrix>,
    off_diagonal: Vec<StageVector>,
    /// The intervals' weights on each block's diagonal.
    interval_diagonal: Vec<StageVector>,
    /// Stage k's rows of G are `stage_rows[row_start[k]..row_start[k + 1]]`.
    row_start: Vec<usize>,
    warm: WarmStart,
    /// Wall-clock time in [`Ipm::factor`] since the last [`Ipm::take_factor_time`].
    factor_time: Duration,
}

/// Where a solve starts when it can: the slacks and multipliers of an iterate of the last solve,
/// the first past its start whose μ fell below a share of the last cold start's μ, scaled back
/// to that μ (well centred, and past the cold start's scale: Gondzio and Grothey's
/// reoptimisation keeps such an iterate because a solve's final one is too close to its own
/// boundary to start another from), with the primal point d = 0, the linearisation point (the
/// real-time iteration linearises around the last plan). Consecutive QPs of the MPC differ by
/// one tick's motion; from this start the iterations per QP fell from 11.4 to 6.7 on `bench
/// mpc`'s episode (the fine cover with every constraint: 12.9 to 6.4), with the same closed loop.
/// Kept from cold solves only, it took 7.1 (fine cover 11.0); renewed from every solve without
/// the scaling, μ shrank from solve to solve and a QP took up to 21. A solve starts cold at an
/// episode's start, when the rows change (a joint nears or leaves its position limit) and when
/// a warm-started solve fails.
#[derive(Debug, Clone, Default)]
pub struct WarmStart {
    s: Vec<f64>,
    lambda: Vec<f64>,
    horizon: usize,
    /// The μ below which a solve keeps its iterate (a share of the last cold start's).
    keep_below_mu: f64,
}

#[derive(Debug, Clone, Copy)]
enum Start {
    Cold,
    Warm,
}

/// One run of the iterations: how to solve, from when the time limit counts, where to start.
#[derive(Clone, Copy)]
struct Run<'a> {
    settings: &'a IpmSettings,
    started: Instant,
    start: Start,
}

/// The solution of the last solve.
pub struct IpmSolution<'a> {
    pub z: &'a [StageVector],
    pub iterations: u32,
}

impl Ipm {
    pub fn new() -> Self {
        Self::default()
    }

    /// The time spent factoring since the last call.
    pub fn take_factor_time(&mut self) -> Duration {
        std::mem::take(&mut self.factor_time)
    }

    /// Forgets the warm start (a new episode: the next solve starts cold).
    pub fn forget_warm_start(&mut self) {
        self.warm.s.clear();
        self.warm.lambda.clear();
    }

    /// The warm start kept for the next solve (`bench mpc` restores it before each repeat of a
    /// recorded QP, so that every repeat starts as the episode's solve did).
    pub fn warm_start(&self) -> WarmStart {
        self.warm.clone()
    }

    /// Puts back a warm start taken with [`Ipm::warm_start`].
    pub fn restore_warm_start(&mut self, warm: &WarmStart) {
        self.warm.clone_from(warm);
    }

    /// Solves `qp`: from the warm start when `settings` ask for one and the last solve left one
    /// of the same shape, else (or when the warm-started solve fails) from Mehrotra's point.
    pub fn solve(&mut self, qp: &StagedQp, settings: &IpmSettings) -> Result<IpmSolution<'_>, IpmError> {
        let started = Instant::now();
        self.prepare(qp)?;
        let warm = settings.warm_start && self.warm.s.len() == qp.rows() && self.warm.horizon == qp.horizon();
        let run = |start| Run {
            settings,
            started,
            start,
        };
        let iterations = match warm {
            true => match self.iterate(qp, run(Start::Warm)) {
                Err(e @ IpmError::TimeLimit { .. }) => return Err(e),
                Err(_) => self.iterate(qp, run(Start::Cold))?,
                Ok(iterations) => iterations,
            },
            false => self.iterate(qp, run(Start::Cold))?,
        };
        Ok(IpmSolution { z: &self.z, iterations })
    }

    /// [`Ipm::solve`] without the AVX2 build of its iterations: what a CPU without AVX2 runs
    /// (the tests hold both to the same bits). Cold-started.
    pub fn solve_portable(&mut self, qp: &StagedQp, settings: &IpmSettings) -> Result<IpmSolution<'_>, IpmError> {
        self.prepare(qp)?;
        let run = Run {
            settings,
            started: Instant::now(),
            start: Start::Cold,
        };
        let iterations = self.iterate_portable(qp, run)?;
        Ok(IpmSolution { z: &self.z, iterations })
    }

    /// Checks `qp` and lays out its rows.
    fn prepare(&mut self, qp: &StagedQp) -> Result<(), IpmError> {
        check_finite(qp)?;
        let (n, m) = (qp.horizon(), qp.rows());
        self.resize(n, m);
        self.row_start.clear();
        for (r, row) in qp.stage_rows.iter().enumerate() {
            if row.stage >= n || row.stage + 1 < self.row_start.len() {
                return Err(IpmError::RowsOutOfOrder { row: r });
            }
            while self.row_start.len() <= row.stage {
                self.row_start.push(r);
            }
        }
        self.row_start.resize(n + 1, qp.stage_rows.len());
        self.bound.clear();
        self.bound.extend(qp.stage_rows.iter().map(|r| r.bound));
        self.bound.extend(std::iter::repeat_n(0.0, n));
        self.bound.extend(
            qp.intervals
                .iter()
                .flat_map(|interval| [interval.upper, interval.lower]),
        );
        Ok(())
    }

    /// Mehrotra's predictor–corrector iterations from `start`, to the tolerance (or the fixed
    /// number of iterations); the iteration count.
    fn iterate(&mut self, qp: &StagedQp, run: Run<'_>) -> Result<u32, IpmError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            return unsafe { self.iterate_avx2(qp, run) };
        }
        self.iterate_portable(qp, run)
    }

    /// [`Ipm::iterate_portable`] compiled for AVX2 (four doubles a vector instead of SSE2's
    /// two): the same operations in the same order, so the same bits, in less time.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn iterate_avx2(&mut self, qp: &StagedQp, run: Run<'_>) -> Result<u32, IpmError> {
        self.iterate_portable(qp, run)
    }

    #[inline(always)]
    fn iterate_portable(&mut self, qp: &StagedQp, run: Run<'_>) -> Result<u32, IpmError> {
        let Run {
            settings,
            started,
            start,
        } = run;
        let m = qp.rows();
        let tol = settings.tolerance;
        let h_norm = infinity_norm(&self.bound);
        let q_norm = qp.linear.iter().fold(0.0f64, |a, q| a.max(q.amax()));
        let iteration_limit = settings.fixed_iterations.unwrap_or(settings.max_iterations);
        // In the fixed-iteration mode every point counts as a candidate for the best.
        let acceptable = match settings.fixed_iterations {
            Some(_) => f64::INFINITY,
            None => tol * REDUCED_TOLERANCE_FACTOR,
        };

        match start {
            Start::Cold => {
                self.start(qp)?;
                // The warm start of later solves is kept at the iterate where μ first falls below
                // this share of the cold start's: well centred, and most of the way there.
                self.warm.keep_below_mu = WARM_START_SHARE * dot(&self.s, &self.lambda) / m.max(1) as f64;
            }
            Start::Warm => {
                self.z.fill(StageVector::zeros());
                self.s.copy_from_slice(&self.warm.s);
                self.lambda.copy_from_slice(&self.warm.lambda);
            }
        }
        let mut stored = false;
        let mut iteration = 0;
        // The best point within 100× the tolerance, by its largest relative residual: near the
        // optimum the normal equations' conditioning (W spans ever more orders of magnitude)
        // can make further iterations worse, and then the best is returned.
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        loop {
            let objective = self.residuals(qp);
            let gap = dot(&self.s, &self.lambda);
            let primal = infinity_norm(&self.primal) / (1.0 + h_norm);
            let dual = self.dual.iter().fold(0.0f64, |a, r| a.max(r.amax())) / (1.0 + q_norm);
            let relative_gap = gap / objective.abs().max(1.0);
            let merit = primal.max(dual).max(relative_gap);
            // The fixed-iteration mode goes on past the tolerance: its time is the same every
            // solve, and its best point is kept.
            if merit <= tol && settings.fixed_iterations.is_none() {
                break;
            }
            if merit <= acceptable && merit < best {
                best = merit;
                self.best_z.clone_from(&self.z);
                since_best = 0;
            } else if best.is_finite() {
                since_best += 1;
            }
            let stalled = since_best >= STALL_LIMIT && settings.fixed_iterations.is_none();
            if stalled || iteration >= iteration_limit {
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
            if !stored && mu < self.warm.keep_below_mu && (iteration > 1 || matches!(start, Start::Cold)) {
                // Scaled back to the kept μ: the same centrality, not a μ that shrinks from
                // solve to solve.
                let scale = (self.warm.keep_below_mu / mu.max(f64::MIN_POSITIVE)).sqrt();
                self.warm.s.clear();
                self.warm.s.extend(self.s.iter().map(|v| v * scale));
                self.warm.lambda.clear();
                self.warm.lambda.extend(self.lambda.iter().map(|v| v * scale));
                self.warm.horizon = qp.horizon();
                stored = true;
            }

            for ((w, (inverse_s, inverse_lambda)), (s, l)) in self
                .weight
                .iter_mut()
                .zip(self.inverse_s.iter_mut().zip(self.inverse_lambda.iter_mut()))
                .zip(self.s.iter().zip(&self.lambda))
            {
                *inverse_s = 1.0 / s;
                *inverse_lambda = 1.0 / l;
                *w = l * *inverse_s;
            }
            let (smallest, largest) = spread(&self.weight);
            self.refine = largest > REFINE_SPREAD * smallest;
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
            for ((c, l), ((ds, dl), inverse_s)) in self
                .centring
                .iter_mut()
                .zip(&self.lambda)
                .zip(self.ds.iter().zip(&self.dlambda).zip(&self.inverse_s))
            {
                *c = l + (ds * dl - sigma * mu) * inverse_s;
            }
            self.direction(qp);
            let alpha = (STEP_TO_BOUNDARY * self.step_length()).min(1.0);
            for (z, dz) in self.z.iter_mut().zip(&self.dz) {
                *z += dz * alpha;
            }
            for (s, ds) in self.s.iter_mut().zip(&self.ds) {
                *s += alpha * ds;
            }
            for (l, dl) in self.lambda.iter_mut().zip(&self.dlambda) {
                *l += alpha * dl;
            }
        }
        if !self.z.iter().all(|z| z.iter().all(|v| v.is_finite())) {
            return Err(IpmError::NotFinite);
        }
        Ok(iteration)
    }

    fn resize(&mut self, n: usize, m: usize) {
        for v in [
            &mut self.z,
            &mut self.dz,
            &mut self.dual,
            &mut self.rhs,
            &mut self.target,
            &mut self.correction,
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
            &mut self.inverse_s,
            &mut self.inverse_lambda,
            &mut self.centring,
            &mut self.rows,
        ] {
            v.clear();
            v.resize(m, 0.0);
        }
        self.interval_diagonal.resize(n, StageVector::zeros());
        self.inverses.resize(n, StageMatrix::zeros());
        self.blocks.resize(n, StageMatrix::zeros());
    }

    /// Mehrotra's starting point: z minimising ½zᵀPz + qᵀz + ½‖Gz − h‖², s = h − Gz and λ = −s,
    /// each shifted into the interior when it is not in it.
    #[inline(always)]
    fn start(&mut self, qp: &StagedQp) -> Result<(), IpmError> {
        self.weight.fill(1.0);
        self.refine = false;
        self.factor(qp, 0)?;
        for (rhs, q) in self.rhs.iter_mut().zip(&qp.linear) {
            *rhs = -q;
        }
        mul_gt_add(qp, &self.row_start, &self.bound, &mut self.rhs);
        back_substitute(&self.inverses, &self.off_diagonal, &mut self.rhs, &mut self.dz);
        self.z.copy_from_slice(&self.dz);
        mul_g(qp, &self.z, &mut self.rows);
        for i in 0..self.s.len() {
            self.s[i] = self.bound[i] - self.rows[i];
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

    /// The residuals at the iterate; returns its objective ½zᵀPz + qᵀz = ½zᵀ(Pz + 2q), from
    /// the same product Pz.
    #[inline(always)]
    fn residuals(&mut self, qp: &StagedQp) -> f64 {
        let n = qp.horizon();
        let mut objective = 0.0;
        for k in 0..n {
            let z = &self.z[k];
            let mut pz = qp.hessian[k] * z;
            if k > 0 {
                pz += qp.coupling[k].component_mul(&self.z[k - 1]);
            }
            if k + 1 < n {
                pz += qp.coupling[k + 1].component_mul(&self.z[k + 1]);
            }
            objective += 0.5 * z.dot(&(pz + qp.linear[k] * 2.0));
            self.dual[k] = pz + qp.linear[k];
        }
        mul_gt_add(qp, &self.row_start, &self.lambda, &mut self.dual);
        mul_g(qp, &self.z, &mut self.primal);
        for (p, (s, h)) in self.primal.iter_mut().zip(self.s.iter().zip(&self.bound)) {
            *p += s - h;
        }
        objective
    }

    /// Factors M = P + GᵀWG + δI by the twisted block recursion: the inverses of its Schur
    /// complements.
    #[inline(always)]
    fn factor(&mut self, qp: &StagedQp, iteration: u32) -> Result<(), IpmError> {
        let started = Instant::now();
        let result = self.factor_untimed(qp, iteration);
        self.factor_time += started.elapsed();
        result
    }

    #[inline(always)]
    fn factor_untimed(&mut self, qp: &StagedQp, iteration: u32) -> Result<(), IpmError> {
        let n = qp.horizon();
        // The slacks' rows −σ_k ≤ 0: their weights on the σ entry of each block's diagonal. The
        // intervals: each pair's weight on one diagonal entry of one or two blocks, and on D_k.
        self.off_diagonal.copy_from_slice(&qp.coupling);
        self.interval_diagonal.fill(StageVector::zeros());
        let (slack_weight, pair_weight) = self.weight[qp.stage_rows.len()..].split_at(n);
        for (diagonal, w) in self.interval_diagonal.iter_mut().zip(slack_weight) {
            diagonal[SLACK] = *w;
        }
        for (interval, w) in qp.intervals.iter().zip(pair_weight.chunks_exact(2)) {
            let (k, i, w) = (interval.stage, interval.coordinate, w[0] + w[1]);
            self.interval_diagonal[k][i] += w;
            if interval.couples() {
                self.interval_diagonal[k - 1][i] += w;
                self.off_diagonal[k][i] -= w;
            }
        }
        for k in 0..n {
            // M_kk = P_kk + δI + the intervals' diagonal + Σ w a aᵀ over the stage's rows, built
            // in place (only its lower triangle: the factorisation reads no other).
            let mut block = qp.hessian[k];
            let entries = block.as_mut_slice();
            for i in 0..STAGE {
                entries[i * STAGE + i] += REGULARISATION + self.interval_diagonal[k][i];
            }
            let rows = self.row_start[k]..self.row_start[k + 1];
            for (row, w) in qp.stage_rows[rows.clone()].iter().zip(&self.weight[rows]) {
                let wa = row.a * *w;
                for j in 0..STAGE {
                    for i in j..STAGE {
                        entries[j * STAGE + i] += wa[j] * row.a[i];
                    }
                }
            }
            self.blocks[k] = block;
        }
        // The twisted recursion: S_k = M_kk − D_k S_{k−1}⁻¹ D_k from the first stage up to the
        // middle one, T_k = M_kk − D_{k+1} T_{k+1}⁻¹ D_{k+1} from the last down to it, one step
        // of each in turn (two independent chains, which the core runs side by side: the
        // recursion's time is its chain of dependent inverses), and the middle block Z_p =
        // M_pp − D_p S_{p−1}⁻¹ D_p − D_{p+1} T_{p+1}⁻¹ D_{p+1} where they meet.
        let p = middle(n);
        for step in 0..p.max(n - 1 - p) {
            if step < p {
                let k = step;
                if k > 0 {
                    schur_subtract(&mut self.blocks[k], &self.inverses[k - 1], &self.off_diagonal[k]);
                }
                self.inverses[k] =
                    spd_inverse(&self.blocks[k]).ok_or(IpmError::NotPositiveDefinite { stage: k, iteration })?;
            }
            if step < n - 1 - p {
                let k = n - 1 - step;
                if k + 1 < n {
                    schur_subtract(&mut self.blocks[k], &self.inverses[k + 1], &self.off_diagonal[k + 1]);
                }
                self.inverses[k] =
                    spd_inverse(&self.blocks[k]).ok_or(IpmError::NotPositiveDefinite { stage: k, iteration })?;
            }
        }
        if p > 0 {
            schur_subtract(&mut self.blocks[p], &self.inverses[p - 1], &self.off_diagonal[p]);
        }
        if p + 1 < n {
            schur_subtract(&mut self.blocks[p], &self.inverses[p + 1], &self.off_diagonal[p + 1]);
        }
        self.inverses[p] = spd_inverse(&self.blocks[p]).ok_or(IpmError::NotPositiveDefinite { stage: p, iteration })?;
        Ok(())
    }

    /// The Newton direction for the current `centring` (S⁻¹r_c): solves
    /// (P + GᵀWG) Δz = −r_d − Gᵀ(W r_p − S⁻¹r_c), then Δλ = W(GΔz + r_p) − S⁻¹r_c and
    /// Δs = −r_p − GΔz.
    #[inline(always)]
    fn direction(&mut self, qp: &StagedQp) {
        for (rhs, r) in self.rhs.iter_mut().zip(&self.dual) {
            *rhs = -r;
        }
        for (r, (c, (w, p))) in self
            .rows
            .iter_mut()
            .zip(self.centring.iter().zip(self.weight.iter().zip(&self.primal)))
        {
            *r = c - w * p;
        }
        mul_gt_add(qp, &self.row_start, &self.rows, &mut self.rhs);
        if self.refine {
            self.target.copy_from_slice(&self.rhs);
        }
        back_substitute(&self.inverses, &self.off_diagonal, &mut self.rhs, &mut self.dz);
        if self.refine {
            // One step of iterative refinement: the residual of the unregularised system,
            // target − (P + GᵀWG) Δz from products (not from the formed matrix, whose entries
            // of large and small weight have lost each other's digits), solved for a correction.
            mul_g(qp, &self.dz, &mut self.rows);
            for (r, w) in self.rows.iter_mut().zip(&self.weight) {
                *r *= -w;
            }
            let n = qp.horizon();
            for k in 0..n {
                let mut pz = qp.hessian[k] * self.dz[k];
                if k > 0 {
                    pz += qp.coupling[k].component_mul(&self.dz[k - 1]);
                }
                if k + 1 < n {
                    pz += qp.coupling[k + 1].component_mul(&self.dz[k + 1]);
                }
                self.rhs[k] = self.target[k] - pz;
            }
            mul_gt_add(qp, &self.row_start, &self.rows, &mut self.rhs);
            back_substitute(&self.inverses, &self.off_diagonal, &mut self.rhs, &mut self.correction);
            for (dz, c) in self.dz.iter_mut().zip(&self.correction) {
                *dz += c;
            }
        }
        mul_g(qp, &self.dz, &mut self.rows);
        for ((dl, ds), ((w, r), (p, c))) in self.dlambda.iter_mut().zip(self.ds.iter_mut()).zip(
            self.weight
                .iter()
                .zip(&self.rows)
                .zip(self.primal.iter().zip(&self.centring)),
        ) {
            *dl = w * (r + p) - c;
            *ds = -p - r;
        }
    }

    /// The largest α ≤ 1 keeping s + αΔs and λ + αΔλ non-negative.
    #[inline(always)]
    fn step_length(&self) -> f64 {
        step_to_boundary(&self.inverse_s, &self.ds).min(step_to_boundary(&self.inverse_lambda, &self.dlambda))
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
        && qp.intervals.iter().all(|r| r.upper.is_finite() && r.lower.is_finite());
    if finite { Ok(()) } else { Err(IpmError::NotFinite) }
}
