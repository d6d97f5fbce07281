//! `shared-control bench failure`: how well the `drl` policy's failure predictor (issue 42; stored
//! with the policy by `calibrate --failure`) sees the policy's failures coming, and with what
//! false-alarm rate, on episodes it was neither fitted nor calibrated on.
//!
//! For each kind of episode ([`failure::judging_kinds`]: set 1–3 and the real set in the setup's
//! scene, set 1 in random scenes the paper's policy never saw), `drl` drives the simulated arm
//! along `--traces` traces from `--seed` (not the calibration's); its ticks are labelled by
//! [`shared_control::episode::failure`] with the events the predictor was fitted for. Per kind:
//! the AUROC over ticks, the realised false-alarm rate over successful episodes (the predictor's
//! score above its threshold at any tick), the share of failure events alarmed before their onset
//! and the lead time; and the same at a threshold calibrated on the kind's own even-numbered
//! successful episodes, judged on its odd ones (what a per-scene calibration would give). Then
//! the cost of a score: features and predictor, per tick.

use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use serde::Serialize;
use shared_control::control::naf::conformal;
use shared_control::control::naf::failure::{AlarmUnit, FailureEye, FailureFeatures, FailureModel};
use shared_control::control::{ControllerKind, Observation};
use shared_control::episode::TimingStats;
use shared_control::episode::failure::{self, FailureParams};
use shared_control::eval::failure::{self as fitting, RolloutPlan};
use shared_control::eval::roc;

use super::setup::{PolicyArgs, SetupArgs};

