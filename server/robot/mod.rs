//! The arm: a kinematic chain loaded from URDF (forward kinematics, Jacobian, limits), the
//! primitive geometry of its links, its visual meshes, and the sphere cover the MPC uses. Uses nothing else of
//! this crate.

mod arm;
mod geometry;
pub mod mesh;
mod spheres;

pub use arm::{Arm, ArmError, ArmPose, BaseKeepout, DEFAULT_ACCELERATION_LIMIT, DOF, JointLimits, JointVector, LinkId};
pub use geometry::{LinkShape, LinkVisual, Primitive};
pub use spheres::{CoverError, CoverSphere, SphereCover};
