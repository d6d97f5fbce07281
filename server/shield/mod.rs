//! The safety shield (issue 19): a model-based filter between any controller's joint-speed
//! command u_nom and the link, so that safety no longer depends on the controller (a policy
//! trained in one scene, a baseline that ignores obstacles). Each call solves the control
//! barrier function QP of OSCBF (Morton & Pavone 2025) over the six joint speeds u:
//!
//! ```text
//! minimise   ½ (u − u_nom)ᵀ W (u − u_nom),   W = I + β JᵀJ        (J: the tool's Jacobian)
//! s.t.       ∇h_i(q) · u ≥ −α (h_i(q) − margin)   for every (cover sphere, obstacle) pair i
//!                                                 with h_i < activation
//!            u_j ≥ −α_q (q_j − q_lo,j),  u_j ≤ α_q (q_hi,j − q_j)   (position limits as barriers)
//!            |u_j| ≤ v_max,j,  |u_j − u_prev,j| ≤ a_max,j Δt           (speed and acceleration)
//! ```
//!
//! h_i is the exact distance from sphere i (its centre c, radius r) to the table plane or an
//! axis-aligned box, minus r; ∇h_i = n_iᵀ J_c with n_i the unit direction from the obstacle's
//! nearest point to c and J_c the centre's point Jacobian. A box that moves at velocity v changes
//! h by itself, by −n_i · v now, but by as much as −‖v‖ once it turns (a box at the end of its
//! path, a hand); so its row asks for the worst, ∇h_i · u ≥ −α (h_i − margin_i) + ‖v‖, with
//! margin_i grown by the way the box covers in a lead time (the arm gives way to a box that could
//! come at it, and never trails one closely); between the scene's updates (once a control period)
//! each box is where its velocity takes it. β makes a correction that changes the
//! tool's velocity cost more than one in the null space, so the tool stays on the operator's path
//! as long as the arm can keep it there, and the arm slides along an obstacle instead of stopping.
//!
//! Transparent in free space: with no pair inside the activation distance and no joint near a
//! limit, the command passes unchanged; so does one that already meets every constraint (it is
//! the QP's solution), without solving. Always defined: when the barrier cannot be met within the
//! acceleration limits, one slack on all barrier rows (paid for far above any correction) makes
//! the command the hardest braking the joints can do, still within every bound the link's limiter
//! enforces; when even that fails the shield commands a stop — never u_nom.
//!
//! At the arm's command rate every pair is computed every call, hundreds of them in a crowded
//! scene ([`pairs`]: four boxes at a time); the QP is handed only the rows that may bind within
//! the call's speed box (one acceleration-limited step from the last command, within the speed
//! limits), the others being met by every speed it may choose — the same answer from a few rows.

pub mod guard;
pub mod pairs;
pub mod qp;

use std::sync::Arc;

use nalgebra::{Matrix6, Point3, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::checks::{OutOfRange, within};
use crate::robot::{Arm, ArmPose, DOF, JointVector, SphereCover};
use crate::scene::Scene;

use pairs::{BoxLanes, PairsSummary, RowRule, Screen, SpeedBox, SphereNow};
use qp::Row;

/// Which spheres stand for the arm in the shield's barriers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShieldCover {
    /// The finer shipped cover (`urdf/ur5-spheres-fine.toml`, 23 spheres): tighter around the
    /// arm than the paper's 7, so the arm is held back less, for well under 1 µs more per call.
    #[default]
    Fine,
    /// The loop's own cover (`--cover`): for a robot the shipped covers do not fit.
    Setup,
}

