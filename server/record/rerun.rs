//! The Rerun side of [`super::Recording`]: entity paths and archetypes (see the table in
//! `record/mod.rs`); the viewer's layout is `blueprint.rs`'s. Only these two files know the
//! Rerun SDK. It is one file past 650 lines on purpose: it is the one place that maps our types
//! onto the SDK's, and splitting it would spread that mapping over files that each know the SDK.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use nalgebra::{Isometry3, Point3};
use re_sdk::log::ChunkBatcherConfig;
use re_sdk::log::LogMsg;
use re_sdk::sink::{FileSink, LogSink, SinkFlushError};
use re_sdk::{RecordingStream, RecordingStreamBuilder};
use re_sdk_types::AnyValues;
use re_sdk_types::archetypes::{
    Boxes3D, Capsules3D, Cylinders3D, Ellipsoids3D, LineStrips3D, Mesh3D, Points3D, Scalars, SeriesLines, TextLog,
    Transform3D, ViewCoordinates,
};
use re_sdk_types::components::{Color, FillMode, Text, TextLogLevel};
use re_sdk_types::datatypes::Quaternion;

use super::blueprint::{self, AXES, COMPUTE_AND_SHIELD, ERRORS_AND_RETURNS, paths};
use super::events::{Event, Level};
use super::{APPLICATION, LaneSample, RecordError, RecordedLane, RecordingTarget, TRAIL_SECONDS};
use crate::config::Setup;
use crate::control::{InCharge, Rgb};
use crate::robot::mesh::{self, MeshPart};
use crate::robot::{Arm, ArmPose, Primitive, SphereCover};

/// The timeline every step is logged on (s since the episode started).
pub const TIMELINE: &str = "sim_time";

/// The SDK's own flush clock, a backstop behind [`super::FLUSH_EVERY`].
const BATCH_TICK: Duration = Duration::from_secs(5);

/// How long a flush may take before the recording reports an error.
const FLUSH_TIMEOUT: Duration = Duration::from_secs(5);

/// The colour an arm turns while it touches an obstacle (the console's contact glow).
const CONTACT: [u8; 3] = [255, 0, 0];

/// The reference's colour (the console's).
const REFERENCE: [u8; 3] = [255, 150, 40];

/// Series colours of the reward terms r_T, r_U, r_O, and of the six joints (the same in every
/// lane's view).
const REWARD_TERMS: [(&str, [u8; 3]); 3] = [("r_T", [255, 127, 14]), ("r_U", [23, 190, 207]), ("r_O", [64, 64, 64])];
const JOINT_COLOURS: [[u8; 3]; 6] = [
    [214, 39, 40],
    [31, 119, 180],
    [44, 160, 44],
    [148, 103, 189],
    [255, 127, 14],
    [23, 190, 207],
];

/// One `.rrd` file that several recordings may write into (the file sink is shared; the file
/// is finished, with its footer, when the last of them is dropped).
#[derive(Clone)]
pub struct SharedFile {
    sink: Arc<FileSink>,
    path: PathBuf,
    blueprint_sent: Arc<AtomicBool>,
}

