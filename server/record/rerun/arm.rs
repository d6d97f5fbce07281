//! Each lane's arm: its entity paths, how its bodies are drawn (the URDF's meshes or the primitives), and what is logged of it once.

use super::*;
use std::sync::Arc;

use nalgebra::Isometry3;
use re_sdk::RecordingStream;
use re_sdk_types::archetypes::{Boxes3D, Capsules3D, Cylinders3D, Ellipsoids3D, Mesh3D, Points3D, SeriesLines};
use re_sdk_types::components::FillMode;

use crate::control::Rgb;
use crate::record::blueprint::{AXES, COMPUTE_AND_SHIELD, ERRORS_AND_RETURNS, paths};
use crate::record::{RecordError, RecordedLane};
use crate::robot::mesh::{self, MeshPart};
use crate::robot::{Arm, Primitive};

/// The entity paths of one lane, built once, and what the events log last said of it.
pub(super) struct LaneEntities {
    pub(super) name: String,
    pub(super) colour: Rgb,
    pub(super) links: Vec<String>,
    /// One entity per part of [`RerunRecording::body`]: the arm turns [`CONTACT`]'s colour in
    /// contact.
    pub(super) body: Vec<String>,
    pub(super) cover: String,
    pub(super) tool: String,
    /// `plots/{quantity}/{lane}` of [`ERRORS_AND_RETURNS`], then of [`COMPUTE_AND_SHIELD`].
    pub(super) plots: Vec<String>,
    /// p_e per axis, beside p_d.
    pub(super) tracking: [String; 3],
    /// r_T, r_U, r_O.
    pub(super) reward: [String; 3],
    pub(super) joint_speeds: Vec<String>,
    /// The lane is touching an obstacle, or the shield holds its tool back, as of its last
    /// step: the events log says when either begins and ends.
    pub(super) in_contact: bool,
    pub(super) held_back: bool,
}

/// How the recording draws each lane's arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArmDrawing {
    /// The URDF's visual meshes (the UR5's own housings), where they are shipped; the
    /// primitives otherwise.
    Meshes,
    /// The collision primitives the distance queries check: far smaller, for files that hold
    /// many recordings (`eval --record`).
    Primitives,
}

/// One drawn part of the arm, fixed to a link.
pub(super) struct BodyPart {
    pub(super) link: usize,
    /// Entity name under the link (`mesh_0`, `visual_0`).
    pub(super) name: String,
    /// Pose (and scale) in the link frame.
    pub(super) origin: Isometry3<f64>,
    pub(super) scale: nalgebra::Vector3<f64>,
    pub(super) shape: BodyShape,
}

pub(super) enum BodyShape {
    Primitive(Primitive),
    /// A part of a mesh file, by its index in the decoded parts.
    Mesh(Arc<[MeshPart]>, usize),
}

impl BodyPart {
    /// The arm's parts as `drawing` asks: its meshes, or its collision primitives when it has
    /// no meshes or one of them cannot be decoded (said once, with the reason).
    pub(super) fn of(arm: &Arm, drawing: ArmDrawing) -> Vec<Self> {
        let primitives = || {
            arm.collision_shapes()
                .iter()
                .enumerate()
                .map(|(i, shape)| Self {
                    link: shape.link.index(),
                    name: format!("visual_{i}"),
                    origin: shape.origin,
                    scale: nalgebra::Vector3::repeat(1.0),
                    shape: BodyShape::Primitive(shape.primitive),
                })
                .collect()
        };
        if drawing == ArmDrawing::Primitives || arm.visual_meshes().is_empty() {
            return primitives();
        }
        let visuals = match mesh::shipped_visuals(arm.visual_meshes()) {
            Ok(visuals) => visuals,
            Err(e) => {
                static SAID: std::sync::Once = std::sync::Once::new();
                SAID.call_once(|| tracing::warn!("{e}: recordings draw the arm's collision primitives"));
                return primitives();
            }
        };
        let mut parts = Vec::new();
        let mut per_link = vec![0usize; arm.link_names().len()];
        for (visual, decoded) in visuals {
            let link = visual.link.index();
            for index in 0..decoded.len() {
                parts.push(Self {
                    link,
                    name: format!("mesh_{}", per_link[link]),
                    origin: visual.origin,
                    scale: visual.scale,
                    shape: BodyShape::Mesh(decoded.clone(), index),
                });
                per_link[link] += 1;
            }
        }
        parts
    }

