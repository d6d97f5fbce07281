//! The stage-wise linear algebra of the MPC's interior point ([`super::ipm`]): the products with
//! G and Gᵀ over a [`StagedQp`]'s rows, the inverse of one 7 × 7 block, the block-tridiagonal
//! solve with the factors, and the reductions over row vectors. Apart from the method so that
//! each loop's operation count ([`super::flops`]) can be read beside it.

use super::problem::{SLACK, STAGE, StageMatrix, StageVector, StagedQp};

/// A pivot below this fraction of its diagonal entry is taken as lost to cancellation, and
/// replaced by `DYNAMIC_REGULARISATION` times the entry.
const PIVOT_TOLERANCE: f64 = 1e-13;
const DYNAMIC_REGULARISATION: f64 = 1e-9;

/// The largest |x|, with four independent running maxima (a single one is a chain of
/// dependent comparisons).
#[inline(always)]
pub fn infinity_norm(v: &[f64]) -> f64 {
    let mut m = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for (m, x) in m.iter_mut().zip(c) {
            *m = m.max(x.abs());
        }
    }
    let rest = rest.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    m[0].max(m[1]).max(m[2].max(m[3])).max(rest)
}

/// Σ aᵢbᵢ with four partial sums.
#[inline(always)]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let rest: f64 = ca.remainder().iter().zip(cb.remainder()).map(|(x, y)| x * y).sum();
    for (x, y) in ca.zip(cb) {
        for i in 0..4 {
            acc[i] += x[i] * y[i];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + rest
}

/// The largest α ≤ 1 keeping x + αΔx ≥ 0, from 1/x: α = 1 / max(1, maxᵢ −Δxᵢ/xᵢ).
#[inline(always)]
pub fn step_to_boundary(inverse_x: &[f64], dx: &[f64]) -> f64 {
    let mut m = [1.0f64; 4];
    let (ci, cd) = (inverse_x.chunks_exact(4), dx.chunks_exact(4));
    let rest = ci
        .remainder()
        .iter()
        .zip(cd.remainder())
        .fold(1.0f64, |a, (i, d)| a.max(-d * i));
    for (i, d) in ci.zip(cd) {
        for j in 0..4 {
            m[j] = m[j].max(-d[j] * i[j]);
        }
    }
    1.0 / m[0].max(m[1]).max(m[2].max(m[3])).max(rest)
}

/// The smallest and the largest entry (+∞ and 0 for none; NaNs passed over), four at a time: one
/// running minimum and maximum over hundreds of rows was a chain of dependent comparisons, a
/// twentieth of an iteration's time.
pub fn spread(v: &[f64]) -> (f64, f64) {
    let (mut lo, mut hi) = ([f64::INFINITY; 4], [0.0f64; 4]);
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for j in 0..4 {
            lo[j] = if c[j] < lo[j] { c[j] } else { lo[j] };
            hi[j] = if c[j] > hi[j] { c[j] } else { hi[j] };
        }
    }
    for x in rest {
        lo[0] = if *x < lo[0] { *x } else { lo[0] };
        hi[0] = if *x > hi[0] { *x } else { hi[0] };
    }
    (
        lo[0].min(lo[1]).min(lo[2].min(lo[3])),
        hi[0].max(hi[1]).max(hi[2].max(hi[3])),
    )
}

/// The stage where the twisted recursion's two chains meet: the forward one (S_k) runs over the
/// stages before it, the backward one (T_k) over those after it.
pub fn middle(n: usize) -> usize {
    n / 2
}

/// S ← S − D P D on the lower triangle (D diagonal, P symmetric): one Schur complement step.
#[inline(always)]
pub fn schur_subtract(block: &mut StageMatrix, previous: &StageMatrix, d: &StageVector) {
    let (entries, previous) = (block.as_mut_slice(), previous.as_slice());
    for j in 0..STAGE {
        let dj = d[j];
        for i in j..STAGE {
            entries[j * STAGE + i] -= d[i] * previous[j * STAGE + i] * dj;
        }
    }
}

/// Solves M Δz = rhs with the twisted factors, into `dz` (overwriting `rhs`): y_k = r_k −
/// D_k S_{k−1}⁻¹ y_{k−1} up to the middle stage p and y_k = r_k − D_{k+1} T_{k+1}⁻¹ y_{k+1}
/// down to it (the two in turn), y_p from both sides, Δz_p = Z_p⁻¹ y_p; then outwards
/// Δz_k = S_k⁻¹ (y_k − D_{k+1} Δz_{k+1}) before p and Δz_k = T_k⁻¹ (y_k − D_k Δz_{k−1}) after.
#[inline(always)]
pub fn back_substitute(
    inverses: &[StageMatrix],
    off_diagonal: &[StageVector],
    rhs: &mut [StageVector],
    dz: &mut [StageVector],
) {
    let n = inverses.len();
    if n == 0 {
        return;
    }
    let p = middle(n);
    let (before, after) = (p, n - 1 - p);
    for step in 1..before.max(after) {
        if step < before {
            let k = step;
            let carried = off_diagonal[k].component_mul(&(inverses[k - 1] * rhs[k - 1]));
            rhs[k] -= carried;
        }
        if step < after {
            let k = n - 1 - step;
            let carried = off_diagonal[k + 1].component_mul(&(inverses[k + 1] * rhs[k + 1]));
            rhs[k] -= carried;
        }
    }
    let mut y = rhs[p];
    if p > 0 {
        y -= off_diagonal[p].component_mul(&(inverses[p - 1] * rhs[p - 1]));
    }
    if p + 1 < n {
        y -= off_diagonal[p + 1].component_mul(&(inverses[p + 1] * rhs[p + 1]));
    }
    dz[p] = inverses[p] * y;
    for step in 1..=before.max(after) {
        if step <= before {
            let k = p - step;
            dz[k] = inverses[k] * (rhs[k] - off_diagonal[k + 1].component_mul(&dz[k + 1]));
        }
        if step <= after {
            let k = p + step;
            dz[k] = inverses[k] * (rhs[k] - off_diagonal[k].component_mul(&dz[k - 1]));
        }
    }
}