impl SharedFile {
    pub fn create(path: &Path) -> Result<Self, RecordError> {
        let sink = FileSink::new(path).map_err(|e| RecordError::Create {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        Ok(Self {
            sink: Arc::new(sink),
            path: path.to_owned(),
            blueprint_sent: Arc::new(AtomicBool::new(false)),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// What a recording stream writes through: the shared file.
struct SharedSink(Arc<FileSink>);

impl LogSink for SharedSink {
    fn send(&self, msg: LogMsg) {
        self.0.send(msg);
    }

    fn flush_blocking(&self, timeout: Duration) -> Result<(), SinkFlushError> {
        self.0
            .flush_blocking(timeout)
            .map_err(|e| SinkFlushError::failed(e.to_string()))
    }
}

/// A recording in progress.
pub struct RerunRecording {
    stream: RecordingStream,
    path: PathBuf,
    lanes: Vec<LaneEntities>,
    trail: VecDeque<(f64, Point3<f64>)>,
    arm: Arc<Arm>,
    /// What each lane's arm is drawn with (the same parts in every lane).
    body: Vec<BodyPart>,
    pose: ArmPose,
    /// Per link: some joint moves it (its pose is logged every step).
    moving: Vec<bool>,
    /// The scene, when a box of it moves along a path or at a velocity: each step logs the
    /// moving boxes where they are at its time (`None`: every box stands still, logged once).
    moving_scene: Option<crate::scene::Scene>,
    /// The scene's boxes, each where the recording last logged it, and whether it has been
    /// logged yet: a box is logged again only where it has moved (along its path, or dragged in
    /// a live session).
    boxes: Vec<(crate::scene::BoxObstacle, bool)>,
    /// The sphere cover drawn for each lane, and its world centres at the last pose.
    cover: Arc<SphereCover>,
    centres: Vec<[f32; 3]>,
    /// The time of the last step logged (s).
    last_t: f64,
    /// p_d's entity in each axis's tracking plot.
    reference_tracking: [String; 3],
    /// A write or flush failed (a full disk, say).
    failed: std::cell::Cell<bool>,
}

/// Logs a box (its body and its MPC ellipsoid) where it is, at the stream's current time.
fn log_box(s: &RecordingStream, b: &crate::scene::BoxObstacle) -> Result<(), re_sdk::RecordingStreamError> {
    let (entity, body, ellipsoid) = box_entities(b);
    s.log(entity.as_str(), &body)?;
    s.log(format!("{entity}/ellipsoid").as_str(), &ellipsoid)
}

/// A box that has moved less than this (m) since it was logged is not logged again.
const BOX_MOVED_M: f64 = 1e-4;

/// A box's entity path, its solid body and its MPC ellipsoid (wireframe), where it is now.
fn box_entities(b: &crate::scene::BoxObstacle) -> (String, Boxes3D, Ellipsoids3D) {
    let h = b.half_extents();
    let e = b.ellipsoid();
    (
        format!("world/obstacles/{}", b.name),
        Boxes3D::from_centers_and_half_sizes([point(&b.center)], [[h.x as f32, h.y as f32, h.z as f32]])
            .with_colors([color([120, 120, 120], 255)])
            .with_fill_mode(FillMode::Solid)
            .with_labels([b.name.as_str()]),
        Ellipsoids3D::from_centers_and_half_sizes(
            [point(&e.center)],
            [[e.semi_axes.x as f32, e.semi_axes.y as f32, e.semi_axes.z as f32]],
        )
        .with_colors([color([200, 200, 200], 90)])
        .with_fill_mode(FillMode::MajorWireframe),
    )
}

impl Drop for RerunRecording {
    /// After a failed write the SDK's own drop would wait, without a timeout, for a flush that
    /// the dead file writer never answers; the stream is leaked instead, so that no thread that
    /// ends a recording (a session's, at its end) can hang on a full disk.
    fn drop(&mut self) {
        if self.failed.get() {
            std::mem::forget(self.stream.clone());
        }
    }
}

/// The entity paths of one lane, built once, and what the events log last said of it.
struct LaneEntities {
    name: String,
    colour: Rgb,
    links: Vec<String>,
    /// One entity per part of [`RerunRecording::body`]: the arm turns [`CONTACT`]'s colour in
    /// contact.
    body: Vec<String>,
    cover: String,
    tool: String,
    /// `plots/{quantity}/{lane}` of [`ERRORS_AND_RETURNS`], then of [`COMPUTE_AND_SHIELD`].
    plots: Vec<String>,
    /// p_e per axis, beside p_d.
    tracking: [String; 3],
    /// r_T, r_U, r_O.
    reward: [String; 3],
    joint_speeds: Vec<String>,
    /// The lane is touching an obstacle, or the shield holds its tool back, as of its last
    /// step: the events log says when either begins and ends.
    in_contact: bool,
    held_back: bool,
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
struct BodyPart {
    link: usize,
    /// Entity name under the link (`mesh_0`, `visual_0`).
    name: String,
    /// Pose (and scale) in the link frame.
    origin: Isometry3<f64>,
    scale: nalgebra::Vector3<f64>,
    shape: BodyShape,
}

enum BodyShape {
    Primitive(Primitive),
    /// A part of a mesh file, by its index in the decoded parts.
    Mesh(Arc<[MeshPart]>, usize),
}

impl BodyPart {
    /// The arm's parts as `drawing` asks: its meshes, or its collision primitives when it has
    /// no meshes or one of them cannot be decoded (said once, with the reason).
    fn of(arm: &Arm, drawing: ArmDrawing) -> Vec<Self> {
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
    fn log_colour(&self, s: &RecordingStream, entity: &str, rgb: [u8; 3]) -> Result<(), re_sdk::RecordingStreamError> {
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
    fn log_static(&self, s: &RecordingStream, entity: &str) -> Result<(), re_sdk::RecordingStreamError> {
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
    fn new(lane: &RecordedLane, arm: &Arm, body: &[BodyPart]) -> Self {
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
    fn body_colour(&self, in_contact: bool) -> [u8; 3] {
        if in_contact { CONTACT } else { self.colour.0 }
    }
}

fn write_error(path: &Path) -> impl Fn(re_sdk::RecordingStreamError) -> RecordError + '_ {
    move |e| RecordError::Write {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

fn color([r, g, b]: [u8; 3], alpha: u8) -> Color {
    Color::from_unmultiplied_rgba(r, g, b, alpha)
}

fn quaternion(iso: &Isometry3<f64>) -> Quaternion {
    let q = iso.rotation.quaternion();
    Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32])
}

/// A rigid transform, clearing the transform's other fields (for static poses).
fn transform(iso: &Isometry3<f64>) -> Transform3D {
    let t = iso.translation.vector;
    Transform3D::from_translation_rotation([t.x as f32, t.y as f32, t.z as f32], quaternion(iso))
}

/// A pose update: only translation and rotation are written (a third of a full transform's
/// columns), as nothing else ever changes.
fn pose_update(iso: &Isometry3<f64>) -> Transform3D {
    let t = iso.translation.vector;
    Transform3D::update_fields()
        .with_translation([t.x as f32, t.y as f32, t.z as f32])
        .with_quaternion(quaternion(iso))
}

fn point(p: &Point3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

impl RerunRecording {
    pub fn start(
        file: &SharedFile,
        target: &RecordingTarget,
        setup: &Setup,
        lanes: &[RecordedLane],
        drawing: ArmDrawing,
    ) -> Result<Self, RecordError> {
        let path = file.path().to_owned();
        let stream = RecordingStreamBuilder::new(APPLICATION)
            .recording_id(target.id.clone())
            .recording_name(target.id.clone())
            // Chunks are cut at our own flushes (every second of steps), not on the SDK's 200 ms
            // clock: chunks of 4 rows made files three times larger.
            .batcher_config(ChunkBatcherConfig {
                flush_tick: BATCH_TICK,
                ..ChunkBatcherConfig::DEFAULT
            })
            .buffered()
            .map_err(|e| RecordError::Create {
                path: path.clone(),
                message: e.to_string(),
            })?;
        stream.set_sink(Box::new(SharedSink(file.sink.clone())));
        let described = stream
            .send_recording_name(target.name.clone())
            .and_then(|()| stream.send_property("run", &text_values(&target.properties)));
        described.map_err(|e| RecordError::Write {
            path: path.clone(),
            message: format!("recording name and properties: {e}"),
        })?;
        if !file.blueprint_sent.swap(true, Ordering::SeqCst) {
            let names: Vec<String> = lanes.iter().map(|l| l.name.clone()).collect();
            let messages = blueprint::messages(&names).map_err(|message| RecordError::Write {
                path: path.clone(),
                message: format!("blueprint: {message}"),
            })?;
            for message in messages.iter() {
                stream.record_msg(message.clone());
            }
        }
        let arm = setup.arm.clone();
        let home = setup.params.episode.home;
        let moving = arm
            .link_names()
            .iter()
            .map(|name| arm.link(name).is_some_and(|l| !arm.is_mounted(l)))
            .collect();
        let body = BodyPart::of(&arm, drawing);
        let recording = Self {
            failed: std::cell::Cell::new(false),
            moving_scene: setup.scene.moves().then(|| (*setup.scene).clone()),
            boxes: setup.scene.boxes.iter().map(|b| (b.clone(), !b.moves())).collect(),
            moving,
            pose: arm.pose(&home),
            stream,
            path,
            lanes: lanes.iter().map(|lane| LaneEntities::new(lane, &arm, &body)).collect(),
            body,
            trail: VecDeque::new(),
            cover: setup.cover.clone(),
            centres: Vec::new(),
            last_t: 0.0,
            reference_tracking: AXES.map(|axis| format!("{}/p_d", paths::tracking(axis))),
            arm,
        };
        recording.log_scene(setup)?;
        for index in 0..lanes.len() {
            recording.log_lane_statics(index)?;
        }
        for entity in &recording.reference_tracking {
            recording
                .stream
                .log_static(
                    entity.as_str(),
                    &SeriesLines::new()
                        .with_names(["p_d (reference)"])
                        .with_colors([color(REFERENCE, 255)])
                        .with_widths([2.0]),
                )
                .map_err(write_error(&recording.path))?;
        }
        recording.event(0.0, &Event::new(Level::Info, format!("{} begins", target.name)))?;
        Ok(recording)
    }

    fn log_scene(&self, setup: &Setup) -> Result<(), RecordError> {
        let s = &self.stream;
        let err = write_error(&self.path);
        s.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())
            .map_err(&err)?;
        if let Some(table) = setup.scene.table {
            // The table is a half-space; draw a 1.6 m square slab of it around the arm's reach.
            s.log_static(
                "world/table",
                &Boxes3D::from_centers_and_half_sizes([[0.3, 0.0, (table.height - 0.01) as f32]], [[0.8, 0.8, 0.01]])
                    .with_colors([color([150, 120, 90], 255)])
                    .with_fill_mode(FillMode::Solid),
            )
            .map_err(&err)?;
        }
        // Boxes are temporal data, not static: static data would hide any motion, scripted or
        // dragged by the operator. One that moves along a path is logged at every step
        // ([`RerunRecording::step`]); one that stands still once, at the start.
        s.set_duration_secs(TIMELINE, 0.0);
        for b in setup.scene.boxes.iter().filter(|b| !b.moves()) {
            log_box(s, b).map_err(&err)?;
        }
        s.log_static(
            "world/reference",
            &Points3D::update_fields()
                .with_colors([color(REFERENCE, 255)])
                .with_radii([0.015]),
        )
        .map_err(&err)?;
        s.log_static(
            "world/reference/trail",
            &LineStrips3D::update_fields()
                .with_colors([color(REFERENCE, 160)])
                .with_radii([0.003]),
        )
        .map_err(&err)
    }

    /// Logs box `index` at `center` (at the stream's current time) unless it is logged there
    /// already; an index the scene does not have is ignored.
    fn place_box(&mut self, index: usize, center: Point3<f64>) -> Result<(), RecordError> {
        let Some((b, logged)) = self.boxes.get_mut(index) else {
            return Ok(());
        };
        if *logged && (b.center - center).norm() < BOX_MOVED_M {
            return Ok(());
        }
        b.center = center;
        *logged = true;
        log_box(&self.stream, b).map_err(write_error(&self.path))
    }

    /// A lane's arm geometry (fixed to its link frames), its cover's radii and its series'
    /// styles, static; the arm's colour at t = 0, temporal, as contacts change it.
    fn log_lane_statics(&self, index: usize) -> Result<(), RecordError> {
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
        let lane_series = SeriesLines::new()
            .with_names([lane.name.as_str()])
            .with_colors([color(rgb, 255)]);
        for entity in &lane.plots {
            s.log_static(entity.as_str(), &lane_series).map_err(&err)?;
        }
        for entity in &lane.tracking {
            s.log_static(
                entity.as_str(),
                &SeriesLines::new()
                    .with_names([format!("{} p_e", lane.name)])
                    .with_colors([color(rgb, 255)]),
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

    /// Logs `event` in the events log at `t` (s).
    pub fn event(&self, t: f64, event: &Event) -> Result<(), RecordError> {
        let level = match event.level {
            Level::Info => TextLogLevel::INFO,
            Level::Warn => TextLogLevel::WARN,
            Level::Error => TextLogLevel::ERROR,
        };
        self.stream.set_duration_secs(TIMELINE, t);
        self.stream
            .log(paths::EVENTS, &TextLog::new(event.text.as_str()).with_level(level))
            .map_err(write_error(&self.path))
    }

    /// The time of the last step logged (s).
    pub fn last_t(&self) -> f64 {
        self.last_t
    }

    /// Logs step at `t`; the reference itself only with `with_reference` (an episode recorded
    /// lane after lane logs it once).
    ///
    /// `boxes` are the scene's boxes where a live session has them at `t` (empty: where the
    /// scene file puts them at `t`); each is logged where it has moved since it was last logged.
    pub fn step(
        &mut self,
        t: f64,
        p_d: Point3<f64>,
        with_reference: bool,
        boxes: &[Point3<f64>],
        lanes: &[Option<LaneSample>],
    ) -> Result<(), RecordError> {
        self.stream.set_duration_secs(TIMELINE, t);
        self.last_t = self.last_t.max(t);
        if with_reference {
            if boxes.is_empty() {
                // Offline: where the scene file's paths put the moving boxes at `t`.
                for index in 0..self.boxes.len() {
                    let scripted = self
                        .moving_scene
                        .as_ref()
                        .and_then(|scene| scene.boxes.get(index))
                        .filter(|b| b.moves())
                        .map(|b| b.placement_at(t).0);
                    if let Some(center) = scripted {
                        self.place_box(index, center)?;
                    }
                }
            } else {
                // Live: where the session has them (its own scene clock, and the operator's
                // drags), which the scene file alone cannot tell.
                for (index, center) in boxes.iter().enumerate() {
                    self.place_box(index, *center)?;
                }
            }
        }
        let s = &self.stream;
        let err = write_error(&self.path);
        if with_reference {
            s.log("world/reference", &Points3D::new([point(&p_d)])).map_err(&err)?;
            self.trail.push_back((t, p_d));
            while self.trail.front().is_some_and(|(t0, _)| t - t0 > TRAIL_SECONDS) {
                self.trail.pop_front();
            }
            s.log(
                "world/reference/trail",
                &LineStrips3D::new([self.trail.iter().map(|(_, p)| point(p)).collect::<Vec<_>>()]),
            )
            .map_err(&err)?;
            for (entity, value) in self.reference_tracking.iter().zip(p_d.iter()) {
                s.log(entity.as_str(), &Scalars::single(*value)).map_err(&err)?;
            }
        }
        for (lane, sample) in self.lanes.iter_mut().zip(lanes) {
            let Some(sample) = sample else { continue };
            let reached = &sample.reached;
            if reached.collision != lane.in_contact {
                lane.in_contact = reached.collision;
                let event = if reached.collision {
                    let depth = reached
                        .d_o
                        .map_or_else(String::new, |d| format!(" (d_O = {:.1} mm)", d * 1000.0));
                    TextLog::new(format!("{}: contact begins{depth}", lane.name)).with_level(TextLogLevel::WARN)
                } else {
                    TextLog::new(format!("{}: contact ends", lane.name)).with_level(TextLogLevel::INFO)
                };
                s.log(paths::EVENTS, &event).map_err(&err)?;
                let colour = lane.body_colour(reached.collision);
                for (part, entity) in self.body.iter().zip(&lane.body) {
                    part.log_colour(s, entity, colour).map_err(&err)?;
                }
            }
            let held_back = reached.intervention.is_some_and(|i| i.held_back);
            if held_back != lane.held_back {
                lane.held_back = held_back;
                let text = if held_back {
                    "the shield holds the tool back (no safe motion towards the reference)"
                } else {
                    "the shield lets the tool go on"
                };
                s.log(
                    paths::EVENTS,
                    &TextLog::new(format!("{}: {text}", lane.name)).with_level(TextLogLevel::INFO),
                )
                .map_err(&err)?;
            }
            self.arm.pose_into(&reached.q, &mut self.pose);
            for ((entity, pose), moving) in lane.links.iter().zip(self.pose.links()).zip(&self.moving) {
                if *moving {
                    s.log(entity.as_str(), &pose_update(pose)).map_err(&err)?;
                }
            }
            self.centres.clear();
            self.centres
                .extend(self.cover.world_spheres(&self.pose).map(|(c, _)| point(&c)));
            s.log(
                lane.cover.as_str(),
                &Ellipsoids3D::update_fields().with_centers(self.centres.iter().copied()),
            )
            .map_err(&err)?;
            s.log(lane.tool.as_str(), &Points3D::new([point(&reached.p_e)]))
                .map_err(&err)?;
            // In the order of `LaneEntities::plots`.
            let values = [
                Some((reached.p_e - p_d).norm()),
                reached.d_o,
                Some(sample.returns.j_n),
                Some(sample.returns.j_hat_n),
                Some(reached.compute_us),
                reached.intervention.map(|i| i.correction_max),
                reached.intervention.and_then(|i| i.min_h_m),
                reached.watch.and_then(|w| Some(w.ood_score? / w.threshold?)),
                reached.watch.map(|w| f64::from(u8::from(w.in_charge == InCharge::Mpc))),
            ];
            for (entity, value) in lane.plots.iter().zip(values) {
                if let Some(v) = value {
                    s.log(entity.as_str(), &Scalars::single(v)).map_err(&err)?;
                }
            }
            for (entity, v) in lane.tracking.iter().zip(reached.p_e.iter()) {
                s.log(entity.as_str(), &Scalars::single(*v)).map_err(&err)?;
            }
            let terms = [reached.reward.r_t, reached.reward.r_u, reached.reward.r_o];
            for (entity, v) in lane.reward.iter().zip(terms) {
                s.log(entity.as_str(), &Scalars::single(v)).map_err(&err)?;
            }
            for (entity, v) in lane.joint_speeds.iter().zip(reached.qd.iter()) {
                s.log(entity.as_str(), &Scalars::single(*v)).map_err(&err)?;
            }
        }
        Ok(())
    }

    /// Sends the property `name` (under `/__properties/`), its fields as text.
    pub fn property(&self, name: &str, fields: &[(String, String)]) -> Result<(), RecordError> {
        self.stream
            .send_property(name, &text_values(fields))
            .map_err(|e| RecordError::Write {
                path: self.path.clone(),
                message: format!("property {name}: {e}"),
            })
    }

    pub fn flush(&self) -> Result<(), RecordError> {
        self.stream.flush_with_timeout(FLUSH_TIMEOUT).map_err(|e| {
            self.failed.set(true);
            RecordError::Write {
                path: self.path.clone(),
                message: format!("flush: {e}"),
            }
        })
    }
}

/// Fields as a property the viewer shows: each a text component.
fn text_values(fields: &[(String, String)]) -> AnyValues {
    fields
        .iter()
        // A field needs a name (only an empty key fails).
        .filter_map(|(key, value)| Some((re_sdk::ComponentIdentifier::try_new(key).ok()?, value)))
        .fold(AnyValues::default(), |values, (key, value)| {
            values.with_component::<Text>(key, [value.clone()])
        })
}
