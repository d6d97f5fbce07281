//! The closed loop, once: reference × controller × link → per-step records and a summary.
//! Training, evaluation, the live console and the `run` command all drive it ([`run`] along a
//! trace, [`Episode`] a tick at a time).
//!
//! Tick k (time k·τs): observe x_k = {q_k, p_e, p_d,k, O} (24), ask the controller for u_k,
//! send it through the link (which clamps it to the limits), let one period pass, then score the
//! transition with r(x_{k+1}, u_k) (26)–(29). Record k+1 therefore holds the state reached, the
//! command that led there, and that step's reward terms, so every row is self-consistent.
//!
//! O is the scene at the tick's time: a box that moves (along its path, at its velocity, or
//! dragged by the operator) is where it is at t_k when the controller observes it, and where it
//! is at t_{k+1} when d_O and the reward (29) are measured.

use std::time::Instant;

use nalgebra::{Point3, Vector3};
use serde::Serialize;

use crate::config::Setup;
use crate::control::{Controller, ControllerReport, Observation, Profile, RewardTerms, Watch};
use crate::link::{ArmState, Intervention, LinkError, LinkReport, RobotLink};
use crate::reference::Trace;
use crate::robot::ArmPose;
use crate::robot::JointVector;
use crate::scene::Scene;

pub mod failure;
mod tally;
pub use tally::{
    AxisRmse, FREE_SPACE_M, FreeSpaceError, FreeSpaceLag, RunningFigures, SETTLE_S, STALL_ERROR_M, STALL_SPEED_M_S,
    Summary, Tally, TimingStats,
};

/// The τs grid a loop that ticks faster than τs is scored on (and a live session recorded on):
/// the reward (26) and every figure are the paper's when each sample is a state one τs after
/// the last, whatever the loop's rate. At τs itself every tick is on the grid.
#[derive(Debug, Clone, Copy)]
pub struct ScoringGrid {
    step: f64,
    /// The grid point last scored (0: the start, which is no step's).
    last: i64,
}

impl ScoringGrid {
    /// The grid of `step` (τs, [`Setup::scoring_period`]).
    pub fn every(step: f64) -> Self {
        Self { step, last: 0 }
    }

    /// Whether a state at time `t` (s since the start) is on a grid point not yet scored: the
    /// first tick that reaches each multiple of τs after the start.
    pub fn reached(&mut self, t: f64) -> bool {
        let point = (t / self.step + 1e-6).floor() as i64;
        if point <= self.last {
            return false;
        }
        self.last = point;
        true
    }
}

/// One step of an episode: the state reached at `t`, and what led there. What the console
/// streams of a lane (distances without an obstacle, +∞, as `null`), what a recording logs, what
/// the tally sums.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepRecord {
    /// Time of the state (s since the episode started).
    pub t: f64,
    /// Joint positions reached (rad).
    pub q: JointVector,
    /// The joint-speed command sent during the step (after clamping) (rad/s).
    pub qd: JointVector,
    /// End-effector position p_e reached (m).
    pub p_e: Point3<f64>,
    /// The reference p_d at `t` (m).
    pub p_d: Point3<f64>,
    /// The step's reward terms, from p_e, p_d, qd and d_o of this record.
    pub reward: RewardTerms,
    /// d_O: exact minimum distance from the arm to the obstacles (m); +∞ with none.
    pub d_o: f64,
    /// d_O ≤ 0: the arm touches or penetrates the table or a box.
    pub collision: bool,
    /// Distance from p_d to the nearest obstacle (m); +∞ with none. Where it is large, nothing
    /// stops a controller from tracking exactly (the free-space tracking error).
    pub reference_clearance_m: f64,
    /// What the safety shield did during the step; `None` without one.
    pub intervention: Option<Intervention>,
    /// A learned controller's out-of-distribution score and who commanded; `None` for others.
    pub watch: Option<Watch>,
    /// Time the controller took to compute `qd` (µs).
    pub compute_us: f64,
}

impl StepRecord {
    /// An arm at rest at `q` with its tool at `p_e` at time `t`, before any step (or held): no
    /// command, no reward, no distance measured.
    pub fn at_rest(t: f64, q: JointVector, p_e: Point3<f64>, p_d: Point3<f64>) -> Self {
        Self {
            t,
            q,
            qd: JointVector::zeros(),
            p_e,
            p_d,
            reward: RewardTerms::default(),
            d_o: f64::INFINITY,
            collision: false,
            reference_clearance_m: f64::INFINITY,
            intervention: None,
            watch: None,
            compute_us: 0.0,
        }
    }

    /// d_O where there is something to collide with.
    pub fn obstacle_distance(&self) -> Option<f64> {
        self.d_o.is_finite().then_some(self.d_o)
    }
}

