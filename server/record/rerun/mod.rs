//! The Rerun side of [`super::Recording`]: entity paths and archetypes (see the table in
//! `record/mod.rs`); the viewer's layout is `blueprint.rs`'s. Only this folder and that file
//! know the Rerun SDK. Here: the recording and its steps; the scene's entities in [`scene`],
//! each lane's arm in [`arm`], the shared `.rrd` file in [`file`], and the conversions of our
//! types to the SDK's in [`convert`].

mod arm;
mod convert;
mod file;
mod scene;

pub use arm::ArmDrawing;
use arm::{BodyPart, LaneEntities};
use convert::*;
pub use file::SharedFile;
use file::SharedSink;

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Duration;

use nalgebra::Point3;
use re_sdk::log::ChunkBatcherConfig;
use re_sdk::{RecordingStream, RecordingStreamBuilder};
use re_sdk_types::archetypes::{Ellipsoids3D, LineStrips3D, Points3D, Scalars, SeriesLines, TextLog};
use re_sdk_types::components::TextLogLevel;

use super::blueprint::{self, AXES, paths};
use super::events::{Event, Level};
use super::{APPLICATION, LaneSample, RecordError, RecordedLane, RecordingTarget, TRAIL_SECONDS};
use crate::config::Setup;
use crate::control::InCharge;
use crate::robot::{Arm, ArmPose, SphereCover};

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
                        .obstacle_distance()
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
                reached.obstacle_distance(),
                Some(sample.returns.j_n),
                Some(sample.returns.j_hat_n),
                Some(reached.compute_us),
                reached.intervention.map(|i| i.correction_max),
                reached.intervention.and_then(|i| i.min_h_m),
                reached.watch.and_then(|w| Some(w.ood_score? / w.threshold?)),
                reached
                    .watch
                    .and_then(|w| Some(w.failure_score? / w.failure_threshold?)),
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