    /// Logs the part's colour from the stream's current time on: `rgb`, shaded by the mesh
    /// part's material (its dark and light housings stay apart), or translucent for a
    /// primitive.
    pub(super) fn log_colour(
        &self,
        s: &RecordingStream,
        entity: &str,
        rgb: [u8; 3],
    ) -> Result<(), re_sdk::RecordingStreamError> {
        let colour = color(rgb, 150);
        match &self.shape {
            BodyShape::Primitive(Primitive::Box { .. }) => {
                s.log(entity, &Boxes3D::update_fields().with_colors([colour]))
            }
            BodyShape::Primitive(Primitive::Cylinder { .. }) => {
                s.log(entity, &Cylinders3D::update_fields().with_colors([colour]))
            }
            BodyShape::Primitive(Primitive::Capsule { .. }) => {
                s.log(entity, &Capsules3D::update_fields().with_colors([colour]))
            }
            BodyShape::Primitive(Primitive::Sphere { .. }) => {
                s.log(entity, &Ellipsoids3D::update_fields().with_colors([colour]))
            }
            BodyShape::Mesh(parts, index) => {
                let [r, g, b] = parts[*index].tinted(rgb);
                s.log(
                    entity,
                    &Mesh3D::update_fields().with_albedo_factor(re_sdk_types::datatypes::Rgba32::from_rgb(r, g, b)),
                )
            }
        }
    }

    /// Logs the part's geometry and its pose in the link frame, static.
    pub(super) fn log_static(&self, s: &RecordingStream, entity: &str) -> Result<(), re_sdk::RecordingStreamError> {
        let placed = transform(&self.origin);
        let placed = if self.scale == nalgebra::Vector3::repeat(1.0) {
            placed
        } else {
            placed.with_scale([self.scale.x as f32, self.scale.y as f32, self.scale.z as f32])
        };
        s.log_static(entity, &placed)?;
        match &self.shape {
            BodyShape::Primitive(Primitive::Box { half_extents: h }) => s.log_static(
                entity,
                &Boxes3D::from_half_sizes([[h.x as f32, h.y as f32, h.z as f32]]).with_fill_mode(FillMode::Solid),
            ),
            BodyShape::Primitive(Primitive::Cylinder { radius, half_length }) => s.log_static(
                entity,
                &Cylinders3D::from_lengths_and_radii([2.0 * *half_length as f32], [*radius as f32])
                    .with_fill_mode(FillMode::Solid),
            ),
            // Rerun's capsule runs from its origin along +z; URDF's is centred.
            BodyShape::Primitive(Primitive::Capsule { radius, half_length }) => s.log_static(
                entity,
                &Capsules3D::from_lengths_and_radii([2.0 * *half_length as f32], [*radius as f32])
                    .with_translations([[0.0, 0.0, -*half_length as f32]]),
            ),
            BodyShape::Primitive(Primitive::Sphere { radius }) => s.log_static(
                entity,
                &Ellipsoids3D::from_radii([*radius as f32]).with_fill_mode(FillMode::Solid),
            ),
            BodyShape::Mesh(parts, index) => {
                let part = &parts[*index];
                s.log_static(
                    entity,
                    &Mesh3D::new(part.positions.iter().copied())
                        .with_vertex_normals(part.normals.iter().copied())
                        .with_triangle_indices(part.triangles.iter().copied()),
                )
            }
        }
    }
}

impl LaneEntities {
    pub(super) fn new(lane: &RecordedLane, arm: &Arm, body: &[BodyPart]) -> Self {
        let name = lane.name.as_str();
        let links: Vec<String> = arm
            .link_names()
            .iter()
            .map(|link| format!("{}/links/{link}", paths::lane(name)))
            .collect();
        let body = body
            .iter()
            .map(|part| format!("{}/{}", links[part.link], part.name))
            .collect();
        Self {
            name: name.to_owned(),
            colour: lane.colour,
            body,
            links,
            cover: paths::cover(name),
            tool: format!("{}/tool", paths::lane(name)),
            plots: ERRORS_AND_RETURNS
                .iter()
                .chain(&COMPUTE_AND_SHIELD)
                .map(|(quantity, _)| format!("{}/{name}", paths::quantity(quantity)))
                .collect(),
            tracking: AXES.map(|axis| format!("{}/{name}", paths::tracking(axis))),
            reward: REWARD_TERMS.map(|(term, _)| format!("{}/{term}", paths::reward(name))),
            joint_speeds: arm
                .joint_names()
                .iter()
                .map(|j| format!("{}/{j}", paths::joint_speeds(name)))
                .collect(),
            in_contact: false,
            held_back: false,
        }
    }

