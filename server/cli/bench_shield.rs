//! `shared-control bench shield`: the safety shield's cost per call and what it achieves, on the
//! simulated arm ticked at 500 Hz (2 ms sub-steps): `direct` (which ignores obstacles) along the
//! trace through the box and along set1 traces, through the one episode loop, with and without
//! the shield under it.

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use shared_control::episode;
use shared_control::link::SimLink;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::shield::link::{CallTimes, ShieldFigures, ShieldedLink};

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct ShieldBenchArgs {
    /// set1 traces to run (besides the one through the box).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(0..=100))]
    traces: u32,
    /// Sub-steps per control period (25: 2 ms at the 50 ms period, a 500 Hz arm).
    #[arg(long, default_value_t = 25, value_parser = clap::value_parser!(u32).range(1..=100))]
    substeps: u32,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Case {
    name: String,
    /// Ticks with d_O ≤ 0 (exact geometry, as the reward measures it), and the smallest d_O.
    raw_collision_ticks: usize,
    raw_min_distance_m: Option<f64>,
    shielded_collision_ticks: usize,
    shielded_min_distance_m: Option<f64>,
    shield: ShieldFigures,
}

#[derive(Serialize)]
struct Timing {
    calls: u64,
    mean_us: f64,
    p50_us: f64,
    p99_us: f64,
    p999_us: f64,
    max_us: f64,
}

#[derive(Serialize)]
struct ShieldBench {
    substeps: u32,
    cases: Vec<Case>,
    /// Every call (free-space ones pass through at once), 1 µs resolution.
    per_call: Timing,
}

pub fn run(args: &ShieldBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let mut traces = vec![{
        let b = setup
            .scene
            .boxes
            .first()
            .ok_or_else(|| anyhow::anyhow!("the scene has no box to run through"))?;
        synth::through_box(&b.name, b.center, b.size)?
    }];
    for i in 0..args.traces {
        traces.push(synth::generate(TraceSet::Set1, 2026, i, 40.0));
    }
    let mut cases = Vec::new();
    let mut times = CallTimes::default();
    for trace in &traces {
        eprintln!("{}…", trace.name());
        let mut controller = setup.plant().direct();
        let raw = episode::run(
            &setup,
            trace,
            &mut controller,
            &mut SimLink::at_home(&setup.arm_setup()),
            &mut |_| {},
        )?;
        let mut link = ShieldedLink::simulated(&setup.arm_setup(), setup.shield(), args.substeps as usize);
        let shielded = episode::run(&setup, trace, &mut controller, &mut link, &mut |_| {})?;
        times.merge(link.call_times());
        cases.push(Case {
            name: trace.name().to_owned(),
            raw_collision_ticks: raw.summary.collisions,
            raw_min_distance_m: raw.summary.min_distance_m,
            shielded_collision_ticks: shielded.summary.collisions,
            shielded_min_distance_m: shielded.summary.min_distance_m,
            shield: link.figures(),
        });
    }
    let bench = ShieldBench {
        substeps: args.substeps,
        per_call: Timing {
            calls: times.calls(),
            mean_us: times.mean_us(),
            p50_us: times.quantile_us(0.5),
            p99_us: times.quantile_us(0.99),
            p999_us: times.quantile_us(0.999),
            max_us: times.max_us(),
        },
        cases,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&bench)?);
        return Ok(());
    }
    let t = &bench.per_call;
    let solved: usize = bench.cases.iter().map(|c| c.shield.modified_substeps).sum();
    println!("shield benchmark: direct at {} sub-steps per period", bench.substeps);
    println!(
        "  per call   mean {:.1} µs  median {:.0}  p99 {:.0}  p99.9 {:.0}  worst {:.1}  ({solved} of {} calls solved the QP)",
        t.mean_us, t.p50_us, t.p99_us, t.p999_us, t.max_us, t.calls
    );
    let mm = |d: Option<f64>| d.map_or("–".to_owned(), |d| format!("{:.1} mm", d * 1000.0));
    for c in &bench.cases {
        println!(
            "  {:<24} raw {:>4} collision ticks (min d_O {}); shielded {} (min d_O {}, min h {}), {} sub-steps changed, {} relaxed, {} stopped",
            c.name,
            c.raw_collision_ticks,
            mm(c.raw_min_distance_m),
            c.shielded_collision_ticks,
            mm(c.shielded_min_distance_m),
            mm(c.shield.min_h_m),
            c.shield.modified_substeps,
            c.shield.relaxed_substeps,
            c.shield.stopped_substeps
        );
    }
    Ok(())
}
