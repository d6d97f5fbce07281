//! `results.json`: every number of a report, the per-episode summaries behind them and the
//! compute-time histograms, so that a report can be redrawn, and shards merged, from files.
//! [`Output`] is a whole output directory: results, figure series and learning curve.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::Contender;
use super::aggregate::{self, Finding, GroupStats};
use super::figures::{self, LabelledCurve};
use super::series::Series;
use super::stats::ComputeFigures;
use super::{EpisodeRow, Evaluation, Plan, Shard};
use crate::timing::MicrosHistogram;

/// Compute time per tick of one controller over all sets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerCompute {
    pub controller: Contender,
    #[serde(flatten)]
    pub figures: ComputeFigures,
}

/// Everything an evaluation (or one shard of it) found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// Version of shared-control that produced the file.
    pub version: String,
    pub plan: Plan,
    /// The slice of the plan these results cover; `null` for the whole plan.
    pub shard: Option<Shard>,
    /// Worker threads the episodes ran on (compute times are measured under that load).
    pub threads: usize,
    /// Wall time of the evaluation (s); for merged shards, the sum of theirs.
    pub wall_s: f64,
    pub groups: Vec<GroupStats>,
    pub compute_by_controller: Vec<ControllerCompute>,
    pub findings: Vec<Finding>,
    /// Compute time per tick per `controller/set`.
    pub latency: BTreeMap<String, MicrosHistogram>,
    pub episodes: Vec<EpisodeRow>,
}