#[derive(Args, Debug)]
pub struct FailureBenchArgs {
    /// Traces per kind of episode.
    #[arg(long, default_value_t = 40)]
    traces: usize,
    /// Length of each generated trace (s).
    #[arg(long, default_value_t = 40.0)]
    duration: f64,
    /// Seed of the traces and random scenes (the calibration's is 1).
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    #[command(flatten)]
    policies: PolicyArgs,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

/// The figures of one predictor on one kind.
#[derive(Serialize)]
struct KindFigures {
    kind: String,
    events_of: String,
    unit: AlarmUnit,
    episodes: usize,
    /// Successful episodes, or negative ticks, as `unit` says: what false alarms are counted over.
    negatives: usize,
    false_alarm_rate: Option<f64>,
    /// Over ticks, labelled by an event within the horizon; `None` where no tick is.
    auroc: Option<f64>,
    events: usize,
    alarmed_before_onset: usize,
    lead_time_median_s: Option<f64>,
    /// At a threshold calibrated on the kind's even episodes, on its odd ones.
    own: Option<OwnThreshold>,
}

#[derive(Serialize)]
struct OwnThreshold {
    threshold: f64,
    false_alarm_rate: Option<f64>,
    alarmed_before_onset: usize,
    events: usize,
}

#[derive(Serialize)]
struct FailureBench {
    params: FailureParams,
    alpha: f64,
    kinds: Vec<KindFigures>,
    /// Microseconds per tick for the features and the score.
    score_us: TimingStats,
}

/// An episode under one predictor: its events of the predictor's family, labels, each tick's
/// score (in units of the threshold) and the largest.
struct Scored {
    events: Vec<Option<shared_control::control::naf::failure::FailureKind>>,
    labels: Vec<bool>,
    scores: Vec<f64>,
    peak: f64,
}

impl Scored {
    fn failed(&self) -> bool {
        self.events.iter().any(Option::is_some)
    }
}

/// Episodes at one threshold: false alarms (over successful episodes or negative ticks), and the
/// events alarmed before their onset with their lead times.
struct AtThreshold {
    negatives: usize,
    false_alarm_rate: Option<f64>,
    events: usize,
    alarmed: usize,
    leads: Vec<f64>,
}

impl AtThreshold {
    fn of(episodes: &[&Scored], threshold: f64, unit: AlarmUnit, period: f64, lookback_s: f64) -> Self {
        let negatives = negatives_of(episodes, unit);
        let alarms = negatives.iter().filter(|s| **s > threshold).count();
        let (mut events, mut alarmed, mut leads) = (0, 0, Vec::new());
        for e in episodes {
            for lead in failure::lead_times(&e.scores, threshold, &e.events, period, lookback_s) {
                events += 1;
                if let Some(t) = lead {
                    alarmed += usize::from(t > 0.0);
                    leads.push(t);
                }
            }
        }
        Self {
            negatives: negatives.len(),
            false_alarm_rate: (!negatives.is_empty()).then(|| alarms as f64 / negatives.len() as f64),
            events,
            alarmed,
            leads,
        }
    }
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    v.sort_by(f64::total_cmp);
    (!v.is_empty()).then(|| v[v.len() / 2])
}

/// The time to compute the failure features and score of `ticks` observations of a set 1 episode.
fn score_timing(setup: &shared_control::config::Setup, model: &FailureModel) -> Result<TimingStats> {
    let plant = setup.plant();
    let trace =
        shared_control::reference::synth::generate(shared_control::reference::synth::TraceSet::Set1, 7, 0, 20.0);
    let controllers = setup.controllers(&Default::default())?;
    let mut direct = controllers.build(ControllerKind::Direct);
    let mut observations = Vec::new();
    shared_control::episode::run(
        setup,
        &trace,
        direct.as_mut(),
        &mut shared_control::link::SimLink::at_home(&setup.arm_setup()),
        &mut |s| observations.push((s.t, s.q, s.p_e, s.p_d)),
    )?;
    let eye = FailureEye::new(&plant.arm, plant.cover.clone(), model.params);
    let mut features = FailureFeatures::default();
    let mut samples = Vec::with_capacity(observations.len());
    for (t, q, p_e, p_d) in observations {
        let obs = Observation {
            t,
            q,
            qd: Default::default(),
            p_e,
            p_d,
            scene: &plant.scene,
        };
        let started = Instant::now();
        let x = features.observe(eye.clearance(&plant.arm, &obs), &obs, 0.5, model.params.horizon_s);
        let score = model.score(&x);
        samples.push(started.elapsed().as_secs_f64() * 1e6);
        std::hint::black_box(score);
    }
    Ok(TimingStats::from_samples(&samples))
}

pub fn run(args: &FailureBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let controllers = setup.controllers(&args.policies.dirs())?;
    let policy = shared_control::config::load_policy(args.policies.policy.as_deref())?;
    let Some(model) = policy.failure().cloned() else {
        bail!(
            "the policy has no failure predictor (made before issue 42): `shared-control calibrate --failure --policy DIR` fits one"
        );
    };
    let period = setup.period();
    let horizon_s = model.params.horizon_s;
    let plan = RolloutPlan {
        traces: 0..args.traces,
        seed: args.seed,
        duration_s: args.duration,
        params: model.params,
        counted: model.events(),
    };
    let lookback_s = 2.0 * horizon_s;
    let mut rows = Vec::new();
    for kind in fitting::judging_kinds(args.seed) {
        eprintln!("{}: drl on {} traces…", kind.name, args.traces);
        let rollouts = fitting::rollouts(&setup, &controllers, &kind, &plan).with_context(|| kind.name)?;
        for calibrated in &model.predictors {
            let family = &calibrated.events;
            let scored: Vec<Scored> = rollouts
                .iter()
                .map(|r| {
                    let scores: Vec<f64> = r.features.iter().map(|f| calibrated.ratio(f)).collect();
                    let peak = scores.iter().copied().fold(0.0, f64::max);
                    Scored {
                        events: r.events_of(family),
                        labels: r.labels(family, period, horizon_s),
                        scores,
                        peak,
                    }
                })
                .collect();
            let all: Vec<&Scored> = scored.iter().collect();
            let at = AtThreshold::of(&all, 1.0, calibrated.unit, period, lookback_s);
            let (mut negatives, mut positives) = (Vec::new(), Vec::new());
            for e in &scored {
                for (s, l) in e.scores.iter().zip(&e.labels) {
                    if *l { positives.push(*s) } else { negatives.push(*s) }
                }
            }
            // A threshold of the kind's own: calibrated on its even episodes, judged on its odd.
            let (even, odd): (Vec<_>, Vec<_>) = scored.iter().enumerate().partition(|(i, _)| i % 2 == 0);
            let even: Vec<&Scored> = even.into_iter().map(|(_, e)| e).collect();
            let odd: Vec<&Scored> = odd.into_iter().map(|(_, e)| e).collect();
            let own = conformal::threshold(&negatives_of(&even, calibrated.unit), model.alpha)
                .ok()
                .map(|c| {
                    let at = AtThreshold::of(&odd, c.threshold, calibrated.unit, period, lookback_s);
                    OwnThreshold {
                        threshold: c.threshold,
                        false_alarm_rate: at.false_alarm_rate,
                        alarmed_before_onset: at.alarmed,
                        events: at.events,
                    }
                });
            rows.push(KindFigures {
                kind: kind.name.to_owned(),
                events_of: fitting::family_name(family),
                unit: calibrated.unit,
                episodes: scored.len(),
                negatives: at.negatives,
                false_alarm_rate: at.false_alarm_rate,
                auroc: (!positives.is_empty() && !negatives.is_empty()).then(|| roc::auroc(&negatives, &positives)),
                events: at.events,
                alarmed_before_onset: at.alarmed,
                lead_time_median_s: median(at.leads),
                own,
            });
        }
    }
    let bench = FailureBench {
        params: model.params,
        alpha: model.alpha,
        kinds: rows,
        score_us: score_timing(&setup, &model)?,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&bench)?);
        return Ok(());
    }
    println!(
        "failure predictors of drl, each at its threshold calibrated for α = {}; on {} held-out traces per kind (seed {}):",
        bench.alpha, args.traces, args.seed
    );
    println!(
        "  {:<20} {:<42} {:>7} {:>16} {:>7} {:>8} {:>8}   own threshold (odd episodes): false alarm, alarmed",
        "kind", "events (false alarms per)", "AUROC", "false alarm", "events", "alarmed", "lead (s)"
    );
    let percent = |r: Option<f64>| r.map_or("–".to_owned(), |r| format!("{:.1} %", 100.0 * r));
    for k in &bench.kinds {
        println!(
            "  {:<20} {:<42} {:>7} {:>16} {:>7} {:>8} {:>8}   {}",
            k.kind,
            format!(
                "{} ({})",
                k.events_of,
                match k.unit {
                    AlarmUnit::Episode => "episode",
                    AlarmUnit::Tick => "tick",
                }
            ),
            k.auroc.map_or("–".to_owned(), |a| format!("{a:.3}")),
            format!("{} of {}", percent(k.false_alarm_rate), k.negatives),
            k.events,
            k.alarmed_before_onset,
            k.lead_time_median_s.map_or("–".to_owned(), |t| format!("{t:.2}")),
            match &k.own {
                Some(own) => format!(
                    "{}, {} of {}",
                    percent(own.false_alarm_rate),
                    own.alarmed_before_onset,
                    own.events
                ),
                None => "– (too few negatives of the kind for α)".to_owned(),
            },
        );
    }
    let t = &bench.score_us;
    println!(
        "  features and score per tick: median {:.2} µs, p99 {:.2} µs, worst {:.2} µs",
        t.p50, t.p99, t.max
    );
    Ok(())
}

/// What a threshold is calibrated on: each successful episode's largest score, or every
/// negative tick's score.
fn negatives_of(episodes: &[&Scored], unit: AlarmUnit) -> Vec<f64> {
    match unit {
        AlarmUnit::Episode => episodes.iter().filter(|e| !e.failed()).map(|e| e.peak).collect(),
        AlarmUnit::Tick => episodes
            .iter()
            .flat_map(|e| e.scores.iter().zip(&e.labels).filter(|(_, l)| !**l).map(|(s, _)| *s))
            .collect(),
    }
}
