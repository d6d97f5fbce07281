//! Evaluation: every controller of a plan on every trace of its test sets, each episode through
//! the one episode loop ([`crate::episode::run`]) on the simulated arm from home, in parallel on
//! all cores; then the paper's comparisons over the per-episode J_n (39) and Ĵ_n (40): Table 2
//! (set1, mean and standard deviation), Table 3 (per set, and the change relative to set1), and
//! the figures of tracking and joint speeds.
//!
//! A plan can be split into disjoint shards (trace k belongs to shard k mod n) that run as
//! separate jobs; [`results::Results::merge`] adds their outputs up to what one run writes.

pub mod aggregate;
pub mod contender;
pub mod export;
pub mod failure;
pub mod figures;
pub mod report;
pub mod results;
pub mod roc;
pub mod series;
pub mod stats;

pub use contender::Contender;

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::Setup;
use crate::control::Controllers;
use crate::episode::{self, Summary};
use crate::record::{RecordFile, RecordedLane, Recording, RecordingTarget};
use crate::reference::synth::{self, TraceSet};
use crate::reference::{Trace, TraceError};
use crate::scene::random::RandomKind;
use crate::timing::MicrosHistogram;
use series::Series;

/// Where the test references come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum TraceSource {
    /// `trajectories` traces of `duration_s` generated per set from `seed`.
    Generated {
        sets: Vec<TraceSet>,
        trajectories: usize,
        duration_s: f64,
        seed: u64,
    },
    /// The user's trace files, as one set named `set`.
    Files { set: String, files: Vec<PathBuf> },
}

impl TraceSource {
    /// Every `*.csv` and `*.json` file in `dir`, in name order, as a set named after the directory.
    pub fn directory(dir: &Path) -> Result<Self, EvalError> {
        let listing = |e: std::io::Error| EvalError::Directory {
            path: dir.to_path_buf(),
            message: e.to_string(),
        };
        let mut files = Vec::new();
        for entry in std::fs::read_dir(dir).map_err(listing)? {
            let path = entry.map_err(listing)?.path();
            let is_trace = path
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("csv") || e.eq_ignore_ascii_case("json"));
            if is_trace && path.is_file() {
                files.push(path);
            }
        }
        if files.is_empty() {
            return Err(EvalError::Directory {
                path: dir.to_path_buf(),
                message: "holds no .csv or .json trace".to_owned(),
            });
        }
        files.sort();
        let set = dir
            .canonicalize()
            .ok()
            .and_then(|d| d.file_name().map(|n| n.to_string_lossy().into_owned()))
            .unwrap_or_else(|| "traces".to_owned());
        Ok(TraceSource::Files { set, files })
    }

    /// The set names, in report order.
    pub fn sets(&self) -> Vec<String> {
        match self {
            TraceSource::Generated { sets, .. } => sets.iter().map(|s| s.name().to_owned()).collect(),
            TraceSource::Files { set, .. } => vec![set.clone()],
        }
    }

    /// Every trace of the plan, in order.
    pub fn traces(&self) -> Vec<TraceId> {
        match self {
            TraceSource::Generated { sets, trajectories, .. } => sets
                .iter()
                .flat_map(|set| (0..*trajectories).map(|index| (set.name().to_owned(), index)))
                .enumerate()
                .map(|(ordinal, (set, index))| TraceId { ordinal, set, index })
                .collect(),
            TraceSource::Files { set, files } => (0..files.len())
                .map(|index| TraceId {
                    ordinal: index,
                    set: set.clone(),
                    index,
                })
                .collect(),
        }
    }
}

/// Which scene each trace runs in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Scenes {
    /// The setup's scene (`--scene`, or the paper's) for every trace.
    #[default]
    Setup,
    /// Trace k of the plan in the k-th random scene of `seed` ([`crate::scene::random`]): one
    /// to three boxes, some of them thin posts, on the setup's table, the arm at home at least
    /// [`RANDOM_SCENE_HOME_CLEARANCE_M`] from each, and its sphere cover (the shield's model)
    /// outside the shield's margin.
    Random { seed: u64 },
    /// As `Random`, the first box of each crossing the region back and forth at 0.1–0.3 m/s
    /// (the arm at home clear of it all the way).
    Moving { seed: u64 },
}

pub use crate::config::RANDOM_SCENE_HOME_CLEARANCE_M;