/// A whole episode.
#[derive(Debug, Clone)]
pub struct EpisodeLog {
    pub steps: Vec<StepRecord>,
    pub summary: Summary,
}

/// An episode that could not run to its end.
#[derive(Debug, thiserror::Error)]
pub enum EpisodeError {
    #[error("the reference has no step to run (it is shorter than one control period)")]
    EmptyReference,
    #[error("link failed at step {step}: {source}")]
    Link {
        step: usize,
        #[source]
        source: LinkError,
    },
    #[error("controller `{controller}` failed at step {step} ({message}); the arm was stopped")]
    Controller {
        step: usize,
        controller: String,
        message: String,
    },
}

/// The text of a caught panic.
fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "it panicked".to_owned())
}

/// One closed loop in progress, a tick at a time: what [`run`] does along a trace, and what the
/// live console does with the operator's target. The caller paces the ticks (as fast as the CPU
/// allows in training and evaluation, on the wall clock in the console).
pub struct Episode<'a> {
    setup: &'a Setup,
    controller: &'a mut dyn Controller,
    link: &'a mut dyn RobotLink,
    state: ArmState,
    pose: ArmPose,
    steps: usize,
    /// Periods passed, stepped or held: the scene's clock (a box moves on while the arm is held).
    periods: usize,
    deadline: Option<f64>,
    overruns: usize,
    /// When the last step's command was handed to the link (the live latency's last stage).
    command_sent: Option<Instant>,
    /// The scene as a description for every time (the setup's, with the operator's moves).
    scene: Scene,
    /// The scene at the current tick's time ([`Scene::at`]).
    now: Scene,
    /// The same, each box moving at its mean velocity over the coming period (its chord to
    /// where it will be at the next tick): what a filter in the link moves the boxes by between
    /// ticks, exact at both ends of the period even where a path turns within it.
    over_period: Scene,
    /// The velocity of a box the operator is dragging, and until when it holds (s).
    dragged: Vec<Option<(Vector3<f64>, f64)>>,
}

/// How long (s) a dragged box's last velocity is believed: a drag that stops sending is a box
/// that stopped.
pub const DRAG_VELOCITY_HOLD_S: f64 = 0.25;

impl<'a> Episode<'a> {
    /// Starts from the link's current state, with the controller reset.
    pub fn start(setup: &'a Setup, controller: &'a mut dyn Controller, link: &'a mut dyn RobotLink) -> Self {
        let state = link.state();
        let pose = setup.arm.pose(&state.q);
        controller.reset();
        let scene = (*setup.scene).clone();
        Self {
            setup,
            controller,
            link,
            state,
            pose,
            steps: 0,
            periods: 0,
            deadline: None,
            overruns: 0,
            command_sent: None,
            now: scene.at(0.0),
            over_period: scene.at(0.0),
            dragged: vec![None; scene.boxes.len()],
            scene,
        }
    }

    /// For real time (the console, a real arm): a command that took the controller longer than
    /// `deadline_s` to compute is stale by the time it would be sent, so a stop is sent instead.
    /// (Training and evaluation keep every command, so that their results do not depend on the
    /// machine's load.)
    pub fn with_deadline(mut self, deadline_s: f64) -> Self {
        self.deadline = Some(deadline_s);
        self
    }

    /// Commands replaced by a stop because they came after the deadline.
    pub fn overruns(&self) -> usize {
        self.overruns
    }

    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The arm's state now (as the link last reported it).
    pub fn state(&self) -> ArmState {
        self.state
    }

    /// The end-effector position p_e now.
    pub fn tool_position(&self) -> Point3<f64> {
        Point3::from(self.pose.link(self.setup.arm.tool_link()).translation.vector)
    }

    /// The scene as it is now: every box where it is at the current tick's time.
    pub fn scene_now(&self) -> &Scene {
        &self.now
    }

    /// The operator moves box `index` to `center` (checked by the caller), moving at `velocity`
    /// (its drag's; believed for [`DRAG_VELOCITY_HOLD_S`]). From now on it stands there: its
    /// path or velocity of the scene file is over.
    pub fn place_box(&mut self, index: usize, center: Point3<f64>, velocity: Vector3<f64>) {
        let Some(b) = self.scene.boxes.get_mut(index) else {
            return;
        };
        b.center = center;
        b.velocity = Vector3::zeros();
        b.path = None;
        let t = self.time();
        self.dragged[index] = Some((velocity, t + DRAG_VELOCITY_HOLD_S));
        self.place_scene(t);
    }

    /// The scene's time now (s since the start, held periods included).
    fn time(&self) -> f64 {
        self.periods as f64 * self.setup.period()
    }

    /// Whether any box moves (along its path, at its velocity, or dragged in this episode): a
    /// scene that stands still is placed once, and the link keeps the one it was made with.
    fn scene_moves(&self) -> bool {
        self.scene.moves() || self.dragged.iter().any(Option::is_some)
    }

