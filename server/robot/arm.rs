//! The arm as a kinematic tree loaded from URDF: forward kinematics of every link frame, the
//! tool position and its analytic position Jacobian, and the joint limits.
//!
//! Poses are expressed in the *world frame*, which is the URDF link named as such when the arm is
//! loaded (for UR descriptions: `base`, the UR controller's Base frame, which equals the DH base
//! frame). Any serial chain of six revolute, continuous or prismatic joints loads; fixed joints may
//! hang extra frames anywhere in the tree (`base`, `flange`, `tool0`, `ft_frame`, …).

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3x6, Point3, Translation3, Unit, UnitQuaternion, Vector3, Vector6};

use super::geometry::{self, LinkShape, LinkVisual, Primitive};
use super::mesh::LinkMesh;

/// Number of actuated joints the controllers are written for (every UR arm has six).
pub const DOF: usize = 6;

/// Joint positions, speeds or accelerations, ordered from the base to the tool.
pub type JointVector = Vector6<f64>;

/// Joint acceleration limit used when a URDF gives none (URDF < 1.2). UR publishes no hardware
/// acceleration limit; 12 rad/s² is what cuRobo plans UR5e motions with (ur5-facts §1.3).
pub const DEFAULT_ACCELERATION_LIMIT: f64 = 12.0;

/// Index of a link of one particular [`Arm`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LinkId(pub(crate) usize);

impl LinkId {
    /// Position of the link in [`Arm::link_names`] and [`ArmPose::links`].
    pub fn index(self) -> usize {
        self.0
    }
}

/// Why a URDF could not be turned into an [`Arm`].
#[derive(Debug, thiserror::Error)]
pub enum ArmError {
    #[error("cannot parse URDF: {0}")]
    Urdf(#[from] urdf_rs::UrdfError),
    #[error("URDF has no link named `{0}`")]
    NoSuchLink(String),
    #[error("joint `{joint}` names link `{link}`, which the URDF does not define")]
    UndefinedLink { joint: String, link: String },
    #[error("link `{0}` is the child of more than one joint")]
    TwoParents(String),
    #[error("the URDF links do not form one tree (found roots {0:?})")]
    NotATree(Vec<String>),
    #[error("joint `{joint}` is of type {kind:?}; an arm supports revolute, continuous, prismatic and fixed joints")]
    UnsupportedJoint { joint: String, kind: urdf_rs::JointType },
    #[error("joint `{joint}` moves but is not on the chain from `{world}` to `{tool}`")]
    OffChain { joint: String, world: String, tool: String },
    #[error("the world frame `{0}` moves with the joints; it must be fixed to the root")]
    MovingWorld(String),
    #[error("the chain to `{tool}` has {found} movable joints; the controllers need exactly {DOF}")]
    WrongDof { tool: String, found: usize },
    #[error("joint `{0}`: axis has zero length")]
    ZeroAxis(String),
    #[error("joint `{joint}`: {reason}")]
    BadLimit { joint: String, reason: String },
}

/// Joint limits of the six actuated joints (rad, rad/s, rad/s²; metres for prismatic joints).
#[derive(Debug, Clone, PartialEq)]
pub struct JointLimits {
    pub lower: JointVector,
    pub upper: JointVector,
    pub velocity: JointVector,
    pub acceleration: JointVector,
}

impl JointLimits {
    /// `q` with every joint brought inside its position range.
    pub fn clamp_position(&self, q: &JointVector) -> JointVector {
        q.zip_zip_map(&self.lower, &self.upper, |v, lo, hi| v.clamp(lo, hi))
    }
}

#[derive(Debug, Clone, Copy)]
enum Motion {
    Fixed,
    Revolute { axis: Unit<Vector3<f64>>, dof: usize },
    Prismatic { axis: Unit<Vector3<f64>>, dof: usize },
}

#[derive(Debug, Clone)]
struct Joint {
    parent: usize,
    child: usize,
    origin: Isometry3<f64>,
    motion: Motion,
}

/// The space the arm's base sweeps ([`Arm::base_keepout`]): a vertical cylinder about the base
/// axis from below the table up to `top_m`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseKeepout {
    /// Its radius about the base axis (m).
    pub radius_m: f64,
    /// Its top (m, base frame).
    pub top_m: f64,
}