/// The shield's parameters (`[shield]` in `urdf/params.toml`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShieldParams {
    /// The spheres it checks.
    #[serde(default)]
    pub cover: ShieldCover,
    /// Pairs closer than this (m) are constrained; farther ones cannot matter within a call.
    pub activation_m: f64,
    /// Clearance (m) the barrier keeps: h ≥ margin in steady state. Covers the servo's lag.
    pub margin_m: f64,
    /// α (1/s): how fast h may shrink towards the margin (ḣ ≥ −α (h − margin)).
    pub alpha: f64,
    /// α_q (1/s) of the joint position barriers.
    pub joint_alpha: f64,
    /// Joints closer than this to a limit (rad) switch the shield on.
    pub joint_activation_rad: f64,
    /// β (s²/m²·…): the weight of the tool's velocity change in W = I + β JᵀJ.
    pub tool_weight: f64,
    /// The fastest any point of the arm (the tool, a cover sphere's centre) may go (m/s) under
    /// a command the shield changed (near an obstacle or a joint limit, or dodging). Absent
    /// (simulated arms): only the joint limits bound it. With `--robot` it is ISO 10218's
    /// reduced speed, [`ROBOT_EVASIVE_SPEED_M_S`], unless set: an obstacle that is not there (a
    /// box declared moving, or dragged at the arm in the console) must not make a real arm
    /// lunge, and a controller pushing the arm back at one must not license a fast dodge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evasive_speed_m_s: Option<f64>,
}

/// The evasive-speed cap on a real arm by default (m/s): ISO 10218-1's reduced speed.
pub const ROBOT_EVASIVE_SPEED_M_S: f64 = 0.25;

impl Default for ShieldParams {
    fn default() -> Self {
        Self {
            cover: ShieldCover::Fine,
            activation_m: 0.15,
            margin_m: 0.02,
            alpha: 4.0,
            joint_alpha: 4.0,
            joint_activation_rad: 0.3,
            tool_weight: 50.0,
            evasive_speed_m_s: None,
        }
    }
}

impl ShieldParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        within("shield.activation_m", self.activation_m, 0.01..=1.0)?;
        within("shield.margin_m", self.margin_m, 0.0..=self.activation_m)?;
        within("shield.alpha", self.alpha, 0.1..=1000.0)?;
        within("shield.joint_alpha", self.joint_alpha, 0.1..=1000.0)?;
        within("shield.joint_activation_rad", self.joint_activation_rad, 0.0..=1.0)?;
        within("shield.tool_weight", self.tool_weight, 0.0..=1e6)?;
        if let Some(speed) = self.evasive_speed_m_s {
            within("shield.evasive_speed_m_s", speed, 0.01..=10.0)?;
        }
        Ok(())
    }
}

/// What the shield did with one command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// Nothing near: the command passed unchanged.
    Free,
    /// Constraints were near, and the command met all of them: it passed unchanged (it is the
    /// QP's solution, without solving it).
    Checked,
    /// The QP ran; the command is its solution (possibly equal to u_nom).
    Filtered,
    /// A barrier could not be met within the acceleration limits (the arm came too fast at an
    /// obstacle or a joint limit): the command brakes as hard as the joints can, an obstacle
    /// barrier softened by the least slack, a joint's bounds closed on its hardest braking.
    Relaxed,
    /// No safe command was found: stop.
    Stopped,
}

/// One filtered command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shielded {
    pub u: JointVector,
    pub verdict: Verdict,
    /// Barrier rows in the QP (obstacle pairs and joint limits).
    pub constraints: usize,
    /// The smallest h over the pairs the joints can change (m); +∞ with none, NaN when the
    /// joint state was not a number.
    pub min_h: f64,
    /// The cover spheres whose barrier rows bind the command (one bit per sphere index).
    pub constraining: u64,
    /// The tool is held back: the nominal command would move it (faster than
    /// [`STALL_TOOL_SPEED`]) and the filtered one moves it at under [`STALL_SHARE`] of that
    /// speed — where no motion towards the reference is safe.
    pub held_back: bool,
}

/// Tool speed (m/s) below which a nominal command is not asking to go anywhere.
pub const STALL_TOOL_SPEED: f64 = 0.01;
/// A filtered command that keeps less than this share of the nominal tool speed holds the
/// tool back.
pub const STALL_SHARE: f64 = 0.1;

/// The price of the barrier's slack per m/s, far above any correction's, and a small quadratic
/// term on it: σ is non-zero only when the barrier cannot be met within the bounds. So far above
/// that the relaxed command is the least violating one whatever the nominal asks: at 1e4 a
/// nominal pushing hard into a crossing box bought millimetres per second of slack with its
/// ‖u − u_nom‖ (a residual policy's lane touched a moving box in 1 of 50 scenes).
const SLACK_PRICE: f64 = 1e8;
const SLACK_QUADRATIC: f64 = 1.0;

