//! The shield's sphere–obstacle pairs, the barrier row of each (issue 43): what every call
//! computes for every cover sphere against every obstacle — the sphere's clearance h, whether the
//! pair is watched (a barrier row), whether the nominal command breaks its row — and the rows the
//! QP needs. With the fine cover and the scene limit of boxes that is 23 × 17 pairs per call at
//! the arm's command rate; computed a pair at a time, with each row's normal ∇h = nᵀ J_c, it took
//! 8.5 µs of the 10 µs a call may take.
//!
//! So the boxes are screened four at a time ([`LANES`], a structure of arrays; one AVX2 vector
//! of doubles where the CPU has it, detected at run time, the same operations in the same order
//! either way): each sphere meets a chunk of boxes in straight-line arithmetic with no branch
//! and no division. The direction to the box is kept unnormalised, w = s·n (s the distance
//! outside the box, 1 inside), and every test of the barrier's rule is multiplied through by s:
//! ‖∇h‖² = wᵀ(J Jᵀ)w / s², n·v = w·v / s. A row is only formed — by the exact distance of
//! [`crate::scene::box_distance_and_direction`], in scalar code — for the pairs that may bind
//! within the speed box the QP is confined to ([`SpeedBox`]); the others are redundant there (the
//! QP's answer is the same without them), which a bound on their least rate, −‖J u_c‖ −
//! ‖J‖_F ‖r‖ (u_c the box's centre, r its half-widths), shows without their normal.

use nalgebra::{Matrix3x6, Point3, Vector3};

use crate::robot::JointVector;
use crate::scene::{BoxObstacle, box_distance_and_direction};

/// Boxes per chunk: one AVX2 vector of doubles.
pub const LANES: usize = 4;

/// Below this distance (m) from the box's surface the outside direction is not defined and the
/// inside one (the nearest face's normal) is used, as in the reference distance.
const SURFACE: f64 = 1e-12;

/// The barrier's parameters a pair's row is made of (the shield's `[shield]` values, and the
/// moving boxes' lead); see the shield's module documentation for their meaning.
#[derive(Debug, Clone, Copy)]
pub struct RowRule {
    pub margin_m: f64,
    pub alpha: f64,
    pub activation_m: f64,
    /// How far ahead (s) a moving box's approach is met (extra clearance: speed × lead).
    pub lead_s: f64,
    /// A pair approached faster than this share of its allowed rate is watched (a row).
    pub approach_watch: f64,
    /// Below this ‖∇h‖ the joints cannot change the pair: it is no row and no clearance.
    pub min_gradient: f64,
}

/// One pair's verdict: whether the joints can change it (then its h counts towards the least
/// clearance) and whether it is a row, with the row's bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairRow {
    pub changeable: bool,
    pub watched: bool,
    /// −α (h − margin) + ‖v‖, margin = margin_m + ‖v‖ × lead: ∇h u ≥ bound.
    pub bound: f64,
}

impl RowRule {
    /// The row of a pair at clearance `h` whose normal has squared length `gradient_norm2`,
    /// approached at `approach` (the faster of the two commands' rates, nᵀ J u, at most) by an
    /// obstacle moving at `box_speed`. Branch-free, so that four pairs go through it at once.
    ///
    /// A moving box may come at the sphere at its full speed whichever way it moves now (one at
    /// the end of its path turns back, a hand changes direction): so its row takes no credit for
    /// a box moving away, asks for ∂h/∂t ≥ −‖v‖ beyond the arm's own rate, and keeps the way the
    /// box covers in the lead time as extra clearance. A pair is watched inside the activation
    /// distance, or once h may fall (the arm's motion and the box's together) faster than the
    /// watched share of the rate the barrier allows: an arm arriving fast is then constrained
    /// from the moment its approach reaches the allowed rate, whatever the distance.
    #[inline(always)]
    pub fn row(&self, h: f64, gradient_norm2: f64, approach: f64, box_speed: f64) -> PairRow {
        let changeable = gradient_norm2 >= self.min_gradient * self.min_gradient;
        let margin = self.margin_m + box_speed * self.lead_s;
        let allowed = -self.alpha * (h - margin);
        let approached = approach - box_speed < self.approach_watch * allowed;
        PairRow {
            changeable,
            watched: changeable & ((h < self.activation_m) | approached),
            bound: allowed + box_speed,
        }
    }
}

/// The boxes of one call, four to a chunk, each where its velocity has taken it since the scene
/// was observed. The last chunk is padded with boxes that no pair reads.
#[derive(Debug, Default)]
pub struct BoxLanes {
    chunks: Vec<BoxChunk>,
    count: usize,
}