    /// Puts `now` at time `t`: the description's boxes there, a dragged box with its drag's
    /// velocity while that holds.
    fn place_scene(&mut self, t: f64) {
        self.scene.place_at(t, &mut self.now);
        for (b, drag) in self.now.boxes.iter_mut().zip(&self.dragged) {
            if let Some((velocity, until)) = *drag
                && t < until
            {
                b.velocity = velocity;
            }
        }
    }

    /// The arm's configuration now (for drawing it, e.g. every link's frame).
    pub fn pose(&self) -> &ArmPose {
        &self.pose
    }

    /// Tick k (time k·τs): observe with reference `p_d`, command, let one period pass, and score
    /// the state reached against `reached_reference` (p_d at time (k+1)·τs, asked for after the
    /// tick so that a live operator's latest target counts). On a link failure the arm is
    /// stopped and the error returned.
    pub fn step(
        &mut self,
        p_d: Point3<f64>,
        reached_reference: impl FnOnce() -> Point3<f64>,
    ) -> Result<StepRecord, EpisodeError> {
        let period = self.setup.period();
        let k = self.steps;
        if self.scene_moves() {
            let t = self.time();
            self.place_scene(t + period);
            self.over_period.clone_from(&self.now);
            self.place_scene(t);
            for ((chord, now), described) in self
                .over_period
                .boxes
                .iter_mut()
                .zip(&self.now.boxes)
                .zip(&self.scene.boxes)
            {
                // A dragged box has no description ahead: its drag's velocity is the best guess.
                chord.velocity = if described.moves() {
                    (chord.center - now.center) / period
                } else {
                    now.velocity
                };
                chord.center = now.center;
            }
            self.link.observe_scene(&self.over_period);
        }
        let observation = Observation {
            t: k as f64 * period,
            q: self.state.q,
            qd: self.state.qd,
            p_e: self.tool_position(),
            p_d,
            scene: &self.now,
        };
        let started = Instant::now();
        // A controller that panics is a fault like a lost link: the arm is stopped at once and
        // the episode ends with what happened, instead of the thread dying with the arm moving.
        let acted = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.controller.act(&observation)));
        let compute_us = started.elapsed().as_secs_f64() * 1e6;
        let mut u = match acted {
            Ok(u) => u,
            Err(panic) => {
                if let Err(e) = self.link.stop() {
                    tracing::error!("could not stop the arm after a controller failure: {e}");
                }
                return Err(EpisodeError::Controller {
                    step: k,
                    controller: self.controller.name().to_owned(),
                    message: panic_text(panic.as_ref()),
                });
            }
        };
        if self.deadline.is_some_and(|d| compute_us > d * 1e6) {
            tracing::warn!(
                step = k,
                controller = self.controller.name(),
                compute_us,
                "command computed after its tick's deadline replaced by a stop"
            );
            self.overruns += 1;
            u = JointVector::zeros();
        }
        if !u.iter().all(|v| v.is_finite()) {
            tracing::warn!(
                step = k,
                controller = self.controller.name(),
                "non-finite command replaced by a stop"
            );
            u = JointVector::zeros();
        }

        let fresh = self.controller.fresh();
        let stepped = self.link.command(&u).and_then(|sent| {
            if fresh {
                self.command_sent = Some(Instant::now());
            }
            Ok((sent, self.link.tick()?))
        });
        let (sent, next) = match stepped {
            Ok(ok) => ok,
            Err(source) => {
                if let Err(e) = self.link.stop() {
                    tracing::error!("could not stop the arm after a link failure: {e}");
                }
                return Err(EpisodeError::Link { step: k, source });
            }
        };
        self.state = next;
        self.setup.arm.pose_into(&self.state.q, &mut self.pose);
        let p_e = self.tool_position();
        let p_d_next = reached_reference();
        self.steps += 1;
        self.periods += 1;
        if self.scene_moves() {
            self.place_scene(self.time());
        }
        let d_o = self.setup.clearance.min_distance_in(&self.pose, &self.now);
        Ok(StepRecord {
            t: (k + 1) as f64 * period,
            q: self.state.q,
            qd: sent,
            p_e,
            p_d: p_d_next,
            reward: self.setup.params.reward.reward(&p_e, &p_d_next, &sent, d_o),
            d_o,
            collision: d_o <= 0.0,
            reference_clearance_m: self.now.distance_to_point(&p_d_next),
            intervention: self.link.intervention(),
            watch: self.controller.watch(),
            compute_us,
        })
    }

    /// When the last command the controller computed afresh (not one a policy held between its
    /// τs ticks) was handed to the link; `None` before the first.
    pub fn last_command_sent(&self) -> Option<Instant> {
        self.command_sent
    }

    /// A tick without the controller: the arm is commanded to rest (decelerating within its
    /// limits) and one period passes. For a live operator who is gone, a pause, an e-stop.
    pub fn hold(&mut self) -> Result<ArmState, EpisodeError> {
        let k = self.steps;
        let next = self
            .link
            .stop()
            .and_then(|()| self.link.tick())
            .map_err(|source| EpisodeError::Link { step: k, source })?;
        self.state = next;
        self.setup.arm.pose_into(&self.state.q, &mut self.pose);
        self.periods += 1;
        if self.scene_moves() {
            self.place_scene(self.time());
        }
        Ok(next)
    }

    /// Brings the arm to rest.
    pub fn stop(&mut self) -> Result<(), EpisodeError> {
        self.link.stop().map_err(|source| EpisodeError::Link {
            step: self.steps,
            source,
        })
    }

    /// The controller's own figures (see [`Controller::report`]).
    pub fn controller_report(&self) -> ControllerReport {
        self.controller.report()
    }

    /// The link's own figures (the shield's), for the summary.
    pub fn link_report(&self) -> LinkReport {
        self.link.report()
    }

    pub fn controller_name(&self) -> &str {
        self.controller.name()
    }
}

