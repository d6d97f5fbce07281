//! `shared-control bench ood`: the `drl` policy's out-of-distribution monitor (issue 21): how
//! well its score separates states it was not trained for from states it was, as the AUROC and
//! the ROC curve (with the rates at the monitor's own threshold), and what it costs per tick.
//!
//! Every state is one the policy met driving the simulated arm itself, on held-out traces
//! (`--seed`): set 1 (like its training) against set 3 (higher than it was trained for), set 2
//! (twice as fast), and set 1 in random scenes of one to three boxes (the paper's policy saw
//! one fixed box). With `--out`, every state's score (CSV) and the ROC curves (CSV, SVG).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use serde::Serialize;
use shared_control::config::Setup;
use shared_control::control::ControllerKind;
use shared_control::episode::{self, TimingStats};
use shared_control::eval::roc::{self, RocPoint};
use shared_control::eval::{Scenes, TraceId};
use shared_control::link::SimLink;
use shared_control::reference::synth::{self, TraceSet};

use super::setup::{PolicyArgs, SetupArgs};

#[derive(Args, Debug)]
pub struct OodBenchArgs {
    /// Traces per kind of state.
    #[arg(long, default_value_t = 50)]
    traces: usize,
    /// Length of each trace (s), the 5 s idle included.
    #[arg(long, default_value_t = 40.0)]
    duration: f64,
    /// Seed of the traces and random scenes (the evaluation's).
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// Also write each ROC curve (CSV) and their figure (SVG) here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[command(flatten)]
    policies: PolicyArgs,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

/// One separation: in-distribution states (set 1 in the setup's scene) against others.
#[derive(Serialize)]
struct Separation {
    /// What the positives are.
    positives: String,
    negative_states: usize,
    positive_states: usize,
    auroc: f64,
    /// The rates at the monitor's threshold.
    at_threshold: RocPoint,
    #[serde(skip)]
    curve: Vec<RocPoint>,
}

#[derive(Serialize)]
struct OodBench {
    threshold: f64,
    quantile: f64,
    separations: Vec<Separation>,
    /// Per call of the score alone (µs), over every state above.
    score_us: TimingStats,
}

/// A state's score, where and when it was met.
struct Scored {
    trace: usize,
    t: f64,
    p_d: nalgebra::Point3<f64>,
    score: f64,
}

/// Writes `scored` as CSV (trace, t, the reference, score) to `path`.
fn write_scores(path: &std::path::Path, scored: &[Scored]) -> Result<()> {
    let mut text = String::from("trace,t,p_d_x,p_d_y,p_d_z,score\n");
    for s in scored {
        text += &format!(
            "{},{:.2},{:.4},{:.4},{:.4},{:.4}\n",
            s.trace, s.t, s.p_d.x, s.p_d.y, s.p_d.z, s.score
        );
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The `drl` policy's scores on `traces` of `set`, in the setup's scene or a random one each.
fn scores(
    setup: &Setup,
    policies: &PolicyArgs,
    set: TraceSet,
    scenes: Scenes,
    args: &OodBenchArgs,
) -> Result<Vec<Scored>> {
    let controllers = setup.controllers(&policies.dirs())?;
    let mut scores = Vec::new();
    for index in 0..args.traces {
        let trace = synth::generate(set, args.seed, index as u32, args.duration);
        let id = TraceId {
            ordinal: index,
            set: set.name().to_owned(),
            index,
        };
        let scene_setup = scenes.setup_for(setup, &id)?.unwrap_or_else(|| setup.clone());
        let mut controller = controllers.build(ControllerKind::Drl);
        episode::run(
            &scene_setup,
            &trace,
            controller.as_mut(),
            &mut SimLink::at_home(&scene_setup.arm_setup()),
            &mut |step| {
                if let Some(score) = step.watch.and_then(|w| w.ood_score) {
                    scores.push(Scored {
                        trace: index,
                        t: step.t,
                        p_d: step.p_d,
                        score,
                    });
                }
            },
        )
        .with_context(|| format!("{} in {scenes:?}", trace.name()))?;
    }
    Ok(scores)
}

pub fn run(args: &OodBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let policy = shared_control::config::load_policy(args.policies.policy.as_deref())?;
    let Some(monitor) = policy.monitor() else {
        bail!("the policy has no out-of-distribution monitor: `shared-control calibrate --policy DIR` adds one");
    };
    let (threshold, quantile) = (monitor.threshold(), monitor.config().quantile);
    let random = Scenes::Random { seed: args.seed };
    eprintln!("set 1 in the setup's scene…");
    let inside_scored = scores(&setup, &args.policies, TraceSet::Set1, Scenes::Setup, args)?;
    let inside: Vec<f64> = inside_scored.iter().map(|s| s.score).collect();
    let mut scored = vec![("set1".to_owned(), inside_scored)];
    let mut separations = Vec::new();
    for (name, set, scenes) in [
        ("set3", TraceSet::Set3, Scenes::Setup),
        ("set2", TraceSet::Set2, Scenes::Setup),
        ("set1 in random scenes", TraceSet::Set1, random),
    ] {
        eprintln!("{name}…");
        let outside_scored = scores(&setup, &args.policies, set, scenes, args)?;
        let outside: Vec<f64> = outside_scored.iter().map(|s| s.score).collect();
        scored.push((name.to_owned(), outside_scored));
        separations.push(Separation {
            positives: name.to_owned(),
            negative_states: inside.len(),
            positive_states: outside.len(),
            auroc: roc::auroc(&inside, &outside),
            at_threshold: roc::at_threshold(&inside, &outside, threshold),
            curve: roc::roc_curve(&inside, &outside, 400),
        });
    }

    // The score alone, on features the policy meets: one act to normalise, then the timed call.
    let mut timed = policy.clone();
    let trace = synth::generate(TraceSet::Set1, args.seed, 0, args.duration);
    let mut features = Vec::new();
    let mut states = Vec::new();
    let mut controller = setup.controllers(&args.policies.dirs())?.build(ControllerKind::Direct);
    episode::run(
        &setup,
        &trace,
        controller.as_mut(),
        &mut SimLink::at_home(&setup.arm_setup()),
        &mut |step| {
            policy
                .config()
                .features
                .write(&setup.arm, &step.q, &step.p_e, &step.p_d, &setup.scene, &mut features);
            states.push(features.clone());
        },
    )?;
    let mut action = vec![0.0; policy.config().action_limit.len()];
    let mut times = Vec::with_capacity(200_000);
    let mut sink = 0.0f32;
    for i in 0..200_000 {
        timed.act(&states[i % states.len()], &mut action);
        let started = Instant::now();
        sink += timed.ood_score().unwrap_or(0.0);
        times.push(started.elapsed().as_secs_f64() * 1e6);
    }
    std::hint::black_box(sink);

    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        for (name, states) in &scored {
            write_scores(&dir.join(format!("scores-{}.csv", name.replace(' ', "-"))), states)?;
        }
        for s in &separations {
            let path = dir.join(format!("roc-{}.csv", s.positives.replace(' ', "-")));
            let mut text = String::from("threshold,false_positive_rate,true_positive_rate\n");
            for p in &s.curve {
                text += &format!("{},{},{}\n", p.threshold, p.false_positive_rate, p.true_positive_rate);
            }
            std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        }
        let curves: Vec<(String, f64, &[RocPoint])> = separations
            .iter()
            .map(|s| (s.positives.clone(), s.auroc, s.curve.as_slice()))
            .collect();
        shared_control::eval::figures::roc(&dir.join("roc.svg"), &curves, threshold)?;
    }
    let report = OodBench {
        threshold,
        quantile,
        separations,
        score_us: TimingStats::from_samples(&times),
    };
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        println!(
            "monitor: out of distribution above {:.3} (the {} quantile of held-out training states)",
            report.threshold, report.quantile
        );
        println!(
            "{:<24} {:>8} {:>9} {:>8} {:>8}",
            "against set 1:", "AUROC", "states", "FPR", "TPR"
        );
        for s in &report.separations {
            println!(
                "{:<24} {:>8.4} {:>9} {:>8.4} {:>8.4}",
                s.positives,
                s.auroc,
                s.positive_states,
                s.at_threshold.false_positive_rate,
                s.at_threshold.true_positive_rate
            );
        }
        let t = &report.score_us;
        println!(
            "score per call: median {:.3} µs, p99 {:.3} µs, worst {:.3} µs",
            t.p50, t.p99, t.max
        );
    }
    Ok(())
}
