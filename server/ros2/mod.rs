//! ROS 2 in pure Rust: the `ros2-client` crate over RustDDS (no ROS install, no C middleware).
//! This module holds what every ROS 2 part of shared-control shares: the node's domain and
//! namespace ([`Ros2Options`]), its message types ([`msgs`]), topic helpers with our QoS, and
//! rate-limited complaints about what peers send. Its users:
//!
//! - [`crate::api::ros2`]: `serve --ros2`, the console's running session on the graph;
//! - [`crate::link::ros2`]: `--robot ros2`, an arm driven through `ros2_control`'s forward
//!   velocity controller (as `ur_robot_driver` offers it) and read from its `/joint_states`.
//!
//! Publishers are reliable: that matches reliable and best-effort subscribers alike (RViz,
//! `robot_state_publisher`, `ros2 topic echo` with either). Subscriptions are best effort: that
//! accepts every publisher (a driver's sensor-data `/joint_states`, a teleop node, `ros2 topic
//! pub`). Publishers never wait: a full send window drops the sample, the next replaces it.

pub mod msgs;

use std::collections::HashMap;
use std::time::{Duration, Instant};

use ros2_client::qos::{Durability, Reliability, WhenFull};
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher, QosProfile, Subscription,
};
use rustdds::Topic;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// A complaint of one kind is logged at most this often.
const COMPLAINT_PERIOD: Duration = Duration::from_secs(1);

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

/// QoS of our publishers: reliable (matches reliable and best-effort subscribers),
/// keep last 1, and never waiting for a slow subscriber.
pub fn published(durability: Durability) -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::Fail,
        })
        .durability(durability)
}

/// The topic `relative` (under the namespace) of `package/type`, with its full name.
fn topic(
    node: &mut Node,
    options: &Ros2Options,
    relative: &str,
    (package, type_name): (&str, &str),
    qos: &QosProfile,
) -> Result<(Topic, String), Ros2Error> {
    let name = options.topic(relative)?;
    let topic = node
        .create_topic(&name, MessageTypeName::new(package, type_name), qos)
        .map_err(|e| topic_error(&name.to_string(), e))?;
    Ok((topic, name.to_string()))
}

fn topic_error(topic: &str, e: impl std::fmt::Display) -> Ros2Error {
    Ros2Error::Topic {
        topic: topic.to_owned(),
        message: e.to_string(),
    }
}

/// A publisher on `relative` (under the namespace) of `package/type`.
pub fn publisher<M: Serialize>(
    node: &mut Node,
    options: &Ros2Options,
    relative: &str,
    message_type: (&str, &str),
    qos: QosProfile,
) -> Result<Publisher<M>, Ros2Error> {
    let (topic, name) = topic(node, options, relative, message_type, &qos)?;
    node.create_publisher(&topic, Some(qos))
        .map_err(|e| topic_error(&name, e))
}

/// A subscription to `relative` (under the namespace) of `package/type`.
pub fn subscription<M: DeserializeOwned + 'static>(
    node: &mut Node,
    options: &Ros2Options,
    relative: &str,
    message_type: (&str, &str),
    qos: QosProfile,
) -> Result<Subscription<M>, Ros2Error> {
    let (topic, name) = topic(node, options, relative, message_type, &qos)?;
    node.create_subscription(&topic, Some(qos))
        .map_err(|e| topic_error(&name, e))
}

/// Logs each kind of complaint at most once per [`COMPLAINT_PERIOD`], with how many were
/// dropped since.
#[derive(Default)]
pub struct Complaints {
    /// Per kind: when it was last logged, and how many were dropped since.
    last: HashMap<&'static str, (Instant, u64)>,
}

impl Complaints {
    pub fn warn(&mut self, kind: &'static str, now: Instant, message: impl FnOnce() -> String) {
        let dropped = match self.last.get_mut(kind) {
            Some((at, dropped)) if now.saturating_duration_since(*at) < COMPLAINT_PERIOD => {
                *dropped += 1;
                return;
            }
            Some((_, dropped)) => *dropped,
            None => 0,
        };
        match dropped {
            0 => tracing::warn!("ROS 2: {}", message()),
            n => tracing::warn!("ROS 2: {} ({n} more like it in the last second)", message()),
        }
        self.last.insert(kind, (now, 0));
    }
}