/// Every link frame of the arm at one configuration, in the world frame. The default is empty:
/// a buffer for [`Arm::pose_into`] to fill.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ArmPose {
    links: Vec<Isometry3<f64>>,
    /// Each actuated joint's axis in the world frame (a point on it, its direction): what every
    /// point Jacobian's columns are made of, rotated once per pose rather than once per point.
    axes: [(Vector3<f64>, Vector3<f64>); DOF],
}

impl ArmPose {
    /// The pose of `link` in the world frame.
    pub fn link(&self, link: LinkId) -> &Isometry3<f64> {
        &self.links[link.0]
    }

    /// All link poses, indexed like [`Arm::link_names`].
    pub fn links(&self) -> &[Isometry3<f64>] {
        &self.links
    }
}

/// A serial arm: kinematic tree, limits and the primitive geometry of its links.
#[derive(Debug, Clone)]
pub struct Arm {
    name: String,
    link_names: Vec<String>,
    /// Joints in topological order: a joint's parent link is placed before it is used.
    joints: Vec<Joint>,
    /// Position of each actuated joint in `joints`, by DOF index.
    actuated: [usize; DOF],
    joint_names: [String; DOF],
    root: usize,
    world: usize,
    tool: usize,
    world_from_root: Isometry3<f64>,
    /// Bit `i` set: DOF `i` moves the link.
    moved_by: Vec<u8>,
    limits: JointLimits,
    collision: Vec<LinkShape>,
    visual: Vec<LinkVisual>,
    meshes: Vec<LinkMesh>,
}

impl Arm {
    /// Loads an arm from URDF text. `world` and `tool` name links; `None` picks `base` (else
    /// the root) for the world and `tool0` (else the tip of the actuated chain) for the tool.
    pub fn from_urdf_str(urdf: &str, world: Option<&str>, tool: Option<&str>) -> Result<Self, ArmError> {
        let robot = urdf_rs::read_from_string(urdf)?;
        Self::from_robot(&robot, world, tool)
    }

