//! `serve --ros2`: the console's running session on a ROS 2 graph, as the node `shared_control`
//! (names under its namespace, `/` by default):
//!
//! | topic | type | direction | QoS |
//! |---|---|---|---|
//! | `joint_states` | `sensor_msgs/JointState` (first lane; not with `--robot ros2`, whose driver publishes it) | out | reliable, volatile, keep last 1 |
//! | `shared_control/tool_pose` | `geometry_msgs/PoseStamped` | out | reliable, volatile, keep last 1 |
//! | `shared_control/target` | `geometry_msgs/PoseStamped` | in | best effort, keep last 1 |
//! | `shared_control/status` | `diagnostic_msgs/DiagnosticArray` | out | reliable, volatile, keep last 1 |
//! | `shared_control/scene` | `visualization_msgs/MarkerArray` | out | reliable, transient local, keep last 1 |
//!
//! The scene is transient local so that an RViz started later still gets it. DDS has no access
//! control here (ROS 2 security is not enabled): anyone on the domain may publish targets.
//!
//! One thread polls the target subscription and the session's latest tick every
//! millisecond: a target reaches the operator within a millisecond of its arrival, and the
//! joint states go out at the session's tick rate (20 Hz with the paper's τs).
//!
//! A target is taken as the console's own operator's: the bridge holds the operator lease while
//! its publisher streams (so a browser cannot drive at the same time, and it cannot take control
//! from a browser that holds it), every target is checked ([`checked_target`]) and then bounded
//! by the session's slew limit and workspace clamp, and the operator counts as lost
//! [`TARGET_TIMEOUT`] after the last message: the arms hold, as a released dead-man holds them.
//! A sample that does not decode, a frame the bridge does not know, or a refused target is
//! logged (once a second per kind) and dropped; nothing a publisher sends stops the bridge.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use nalgebra::{Point3, UnitQuaternion};
use ros2_client::qos::Durability;
use ros2_client::{Context, Node, Publisher, QosProfile, Subscription};
use tokio::sync::watch;

use super::Console;
use crate::live::{LiveTick, SessionState};
use crate::robot::{Arm, JointVector};
use crate::ros2::msgs::{
    ColorRgba, DiagnosticArray, DiagnosticStatus, Header, JointState, KeyValue, Marker, MarkerArray, Pose, PoseStamped,
    Vector3,
};
use crate::ros2::{Complaints, Ros2Error, Ros2Options, published, publisher, subscription};
use crate::scene::Scene;

/// How often the bridge looks for targets and ticks.
const POLL: Duration = Duration::from_millis(1);
/// The scene markers go out this often.
const SCENE_PERIOD: Duration = Duration::from_millis(100);
/// Samples taken from the target topic per poll at most (the latest wins anyway).
const MAX_TARGETS_PER_POLL: usize = 64;

/// A ROS target publisher silent for this long is lost: the arms hold (MoveIt Servo's
/// `incoming_command_timeout` is 0.1 s as well).
pub const TARGET_TIMEOUT: Duration = Duration::from_millis(100);

/// The frame the arm's poses are in: the UR controller's Base (the DH base frame).
pub const BASE_FRAME: &str = "base";

/// A target's position in the arm's Base frame, from the frame it names: `base` (or none) as is,
/// `base_link` (REP-103, x forward) turned by π about z, as ur_description relates them.
pub fn target_in_base(target: &PoseStamped) -> Result<Point3<f64>, String> {
    let p: Point3<f64> = target.pose.position.into();
    match target.header.frame_id.trim_start_matches('/') {
        "" | BASE_FRAME => Ok(p),
        "base_link" => Ok(Point3::new(-p.x, -p.y, p.z)),
        other => Err(format!(
            "a target in frame `{other}`: only `{BASE_FRAME}` and `base_link` are understood (no TF here); ignored"
        )),
    }
}

