//! The connection to an arm, simulated or real. A link knows nothing of the controller that
//! drives it; every command it passes on goes through the one [`CommandPipe`] (clamp → filter →
//! clamp: inside the joint speed, acceleration and position limits whatever the filter does),
//! and [`RobotLink::stop`] brings the arm to rest. [`LinkSpec::open`] is the one place a link is
//! opened, with or without a filter.

mod estop;
mod limiter;
mod pipe;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod rtde;
mod sim;

pub use estop::{EstopEpoch, EstopLatch, Halt, HaltedLink};
pub use limiter::CommandLimiter;
pub use pipe::{CommandFilter, CommandPipe, FilterFigures, Window};
pub use sim::{SUBSTEPS, SimLink};

use std::sync::Arc;

use crate::robot::{Arm, JointVector};
use crate::scene::Scene;
use crate::sim::ServoParams;
use rtde::{PacketFigures, RobotAddress, RtdeLink};

/// The shortest a command lives (s): a tick's `speedj` line runs for two periods and at least
/// this long before a real arm decelerates by itself, and a live lane counts an order or a
/// command as stale only past it. At τs = 50 ms two periods are longer; at a 500 Hz tick it
/// lets the loop lose a few ticks to the scheduler without braking the arm.
pub const COMMAND_LIFE_MIN_S: f64 = 0.02;

/// The shortest silence of an arm's state stream (s) that counts as a lost arm: two periods, and
/// no less than this at a fast tick. Longer than a command lives: the arm has stopped itself by
/// then, and a loaded machine may deliver a packet that late without the arm being gone.
pub const STATE_SILENCE_MIN_S: f64 = 0.05;

/// What a link drives: the arm (its limits bound every command), the servo model a simulated
/// arm follows, the control period and where a simulated arm starts.
#[derive(Clone)]
pub struct ArmSetup {
    pub arm: Arc<Arm>,
    pub servo: ServoParams,
    /// τs (s).
    pub period: f64,
    /// The home configuration (rad).
    pub home: JointVector,
}

/// Which arm a driver commands: the simulated UR5 in this process, a UR controller (a real
/// arm, URSim, `sim-robot`) over RTDE, or an arm on a ROS 2 graph (`ur_robot_driver` with its
/// forward velocity controller). Decided and opened in this one place for every driver.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum LinkSpec {
    #[default]
    Sim,
    Rtde(RobotAddress),
    #[cfg(feature = "ros2")]
    Ros2(crate::ros2::Ros2Options),
}

impl LinkSpec {
    /// A real arm runs in real time: its commands must be in time for their tick (the
    /// simulator waits for the controller, so offline results never depend on the machine).
    pub fn is_real_time(&self) -> bool {
        !matches!(self, Self::Sim)
    }

    /// How often the arm can be commanded (Hz): a UR controller's state rate, asked over RTDE
    /// (500 Hz on an e-Series, 125 on a CB3; 125, every UR's, when it does not answer);
    /// `None` where the driver takes commands at any rate (the simulator, a ROS 2 graph).
    pub fn command_rate_hz(&self) -> Option<f64> {
        match self {
            Self::Sim => None,
            Self::Rtde(address) => Some(rtde::client::state_rate_hz(address).unwrap_or_else(|e| {
                tracing::warn!(
                    "cannot ask the controller at {} its state rate ({e}); assuming 125 Hz, every UR's",
                    address.host
                );
                125.0
            })),
            #[cfg(feature = "ros2")]
            Self::Ros2(_) => None,
        }
    }

    /// Where the arm is, for messages: empty for the simulator.
    pub fn whereabouts(&self) -> String {
        match self {
            Self::Sim => String::new(),
            Self::Rtde(address) => format!(" at ur://{}", address.host),
            #[cfg(feature = "ros2")]
            Self::Ros2(options) => format!(" on ROS 2 domain {} under {}", options.domain_id, options.namespace),
        }
    }

