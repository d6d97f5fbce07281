//! `shared-control bench`: the speed and quality figures issues are closed with, measured on
//! fixed episodes so that runs compare.
//!
//! `bench mpc`: per-tick controller time of the real-time-iteration MPC on a fixed 40 s set1
//! episode (mean, median, p99, worst), its closed-loop Ĵ_n against SQP run to convergence on
//! the same episode, and a collision sweep over generated set1/set2/set3 traces and a trace
//! straight through the box, scored with the exact distance (not the ellipsoid).

use std::io::Write;

use anyhow::{Result, bail};
use clap::{Args, Subcommand};
use serde::Serialize;
use shared_control::config::{PolicyDirs, Setup, load_policy};
use shared_control::episode::{EpisodeLog, TimingStats};
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};

use super::run::simulate;
use super::setup::SetupArgs;
use shared_control::control::ControllerKind;

#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// The MPC: time per tick, RTI against converged SQP, collisions over many traces.
    Mpc(MpcBenchArgs),
    /// The DRL policy: inference time per tick, and training throughput.
    Drl(DrlBenchArgs),
    /// The console under many websocket viewers: tick jitter and tick-to-client latency.
    Serve(super::bench_serve::ServeBenchArgs),
    /// The E-STOP with a stopped and a slow arm: time to its acknowledgement.
    Estop(super::bench_estop::EstopBenchArgs),
    /// The safety shield: time per call at 500 Hz, collisions of `direct` with and without it.
    Shield(super::bench_shield::ShieldBenchArgs),
    /// The policy's out-of-distribution monitor: AUROC against set 1, ROC, time per call.
    Ood(super::bench_ood::OodBenchArgs),
}

#[derive(Args, Debug)]
pub struct DrlBenchArgs {
    /// Timed calls of the controller.
    #[arg(long, default_value_t = 200_000)]
    calls: usize,
    /// Training episodes to time (after the warm-up ones).
    #[arg(long, default_value_t = 10)]
    train_episodes: usize,
    /// Policy directory (default: the shipped policy).
    #[arg(long, value_name = "DIR")]
    policy: Option<std::path::PathBuf>,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct DrlBench {
    calls: usize,
    /// Per call of the controller (features, normalisation, forward pass), µs.
    inference_us: TimingStats,
    inference_p999_us: f64,
    /// Calls that took longer than 20 µs (the target worst case).
    calls_over_20_us: usize,
    training_episodes_timed: usize,
    updates_per_s: f64,
    env_steps_per_s: f64,
    /// Wall time per training episode (play and its updates), s.
    episode_s: f64,
}

fn bench_drl(args: &DrlBenchArgs) -> Result<()> {
    use shared_control::control::naf::{NafController, Trainer};
    use shared_control::control::{Controller, Observation};
    use shared_control::train::TwoCores;
    use shared_control::train::arm::ArmEnvironment;

    let setup = args.setup.load()?;
    // Observations from a real episode, so the timed inputs are ones the policy meets.
    let log = simulate(
        &setup,
        ControllerKind::Direct,
        &PolicyDirs::default(),
        &synth::generate(TraceSet::Set1, 7, 0, 40.0),
    )?;
    let mut controller = NafController::new(load_policy(args.policy.as_deref())?, setup.arm.clone());
    let observations: Vec<Observation<'_>> = log
        .steps
        .iter()
        .map(|s| Observation {
            t: s.t,
            q: s.q,
            qd: s.qd,
            p_e: s.p_e,
            p_d: s.p_d,
            scene: &setup.scene,
        })
        .collect();
    eprintln!("timing {} controller calls…", args.calls);
    let mut times = Vec::with_capacity(args.calls);
    let mut sink = 0.0;
    for i in 0..args.calls {
        let obs = &observations[i % observations.len()];
        let started = std::time::Instant::now();
        let u = controller.act(obs);
        times.push(started.elapsed().as_secs_f64() * 1e6);
        sink += u[0];
    }
    std::hint::black_box(sink);
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    let p999 = TimingStats::percentile(&sorted, 0.999);
    let over_20_us = times.iter().filter(|t| **t > 20.0).count();

    eprintln!("timing training…");
    let mut env = ArmEnvironment::new(setup.clone(), 1);
    let mut trainer = Trainer::new(&env, setup.params.naf, 1).with_split(std::sync::Arc::new(TwoCores));
    let warmup = setup
        .params
        .naf
        .warmup_steps
        .div_ceil(setup.params.episode.training_steps.max(1));
    for _ in 0..warmup {
        trainer.train_episode(&mut env);
    }
    let (mut steps, mut play, mut updates, mut update_s) = (0usize, 0.0, 0usize, 0.0);
    for _ in 0..args.train_episodes {
        let r = trainer.train_episode(&mut env);
        steps += r.steps;
        play += r.play_s;
        updates += r.updates;
        update_s += r.update_s;
    }
    let report = DrlBench {
        calls: args.calls,
        inference_us: TimingStats::from_samples(&times),
        inference_p999_us: p999,
        calls_over_20_us: over_20_us,
        training_episodes_timed: args.train_episodes,
        updates_per_s: updates as f64 / update_s.max(1e-9),
        env_steps_per_s: steps as f64 / play.max(1e-9),
        episode_s: (play + update_s) / args.train_episodes.max(1) as f64,
    };
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer(&mut out, &report)?;
        writeln!(out)?;
        return Ok(());
    }
    let t = &report.inference_us;
    writeln!(out, "DRL benchmark")?;
    writeln!(
        out,
        "  inference ({} calls)  mean {:.2} µs  median {:.2}  p99 {:.2}  p99.9 {:.2}  worst {:.2}  ({} calls over 20 µs)",
        report.calls, t.mean, t.p50, t.p99, report.inference_p999_us, t.max, report.calls_over_20_us
    )?;
    writeln!(
        out,
        "  training  {:.0} updates/s, {:.0} env steps/s, {:.2} s per {}-step episode",
        report.updates_per_s, report.env_steps_per_s, report.episode_s, setup.params.episode.training_steps
    )?;
    Ok(())
}