/// The running bridge; dropping it stops it.
pub struct ConsoleBridge {
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

/// What the graph is told of one arm: its joint states, its tool pose, and the scene around it
/// with the reference. The console's bridge tells it of the session's first lane; `run --ros2`
/// of its episode.
pub struct ArmTopics {
    /// `None` when the arm is on the graph already (`--robot ros2`): its driver publishes
    /// `/joint_states` itself.
    joint_states: Option<Publisher<JointState>>,
    tool_pose: Publisher<PoseStamped>,
    scene: Publisher<MarkerArray>,
    scene_sent: Option<Instant>,
}

/// One instant of an arm in its scene.
pub struct ArmInstant<'a> {
    pub q: &'a JointVector,
    /// The joint-speed command of the step (rad/s).
    pub qd: &'a JointVector,
    pub p_d: Point3<f64>,
    /// Where each box of the scene is now, in its order.
    pub box_centers: &'a [Point3<f64>],
}

impl ArmTopics {
    /// The arm's publishers on `node`; `/joint_states` only when `joint_states` (the arm is ours).
    pub fn create(node: &mut Node, options: &Ros2Options, joint_states: bool) -> Result<Self, Ros2Error> {
        let volatile = published(Durability::Volatile);
        Ok(Self {
            joint_states: joint_states
                .then(|| {
                    publisher(
                        node,
                        options,
                        "joint_states",
                        ("sensor_msgs", "JointState"),
                        volatile.clone(),
                    )
                })
                .transpose()?,
            tool_pose: publisher(
                node,
                options,
                "shared_control/tool_pose",
                ("geometry_msgs", "PoseStamped"),
                volatile,
            )?,
            scene: publisher(
                node,
                options,
                "shared_control/scene",
                ("visualization_msgs", "MarkerArray"),
                published(Durability::TransientLocal),
            )?,
            scene_sent: None,
        })
    }

    /// Publishes the arm at `now`: joint states and tool pose every call, the scene at 10 Hz
    /// (its reference marker moves with every step).
    pub fn publish(&mut self, arm: &Arm, scene: &Scene, at: &ArmInstant, header: &Header, now: Instant) {
        // A full send window (a stalled subscriber) drops this sample; the next replaces it.
        if let Some(publisher) = &self.joint_states {
            let _ = publisher.publish(JointState {
                // As ur_robot_driver's joint_state_broadcaster: no frame, the joints by name.
                header: Header {
                    frame_id: String::new(),
                    ..header.clone()
                },
                name: arm.joint_names().to_vec(),
                position: at.q.iter().copied().collect(),
                velocity: at.qd.iter().copied().collect(),
                effort: Vec::new(),
            });
        }
        let tool = arm.tool_pose(at.q);
        let _ = self.tool_pose.publish(PoseStamped {
            header: header.clone(),
            pose: Pose {
                position: Point3::from(tool.translation.vector).into(),
                orientation: tool.rotation.into(),
            },
        });
        if self
            .scene_sent
            .is_none_or(|sent| now.saturating_duration_since(sent) >= SCENE_PERIOD)
        {
            let _ = self.scene.publish(scene_markers(scene, at.box_centers, at.p_d, header));
            self.scene_sent = Some(now);
        }
    }
}

struct Topics {
    arm: ArmTopics,
    status: Publisher<DiagnosticArray>,
    target: Subscription<PoseStamped>,
}

struct Bridge {
    console: Arc<Console>,
    topics: Topics,
    ticks: watch::Receiver<Option<Arc<LiveTick>>>,
    /// The operator lease the bridge holds while its publisher streams.
    lease: Option<String>,
    holder: String,
    complaints: Complaints,
    /// Kept for the node's lifetime (dropping it leaves the domain).
    _node: Node,
    _context: Context,
}

impl ConsoleBridge {
    /// Joins the domain, creates the node and its topics, and starts the bridge thread.
    pub fn start(console: Arc<Console>, options: &Ros2Options) -> Result<Self, Ros2Error> {
        let (context, mut node) = options.node()?;
        // With the arm on the graph (`--robot ros2`) its driver publishes `/joint_states`.
        let ours = !console.station().drives_over_ros2();
        let topics = Topics {
            arm: ArmTopics::create(&mut node, options, ours)?,
            status: publisher(
                &mut node,
                options,
                "shared_control/status",
                ("diagnostic_msgs", "DiagnosticArray"),
                published(Durability::Volatile),
            )?,
            target: subscription(
                &mut node,
                options,
                "shared_control/target",
                ("geometry_msgs", "PoseStamped"),
                QosProfile::subscription_default(),
            )?,
        };
        let holder = format!("ROS 2 {}", options.topic("shared_control/target")?);
        let stop = Arc::new(AtomicBool::new(false));
        let bridge = Bridge {
            ticks: console.station().watch_ticks(),
            console,
            topics,
            lease: None,
            holder,
            complaints: Complaints::default(),
            _node: node,
            _context: context,
        };
        let running = stop.clone();
        let thread = std::thread::Builder::new()
            .name("ros2-bridge".to_owned())
            .spawn(move || bridge.run(&running))
            .map_err(|e| Ros2Error::Thread(e.to_string()))?;
        Ok(Self {
            stop,
            thread: Some(thread),
        })
    }
}