#[derive(Debug, Clone, Copy, Default)]
struct BoxChunk {
    center: [[f64; LANES]; 3],
    half_extents: [[f64; LANES]; 3],
    velocity: [[f64; LANES]; 3],
    speed: [f64; LANES],
    /// 1.0 for a box in this lane, 0.0 for padding.
    present: [f64; LANES],
}

impl BoxLanes {
    /// `boxes` as observed `age` seconds ago, each moved on by its velocity since.
    pub fn fill(&mut self, boxes: &[BoxObstacle], age: f64) {
        self.count = boxes.len();
        self.chunks.clear();
        for group in boxes.chunks(LANES) {
            let mut chunk = BoxChunk::default();
            for (lane, b) in group.iter().enumerate() {
                let center = b.center + b.velocity * age;
                let half = b.half_extents();
                for axis in 0..3 {
                    chunk.center[axis][lane] = center[axis];
                    chunk.half_extents[axis][lane] = half[axis];
                    chunk.velocity[axis][lane] = b.velocity[axis];
                }
                chunk.speed[lane] = b.velocity.norm();
                chunk.present[lane] = 1.0;
            }
            self.chunks.push(chunk);
        }
    }

    /// How many boxes (not chunks).
    pub fn len(&self) -> usize {
        self.count
    }

    pub fn is_empty(&self) -> bool {
        self.count == 0
    }
}

/// One cover sphere at the current pose: what its pairs are made of.
#[derive(Debug, Clone, Copy)]
pub struct SphereNow {
    pub center: Point3<f64>,
    pub radius: f64,
    /// The centre's point Jacobian.
    pub jacobian: Matrix3x6<f64>,
    /// The centre's velocity under the nominal and under the last command (J u).
    pub moved_nominal: Vector3<f64>,
    pub moved_last: Vector3<f64>,
}

/// The joint speeds the QP may choose: lo ≤ u ≤ hi, as centre ± half-width. A barrier row that
/// every speed in the box meets is redundant — the QP's answer is the same without it — so it is
/// counted and checked against the nominal command, but not handed to the solver: at a call the
/// box is the reach of one acceleration-limited step, a few hundredths of a rad/s wide, and all but
/// the rows near binding drop out.
#[derive(Debug, Clone, Copy)]
pub struct SpeedBox {
    pub center: JointVector,
    pub half_width: JointVector,
}

impl SpeedBox {
    /// The box of `bounds` (lo, hi per joint); `None` when one is empty.
    pub fn new(bounds: &[(f64, f64); 6]) -> Option<Self> {
        if bounds.iter().any(|(lo, hi)| lo > hi) {
            return None;
        }
        Some(Self {
            center: JointVector::from_fn(|j, _| 0.5 * (bounds[j].0 + bounds[j].1)),
            half_width: JointVector::from_fn(|j, _| 0.5 * (bounds[j].1 - bounds[j].0)),
        })
    }
}

impl SpeedBox {
    /// The least of `normal`·u over the box: at its centre, less each joint's reach.
    pub fn least(&self, normal: &JointVector) -> f64 {
        normal.dot(&self.center) - normal.abs().dot(&self.half_width)
    }
}

/// A row is redundant once the least of ∇h·u over the speed box exceeds its bound by this share
/// (of 1 + |bound|): far above the rounding of the sum, far below any clearance that matters.
const REDUNDANT: f64 = 1e-9;

#[inline(always)]
fn redundant(least: f64, bound: f64) -> bool {
    least > bound + REDUNDANT * (1.0 + bound.abs())
}

/// `sphere`'s pair with the table, the plane z = `height` (n = z, ∇h = J's third row): the same
/// row as a box's, computed alone; the row when the QP needs it.
pub fn table_pair(
    height: f64,
    sphere: &SphereNow,
    rule: &RowRule,
    speeds: Option<&SpeedBox>,
) -> (PairsSummary, Option<(JointVector, f64)>) {
    let h = sphere.center.z - height - sphere.radius;
    let gradient: JointVector = sphere.jacobian.row(2).transpose();
    let approach = sphere.moved_nominal.z.min(sphere.moved_last.z);
    let row = rule.row(h, gradient.norm_squared(), approach, 0.0);
    let summary = PairsSummary {
        min_h: if row.changeable { h } else { f64::INFINITY },
        watched: usize::from(row.watched),
        nominal_breaks: row.watched && sphere.moved_nominal.z < row.bound,
    };
    let kept = speeds
        .filter(|_| row.watched)
        .is_some_and(|b| !redundant(b.least(&gradient), row.bound));
    (summary, kept.then_some((gradient, row.bound)))
}

impl PairsSummary {
    /// Nothing yet: no pair.
    pub const NONE: Self = Self {
        min_h: f64::INFINITY,
        watched: 0,
        nominal_breaks: false,
    };

