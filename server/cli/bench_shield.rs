//! `shared-control bench shield`: the safety shield's cost per call and what it achieves, on the
//! simulated arm ticked at 500 Hz (2 ms sub-steps): `direct` (which ignores obstacles) along the
//! trace through the box and along set1 traces, with and without the shield.

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use shared_control::episode::TimingStats;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::shield::trial::{self, TrialFigures};
use shared_control::shield::{Shield, ShieldParams};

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
    raw_collision_substeps: usize,
    raw_min_distance_m: f64,
    shielded_collision_substeps: usize,
    shielded_min_distance_m: f64,
    calls: usize,
    filtered: usize,
    relaxed: usize,
    stopped: usize,
}

#[derive(Serialize)]
struct ShieldBench {
    substeps: u32,
    cases: Vec<Case>,
    /// Every call (free-space ones pass through at once).
    call_us: TimingStats,
    call_p999_us: f64,
    /// The calls that solved the QP.
    qp_calls: usize,
}

pub fn run(args: &ShieldBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let mut traces = vec![("through-box".to_owned(), {
        let b = setup
            .scene
            .boxes
            .first()
            .ok_or_else(|| anyhow::anyhow!("the scene has no box to run through"))?;
        synth::through_box(&b.name, b.center, b.size)?
    })];
    for i in 0..args.traces {
        traces.push((format!("set1:{i}"), synth::generate(TraceSet::Set1, 2026, i, 40.0)));
    }
    let mut cases = Vec::new();
    let mut all_us = Vec::new();
    let mut qp_calls = 0;
    for (name, trace) in &traces {
        eprintln!("{name}…");
        let targets = trace.resample(setup.period());
        let episode = |shield: Option<&mut Shield>| -> Result<TrialFigures> {
            let mut controller = setup.plant().direct();
            Ok(trial::run_substepped(
                &setup.arm_setup(),
                &setup.scene,
                &setup.clearance,
                &mut controller,
                &targets,
                args.substeps as usize,
                shield,
            )?)
        };
        let raw = episode(None)?;
        let mut shield = Shield::new(
            setup.arm.clone(),
            setup.cover.clone(),
            setup.scene.clone(),
            ShieldParams::default(),
        );
        let shielded = episode(Some(&mut shield))?;
        qp_calls += shielded.filtered + shielded.relaxed + shielded.stopped;
        all_us.extend(&shielded.call_us);
        cases.push(Case {
            name: name.clone(),
            raw_collision_substeps: raw.collision_substeps,
            raw_min_distance_m: raw.min_distance_m,
            shielded_collision_substeps: shielded.collision_substeps,
            shielded_min_distance_m: shielded.min_distance_m,
            calls: shielded.calls,
            filtered: shielded.filtered,
            relaxed: shielded.relaxed,
            stopped: shielded.stopped,
        });
    }
    all_us.sort_by(f64::total_cmp);
    let bench = ShieldBench {
        substeps: args.substeps,
        call_us: TimingStats::from_samples(&all_us),
        call_p999_us: TimingStats::percentile(&all_us, 0.999),
        qp_calls,
        cases,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&bench)?);
        return Ok(());
    }
    println!("shield benchmark: direct at {} sub-steps per period", bench.substeps);
    let t = &bench.call_us;
    println!(
        "  per call   mean {:.1} µs  median {:.1}  p99 {:.1}  p99.9 {:.1}  worst {:.1}  ({} of {} calls solved the QP)",
        t.mean,
        t.p50,
        t.p99,
        bench.call_p999_us,
        t.max,
        bench.qp_calls,
        all_us.len()
    );
    for c in &bench.cases {
        println!(
            "  {:<12} raw {:>5} collision sub-steps (min d_O {:>6.1} mm); shielded {:>3} (min d_O {:>5.1} mm), {} filtered, {} relaxed, {} stopped",
            c.name,
            c.raw_collision_substeps,
            c.raw_min_distance_m * 1000.0,
            c.shielded_collision_substeps,
            c.shielded_min_distance_m * 1000.0,
            c.filtered,
            c.relaxed,
            c.stopped
        );
    }
    Ok(())
}
