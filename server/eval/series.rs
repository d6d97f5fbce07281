//! The step-by-step record of a figure trajectory: reference p_d, end effector p_e, the
//! commanded joint speeds q̇_d and, for a hybrid, whether the MPC commanded, over time: the data
//! of the paper's Figs. 6–11. Kept as CSV next to
//! the report (`series/<set>_<controller>.csv`) so that shards can be merged and users can plot
//! them with their own tools.

use nalgebra::Point3;

use super::Contender;
use crate::control::InCharge;
use crate::episode::EpisodeLog;
use crate::robot::JointVector;

/// Column names of a series file.
pub const COLUMNS: [&str; 14] = [
    "t",
    "pd_x",
    "pd_y",
    "pd_z",
    "pe_x",
    "pe_y",
    "pe_z",
    "qd1",
    "qd2",
    "qd3",
    "qd4",
    "qd5",
    "qd6",
    "mpc_in_charge",
];

/// The columns of files written before issue 39 (no `mpc_in_charge`), still read.
const EARLIER_COLUMNS: usize = 13;

/// One sample of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesSample {
    pub t: f64,
    pub p_d: Point3<f64>,
    pub p_e: Point3<f64>,
    pub qd: JointVector,
    /// A hybrid's MPC computed this step's command (it had handed over); false for every other
    /// controller.
    pub mpc_in_charge: bool,
}

/// One controller on one trace, step by step.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub set: String,
    pub controller: Contender,
    pub samples: Vec<SeriesSample>,
}

/// A series file that cannot be read back.
#[derive(Debug, thiserror::Error)]
#[error("{origin}:{line}: {message}")]
pub struct SeriesError {
    pub origin: String,
    pub line: usize,
    pub message: String,
}

impl Series {
    pub fn of(set: &str, controller: Contender, log: &EpisodeLog) -> Self {
        Self {
            set: set.to_owned(),
            controller,
            samples: log
                .steps
                .iter()
                .map(|s| SeriesSample {
                    t: s.t,
                    p_d: s.p_d,
                    p_e: s.p_e,
                    qd: s.qd,
                    mpc_in_charge: s.watch.is_some_and(|w| w.in_charge == InCharge::Mpc),
                })
                .collect(),
        }
    }

    /// The file name the series is kept under.
    pub fn file_name(set: &str, controller: Contender) -> String {
        format!("{set}_{controller}.csv")
    }

    pub fn to_csv(&self) -> String {
        let mut text = COLUMNS.join(",");
        text.push('\n');
        for s in &self.samples {
            let values: Vec<String> = std::iter::once(s.t)
                .chain(s.p_d.iter().copied())
                .chain(s.p_e.iter().copied())
                .chain(s.qd.iter().copied())
                .chain(std::iter::once(f64::from(u8::from(s.mpc_in_charge))))
                .map(|v| v.to_string())
                .collect();
            text.push_str(&values.join(","));
            text.push('\n');
        }
        text
    }

    /// Reads back what [`Series::to_csv`] wrote.
    pub fn parse(text: &str, set: &str, controller: Contender, origin: &str) -> Result<Self, SeriesError> {
        let fail = |line: usize, message: String| SeriesError {
            origin: origin.to_owned(),
            line,
            message,
        };
        let mut lines = text.lines().enumerate();
        let columns = match lines.next() {
            Some((_, header)) if header.trim() == COLUMNS.join(",") => COLUMNS.len(),
            Some((_, header)) if header.trim() == COLUMNS[..EARLIER_COLUMNS].join(",") => EARLIER_COLUMNS,
            _ => return Err(fail(1, format!("header must be `{}`", COLUMNS.join(",")))),
        };
        let mut samples = Vec::new();
        for (number, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let values: Vec<f64> = line
                .split(',')
                .map(|f| f.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|e| fail(number + 1, format!("not a number: {e}")))?;
            if values.len() != columns {
                return Err(fail(
                    number + 1,
                    format!("expected {columns} fields, found {}", values.len()),
                ));
            }
            samples.push(SeriesSample {
                t: values[0],
                p_d: Point3::new(values[1], values[2], values[3]),
                p_e: Point3::new(values[4], values[5], values[6]),
                qd: JointVector::from_column_slice(&values[7..13]),
                mpc_in_charge: values.get(13).is_some_and(|&v| v != 0.0),
            });
        }
        Ok(Self {
            set: set.to_owned(),
            controller,
            samples,
        })
    }
}
