//! The sphere cover of the arm: test points on the links, each the centre of a sphere, such
//! that the union of the spheres contains the whole moving arm. The MPC imposes its obstacle
//! constraint (38d) on these spheres instead of on the exact link geometry (paper, "Model
//! predictive control design"; RA-L 2019, Sec. II.C).

use nalgebra::Point3;
use serde::Deserialize;

use super::arm::{Arm, ArmPose, DOF, JointVector, LinkId};

/// Why a sphere-cover file could not be used with an arm.
#[derive(Debug, thiserror::Error)]
pub enum CoverError {
    #[error("sphere cover is not valid TOML: {0}")]
    Toml(#[from] toml::de::Error),
    #[error("sphere {index}: the arm has no link `{link}`")]
    NoSuchLink { index: usize, link: String },
    #[error("sphere {index}: {reason}")]
    Invalid { index: usize, reason: String },
    #[error("sphere cover has no spheres")]
    Empty,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CoverFile {
    name: String,
    #[serde(default)]
    description: String,
    sphere: Vec<SphereSpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SphereSpec {
    link: String,
    center: [f64; 3],
    radius: f64,
}

/// One sphere fixed to a link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoverSphere {
    pub link: LinkId,
    /// Centre in the link frame.
    pub center: Point3<f64>,
    pub radius: f64,
}

/// A set of spheres covering the moving arm.
#[derive(Debug, Clone)]
pub struct SphereCover {
    name: String,
    description: String,
    spheres: Vec<CoverSphere>,
}

impl SphereCover {
    /// Parses a cover file (TOML: `name`, `description`, `[[sphere]] link, center, radius`)
    /// and resolves its link names against `arm`.
    pub fn from_toml(text: &str, arm: &Arm) -> Result<Self, CoverError> {
        let file: CoverFile = toml::from_str(text)?;
        if file.sphere.is_empty() {
            return Err(CoverError::Empty);
        }
        let spheres = file
            .sphere
            .into_iter()
            .enumerate()
            .map(|(index, s)| {
                let link = arm.link(&s.link).ok_or_else(|| CoverError::NoSuchLink {
                    index,
                    link: s.link.clone(),
                })?;
                if !(s.radius.is_finite() && s.radius > 0.0) {
                    return Err(CoverError::Invalid {
                        index,
                        reason: format!("radius {} must be positive", s.radius),
                    });
                }
                if s.center.iter().any(|c| !c.is_finite()) {
                    return Err(CoverError::Invalid {
                        index,
                        reason: format!("centre {:?} is not finite", s.center),
                    });
                }
                Ok(CoverSphere {
                    link,
                    center: Point3::from(s.center),
                    radius: s.radius,
                })
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            name: file.name,
            description: file.description,
            spheres,
        })
    }

    /// Short name of the cover (`paper`, `fine`, …).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// What the cover is and where its numbers come from.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The spheres, in file order.
    pub fn spheres(&self) -> &[CoverSphere] {
        &self.spheres
    }

    /// Per sphere, whether its height is the same whatever q is: its centre lies on the axis of
    /// every joint that moves it, or is moved only about the vertical base axis (the shoulder
    /// sphere; a sphere on the lift axis over the lift housing). Its distance to the table is
    /// then a constant of the mounting, not a clearance to keep (the MPC leaves its table
    /// constraint out rather than make it permanently infeasible).
    pub fn height_fixed(&self, arm: &Arm) -> Vec<bool> {
        let pose = arm.pose(&JointVector::zeros());
        self.spheres
            .iter()
            .map(|s| {
                let center = pose.link(s.link) * s.center;
                // The centre's place relative to each axis is a fixed fact of the chain, so one
                // configuration tells.
                let keeps_height = |dof: usize| {
                    let (point, axis) = arm.joint_axis(&pose, dof);
                    let off_axis = (center - point) - axis.into_inner() * axis.dot(&(center - point));
                    let vertical_base = dof == 0 && axis.z.abs() > 1.0 - 1e-12;
                    vertical_base || off_axis.norm() < 1e-9
                };
                (0..DOF).filter(|&dof| arm.moves(dof, s.link)).all(keeps_height)
            })
            .collect()
    }

    /// World-frame centre and radius of every sphere at the configuration of `pose`.
    pub fn world_spheres<'a>(&'a self, pose: &'a ArmPose) -> impl Iterator<Item = (Point3<f64>, f64)> + 'a {
        self.spheres.iter().map(|s| (pose.link(s.link) * s.center, s.radius))
    }
}
