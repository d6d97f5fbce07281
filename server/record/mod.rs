//! Session recordings for the Rerun viewer (`.rrd` files): what a console session, a `run` or an
//! `eval` did, step by step, to inspect later with `rerun FILE.rrd`.
//!
//! One recording holds one reference followed by one or more *lanes* (a controller driving its
//! own arm), all on the `sim_time` timeline (s since the episode started). Entity paths:
//!
//! | path | what |
//! |---|---|
//! | `world` | view coordinates (z up) |
//! | `world/table`, `world/obstacles/{box}` | the scene; `…/{box}/ellipsoid` the MPC's over-approximation (a box is logged again where it moves) |
//! | `world/reference`, `world/reference/trail` | p_d, and its last [`TRAIL_SECONDS`] |
//! | `world/lanes/{lane}/links/{link}` | each link's pose (per step); its meshes (`mesh_{i}`, `Mesh3D`, static; `eval`'s files: its collision primitives, `visual_{i}`), in the lane's colour, red in contact |
//! | `world/lanes/{lane}/tool` | p_e |
//! | `world/cover/{lane}` | the sphere cover the MPC and the shield constrain (one subtree: one toggle hides every lane's) |
//! | `events` | a text log: the recording's start and end, contacts, the shield holding the tool back; in sessions also playing, paused, E-STOP, operator lost, lanes held, missed ticks and errors |
//! | `plots/tracking/{x,y,z}/p_d`, `…/{lane}` | p_d and each lane's p_e per axis (the paper's Figs. 7, 9, 11) |
//! | `plots/{quantity}/{lane}` | tracking error, d_O, J_n (39), Ĵ_n (40), compute time, the shield's correction and clearance, the OOD score, who is in charge |
//! | `plots/reward/{lane}/{r_T,r_U,r_O}` | the reward terms (27)–(29) |
//! | `plots/joint_speeds/{lane}/{joint}` | the joint-speed commands |
//!
//! Lanes are coloured by controller ([`crate::control::ControllerKind::colour`]), as in the
//! console and the figures.
//!
//! A blueprint (`blueprint.rs`) opens one 3D view per lane side by side, and the overlay, beside
//! the plots in tabs. ([`meshcat`] mirrors the console live to a
//! meshcat server instead; feature `meshcat`.) The file is streamed while the session runs
//! and flushed every [`FLUSH_EVERY`] steps, so a killed server leaves a file readable up to its
//! last flush. Recording is the cargo feature `record` (on by default): without it,
//! [`Recording::create`] says so and nothing else changes.

#[cfg(feature = "record")]
mod blueprint;
pub mod events;
#[cfg(feature = "meshcat")]
pub mod meshcat;
#[cfg(feature = "record")]
mod rerun;
pub mod sink;
pub mod store;

use std::path::{Path, PathBuf};

use nalgebra::Point3;

use crate::config::Setup;
use crate::control::reward::Returns;
use crate::control::{ControllerKind, Rgb, lane_colours};
use crate::episode::{StepRecord, Tally};
#[cfg(feature = "record")]
use events::{Event, Level};
use events::{SessionEvents, SessionMoment};

/// How much of the reference's past the trail shows (s).
pub const TRAIL_SECONDS: f64 = 2.0;

/// Steps between flushes to disk (1 s at the paper's 50 ms).
pub const FLUSH_EVERY: u64 = 20;

/// Why a recording could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("this build has no Rerun recording (it was built without the cargo feature `record`)")]
    Disabled,
    #[error("cannot create recording {}: {message}", path.display())]
    Create { path: PathBuf, message: String },
    #[error("recording {}: {message}", path.display())]
    Write { path: PathBuf, message: String },
    #[error("a recording needs at least one lane")]
    NoLane,
}

/// What one lane did in one step, as recorded: the step, and J_n (39) and Ĵ_n (40) up to and
/// including it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneSample {
    pub reached: StepRecord,
    pub returns: Returns,
}

impl LaneSample {
    /// A step record, with the returns accumulated up to and including it.
    pub fn of_step(step: &StepRecord, returns: &Returns) -> Self {
        Self {
            reached: *step,
            returns: *returns,
        }
    }
}