impl Drop for ConsoleBridge {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(thread) = self.thread.take()
            && thread.join().is_err()
        {
            tracing::error!("the ROS 2 bridge thread panicked");
        }
    }
}

impl Bridge {
    fn run(mut self, stop: &AtomicBool) {
        while !stop.load(Ordering::SeqCst) {
            let now = Instant::now();
            self.take_targets(now);
            if self.ticks.has_changed().unwrap_or(false) {
                let tick = self.ticks.borrow_and_update().clone();
                if let Some(tick) = tick {
                    self.publish(&tick, now);
                }
            }
            std::thread::sleep(POLL);
        }
        if let Some(lease) = self.lease.take() {
            self.console.authority().release(&lease);
        }
    }

    fn take_targets(&mut self, now: Instant) {
        let mut latest = None;
        for _ in 0..MAX_TARGETS_PER_POLL {
            match self.topics.target.take() {
                Ok(Some((target, _))) => latest = Some(target),
                Ok(None) => break,
                Err(e) => self.complaints.warn("malformed", now, || {
                    format!("a target sample that does not decode ({e}); dropped")
                }),
            }
        }
        if let Some(target) = latest {
            self.drive(&target, now);
        }
    }

    /// Makes `target` the operator's, as a console client's live target is.
    fn drive(&mut self, target: &PoseStamped, now: Instant) {
        let p = match target_in_base(target) {
            Ok(p) => p,
            Err(message) => return self.complaints.warn("frame", now, || message),
        };
        let authority = self.console.authority();
        if let Some(lease) = &self.lease
            && authority.renew(lease, now).is_err()
        {
            self.lease = None;
        }
        if self.lease.is_none() {
            match authority.claim(authority.access().token(), &self.holder, now) {
                Ok(lease) => {
                    tracing::info!("ROS 2: {} now drives the live session", self.holder);
                    self.lease = Some(lease);
                }
                Err(e) => {
                    return self
                        .complaints
                        .warn("authority", now, || format!("target refused: {e}"));
                }
            }
        }
        if let Err(message) = self.console.station().set_live_target(p, None, TARGET_TIMEOUT, now) {
            self.complaints.warn("target", now, || message);
        }
    }

    fn publish(&mut self, tick: &LiveTick, now: Instant) {
        let setup = self.console.station().setup();
        let Some(lane) = tick.lanes.first() else {
            return;
        };
        let header = Header::now(BASE_FRAME);
        let at = ArmInstant {
            q: &lane.reached.q,
            qd: &lane.reached.qd,
            p_d: tick.p_d,
            box_centers: &lane.box_centers,
        };
        self.topics.arm.publish(&setup.arm, &setup.scene, &at, &header, now);
        let _ = self.topics.status.publish(status(tick, &header));
    }
}

