//! Floating-point operations of the MPC's interior point ([`super::ipm`]) for a problem's sizes,
//! counted from its loops and those of [`super::stage_algebra`]: what `bench mpc` divides by the
//! time to give the solver's achieved GFLOP/s.

use super::problem::{STAGE, StagedQp};

/// Floating-point operations of one solve's parts for a problem's sizes, counted from the loops
/// below (a fused multiply–add is two; a division or square root one): what `bench mpc` divides
/// by the time to give the solver's achieved GFLOP/s.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FlopCount {
    /// The normal matrix and its block LDLᵀ factorisation.
    pub factor: u64,
    /// One Newton direction with the factors (a right-hand side, the recursion, Δs and Δλ).
    pub direction: u64,
    /// The residuals, the merit, the weights, both step lengths, the centring and the update.
    pub iterate: u64,
    /// The starting point (one factorisation with W = I, one solve).
    pub start: u64,
}

impl FlopCount {
    /// The counts for `qp`'s sizes.
    pub fn of(qp: &StagedQp) -> Self {
        let (n, nd, ni) = (
            qp.horizon() as u64,
            qp.stage_rows.len() as u64,
            qp.intervals.len() as u64,
        );
        let m = qp.rows() as u64;
        let stage = STAGE as u64;
        let lower = stage * (stage + 1) / 2;
        // The 7 × 7 inverse: LDLᵀ (column j: d_j from j products, its reciprocal, and each
        // entry below from j products and a scaling), X = L⁻¹ (entry (i, j): i − j products),
        // S⁻¹ = XᵀD⁻¹X (lower entry (i, j): 7 − j terms of two products and a sum).
        let mut inverse = 0u64;
        for j in 0..stage {
            inverse += 2 * j + 1;
            inverse += (j + 1..stage).map(|i| 2 * j + 1 + 2 * (i - j)).sum::<u64>();
            inverse += (j + 1) * 3 * (stage - j);
        }
        let factor = n * stage * 2 // P + δI + the intervals' and slacks' diagonal
            + ni * 4 // a pair's weights, into one or two diagonal entries and D_k
            + nd * (stage + 2 * lower) // w a aᵀ, lower triangle
            + n.saturating_sub(1) * 3 * lower // S_k = M_kk − D_k S⁻¹ D_k
            + n * inverse;
        let matvec = 2 * stage * stage;
        let recursion = n.saturating_sub(1) * (matvec + 2 * stage) * 2 + matvec;
        let g = nd * 2 * stage + n + ni * 2; // G z: dense rows, slacks, the pairs' v and −v
        let gt = nd * 2 * stage + n + ni * 3; // Gᵀ v
        let direction = n * stage + m * 2 + gt + recursion + g + m * 5;
        let residuals = n * (matvec + 8 * stage) + gt + g + m * 2;
        let iterate = residuals
            + m * 4 + n * stage * 2 // the gap and the norms
            + m * 3 // 1/s, 1/λ, W
            + m * 6 // μ_aff
            + m * 4 // the corrector's centring
            + m * 8 // both step lengths
            + n * stage * 2 + m * 4; // the update
        Self {
            factor,
            direction,
            iterate,
            start: factor + direction,
        }
    }

    /// One interior-point iteration: a factorisation, two directions (predictor and
    /// corrector) and the iterate's own work.
    pub fn per_iteration(&self) -> u64 {
        self.factor + 2 * self.direction + self.iterate
    }
}