/// The inverse of a symmetric positive definite stage block (its lower triangle is read),
/// through its LDLᵀ factors (L unit lower triangular): S⁻¹ = L⁻ᵀD⁻¹L⁻¹; `None` when S is not
/// positive definite. Written out for the fixed 7 × 7 size rather than taken from nalgebra's
/// `Cholesky`, whose generic triangular solves were 40 % of the solver's time here (perf, `bench
/// mpc`); with the inverse every solve of the recursion is a 7 × 7 product, and the Schur
/// complement's D S⁻¹ D needs it anyway. LDLᵀ rather than Cholesky: the recursion from stage
/// to stage waits on each block's factors, and LDLᵀ's chain of dependent operations has one
/// reciprocal per column where Cholesky's has a square root and a division per entry.
#[inline(always)]
pub fn spd_inverse(s: &StageMatrix) -> Option<StageMatrix> {
    // l[i][j] = L_ij and ld[i][j] = L_ij d_j (i > j).
    let mut l = [[0.0f64; STAGE]; STAGE];
    let mut ld = [[0.0f64; STAGE]; STAGE];
    let mut inverse_d = [0.0f64; STAGE];
    for j in 0..STAGE {
        let entry = s[(j, j)];
        let mut d = entry;
        for k in 0..j {
            d -= l[j][k] * ld[j][k];
        }
        if !d.is_finite() || entry.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        // Dynamic regularisation (as QDLDL's and clarabel's): a pivot lost to cancellation,
        // when W spans many orders of magnitude in the last iterations, is replaced by a small
        // one instead of failing the solve; the direction is then slightly inexact, which the
        // exact residuals of the next iteration correct.
        if d <= PIVOT_TOLERANCE * entry {
            d = DYNAMIC_REGULARISATION * entry;
        }
        let inverse = 1.0 / d;
        inverse_d[j] = inverse;
        for i in j + 1..STAGE {
            let mut v = s[(i, j)];
            for k in 0..j {
                v -= l[i][k] * ld[j][k];
            }
            ld[i][j] = v;
            l[i][j] = v * inverse;
        }
    }
    // X = L⁻¹, unit lower triangular: X_ij = −Σ_{j ≤ p < i} L_ip X_pj.
    let mut x = [[0.0f64; STAGE]; STAGE];
    for (j, row) in x.iter_mut().enumerate() {
        row[j] = 1.0;
    }
    for (i, l_i) in l.iter().enumerate().skip(1) {
        let (above, rest) = x.split_at_mut(i);
        for (j, entry) in rest[0].iter_mut().enumerate().take(i) {
            let mut v = 0.0;
            for (p, row) in above.iter().enumerate().skip(j) {
                v -= l_i[p] * row[j];
            }
            *entry = v;
        }
    }
    // S⁻¹ = XᵀD⁻¹X: entry (i, j) = Σ_{p ≥ max(i, j)} X_pi X_pj / d_p.
    let mut out = StageMatrix::zeros();
    for j in 0..STAGE {
        for i in 0..=j {
            let mut v = 0.0;
            for p in j..STAGE {
                v += x[p][i] * x[p][j] * inverse_d[p];
            }
            out[(i, j)] = v;
            out[(j, i)] = v;
        }
    }
    Some(out)
}

/// out = G z.
#[inline(always)]
pub fn mul_g(qp: &StagedQp, z: &[StageVector], out: &mut [f64]) {
    let (stage_out, rest) = out.split_at_mut(qp.stage_rows.len());
    let (slack_out, interval_out) = rest.split_at_mut(qp.horizon());
    for (o, row) in stage_out.iter_mut().zip(&qp.stage_rows) {
        *o = row.a.dot(&z[row.stage]);
    }
    for (o, z) in slack_out.iter_mut().zip(z) {
        *o = -z[SLACK];
    }
    for (o, interval) in interval_out.chunks_exact_mut(2).zip(&qp.intervals) {
        let (k, i) = (interval.stage, interval.coordinate);
        let v = if interval.couples() {
            z[k][i] - z[k - 1][i]
        } else {
            z[k][i]
        };
        o[0] = v;
        o[1] = -v;
    }
}

/// out += Gᵀ v (`row_start`: the stage rows' ranges).
#[inline(always)]
pub fn mul_gt_add(qp: &StagedQp, row_start: &[usize], v: &[f64], out: &mut [StageVector]) {
    let (stage_v, rest) = v.split_at(qp.stage_rows.len());
    let (slack_v, interval_v) = rest.split_at(qp.horizon());
    for (k, (out, slack)) in out.iter_mut().zip(slack_v).enumerate() {
        // Summed in a local, not into `out[k]` row after row: each row's update would wait on
        // the one before through memory.
        let rows = row_start[k]..row_start[k + 1];
        let mut sum = *out;
        for (row, v) in qp.stage_rows[rows.clone()].iter().zip(&stage_v[rows]) {
            sum += row.a * *v;
        }
        sum[SLACK] -= slack;
        *out = sum;
    }
    for (interval, v) in qp.intervals.iter().zip(interval_v.chunks_exact(2)) {
        let (k, i, t) = (interval.stage, interval.coordinate, v[0] - v[1]);
        out[k][i] += t;
        if interval.couples() {
            out[k - 1][i] -= t;
        }
    }
}
