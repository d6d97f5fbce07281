//! [`Ros2Link`]: an arm driven through ROS 2 (`--robot ros2`), as `ur_robot_driver` offers one:
//! its state read from `/joint_states` (by joint name, best effort as the driver publishes it),
//! its joint speeds sent as `std_msgs/Float64MultiArray` on `/forward_velocity_controller/commands`
//! (`ros2_control`'s forward command controller; reliable), both under the node's namespace.
//!
//! The same guarantees as the RTDE link: every command passes the link's [`CommandPipe`] before
//! it leaves; with a [`CommandFilter`] (the safety shield) the tick's command is re-checked at
//! every joint-state message and sent again when the filtered command changes; a state stream
//! silent for two periods (and 50 ms at least) is a lost connection; and [`RobotLink::stop`] brings the arm to rest
//! within the acceleration limits by sending decreasing speeds (the forward controller holds the
//! last command it got, so a stop must be sent, not left to lapse).

use std::time::{Duration, Instant};

use ros2_client::qos::Durability;
use ros2_client::{Context, Node, Publisher, QosProfile, Subscription};

use super::{
    ArmState, CommandFilter, CommandPipe, Halt, Intervention, LinkError, LinkReport, RobotLink, STATE_SILENCE_MIN_S,
    Window,
};
use crate::robot::{JointLimits, JointVector};
use crate::ros2::msgs::{Float64MultiArray, JointState};
use crate::ros2::{Complaints, Ros2Options, published, publisher, subscription};
use crate::scene::Scene;

/// How long `connect` waits for the arm's first joint state.
const FIRST_STATE_TIMEOUT: Duration = Duration::from_secs(5);
/// How often the link looks for a new joint state while it waits.
const POLL: Duration = Duration::from_micros(500);
/// A filtered command that differs from the last one sent by less than this (rad/s, any joint)
/// is not sent again.
const RESEND_TOLERANCE: f64 = 1e-4;

/// The arm on a ROS 2 graph.
pub struct Ros2Link {
    states: Subscription<JointState>,
    commands: Publisher<Float64MultiArray>,
    /// Our joints' names, in our order; a state message may list them in any order.
    names: Vec<String>,
    pipe: CommandPipe,
    halt: Option<Halt>,
    period: Duration,
    opened: Instant,
    next_tick: Instant,
    latest: ArmState,
    received: Instant,
    complaints: Complaints,
    _node: Node,
    _context: Context,
}

impl Ros2Link {
    /// Joins the domain and waits (up to 5 s) for a joint state that names every joint in
    /// `names` (the arm's, in its order).
    pub fn connect(
        options: &Ros2Options,
        names: &[String],
        limits: JointLimits,
        period: f64,
        filter: Option<Box<dyn CommandFilter>>,
        halt: Option<Halt>,
    ) -> Result<Self, LinkError> {
        let failed = |e: crate::ros2::Ros2Error| LinkError::Disconnected(e.to_string());
        let (context, mut node) = options.node().map_err(failed)?;
        let states = subscription(
            &mut node,
            options,
            "joint_states",
            ("sensor_msgs", "JointState"),
            QosProfile::subscription_default(),
        )
        .map_err(failed)?;
        let commands = publisher(
            &mut node,
            options,
            "forward_velocity_controller/commands",
            ("std_msgs", "Float64MultiArray"),
            published(Durability::Volatile),
        )
        .map_err(failed)?;
        let now = Instant::now();
        let mut link = Self {
            states,
            commands,
            names: names.to_vec(),
            pipe: CommandPipe::new(limits, filter),
            halt,
            period: Duration::from_secs_f64(period),
            opened: now,
            next_tick: now,
            latest: ArmState {
                t: 0.0,
                q: JointVector::zeros(),
                qd: JointVector::zeros(),
            },
            received: now,
            complaints: Complaints::default(),
            _node: node,
            _context: context,
        };
        let deadline = now + FIRST_STATE_TIMEOUT;
        while !link.poll_states() {
            if Instant::now() > deadline {
                return Err(LinkError::Disconnected(format!(
                    "no {} naming the arm's joints ({}) in {} s on ROS 2 domain {}",
                    options
                        .topic("joint_states")
                        .map_or_else(|_| "joint_states".to_owned(), |n| n.to_string()),
                    link.names.join(", "),
                    FIRST_STATE_TIMEOUT.as_secs(),
                    options.domain_id
                )));
            }
            std::thread::sleep(POLL);
        }
        link.next_tick = Instant::now();
        Ok(link)
    }