/// Runs `controller` on `link` along `reference`, from the link's current state, for as many
/// control periods as the reference lasts (in the operator's profile, after the approach from
/// the tool to the trace's start at the reference speed limit). `on_step` sees every record as it is made. The arm
/// is stopped at the end, and when the link fails. Offline: no wall-clock deadline, so the
/// result is the same under any load (compute times are measured and reported, not acted on).
pub fn run(
    setup: &Setup,
    reference: &Trace,
    controller: &mut dyn Controller,
    link: &mut dyn RobotLink,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<EpisodeLog, EpisodeError> {
    run_paced(setup, reference, controller, link, None, on_step)
}

/// [`run`] on a real arm, in real time: a command computed after its tick's deadline (one
/// period) is replaced by a stop ([`Episode::with_deadline`]), and the reference first moves
/// from the tool to the trace's start at the speed limit.
pub fn run_in_real_time(
    setup: &Setup,
    reference: &Trace,
    controller: &mut dyn Controller,
    link: &mut dyn RobotLink,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<EpisodeLog, EpisodeError> {
    run_paced(setup, reference, controller, link, Some(setup.period()), on_step)
}

/// Whether a trace is first approached from where the tool stands: on a real arm, and in the
/// operator's profile, a trace is played as a console session plays it, the reference first
/// moving to the trace's start at the reference speed limit (issue 37), instead of asking for a
/// jump there.
fn approaches(setup: &Setup, real_time: bool) -> bool {
    real_time || setup.profile == Profile::Teleop
}

/// The targets [`run`] steps through along `reference` from an arm at `q`: tick k observes the
/// k-th and is scored against the next.
pub fn targets(setup: &Setup, reference: &Trace, q: &JointVector) -> Vec<Point3<f64>> {
    if approaches(setup, false) {
        let tool = setup.arm.tool_position(q);
        reference
            .approached_from(tool, setup.params.targets.max_speed_m_s)
            .resample(setup.period())
    } else {
        reference.resample(setup.period())
    }
}

fn run_paced(
    setup: &Setup,
    reference: &Trace,
    controller: &mut dyn Controller,
    link: &mut dyn RobotLink,
    deadline_s: Option<f64>,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<EpisodeLog, EpisodeError> {
    let approached;
    let reference = if approaches(setup, deadline_s.is_some()) {
        let tool = setup.arm.tool_position(&link.state().q);
        approached = reference.approached_from(tool, setup.params.targets.max_speed_m_s);
        &approached
    } else {
        reference
    };
    let targets = reference.resample(setup.period());
    if targets.len() < 2 {
        return Err(EpisodeError::EmptyReference);
    }
    let mut episode = Episode::start(setup, controller, link);
    if let Some(deadline) = deadline_s {
        episode = episode.with_deadline(deadline);
    }
    let mut steps = Vec::with_capacity(targets.len() - 1);
    let mut tally = Tally::with_timings();
    // A loop ticking faster than τs ([`Setup::ticking_at`], `eval --rate-hz`) is scored, and
    // logged, on the τs grid; at τs every step is.
    let mut grid = ScoringGrid::every(setup.scoring_period());
    for window in targets.windows(2) {
        let record = episode.step(window[0], || window[1])?;
        if grid.reached(record.t) {
            on_step(&record);
            tally.add(&record);
            steps.push(record);
        }
    }
    episode.stop()?;

    let mut summary = tally.summary(episode.controller_name(), reference.name(), setup.scoring_period());
    summary.controller_report = episode.controller_report();
    summary.link_report = episode.link_report();
    Ok(EpisodeLog { steps, summary })
}