/// A pair (or a joint limit) farther than the activation distance is still constrained once it is
/// approached faster than this share of the rate its barrier allows, α (h − margin): half, so that
/// the row is in the QP well before it binds.
const APPROACH_WATCH: f64 = 0.5;

/// How far ahead (s) a moving box's approach is met: the barrier keeps the way it covers in this
/// time as extra clearance, so that the arm begins to move aside before the box is at the margin
/// (its joints need time to reach the box's speed).
const MOVING_LEAD_S: f64 = 0.3;

/// Below this ‖∇h‖ (m/rad) a pair cannot be changed by the joints at this configuration.
const MIN_GRADIENT: f64 = 1e-6;

/// The shield for one arm, cover and scene.
pub struct Shield {
    arm: Arc<Arm>,
    cover: Arc<SphereCover>,
    /// The obstacles as last observed, and the time since (s): each box is checked where its
    /// velocity has taken it.
    scene: Scene,
    scene_age_s: f64,
    params: ShieldParams,
    pose: ArmPose,
    /// The barrier rows of the last call, ∇h_i u ≥ −α(h_i − margin) (kept to reuse their
    /// memory), and the QP's rows.
    rows: Vec<Row<DOF>>,
    /// The cover sphere of each barrier row.
    row_spheres: Vec<usize>,
    /// Whether each barrier row is against a box coming at its sphere (see [`solve`]).
    row_closing: Vec<bool>,
    qp_rows: QpRows,
    /// The boxes of the last call, four to a chunk, and the boxes whose rows with one sphere
    /// may bind (kept to reuse their memory).
    boxes: BoxLanes,
    candidates: Vec<usize>,
}

impl Shield {
    pub fn new(arm: Arc<Arm>, cover: Arc<SphereCover>, scene: Arc<Scene>, params: ShieldParams) -> Self {
        let pose = arm.pose(&JointVector::zeros());
        Self {
            arm,
            cover,
            scene: scene.at(0.0),
            scene_age_s: 0.0,
            params,
            pose,
            rows: Vec::new(),
            row_spheres: Vec::new(),
            row_closing: Vec::new(),
            qp_rows: QpRows::default(),
            boxes: BoxLanes::default(),
            candidates: Vec::new(),
        }
    }

    /// The obstacles where they are now, each box with its velocity now ([`Scene::at`]).
    pub fn set_scene(&mut self, now: &Scene) {
        self.scene.clone_from(now);
        self.scene_age_s = 0.0;
    }

    /// `dt` seconds have passed since the last check: the boxes have moved on.
    pub fn age_scene(&mut self, dt: f64) {
        self.scene_age_s += dt;
    }

    /// Fills `self.rows` with the barrier rows at `q` the QP needs: (∇h, −α(h − margin)) for
    /// every pair that matters now — inside the activation distance, or approached (by the last
    /// command or the nominal one) faster than [`APPROACH_WATCH`] of the rate the barrier allows
    /// — less those every speed in `speeds` meets (redundant: the QP's answer is the same
    /// without them); with `speeds` `None`, none. The second kind of watched pair is why an arm
    /// arriving fast is not caught by a barrier it can no longer meet within its acceleration
    /// limits: its row binds from the moment the approach speed reaches the allowed rate,
    /// whatever the distance. Allocates nothing once the rows have grown to the scene's size.
    fn barriers(
        &mut self,
        q: &JointVector,
        u_nom: &JointVector,
        u_prev: &JointVector,
        speeds: Option<&SpeedBox>,
    ) -> PairsSummary {
        self.arm.pose_into(q, &mut self.pose);
        let p = self.params;
        let rule = RowRule {
            margin_m: p.margin_m,
            alpha: p.alpha,
            activation_m: p.activation_m,
            lead_s: MOVING_LEAD_S,
            approach_watch: APPROACH_WATCH,
            min_gradient: MIN_GRADIENT,
        };
        self.rows.clear();
        self.row_spheres.clear();
        self.row_closing.clear();
        self.boxes.fill(&self.scene.boxes, self.scene_age_s);
        let table = self.scene.table.map(|t| t.height);
        let mut summary = PairsSummary::NONE;
        for (index, sphere) in self.cover.spheres().iter().enumerate() {
            let center = self.pose.link(sphere.link) * sphere.center;
            let jacobian = self.arm.point_jacobian(&self.pose, sphere.link, &center);
            let now = SphereNow {
                center,
                radius: sphere.radius,
                jacobian,
                // The centre's velocity under either command: a pair's rate of approach is its
                // direction's component of it.
                moved_nominal: jacobian * u_nom,
                moved_last: jacobian * u_prev,
            };
            if let Some(height) = table {
                let (table_summary, row) = pairs::table_pair(height, &now, &rule, speeds);
                summary = summary.and(table_summary);
                if let Some(row) = row {
                    self.rows.push(row);
                    self.row_spheres.push(index);
                    self.row_closing.push(false);
                }
            }
            let screen = Screen {
                boxes: &self.boxes,
                rule: &rule,
                speeds,
            };
            summary = summary.and(screen.sphere(&now, &mut self.candidates));
            // Candidates only come with a speed box.
            if let Some(speeds) = speeds {
                for &candidate in &self.candidates {
                    if let Some((row, closing)) = pairs::box_row(&self.boxes, candidate, &now, &rule, speeds) {
                        self.rows.push(row);
                        self.row_spheres.push(index);
                        self.row_closing.push(closing);
                    }
                }
            }
        }
        summary
    }

