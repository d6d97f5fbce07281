//! What the operator asks for: timestamped end-effector references p_d in the world frame
//! (metres), read from hand-trace files ([`Trace::parse`]), generated ([`synth`]) or recorded ([`real`]), and
//! resampled to the control period.

pub mod guard;
mod parse;
pub mod real;
pub mod synth;

use std::fmt;

use nalgebra::Point3;

pub use parse::{MAX_TRACE_BYTES, TraceFormat};

/// Farthest a reference point may be from the base origin (m). A UR5 reaches 0.85 m; a point
/// beyond 1.5 m is a unit or frame mistake, not an ambitious operator.
pub const MAX_REACH_M: f64 = 1.5;

/// Checks a live target from a client (the console's websocket, a ROS 2 topic): finite, and
/// within [`MAX_REACH_M`] of the base. The error says which and is meant for the sender.
pub fn checked_target(p: Point3<f64>) -> Result<Point3<f64>, String> {
    if !p.iter().all(|v| v.is_finite()) {
        return Err(format!("target ({}, {}, {}) is not finite; ignored", p.x, p.y, p.z));
    }
    if p.coords.norm() > MAX_REACH_M {
        return Err(format!(
            "target ({:.3}, {:.3}, {:.3}) is {:.2} m from the base, farther than {MAX_REACH_M} m; ignored",
            p.x,
            p.y,
            p.z,
            p.coords.norm()
        ));
    }
    Ok(p)
}

/// Longest trace accepted (s): an hour of teleoperation. Bounds everything made from a trace
/// (resampled to the control period, at least 2 ms, it is at most 1.8 million points).
pub const MAX_TRACE_DURATION_S: f64 = 3600.0;

/// Most samples a trace may have (an hour at 500 Hz and more; about 64 MB in memory).
pub const MAX_TRACE_SAMPLES: usize = 2_000_000;

/// One reference sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceSample {
    /// Time (s).
    pub t: f64,
    /// Reference position p_d in the world frame (m).
    pub p: Point3<f64>,
}

/// Where in a trace file a problem is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// The file as a whole.
    File,
    /// A line, and the 1-based column of the offending field when there is one.
    Line { line: u64, column: Option<usize> },
    /// A sample, 0-based, of a format without line information.
    Sample(usize),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::File => Ok(()),
            Location::Line { line, column: None } => write!(f, ":{line}"),
            Location::Line {
                line,
                column: Some(column),
            } => write!(f, ":{line}:{column}"),
            Location::Sample(i) => write!(f, ": sample {i}"),
        }
    }
}

/// What is wrong with a trace.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TraceProblem {
    #[error("cannot read: {0}")]
    Io(String),
    #[error("file is {size} bytes, over the {limit}-byte limit")]
    TooLarge { size: u64, limit: u64 },
    #[error("header must be `t,x,y,z`, found `{found}`")]
    Header { found: String },
    #[error("expected 4 fields (t,x,y,z), found {found}")]
    FieldCount { found: usize },
    #[error("field `{field}`: `{text}` is not a number")]
    NotANumber { field: &'static str, text: String },
    #[error("field `{field}`: {value} is not finite")]
    NotFinite { field: &'static str, value: f64 },
    #[error("time {t} s is not after the previous sample's {previous} s")]
    TimeNotIncreasing { previous: f64, t: f64 },
    #[error("point ({x}, {y}, {z}) is {distance:.3} m from the base, farther than {limit} m")]
    TooFar {
        x: f64,
        y: f64,
        z: f64,
        distance: f64,
        limit: f64,
    },
    #[error("a trace needs at least 2 samples, found {found}")]
    TooFewSamples { found: usize },
    #[error("more than {limit} samples (the sample limit)")]
    TooManySamples { limit: usize },
    #[error(
        "time {t} s is {elapsed} s after the first sample; traces of at most {limit} s are accepted (the duration limit)"
    )]
    TooLong { t: f64, elapsed: f64, limit: f64 },
    #[error("not a regular file")]
    NotAFile,
    #[error("invalid JSON: {0}")]
    Json(String),
    #[error("not valid UTF-8 text")]
    Encoding,
}

/// A trace that could not be read: what, and where.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{origin}{location}: {problem}")]
pub struct TraceError {
    /// The file name or other origin of the trace.
    pub origin: String,
    pub location: Location,
    pub problem: TraceProblem,
}

/// A validated reference trace: at least two samples, finite, strictly increasing in time,
/// every point within [`MAX_REACH_M`] of the base.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    name: String,
    samples: Vec<TraceSample>,
}