/// A lane as a recording shows it: its entity name and its colour.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedLane {
    /// Its entity name (`mpc`, `drl+shield`, `mpc_2`).
    pub name: String,
    pub colour: Rgb,
}

impl RecordedLane {
    /// Lanes of these controllers, in this order, with these names: each in its controller's
    /// colour, shaded where the controller ran in an earlier lane too.
    pub fn of(lanes: &[(String, ControllerKind)]) -> Vec<Self> {
        let kinds: Vec<ControllerKind> = lanes.iter().map(|(_, k)| *k).collect();
        lanes
            .iter()
            .zip(lane_colours(&kinds))
            .map(|((name, _), colour)| Self {
                name: name.clone(),
                colour,
            })
            .collect()
    }

    /// Lanes of these controllers named after them, numbered where one appears again
    /// (`mpc`, `mpc_2`): a console session's.
    pub fn numbered(kinds: &[ControllerKind]) -> Vec<Self> {
        let named: Vec<(String, ControllerKind)> = kinds
            .iter()
            .enumerate()
            .map(|(i, kind)| {
                let before = kinds[..i].iter().filter(|k| *k == kind).count();
                let name = if before == 0 {
                    kind.to_string()
                } else {
                    format!("{kind}_{}", before + 1)
                };
                (name, *kind)
            })
            .collect();
        Self::of(&named)
    }
}

/// The application every recording belongs to: the viewer groups them under it, and its
/// blueprint applies to all of them.
pub const APPLICATION: &str = "shared-control";

/// What a recording is called in the viewer, and what it is of: its name is what the viewer
/// lists, its properties (controllers, trace, scene, …) are under `/__properties/run` and the
/// summary (each lane's J_n, Ĵ_n and contacts) under `/__properties/summary` once it ends.
#[derive(Debug, Clone)]
pub struct RecordingTarget {
    /// The recording's id, e.g. `session-3` or `mpc/set1-seed1-000`.
    pub id: String,
    /// What the viewer lists, e.g. `MPC on set1-seed1-000`; the id unless set.
    pub name: String,
    /// (key, value) pairs describing the run.
    pub properties: Vec<(String, String)>,
}

impl RecordingTarget {
    pub fn new(id: impl Into<String>) -> Self {
        let id = id.into();
        Self {
            name: id.clone(),
            id,
            properties: Vec::new(),
        }
    }