impl Scenes {
    /// The setup trace `t` runs on: `setup` itself, or the same in `t`'s random scene.
    pub fn setup_for(&self, setup: &Setup, t: &TraceId) -> Result<Option<Setup>, EvalError> {
        let (seed, kind) = match *self {
            Scenes::Setup => return Ok(None),
            Scenes::Random { seed } => (seed, RandomKind::Fixed),
            Scenes::Moving { seed } => (seed, RandomKind::Moving),
        };
        let table_height = setup.scene.table.map_or(0.0, |t| t.height);
        crate::scene::random::random_scene(seed, t.ordinal as u64, table_height, kind, |scene| {
            let candidate = setup.with_scene(scene);
            candidate.home_is_clear().then_some(candidate)
        })
        .map(Some)
        .ok_or(EvalError::NoRandomScene { ordinal: t.ordinal })
    }
}

/// One trace of a plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TraceId {
    /// Position in the plan (decides the shard).
    pub ordinal: usize,
    pub set: String,
    /// Index within its set.
    pub index: usize,
}

/// What to evaluate: controllers × traces, on a setup the caller describes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Raw controllers and shielded ones (`drl+shield`), in the report's order.
    pub controllers: Vec<Contender>,
    pub source: TraceSource,
    /// The files the setup came from (scene, parameters, robot, cover, policy), as the caller
    /// names them; shards merge only when this matches.
    pub setup: serde_json::Value,
    /// The scene of every trace, or a random one per trace.
    #[serde(default)]
    pub scenes: Scenes,
    /// The height of the setup's table top (m; random scenes stand on the same table), which
    /// the tracking figures mark: a reference below it is one no arm can follow. `None`: no
    /// table (or a results file made before issue 39).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table_height_m: Option<f64>,
}

/// The i-th (from 0) of n disjoint slices of a plan's traces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub fn holds(&self, trace: &TraceId) -> bool {
        trace.ordinal % self.count == self.index
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("shard `{s}` must be i/n with 0 ≤ i < n, e.g. 0/4 (the first of four)");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// One controller on one trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRow {
    pub set: String,
    pub trace_index: usize,
    pub controller: Contender,
    /// The `run` contract; absent when the episode failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub summary: Option<Summary>,
    /// Why the episode could not run to its end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// What a plan (or a shard of it) produced.
#[derive(Debug, Clone, Default)]
pub struct Evaluation {
    /// In plan order: trace by trace, the controllers in the plan's order.
    pub rows: Vec<EpisodeRow>,
    /// Compute time per tick, keyed by [`latency_key`].
    pub latency: BTreeMap<String, MicrosHistogram>,
    /// Step-by-step records of the figure trajectories (the first trace of every set).
    pub series: Vec<Series>,
    /// What went wrong writing the Rerun recording (`evaluate`'s `record`), trace by trace.
    pub record_errors: Vec<String>,
}

/// The key of a (controller, set) group in latency maps.
pub fn latency_key(controller: Contender, set: &str) -> String {
    format!("{controller}/{set}")
}

/// Why an evaluation could not start.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error("trace directory {}: {message}", path.display())]
    Directory { path: PathBuf, message: String },
    #[error(transparent)]
    Trace(#[from] TraceError),
    #[error("the plan names no controller")]
    NoController,
    #[error("the plan holds no trace")]
    NoTrace,
    #[error("no random scene for trace {ordinal} keeps the arm at home clear of it")]
    NoRandomScene { ordinal: usize },
}

