//! `mpc`: the model predictive controller of the paper, eqs. (36)–(38). Every tick it plans
//! N joint-speed references over a horizon of N·τs, tracking the predicted hand reference with
//! the purely quadratic reward (36)–(37) under the simplified dynamics q_{k+1} = q_k + τs u_k
//! (38c), with every sphere of the arm's cover kept outside each box's ellipsoid and above the
//! table (38d), and joint position, speed and acceleration limits; it applies the first
//! reference and plans again at the next tick.
//!
//! Solved by sequential quadratic programming with a Gauss–Newton Hessian and linearised
//! constraints ([`qp`]): each QP is written in the horizon's stage structure ([`problem`]) and
//! solved by an interior point that factors it stage by stage ([`ipm`]), or by clarabel
//! ([`clarabel`], the reference). By default one QP per tick from the previous plan shifted by
//! one tick (real-time iteration); `sqp_iterations` > 1 iterates towards convergence. A QP that
//! fails never yields a jump: the controller falls back to the rest of the previous plan, and
//! stops once that is used up.
//!
//! The model's step τ (`prediction_step_s`) is the control period τs by default, as in the
//! paper; on a real arm's 100–500 Hz loop it stays at 50 ms while the MPC plans again every
//! tick, so the horizon still looks 1 s ahead.
//!
//! In the operator's profile ([`crate::config::Profile::Teleop`]) the same MPC optimises a
//! tracking-first cost (its own `tracking_weight` and a small `effort_weight` in place of
//! c1, c2 in (36)) and keeps its spheres out of the boxes themselves ([`MpcObstacle::Box`])
//! with every constraint imposed, so that it follows the hand as closely as the arm's geometry
//! allows and goes around a box instead of waiting in front of its ellipsoid.
//!
//! This file holds the controller and its parameters (`[mpc]`, with their checks), over 650
//! lines because the tick's parts (warm start, linearisation, SQP, the plan's reuse) share the
//! controller's state; the QP, its solvers and the constraints have files of their own.

pub mod clarabel;
pub mod constraints;
pub mod detour;
pub mod flops;
pub mod ipm;
pub mod predict;
pub mod problem;
pub mod qp;
pub mod replan;
pub mod stage_algebra;

use std::sync::Arc;
use std::time::{Duration, Instant};

use nalgebra::Point3;
use serde::{Deserialize, Serialize};

pub use self::constraints::MpcObstacle;
use self::constraints::{SphereConstraint, constraints_for};
pub use self::detour::OverBoxes;
use self::predict::{PredictorKind, ReferencePredictor};
use self::qp::{ConstraintSelection, Margin, Qp, QpShape, QpSolver, StageModel};
use self::replan::PlanOrigin;
pub use self::replan::Replan;
use super::{Controller, ControllerReport, Observation, RewardParams};
use crate::checks::{OutOfRange, count, positive, within};
use crate::robot::{Arm, ArmPose, JointVector, SphereCover};
use crate::scene::Scene;