    /// The arm's body colour: the lane's, or [`CONTACT`]'s while it touches an obstacle.
    pub(super) fn body_colour(&self, in_contact: bool) -> [u8; 3] {
        if in_contact { CONTACT } else { self.colour.0 }
    }
}
/// The width (px) of lane `index`'s line in a plot of `lanes` lanes: 1.5 for the last, 2 px
/// more for each earlier one.
fn series_width(index: usize, lanes: usize) -> f32 {
    1.5 + 2.0 * lanes.saturating_sub(index + 1) as f32
}

impl RerunRecording {
    /// A lane's arm geometry (fixed to its link frames), its cover's radii and its series'
    /// styles, static; the arm's colour at t = 0, temporal, as contacts change it.
    pub(super) fn log_lane_statics(&self, index: usize) -> Result<(), RecordError> {
        let s = &self.stream;
        let err = write_error(&self.path);
        let lane = &self.lanes[index];
        let rgb = lane.colour.0;
        // Links no joint moves are posed once.
        for (link, (entity, pose)) in lane.links.iter().zip(self.pose.links()).enumerate() {
            if !self.moving[link] {
                s.log_static(entity.as_str(), &transform(pose)).map_err(&err)?;
            }
        }
        for (part, entity) in self.body.iter().zip(&lane.body) {
            part.log_static(s, entity).map_err(&err)?;
            // Temporal, so that a contact can change it (static data would shadow that).
            part.log_colour(s, entity, lane.body_colour(false)).map_err(&err)?;
        }
        let radii: Vec<f32> = self.cover.spheres().iter().map(|c| c.radius as f32).collect();
        s.log_static(
            lane.cover.as_str(),
            &Ellipsoids3D::update_fields()
                .with_half_sizes(radii.iter().map(|r| [*r; 3]))
                .with_colors([color(rgb, 60)])
                .with_fill_mode(FillMode::MajorWireframe),
        )
        .map_err(&err)?;
        s.log_static(
            lane.tool.as_str(),
            &Points3D::update_fields()
                .with_colors([color(rgb, 255)])
                .with_radii([0.01]),
        )
        .map_err(&err)?;
        // Each earlier lane's line wider than the next: a lane that runs exactly where an earlier
        // one does (a hybrid whose policy drives, beside its DRL) is drawn inside it, both seen.
        let width = series_width(index, self.lanes.len());
        let lane_series = SeriesLines::new()
            .with_names([lane.name.as_str()])
            .with_colors([color(rgb, 255)])
            .with_widths([width]);
        for entity in &lane.plots {
            s.log_static(entity.as_str(), &lane_series).map_err(&err)?;
        }
        for entity in &lane.tracking {
            s.log_static(
                entity.as_str(),
                &SeriesLines::new()
                    .with_names([format!("{} p_e", lane.name)])
                    .with_colors([color(rgb, 255)])
                    .with_widths([width]),
            )
            .map_err(&err)?;
        }
        for (entity, (term, rgb)) in lane.reward.iter().zip(REWARD_TERMS) {
            s.log_static(
                entity.as_str(),
                &SeriesLines::new().with_names([term]).with_colors([color(rgb, 255)]),
            )
            .map_err(&err)?;
        }
        for (i, (entity, joint)) in lane.joint_speeds.iter().zip(self.arm.joint_names()).enumerate() {
            s.log_static(
                entity.as_str(),
                &SeriesLines::new()
                    .with_names([format!("q̇{} {}", i + 1, joint.trim_end_matches("_joint"))])
                    .with_colors([color(JOINT_COLOURS[i % JOINT_COLOURS.len()], 255)]),
            )
            .map_err(&err)?;
        }
        Ok(())
    }
}