/// Runs the plan's episodes (those of `shard`, or all) on `setup`'s simulated arm, in parallel; `on_trace` is called once
/// per finished trace (for a progress bar). An episode that fails is kept as a row with its error.
/// With `record`, every trace becomes one recording in that file (named `set:index`, a lane per
/// controller).
pub fn evaluate(
    plan: &Plan,
    shard: Option<Shard>,
    setup: &Setup,
    controllers: &Controllers,
    record: Option<&RecordFile>,
    on_trace: &(dyn Fn() + Sync),
) -> Result<Evaluation, EvalError> {
    if plan.controllers.is_empty() {
        return Err(EvalError::NoController);
    }
    let traces: Vec<TraceId> = plan
        .source
        .traces()
        .into_iter()
        .filter(|t| shard.is_none_or(|s| s.holds(t)))
        .collect();
    if plan.source.traces().is_empty() {
        return Err(EvalError::NoTrace);
    }
    // User files are read (and checked) before anything runs, so a bad file stops the run at once.
    let loaded: BTreeMap<usize, Trace> = match &plan.source {
        TraceSource::Files { files, .. } => traces
            .iter()
            .map(|t| Ok((t.index, Trace::load(&files[t.index])?)))
            .collect::<Result<_, TraceError>>()?,
        TraceSource::Generated { .. } => BTreeMap::new(),
    };
    let reference = |t: &TraceId| -> Trace {
        match &plan.source {
            TraceSource::Generated {
                sets, duration_s, seed, ..
            } => {
                let set = sets
                    .iter()
                    .find(|s| s.name() == t.set)
                    .copied()
                    .unwrap_or(TraceSet::Set1);
                synth::generate(set, *seed, t.index as u32, *duration_s)
            }
            TraceSource::Files { .. } => loaded[&t.index].clone(),
        }
    };

    // Each trace's scene, made (and checked) before anything runs.
    let scenes: BTreeMap<usize, (Setup, Controllers)> = traces
        .iter()
        .filter_map(|t| match plan.scenes.setup_for(setup, t) {
            Ok(Some(own)) => {
                let controllers = controllers.with_plant(own.plant());
                Some(Ok((t.ordinal, (own, controllers))))
            }
            Ok(None) => None,
            Err(e) => Some(Err(e)),
        })
        .collect::<Result<_, EvalError>>()?;
    let per_trace: Vec<Evaluation> = traces
        .par_iter()
        .map(|t| {
            let trace = reference(t);
            let (setup, controllers) = scenes.get(&t.ordinal).map_or((setup, controllers), |(s, c)| (s, c));
            let mut out = Evaluation::default();
            let lanes = RecordedLane::of(
                &plan
                    .controllers
                    .iter()
                    .map(|c| (c.to_string(), c.controller))
                    .collect::<Vec<_>>(),
            );
            let name = format!("{}:{}", t.set, t.index);
            let contenders: Vec<String> = plan.controllers.iter().map(ToString::to_string).collect();
            let target = RecordingTarget::new(name.as_str())
                .named(format!("{} on {}", contenders.join(", "), trace.name()))
                .with("controllers", contenders.join(", "))
                .with("reference", format!("trace {}", trace.name()))
                .of_setup(setup);
            let mut recording = record.and_then(|file| {
                Recording::in_file(file, &target, setup, &lanes)
                    .map_err(|e| out.record_errors.push(format!("{name}: {e}")))
                    .ok()
            });
            for (lane, &kind) in plan.controllers.iter().enumerate() {
                let mut controller = controllers.build(kind.controller);
                let mut link = setup.simulated_link(kind.shielded);
                let result = episode::run(setup, &trace, controller.as_mut(), &mut link, &mut |_| {});
                let mut row = EpisodeRow {
                    set: t.set.clone(),
                    trace_index: t.index,
                    controller: kind,
                    summary: None,
                    error: None,
                };
                match result {
                    Ok(log) => {
                        if let Some(r) = recording.as_mut()
                            && let Err(e) = r.episode(lane, &log.steps)
                        {
                            out.record_errors.push(format!("{name} {kind}: {e}"));
                            recording = None;
                        }
                        let histogram = out.latency.entry(latency_key(kind, &t.set)).or_default();
                        for step in &log.steps {
                            histogram.record(step.compute_us);
                        }
                        if t.index == 0 {
                            out.series.push(Series::of(&t.set, kind, &log));
                        }
                        row.summary = Some(log.summary);
                    }
                    Err(e) => row.error = Some(format!("{}: {e}", trace.name())),
                }
                out.rows.push(row);
            }
            on_trace();
            out
        })
        .collect();

    let mut all = Evaluation::default();
    for part in per_trace {
        all.absorb(part);
    }
    Ok(all)
}

impl Evaluation {
    /// Adds another (disjoint) evaluation's episodes, histograms and series.
    pub fn absorb(&mut self, other: Evaluation) {
        self.rows.extend(other.rows);
        for (key, histogram) in other.latency {
            self.latency.entry(key).or_default().merge(&histogram);
        }
        self.series.extend(other.series);
        self.record_errors.extend(other.record_errors);
    }

    /// Puts rows and series in plan order (sets, then trace index, then controllers), the order
    /// one unsharded run produces.
    pub fn sort(&mut self, plan: &Plan) {
        let sets = plan.source.sets();
        let set_rank = |s: &str| sets.iter().position(|x| x == s).unwrap_or(usize::MAX);
        let controller_rank = |c: Contender| plan.controllers.iter().position(|x| *x == c).unwrap_or(usize::MAX);
        self.rows
            .sort_by_key(|r| (set_rank(&r.set), r.trace_index, controller_rank(r.controller)));
        self.series
            .sort_by_key(|s| (set_rank(&s.set), controller_rank(s.controller)));
    }
}
