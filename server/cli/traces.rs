//! `shared-control traces`: generate the named synthetic sets, or check a trace file.

use std::fs;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Subcommand;
use serde::Serialize;
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};

use super::setup::check_duration;

#[derive(Subcommand, Debug)]
pub enum TracesCommand {
    /// Write synthetic hand traces as CSV files, and print their paths.
    Gen {
        /// train, set1, set2 or set3.
        #[arg(long)]
        set: TraceSet,
        /// How many traces.
        #[arg(long, default_value_t = 1)]
        count: u32,
        /// Seed; the same (set, seed) always gives the same traces.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Length of each trace (s), the 5 s idle included.
        #[arg(long, default_value_t = 40.0)]
        duration: f64,
        /// Directory to write into (created if needed).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
    /// Validate a trace file and print a summary of it, or the error and a non-zero exit.
    Check {
        file: PathBuf,
        /// Print the summary as JSON.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Serialize)]
struct TraceReport {
    name: String,
    samples: usize,
    duration_s: f64,
    mean_rate_hz: f64,
    largest_gap_s: f64,
    min: [f64; 3],
    max: [f64; 3],
}

impl TraceReport {
    fn of(trace: &Trace) -> Self {
        let points = trace.samples().iter().map(|s| s.p);
        let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in points {
            for axis in 0..3 {
                min[axis] = min[axis].min(p[axis]);
                max[axis] = max[axis].max(p[axis]);
            }
        }
        let samples = trace.samples().len();
        Self {
            name: trace.name().to_owned(),
            samples,
            duration_s: trace.duration(),
            mean_rate_hz: (samples - 1) as f64 / trace.duration(),
            largest_gap_s: trace.largest_gap(),
            min,
            max,
        }
    }
}

pub fn run(command: &TracesCommand) -> Result<()> {
    match command {
        TracesCommand::Gen {
            set,
            count,
            seed,
            duration,
            out,
        } => {
            let duration = check_duration(*duration)?;
            fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
            for index in 0..*count {
                let trace = synth::generate(*set, *seed, index, duration);
                let path = out.join(format!("{}.csv", trace.name()));
                fs::write(&path, trace.to_csv()).with_context(|| format!("cannot write {}", path.display()))?;
                println!("{}", path.display());
            }
            Ok(())
        }
        TracesCommand::Check { file, json } => {
            let trace = Trace::load(file)?;
            let report = TraceReport::of(&trace);
            if *json {
                println!("{}", serde_json::to_string(&report)?);
            } else {
                println!(
                    "{}: ok, {} samples over {:.3} s ({:.1} Hz mean, largest gap {:.3} s)",
                    report.name, report.samples, report.duration_s, report.mean_rate_hz, report.largest_gap_s
                );
                println!(
                    "  x [{:.3}, {:.3}]  y [{:.3}, {:.3}]  z [{:.3}, {:.3}] m",
                    report.min[0], report.max[0], report.min[1], report.max[1], report.min[2], report.max[2]
                );
            }
            Ok(())
        }
    }
}