    /// Both together.
    pub fn and(self, other: Self) -> Self {
        Self {
            min_h: self.min_h.min(other.min_h),
            watched: self.watched + other.watched,
            nominal_breaks: self.nominal_breaks | other.nominal_breaks,
        }
    }
}

/// What one sphere's pairs with every box add up to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairsSummary {
    /// The least h over the pairs the joints can change (+∞ with none).
    pub min_h: f64,
    /// Pairs watched (barrier rows, kept or redundant).
    pub watched: usize,
    /// Some watched row's bound is above what the nominal command gives it (∇h·u_nom < bound).
    pub nominal_breaks: bool,
}

/// One call's screen: its boxes, the barrier's rule, and the speed box the QP is confined to
/// (`None`: no row is asked for, the least clearance alone).
#[derive(Debug, Clone, Copy)]
pub struct Screen<'a> {
    pub boxes: &'a BoxLanes,
    pub rule: &'a RowRule,
    pub speeds: Option<&'a SpeedBox>,
}

impl Screen<'_> {
    /// `sphere`'s pairs with every box, a chunk of [`LANES`] at a time; the indices of the boxes
    /// whose rows may bind within the speed box go to `candidates` (for [`box_row`]).
    pub fn sphere(&self, sphere: &SphereNow, candidates: &mut Vec<usize>) -> PairsSummary {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            return unsafe { self.sphere_avx2(sphere, candidates) };
        }
        self.sphere_portable(sphere, candidates)
    }

    /// [`Screen::sphere_portable`] compiled for AVX2: the same operations in the same order.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sphere_avx2(&self, sphere: &SphereNow, candidates: &mut Vec<usize>) -> PairsSummary {
        self.sphere_portable(sphere, candidates)
    }

    /// The screen, without run-time dispatch (also what the dispatch's test compares against).
    #[inline(always)]
    pub fn sphere_portable(&self, sphere: &SphereNow, candidates: &mut Vec<usize>) -> PairsSummary {
        let Self { boxes, rule, speeds } = *self;
        candidates.clear();
        let c = [sphere.center.x, sphere.center.y, sphere.center.z];
        let j = &sphere.jacobian;
        let m = j * j.transpose();
        // The least rate any speed in the box can give a row, whatever its direction: rows whose
        // bound is below it are redundant. No box: no row is a candidate.
        // (n·J u ≥ −‖J u_c‖ − ‖J (u − u_c)‖ ≥ −‖J u_c‖ − ‖J‖_F ‖r‖ for a unit n, r the half-widths.)
        let least_rate = speeds.map_or(f64::INFINITY, |b| {
            -(j * b.center).norm() - j.norm() * b.half_width.norm()
        });
        let (v_nom, v_last) = (sphere.moved_nominal, sphere.moved_last);
        let min_gradient2 = rule.min_gradient * rule.min_gradient;
        let mut min_h = [f64::INFINITY; LANES];
        let (mut watched, mut breaks) = ([0.0; LANES], [0.0; LANES]);
        for (index, chunk) in boxes.chunks.iter().enumerate() {
            // Each step over all lanes at once (one vector operation each), with selects instead
            // of branches.
            let d = per_axis(|a| lanes(|l| c[a] - chunk.center[a][l]));
            let outside = per_axis(|a| lanes(|l| d[a][l].abs() - chunk.half_extents[a][l]));
            let sign = per_axis(|a| lanes(|l| if d[a][l] >= 0.0 { 1.0 } else { -1.0 }));
            // Outside: the offset from the nearest point, axis by axis (|w| = s, the distance).
            let offset = per_axis(|a| lanes(|l| sign[a][l] * outside[a][l].max(0.0)));
            let distance = lanes(|l| {
                (offset[0][l] * offset[0][l] + offset[1][l] * offset[1][l] + offset[2][l] * offset[2][l]).sqrt()
            });
            // Inside (or on the surface): out through the nearest face, the first axis of the
            // deepest (as `imax` picks it); s = 1.
            let deepest = lanes(|l| outside[0][l].max(outside[1][l]).max(outside[2][l]));
            // Masks as 1.0 / 0.0 (and: a product, or: a maximum), so that every step stays a vector
            // operation.
            let is_outside = lanes(|l| flag((deepest[l] > 0.0) & (distance[l] > SURFACE)));
            let x_face = lanes(|l| flag((outside[0][l] >= outside[1][l]) & (outside[0][l] >= outside[2][l])));
            let y_face = lanes(|l| (1.0 - x_face[l]) * flag(outside[1][l] >= outside[2][l]));
            let face = [x_face, y_face, lanes(|l| (1.0 - x_face[l]) * (1.0 - y_face[l]))];
            let w = per_axis(|a| {
                lanes(|l| {
                    if is_outside[l] > 0.0 {
                        offset[a][l]
                    } else {
                        face[a][l] * sign[a][l]
                    }
                })
            });
            let scale = lanes(|l| if is_outside[l] > 0.0 { distance[l] } else { 1.0 });
            let h = lanes(|l| if is_outside[l] > 0.0 { distance[l] } else { deepest[l] } - sphere.radius);
            // s²‖∇h‖² = wᵀ (J Jᵀ) w.
            let gradient2 = lanes(|l| {
                let (x, y, z) = (w[0][l], w[1][l], w[2][l]);
                x * (m[(0, 0)] * x + m[(0, 1)] * y + m[(0, 2)] * z)
                    + y * (m[(1, 0)] * x + m[(1, 1)] * y + m[(1, 2)] * z)
                    + z * (m[(2, 0)] * x + m[(2, 1)] * y + m[(2, 2)] * z)
            });
            let rate = |v: &Vector3<f64>| lanes(|l| w[0][l] * v.x + w[1][l] * v.y + w[2][l] * v.z);
            let (nominal, last) = (rate(&v_nom), rate(&v_last));
            // [`RowRule::row`], every rate and gradient multiplied by s.
            let speed = &chunk.speed;
            let changeable = lanes(|l| chunk.present[l] * flag(gradient2[l] >= min_gradient2 * scale[l] * scale[l]));
            let allowed = lanes(|l| -rule.alpha * (h[l] - (rule.margin_m + speed[l] * rule.lead_s)));
            let bound = lanes(|l| allowed[l] + speed[l]);
            let slowest = lanes(|l| if nominal[l] < last[l] { nominal[l] } else { last[l] });
            let approached = lanes(|l| flag(slowest[l] < scale[l] * (speed[l] + rule.approach_watch * allowed[l])));
            let near = lanes(|l| flag(h[l] < rule.activation_m));
            let watched_here = lanes(|l| changeable[l] * near[l].max(approached[l]));
            min_h = lanes(|l| {
                let here = if changeable[l] > 0.0 { h[l] } else { f64::INFINITY };
                if here < min_h[l] { here } else { min_h[l] }
            });
            watched = lanes(|l| watched[l] + watched_here[l]);
            breaks = lanes(|l| breaks[l] + watched_here[l] * flag(nominal[l] < scale[l] * bound[l]));
            let candidate = lanes(|l| watched_here[l] * flag(!redundant(least_rate, bound[l])));
            for (l, candidate) in candidate.iter().enumerate() {
                if *candidate > 0.0 {
                    candidates.push(index * LANES + l);
                }
            }
        }
        PairsSummary {
            min_h: min_h.iter().copied().fold(f64::INFINITY, f64::min),
            watched: watched.iter().sum::<f64>() as usize,
            nominal_breaks: breaks.iter().any(|b| *b > 0.0),
        }
    }
}