    /// Loads an arm from a parsed URDF (see [`Arm::from_urdf_str`]).
    pub fn from_robot(robot: &urdf_rs::Robot, world: Option<&str>, tool: Option<&str>) -> Result<Self, ArmError> {
        let link_names: Vec<String> = robot.links.iter().map(|l| l.name.clone()).collect();
        let index: HashMap<&str, usize> = robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.as_str(), i))
            .collect();
        let find = |name: &str, joint: &str| {
            index.get(name).copied().ok_or_else(|| ArmError::UndefinedLink {
                joint: joint.to_owned(),
                link: name.to_owned(),
            })
        };

        // Parent joint of every link.
        let mut parent_joint: Vec<Option<usize>> = vec![None; link_names.len()];
        for (j, joint) in robot.joints.iter().enumerate() {
            let child = find(&joint.child.link, &joint.name)?;
            find(&joint.parent.link, &joint.name)?;
            if parent_joint[child].replace(j).is_some() {
                return Err(ArmError::TwoParents(joint.child.link.clone()));
            }
        }
        let roots: Vec<usize> = (0..link_names.len()).filter(|&l| parent_joint[l].is_none()).collect();
        if roots.len() != 1 {
            return Err(ArmError::NotATree(
                roots.iter().map(|&r| link_names[r].clone()).collect(),
            ));
        }
        let root = roots[0];

        // Topological order (parents first), by depth-first search from the root.
        let mut order = Vec::with_capacity(robot.joints.len());
        let mut frontier = vec![root];
        while let Some(link) = frontier.pop() {
            for (j, joint) in robot.joints.iter().enumerate() {
                if index[joint.parent.link.as_str()] == link {
                    order.push(j);
                    frontier.push(index[joint.child.link.as_str()]);
                }
            }
        }
        if order.len() != robot.joints.len() {
            return Err(ArmError::NotATree(vec![link_names[root].clone()]));
        }

        let world_name = world.unwrap_or(if index.contains_key("base") {
            "base"
        } else {
            &link_names[root]
        });
        let world = *index
            .get(world_name)
            .ok_or_else(|| ArmError::NoSuchLink(world_name.to_owned()))?;

        // The chain of joints from the root down to the tool.
        let tool = match tool {
            Some(name) => *index.get(name).ok_or_else(|| ArmError::NoSuchLink(name.to_owned()))?,
            None if index.contains_key("tool0") => index["tool0"],
            None => Self::deepest_actuated_tip(robot, &index, &parent_joint, root),
        };
        let mut chain = Vec::new();
        let mut link = tool;
        while let Some(j) = parent_joint[link] {
            chain.push(j);
            link = index[robot.joints[j].parent.link.as_str()];
        }
        chain.reverse();

        let movable = |j: &urdf_rs::Joint| !matches!(j.joint_type, urdf_rs::JointType::Fixed);
        let actuated_urdf: Vec<usize> = chain.iter().copied().filter(|&j| movable(&robot.joints[j])).collect();
        if actuated_urdf.len() != DOF {
            return Err(ArmError::WrongDof {
                tool: link_names[tool].clone(),
                found: actuated_urdf.len(),
            });
        }
        for (j, joint) in robot.joints.iter().enumerate() {
            if movable(joint) && !chain.contains(&j) {
                return Err(ArmError::OffChain {
                    joint: joint.name.clone(),
                    world: world_name.to_owned(),
                    tool: link_names[tool].clone(),
                });
            }
        }

        let mut limits = JointLimits {
            lower: JointVector::zeros(),
            upper: JointVector::zeros(),
            velocity: JointVector::zeros(),
            acceleration: JointVector::zeros(),
        };
        let mut joint_names: [String; DOF] = Default::default();
        let mut joints = Vec::with_capacity(order.len());
        let mut actuated = [0usize; DOF];
        for &j in &order {
            let src = &robot.joints[j];
            let dof = actuated_urdf.iter().position(|&a| a == j);
            let axis = || {
                Unit::try_new(Vector3::from(*src.axis.xyz), 1e-12).ok_or_else(|| ArmError::ZeroAxis(src.name.clone()))
            };
            let motion = match (&src.joint_type, dof) {
                (urdf_rs::JointType::Fixed, _) => Motion::Fixed,
                (urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous, Some(dof)) => {
                    Motion::Revolute { axis: axis()?, dof }
                }
                (urdf_rs::JointType::Prismatic, Some(dof)) => Motion::Prismatic { axis: axis()?, dof },
                (kind, _) => {
                    return Err(ArmError::UnsupportedJoint {
                        joint: src.name.clone(),
                        kind: kind.clone(),
                    });
                }
            };
            if let Some(dof) = dof {
                actuated[dof] = joints.len();
                joint_names[dof] = src.name.clone();
                let bad = |reason: String| ArmError::BadLimit {
                    joint: src.name.clone(),
                    reason,
                };
                let (lower, upper) = if src.joint_type == urdf_rs::JointType::Continuous {
                    (f64::NEG_INFINITY, f64::INFINITY)
                } else {
                    (src.limit.lower, src.limit.upper)
                };
                if lower.is_nan() || upper.is_nan() || lower > upper {
                    return Err(bad(format!("position range [{lower}, {upper}] is empty")));
                }
                if src.limit.velocity.is_nan() || src.limit.velocity <= 0.0 {
                    return Err(bad(format!("velocity limit {} must be positive", src.limit.velocity)));
                }
                let acceleration = if src.limit.acceleration.is_finite() {
                    src.limit.acceleration
                } else {
                    DEFAULT_ACCELERATION_LIMIT
                };
                if acceleration <= 0.0 {
                    return Err(bad(format!("acceleration limit {acceleration} must be positive")));
                }
                limits.lower[dof] = lower;
                limits.upper[dof] = upper;
                limits.velocity[dof] = src.limit.velocity;
                limits.acceleration[dof] = acceleration;
            }
            joints.push(Joint {
                parent: index[src.parent.link.as_str()],
                child: index[src.child.link.as_str()],
                origin: geometry::origin(&src.origin),
                motion,
            });
        }

        let mut moved_by = vec![0u8; link_names.len()];
        for joint in &joints {
            let bit = match joint.motion {
                Motion::Fixed => 0,
                Motion::Revolute { dof, .. } | Motion::Prismatic { dof, .. } => 1 << dof,
            };
            moved_by[joint.child] = moved_by[joint.parent] | bit;
        }
        if moved_by[world] != 0 {
            return Err(ArmError::MovingWorld(world_name.to_owned()));
        }

        let mut arm = Self {
            name: robot.name.clone(),
            link_names,
            joints,
            actuated,
            joint_names,
            root,
            world,
            tool,
            world_from_root: Isometry3::identity(),
            moved_by,
            limits,
            collision: Vec::new(),
            visual: Vec::new(),
            meshes: Vec::new(),
        };
        let root_pose = arm.pose(&JointVector::zeros());
        arm.world_from_root = root_pose.links[world].inverse();
        let geometry = geometry::link_geometry(robot, &index);
        (arm.collision, arm.visual, arm.meshes) = (geometry.collision, geometry.visual, geometry.meshes);
        Ok(arm)
    }

    /// The link below the last actuated joint reached by the longest chain (used when the URDF
    /// has no `tool0`).
    fn deepest_actuated_tip(
        robot: &urdf_rs::Robot,
        index: &HashMap<&str, usize>,
        parent_joint: &[Option<usize>],
        root: usize,
    ) -> usize {
        let depth = |mut link: usize| {
            let mut n = 0;
            while let Some(j) = parent_joint[link] {
                if robot.joints[j].joint_type != urdf_rs::JointType::Fixed {
                    n += 1;
                }
                link = index[robot.joints[j].parent.link.as_str()];
            }
            n
        };
        (0..robot.links.len())
            .max_by_key(|&l| (depth(l), std::cmp::Reverse(l)))
            .unwrap_or(root)
    }

    /// The robot's name in the URDF.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Names of all links; a [`LinkId`] indexes this list.
    pub fn link_names(&self) -> &[String] {
        &self.link_names
    }

    /// The link called `name`, if any.
    pub fn link(&self, name: &str) -> Option<LinkId> {
        self.link_names.iter().position(|n| n == name).map(LinkId)
    }

    /// Name of a link.
    pub fn link_name(&self, link: LinkId) -> &str {
        &self.link_names[link.0]
    }

    /// Names of the six actuated joints, base to tool.
    pub fn joint_names(&self) -> &[String; DOF] {
        &self.joint_names
    }

    /// The world frame link (poses are expressed in it).
    pub fn world_link(&self) -> LinkId {
        LinkId(self.world)
    }

    /// The link whose origin is the end-effector point p_e.
    pub fn tool_link(&self) -> LinkId {
        LinkId(self.tool)
    }

    /// Whether no joint moves `link`: it is mounted with the base (and stands on the table).
    pub fn is_mounted(&self, link: LinkId) -> bool {
        self.moved_by[link.0] == 0
    }

    /// Whether actuated joint `dof` moves `link`.
    pub fn moves(&self, dof: usize, link: LinkId) -> bool {
        self.moved_by[link.0] & (1 << dof) != 0
    }

    /// Joint position, speed and acceleration limits.
    pub fn limits(&self) -> &JointLimits {
        &self.limits
    }

    /// Primitive collision shapes of all links (meshes are left out).
    pub fn collision_shapes(&self) -> &[LinkShape] {
        &self.collision
    }

    /// The space the arm's base occupies whatever its joints do: the collision shapes of the
    /// links no joint moves, or only a first joint turning about the vertical axis through the
    /// base origin (the base and the shoulder housing), each bounded by a sphere and swept about
    /// that axis. No obstacle may stand in it: nothing can move the base out of its way.
    pub fn base_keepout(&self) -> BaseKeepout {
        let pose = self.pose(&JointVector::zeros());
        let (point, axis) = self.joint_axis(&pose, 0);
        let turns_on_the_axis = axis.z.abs() > 1.0 - 1e-9 && point.xy().coords.norm() < 1e-9;
        let fixed = |link: LinkId| (0..DOF).all(|dof| !self.moves(dof, link) || (dof == 0 && turns_on_the_axis));
        self.collision.iter().filter(|s| fixed(s.link)).fold(
            BaseKeepout {
                radius_m: 0.0,
                top_m: f64::NEG_INFINITY,
            },
            |k, s| {
                let bound = match s.primitive {
                    Primitive::Box { half_extents } => half_extents.norm(),
                    Primitive::Cylinder { radius, half_length } => radius.hypot(half_length),
                    Primitive::Capsule { radius, half_length } => radius + half_length,
                    Primitive::Sphere { radius } => radius,
                };
                let centre = pose.link(s.link) * s.origin * Point3::origin();
                BaseKeepout {
                    radius_m: k.radius_m.max(centre.xy().coords.norm() + bound),
                    top_m: k.top_m.max(centre.z + bound),
                }
            },
        )
    }

    /// Primitive visual shapes with their colours (meshes are left out).
    pub fn visual_shapes(&self) -> &[LinkVisual] {
        &self.visual
    }

    /// The visuals that are mesh files (the shipped UR5's are all meshes).
    pub fn visual_meshes(&self) -> &[LinkMesh] {
        &self.meshes
    }

    /// Forward kinematics of every link frame at `q`.
    pub fn pose(&self, q: &JointVector) -> ArmPose {
        let mut pose = ArmPose {
            links: vec![Isometry3::identity(); self.link_names.len()],
            axes: [(Vector3::zeros(), Vector3::zeros()); DOF],
        };
        self.pose_into(q, &mut pose);
        pose
    }

    /// Forward kinematics into an existing [`ArmPose`], without allocating.
    pub fn pose_into(&self, q: &JointVector, pose: &mut ArmPose) {
        pose.links.resize(self.link_names.len(), Isometry3::identity());
        pose.links[self.root] = self.world_from_root;
        for joint in &self.joints {
            let motion = match joint.motion {
                Motion::Fixed => Isometry3::identity(),
                Motion::Revolute { axis, dof } => {
                    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, q[dof]))
                }
                Motion::Prismatic { axis, dof } => Isometry3::from_parts(
                    Translation3::from(axis.into_inner() * q[dof]),
                    UnitQuaternion::identity(),
                ),
            };
            pose.links[joint.child] = pose.links[joint.parent] * joint.origin * motion;
        }
        for (dof, axis) in pose.axes.iter_mut().enumerate() {
            let joint = &self.joints[self.actuated[dof]];
            let frame = &pose.links[joint.child];
            *axis = match joint.motion {
                Motion::Revolute { axis, .. } | Motion::Prismatic { axis, .. } => {
                    (frame.translation.vector, frame.rotation * axis.into_inner())
                }
                Motion::Fixed => (frame.translation.vector, Vector3::zeros()),
            };
        }
    }

    /// Pose of the tool frame in the world frame.
    pub fn tool_pose(&self, q: &JointVector) -> Isometry3<f64> {
        *self.pose(q).link(self.tool_link())
    }

    /// The end-effector point p_e: origin of the tool frame, in the world frame.
    pub fn tool_position(&self, q: &JointVector) -> Point3<f64> {
        self.tool_pose(q).translation.vector.into()
    }

    /// Geometric position Jacobian ∂p/∂q of a point rigidly attached to `link`, given in the
    /// world frame, at the configuration `pose` was computed for.
    pub fn point_jacobian(&self, pose: &ArmPose, link: LinkId, point: &Point3<f64>) -> Matrix3x6<f64> {
        let mut jacobian = Matrix3x6::zeros();
        for (dof, (origin, direction)) in pose.axes.iter().enumerate() {
            if !self.moves(dof, link) {
                continue;
            }
            let column = match self.joints[self.actuated[dof]].motion {
                Motion::Revolute { .. } => direction.cross(&(point.coords - origin)),
                Motion::Prismatic { .. } => *direction,
                Motion::Fixed => Vector3::zeros(),
            };
            jacobian.set_column(dof, &column);
        }
        jacobian
    }

    /// A point on the axis of actuated joint `dof` and its direction, in the world frame, at the
    /// configuration of `pose` (for a prismatic joint: its origin and direction of travel).
    pub fn joint_axis(&self, pose: &ArmPose, dof: usize) -> (Point3<f64>, Unit<Vector3<f64>>) {
        let joint = &self.joints[self.actuated[dof]];
        let frame = &pose.links[joint.child];
        let axis = match joint.motion {
            Motion::Revolute { axis, .. } | Motion::Prismatic { axis, .. } => axis,
            Motion::Fixed => Vector3::z_axis(),
        };
        (frame.translation.vector.into(), frame.rotation * axis)
    }

    /// Position Jacobian of the end-effector point p_e at `q`.
    pub fn jacobian(&self, q: &JointVector) -> Matrix3x6<f64> {
        let pose = self.pose(q);
        let tool = self.tool_link();
        let p = Point3::from(pose.link(tool).translation.vector);
        self.point_jacobian(&pose, tool, &p)
    }
}
