//! A lane: one controller driving one arm (simulated, or a real one over RTDE) on its own
//! control thread, one episode step per order from the metronome. It publishes what it reached
//! in its [`LaneFrame`]. Every order and every command is checked against the session's
//! [`Halt`] (E-STOP or retirement); an order older than two periods is held, never run late.

use std::sync::mpsc::{self, Receiver, SyncSender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use nalgebra::Point3;
use serde::Serialize;

use super::{Operator, SessionContext};
use crate::config::Setup;
use crate::control::{ControllerKind, Controllers};
use crate::episode::{Episode, RunningFigures, ScoringGrid, StepRecord, Tally};
use crate::link::{COMMAND_LIFE_MIN_S, Halt, HaltedLink, RobotLink};
use crate::robot::JointVector;
use crate::sync::lock;

/// What one lane reached at the last tick (part of every tick frame): the step, the running
/// figures of its tally, and the lane's own state.
#[derive(Debug, Clone, Serialize)]
pub struct LaneFrame {
    pub lane: usize,
    pub controller: ControllerKind,
    /// The last step (p_d: the reference it is scored against, one period after the order's).
    #[serde(flatten)]
    pub reached: StepRecord,
    #[serde(flatten)]
    pub figures: RunningFigures,
    /// The arm is being held at rest this tick (operator lost, paused, finished, e-stop).
    pub held: bool,
    /// Ticks this lane missed because it was still busy with an earlier one.
    pub missed_ticks: u64,
    /// Commands computed too late for their tick, and replaced by a stop.
    pub overruns: usize,
    /// The safety shield filters this lane's commands (every 2 ms of its simulated arm, every
    /// state packet of a real one).
    pub shielded: bool,
    /// The cover spheres whose barriers bound this tick's command, as drawn: world-frame
    /// centre and radius (m). Empty when the shield let the command pass.
    pub shield_spheres: Vec<[f64; 4]>,
    /// Where each box of the scene is at this tick (m), in the scene's order: boxes move along
    /// their paths and where the operator drags them.
    pub box_centers: Vec<Point3<f64>>,
    /// Set when the lane's link failed; the lane then stops.
    pub error: Option<String>,
    /// Live: the stages of the latest operator target's way to the arm, from the first tick
    /// that used it; `null` before one has (and in trace sessions).
    pub latency: Option<Latency>,
    /// The lane is connected to its arm and `reached` is the arm's state (before the first
    /// tick: where it stands), so the session's reference can start from its tool.
    #[serde(skip)]
    pub connected: bool,
    /// The tick whose order the lane carried out last: viewers get the lanes at one tick.
    #[serde(skip)]
    pub tick: Option<u64>,
}

/// One tick's instruction to a lane.
#[derive(Debug, Clone, Copy)]
pub(super) struct TickOrder {
    pub p_d: Point3<f64>,
    /// p_d one period on, for scoring the state reached; `None` for live: read the operator's
    /// target after the tick.
    pub p_d_next: Option<Point3<f64>>,
    pub hold: bool,
    /// When the metronome gave the order: one found older than two periods is stale.
    pub issued: Instant,
    /// Live: when the server received the operator's target this tick's reference follows,
    /// and how long it took from the page's input to get there (where stamped).
    pub target_at: Option<Instant>,
    pub target_age_ms: Option<f64>,
    /// The tick's number in the session.
    pub k: u64,
}

/// How long a live target took to reach the arm, stage by stage (ms), for the first tick whose
/// command was computed from it (each tick uses the freshest target; one a newer target
/// replaced before any tick read it is never used): from its arrival at the server to that
/// tick (the next one, up to one period at `[live] rate_hz`; a learned policy's next τs tick),
/// from that tick's order to the lane taking it, the controller, and handing the command to the
/// link (on a real arm, the line written to its script port; on a simulated one, before the
/// tick's servo sub-step, which the shield filters), and then to the arm's first state after
/// it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Latency {
    /// From the input on the page (a key, the pointer, a camera frame) to the server, on the
    /// server's clock by the connection's offset; `null` for a target the page did not stamp.
    pub input_to_server_ms: Option<f64>,
    pub target_to_tick_ms: f64,
    pub tick_to_lane_ms: f64,
    pub controller_ms: f64,
    pub link_ms: f64,
    /// From the target's arrival to the command on the link.
    pub total_ms: f64,
    /// After the total: from the command on the link to the arm's state the lane reads after
    /// it (a simulated arm: its servo sub-step on the command, the shield filtering in it; a
    /// real arm: its newest state packet, the lane paced by the metronome, not by the link).
    pub link_to_arm_ms: f64,
}

/// At most this many missed ticks are made up at once (a second at 500 Hz).
const MAX_CATCH_UP_TICKS: usize = 500;

pub(super) struct Lane {
    pub orders: SyncSender<TickOrder>,
    pub frame: Arc<Mutex<LaneFrame>>,
    pub missed: u64,
    pub thread: Option<JoinHandle<()>>,
}

