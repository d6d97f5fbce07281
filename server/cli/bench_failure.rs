//! `shared-control bench failure`: how well a failure predictor for the `drl` policy sees its
//! failures coming (issue 42), and with what false-alarm rate. A first study, before the
//! hybrid uses one: the predictor is fitted here, not stored with the policy.
//!
//! For each kind of episode (set 1, set 3 and the real set in the setup's scene; set 1 in random
//! scenes the paper's policy never saw), `drl` and `mpc` each drive the simulated arm on the same
//! traces; the policy's ticks are labelled by [`episode::failure`] (an event within the horizon:
//! near an obstacle, or tracking worse than the MPC by the margin). Traces are split three ways
//! by index: the predictor is fitted on the first third of every kind, its threshold calibrated
//! (conformal, `--alpha`) on the successful episodes of the second, and everything reported on the
//! third: the AUROC over ticks, the realised false-alarm rate over successful episodes, the share
//! of failure events alarmed before their onset and the lead time — at the threshold calibrated on
//! every kind pooled, and at one calibrated on the kind's own episodes.

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use shared_control::config::Setup;
use shared_control::control::ControllerKind;
use shared_control::control::naf::conformal;
use shared_control::control::naf::failure::FailurePredictor;
use shared_control::episode::failure::{self, FailureParams};
use shared_control::episode::{self, StepRecord};
use shared_control::eval::roc;
use shared_control::eval::{Scenes, TraceId};
use shared_control::link::SimLink;
use shared_control::reference::synth::{self, TraceSet};

use super::setup::{PolicyArgs, SetupArgs};

#[derive(Args, Debug)]
pub struct FailureBenchArgs {
    /// Traces per kind of episode (split in thirds: fit, calibrate, test).
    #[arg(long, default_value_t = 60)]
    traces: usize,
    /// Length of each generated trace (s).
    #[arg(long, default_value_t = 40.0)]
    duration: f64,
    /// Seed of the traces and random scenes.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// Tracking worse than the MPC by more than this (m) is a failure event (default
    /// `[failure] tracking_margin_m`).
    #[arg(long, value_name = "M")]
    tracking_margin: Option<f64>,
    /// The kinds of event that count as failing: `near-obstacle`, `shield-correction`,
    /// `worse-than-mpc`. The last compares with the MPC's own episode on the trace, ticks aligned,
    /// which is not the MPC from the policy's state: it marks a third to two thirds of every
    /// episode's ticks (a shadowing MPC's counterfactual is to replace it), so it is not counted
    /// unless asked for.
    #[arg(long, value_delimiter = ',', default_value = "near-obstacle,shield-correction")]
    events: Vec<EventKind>,
    /// The false-alarm rate the threshold guarantees on successful episodes.
    #[arg(long, default_value_t = 0.05)]
    alpha: f64,
    #[command(flatten)]
    policies: PolicyArgs,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum EventKind {
    NearObstacle,
    ShieldCorrection,
    WorseThanMpc,
}

impl EventKind {
    fn of(kind: failure::FailureKind) -> Self {
        match kind {
            failure::FailureKind::NearObstacle => EventKind::NearObstacle,
            failure::FailureKind::ShieldCorrection => EventKind::ShieldCorrection,
            failure::FailureKind::WorseThanMpc => EventKind::WorseThanMpc,
        }
    }
}

/// One policy episode, its ticks' features, events and labels.
struct Labelled {
    features: Vec<Vec<f64>>,
    events: Vec<Option<failure::FailureKind>>,
    labels: Vec<bool>,
}

impl Labelled {
    fn failed(&self) -> bool {
        self.events.iter().any(Option::is_some)
    }
}

/// The figures of one kind on its test third.
#[derive(Serialize)]
struct KindFigures {
    kind: String,
    test_episodes: usize,
    successful: usize,
    false_alarm_rate: Option<f64>,
    /// The threshold calibrated on this kind's own successful calibration episodes (`None`: too
    /// few for α), and the false-alarm rate and the events alarmed before onset at it.
    own_threshold: Option<f64>,
    own_false_alarm_rate: Option<f64>,
    own_alarmed_before_onset: Option<usize>,
    /// Over ticks, labelled by an event within the horizon; `None` where no tick is.
    auroc: Option<f64>,
    events: usize,
    alarmed_before_onset: usize,
    lead_time_median_s: Option<f64>,
}

#[derive(Serialize)]
struct FailureBench {
    params: FailureParams,
    alpha: f64,
    threshold: f64,
    calibration_episodes: usize,
    weights: Vec<f64>,
    kinds: Vec<KindFigures>,
}

fn steps_of(
    setup: &Setup,
    controllers: &shared_control::control::Controllers,
    kind: ControllerKind,
    trace: &shared_control::reference::Trace,
) -> Result<Vec<StepRecord>> {
    let mut controller = controllers.build(kind);
    let mut steps = Vec::new();
    episode::run(
        setup,
        trace,
        controller.as_mut(),
        &mut SimLink::at_home(&setup.arm_setup()),
        &mut |s| steps.push(*s),
    )
    .with_context(|| format!("{kind} on {}", trace.name()))?;
    Ok(steps)
}

fn episodes(
    setup: &Setup,
    policies: &PolicyArgs,
    set: TraceSet,
    scenes: Scenes,
    args: &FailureBenchArgs,
    params: &FailureParams,
) -> Result<Vec<Labelled>> {
    let controllers = setup.controllers(&policies.dirs())?;
    let period = setup.period();
    (0..args.traces)
        .map(|index| {
            let trace = synth::generate(set, args.seed, index as u32, args.duration);
            let id = TraceId {
                ordinal: index,
                set: set.name().to_owned(),
                index,
            };
            let own = scenes.setup_for(setup, &id)?.unwrap_or_else(|| setup.clone());
            let own_controllers = controllers.with_plant(own.plant());
            let policy = steps_of(&own, &own_controllers, ControllerKind::Drl, &trace)?;
            let mpc = steps_of(&own, &own_controllers, ControllerKind::Mpc, &trace)?;
            let events: Vec<_> = failure::events(&policy, Some(&mpc), params, period)
                .into_iter()
                .map(|e| e.filter(|kind| args.events.contains(&EventKind::of(*kind))))
                .collect();
            let labels = failure::labels(&events, period, params.horizon_s);
            let features = (0..policy.len())
                .map(|k| failure::features(&policy, k, params.horizon_s).to_vec())
                .collect();
            Ok(Labelled {
                features,
                events,
                labels,
            })
        })
        .collect()
}

/// An episode with its ticks' scores and their largest.
struct Scored<'a> {
    episode: &'a Labelled,
    scores: Vec<f64>,
    peak: f64,
}