    /// Takes every joint state that arrived; true when one of them was the arm's.
    fn poll_states(&mut self) -> bool {
        let mut fresh = false;
        loop {
            match self.states.take() {
                Ok(Some((message, _))) => match self.arm_state(&message) {
                    Ok(state) => {
                        self.latest = state;
                        self.received = Instant::now();
                        fresh = true;
                    }
                    Err(why) => self.complaints.warn("joint state", Instant::now(), || why),
                },
                Ok(None) => return fresh,
                Err(e) => self.complaints.warn("malformed", Instant::now(), || {
                    format!("a joint state that does not decode ({e}); dropped")
                }),
            }
        }
    }

    /// Our joints' positions and speeds from a message that names them (a driver may publish
    /// more joints, a gripper's say, in any order). A message without speeds reads as at rest.
    fn arm_state(&self, message: &JointState) -> Result<ArmState, String> {
        let mut q = JointVector::zeros();
        let mut qd = JointVector::zeros();
        for (i, name) in self.names.iter().enumerate() {
            let k = message
                .name
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| format!("a joint state without `{name}`; dropped"))?;
            q[i] = *message.position.get(k).ok_or_else(|| {
                format!(
                    "a joint state with {} names but {} positions; dropped",
                    message.name.len(),
                    message.position.len()
                )
            })?;
            qd[i] = message.velocity.get(k).copied().unwrap_or(0.0);
        }
        if !(q.iter().chain(qd.iter()).all(|v| v.is_finite())) {
            return Err("a joint state that is not finite; dropped".to_owned());
        }
        Ok(ArmState {
            t: self.opened.elapsed().as_secs_f64(),
            q,
            qd,
        })
    }

    /// The latest state, or why the arm is lost.
    fn checked(&self) -> Result<ArmState, LinkError> {
        let age = self.received.elapsed();
        // Two periods, and at a fast tick no less than STATE_SILENCE_MIN_S (a state late by a
        // scheduler's hiccup is not a lost arm).
        if age > (2 * self.period).max(Duration::from_secs_f64(STATE_SILENCE_MIN_S)) {
            return Err(LinkError::Disconnected(format!(
                "no /joint_states from the arm for {} ms",
                age.as_millis()
            )));
        }
        Ok(self.latest)
    }

    fn send(&mut self, u: &JointVector) -> Result<(), LinkError> {
        self.commands
            .publish(Float64MultiArray {
                data: u.iter().copied().collect(),
                ..Float64MultiArray::default()
            })
            .map_err(|e| LinkError::Disconnected(format!("cannot publish the joint speeds: {e}")))
    }
}

impl RobotLink for Ros2Link {
    fn state(&self) -> ArmState {
        self.latest
    }

    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        let state = self.checked()?;
        let u = self
            .pipe
            .begin_tick(qd, &state.q, Window::every(self.period.as_secs_f64()));
        self.send(&u)?;
        Ok(u)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        self.next_tick += self.period;
        let mut last_state = self.received;
        while Instant::now() < self.next_tick {
            if self.poll_states() && !self.halt.as_ref().is_some_and(Halt::is_set) {
                // The shield (if any) re-checks the tick's command against each new state.
                let dt = self
                    .received
                    .saturating_duration_since(last_state)
                    .as_secs_f64()
                    .max(1e-4);
                last_state = self.received;
                let window = Window {
                    since_last: dt,
                    runs_for: self.period.as_secs_f64(),
                    next_check: dt,
                };
                let q = self.latest.q;
                if let Some(u) = self.pipe.recheck(&q, window, RESEND_TOLERANCE) {
                    self.send(&u)?;
                }
            }
            std::thread::sleep(POLL);
        }
        if Instant::now() > self.next_tick + self.period {
            // Far behind (the machine stalled): count periods from now.
            self.next_tick = Instant::now();
        }
        self.poll_states();
        self.checked()
    }

    fn stop(&mut self) -> Result<(), LinkError> {
        // Decreasing speeds, each within the acceleration limit of the last, until at rest.
        let started = Instant::now();
        let period = self.period.as_secs_f64();
        while self.pipe.sent().amax() > 0.0 {
            let q = self.latest.q;
            let u = self.pipe.brake(&q, period);
            self.send(&u)?;
            if started.elapsed() > Duration::from_secs(5) {
                break;
            }
            std::thread::sleep(self.period);
            self.poll_states();
        }
        self.pipe.stop();
        Ok(())
    }

    fn intervention(&self) -> Option<Intervention> {
        self.pipe.intervention()
    }

    fn observe_scene(&mut self, now: &Scene) {
        self.pipe.observe_scene(now);
    }

    fn report(&self) -> LinkReport {
        LinkReport {
            shield: self.pipe.figures(),
            packets: None,
        }
    }
}