    /// Opens the link to the arm of `setup`: the simulated arm at rest at home, or a connection
    /// to the controller (which may take seconds, or fail with the reason). With a `filter` (the
    /// safety shield), the tick's command is re-checked at the rate the arm is commanded: a
    /// simulated arm's [`SUBSTEPS`] sub-steps, a real arm's every state. Once `halt` is set the
    /// filter sends nothing of its own between ticks (the caller's [`HaltedLink`] stops the arm).
    pub fn open(
        &self,
        setup: &ArmSetup,
        filter: Option<Box<dyn CommandFilter>>,
        halt: Option<&Halt>,
    ) -> Result<Box<dyn RobotLink>, LinkError> {
        match self {
            Self::Sim => Ok(Box::new(SimLink::for_setup(setup, filter))),
            Self::Rtde(address) => Ok(Box::new(RtdeLink::connect(
                address,
                setup.arm.limits().clone(),
                setup.period,
                filter,
                halt.cloned(),
            )?)),
            #[cfg(feature = "ros2")]
            Self::Ros2(options) => Ok(Box::new(ros2::Ros2Link::connect(
                options,
                setup.arm.joint_names(),
                setup.arm.limits().clone(),
                setup.period,
                filter,
                halt.cloned(),
            )?)),
        }
    }
}

/// What the arm reports at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState {
    /// Time since the link was opened (s).
    pub t: f64,
    /// Joint positions (rad).
    pub q: JointVector,
    /// Joint speeds (rad/s).
    pub qd: JointVector,
}

/// Why a link could not read or command the arm.
#[derive(Debug, thiserror::Error)]
pub enum LinkError {
    #[error("connection to the arm lost: {0}")]
    Disconnected(String),
    /// The arm cannot move: a protective or emergency stop, or no program running.
    #[error("the arm is stopped: {0}")]
    Fault(String),
    /// The arm cannot be driven as asked (e.g. faster than its controller's rate).
    #[error("{0}")]
    Unsupported(String),
}

/// What a filter between the controller and the arm (the safety shield) did during one control
/// period: for the console's plot, the drawn spheres and the recordings.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Intervention {
    /// Commands checked in the period (sub-steps or state packets), and those changed.
    pub checks: u32,
    pub modified: u32,
    /// The largest change ‖u − u_nom‖ (rad/s); 0 when none.
    pub correction_max: f64,
    /// The smallest clearance h of the filter's own model (m); `None` with nothing near.
    pub min_h_m: Option<f64>,
    /// The tool was held back at some point (no motion towards the reference was safe).
    pub held_back: bool,
    /// The arm's cover spheres whose barrier bound the command, one bit per sphere index.
    pub constraining: u64,
}

/// A link's own figures over an episode, each under its name in a summary's reports.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct LinkReport {
    /// What the filter in the link (the safety shield) did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shield: Option<FilterFigures>,
    /// How a real arm's state stream kept up, with a filter re-checking every packet.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub packets: Option<PacketFigures>,
}

/// One arm, ticked by the episode loop every control period.
pub trait RobotLink: Send {
    /// The latest state of the arm.
    fn state(&self) -> ArmState;

    /// Sends a joint-speed reference q̇_d, clamped to the joint speed, acceleration and
    /// position limits first. Returns the command that was actually sent.
    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError>;

    /// Lets one control period pass (a simulated link integrates it, a real one waits for the
    /// next state) and returns the new state.
    fn tick(&mut self) -> Result<ArmState, LinkError>;

    /// Brings the arm to a controlled stop (decelerating within the acceleration limits).
    fn stop(&mut self) -> Result<(), LinkError>;

    /// Figures of this link's own for the episode summary.
    fn report(&self) -> LinkReport {
        LinkReport::default()
    }

    /// What a filter in the link did during the last period; `None` without one.
    fn intervention(&self) -> Option<Intervention> {
        None
    }

    /// The obstacles where they are as this period begins (each box with its velocity then),
    /// for a filter in the link that keeps the arm clear of them; a plain link ignores them.
    fn observe_scene(&mut self, _now: &Scene) {}

    /// The caller paces the ticks (the console's metronome hands each one out): `tick` then
    /// returns the newest state at once rather than waiting out a period by the link's own
    /// clock, which would run out of phase with the caller's and send each command up to a
    /// period late. A link that waits for a reason of its own (a filter between states) keeps
    /// waiting.
    fn paced_by_caller(&mut self) {}
}