#[derive(Args, Debug)]
pub struct MpcBenchArgs {
    /// Seed of the benchmark episode and of the sweep's traces.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// Traces per set in the collision sweep (0 skips it).
    #[arg(long, default_value_t = 20)]
    traces: u32,
    /// SQP iterations allowed for the converged reference run.
    #[arg(long, default_value_t = 30)]
    converged_iterations: usize,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct EpisodeFigures {
    trace: String,
    steps: usize,
    compute_us: TimingStats,
    #[serde(rename = "J_n")]
    j_n: f64,
    #[serde(rename = "J_hat_n")]
    j_hat_n: f64,
    collisions: usize,
    mpc: serde_json::Value,
}

impl EpisodeFigures {
    fn of(log: &EpisodeLog) -> Self {
        let s = &log.summary;
        Self {
            trace: s.trace.clone(),
            steps: s.steps,
            compute_us: s.compute_us,
            j_n: s.returns.j_n,
            j_hat_n: s.returns.j_hat_n,
            collisions: s.collisions,
            mpc: s.controller_report.get("mpc").cloned().unwrap_or_default(),
        }
    }
}

#[derive(Serialize)]
struct SweepFigures {
    set: String,
    episodes: usize,
    episodes_with_collisions: usize,
    collision_steps: usize,
    min_distance_m: Option<f64>,
    mean_j_hat_n: f64,
    relaxed_ticks: u64,
    fallback_ticks: u64,
    compute_us_max: f64,
}

#[derive(Serialize)]
struct MpcBench {
    rti: EpisodeFigures,
    converged: EpisodeFigures,
    /// (Ĵ_n RTI − Ĵ_n converged) / |Ĵ_n converged|, in %.
    j_hat_rti_vs_converged_pct: f64,
    sweep: Vec<SweepFigures>,
}

fn sweep(setup: &Setup, set: &str, traces: &[Trace]) -> Result<SweepFigures> {
    let logs: Vec<EpisodeLog> = traces
        .iter()
        .map(|t| simulate(setup, ControllerKind::Mpc, &PolicyDirs::default(), t))
        .collect::<Result<_>>()?;
    let counter = |log: &EpisodeLog, key: &str| log.summary.controller_report["mpc"][key].as_u64().unwrap_or(0);
    Ok(SweepFigures {
        set: set.to_owned(),
        episodes: logs.len(),
        episodes_with_collisions: logs.iter().filter(|l| l.summary.collisions > 0).count(),
        collision_steps: logs.iter().map(|l| l.summary.collisions).sum(),
        min_distance_m: logs.iter().filter_map(|l| l.summary.min_distance_m).reduce(f64::min),
        mean_j_hat_n: logs.iter().map(|l| l.summary.returns.j_hat_n).sum::<f64>() / logs.len().max(1) as f64,
        relaxed_ticks: logs.iter().map(|l| counter(l, "relaxed_ticks")).sum(),
        fallback_ticks: logs.iter().map(|l| counter(l, "fallback_ticks")).sum(),
        compute_us_max: logs.iter().map(|l| l.summary.compute_us.max).fold(0.0, f64::max),
    })
}

pub fn run(command: &BenchCommand) -> Result<()> {
    match command {
        BenchCommand::Mpc(args) => bench_mpc(args),
        BenchCommand::Drl(args) => bench_drl(args),
        BenchCommand::Serve(args) => super::bench_serve::run(args),
        BenchCommand::Estop(args) => super::bench_estop::run(args),
        BenchCommand::Shield(args) => super::bench_shield::run(args),
        BenchCommand::Ood(args) => super::bench_ood::run(args),
    }
}

fn bench_mpc(args: &MpcBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let trace = synth::generate(TraceSet::Set1, args.seed, 0, 40.0);

    eprintln!("benchmark episode {} (real-time iteration)…", trace.name());
    let rti = EpisodeFigures::of(&simulate(&setup, ControllerKind::Mpc, &PolicyDirs::default(), &trace)?);
    eprintln!("same episode, SQP to convergence…");
    let mut converged_setup = setup.clone();
    converged_setup.params.mpc.sqp_iterations = args.converged_iterations;
    converged_setup.params.mpc.sqp_tolerance = 1e-6;
    let converged = EpisodeFigures::of(&simulate(
        &converged_setup,
        ControllerKind::Mpc,
        &PolicyDirs::default(),
        &trace,
    )?);

    let mut sweeps = Vec::new();
    if args.traces > 0 {
        for set in [TraceSet::Set1, TraceSet::Set2, TraceSet::Set3] {
            eprintln!("collision sweep: {} traces of {set}…", args.traces);
            let traces: Vec<Trace> = (0..args.traces)
                .map(|i| synth::generate(set, args.seed, i, 40.0))
                .collect();
            sweeps.push(sweep(&setup, set.name(), &traces)?);
        }
        let Some(first_box) = setup.scene.boxes.first() else {
            bail!("the scene has no box to drive through");
        };
        sweeps.push(sweep(
            &setup,
            "through-box",
            &[synth::through_box(&first_box.name, first_box.center, first_box.size)?],
        )?);
    }

    let report = MpcBench {
        j_hat_rti_vs_converged_pct: (rti.j_hat_n - converged.j_hat_n) / converged.j_hat_n.abs() * 100.0,
        rti,
        converged,
        sweep: sweeps,
    };
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer(&mut out, &report)?;
        writeln!(out)?;
        return Ok(());
    }
    let c = &report.rti.compute_us;
    writeln!(out, "MPC benchmark: {} ({} ticks)", report.rti.trace, report.rti.steps)?;
    writeln!(
        out,
        "  time per tick (RTI)   mean {:.0} µs  median {:.0}  p99 {:.0}  worst {:.0}",
        c.mean, c.p50, c.p99, c.max
    )?;
    let k = &report.converged.compute_us;
    writeln!(
        out,
        "  time per tick (SQP)   mean {:.0} µs  median {:.0}  p99 {:.0}  worst {:.0}",
        k.mean, k.p50, k.p99, k.max
    )?;
    writeln!(
        out,
        "  J_hat_n  RTI {:.1}  converged {:.1}  difference {:+.3} %",
        report.rti.j_hat_n, report.converged.j_hat_n, report.j_hat_rti_vs_converged_pct
    )?;
    writeln!(out, "  RTI solver counters   {}", report.rti.mpc)?;
    for s in &report.sweep {
        writeln!(
            out,
            "  {:<12} {:>3} episodes, {} with collisions ({} steps), min distance {}, mean J_hat_n {:.0}, relaxed {}, fallback {}, worst tick {:.0} µs",
            s.set,
            s.episodes,
            s.episodes_with_collisions,
            s.collision_steps,
            s.min_distance_m.map_or("-".into(), |d| format!("{:.1} mm", d * 1e3)),
            s.mean_j_hat_n,
            s.relaxed_ticks,
            s.fallback_ticks,
            s.compute_us_max
        )?;
    }
    Ok(())
}