/// Tuning of the MPC (`urdf/params.toml`, `[mpc]`); c1 and c2 are the reward's (Table 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MpcParams {
    /// N: prediction horizon in control periods (the paper: 20, i.e. 1 s).
    pub horizon: usize,
    /// QPs per tick: 1 is the real-time iteration; more iterate the SQP towards convergence.
    pub sqp_iterations: usize,
    /// The SQP has converged when no planned speed changes by more than this (rad/s).
    pub sqp_tolerance: f64,
    /// ρ: L1 price of relaxing the obstacle constraints of one step.
    pub slack_penalty: f64,
    /// The shape of each box the spheres are kept out of: the paper's ellipsoid, or the box.
    #[serde(default, skip_serializing_if = "is_ellipsoid")]
    pub obstacle: MpcObstacle,
    /// The tracking weight of the cost (36) in place of the reward's c1, and the speed price in
    /// place of its c2 (the operator profile's tracking-first cost); absent: the paper's, so
    /// that J_n and Ĵ_n are always scored with Table 1's weights whatever the MPC optimises.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking_weight: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effort_weight: Option<f64>,
    /// The rate (1/s) at which an obstacle margin may shrink along the plan: every step keeps
    /// g(q_k) ≥ (1 − rate·τ)·g(q_{k−1}), a discrete-time barrier on (38d). With a small speed
    /// price the plan would otherwise rush at an obstacle and stop at its last step, which
    /// the arm, bounded in acceleration, cannot do; this way it slows down in proportion as it
    /// nears (absent: (38d) alone, the paper's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub approach_rate_per_s: Option<f64>,
    /// Lift the predicted references that lie inside a box to just over its top, so that the
    /// plan goes over a box the hand passes through instead of round it ([`OverBoxes`]; absent:
    /// the references as predicted, the paper's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub over_boxes: Option<OverBoxes>,
    /// Extra clearance (m) added to every sphere's radius in the constraints: the cover is
    /// tight, so a sphere tangent to the table may mean link geometry touching it, and the
    /// linearisation and the servo's lag each cost a few millimetres.
    pub safety_margin_m: f64,
    /// Obstacle constraints imposed per predicted step: the number of smallest margin (of the
    /// 13 sphere–keep-out pairs of the default scene and cover), or `"all"`.
    #[serde(with = "constraint_selection")]
    pub constraint_slots: ConstraintSelection,
    /// The QP solver: the stage-wise interior point, or clarabel (the reference).
    #[serde(default)]
    pub solver: QpSolver,
    /// τ: the model's step (s), each planned speed held for τ (38c); absent, the control
    /// period τs. Longer than τs, the MPC plans N·τ ahead and plans again every τs (a real
    /// arm's 2–10 ms).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prediction_step_s: Option<f64>,
    /// How the reference is extrapolated over the horizon.
    pub predictor: PredictorKind,
    /// How far ahead (s) the reference is extrapolated; beyond, the prediction holds where it
    /// got to (absent: over the whole horizon, the paper's). At a hand's 0.5 m/s, or the
    /// 1 m/s of a ramp to a trace's start, a second of straight extrapolation puts the far
    /// targets out of the arm's reach, and the plan reaching for them flipped the shoulder over
    /// the base and wound the base joint to its limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extrapolate_s: Option<f64>,
    /// Model steps τ the reference velocity is fitted over (the samples of that span, one
    /// per control period).
    pub velocity_window: usize,
    /// Also bound |u_k − u_{k−1}| by the joint acceleration limit (what the link will clamp
    /// anyway), so that the plan is one the arm can follow.
    pub limit_acceleration: bool,
    /// Interior-point iterations allowed per QP.
    pub solver_max_iterations: u32,
    /// Feasibility and duality-gap tolerance of each QP.
    pub solver_tolerance: f64,
    /// The stage-wise solver's fixed-iteration mode: exactly this many interior-point
    /// iterations per QP, the best point kept — a time per tick that hardly varies, for a real
    /// arm (12 kept `bench mpc`'s sweeps within 0.01 % of Ĵ_n). Absent: to the tolerance (the
    /// paper's results).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver_fixed_iterations: Option<u32>,
    /// The stage-wise solver starts each QP from a centred iterate of the one before
    /// ([`ipm::WarmStart`]), not from Mehrotra's point: fewer iterations, the same optimum.
    #[serde(default = "default_warm_start")]
    pub solver_warm_start: bool,
    /// In a loop that ticks faster than the model's step τ (a console's 500 Hz): when the MPC
    /// may follow its last plan by time instead of solving again ([`Replan`]); absent: it
    /// solves every tick. At τs itself it always solves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replan: Option<Replan>,
    /// Wall-clock budget of each QP (s) in real time ([`Mpc::with_time_budget`]): a solve that
    /// overruns it is abandoned and the tick falls back to the last plan, so a slow solve can
    /// never hold the command past its tick. Offline runs have no budget.
    #[serde(default = "default_solver_time_limit")]
    pub solver_time_limit_s: f64,
}

/// Longest model step τ accepted (s).
pub const MAX_PREDICTION_STEP_S: f64 = 0.5;

fn is_ellipsoid(obstacle: &MpcObstacle) -> bool {
    *obstacle == MpcObstacle::Ellipsoid
}

fn default_warm_start() -> bool {
    true
}

fn default_solver_time_limit() -> f64 {
    0.03
}

