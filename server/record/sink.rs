//! A session's recording written on a thread of its own, from what the live metronome hands
//! over each tick: disk I/O can never delay a tick. Ticks that find the backlog full are counted
//! and dropped; a failure (to start, to create the file, to write) is put where the session's
//! status shows it, within a tick (the file is flushed every tick). Nothing is written before
//! an arm first steps: a session in which none ever did (the default session of a server nobody
//! drove, one replaced at once) costs no more than an empty file, deleted at its end, instead of
//! every lane's meshes.

use std::sync::mpsc::{self, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use nalgebra::Point3;

use super::events::SessionMoment;
use super::store::SessionFile;
use super::{LaneSample, RecordedLane, Recording, RecordingTarget};
use crate::control::ControllerKind;
use crate::sync::lock;

/// Ticks waiting for the recorder thread before new ones are dropped (5 s at 50 ms).
const RECORDER_BACKLOG: usize = 100;

/// One tick of a session, as the recorder gets it.
#[derive(Debug, Clone)]
pub struct SessionTick {
    pub k: u64,
    /// Session time (s).
    pub t: f64,
    /// The reference the lanes that stepped are scored against.
    pub p_d: Point3<f64>,
    /// The boxes where the session has them (dragged, or moving along their paths).
    pub boxes: Vec<Point3<f64>>,
    /// Per lane, its sample if it stepped since the last tick.
    pub lanes: Vec<Option<LaneSample>>,
    /// The session's and the lanes' state, for the events log.
    pub moment: SessionMoment,
}

/// A session's recording, written on its own thread.
pub struct SessionRecorder {
    ticks: Option<SyncSender<SessionTick>>,
    thread: Option<JoinHandle<()>>,
    path: std::path::PathBuf,
    dropped: u64,
}

impl SessionRecorder {
    /// Starts the recorder thread; a failure (to start, to create the file, to write) is put in
    /// `error`, which the session's status shows.
    pub fn spawn(
        file: SessionFile,
        id: u64,
        lanes: &[ControllerKind],
        source: &str,
        setup: &crate::config::Setup,
        error: Arc<Mutex<Option<String>>>,
    ) -> Self {
        let (ticks, inbox) = mpsc::sync_channel::<SessionTick>(RECORDER_BACKLOG);
        // Lane entity names: the controller, numbered when it appears more than once.
        let lanes = RecordedLane::numbered(lanes);
        let names: Vec<String> = lanes.iter().map(|l| l.name.clone()).collect();
        let setup = setup.clone();
        let source = source.to_owned();
        let path = file.path().to_owned();
        let failed = error.clone();
        let fail = move |message: String| {
            tracing::warn!("session {id}: {message}");
            *lock(&failed) = Some(message);
        };
        let thread = std::thread::Builder::new().name(format!("record-{id}")).spawn(move || {
            let target = RecordingTarget::new(format!("session-{id}"))
                .named(format!("session {id}: {} on {source}", names.join(", ")))
                .with("controllers", names.join(", "))
                .with("reference", &source)
                .of_setup(&setup);
            // The file (held as being written until this thread ends) gets its header, the
            // scene and the lanes' meshes when an arm first steps.
            let path = file.path().to_owned();
            let mut recording: Option<Recording> = None;
            while let Ok(tick) = inbox.recv() {
                if recording.is_none() && tick.lanes.iter().any(Option::is_some) {
                    match Recording::create(&path, &target, &setup, &lanes) {
                        Ok(r) => recording = Some(r.flushed_every(1)),
                        Err(e) => return fail(format!("not recorded: {e}")),
                    }
                }
                let Some(recording) = recording.as_mut() else { continue };
                let written = recording
                    .note(tick.t, &tick.moment)
                    .and_then(|()| recording.step(tick.k, tick.t, tick.p_d, &tick.boxes, &tick.lanes));
                if let Err(e) = written {
                    return fail(format!("recording stopped at tick {}: {e}", tick.k));
                }
            }
            match recording {
                Some(recording) => {
                    if let Err(e) = recording.finish() {
                        fail(e.to_string());
                    }
                }
                None => {
                    if let Err(e) = std::fs::remove_file(&path) {
                        tracing::warn!("{}: cannot remove the empty recording: {e}", path.display());
                    }
                }
            }
            drop(file);
        });
        let thread = match thread {
            Ok(thread) => Some(thread),
            Err(e) => {
                *lock(&error) = Some(format!("not recorded: no thread for the recorder ({e})"));
                None
            }
        };
        Self {
            ticks: Some(ticks),
            thread,
            path,
            dropped: 0,
        }
    }

    pub fn file_name(&self) -> String {
        self.path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }

    /// Hands a tick to the recorder, with the count of ticks dropped so far (the recorder
    /// fell behind) for its events log.
    pub fn tick(&mut self, mut tick: SessionTick) {
        tick.moment.unrecorded_ticks = self.dropped;
        if let Some(ticks) = &self.ticks
            && let Err(TrySendError::Full(_)) = ticks.try_send(tick)
        {
            self.dropped += 1;
        }
    }
}

impl Drop for SessionRecorder {
    fn drop(&mut self) {
        drop(self.ticks.take());
        if let Some(thread) = self.thread.take()
            && thread.join().is_err()
        {
            tracing::error!("the recorder thread panicked");
        }
        if self.dropped > 0 {
            tracing::warn!(
                "{}: {} ticks were not recorded (the disk was too slow)",
                self.path.display(),
                self.dropped
            );
        }
    }
}
