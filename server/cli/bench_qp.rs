//! `bench mpc`'s QP replay: the QPs an MPC episode solved, recorded tick by tick, each solved
//! again [`REPEATS`] times by one solver. A solver's time per QP is then measured apart from the
//! episode around it and from the machine's noise (the median of a QP's repeats: on a shared
//! machine one run's ticks vary by a third), and for the stage-wise solver beside the
//! floating-point operations it did (counted from its loops, [`FlopCount`]): its GFLOP/s.

use anyhow::{Context, Result};
use serde::Serialize;
use shared_control::config::Setup;
use shared_control::control::mpc::ipm::FlopCount;
use shared_control::control::mpc::qp::StagedQp;
use shared_control::control::{Controller, ControllerReport, Mpc, Observation};
use shared_control::episode::{self, TimingStats};
use shared_control::link::SimLink;
use shared_control::reference::Trace;
use shared_control::robot::JointVector;

/// Solves of each recorded QP; its time is their median.
pub const REPEATS: usize = 7;

/// The MPC, keeping a copy of every QP it solves.
struct Recorder {
    mpc: Mpc,
    qps: Vec<StagedQp>,
}

impl Controller for Recorder {
    fn name(&self) -> &str {
        self.mpc.name()
    }

    fn reset(&mut self) {
        self.mpc.reset();
    }

    fn act(&mut self, observation: &Observation<'_>) -> JointVector {
        let command = self.mpc.act(observation);
        if self.mpc.fresh() {
            self.qps.push(self.mpc.qp_mut().problem().clone());
        }
        command
    }

    fn fresh(&self) -> bool {
        self.mpc.fresh()
    }

    fn report(&self) -> ControllerReport {
        self.mpc.report()
    }
}

/// The QPs `setup`'s MPC solves on `trace`, and the MPC (its solver set up for them).
pub fn record(setup: &Setup, trace: &Trace) -> Result<(Mpc, Vec<StagedQp>)> {
    let mut recorder = Recorder {
        mpc: setup.plant().mpc(),
        qps: Vec::new(),
    };
    episode::run(
        setup,
        trace,
        &mut recorder,
        &mut SimLink::at_home(&setup.arm_setup()),
        &mut |_| {},
    )?;
    Ok((recorder.mpc, recorder.qps))
}

/// One solver on the recorded QPs.
#[derive(Debug, Clone, Serialize)]
pub struct ReplayFigures {
    pub qps: usize,
    /// Time per QP (µs): the median of its repeats.
    pub solve_us: TimingStats,
    /// Of which forming and factoring the normal matrices (µs per QP, mean; stage-wise only).
    pub factor_us: f64,
    pub iterations_mean: f64,
    pub iterations_max: u32,
    /// Floating-point operations per interior-point iteration (stage-wise only; mean over the
    /// QPs, whose row counts differ as joints near their limits).
    pub flops_per_iteration: f64,
    /// All the QPs' operations over all their times (stage-wise only).
    pub gflop_per_s: f64,
}

/// Solves each of `problems` [`REPEATS`] times with `mpc`'s solver and settings.
pub fn replay(mpc: &mut Mpc, problems: &[StagedQp], count_flops: bool) -> Result<ReplayFigures> {
    let qp = mpc.qp_mut();
    // The first QP from a cold start, as in the episode.
    qp.forget_warm_start();
    let mut times = Vec::with_capacity(problems.len());
    let (mut factor_s, mut flops, mut flops_per_iteration, mut iterations_sum) = (0.0, 0.0, 0.0, 0u64);
    let mut iterations_max = 0;
    let mut repeats = [0.0f64; REPEATS];
    for (i, problem) in problems.iter().enumerate() {
        let mut iterations = 0;
        qp.take_factor_time();
        // Every repeat from the warm start the episode's solve had; the next QP's from the
        // solve's own.
        let warm = qp.warm_start();
        for repeat in &mut repeats {
            if let Some(warm) = &warm {
                qp.restore_warm_start(warm);
            }
            let started = std::time::Instant::now();
            iterations = qp
                .solve_problem(problem)
                .with_context(|| format!("replaying QP {i} of {}", problems.len()))?;
            *repeat = started.elapsed().as_secs_f64();
        }
        factor_s += qp.take_factor_time().as_secs_f64() / REPEATS as f64;
        repeats.sort_by(f64::total_cmp);
        let median = repeats[REPEATS / 2];
        times.push(median * 1e6);
        iterations_sum += u64::from(iterations);
        iterations_max = iterations_max.max(iterations);
        if count_flops {
            let count = FlopCount::of(problem);
            flops += (count.start + u64::from(iterations) * count.per_iteration()) as f64;
            flops_per_iteration += count.per_iteration() as f64;
        }
    }
    let n = problems.len().max(1) as f64;
    let total_s = times.iter().sum::<f64>() * 1e-6;
    Ok(ReplayFigures {
        qps: problems.len(),
        solve_us: TimingStats::from_samples(&times),
        factor_us: factor_s * 1e6 / n,
        iterations_mean: iterations_sum as f64 / n,
        iterations_max,
        flops_per_iteration: flops_per_iteration / n,
        gflop_per_s: if count_flops && total_s > 0.0 {
            flops / total_s * 1e-9
        } else {
            0.0
        },
    })
}