impl MpcParams {
    /// The invariants the solver needs, for a control period τs of `period` (s): at least one
    /// step, one QP and one obstacle constraint; a clearance and tolerances that are numbers;
    /// a QP budget inside the period.
    pub fn validate(&self, period: f64) -> Result<(), OutOfRange> {
        count("mpc.horizon", self.horizon, 1..=200)?;
        count("mpc.sqp_iterations", self.sqp_iterations, 1..=100)?;
        positive("mpc.sqp_tolerance", self.sqp_tolerance, 1.0)?;
        positive("mpc.slack_penalty", self.slack_penalty, 1e12)?;
        within("mpc.safety_margin_m", self.safety_margin_m, 0.0..=0.2)?;
        if let Some(c1) = self.tracking_weight {
            positive("mpc.tracking_weight", c1, 1e9)?;
        }
        if let Some(c2) = self.effort_weight {
            positive("mpc.effort_weight", c2, 1e9)?;
        }
        if let Some(rate) = self.approach_rate_per_s {
            positive("mpc.approach_rate_per_s", rate, 1e3)?;
        }
        if let ConstraintSelection::Smallest(slots) = self.constraint_slots {
            count("mpc.constraint_slots", slots, 1..=256)?;
        }
        if let Some(over) = &self.over_boxes {
            over.validate("mpc.over_boxes")?;
        }
        if let Some(ahead) = self.extrapolate_s {
            within("mpc.extrapolate_s", ahead, 0.0..=10.0)?;
        }
        if let Some(step) = self.prediction_step_s {
            within("mpc.prediction_step_s", step, period..=MAX_PREDICTION_STEP_S)?;
        }
        if let Some(replan) = &self.replan {
            positive("mpc.replan.tolerance_m", replan.tolerance_m, 0.1)?;
            positive("mpc.replan.turn_m_s", replan.turn_m_s, 10.0)?;
            positive("mpc.replan.max_age_s", replan.max_age_s, MAX_PREDICTION_STEP_S)?;
        }
        count("mpc.velocity_window", self.velocity_window, 2..=1000)?;
        count(
            "mpc.solver_max_iterations",
            self.solver_max_iterations as usize,
            1..=10_000,
        )?;
        positive("mpc.solver_tolerance", self.solver_tolerance, 1.0)?;
        if let Some(iterations) = self.solver_fixed_iterations {
            count("mpc.solver_fixed_iterations", iterations as usize, 1..=1_000)?;
        }
        positive("mpc.solver_time_limit_s", self.solver_time_limit_s, period)
    }

    /// τ for a control period of `period`.
    pub fn prediction_step(&self, period: f64) -> f64 {
        self.prediction_step_s.unwrap_or(period)
    }
}

/// `constraint_slots` in the parameter file: a number of constraints per step, or `"all"`.
pub(crate) mod constraint_selection {
    use serde::de::{self, Visitor};
    use serde::{Deserializer, Serializer};

    use super::ConstraintSelection;

    pub fn serialize<S: Serializer>(selection: &ConstraintSelection, serializer: S) -> Result<S::Ok, S::Error> {
        match selection {
            ConstraintSelection::All => serializer.serialize_str("all"),
            ConstraintSelection::Smallest(n) => serializer.serialize_u64(*n as u64),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<ConstraintSelection, D::Error> {
        struct Selection;
        impl Visitor<'_> for Selection {
            type Value = ConstraintSelection;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number of constraints per step, or \"all\"")
            }
            fn visit_u64<E: de::Error>(self, n: u64) -> Result<Self::Value, E> {
                usize::try_from(n)
                    .map(ConstraintSelection::Smallest)
                    .map_err(|_| E::invalid_value(de::Unexpected::Unsigned(n), &self))
            }
            fn visit_i64<E: de::Error>(self, n: i64) -> Result<Self::Value, E> {
                u64::try_from(n)
                    .map_err(|_| E::invalid_value(de::Unexpected::Signed(n), &self))
                    .and_then(|n| self.visit_u64(n))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Self::Value, E> {
                match s {
                    "all" => Ok(ConstraintSelection::All),
                    _ => Err(E::invalid_value(de::Unexpected::Str(s), &self)),
                }
            }
        }
        deserializer.deserialize_any(Selection)
    }
}

