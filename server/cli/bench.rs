//! `shared-control bench`: the speed and quality figures issues are closed with, measured on
//! fixed episodes so that runs compare.
//!
//! `bench mpc`: per-tick controller time of the real-time-iteration MPC on a fixed 40 s set1
//! episode (mean, median, p99, worst, and its split into linearisation, QP assembly and solve),
//! with the stage-wise QP solver and with clarabel; its closed-loop Ĵ_n against clarabel's and
//! against SQP run to convergence on the same episode; the same episode with the 23-sphere cover
//! and every constraint, and planning at 100 and 500 Hz; and a collision sweep over generated
//! set1/set2/set3 traces and a trace straight through the box, scored with the exact distance
//! (not the ellipsoid).

use std::io::Write;

use anyhow::{Result, bail};
use clap::{Args, Subcommand};
use serde::Serialize;
use shared_control::config::{PolicyDirs, Setup, load_policy};
use shared_control::episode::{EpisodeLog, TimingStats};
use shared_control::reference::Trace;
use shared_control::reference::synth::{self, TraceSet};

use super::bench_qp;
use super::run::simulate;
use super::setup::SetupArgs;
use shared_control::control::ControllerKind;
use shared_control::control::MpcStats;
use shared_control::control::mpc::qp::{ConstraintSelection, QpSolver};
use shared_control::episode;
use shared_control::link::SimLink;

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
    /// A live target's way to the arm, stage by stage: how long the operator waits.
    Latency(super::bench_latency::LatencyBenchArgs),
    /// The safety shield: time per call at 500 Hz, collisions of `direct` with and without it.
    Shield(super::bench_shield::ShieldBenchArgs),
    /// The policy's out-of-distribution monitor: AUROC against set 1, ROC, time per call.
    Ood(super::bench_ood::OodBenchArgs),
    /// Trace sessions started from random poses: the largest step of the reference from the tool.
    Ramp(super::bench_ramp::RampBenchArgs),
    /// A failure predictor for the DRL policy: AUROC, false-alarm rate, lead time per kind of episode.
    Failure(super::bench_failure::FailureBenchArgs),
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
    /// Interior-point iterations of the fixed-iteration mode measured beside the default.
    #[arg(long, default_value_t = 12)]
    fixed_iterations: u32,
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
    /// Mean per tick of each part of the controller's time (µs).
    split_us: SplitFigures,
    #[serde(rename = "J_n")]
    j_n: f64,
    #[serde(rename = "J_hat_n")]
    j_hat_n: f64,
    /// Mean distance from p_e to p_d (m), comparable across control rates.
    mean_tracking_error_m: f64,
    collisions: usize,
    min_distance_m: Option<f64>,
    mpc: Option<MpcStats>,
}

#[derive(Serialize)]
struct SplitFigures {
    linearise: f64,
    assemble: f64,
    solve: f64,
    /// Of `solve`: forming and factoring the normal matrices (the stage-wise solver).
    factor: f64,
}