    /// The spheres whose barrier rows `u` meets with equality (or breaks, when relaxed).
    fn binding(&self, u: &JointVector) -> u64 {
        self.rows
            .iter()
            .zip(&self.row_spheres)
            .filter(|((gradient, bound), _)| gradient.dot(u) - bound <= 1e-9 * (1.0 + bound.abs()))
            .fold(0, |mask, (_, &sphere)| mask | (1u64 << sphere.min(63)))
    }

    /// The barrier rows the last QP was solved with (those that may bind within its speed box).
    pub fn qp_rows(&self) -> usize {
        self.rows.len()
    }

    /// The smallest h at `q` over the pairs the joints can change (m): the clearance of the
    /// shield's own model, sphere to obstacle; +∞ with nothing near.
    pub fn min_clearance(&mut self, q: &JointVector) -> f64 {
        let rest = JointVector::zeros();
        self.barriers(q, &rest, &rest, None).min_h
    }

    /// Filters `u_nom` at joint positions `q`, the last command sent being `u_prev` and the next
    /// check `dt` seconds away.
    pub fn filter(&mut self, q: &JointVector, u_nom: &JointVector, u_prev: &JointVector, dt: f64) -> Shielded {
        // A state or command that is not a number meets no test (every comparison with a NaN is
        // false: no pair would be watched, no joint near a limit): it stops the arm instead.
        let finite = |v: &JointVector| v.iter().all(|x| x.is_finite());
        if !(finite(q) && finite(u_nom) && finite(u_prev) && dt.is_finite()) {
            return Shielded {
                u: JointVector::zeros(),
                verdict: Verdict::Stopped,
                constraints: 0,
                min_h: f64::NAN,
                constraining: 0,
                held_back: false,
            };
        }
        let (p, limits) = (self.params, self.arm.limits());
        // A joint matters near its limit, or when it approaches it faster than the watched
        // share of the rate its position barrier allows (as for the obstacle pairs).
        let near_limit = (0..DOF).any(|j| {
            let (below, above) = (q[j] - limits.lower[j], limits.upper[j] - q[j]);
            let fastest_down = -u_nom[j].min(u_prev[j]);
            let fastest_up = u_nom[j].max(u_prev[j]);
            below < p.joint_activation_rad
                || above < p.joint_activation_rad
                || fastest_down > APPROACH_WATCH * p.joint_alpha * below
                || fastest_up > APPROACH_WATCH * p.joint_alpha * above
        });
        // Bounds on each speed: the speed limit and the reach of one acceleration-limited
        // change from the last command, within which the position barrier cuts. A joint that
        // comes at its limit faster than the barrier allows, beyond what one change can undo,
        // brakes as hard as it can: its bounds close on the reachable speed nearest the barrier.
        let mut braking_hard = false;
        let bounded: [(f64, f64); DOF] = std::array::from_fn(|j| {
            let v = limits.velocity[j];
            let reach = limits.acceleration[j] * dt;
            let (reach_lo, reach_hi) = ((-v).max(u_prev[j] - reach), v.min(u_prev[j] + reach));
            let barrier_lo = -p.joint_alpha * (q[j] - limits.lower[j]);
            let barrier_hi = p.joint_alpha * (limits.upper[j] - q[j]);
            let (lo, hi) = (reach_lo.max(barrier_lo), reach_hi.min(barrier_hi));
            // An empty reach (a last command beyond the speed limit) contradicts itself: the
            // QP refuses it and the shield stops.
            if lo <= hi || reach_lo > reach_hi {
                return (lo, hi);
            }
            braking_hard = true;
            let nearest = if reach_lo > barrier_hi { reach_lo } else { reach_hi };
            (nearest, nearest)
        });
        let speeds = SpeedBox::new(&bounded);
        // With an empty speed box (contradictory bounds) the QP has no solution and the shield
        // stops: no row is needed.
        let pairs = self.barriers(q, u_nom, u_prev, speeds.as_ref());
        let min_h = pairs.min_h;
        let rows = &self.rows;
        if pairs.watched == 0 && !near_limit {
            return Shielded {
                u: *u_nom,
                verdict: Verdict::Free,
                constraints: 0,
                min_h,
                constraining: 0,
                held_back: false,
            };
        }
        let constraints = pairs.watched + 2 * DOF;
        let safe = !pairs.nominal_breaks && bounded.iter().zip(u_nom.iter()).all(|((lo, hi), u)| lo <= u && u <= hi);
        if safe {
            return Shielded {
                u: *u_nom,
                verdict: Verdict::Checked,
                constraints,
                min_h,
                constraining: 0,
                held_back: false,
            };
        }
        let tool = self.pose.link(self.arm.tool_link()).translation.vector;
        let jacobian = self
            .arm
            .point_jacobian(&self.pose, self.arm.tool_link(), &Point3::from(tool));
        let nominal_tool_speed = (jacobian * u_nom).norm();
        let held_back = |u: &JointVector| {
            nominal_tool_speed > STALL_TOOL_SPEED && (jacobian * u).norm() < STALL_SHARE * nominal_tool_speed
        };
        let weight = Matrix6::identity() + p.tool_weight * jacobian.transpose() * jacobian;
        if let Some((u, relaxed)) = solve(&weight, u_nom, rows, &self.row_closing, &bounded, &mut self.qp_rows) {
            let u = self.capped_evasion(u);
            return Shielded {
                u,
                verdict: if relaxed || braking_hard {
                    Verdict::Relaxed
                } else {
                    Verdict::Filtered
                },
                constraints,
                min_h,
                constraining: self.binding(&u),
                held_back: held_back(&u),
            };
        }
        Shielded {
            u: JointVector::zeros(),
            verdict: Verdict::Stopped,
            constraints,
            min_h,
            constraining: 0,
            held_back: held_back(&JointVector::zeros()),
        }
    }
}

