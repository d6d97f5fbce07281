//! The geometry of the arm's links, as the URDF gives it: the primitives the exact distance
//! query checks (collision), and what viewers draw (visual: primitives with their colours, and
//! mesh files, which [`super::mesh`] decodes). Collision meshes are skipped: distances are
//! between convex primitives.

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::arm::LinkId;
use super::mesh::LinkMesh;

/// A convex primitive in its own frame. Cylinders and capsules run along their local z axis,
/// as in URDF.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Primitive {
    Box { half_extents: Vector3<f64> },
    Cylinder { radius: f64, half_length: f64 },
    Capsule { radius: f64, half_length: f64 },
    Sphere { radius: f64 },
}

/// One primitive fixed to a link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkShape {
    pub link: LinkId,
    /// Pose of the primitive in the link frame.
    pub origin: Isometry3<f64>,
    pub primitive: Primitive,
}

/// One primitive to draw, with its colour (RGBA, 0–1).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkVisual {
    pub shape: LinkShape,
    pub rgba: [f64; 4],
}

const DEFAULT_RGBA: [f64; 4] = [0.7, 0.7, 0.7, 1.0];

fn primitive(geometry: &urdf_rs::Geometry) -> Option<Primitive> {
    match *geometry {
        urdf_rs::Geometry::Box { size } => Some(Primitive::Box {
            half_extents: Vector3::from(*size) / 2.0,
        }),
        urdf_rs::Geometry::Cylinder { radius, length } => Some(Primitive::Cylinder {
            radius,
            half_length: length / 2.0,
        }),
        urdf_rs::Geometry::Capsule { radius, length } => Some(Primitive::Capsule {
            radius,
            half_length: length / 2.0,
        }),
        urdf_rs::Geometry::Sphere { radius } => Some(Primitive::Sphere { radius }),
        urdf_rs::Geometry::Mesh { .. } => None,
    }
}

/// A URDF `<origin>` as an isometry (roll–pitch–yaw about fixed x, y, z axes).
pub(super) fn origin(pose: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = *pose.xyz;
    let [roll, pitch, yaw] = *pose.rpy;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(roll, pitch, yaw),
    )
}

/// What [`link_geometry`] finds on every link.
pub(super) struct LinkGeometry {
    pub collision: Vec<LinkShape>,
    pub visual: Vec<LinkVisual>,
    pub meshes: Vec<LinkMesh>,
}

/// Collision primitives, visual primitives and visual meshes of every link of `robot`; `index`
/// maps link names to ids.
pub(super) fn link_geometry(robot: &urdf_rs::Robot, index: &HashMap<&str, usize>) -> LinkGeometry {
    let named_colours: HashMap<&str, [f64; 4]> = robot
        .materials
        .iter()
        .filter_map(|m| m.color.as_ref().map(|c| (m.name.as_str(), *c.rgba)))
        .collect();
    let mut collision = Vec::new();
    let mut visual = Vec::new();
    let mut meshes = Vec::new();
    let mut skipped = 0usize;
    for link in &robot.links {
        let id = LinkId(index[link.name.as_str()]);
        for c in &link.collision {
            match primitive(&c.geometry) {
                Some(primitive) => collision.push(LinkShape {
                    link: id,
                    origin: origin(&c.origin),
                    primitive,
                }),
                None => skipped += 1,
            }
        }
        for v in &link.visual {
            if let urdf_rs::Geometry::Mesh { filename, scale } = &v.geometry {
                meshes.push(LinkMesh {
                    link: id,
                    origin: origin(&v.origin),
                    filename: filename.clone(),
                    scale: scale.map_or_else(|| Vector3::repeat(1.0), |s| Vector3::from(*s)),
                });
                continue;
            }
            let Some(primitive) = primitive(&v.geometry) else {
                continue;
            };
            let rgba = v
                .material
                .as_ref()
                .and_then(|m| {
                    m.color
                        .as_ref()
                        .map(|c| *c.rgba)
                        .or_else(|| named_colours.get(m.name.as_str()).copied())
                })
                .unwrap_or(DEFAULT_RGBA);
            visual.push(LinkVisual {
                shape: LinkShape {
                    link: id,
                    origin: origin(&v.origin),
                    primitive,
                },
                rgba,
            });
        }
    }
    if skipped > 0 {
        tracing::warn!(skipped, robot = %robot.name, "mesh collision geometry is not supported and was left out");
    }
    LinkGeometry {
        collision,
        visual,
        meshes,
    }
}