/// Checks one sample against the first and the previous one; shared by every way of building a
/// trace.
fn check_sample(
    first: Option<&TraceSample>,
    previous: Option<&TraceSample>,
    sample: &TraceSample,
) -> Result<(), TraceProblem> {
    for (field, value) in [("t", sample.t), ("x", sample.p.x), ("y", sample.p.y), ("z", sample.p.z)] {
        if !value.is_finite() {
            return Err(TraceProblem::NotFinite { field, value });
        }
    }
    if let Some(previous) = previous
        && sample.t <= previous.t
    {
        return Err(TraceProblem::TimeNotIncreasing {
            previous: previous.t,
            t: sample.t,
        });
    }
    if let Some(first) = first
        && sample.t - first.t > MAX_TRACE_DURATION_S
    {
        return Err(TraceProblem::TooLong {
            t: sample.t,
            elapsed: sample.t - first.t,
            limit: MAX_TRACE_DURATION_S,
        });
    }
    let distance = sample.p.coords.norm();
    if distance > MAX_REACH_M {
        return Err(TraceProblem::TooFar {
            x: sample.p.x,
            y: sample.p.y,
            z: sample.p.z,
            distance,
            limit: MAX_REACH_M,
        });
    }
    Ok(())
}

impl Trace {
    /// Builds a trace from samples, checking them; errors name the sample index.
    pub fn new(name: impl Into<String>, samples: Vec<TraceSample>) -> Result<Self, TraceError> {
        let name = name.into();
        let fail = |location, problem| TraceError {
            origin: name.clone(),
            location,
            problem,
        };
        if samples.len() > MAX_TRACE_SAMPLES {
            return Err(fail(
                Location::Sample(MAX_TRACE_SAMPLES),
                TraceProblem::TooManySamples {
                    limit: MAX_TRACE_SAMPLES,
                },
            ));
        }
        for (i, sample) in samples.iter().enumerate() {
            let previous = i.checked_sub(1).map(|j| &samples[j]);
            check_sample(samples.first(), previous, sample).map_err(|p| fail(Location::Sample(i), p))?;
        }
        if samples.len() < 2 {
            return Err(fail(
                Location::File,
                TraceProblem::TooFewSamples { found: samples.len() },
            ));
        }
        Ok(Self { name, samples })
    }

    /// The trace's name (its file name, or the generator's label).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The samples, in time order.
    pub fn samples(&self) -> &[TraceSample] {
        &self.samples
    }

    /// Time from the first to the last sample (s).
    pub fn duration(&self) -> f64 {
        self.samples[self.samples.len() - 1].t - self.samples[0].t
    }

    /// Longest interval between two consecutive samples (s).
    pub fn largest_gap(&self) -> f64 {
        self.samples.windows(2).map(|w| w[1].t - w[0].t).fold(0.0, f64::max)
    }

    /// p_d at `elapsed` seconds after the first sample, linearly interpolated, held at the ends.
    pub fn position_at(&self, elapsed: f64) -> Point3<f64> {
        let t = self.samples[0].t + elapsed;
        let after = self.samples.partition_point(|s| s.t <= t);
        match after {
            0 => self.samples[0].p,
            n if n == self.samples.len() => self.samples[n - 1].p,
            n => {
                let (a, b) = (&self.samples[n - 1], &self.samples[n]);
                let s = (t - a.t) / (b.t - a.t);
                a.p + (b.p - a.p) * s
            }
        }
    }

    /// The reference at every control instant k·period, k = 0..=⌊duration/period⌋: irregular
    /// sampling and gaps are bridged by linear interpolation.
    pub fn resample(&self, period: f64) -> Vec<Point3<f64>> {
        let ticks = (self.duration() / period + 1e-9).floor() as usize;
        (0..=ticks).map(|k| self.position_at(k as f64 * period)).collect()
    }

    /// The same trace played after a straight sweep from `from` (where the tool stands) to its
    /// first sample at `max_speed` (m/s): what a real arm plays, so that no tick's reference is
    /// farther than `max_speed` × τs from the last, starting from the tool (issue 37). The sweep
    /// adds ‖first − from‖ / `max_speed` seconds in front; a tool already there adds nothing.
    pub fn approached_from(&self, from: Point3<f64>, max_speed: f64) -> Trace {
        let first = self.samples[0];
        let distance = (first.p - from).norm();
        if !(distance > 1e-9 && max_speed > 0.0 && from.iter().all(|v| v.is_finite())) {
            return self.clone();
        }
        let sweep = distance / max_speed;
        let mut samples = Vec::with_capacity(self.samples.len() + 1);
        samples.push(TraceSample { t: first.t, p: from });
        samples.extend(self.samples.iter().map(|s| TraceSample { t: s.t + sweep, p: s.p }));
        Trace {
            name: self.name.clone(),
            samples,
        }
    }

    /// The trace as CSV text (`t,x,y,z`), which [`Trace::parse`] reads back exactly.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("t,x,y,z\n");
        for s in &self.samples {
            out.push_str(&format!("{},{},{},{}\n", s.t, s.p.x, s.p.y, s.p.z));
        }
        out
    }
}