impl Shield {
    /// The fastest any point of the arm goes under `u` (m/s): the tool and every cover sphere's
    /// centre, at the pose of the last [`Shield::filter`].
    fn fastest_point(&self, u: &JointVector) -> f64 {
        let tool_link = self.arm.tool_link();
        let tool = Point3::from(self.pose.link(tool_link).translation.vector);
        let points = self
            .cover
            .spheres()
            .iter()
            .map(|s| (s.link, self.pose.link(s.link) * s.center))
            .chain(std::iter::once((tool_link, tool)));
        points
            .map(|(link, point)| (self.arm.point_jacobian(&self.pose, link, &point) * u).norm())
            .fold(0.0, f64::max)
    }

    /// A command the shield changed, slowed down if need be so that no point of the arm goes
    /// faster than the evasive cap. Slowing a command down keeps it clear of every obstacle that
    /// stands still (each barrier row bounds ∇h·u from below by −α(h − margin) ≤ 0 outside the
    /// margin, which s·∇h·u meets for any 0 ≤ s ≤ 1); against a box coming at the arm it may
    /// not, which is the point: on a real arm a virtual box may not make the arm lunge. (Not
    /// the controller's speed either: a controller pushing the arm back into a crossing box
    /// would otherwise license the shield's fastest dodge.)
    fn capped_evasion(&self, u: JointVector) -> JointVector {
        let Some(cap) = self.params.evasive_speed_m_s else {
            return u;
        };
        let fastest = self.fastest_point(&u);
        if fastest > cap { u * (cap / fastest) } else { u }
    }
}

