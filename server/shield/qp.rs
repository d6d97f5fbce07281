//! A dense, allocation-free QP solver for the shield's small problems: the dual active-set
//! method of Goldfarb & Idnani (1983, "A numerically stable dual method for solving strictly
//! convex quadratic programs", Math. Programming 27).
//!
//! ```text
//! minimise ½ xᵀ W x + cᵀ x   over x ∈ ℝᴺ,   s.t.  aᵢᵀ x ≥ bᵢ  for every row i
//! ```
//!
//! with W symmetric positive definite. Why not clarabel, which the MPC uses: the shield runs at
//! every state packet of the arm (2 ms), on six or seven variables and a handful of active rows.
//! An interior-point method pays its set-up (sparse factorisation, cones) on every call, about
//! 60 µs here; the dual method starts from the unconstrained minimum (u_nom itself, for the
//! shield), adds only the rows that are violated, and typically ends after one to three
//! rank-one updates of an N×N factor: a few µs, with fixed-size matrices on the stack.
//!
//! The method keeps J = L⁻ᵀ Q and the upper-triangular R of the QR factorisation of L⁻¹ N
//! (N: the active rows' normals, L: W's Cholesky factor), so that a row enters or leaves with
//! Givens rotations only. It detects infeasibility (a violated row no step can satisfy) rather
//! than returning a point that breaks a row.

use nalgebra::{SMatrix, SVector};

/// One inequality row: `normal · x ≥ bound`.
pub type Row<const N: usize> = (SVector<f64, N>, f64);

/// Why the QP has no solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum QpFailure {
    #[error("the quadratic term is not positive definite")]
    NotConvex,
    #[error("the constraints are infeasible (row {row} cannot be met with the active ones)")]
    Infeasible { row: usize },
    #[error("no convergence within {0} active-set changes")]
    IterationLimit(usize),
    #[error("a constraint or the linear term is not finite")]
    NotFinite,
}

/// A row counts as violated below this (in the row's units; the shield's are m/s and rad/s).
const FEASIBILITY_TOLERANCE: f64 = 1e-10;
/// Below this a step direction is taken as zero (the row is dependent on the active ones).
const DIRECTION_TOLERANCE: f64 = 1e-14;

/// W's factors, computed once for every QP with the same quadratic term (the shield's exact and
/// relaxed attempts share theirs): the Cholesky factor, and J₀ = L⁻ᵀ the method starts from.
#[derive(Debug, Clone)]
pub struct Factor<const N: usize> {
    cholesky: nalgebra::Cholesky<f64, nalgebra::Const<N>>,
    l_inverse_t: SMatrix<f64, N, N>,
}

impl<const N: usize> Factor<N> {
    pub fn new(w: &SMatrix<f64, N, N>) -> Result<Self, QpFailure> {
        let cholesky = w.cholesky().ok_or(QpFailure::NotConvex)?;
        let l_inverse = cholesky
            .l()
            .solve_lower_triangular(&SMatrix::<f64, N, N>::identity())
            .ok_or(QpFailure::NotConvex)?;
        Ok(Self {
            cholesky,
            l_inverse_t: l_inverse.transpose(),
        })
    }
}

/// Solves the QP; `rows` may be in any order and contain rows that never bind.
pub fn solve<const N: usize>(
    w: &SMatrix<f64, N, N>,
    c: &SVector<f64, N>,
    rows: &[Row<N>],
) -> Result<SVector<f64, N>, QpFailure> {
    solve_factored(&Factor::new(w)?, c, rows)
}