/// Counters of one episode, for the run summary.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct MpcStats {
    /// QPs solved per tick, on average (1 for the real-time iteration).
    pub qp_iterations_mean: f64,
    /// Interior-point iterations per QP, on average.
    pub solver_iterations_mean: f64,
    /// Ticks where an obstacle constraint had to be relaxed (slack > 0).
    pub relaxed_ticks: usize,
    /// Ticks where the QP failed and the previous plan was followed.
    pub fallback_ticks: usize,
    /// Ticks where no plan was left and the arm was stopped.
    pub stop_ticks: usize,
    /// The QP solver.
    pub solver: QpSolver,
    /// Times clarabel was set up: once, and again whenever the set of joints near a position
    /// limit changes the QP's sparsity (0 for the stage-wise solver, which has no set-up).
    pub solver_setups: usize,
}

/// Where an episode's controller time went (wall clock; for `bench mpc`, kept out of the
/// reports so that those depend on their inputs only).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TimeSplit {
    pub ticks: usize,
    /// Poses, Jacobians and constraint linearisations along the horizon.
    pub linearise: Duration,
    /// Building the QP from them.
    pub assemble: Duration,
    /// The QP solver,
    pub solve: Duration,
    /// of which forming and factoring its normal matrices (the stage-wise solver; zero for
    /// clarabel, whose split is its own).
    pub factor: Duration,
}

#[derive(Debug, Clone, Copy, Default)]
struct Counters {
    ticks: usize,
    qps: usize,
    solver_iterations: u64,
    relaxed: usize,
    fallback: usize,
    stopped: usize,
    /// Solver set-ups before this episode.
    setups_before: usize,
}

/// Slack below which a constraint counts as met (the solver's own accuracy).
const SLACK_TOLERANCE: f64 = 1e-6;

/// The model predictive controller.
pub struct Mpc {
    arm: Arc<Arm>,
    cover: Arc<SphereCover>,
    constraints: Vec<SphereConstraint>,
    params: MpcParams,
    /// τs: the control period.
    period: f64,
    /// τ: the model's step.
    step: f64,
    predictor: ReferencePredictor,
    qp: Qp,
    /// The last plan, u_0 … u_{N−1} at steps of τ (empty before the first and after a reset).
    plan: Vec<JointVector>,
    /// Control periods since the plan was made (0 at the tick that made it).
    plan_ticks: usize,
    u_prev: Option<JointVector>,
    stages: Vec<StageModel>,
    /// p̂_d,t+k|t, k = 1..N (reused every tick).
    targets: Vec<Point3<f64>>,
    /// The warm start of the SQP (reused every tick).
    warm_start: Vec<JointVector>,
    pose: ArmPose,
    /// Scratch: the cover's sphere centres at one predicted step, and their point Jacobians.
    spheres: Vec<(Point3<f64>, nalgebra::Matrix3x6<f64>)>,
    counters: Counters,
    time: TimeSplit,
    /// What the last plan was made for; `None` when there is none to follow ([`Replan`]).
    origin: Option<PlanOrigin>,
    /// The last command was solved for, not followed from the plan.
    fresh: bool,
    /// The reference at the tick before (for its velocity tick to tick).
    last_reference: Option<Point3<f64>>,
}