pub(super) fn spawn_lane(
    index: usize,
    kind: ControllerKind,
    controllers: &Controllers,
    setup: &Setup,
    context: &SessionContext,
    halt: &Halt,
    shielded: bool,
) -> std::io::Result<Lane> {
    // Orders queue for as long as a command lives: a lane that lost a few ticks to the scheduler
    // takes each in turn (every lane of a session steps through the same orders), one further
    // behind misses ticks. One at τs.
    let queued = (COMMAND_LIFE_MIN_S / setup.period() - 1e-9).ceil().max(1.0) as usize;
    let (orders, inbox) = mpsc::sync_channel::<TickOrder>(queued);
    let setup = setup.clone();
    let home = setup.params.episode.home;
    let tool = setup.arm.tool_position(&home);
    let frame = Arc::new(Mutex::new(LaneFrame {
        lane: index,
        controller: kind,
        reached: StepRecord::at_rest(0.0, home, tool, tool),
        figures: RunningFigures::default(),
        held: true,
        missed_ticks: 0,
        overruns: 0,
        shielded,
        shield_spheres: Vec::new(),
        box_centers: setup.scene.boxes.iter().map(|b| b.center).collect(),
        error: None,
        latency: None,
        connected: false,
        tick: None,
    }));
    let controller = controllers.build_real_time(kind);
    let operator = context.operator.clone();
    let published = frame.clone();
    let robot = context.robot.clone();
    let seat = context.robot_seat.clone();
    let halt = halt.clone();
    let thread = std::thread::Builder::new()
        .name(format!("lane-{index}-{kind}"))
        .spawn(move || {
            crate::realtime::raise_current_thread();
            let spec = robot;
            // One lane at a time talks to a real arm: wait until the last session's has let go.
            let _seat = spec.is_real_time().then(|| lock(&seat));
            if halt.is_set() {
                return;
            }
            match setup.open_link(&spec, shielded, Some(&halt)) {
                Ok(link) => {
                    // The metronome paces the lane: a real arm's link must not wait out periods
                    // of its own clock besides.
                    let mut link = HaltedLink::new(link, halt.clone());
                    link.paced_by_caller();
                    let simulated = !spec.is_real_time();
                    run_lane(
                        setup,
                        controller,
                        Box::new(link),
                        simulated,
                        inbox,
                        operator,
                        published,
                        halt,
                    )
                }
                Err(e) => {
                    lock(&published).error = Some(format!("cannot connect to the arm{}: {e}", spec.whereabouts()));
                }
            }
        })?;
    Ok(Lane {
        orders,
        frame,
        missed: 0,
        thread: Some(thread),
    })
}