/// One `DiagnosticStatus` per lane: the controller (and who is in charge of a hybrid), whether
/// the shield is on and acting, the distance to the nearest obstacle, the tracking error, and
/// whether the arm is held; the level is ERROR on a lane error, a contact or the E-STOP, WARN
/// while held.
fn status(tick: &LiveTick, header: &Header) -> DiagnosticArray {
    let lanes = tick.lanes.iter().map(|lane| {
        let reached = &lane.reached;
        let tracking_m = (reached.p_e - reached.p_d).norm();
        let in_charge = reached.watch.map_or_else(
            || lane.controller.to_string(),
            |w| match w.in_charge {
                crate::control::InCharge::Policy => lane.controller.to_string(),
                crate::control::InCharge::Mpc => "mpc".to_owned(),
            },
        );
        let shield_active = reached.intervention.is_some_and(|i| i.modified > 0);
        let (level, message) = if let Some(error) = &lane.error {
            (DiagnosticStatus::ERROR, error.clone())
        } else if tick.estop {
            (DiagnosticStatus::ERROR, "E-STOP: the arm holds".to_owned())
        } else if reached.collision {
            (DiagnosticStatus::ERROR, "in contact with an obstacle".to_owned())
        } else if lane.held {
            let why = match tick.state {
                SessionState::Playing if !tick.operator_active => "no operator (no target for 0.1 s, or no heartbeat)",
                SessionState::Playing => "held",
                SessionState::Paused => "paused",
                SessionState::Finished => "finished",
                SessionState::Stopped => "stopped",
                SessionState::Failed => "failed",
            };
            (DiagnosticStatus::WARN, format!("held: {why}"))
        } else {
            (DiagnosticStatus::OK, "tracking".to_owned())
        };
        let value = |key: &str, value: String| KeyValue {
            key: key.to_owned(),
            value,
        };
        DiagnosticStatus {
            level,
            name: format!("shared_control: lane {} ({})", lane.lane + 1, lane.controller),
            message,
            hardware_id: format!("session {}", tick.session),
            values: vec![
                value("controller", lane.controller.to_string()),
                value("in_charge", in_charge),
                value("shield", if lane.shielded { "on" } else { "off" }.to_owned()),
                value("shield_active", shield_active.to_string()),
                value(
                    "obstacle_distance_m",
                    reached
                        .obstacle_distance()
                        .map_or_else(|| "none".to_owned(), |d| format!("{d:.4}")),
                ),
                value("tracking_error_m", format!("{tracking_m:.4}")),
                value("held", lane.held.to_string()),
                value("operator_active", tick.operator_active.to_string()),
                value("tick", tick.k.to_string()),
            ],
        }
    });
    DiagnosticArray {
        header: header.clone(),
        status: lanes.collect(),
    }
}

/// The scene for RViz: the table top, each box where it is, and the reference p_d, in `base`.
/// A DELETEALL first, so that boxes removed from the scene disappear.
fn scene_markers(scene: &Scene, box_centers: &[Point3<f64>], p_d: Point3<f64>, header: &Header) -> MarkerArray {
    let marker = |ns: &str, id: i32, kind: i32, center: Point3<f64>, size: Vector3, color: ColorRgba| Marker {
        header: header.clone(),
        ns: ns.to_owned(),
        id,
        kind,
        action: Marker::ADD,
        pose: Pose {
            position: center.into(),
            orientation: UnitQuaternion::identity().into(),
        },
        scale: size,
        color,
        ..Marker::default()
    };
    let mut markers = vec![Marker {
        header: header.clone(),
        action: Marker::DELETE_ALL,
        ..Marker::default()
    }];
    if let Some(table) = scene.table {
        // A 2 m square slab 2 cm thick whose top is the table's plane, centred under the base.
        markers.push(marker(
            "table",
            0,
            Marker::CUBE,
            Point3::new(0.0, 0.0, table.height - 0.01),
            Vector3 {
                x: 2.0,
                y: 2.0,
                z: 0.02,
            },
            ColorRgba {
                r: 0.82,
                g: 0.71,
                b: 0.55,
                a: 1.0,
            },
        ));
    }
    for (id, (obstacle, center)) in scene.boxes.iter().zip(box_centers).enumerate() {
        let mut m = marker(
            "boxes",
            i32::try_from(id).unwrap_or(i32::MAX),
            Marker::CUBE,
            *center,
            Vector3 {
                x: obstacle.size.x,
                y: obstacle.size.y,
                z: obstacle.size.z,
            },
            ColorRgba {
                r: 0.55,
                g: 0.6,
                b: 0.68,
                a: 0.9,
            },
        );
        m.text = obstacle.name.clone();
        markers.push(m);
    }
    markers.push(marker(
        "reference",
        0,
        Marker::SPHERE,
        p_d,
        Vector3 {
            x: 0.03,
            y: 0.03,
            z: 0.03,
        },
        ColorRgba {
            r: 1.0,
            g: 0.6,
            b: 0.0,
            a: 1.0,
        },
    ));
    MarkerArray { markers }
}