impl Mpc {
    /// An MPC for `arm` with sphere `cover` among `scene`, ticked every `period` seconds.
    pub fn new(
        arm: Arc<Arm>,
        cover: Arc<SphereCover>,
        scene: &Scene,
        reward: &RewardParams,
        params: MpcParams,
        period: f64,
    ) -> Self {
        let constraints = constraints_for(&arm, &cover, scene, params.obstacle);
        let horizon = params.horizon.max(1);
        let step = params.prediction_step(period);
        let selection = match params.constraint_slots {
            ConstraintSelection::All => ConstraintSelection::All,
            ConstraintSelection::Smallest(n) => ConstraintSelection::Smallest(n.clamp(1, constraints.len().max(1))),
        };
        // The velocity window spans `velocity_window` model steps of samples.
        let samples_per_step = (step / period).round().max(1.0) as usize;
        let qp = Qp::new(
            QpShape {
                horizon,
                selection,
                period: step,
                control_period: period,
                c1: params.tracking_weight.unwrap_or(reward.c1),
                c2: params.effort_weight.unwrap_or(reward.c2),
                approach_decay: params.approach_rate_per_s.map(|rate| (rate * step).min(1.0)),
                slack_penalty: params.slack_penalty,
                limits: arm.limits().clone(),
                limit_acceleration: params.limit_acceleration,
                max_iterations: params.solver_max_iterations,
                tolerance: params.solver_tolerance,
                fixed_iterations: params.solver_fixed_iterations,
                warm_start: params.solver_warm_start,
                time_limit_s: f64::INFINITY,
            },
            params.solver,
        );
        let pose = arm.pose(&JointVector::zeros());
        Self {
            predictor: ReferencePredictor::new(params.predictor, params.velocity_window * samples_per_step, period),
            constraints,
            params: MpcParams { horizon, ..params },
            period,
            step,
            qp,
            plan: Vec::with_capacity(horizon),
            plan_ticks: 0,
            u_prev: None,
            stages: vec![StageModel::default(); horizon],
            targets: vec![Point3::origin(); horizon],
            warm_start: Vec::with_capacity(horizon),
            pose,
            spheres: Vec::with_capacity(cover.spheres().len()),
            arm,
            cover,
            counters: Counters::default(),
            time: TimeSplit::default(),
            origin: None,
            fresh: false,
            last_reference: None,
        }
    }

    /// For real time (a live session, a real arm): every QP gets the wall-clock budget
    /// `solver_time_limit_s`, and one that overruns it is abandoned for the last plan. Offline
    /// (training, evaluation, `run` on the simulator) there is no budget: a solve is bounded by
    /// `solver_max_iterations` only, so the results are the same however busy the machine is.
    pub fn with_time_budget(mut self) -> Self {
        self.qp.set_time_limit(self.params.solver_time_limit_s);
        self
    }

    /// The obstacle constraints imposed at every predicted step.
    pub fn constraints(&self) -> &[SphereConstraint] {
        &self.constraints
    }

    /// Counters of the episode so far.
    pub fn stats(&self) -> MpcStats {
        let c = &self.counters;
        MpcStats {
            qp_iterations_mean: c.qps as f64 / c.ticks.max(1) as f64,
            solver_iterations_mean: c.solver_iterations as f64 / c.qps.max(1) as f64,
            relaxed_ticks: c.relaxed,
            fallback_ticks: c.fallback,
            stop_ticks: c.stopped,
            solver: self.qp.solver(),
            solver_setups: self.qp.setups() - c.setups_before,
        }
    }

    /// The QP solver, holding the QP of the last solve (`bench mpc` replays an episode's QPs).
    pub fn qp_mut(&mut self) -> &mut Qp {
        &mut self.qp
    }

    /// Where the controller's time went since the last reset.
    pub fn time_split(&self) -> TimeSplit {
        TimeSplit {
            ticks: self.counters.ticks,
            ..self.time
        }
    }

    /// A tick this MPC does not command (the `hybrid`'s policy is in charge): it goes on
    /// predicting the reference from `p_d`, and takes `applied`, the command the arm was sent, as
    /// its last. When it takes over, its first command is then within one acceleration step of
    /// the policy's last, and its first SQP starts from that command held over the horizon:
    /// where the policy was going.
    pub fn shadow(&mut self, p_d: Point3<f64>, applied: &JointVector) {
        self.predictor.observe(p_d);
        self.u_prev = Some(*applied);
        self.plan.clear();
        self.plan.extend(std::iter::repeat_n(*applied, self.params.horizon));
        self.plan_ticks = 0;
        self.origin = None;
    }

    /// Whether this tick may follow the last plan ([`Replan`]): ticking faster than τ, a plan
    /// younger than `max_age_s` with a step left, and the reference and every box where it
    /// predicted them.
    fn may_follow_plan(&self, obs: &Observation<'_>, stepping: &nalgebra::Vector3<f64>) -> bool {
        let (Some(rule), Some(origin)) = (&self.params.replan, &self.origin) else {
            return false;
        };
        let age = self.plan_ticks as f64 * self.period;
        if self.period >= self.step - 1e-12 || self.plan_index(self.plan_ticks) >= self.plan.len() {
            return false;
        }
        let ahead = self.params.extrapolate_s.map_or(age, |limit| age.min(limit));
        origin.still_predicts(rule, obs, stepping, age, ahead)
    }