    pub fn named(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    pub fn with(mut self, key: &str, value: impl ToString) -> Self {
        self.properties.push((key.to_owned(), value.to_string()));
        self
    }

    /// The properties every recording of `setup` has: the scene and the control period.
    pub fn of_setup(self, setup: &Setup) -> Self {
        let boxes: Vec<String> = setup
            .scene
            .boxes
            .iter()
            .map(|b| {
                format!(
                    "{} at ({:.3}, {:.3}, {:.3}) m, {:.3}×{:.3}×{:.3} m",
                    b.name, b.center.x, b.center.y, b.center.z, b.size.x, b.size.y, b.size.z
                )
            })
            .collect();
        self.with(
            "boxes",
            if boxes.is_empty() {
                "none".to_owned()
            } else {
                boxes.join("; ")
            },
        )
        .with(
            "table_height_m",
            setup
                .scene
                .table
                .map_or_else(|| "none".to_owned(), |t| format!("{:.3}", t.height)),
        )
        .with("period_s", setup.period())
    }
}

/// One recording being written.
pub struct Recording {
    #[cfg(feature = "record")]
    inner: rerun::RerunRecording,
    path: PathBuf,
    /// Per lane, for [`Recording::lane_step`]: the episode's tally so far and the steps logged.
    tallies: Vec<Tally>,
    logged: Vec<u64>,
    /// Per lane (named as at creation), for the summary property: steps, returns, contact steps.
    lanes: Vec<String>,
    ends: Vec<(u64, Returns, u64)>,
    /// A live session's events so far ([`Recording::note`]).
    session: SessionEvents,
    /// Steps between flushes ([`FLUSH_EVERY`], or what [`Recording::flushed_every`] set).
    flush_every: u64,
}

/// An `.rrd` file that one or more recordings write into (`eval` writes one per trace). The
/// file is finished, with its index footer, when the last recording and handle are dropped.
#[derive(Clone)]
pub struct RecordFile {
    #[cfg(feature = "record")]
    shared: rerun::SharedFile,
    path: PathBuf,
}

impl RecordFile {
    /// Creates (or truncates) `path`.
    pub fn create(path: &Path) -> Result<Self, RecordError> {
        #[cfg(feature = "record")]
        {
            Ok(Self {
                shared: rerun::SharedFile::create(path)?,
                path: path.to_owned(),
            })
        }
        #[cfg(not(feature = "record"))]
        {
            let _ = path;
            Err(RecordError::Disabled)
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Recording {
    /// Creates `path` for one recording: the blueprint, the scene and each lane's arm, drawn
    /// with the URDF's meshes (the UR5's own: about 2 MB per lane, logged once).
    pub fn create(
        path: &Path,
        target: &RecordingTarget,
        setup: &Setup,
        lanes: &[RecordedLane],
    ) -> Result<Self, RecordError> {
        Self::start(&RecordFile::create(path)?, target, setup, lanes, true)
    }

    /// Starts a recording in `file` (the blueprint is written with the file's first recording).
    /// A file of many recordings (`eval --record`: one per trace) draws the arms with their
    /// collision primitives, as the meshes would add 2 MB per lane to every one of them.
    pub fn in_file(
        file: &RecordFile,
        target: &RecordingTarget,
        setup: &Setup,
        lanes: &[RecordedLane],
    ) -> Result<Self, RecordError> {
        Self::start(file, target, setup, lanes, false)
    }

    fn start(
        file: &RecordFile,
        target: &RecordingTarget,
        setup: &Setup,
        lanes: &[RecordedLane],
        meshes: bool,
    ) -> Result<Self, RecordError> {
        if lanes.is_empty() {
            return Err(RecordError::NoLane);
        }
        #[cfg(not(feature = "record"))]
        let _ = (target, setup, meshes);
        #[cfg(feature = "record")]
        let drawing = if meshes {
            rerun::ArmDrawing::Meshes
        } else {
            rerun::ArmDrawing::Primitives
        };
        Ok(Self {
            #[cfg(feature = "record")]
            inner: rerun::RerunRecording::start(&file.shared, target, setup, lanes, drawing)?,
            path: file.path().to_owned(),
            tallies: vec![Tally::running(); lanes.len()],
            logged: vec![0; lanes.len()],
            lanes: lanes.iter().map(|l| l.name.clone()).collect(),
            ends: vec![(0, Returns::default(), 0); lanes.len()],
            session: SessionEvents::default(),
            flush_every: FLUSH_EVERY,
        })
    }

    /// The same recording flushed every `steps` steps (a console session's: every tick, so
    /// that a full disk shows in the session's status at the next tick).
    pub fn flushed_every(mut self, steps: u64) -> Self {
        self.flush_every = steps.max(1);
        self
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Notes a live session's state at `t` (s): what changed since the last tick goes into the
    /// events log ([`events`]).
    pub fn note(&mut self, t: f64, moment: &SessionMoment) -> Result<(), RecordError> {
        let events = self.session.changes(t, moment, &self.lanes);
        #[cfg(feature = "record")]
        for event in &events {
            self.inner.event(t, event)?;
        }
        #[cfg(not(feature = "record"))]
        let _ = events;
        Ok(())
    }

    /// Records step `k` at `t` (s) of a live session: the reference, the boxes where they are
    /// (dragged by the operator, or along their paths) and, for each lane (in
    /// [`Recording::create`]'s order; `None` for a lane that did not step), what it did.
    pub fn step(
        &mut self,
        k: u64,
        t: f64,
        p_d: Point3<f64>,
        boxes: &[Point3<f64>],
        lanes: &[Option<LaneSample>],
    ) -> Result<(), RecordError> {
        self.tally_samples(lanes);
        #[cfg(feature = "record")]
        {
            self.inner.step(t, p_d, true, boxes, lanes)?;
            if (k + 1).is_multiple_of(self.flush_every) {
                self.flush()?;
            }
            Ok(())
        }
        #[cfg(not(feature = "record"))]
        {
            let _ = (k, t, p_d, boxes, lanes);
            Ok(())
        }
    }

    /// Records the next step of lane `lane` (its index in the lanes given at creation) while an
    /// episode runs: J_n and Ĵ_n are accumulated here, lane 0 also logs the reference, and the
    /// file is flushed every [`FLUSH_EVERY`] steps.
    pub fn lane_step(&mut self, lane: usize, step: &StepRecord) -> Result<(), RecordError> {
        let lanes = self.tallies.len();
        if lane >= lanes {
            return Err(RecordError::Write {
                path: self.path.clone(),
                message: format!("lane {lane} does not exist (the recording has {lanes})"),
            });
        }
        self.tallies[lane].add(step);
        self.logged[lane] += 1;
        #[cfg(feature = "record")]
        {
            let mut samples = vec![None; lanes];
            samples[lane] = Some(LaneSample::of_step(step, &self.tallies[lane].returns));
            self.tally_samples(&samples);
            self.inner.step(step.t, step.p_d, lane == 0, &[], &samples)?;
            if self.logged[lane].is_multiple_of(self.flush_every) {
                self.flush()?;
            }
        }
        Ok(())
    }

    /// Records a whole, finished episode of lane `lane` and flushes once.
    pub fn episode(&mut self, lane: usize, steps: &[StepRecord]) -> Result<(), RecordError> {
        let lanes = self.tallies.len();
        if lane >= lanes {
            return Err(RecordError::Write {
                path: self.path.clone(),
                message: format!("lane {lane} does not exist (the recording has {lanes})"),
            });
        }
        #[cfg(feature = "record")]
        {
            let mut tally = Tally::running();
            let mut samples = vec![None; lanes];
            for step in steps {
                tally.add(step);
                samples[lane] = Some(LaneSample::of_step(step, &tally.returns));
                self.tally_samples(&samples);
                self.inner.step(step.t, step.p_d, lane == 0, &[], &samples)?;
            }
        }
        #[cfg(not(feature = "record"))]
        let _ = steps;
        self.flush()
    }

    /// Writes what was logged so far to disk.
    pub fn flush(&self) -> Result<(), RecordError> {
        #[cfg(feature = "record")]
        {
            self.inner.flush()
        }
        #[cfg(not(feature = "record"))]
        {
            Ok(())
        }
    }

    /// Flushes and closes the recording (the file is closed when the last recording sharing it
    /// ends), with the summary property: per lane its steps, J_n (39), Ĵ_n (40) and contact steps.
    pub fn finish(self) -> Result<(), RecordError> {
        #[cfg(feature = "record")]
        {
            let mut summary = Vec::new();
            let mut ends = Vec::new();
            for (lane, (steps, returns, contacts)) in self.lanes.iter().zip(&self.ends) {
                summary.push((format!("{lane}.steps"), steps.to_string()));
                summary.push((format!("{lane}.J_n"), format!("{:.3}", returns.j_n)));
                summary.push((format!("{lane}.J_hat_n"), format!("{:.3}", returns.j_hat_n)));
                summary.push((format!("{lane}.collision_steps"), contacts.to_string()));
                ends.push(format!(
                    "{lane} {steps} steps, J_n {:.0}, Ĵ_n {:.0}, {contacts} contact steps",
                    returns.j_n, returns.j_hat_n
                ));
            }
            self.inner.property("summary", &summary)?;
            let text = format!("the recording ends: {}", ends.join("; "));
            self.inner.event(self.inner.last_t(), &Event::new(Level::Info, text))?;
        }
        self.flush()
    }

    /// Keeps each stepped lane's latest returns and counts its steps and contact steps.
    fn tally_samples(&mut self, samples: &[Option<LaneSample>]) {
        for (end, sample) in self.ends.iter_mut().zip(samples) {
            if let Some(sample) = sample {
                end.0 += 1;
                end.1 = sample.returns;
                end.2 += u64::from(sample.reached.collision);
            }
        }
    }
}
