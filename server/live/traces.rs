//! The console's traces: the built-in generated ones (`set1:0` … `set3:9`, made on first use)
//! and the ones users upload, with the JSON shape of a trace listing and of an upload error
//! (what, and where: line and column, or sample).

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::Serialize;

use crate::reference::synth::{self, TraceSet};
use crate::reference::{Location, Trace, TraceError};

/// Built-in traces per set, and their generator settings (the eval default seed, 40 s; the
/// `real` set's are its first shapes' recorded motion, as long as each lasts).
pub const BUILTIN_PER_SET: u32 = 10;
pub const BUILTIN_SEED: u64 = 2026;
pub const BUILTIN_DURATION_S: f64 = 40.0;
const BUILTIN_SETS: [TraceSet; 4] = [TraceSet::Set1, TraceSet::Set2, TraceSet::Set3, TraceSet::Real];

/// Most uploaded traces kept at once.
pub const MAX_UPLOADS: usize = 64;

/// Most samples the uploaded traces may hold together (about 256 MB in memory): a trace may
/// have up to [`crate::reference::MAX_TRACE_SAMPLES`], but not every upload slot at once.
pub const MAX_STORED_SAMPLES: usize = 8_000_000;

/// Why an upload cannot be kept.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StoreFull {
    #[error("{MAX_UPLOADS} traces are stored, the most kept")]
    Count,
    #[error(
        "the stored traces hold {stored} samples and this one {adding}; together they may hold {MAX_STORED_SAMPLES}"
    )]
    Samples { stored: usize, adding: usize },
}

/// A trace as listed to clients.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TraceInfo {
    pub id: String,
    pub name: String,
    /// `builtin` or `uploaded`.
    pub kind: &'static str,
    pub duration_s: f64,
    pub samples: usize,
    /// What the trace is: its set's description, or the uploaded file's name.
    pub description: String,
}

/// An upload refused, as a client receives it.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct UploadError {
    /// The whole message, e.g. `hand.csv:3:2: field `x`: `oops` is not a number`.
    pub message: String,
    pub line: Option<u64>,
    pub column: Option<usize>,
    pub sample: Option<usize>,
    /// What is wrong, without the where.
    pub reason: String,
}

impl From<&TraceError> for UploadError {
    fn from(e: &TraceError) -> Self {
        let (line, column, sample) = match e.location {
            Location::File => (None, None, None),
            Location::Line { line, column } => (Some(line), column, None),
            Location::Sample(i) => (None, None, Some(i)),
        };
        Self {
            message: e.to_string(),
            line,
            column,
            sample,
            reason: e.problem.to_string(),
        }
    }
}

/// Uploaded traces, by id.
#[derive(Debug, Default)]
pub struct TraceStore {
    uploaded: BTreeMap<u64, Arc<Trace>>,
    next_id: u64,
}

fn info(id: String, kind: &'static str, trace: &Trace, description: String) -> TraceInfo {
    TraceInfo {
        id,
        name: trace.name().to_owned(),
        kind,
        duration_s: trace.duration(),
        samples: trace.samples().len(),
        description,
    }
}

/// A built-in trace by id (`set2:7`).
pub fn builtin(id: &str) -> Option<Trace> {
    let (set, index) = id.split_once(':')?;
    let set: TraceSet = set.parse().ok()?;
    let index: u32 = index.parse().ok()?;
    (BUILTIN_SETS.contains(&set) && index < BUILTIN_PER_SET)
        .then(|| synth::generate(set, BUILTIN_SEED, index, BUILTIN_DURATION_S))
}

impl TraceStore {
    /// Keeps an uploaded trace, unless the store is full.
    pub fn insert(&mut self, trace: Trace) -> Result<TraceInfo, StoreFull> {
        if self.uploaded.len() >= MAX_UPLOADS {
            return Err(StoreFull::Count);
        }
        let stored: usize = self.uploaded.values().map(|t| t.samples().len()).sum();
        let adding = trace.samples().len();
        if stored + adding > MAX_STORED_SAMPLES {
            return Err(StoreFull::Samples { stored, adding });
        }
        self.next_id += 1;
        let id = self.next_id;
        let listed = info(
            format!("upload:{id}"),
            "uploaded",
            &trace,
            format!("uploaded {}", trace.name()),
        );
        self.uploaded.insert(id, Arc::new(trace));
        Ok(listed)
    }

    /// Forgets an uploaded trace; false when there was none by that id.
    pub fn remove(&mut self, id: &str) -> bool {
        upload_number(id).is_some_and(|n| self.uploaded.remove(&n).is_some())
    }

    /// A trace by id, uploaded or built-in.
    pub fn get(&self, id: &str) -> Option<Arc<Trace>> {
        match upload_number(id) {
            Some(n) => self.uploaded.get(&n).cloned(),
            None => builtin(id).map(Arc::new),
        }
    }

    /// Uploaded traces first (newest last), then the built-in ones.
    pub fn list(&self) -> Vec<TraceInfo> {
        let mut all: Vec<TraceInfo> = self
            .uploaded
            .iter()
            .map(|(id, t)| info(format!("upload:{id}"), "uploaded", t, format!("uploaded {}", t.name())))
            .collect();
        for set in BUILTIN_SETS {
            for index in 0..BUILTIN_PER_SET {
                let id = format!("{set}:{index}");
                if let Some(trace) = builtin(&id) {
                    all.push(info(id, "builtin", &trace, set.description().to_owned()));
                }
            }
        }
        all
    }
}

fn upload_number(id: &str) -> Option<u64> {
    id.strip_prefix("upload:")?.parse().ok()
}
