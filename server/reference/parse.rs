//! Hand-trace files: CSV with the header `t,x,y,z` (seconds, metres, world frame), or JSON with
//! the same fields (`[{"t":…,"x":…,"y":…,"z":…}, …]`, or that array under `"samples"`).
//! Every error says where: line and column for CSV, line and column of the syntax error or the
//! sample index for JSON.

use std::io::Read;
use std::path::Path;

use nalgebra::Point3;
use serde::Deserialize;

use super::{Location, MAX_TRACE_SAMPLES, Trace, TraceError, TraceProblem, TraceSample, check_sample};

/// Largest trace file accepted (50 MB): a 40 s trace at 1 kHz is about 2 MB.
pub const MAX_TRACE_BYTES: u64 = 50_000_000;

/// The two trace formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TraceFormat {
    Csv,
    Json,
}

impl TraceFormat {
    /// JSON when the text starts with `[` or `{`, CSV otherwise.
    pub fn sniff(bytes: &[u8]) -> Self {
        match bytes.iter().find(|b| !b.is_ascii_whitespace()) {
            Some(b'[' | b'{') => TraceFormat::Json,
            _ => TraceFormat::Csv,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JsonSample {
    t: f64,
    x: f64,
    y: f64,
    z: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WrappedJsonTrace {
    samples: Vec<JsonSample>,
}

const FIELDS: [&str; 4] = ["t", "x", "y", "z"];

impl Trace {
    /// Reads a trace file, CSV or JSON (by content), refusing files over [`MAX_TRACE_BYTES`] and
    /// anything but a regular file (a FIFO or a device would block or never end).
    pub fn load(path: &Path) -> Result<Self, TraceError> {
        let origin = path.display().to_string();
        let fail = |problem| TraceError {
            origin: origin.clone(),
            location: Location::File,
            problem,
        };
        let meta = std::fs::metadata(path).map_err(|e| fail(TraceProblem::Io(e.to_string())))?;
        if !meta.is_file() {
            return Err(fail(TraceProblem::NotAFile));
        }
        let file = std::fs::File::open(path).map_err(|e| fail(TraceProblem::Io(e.to_string())))?;
        let size = file
            .metadata()
            .map_err(|e| fail(TraceProblem::Io(e.to_string())))?
            .len();
        if size > MAX_TRACE_BYTES {
            return Err(fail(TraceProblem::TooLarge {
                size,
                limit: MAX_TRACE_BYTES,
            }));
        }
        let mut bytes = Vec::with_capacity(size as usize);
        file.take(MAX_TRACE_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| fail(TraceProblem::Io(e.to_string())))?;
        Self::parse(&bytes, TraceFormat::sniff(&bytes), &origin)
    }

    /// Parses trace text; `origin` names it in errors.
    pub fn parse(bytes: &[u8], format: TraceFormat, origin: &str) -> Result<Self, TraceError> {
        let fail = |location, problem| TraceError {
            origin: origin.to_owned(),
            location,
            problem,
        };
        if bytes.len() as u64 > MAX_TRACE_BYTES {
            return Err(fail(
                Location::File,
                TraceProblem::TooLarge {
                    size: bytes.len() as u64,
                    limit: MAX_TRACE_BYTES,
                },
            ));
        }
        let text = std::str::from_utf8(bytes).map_err(|_| fail(Location::File, TraceProblem::Encoding))?;
        match format {
            TraceFormat::Csv => parse_csv(text, origin),
            TraceFormat::Json => parse_json(text, origin),
        }
    }
}

fn parse_csv(text: &str, origin: &str) -> Result<Trace, TraceError> {
    let fail = |location, problem| TraceError {
        origin: origin.to_owned(),
        location,
        problem,
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let line_of = |r: &csv::StringRecord| r.position().map_or(0, |p| p.line());

    let header = match records.next() {
        None => return Err(fail(Location::File, TraceProblem::TooFewSamples { found: 0 })),
        Some(Err(e)) => return Err(fail(csv_location(&e), TraceProblem::Io(e.to_string()))),
        Some(Ok(h)) => h,
    };
    let header_ok = header.len() == FIELDS.len() && header.iter().zip(FIELDS).all(|(h, f)| h.eq_ignore_ascii_case(f));
    if !header_ok {
        return Err(fail(
            Location::Line {
                line: line_of(&header),
                column: None,
            },
            TraceProblem::Header {
                found: header.iter().collect::<Vec<_>>().join(","),
            },
        ));
    }

    let mut samples: Vec<TraceSample> = Vec::new();
    for record in records {
        let record = record.map_err(|e| fail(csv_location(&e), TraceProblem::Io(e.to_string())))?;
        let line = line_of(&record);
        if record.len() != FIELDS.len() {
            return Err(fail(
                Location::Line { line, column: None },
                TraceProblem::FieldCount { found: record.len() },
            ));
        }
        let mut values = [0.0; 4];
        for (column, (text, field)) in record.iter().zip(FIELDS).enumerate() {
            let at = Location::Line {
                line,
                column: Some(column + 1),
            };
            let value: f64 = text.parse().map_err(|_| {
                fail(
                    at,
                    TraceProblem::NotANumber {
                        field,
                        text: text.to_owned(),
                    },
                )
            })?;
            if !value.is_finite() {
                return Err(fail(at, TraceProblem::NotFinite { field, value }));
            }
            values[column] = value;
        }
        let sample = TraceSample {
            t: values[0],
            p: Point3::new(values[1], values[2], values[3]),
        };
        if samples.len() == MAX_TRACE_SAMPLES {
            return Err(fail(
                Location::Line { line, column: None },
                TraceProblem::TooManySamples {
                    limit: MAX_TRACE_SAMPLES,
                },
            ));
        }
        check_sample(samples.first(), samples.last(), &sample).map_err(|problem| {
            let column = match problem {
                TraceProblem::TimeNotIncreasing { .. } | TraceProblem::TooLong { .. } => Some(1),
                _ => None,
            };
            fail(Location::Line { line, column }, problem)
        })?;
        samples.push(sample);
    }
    Trace::new(origin, samples)
}

fn csv_location(e: &csv::Error) -> Location {
    e.position().map_or(Location::File, |p| Location::Line {
        line: p.line(),
        column: None,
    })
}

fn parse_json(text: &str, origin: &str) -> Result<Trace, TraceError> {
    let syntax = |e: serde_json::Error| TraceError {
        origin: origin.to_owned(),
        location: Location::Line {
            line: e.line() as u64,
            column: Some(e.column()),
        },
        problem: TraceProblem::Json(e.to_string()),
    };
    let samples: Vec<JsonSample> = if text.trim_start().starts_with('[') {
        serde_json::from_str(text).map_err(syntax)?
    } else {
        serde_json::from_str::<WrappedJsonTrace>(text).map_err(syntax)?.samples
    };
    let samples = samples
        .into_iter()
        .map(|s| TraceSample {
            t: s.t,
            p: Point3::new(s.x, s.y, s.z),
        })
        .collect();
    Trace::new(origin, samples)
}