/// The barrier row of `sphere` and box `index` of `boxes` (a candidate of [`Screen::sphere`]), by
/// the exact distance, and whether the box comes at the sphere now (n · v > 0); `None` when the
/// row is not watched or is redundant within `speeds`.
pub fn box_row(
    boxes: &BoxLanes,
    index: usize,
    sphere: &SphereNow,
    rule: &RowRule,
    speeds: &SpeedBox,
) -> Option<((JointVector, f64), bool)> {
    let (chunk, lane) = (&boxes.chunks[index / LANES], index % LANES);
    let at = |v: &[[f64; LANES]; 3]| Vector3::new(v[0][lane], v[1][lane], v[2][lane]);
    let (center, half_extents, velocity) = (at(&chunk.center), at(&chunk.half_extents), at(&chunk.velocity));
    let (distance, n) = box_distance_and_direction(&center.into(), &half_extents, &sphere.center);
    let h = distance - sphere.radius;
    let gradient = sphere.jacobian.tr_mul(&n);
    let approach = n.dot(&sphere.moved_nominal).min(n.dot(&sphere.moved_last));
    let row = rule.row(h, gradient.norm_squared(), approach, chunk.speed[lane]);
    (row.watched && !redundant(speeds.least(&gradient), row.bound))
        .then_some(((gradient, row.bound), n.dot(&velocity) > 0.0))
}

/// One value per lane.
type Lanes = [f64; LANES];

#[inline(always)]
fn lanes(f: impl Fn(usize) -> f64) -> Lanes {
    let mut out = [0.0; LANES];
    for (lane, value) in out.iter_mut().enumerate() {
        *value = f(lane);
    }
    out
}

/// 1.0 for true, 0.0 for false.
#[inline(always)]
fn flag(value: bool) -> f64 {
    if value { 1.0 } else { 0.0 }
}

#[inline(always)]
fn per_axis(f: impl Fn(usize) -> Lanes) -> [Lanes; 3] {
    [f(0), f(1), f(2)]
}