/// [`solve`] with W's factors computed beforehand.
pub fn solve_factored<const N: usize>(
    factor: &Factor<N>,
    c: &SVector<f64, N>,
    rows: &[Row<N>],
) -> Result<SVector<f64, N>, QpFailure> {
    if !c.iter().all(|v| v.is_finite())
        || !rows
            .iter()
            .all(|(a, b)| b.is_finite() && a.iter().all(|v| v.is_finite()))
    {
        return Err(QpFailure::NotFinite);
    }
    let mut state = State {
        j: factor.l_inverse_t,
        r: SMatrix::zeros(),
        active: [0; N],
        multipliers: [0.0; N],
        q: 0,
    };
    let mut x = -factor.cholesky.solve(c);
    let limit = 10 * (N + rows.len());
    let mut changes = 0;
    loop {
        // Step 1: the most violated row (scaled by its normal's length, so that rows in
        // different units compete fairly); none: x is optimal.
        // A row met (a·x ≥ b) is passed over before its normal's length is taken: with
        // hundreds of rows, most far from binding, the square roots were most of the scan.
        let mut most_violated: Option<(usize, f64)> = None;
        for (i, (a, b)) in rows.iter().enumerate() {
            let excess = a.dot(&x) - b;
            if excess >= 0.0 {
                continue;
            }
            let scaled = excess / a.norm().max(f64::MIN_POSITIVE);
            if scaled < -FEASIBILITY_TOLERANCE
                && most_violated.is_none_or(|(_, s)| scaled < s)
                && !state.active[..state.q].contains(&i)
            {
                most_violated = Some((i, scaled));
            }
        }
        let Some((p, _)) = most_violated else {
            return Ok(x);
        };
        let (normal, bound) = &rows[p];
        // Step 2: move towards meeting row p, dropping active rows whose multipliers would
        // turn negative on the way, until it is met and joins the active set.
        let mut multiplier_p = 0.0;
        loop {
            changes += 1;
            if changes > limit {
                return Err(QpFailure::IterationLimit(limit));
            }
            let d = state.j.tr_mul(normal);
            // Primal direction: d's part outside the active rows' span, mapped back.
            let mut z = SVector::<f64, N>::zeros();
            for i in state.q..N {
                z += state.j.column(i) * d[i];
            }
            // Dual direction: R r = d over the active rows (back-substitution).
            let mut r = [0.0; N];
            for i in (0..state.q).rev() {
                let tail: f64 = (i + 1..state.q).map(|k| state.r[(i, k)] * r[k]).sum();
                r[i] = (d[i] - tail) / state.r[(i, i)];
            }
            // Partial step: the largest before an active multiplier reaches zero.
            let (mut partial, mut leaving) = (f64::INFINITY, None);
            for (k, rk) in r.iter().enumerate().take(state.q) {
                if *rk > DIRECTION_TOLERANCE {
                    let t = state.multipliers[k] / rk;
                    if t < partial {
                        partial = t;
                        leaving = Some(k);
                    }
                }
            }
            // Full step: the one that meets row p.
            let curvature = z.dot(normal);
            let full = if curvature > DIRECTION_TOLERANCE * normal.norm_squared() {
                (bound - normal.dot(&x)) / curvature
            } else {
                f64::INFINITY
            };
            let step = partial.min(full);
            if !step.is_finite() {
                return Err(QpFailure::Infeasible { row: p });
            }
            for (multiplier, rk) in state.multipliers.iter_mut().zip(&r).take(state.q) {
                *multiplier -= step * rk;
            }
            multiplier_p += step;
            if full.is_finite() {
                x += z * step;
            }
            if full <= partial {
                state.add(p, multiplier_p, d);
                break;
            }
            if let Some(k) = leaving {
                state.drop(k);
            }
        }
    }
}

/// The active set and the factors that carry it.
struct State<const N: usize> {
    /// L⁻ᵀ Q: its first `q` columns span the active rows' normals (in W's metric).
    j: SMatrix<f64, N, N>,
    /// Upper-triangular `q × q` block: Jᵀ N over the active rows.
    r: SMatrix<f64, N, N>,
    active: [usize; N],
    multipliers: [f64; N],
    q: usize,
}

impl<const N: usize> State<N> {
    /// Row `p` joins the active set with multiplier `multiplier`; `d = Jᵀ a_p`.
    fn add(&mut self, p: usize, multiplier: f64, mut d: SVector<f64, N>) {
        let q = self.q;
        // Rotate d's tail into its q-th entry; the same rotations on J's columns.
        for i in (q + 1..N).rev() {
            let Some((cos, sin, norm)) = givens(d[i - 1], d[i]) else {
                continue;
            };
            d[i - 1] = norm;
            d[i] = 0.0;
            rotate_columns(&mut self.j, i - 1, i, cos, sin);
        }
        for i in 0..=q {
            self.r[(i, q)] = d[i];
        }
        self.active[q] = p;
        self.multipliers[q] = multiplier;
        self.q += 1;
    }

    /// The `k`-th active row leaves; R is made triangular again with rotations of its rows
    /// (and of J's columns).
    fn drop(&mut self, k: usize) {
        let q = self.q;
        for col in k..q - 1 {
            for row in 0..N {
                self.r[(row, col)] = self.r[(row, col + 1)];
            }
            self.active[col] = self.active[col + 1];
            self.multipliers[col] = self.multipliers[col + 1];
        }
        for row in 0..N {
            self.r[(row, q - 1)] = 0.0;
        }
        self.q -= 1;
        for i in k..self.q {
            let Some((cos, sin, norm)) = givens(self.r[(i, i)], self.r[(i + 1, i)]) else {
                continue;
            };
            self.r[(i, i)] = norm;
            self.r[(i + 1, i)] = 0.0;
            for col in i + 1..self.q {
                let (a, b) = (self.r[(i, col)], self.r[(i + 1, col)]);
                self.r[(i, col)] = cos * a + sin * b;
                self.r[(i + 1, col)] = -sin * a + cos * b;
            }
            rotate_columns(&mut self.j, i, i + 1, cos, sin);
        }
    }
}

/// The rotation taking (a, b) to (‖(a, b)‖, 0); `None` when b is already zero.
fn givens(a: f64, b: f64) -> Option<(f64, f64, f64)> {
    if b == 0.0 {
        return None;
    }
    // Not `hypot`: its care for overflow cost a fifth of a solve, and the shield's entries are
    // far from overflowing (normals of m/rad and unit bounds).
    let norm = (a * a + b * b).sqrt();
    Some((a / norm, b / norm, norm))
}

fn rotate_columns<const N: usize>(m: &mut SMatrix<f64, N, N>, i: usize, k: usize, cos: f64, sin: f64) {
    for row in 0..N {
        let (a, b) = (m[(row, i)], m[(row, k)]);
        m[(row, i)] = cos * a + sin * b;
        m[(row, k)] = -sin * a + cos * b;
    }
}