/// The QP over u in the dedicated solver's form: ½ uᵀWu − (W u_nom)ᵀu over the barrier rows
/// ∇h u ≥ −α(h − margin) and the bounds lo ≤ u ≤ hi; with `slack`, one σ ≥ 0 shared by the
/// barrier rows (∇h u + σ ≥ …), priced far above any correction. `None` when it has no
/// solution (infeasible, or contradictory bounds).
///
/// When the barrier cannot be met, the slack first softens only the rows of boxes coming at their
/// spheres: a box pushing the arm must not buy it a way into the table or another box. Only if
/// that too has no solution are all barrier rows softened. An attempt that keeps a row hard
/// that no speed within the bounds meets is not made: it has no solution.
fn solve(
    weight: &Matrix6<f64>,
    u_nom: &JointVector,
    barriers: &[Row<DOF>],
    closing: &[bool],
    bounds: &[(f64, f64); DOF],
    buffers: &mut QpRows,
) -> Option<(JointVector, bool)> {
    if bounds.iter().any(|(lo, hi)| lo > hi) {
        return None;
    }
    // A row no speed within the bounds can meet makes the QP infeasible at once: then the
    // attempts that keep it hard are not made (each would find it out in a few active-set
    // changes).
    let unreachable = |row: &Row<DOF>| {
        let (normal, bound) = row;
        let greatest: f64 = (0..DOF)
            .map(|j| (normal[j] * bounds[j].0).max(normal[j] * bounds[j].1))
            .sum();
        greatest < bound - 1e-9 * (1.0 + bound.abs())
    };
    let c = -(weight * u_nom);
    let factor = qp::Factor::new(weight).ok()?;
    if !barriers.iter().any(unreachable) {
        let rows = &mut buffers.exact;
        rows.clear();
        rows.extend_from_slice(barriers);
        for (j, (lo, hi)) in bounds.iter().enumerate() {
            let e = JointVector::ith(j, 1.0);
            rows.push((e, *lo));
            rows.push((-e, -hi));
        }
        if let Ok(u) = qp::solve_factored(&factor, &c, rows) {
            return Some((u, false));
        }
    }
    let mut w = SMatrix::<f64, RELAXED, RELAXED>::zeros();
    w.fixed_view_mut::<DOF, DOF>(0, 0).copy_from(weight);
    w[(DOF, DOF)] = SLACK_QUADRATIC;
    let relaxed_factor = qp::Factor::new(&w).ok()?;
    let c = c.push(SLACK_PRICE);
    let any_closing = closing.iter().any(|c| *c);
    let hard_unreachable = barriers
        .iter()
        .zip(closing)
        .any(|(row, closing)| !closing && unreachable(row));
    for soften_all in [!any_closing || hard_unreachable, true] {
        let rows = &mut buffers.relaxed;
        rows.clear();
        rows.extend(
            barriers
                .iter()
                .zip(closing)
                .map(|((g, b), closing)| (g.push(if soften_all || *closing { 1.0 } else { 0.0 }), *b)),
        );
        for (j, (lo, hi)) in bounds.iter().enumerate() {
            let e = SVector::<f64, RELAXED>::ith(j, 1.0);
            rows.push((e, *lo));
            rows.push((-e, -hi));
        }
        rows.push((SVector::<f64, RELAXED>::ith(DOF, 1.0), 0.0));
        if let Ok(x) = qp::solve_factored(&relaxed_factor, &c, rows) {
            return Some((x.fixed_rows::<DOF>(0).into_owned(), true));
        }
        if soften_all {
            break;
        }
    }
    None
}

/// Variables of the relaxed QP: the joint speeds and the barrier's slack.
const RELAXED: usize = DOF + 1;

/// The rows of the last QP, kept to reuse their memory.
#[derive(Default)]
struct QpRows {
    exact: Vec<Row<DOF>>,
    relaxed: Vec<Row<RELAXED>>,
}