    /// The last plan where it has got to, within one acceleration step of `u_prev`: what the
    /// arm is sent between plans, and after a failed solve. Ticking faster than τ, the plan is
    /// followed from each step's speed to the next's across the step (its first step may differ
    /// from the last command by one tick's acceleration only, so holding it would hold the arm
    /// back); at τs, the step itself.
    fn plan_now(&self, u_prev: &JointVector) -> Option<JointVector> {
        let index = self.plan_index(self.plan_ticks);
        let current = self.plan.get(index).copied()?;
        let into_step = self.plan_ticks as f64 * self.period / self.step - index as f64;
        let wanted = match self.plan.get(index + 1) {
            Some(next) if into_step > 1e-6 => current + (next - current) * into_step.min(1.0),
            _ => current,
        };
        let step = self.arm.limits().acceleration * self.period;
        Some(wanted.zip_zip_map(u_prev, &step, |u, previous, s| u.clamp(previous - s, previous + s)))
    }

    /// The rest of the current plan after the command just sent, at steps of τ.
    pub fn plan(&self) -> impl Iterator<Item = &JointVector> {
        self.plan.iter().skip(self.plan_index(self.plan_ticks) + 1)
    }

    /// The plan's step that is under way `ticks` control periods after it was made.
    fn plan_index(&self, ticks: usize) -> usize {
        // The small offset keeps τs = τ from rounding down a whole step.
        (ticks as f64 * self.period / self.step + 1e-9).floor() as usize
    }

    /// Linearises the prediction along the speeds `u_bar` from `q_meas`, towards the predicted
    /// references, away from the obstacles where `now` predicts them.
    fn linearise(&mut self, q_meas: &JointVector, u_bar: &[JointVector], now: &Scene) {
        let tool = self.arm.tool_link();
        let mut q = *q_meas;
        for (k, stage) in self.stages.iter_mut().enumerate() {
            q += u_bar[k] * self.step;
            stage.u_bar = u_bar[k];
            self.arm.pose_into(&q, &mut self.pose);
            let p = Point3::from(self.pose.link(tool).translation.vector);
            stage.q_bar = q;
            stage.p_bar = p;
            stage.jacobian = self.arm.point_jacobian(&self.pose, tool, &p);
            stage.target = self.targets[k];
            stage.margins.clear();
            let ahead = (k + 1) as f64 * self.step;
            // Each sphere's centre and point Jacobian once, for all of its constraints.
            self.spheres.clear();
            self.spheres.extend(self.cover.spheres().iter().map(|sphere| {
                let center = self.pose.link(sphere.link) * sphere.center;
                (center, self.arm.point_jacobian(&self.pose, sphere.link, &center))
            }));
            for constraint in &self.constraints {
                let constraint = constraint.predicted(now, ahead);
                let sphere = &self.cover.spheres()[constraint.sphere];
                let (center, jc) = &self.spheres[constraint.sphere];
                let radius = sphere.radius + self.params.safety_margin_m;
                let (value, grad_c) = constraint.margin(center, radius);
                stage.margins.push(Margin {
                    value,
                    gradient: grad_c.transpose() * jc,
                    metres: value * constraint.metres_per_unit(radius),
                });
            }
        }
    }