impl EpisodeFigures {
    /// The MPC of `setup` on `trace`, timed part by part.
    fn of_mpc(setup: &Setup, trace: &Trace) -> Result<Self> {
        let mut mpc = setup.plant().mpc();
        let log = episode::run(
            setup,
            trace,
            &mut mpc,
            &mut SimLink::at_home(&setup.arm_setup()),
            &mut |_| {},
        )?;
        let split = mpc.time_split();
        let per_tick = |d: std::time::Duration| d.as_secs_f64() * 1e6 / split.ticks.max(1) as f64;
        let s = &log.summary;
        Ok(Self {
            trace: s.trace.clone(),
            steps: s.steps,
            compute_us: s.compute_us,
            split_us: SplitFigures {
                linearise: per_tick(split.linearise),
                assemble: per_tick(split.assemble),
                solve: per_tick(split.solve),
                factor: per_tick(split.factor),
            },
            j_n: s.returns.j_n,
            j_hat_n: s.returns.j_hat_n,
            mean_tracking_error_m: log.steps.iter().map(|r| (r.p_e - r.p_d).norm()).sum::<f64>()
                / log.steps.len().max(1) as f64,
            collisions: s.collisions,
            min_distance_m: s.min_distance_m,
            mpc: s.controller_report.mpc,
        })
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
    compute_us_mean: f64,
    compute_us_max: f64,
}

#[derive(Serialize)]
struct RateFigures {
    hz: f64,
    #[serde(flatten)]
    figures: EpisodeFigures,
}

#[derive(Serialize)]
struct MpcBench {
    /// The real-time iteration with the stage-wise QP solver (the default).
    rti: EpisodeFigures,
    /// The same with clarabel, the reference solver.
    rti_clarabel: EpisodeFigures,
    /// (Ĵ_n stage-wise − Ĵ_n clarabel) / |Ĵ_n clarabel|, in %.
    j_hat_stagewise_vs_clarabel_pct: f64,
    converged: EpisodeFigures,
    /// (Ĵ_n RTI − Ĵ_n converged) / |Ĵ_n converged|, in %.
    j_hat_rti_vs_converged_pct: f64,
    /// The paper's 7-sphere cover with every constraint of every step (13, as the CasADi
    /// comparison in tools/mpc_casadi.py imposes them).
    paper_all: EpisodeFigures,
    /// The 23-sphere cover with every constraint of every step.
    fine_all: EpisodeFigures,
    /// The MPC planning again every 10 ms and every 2 ms, its model's step kept at 50 ms.
    rates: Vec<RateFigures>,
    /// The stage-wise solver's fixed-iteration mode on the same episode.
    fixed: EpisodeFigures,
    fixed_iterations: u32,
    /// (Ĵ_n fixed − Ĵ_n RTI) / |Ĵ_n RTI|, in %.
    j_hat_fixed_vs_rti_pct: f64,
    /// The QPs of the episodes, each solved again apart from the episode.
    replay: Vec<NamedReplay>,
    sweep: Vec<SweepFigures>,
    /// The same sweep in the fixed-iteration mode.
    fixed_sweep: Vec<SweepFigures>,
}

#[derive(Serialize)]
struct NamedReplay {
    name: String,
    #[serde(flatten)]
    figures: bench_qp::ReplayFigures,
}

fn sweep(setup: &Setup, set: &str, traces: &[Trace]) -> Result<SweepFigures> {
    let logs: Vec<EpisodeLog> = traces
        .iter()
        .map(|t| simulate(setup, ControllerKind::Mpc, &PolicyDirs::default(), t))
        .collect::<Result<_>>()?;
    let mpc = |log: &EpisodeLog| log.summary.controller_report.mpc.unwrap_or_default();
    Ok(SweepFigures {
        set: set.to_owned(),
        episodes: logs.len(),
        episodes_with_collisions: logs.iter().filter(|l| l.summary.collisions > 0).count(),
        collision_steps: logs.iter().map(|l| l.summary.collisions).sum(),
        min_distance_m: logs.iter().filter_map(|l| l.summary.min_distance_m).reduce(f64::min),
        mean_j_hat_n: logs.iter().map(|l| l.summary.returns.j_hat_n).sum::<f64>() / logs.len().max(1) as f64,
        relaxed_ticks: logs.iter().map(|l| mpc(l).relaxed_ticks as u64).sum(),
        fallback_ticks: logs.iter().map(|l| mpc(l).fallback_ticks as u64).sum(),
        compute_us_mean: logs.iter().map(|l| l.summary.compute_us.mean).sum::<f64>() / logs.len().max(1) as f64,
        compute_us_max: logs.iter().map(|l| l.summary.compute_us.max).fold(0.0, f64::max),
    })
}

pub fn run(command: &BenchCommand) -> Result<()> {
    match command {
        BenchCommand::Mpc(args) => bench_mpc(args),
        BenchCommand::Drl(args) => bench_drl(args),
        BenchCommand::Serve(args) => super::bench_serve::run(args),
        BenchCommand::Estop(args) => super::bench_estop::run(args),
        BenchCommand::Latency(args) => super::bench_latency::run(args),
        BenchCommand::Shield(args) => super::bench_shield::run(args),
        BenchCommand::Ood(args) => super::bench_ood::run(args),
        BenchCommand::Ramp(args) => super::bench_ramp::run(args),
        BenchCommand::Failure(args) => super::bench_failure::run(args),
    }
}

fn bench_mpc(args: &MpcBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let trace = synth::generate(TraceSet::Set1, args.seed, 0, 40.0);

    eprintln!(
        "benchmark episode {} (real-time iteration, stage-wise QP)…",
        trace.name()
    );
    // Once untimed first: the first episode of a process ran a third slower (caches, the
    // clock ramping up), which made the default look slower than the cases after it.
    EpisodeFigures::of_mpc(&setup, &trace)?;
    let rti = EpisodeFigures::of_mpc(&setup, &trace)?;
    eprintln!("the same with clarabel…");
    let mut clarabel_setup = setup.clone();
    clarabel_setup.params.mpc.solver = QpSolver::Clarabel;
    let rti_clarabel = EpisodeFigures::of_mpc(&clarabel_setup, &trace)?;
    eprintln!(
        "the same in the fixed-iteration mode ({} iterations)…",
        args.fixed_iterations
    );
    let mut fixed_setup = setup.clone();
    fixed_setup.params.mpc.solver_fixed_iterations = Some(args.fixed_iterations);
    fixed_setup.params.validate()?;
    let fixed = EpisodeFigures::of_mpc(&fixed_setup, &trace)?;
    eprintln!("same episode, SQP to convergence…");
    let mut converged_setup = setup.clone();
    converged_setup.params.mpc.sqp_iterations = args.converged_iterations;
    converged_setup.params.mpc.sqp_tolerance = 1e-6;
    let converged = EpisodeFigures::of_mpc(&converged_setup, &trace)?;
    eprintln!("every constraint, with the paper's cover and the fine one…");
    let mut every_constraint = Vec::new();
    let mut all_setups = Vec::new();
    for cover in ["paper", "fine"] {
        let mut all_setup = SetupArgs {
            cover: Some(cover.to_owned()),
            ..args.setup.clone()
        }
        .load()?;
        all_setup.params.mpc.constraint_slots = ConstraintSelection::All;
        every_constraint.push(EpisodeFigures::of_mpc(&all_setup, &trace)?);
        all_setups.push(all_setup);
    }
    let (Some(fine_all), Some(paper_all)) = (every_constraint.pop(), every_constraint.pop()) else {
        bail!("both covers were run");
    };
    let mut rates = Vec::new();
    for hz in [100.0, 500.0] {
        eprintln!("planning at {hz} Hz…");
        let mut fast = setup.clone();
        let step = setup.period();
        fast.params.episode.time_step_s = 1.0 / hz;
        fast.params.servo.substep_s = fast.params.servo.substep_s.min(1.0 / hz);
        fast.params.mpc.prediction_step_s = Some(step);
        fast.params.mpc.solver_time_limit_s = 0.6 / hz;
        fast.params.validate()?;
        rates.push(RateFigures {
            hz,
            figures: EpisodeFigures::of_mpc(&fast, &trace)?,
        });
    }

    eprintln!("QP replay: the episodes' QPs, each solved {} times…", bench_qp::REPEATS);
    let (mut recorded, qps) = bench_qp::record(&setup, &trace)?;
    let mut replay = vec![NamedReplay {
        name: "stage-wise".into(),
        figures: bench_qp::replay(&mut recorded, &qps, true)?,
    }];
    let (mut fixed_mpc, _) = bench_qp::record(&fixed_setup, &trace)?;
    replay.push(NamedReplay {
        name: format!("stage-wise, {} fixed", args.fixed_iterations),
        figures: bench_qp::replay(&mut fixed_mpc, &qps, true)?,
    });
    let (mut clarabel_mpc, _) = bench_qp::record(&clarabel_setup, &trace)?;
    replay.push(NamedReplay {
        name: "clarabel".into(),
        figures: bench_qp::replay(&mut clarabel_mpc, &qps, false)?,
    });
    for (name, all_setup) in ["paper cover, all", "fine cover, all"].into_iter().zip(&all_setups) {
        let (mut mpc, qps) = bench_qp::record(all_setup, &trace)?;
        replay.push(NamedReplay {
            name: name.into(),
            figures: bench_qp::replay(&mut mpc, &qps, true)?,
        });
    }

    let mut sweeps = Vec::new();
    let mut fixed_sweeps = Vec::new();
    if args.traces > 0 {
        let Some(first_box) = setup.scene.boxes.first() else {
            bail!("the scene has no box to drive through");
        };
        for (setup, sweeps) in [(&setup, &mut sweeps), (&fixed_setup, &mut fixed_sweeps)] {
            for set in [TraceSet::Set1, TraceSet::Set2, TraceSet::Set3] {
                eprintln!("collision sweep: {} traces of {set}…", args.traces);
                let traces: Vec<Trace> = (0..args.traces)
                    .map(|i| synth::generate(set, args.seed, i, 40.0))
                    .collect();
                sweeps.push(sweep(setup, set.name(), &traces)?);
            }
            sweeps.push(sweep(
                setup,
                "through-box",
                &[synth::through_box(&first_box.name, first_box.center, first_box.size)?],
            )?);
        }
    }

    let relative = |a: f64, b: f64| (a - b) / b.abs() * 100.0;
    let report = MpcBench {
        j_hat_stagewise_vs_clarabel_pct: relative(rti.j_hat_n, rti_clarabel.j_hat_n),
        j_hat_rti_vs_converged_pct: relative(rti.j_hat_n, converged.j_hat_n),
        j_hat_fixed_vs_rti_pct: relative(fixed.j_hat_n, rti.j_hat_n),
        fixed,
        fixed_iterations: args.fixed_iterations,
        replay,
        fixed_sweep: fixed_sweeps,
        rti,
        rti_clarabel,
        converged,
        paper_all,
        fine_all,
        rates,
        sweep: sweeps,
    };
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer(&mut out, &report)?;
        writeln!(out)?;
        return Ok(());
    }
    writeln!(out, "MPC benchmark: {} ({} ticks)", report.rti.trace, report.rti.steps)?;
    let line = |out: &mut dyn Write, name: &str, e: &EpisodeFigures| -> std::io::Result<()> {
        let (c, split) = (&e.compute_us, &e.split_us);
        writeln!(
            out,
            "  {name:<28} mean {:.0} µs  median {:.0}  p99 {:.0}  worst {:.0}   (linearise {:.0}, assemble {:.0}, solve {:.0} of which factor {:.0}; {:.1} iterations per QP)",
            c.mean,
            c.p50,
            c.p99,
            c.max,
            split.linearise,
            split.assemble,
            split.solve,
            split.factor,
            e.mpc.map_or(f64::NAN, |m| m.solver_iterations_mean)
        )
    };
    line(&mut out, "RTI, stage-wise", &report.rti)?;
    line(&mut out, "RTI, clarabel", &report.rti_clarabel)?;
    line(
        &mut out,
        &format!("RTI, {} iterations fixed", report.fixed_iterations),
        &report.fixed,
    )?;
    line(&mut out, "SQP to convergence", &report.converged)?;
    line(&mut out, "paper cover, all constraints", &report.paper_all)?;
    line(&mut out, "fine cover, all constraints", &report.fine_all)?;
    for r in &report.rates {
        line(&mut out, &format!("RTI every {:.0} ms", 1000.0 / r.hz), &r.figures)?;
    }
    writeln!(
        out,
        "  J_hat_n  RTI {:.1}  clarabel {:.1} ({:+.3} %)  converged {:.1} ({:+.3} %)  {} iterations fixed {:.1} ({:+.3} %)",
        report.rti.j_hat_n,
        report.rti_clarabel.j_hat_n,
        report.j_hat_stagewise_vs_clarabel_pct,
        report.converged.j_hat_n,
        report.j_hat_rti_vs_converged_pct,
        report.fixed_iterations,
        report.fixed.j_hat_n,
        report.j_hat_fixed_vs_rti_pct
    )?;
    writeln!(
        out,
        "  QP replay: each QP of the episode solved {} times, its median (µs per QP)",
        bench_qp::REPEATS
    )?;
    for r in &report.replay {
        let (f, t) = (&r.figures, &r.figures.solve_us);
        write!(
            out,
            "    {:<24} mean {:.1}  median {:.1}  p99 {:.1}  worst {:.1}   worst/mean {:.2}  iterations {:.1} (max {})",
            r.name,
            t.mean,
            t.p50,
            t.p99,
            t.max,
            t.max / t.mean.max(f64::MIN_POSITIVE),
            f.iterations_mean,
            f.iterations_max
        )?;
        if f.gflop_per_s > 0.0 {
            write!(
                out,
                "  factor {:.1}  {:.1} kflop per iteration  {:.2} GFLOP/s",
                f.factor_us,
                f.flops_per_iteration * 1e-3,
                f.gflop_per_s
            )?;
        }
        writeln!(out)?;
    }
    let outcome = |e: &EpisodeFigures| {
        format!(
            "{} collisions, min distance {}, mean tracking error {:.1} mm, fallbacks {}",
            e.collisions,
            e.min_distance_m.map_or("-".into(), |d| format!("{:.1} mm", d * 1e3)),
            e.mean_tracking_error_m * 1e3,
            e.mpc.map_or(0, |m| m.fallback_ticks)
        )
    };
    writeln!(out, "  RTI, stage-wise              {}", outcome(&report.rti))?;
    writeln!(out, "  paper cover, all constraints {}", outcome(&report.paper_all))?;
    writeln!(out, "  fine cover, all constraints  {}", outcome(&report.fine_all))?;
    for r in &report.rates {
        writeln!(out, "  RTI at {:>3.0} Hz                {}", r.hz, outcome(&r.figures))?;
    }
    writeln!(
        out,
        "  RTI solver counters   {}",
        serde_json::to_string(&report.rti.mpc)?
    )?;
    for (mode, s) in report
        .sweep
        .iter()
        .map(|s| ("", s))
        .chain(report.fixed_sweep.iter().map(|s| ("fixed ", s)))
    {
        writeln!(
            out,
            "  {mode}{:<12} {:>3} episodes, {} with collisions ({} steps), min distance {}, mean J_hat_n {:.0}, relaxed {}, fallback {}, tick mean {:.0} µs, worst {:.0} µs",
            s.set,
            s.episodes,
            s.episodes_with_collisions,
            s.collision_steps,
            s.min_distance_m.map_or("-".into(), |d| format!("{:.1} mm", d * 1e3)),
            s.mean_j_hat_n,
            s.relaxed_ticks,
            s.fallback_ticks,
            s.compute_us_mean,
            s.compute_us_max
        )?;
    }
    Ok(())
}