/// Why an output directory could not be written, read or merged.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("cannot write {}: {message}", path.display())]
    Write { path: PathBuf, message: String },
    #[error("cannot read {}: {message}", path.display())]
    Read { path: PathBuf, message: String },
    #[error(transparent)]
    Figure(#[from] figures::FigureError),
    #[error(transparent)]
    Series(#[from] super::series::SeriesError),
    #[error("figure copies: {0}")]
    Export(super::export::ExportError),
    #[error("cannot merge: {0}")]
    Merge(String),
}

impl Results {
    /// The figures of `evaluation`, which covers `shard` of `plan` (all of it when `None`).
    pub fn new(plan: Plan, shard: Option<Shard>, evaluation: &Evaluation, threads: usize, wall_s: f64) -> Self {
        let groups = aggregate::groups(&plan, &evaluation.rows, &evaluation.latency);
        let compute_by_controller = aggregate::compute_by_controller(&plan, &evaluation.latency)
            .into_iter()
            .map(|(controller, figures)| ControllerCompute { controller, figures })
            .collect();
        Self {
            version: env!("CARGO_PKG_VERSION").to_owned(),
            findings: aggregate::findings(&groups),
            groups,
            compute_by_controller,
            plan,
            shard,
            threads,
            wall_s,
            latency: evaluation.latency.clone(),
            episodes: evaluation.rows.clone(),
        }
    }

    /// The aggregate without the per-episode rows and histograms (what `eval --json` prints).
    pub fn aggregate_json(&self) -> serde_json::Value {
        serde_json::json!({
            "version": self.version,
            "plan": self.plan,
            "shard": self.shard,
            "threads": self.threads,
            "wall_s": self.wall_s,
            "groups": self.groups,
            "compute_by_controller": self.compute_by_controller,
            "findings": self.findings,
        })
    }
}

/// An output directory's contents.
#[derive(Debug, Clone)]
pub struct Output {
    pub results: Results,
    /// The first trace of every set, per controller.
    pub series: Vec<Series>,
    /// The evaluated policy's learning curve, when it has one, then any other training's
    /// compared with it (the paper's Fig. 4: the exact box's and the ellipsoid's).
    pub learning_curves: Vec<LabelledCurve>,
}

/// Files of an output directory.
pub const RESULTS_FILE: &str = "results.json";
pub const REPORT_FILE: &str = "report.md";
pub const SERIES_DIR: &str = "series";
pub const CURVE_FILE: &str = "learning_curve.csv";
/// The learning curves' labels and files, in order (the first is [`CURVE_FILE`]).
pub const CURVES_INDEX: &str = "learning_curves.json";

/// The file of the `k`-th learning curve (from 0).
fn curve_file(k: usize) -> String {
    if k == 0 {
        CURVE_FILE.to_owned()
    } else {
        format!("learning_curve_{}.csv", k + 1)
    }
}

/// One entry of [`CURVES_INDEX`].
#[derive(Debug, Serialize, Deserialize)]
struct CurveEntry {
    label: String,
    file: String,
}

fn write(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    fs::write(path, contents).map_err(|e| OutputError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

fn read(path: &Path) -> Result<String, OutputError> {
    fs::read_to_string(path).map_err(|e| OutputError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

impl Output {
    /// Writes `results.json`, the series, the learning curve, the figures and `report.md`
    /// into `dir` (created if needed). Returns the files written, report last.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
        let series_dir = dir.join(SERIES_DIR);
        fs::create_dir_all(&series_dir).map_err(|e| OutputError::Write {
            path: series_dir.clone(),
            message: e.to_string(),
        })?;
        let mut written = Vec::new();
        let results_path = dir.join(RESULTS_FILE);
        let json = serde_json::to_vec_pretty(&self.results).map_err(|e| OutputError::Write {
            path: results_path.clone(),
            message: e.to_string(),
        })?;
        write(&results_path, &json)?;
        written.push(results_path);
        for s in &self.series {
            let path = series_dir.join(Series::file_name(&s.set, s.controller));
            write(&path, s.to_csv().as_bytes())?;
            written.push(path);
        }
        let mut index = Vec::new();
        for (k, curve) in self.learning_curves.iter().enumerate() {
            let file = curve_file(k);
            let path = dir.join(&file);
            let mut text = figures::CURVE_HEADER.to_owned() + "\n";
            for p in &curve.points {
                text += &(p.csv_line() + "\n");
            }
            write(&path, text.as_bytes())?;
            written.push(path);
            index.push(CurveEntry {
                label: curve.label.clone(),
                file,
            });
        }
        if !index.is_empty() {
            let path = dir.join(CURVES_INDEX);
            let json = serde_json::to_vec_pretty(&index).map_err(|e| OutputError::Write {
                path: path.clone(),
                message: e.to_string(),
            })?;
            write(&path, &json)?;
            written.push(path);
        }
        let figures = super::report::draw_figures(dir, self)?;
        written.extend(figures.files().iter().map(|f| dir.join(f)));
        let report_path = dir.join(REPORT_FILE);
        write(&report_path, super::report::markdown(self, &figures).as_bytes())?;
        written.push(report_path);
        Ok(written)
    }

    /// Reads back what [`Output::write`] wrote.
    pub fn read(dir: &Path) -> Result<Self, OutputError> {
        let results_path = dir.join(RESULTS_FILE);
        let results: Results = serde_json::from_str(&read(&results_path)?).map_err(|e| OutputError::Read {
            path: results_path.clone(),
            message: e.to_string(),
        })?;
        let mut series = Vec::new();
        for set in results.plan.source.sets() {
            for &controller in &results.plan.controllers {
                let path = dir.join(SERIES_DIR).join(Series::file_name(&set, controller));
                if path.exists() {
                    series.push(Series::parse(
                        &read(&path)?,
                        &set,
                        controller,
                        &path.display().to_string(),
                    )?);
                }
            }
        }
        // The curves' index; an output written before it existed has one unlabelled curve.
        let index_path = dir.join(CURVES_INDEX);
        let index: Vec<CurveEntry> = if index_path.exists() {
            serde_json::from_str(&read(&index_path)?).map_err(|e| OutputError::Read {
                path: index_path.clone(),
                message: e.to_string(),
            })?
        } else if dir.join(CURVE_FILE).exists() {
            vec![CurveEntry {
                label: "training".to_owned(),
                file: CURVE_FILE.to_owned(),
            }]
        } else {
            Vec::new()
        };
        let mut learning_curves = Vec::new();
        for entry in index {
            // Only a plain file name beside the index: no path out of the directory.
            if Path::new(&entry.file).file_name() != Some(std::ffi::OsStr::new(&entry.file)) {
                return Err(OutputError::Read {
                    path: index_path,
                    message: format!("`{}` is not a file name in the directory", entry.file),
                });
            }
            let path = dir.join(&entry.file);
            learning_curves.push(LabelledCurve {
                label: entry.label,
                points: figures::parse_curve(&read(&path)?, &path.display().to_string())?,
            });
        }
        Ok(Self {
            results,
            series,
            learning_curves,
        })
    }

    /// Combines the outputs of the shards of one plan into the output of the whole plan: the
    /// same plan everywhere, every shard i/n for one n exactly once.
    pub fn merge(parts: Vec<Output>) -> Result<Self, OutputError> {
        let first = parts
            .first()
            .ok_or_else(|| OutputError::Merge("no shard output given".to_owned()))?;
        let plan = first.results.plan.clone();
        let count = first
            .results
            .shard
            .ok_or_else(|| OutputError::Merge("the first output is not a shard (it covers the whole plan)".to_owned()))?
            .count;
        let mut seen = vec![false; count];
        for part in &parts {
            let shard = part
                .results
                .shard
                .ok_or_else(|| OutputError::Merge("an output covers the whole plan, not a shard".to_owned()))?;
            if part.results.plan != plan {
                return Err(OutputError::Merge(format!(
                    "shard {shard} was run with a different plan (controllers, traces or setup files)"
                )));
            }
            if shard.count != count {
                return Err(OutputError::Merge(format!("shard {shard} is not one of {count}")));
            }
            if std::mem::replace(&mut seen[shard.index], true) {
                return Err(OutputError::Merge(format!("shard {shard} is given twice")));
            }
        }
        let missing: Vec<String> = (0..count)
            .filter(|i| !seen[*i])
            .map(|i| format!("{i}/{count}"))
            .collect();
        if !missing.is_empty() {
            return Err(OutputError::Merge(format!("missing shard(s) {}", missing.join(", "))));
        }
        let threads = parts.iter().map(|p| p.results.threads).max().unwrap_or(1);
        let wall_s = parts.iter().map(|p| p.results.wall_s).sum();
        let learning_curves = parts
            .iter()
            .map(|p| p.learning_curves.clone())
            .find(|c| !c.is_empty())
            .unwrap_or_default();
        let mut all = Evaluation::default();
        for part in parts {
            all.absorb(Evaluation {
                rows: part.results.episodes,
                latency: part.results.latency,
                series: part.series,
                record_errors: Vec::new(),
            });
        }
        all.sort(&plan);
        Ok(Self {
            results: Results::new(plan, None, &all, threads, wall_s),
            series: all.series,
            learning_curves,
        })
    }
}