    /// One tick of SQP: a plan, or `None` when the QP failed.
    fn solve(&mut self, q_meas: &JointVector, u_prev: &JointVector, now: &Scene) -> Option<(Vec<JointVector>, bool)> {
        let n = self.params.horizon;
        // Warm start: the previous plan from where it has got to (shifted by one step when
        // τ = τs), its last speed held; the last command held when it is used up.
        let mut u_bar = std::mem::take(&mut self.warm_start);
        u_bar.clear();
        let start = self.plan_index(self.plan_ticks);
        match self.plan.last() {
            Some(last) if start < self.plan.len() => {
                u_bar.extend(self.plan[start..].iter().copied());
                u_bar.resize(n, *last);
            }
            _ => u_bar.resize(n, *u_prev),
        }
        let mut relaxed = false;
        for _ in 0..self.params.sqp_iterations.max(1) {
            let started = Instant::now();
            self.linearise(q_meas, &u_bar, now);
            let linearised = Instant::now();
            self.qp.assemble(q_meas, u_prev, &self.stages);
            let assembled = Instant::now();
            let result = self.qp.solve_assembled(&self.stages);
            self.time.linearise += linearised - started;
            self.time.assemble += assembled - linearised;
            self.time.solve += assembled.elapsed();
            self.time.factor += self.qp.take_factor_time();
            self.counters.qps += 1;
            let solution = match result {
                Ok(solution) => solution,
                Err(e) => {
                    tracing::debug!("MPC QP failed: {e}");
                    return None;
                }
            };
            self.counters.solver_iterations += u64::from(solution.iterations);
            relaxed = solution.max_slack > SLACK_TOLERANCE;
            let change = solution
                .u
                .iter()
                .zip(&u_bar)
                .map(|(a, b)| (a - b).amax())
                .fold(0.0, f64::max);
            u_bar = solution.u;
            if change < self.params.sqp_tolerance {
                break;
            }
        }
        Some((u_bar, relaxed))
    }
}

impl Controller for Mpc {
    fn name(&self) -> &str {
        "mpc"
    }

    fn reset(&mut self) {
        self.predictor.reset();
        self.qp.forget_warm_start();
        self.plan.clear();
        self.plan_ticks = 0;
        self.time = TimeSplit::default();
        self.u_prev = None;
        self.origin = None;
        self.fresh = false;
        self.last_reference = None;
        self.counters = Counters {
            setups_before: self.qp.setups(),
            ..Counters::default()
        };
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        self.counters.ticks += 1;
        self.plan_ticks += 1;
        self.predictor.observe(obs.p_d);
        let stepping = self
            .last_reference
            .replace(obs.p_d)
            .map_or_else(nalgebra::Vector3::zeros, |last| (obs.p_d - last) / self.period);
        if let Some(u_prev) = self.u_prev
            && self.may_follow_plan(obs, &stepping)
            && let Some(command) = self.plan_now(&u_prev)
        {
            self.fresh = false;
            self.u_prev = Some(command);
            return command;
        }
        self.fresh = true;
        let velocity = self.predictor.velocity();
        for (k, target) in self.targets.iter_mut().enumerate() {
            let ahead = (k + 1) as f64 * self.step;
            let extrapolated = self.params.extrapolate_s.map_or(ahead, |limit| ahead.min(limit));
            *target = self.predictor.predict(&velocity, extrapolated);
            if let Some(over) = &self.params.over_boxes {
                *target = over.lift(*target, obs.scene, ahead);
            }
        }
        let u_prev = self.u_prev.unwrap_or(obs.qd);
        for constraint in &mut self.constraints {
            constraint.observe(obs.scene);
        }

        let command = match self.solve(&obs.q, &u_prev, obs.scene) {
            Some((plan, relaxed)) => {
                self.counters.relaxed += usize::from(relaxed);
                self.warm_start = std::mem::replace(&mut self.plan, plan);
                self.plan_ticks = 0;
                if self.params.replan.is_some() {
                    let mut origin = self.origin.take().unwrap_or_default();
                    origin.remember(obs, velocity, stepping);
                    self.origin = Some(origin);
                }
                self.plan.first().copied().unwrap_or_else(JointVector::zeros)
            }
            None => {
                // Follow the rest of the last plan, without a jump: only its first step was
                // bounded in acceleration against the command before it.
                self.counters.fallback += 1;
                self.origin = None;
                self.plan_now(&u_prev).unwrap_or_else(|| {
                    self.counters.stopped += 1;
                    let step = self.arm.limits().acceleration * self.period;
                    JointVector::zeros()
                        .zip_zip_map(&u_prev, &step, |u, previous, s| u.clamp(previous - s, previous + s))
                })
            }
        };
        self.u_prev = Some(command);
        command
    }

    fn fresh(&self) -> bool {
        self.fresh
    }

    fn report(&self) -> ControllerReport {
        ControllerReport {
            mpc: Some(self.stats()),
            ..ControllerReport::default()
        }
    }
}