impl<'a> Scored<'a> {
    fn new(episode: &'a Labelled, predictor: &FailurePredictor) -> Self {
        let scores: Vec<f64> = episode.features.iter().map(|f| predictor.score(f)).collect();
        let peak = scores.iter().copied().fold(0.0, f64::max);
        Self { episode, scores, peak }
    }
}

/// Test episodes at one threshold: false alarms over the successful ones, and the events alarmed
/// before their onset with their lead times.
struct AtThreshold {
    successful: usize,
    false_alarm_rate: Option<f64>,
    events: usize,
    alarmed: usize,
    leads: Vec<f64>,
}

impl AtThreshold {
    fn of(test: &[Scored], threshold: f64, period: f64, lookback_s: f64) -> Self {
        let successful: Vec<&Scored> = test.iter().filter(|e| !e.episode.failed()).collect();
        let alarms = successful.iter().filter(|e| e.peak > threshold).count();
        let (mut events, mut alarmed, mut leads) = (0, 0, Vec::new());
        for e in test {
            for lead in failure::lead_times(&e.scores, threshold, &e.episode.events, period, lookback_s) {
                events += 1;
                if let Some(t) = lead {
                    alarmed += usize::from(t > 0.0);
                    leads.push(t);
                }
            }
        }
        Self {
            successful: successful.len(),
            false_alarm_rate: (!successful.is_empty()).then(|| alarms as f64 / successful.len() as f64),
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

pub fn run(args: &FailureBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let mut params = setup.params.failure;
    if let Some(margin) = args.tracking_margin {
        params.tracking_margin_m = margin;
    }
    params.validate().context("--tracking-margin")?;
    let period = setup.period();
    let kinds = [
        ("set1", TraceSet::Set1, Scenes::Setup),
        ("set3", TraceSet::Set3, Scenes::Setup),
        ("real", TraceSet::Real, Scenes::Setup),
        (
            "set1, random scenes",
            TraceSet::Set1,
            Scenes::Random { seed: args.seed },
        ),
    ];
    let mut all = Vec::new();
    for (name, set, scenes) in kinds {
        eprintln!("{name}: drl and mpc on {} traces…", args.traces);
        let eps = episodes(&setup, &args.policies, set, scenes, args, &params)?;
        let ticks: usize = eps.iter().map(|e| e.events.len()).sum();
        let with_event: usize = eps
            .iter()
            .map(|e| e.events.iter().filter(|v| v.is_some()).count())
            .sum();
        let failed = eps.iter().filter(|e| e.failed()).count();
        eprintln!(
            "  {failed} of {} episodes with an event, {:.1} % of ticks",
            eps.len(),
            100.0 * with_event as f64 / ticks.max(1) as f64
        );
        all.push((name, eps));
    }
    let third = args.traces / 3;
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for (_, eps) in &all {
        for e in &eps[..third] {
            x.extend(e.features.iter().cloned());
            y.extend(e.labels.iter().copied());
        }
    }
    let predictor = FailurePredictor::fit(&x, &y).context("fitting the predictor")?;
    // Every tick scored once.
    let scored: Vec<(&str, Vec<Scored>)> = all
        .iter()
        .map(|(name, eps)| (*name, eps.iter().map(|e| Scored::new(e, &predictor)).collect()))
        .collect();
    let successful_peaks =
        |eps: &[Scored]| -> Vec<f64> { eps.iter().filter(|e| !e.episode.failed()).map(|e| e.peak).collect() };
    let calibration: Vec<f64> = scored
        .iter()
        .flat_map(|(_, eps)| successful_peaks(&eps[third..2 * third]))
        .collect();
    let calibrated = conformal::threshold(&calibration, args.alpha).context("calibrating the threshold")?;
    let lookback_s = 2.0 * params.horizon_s;
    let kinds = scored
        .iter()
        .map(|(name, eps)| {
            let test = &eps[2 * third..];
            let pooled = AtThreshold::of(test, calibrated.threshold, period, lookback_s);
            let own = conformal::threshold(&successful_peaks(&eps[third..2 * third]), args.alpha)
                .ok()
                .map(|c| (c.threshold, AtThreshold::of(test, c.threshold, period, lookback_s)));
            let (mut negatives, mut positives) = (Vec::new(), Vec::new());
            for e in test {
                for (s, l) in e.scores.iter().zip(&e.episode.labels) {
                    if *l { positives.push(*s) } else { negatives.push(*s) }
                }
            }
            KindFigures {
                kind: (*name).to_owned(),
                test_episodes: test.len(),
                successful: pooled.successful,
                own_threshold: own.as_ref().map(|(t, _)| *t),
                own_false_alarm_rate: own.as_ref().and_then(|(_, at)| at.false_alarm_rate),
                own_alarmed_before_onset: own.as_ref().map(|(_, at)| at.alarmed),
                false_alarm_rate: pooled.false_alarm_rate,
                auroc: (!positives.is_empty()).then(|| roc::auroc(&negatives, &positives)),
                events: pooled.events,
                alarmed_before_onset: pooled.alarmed,
                lead_time_median_s: median(pooled.leads),
            }
        })
        .collect();
    let bench = FailureBench {
        params,
        alpha: args.alpha,
        threshold: calibrated.threshold,
        calibration_episodes: calibrated.episodes,
        weights: predictor.weights.clone(),
        kinds,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&bench)?);
        return Ok(());
    }
    println!(
        "failure predictor for drl: threshold {:.3} at α = {} on {} successful calibration episodes; on the test third:",
        bench.threshold, bench.alpha, bench.calibration_episodes
    );
    println!(
        "  {:<22} {:>8} {:>10} {:>11} {:>7} {:>9} {:>8}   at the kind's own threshold: false alarm, alarmed",
        "kind", "AUROC", "successful", "false alarm", "events", "alarmed", "lead (s)"
    );
    for k in &bench.kinds {
        println!(
            "  {:<22} {:>8} {:>10} {:>11} {:>7} {:>9} {:>8}   {}",
            k.kind,
            k.auroc.map_or("–".to_owned(), |a| format!("{a:.3}")),
            format!("{}/{}", k.successful, k.test_episodes),
            k.false_alarm_rate
                .map_or("–".to_owned(), |r| format!("{:.1} %", 100.0 * r)),
            k.events,
            k.alarmed_before_onset,
            k.lead_time_median_s.map_or("–".to_owned(), |t| format!("{t:.2}")),
            match (k.own_false_alarm_rate, k.own_alarmed_before_onset) {
                (Some(rate), Some(alarmed)) => format!("{:.1} %, {alarmed}", 100.0 * rate),
                _ => "– (too few successful calibration episodes of the kind for α)".to_owned(),
            },
        );
    }
    Ok(())
}