/// A lane's control thread: one episode, a step per order, until the orders stop. A simulated
/// arm (`simulated`: its time passes only when the lane ticks it) is held through the ticks the
/// lane missed once they add up to [`COMMAND_LIFE_MIN_S`], as a real arm's command lapses and the
/// arm stops while nobody commands it, and its clock keeps up with the session's.
#[allow(clippy::too_many_arguments)]
fn run_lane(
    setup: crate::config::Setup,
    mut controller: Box<dyn crate::control::Controller>,
    mut link: Box<dyn RobotLink>,
    simulated: bool,
    inbox: Receiver<TickOrder>,
    operator: Arc<Mutex<Operator>>,
    frame: Arc<Mutex<LaneFrame>>,
    halt: Halt,
) {
    let period = setup.period();
    // An order is picked up within a period (the lane may be finishing the last tick); two mean
    // it waited in the channel while the lane could not take it (at 500 Hz, 20 ms: a lane that
    // lost a few ticks to the scheduler runs on).
    let stale_after = Duration::from_secs_f64((2.0 * period).max(COMMAND_LIFE_MIN_S));
    let targets = setup.params.targets;
    let table_height = setup.scene.table.map(|t| t.height);
    // A command later than its tick, and than a command lives, is stale: a stop goes instead.
    let deadline = period.max(COMMAND_LIFE_MIN_S);
    let mut episode = Episode::start(&setup, controller.as_mut(), link.as_mut()).with_deadline(deadline);
    {
        let mut f = lock(&frame);
        let tool = episode.tool_position();
        let state = episode.state();
        f.reached = StepRecord::at_rest(state.t, state.q, tool, tool);
        f.connected = true;
    }
    let mut tally = Tally::running();
    // Scored every τs whatever the tick (the running figures are the paper's).
    let mut grid = ScoringGrid::every(setup.scoring_period());
    let mut placed_seen = 0;
    let mut target_seen = None;
    let mut last_order: Option<Instant> = None;
    while let Ok(mut order) = inbox.recv() {
        // A real arm's time passes whatever the lane does: orders that queued while it was busy
        // are history, and the newest is the one to carry out.
        if !simulated {
            while let Ok(newer) = inbox.try_recv() {
                order = newer;
            }
        }
        let taken = Instant::now();
        if simulated && let Some(previous) = last_order.replace(order.issued) {
            let gap = order.issued.saturating_duration_since(previous).as_secs_f64();
            if gap > COMMAND_LIFE_MIN_S {
                let missed = ((gap / period).round() as usize)
                    .saturating_sub(1)
                    .min(MAX_CATCH_UP_TICKS);
                for _ in 0..missed {
                    if let Err(e) = episode.hold() {
                        lock(&frame).error = Some(e.to_string());
                        break;
                    }
                }
            }
        }
        // Boxes the operator dragged since the last tick.
        let placed = {
            let operator = lock(&operator);
            (operator.placed.generation != placed_seen).then(|| operator.placed.clone())
        };
        if let Some(placed) = placed {
            for (index, p) in placed.boxes.iter().enumerate() {
                if let Some(p) = p.filter(|p| p.generation > placed_seen) {
                    episode.place_box(index, p.center, p.velocity);
                }
            }
            placed_seen = placed.generation;
        }
        // A halted session only stops; an order that waited two periods (the lane was connecting,
        // or stalled) is out of date and is not executed late.
        if order.hold || halt.is_set() || order.issued.elapsed() > stale_after {
            match episode.hold() {
                Ok(state) => {
                    let mut f = lock(&frame);
                    // Still scored against the last reference: a held arm shows its error.
                    let held = StepRecord::at_rest(state.t, state.q, episode.tool_position(), f.reached.p_d);
                    f.reached = StepRecord {
                        d_o: f.reached.d_o,
                        reference_clearance_m: f.reached.reference_clearance_m,
                        collision: f.reached.collision,
                        compute_us: f.reached.compute_us,
                        watch: f.reached.watch,
                        ..held
                    };
                    f.held = true;
                    f.tick = Some(order.k);
                    f.box_centers.clear();
                    f.box_centers.extend(episode.scene_now().boxes.iter().map(|b| b.center));
                }
                Err(e) => {
                    lock(&frame).error = Some(e.to_string());
                    break;
                }
            }
            continue;
        }
        // Live: the state reached is scored against the operator's target after the tick, bounded
        // as the metronome bounds it.
        let reached = || {
            order.p_d_next.unwrap_or_else(|| {
                let target = lock(&operator).target;
                targets.live_reference(&order.p_d, &target, table_height, period)
            })
        };
        let step = episode.step(order.p_d, reached);
        let stepped = Instant::now();
        // The first tick whose command was computed from a new target (a learned policy's
        // next τs tick; every other controller's next tick): its way to the link, stage by stage.
        let latency = match (order.target_at, episode.last_command_sent()) {
            (Some(arrived), Some(sent)) if target_seen != Some(arrived) && sent >= taken => {
                target_seen = Some(arrived);
                Some(latency(
                    arrived,
                    &order,
                    [taken, sent, stepped],
                    step.as_ref().map_or(0.0, |r| r.compute_us),
                ))
            }
            _ => None,
        };
        match step {
            Ok(record) => {
                if grid.reached(record.t) {
                    tally.add(&record);
                }
                let spheres = record
                    .intervention
                    .map(|i| constraining_spheres(&setup, &record.q, i.constraining))
                    .unwrap_or_default();
                let mut f = lock(&frame);
                f.reached = record;
                f.shield_spheres = spheres;
                f.figures = tally.figures();
                f.overruns = episode.overruns();
                f.held = false;
                f.tick = Some(order.k);
                if latency.is_some() {
                    f.latency = latency;
                }
                f.box_centers.clear();
                f.box_centers.extend(episode.scene_now().boxes.iter().map(|b| b.center));
            }
            Err(e) => {
                lock(&frame).error = Some(e.to_string());
                break;
            }
        }
    }
    if let Err(e) = episode.stop() {
        tracing::error!("could not stop the arm of a lane: {e}");
    }
}

/// The stages of a target that `arrived` at the server, read by the tick of `order`, taken by
/// the lane at `taken`, computed on for `compute_us`, handed to the link at `sent` and the arm's
/// state after it read at `stepped`.
fn latency(arrived: Instant, order: &TickOrder, [taken, sent, stepped]: [Instant; 3], compute_us: f64) -> Latency {
    let ms = |later: Instant, earlier: Instant| later.saturating_duration_since(earlier).as_secs_f64() * 1e3;
    let controller_ms = compute_us / 1e3;
    Latency {
        input_to_server_ms: order.target_age_ms,
        target_to_tick_ms: ms(order.issued, arrived),
        tick_to_lane_ms: ms(taken, order.issued),
        controller_ms,
        link_ms: (ms(sent, taken) - controller_ms).max(0.0),
        total_ms: ms(sent, arrived),
        link_to_arm_ms: ms(stepped, sent),
    }
}

/// The cover spheres of `mask` (one bit per sphere index) at `q`: centre and radius.
fn constraining_spheres(setup: &Setup, q: &JointVector, mask: u64) -> Vec<[f64; 4]> {
    if mask == 0 {
        return Vec::new();
    }
    let pose = setup.arm.pose(q);
    setup
        .shield_cover
        .world_spheres(&pose)
        .enumerate()
        .filter(|(i, _)| *i < 64 && mask & (1 << i) != 0)
        .map(|(_, (c, r))| [c.x, c.y, c.z, r])
        .collect()
}
