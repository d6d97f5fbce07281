//! ROS 2 interoperability in pure Rust: a ROS 2 node (the `ros2-client` crate over RustDDS; no
//! ROS install, no C middleware) that makes shared-control a citizen of a ROS 2 graph.
//!
//! - [`bridge`]: `serve --ros2`. The console's running session on the graph: `/joint_states` and
//!   the tool pose of its first lane, a status, the scene as markers for RViz, and a live
//!   reference from `/shared_control/target` that drives the session as the console's own
//!   operator does (the same lease, slew limit and workspace clamp), held when its publisher
//!   falls silent for [`TARGET_TIMEOUT`], as MoveIt Servo's command timeout does.
//! - [`msgs`]: the message types, as serde structs.
//!
//! Topics and QoS (names under the node's namespace, `/` by default):
//!
//! | topic | type | direction | QoS |
//! |---|---|---|---|
//! | `joint_states` | `sensor_msgs/JointState` | out | reliable, volatile, keep last 1 |
//! | `shared_control/tool_pose` | `geometry_msgs/PoseStamped` | out | reliable, volatile, keep last 1 |
//! | `shared_control/target` | `geometry_msgs/PoseStamped` | in | best effort, keep last 1 |
//! | `shared_control/status` | `diagnostic_msgs/DiagnosticArray` | out | reliable, volatile, keep last 1 |
//! | `shared_control/scene` | `visualization_msgs/MarkerArray` | out | reliable, transient local, keep last 1 |
//!
//! A reliable publisher matches reliable and best-effort subscribers alike (RViz,
//! `robot_state_publisher`, `ros2 topic echo` with either); a best-effort subscription accepts
//! every publisher (a teleop node with sensor-data QoS as well as `ros2 topic pub`). The scene is
//! transient local so that an RViz started later still gets it. Publishers never wait: a full
//! send window drops the sample (the next tick's replaces it).
//!
//! DDS has no access control here (ROS 2 security is not enabled): anyone on the domain may
//! publish targets. The lease still keeps the console's operator and the ROS publisher from
//! driving at once, and every target is checked and slew-limited as the console's are.

pub mod bridge;
pub mod msgs;

use std::time::Duration;

use ros2_client::{Context, ContextOptions, Name, Node, NodeName, NodeOptions};

/// A ROS target publisher silent for this long is lost: the arms hold (MoveIt Servo's
/// `incoming_command_timeout` is 0.1 s as well).
pub const TARGET_TIMEOUT: Duration = Duration::from_millis(100);

/// Where on the ROS 2 graph the node lives.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ros2Options {
    /// The DDS domain (`ROS_DOMAIN_ID`), 0–232.
    pub domain_id: u16,
    /// The node's namespace, absolute (`/`, `/cell1`): every topic is under it.
    pub namespace: String,
}

impl Default for Ros2Options {
    fn default() -> Self {
        Self {
            domain_id: 0,
            namespace: "/".to_owned(),
        }
    }
}

/// Why the ROS 2 node could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum Ros2Error {
    #[error("cannot join ROS 2 domain {domain}: {message}")]
    Domain { domain: u16, message: String },
    #[error("the ROS 2 name `{name}` is not valid: {message}")]
    Name { name: String, message: String },
    #[error("cannot create the ROS 2 node: {0}")]
    Node(String),
    #[error("cannot create the ROS 2 topic `{topic}`: {message}")]
    Topic { topic: String, message: String },
    #[error("cannot start the ROS 2 bridge thread: {0}")]
    Thread(String),
}

impl Ros2Options {
    /// Checks the domain id and the namespace.
    pub fn checked(self) -> Result<Self, Ros2Error> {
        if self.domain_id > 232 {
            return Err(Ros2Error::Domain {
                domain: self.domain_id,
                message: "ROS 2 domain ids are 0 to 232".to_owned(),
            });
        }
        // ROS 2's rules for a namespace: absolute, tokens of letters, digits and `_` (not
        // starting with a digit), one `/` between them.
        let tokens_ok = self
            .namespace
            .trim_start_matches('/')
            .trim_end_matches('/')
            .split('/')
            .filter(|_| self.namespace != "/")
            .all(|t| {
                t.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                    && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            });
        if !self.namespace.starts_with('/') || !tokens_ok {
            return Err(Ros2Error::Name {
                name: self.namespace.clone(),
                message: "a namespace starts with `/` and has names of letters, digits and `_` between single slashes"
                    .to_owned(),
            });
        }
        NodeName::new(&self.namespace, NODE_NAME).map_err(|e| Ros2Error::Name {
            name: self.namespace.clone(),
            message: e.to_string(),
        })?;
        Ok(self)
    }

    /// A topic name under the node's namespace: `relative` is e.g. `joint_states` or
    /// `shared_control/target`.
    pub fn topic(&self, relative: &str) -> Result<Name, Ros2Error> {
        let (dir, base) = relative.rsplit_once('/').unwrap_or(("", relative));
        let namespace = match (self.namespace.trim_end_matches('/'), dir) {
            ("", "") => "/".to_owned(),
            (ns, "") => ns.to_owned(),
            (ns, dir) => format!("{ns}/{dir}"),
        };
        Name::new(&namespace, base).map_err(|e| Ros2Error::Name {
            name: format!("{namespace}/{base}"),
            message: e.to_string(),
        })
    }

    /// Joins the domain and creates the node.
    pub fn node(&self) -> Result<(Context, Node), Ros2Error> {
        let context =
            Context::with_options(ContextOptions::new().domain_id(self.domain_id)).map_err(|e| Ros2Error::Domain {
                domain: self.domain_id,
                message: e.to_string(),
            })?;
        let name = NodeName::new(&self.namespace, NODE_NAME).map_err(|e| Ros2Error::Name {
            name: self.namespace.clone(),
            message: e.to_string(),
        })?;
        let node = context
            .new_node(name, NodeOptions::new().enable_rosout(false))
            .map_err(|e| Ros2Error::Node(e.to_string()))?;
        Ok((context, node))
    }
}

/// The node's name on the graph.
pub const NODE_NAME: &str = "shared_control";
