//! A learned policy's failure predictor on its own rollouts (issue 42): fitted, calibrated and
//! judged here, so that `calibrate --failure` (which stores it with the policy) and `bench
//! failure` (which reports how it does on held-out kinds of episode) count the same ticks.
//!
//! `drl` drives the simulated arm from home along the traces of a kind of episode (a set in the
//! setup's scene or in random scenes); every tick carries the features the policy computed as it
//! acted ([`crate::control::naf::failure::FailureFeatures`]), its event and its label
//! ([`crate::episode::failure`]). The worse-than-the-MPC event needs what the MPC would have done
//! from the policy's state: every quarter second an arm is branched off the policy's run there
//! and the MPC, primed as the hybrid's shadowing MPC is, drives it over the horizon.

use std::ops::Range;

use rayon::prelude::*;

use super::{EvalError, Scenes, TraceId};
use crate::config::Setup;
use crate::control::naf::conformal::{self, CalibrationError};
use crate::control::naf::failure::{AlarmUnit, CalibratedPredictor, FailurePredictor, FitError};
use crate::control::{Controller, ControllerKind, Controllers, Mpc, Observation};
use crate::episode::failure::{self, FEATURES, FailureKind, FailureModel, FailureParams, WindowFigures};
use crate::episode::{self, Episode, EpisodeError, StepRecord};
use crate::link::SimLink;
use crate::reference::synth::{self, TraceSet};
use crate::robot::JointVector;
use nalgebra::Point3;

/// Why rollouts could not be made or a predictor fitted to them.
#[derive(Debug, thiserror::Error)]
pub enum FailureError {
    #[error(transparent)]
    Scene(#[from] EvalError),
    #[error("{controller} on {trace}")]
    Episode {
        controller: ControllerKind,
        trace: String,
        #[source]
        source: EpisodeError,
    },
    #[error("{trace}: the policy computed no failure features (a controller not built by the plant)")]
    NoFeatures { trace: String },
    #[error("fitting the predictor")]
    Fit(#[from] FitError),
    #[error("calibrating the threshold")]
    Calibration(#[from] CalibrationError),
}

/// A kind of episode: a set of traces, in the setup's scene or in random ones.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeKind {
    pub name: &'static str,
    pub set: TraceSet,
    pub scenes: Scenes,
}

/// Which traces of a kind are played, and what counts as failing on them.
#[derive(Debug, Clone)]
pub struct RolloutPlan {
    pub traces: Range<usize>,
    pub seed: u64,
    pub duration_s: f64,
    pub params: FailureParams,
    /// The events that count (the others are ignored).
    pub counted: Vec<FailureKind>,
}

/// One episode of the policy: each tick's features and event.
#[derive(Debug, Clone)]
pub struct Rollout {
    pub features: Vec<[f64; FEATURES]>,
    pub events: Vec<Option<FailureKind>>,
}

impl Rollout {
    /// An event of `family` happened in it: not a successful episode for that family.
    pub fn failed_in(&self, family: &[FailureKind]) -> bool {
        self.events.iter().any(|e| e.is_some_and(|k| family.contains(&k)))
    }

    /// An event happened in it.
    pub fn failed(&self) -> bool {
        self.events.iter().any(Option::is_some)
    }

    /// The events of `family`, the others left out.
    pub fn events_of(&self, family: &[FailureKind]) -> Vec<Option<FailureKind>> {
        self.events.iter().map(|e| e.filter(|k| family.contains(k))).collect()
    }

    /// Per tick: an event of `family` within `horizon_s`.
    pub fn labels(&self, family: &[FailureKind], period: f64, horizon_s: f64) -> Vec<bool> {
        failure::labels(&self.events_of(family), period, horizon_s)
    }

    /// Each tick's failure score under `model`.
    pub fn scores(&self, model: &FailureModel) -> Vec<f64> {
        self.features.iter().map(|f| model.score(f)).collect()
    }
}

/// The families of events a predictor each is fitted for, with how their false alarms count.
pub const FAMILIES: [(&[FailureKind], AlarmUnit); 2] = [
    (
        &[FailureKind::NearObstacle, FailureKind::ShieldCorrection],
        AlarmUnit::Episode,
    ),
    (&[FailureKind::WorseThanMpc], AlarmUnit::Tick),
];

fn steps_of(
    setup: &Setup,
    controllers: &Controllers,
    kind: ControllerKind,
    trace: &crate::reference::Trace,
) -> Result<Vec<StepRecord>, FailureError> {
    let mut controller = controllers.build(kind);
    let mut steps = Vec::new();
    episode::run(
        setup,
        trace,
        controller.as_mut(),
        &mut SimLink::at_home(&setup.arm_setup()),
        &mut |s| steps.push(*s),
    )
    .map_err(|source| FailureError::Episode {
        controller: kind,
        trace: trace.name().to_owned(),
        source,
    })?;
    Ok(steps)
}

/// Ticks of the policy's run between two branches of the MPC's counterfactual (each tick is
/// judged by the branch at or before it): half a second at τs = 50 ms.
const BRANCH_EVERY: usize = 10;
/// Ticks of the policy's run the branched MPC is primed with, as the hybrid's MPC shadows the
/// policy (the reference it observed, the commands sent).
const PRIMING: usize = 10;

/// The MPC at a hand-over: reset, then having shadowed the policy's last ticks
/// ([`Mpc::shadow`]), as the hybrid's MPC has when it takes over.
struct TakingOver {
    mpc: Mpc,
    history: Vec<(Point3<f64>, JointVector)>,
}

impl Controller for TakingOver {
    fn name(&self) -> &str {
        "mpc"
    }

    fn reset(&mut self) {
        self.mpc.reset();
        for (p_d, u) in &self.history {
            self.mpc.shadow(*p_d, u);
        }
    }

    fn act(&mut self, obs: &Observation<'_>) -> JointVector {
        self.mpc.act(obs)
    }
}

/// What the MPC would have done over `compare_s` from every [`BRANCH_EVERY`]-th tick of the
/// policy's run `policy` along `targets`: a simulated arm branched off in the policy's state
/// there (its joints and speed as the policy's last step left them), the MPC taking over.
fn counterfactual_mpc(
    setup: &Setup,
    targets: &[Point3<f64>],
    policy: &[StepRecord],
    params: &FailureParams,
) -> Result<Vec<Option<WindowFigures>>, EpisodeError> {
    let window = ((params.compare_s / setup.period()).round() as usize).max(1);
    let plant = setup.plant();
    let arm = setup.arm_setup();
    let mut out = vec![None; policy.len()];
    for branch in (0..policy.len()).step_by(BRANCH_EVERY) {
        let end = (branch + window).min(policy.len()).min(targets.len().saturating_sub(1));
        if end <= branch {
            break;
        }
        let mut link = match branch.checked_sub(1) {
            Some(before) => SimLink::moving(&arm, policy[before].q, policy[before].qd),
            None => SimLink::at_home(&arm),
        };
        let history = (branch.saturating_sub(PRIMING)..branch)
            .map(|k| (targets[k], policy[k].qd))
            .collect();
        let mut mpc = TakingOver {
            mpc: plant.mpc(),
            history,
        };
        let mut episode = Episode::start(setup, &mut mpc, &mut link);
        let mut steps = Vec::with_capacity(end - branch);
        for k in branch..end {
            steps.push(episode.step(targets[k], || targets[k + 1])?);
        }
        let figures = WindowFigures::of(&steps);
        for slot in &mut out[branch..(branch + BRANCH_EVERY).min(policy.len())] {
            *slot = figures;
        }
    }
    Ok(out)
}

/// The policy's rollouts on the traces of `kind` that `plan` names, in parallel.
pub fn rollouts(
    setup: &Setup,
    controllers: &Controllers,
    kind: &EpisodeKind,
    plan: &RolloutPlan,
) -> Result<Vec<Rollout>, FailureError> {
    let period = setup.period();
    let with_mpc = plan.counted.contains(&FailureKind::WorseThanMpc);
    plan.traces
        .clone()
        .into_par_iter()
        .map(|index| {
            let trace = synth::generate(kind.set, plan.seed, index as u32, plan.duration_s);
            let id = TraceId {
                ordinal: index,
                set: kind.set.name().to_owned(),
                index,
            };
            let own = kind.scenes.setup_for(setup, &id)?.unwrap_or_else(|| setup.clone());
            let own_controllers = controllers.with_plant(own.plant());
            let policy = steps_of(&own, &own_controllers, ControllerKind::Drl, &trace)?;
            let mpc = match with_mpc {
                true => {
                    let targets = episode::targets(&own, &trace, &own.arm_setup().home);
                    counterfactual_mpc(&own, &targets, &policy, &plan.params).map_err(|source| {
                        FailureError::Episode {
                            controller: ControllerKind::Mpc,
                            trace: trace.name().to_owned(),
                            source,
                        }
                    })?
                }
                false => Vec::new(),
            };
            let events: Vec<_> = failure::events(&policy, &mpc, &plan.params, period)
                .into_iter()
                .map(|e| e.filter(|kind| plan.counted.contains(kind)))
                .collect();
            let features = (0..policy.len())
                .map(|k| failure::features(&policy, k))
                .collect::<Option<Vec<_>>>()
                .ok_or_else(|| FailureError::NoFeatures {
                    trace: trace.name().to_owned(),
                })?;
            Ok(Rollout { features, events })
        })
        .collect()
}

/// Per family of [`FAMILIES`] with an event counted by `plan` and seen in `fit`: a predictor
/// fitted to the ticks of `fit` and its threshold calibrated (conformally, for a false-alarm rate
/// of at most `alpha`) on `calibrate` — on the largest score of each episode without an event of
/// the family, or on every tick without one within the horizon ([`AlarmUnit`]). `calibration`
/// says how they were made, for the policy's file.
pub fn fit(
    fit: &[&Rollout],
    calibrate: &[&Rollout],
    plan: &RolloutPlan,
    period: f64,
    alpha: f64,
    calibration: serde_json::Value,
) -> Result<FailureModel, FailureError> {
    let horizon_s = plan.params.horizon_s;
    let mut predictors = Vec::new();
    let mut counts = serde_json::Map::new();
    // The same ticks for every family; only their labels differ.
    let x: Vec<Vec<f64>> = fit.iter().flat_map(|r| r.features.iter().map(|f| f.to_vec())).collect();
    for (family, unit) in FAMILIES {
        let family: Vec<FailureKind> = family.iter().copied().filter(|k| plan.counted.contains(k)).collect();
        let y: Vec<bool> = fit.iter().flat_map(|r| r.labels(&family, period, horizon_s)).collect();
        if family.is_empty() || !y.contains(&true) {
            continue;
        }
        let predictor = FailurePredictor::fit(&x, &y)?;
        let negatives: Vec<f64> = match unit {
            AlarmUnit::Episode => calibrate
                .iter()
                .filter(|r| !r.failed_in(&family))
                .map(|r| r.features.iter().map(|f| predictor.score(f)).fold(0.0, f64::max))
                .collect(),
            AlarmUnit::Tick => calibrate
                .iter()
                .flat_map(|r| {
                    let labels = r.labels(&family, period, horizon_s);
                    r.features
                        .iter()
                        .zip(labels)
                        .filter(|(_, positive)| !positive)
                        .map(|(f, _)| predictor.score(f))
                        .collect::<Vec<_>>()
                })
                .collect(),
        };
        let calibrated = conformal::threshold(&negatives, alpha)?;
        counts.insert(
            family_name(&family),
            serde_json::json!({ "fitted_ticks": x.len(), "positive_ticks": y.iter().filter(|p| **p).count(), "calibration_negatives": calibrated.episodes, "unit": unit }),
        );
        predictors.push(CalibratedPredictor {
            events: family,
            predictor,
            threshold: calibrated.threshold,
            unit,
        });
    }
    if predictors.is_empty() {
        return Err(FailureError::Fit(FitError::OneClass("positive")));
    }
    let mut calibration = calibration;
    if let serde_json::Value::Object(info) = &mut calibration {
        info.insert("predictors".into(), counts.into());
    }
    Ok(FailureModel {
        params: plan.params,
        alpha,
        predictors,
        calibration,
    })
}

/// The kinds of episode a predictor is fitted and calibrated on: the synthetic sets in the
/// setup's scene, and set 1 in random scenes (of `seed`) with obstacles the paper's policy never
/// saw. The real set is left out, for judging it.
pub fn fitting_kinds(seed: u64) -> Vec<EpisodeKind> {
    vec![
        EpisodeKind {
            name: "set1",
            set: TraceSet::Set1,
            scenes: Scenes::Setup,
        },
        EpisodeKind {
            name: "set2",
            set: TraceSet::Set2,
            scenes: Scenes::Setup,
        },
        EpisodeKind {
            name: "set3",
            set: TraceSet::Set3,
            scenes: Scenes::Setup,
        },
        EpisodeKind {
            name: "set1, random scenes",
            set: TraceSet::Set1,
            scenes: Scenes::Random { seed },
        },
    ]
}

/// The kinds of episode a predictor is judged on (`bench failure`): those it was fitted on,
/// from other traces and scenes, and the real set of recorded human motion.
pub fn judging_kinds(seed: u64) -> Vec<EpisodeKind> {
    let mut kinds = fitting_kinds(seed);
    kinds.insert(
        3,
        EpisodeKind {
            name: "real",
            set: TraceSet::Real,
            scenes: Scenes::Setup,
        },
    );
    kinds
}

/// Fits a failure predictor for the `drl` policy of `controllers` on `traces` traces of every
/// fitting kind and calibrates its threshold on as many more, from `seed`.
pub fn fit_for_policy(
    setup: &Setup,
    controllers: &Controllers,
    traces: usize,
    seed: u64,
    duration_s: f64,
    alpha: f64,
    counted: Vec<FailureKind>,
) -> Result<FailureModel, FailureError> {
    let controllers = controllers.clone().without_failure_predictors();
    let plan = RolloutPlan {
        traces: 0..2 * traces,
        seed,
        duration_s,
        params: setup.params.failure,
        counted,
    };
    let kinds = fitting_kinds(seed);
    let mut per_kind = Vec::new();
    for kind in &kinds {
        let played = rollouts(setup, &controllers, kind, &plan)?;
        tracing::info!("{}: {}", kind.name, event_counts(&played));
        per_kind.push(played);
    }
    let events: serde_json::Map<String, serde_json::Value> = kinds
        .iter()
        .zip(&per_kind)
        .map(|(kind, rollouts)| (kind.name.to_owned(), event_counts(rollouts)))
        .collect();
    let fitted: Vec<&Rollout> = per_kind.iter().flat_map(|r| &r[..traces]).collect();
    let calibrating: Vec<&Rollout> = per_kind.iter().flat_map(|r| &r[traces..]).collect();
    let calibration = serde_json::json!({
        "kinds": kinds.iter().map(|k| k.name).collect::<Vec<_>>(),
        "traces_per_kind": { "fitted": traces, "calibrated": traces },
        "seed": seed,
        "duration_s": duration_s,
        "events": events,
    });
    fit(&fitted, &calibrating, &plan, setup.period(), alpha, calibration)
}

/// How many of `rollouts` had an event, and the share of their ticks with each kind.
pub fn event_counts(rollouts: &[Rollout]) -> serde_json::Value {
    let ticks: usize = rollouts.iter().map(|r| r.events.len()).sum();
    let share = |kind: FailureKind| {
        let n: usize = rollouts
            .iter()
            .map(|r| r.events.iter().filter(|e| **e == Some(kind)).count())
            .sum();
        n as f64 / ticks.max(1) as f64
    };
    serde_json::json!({
        "episodes": rollouts.len(),
        "with_an_event": rollouts.iter().filter(|r| r.failed()).count(),
        "tick_share": {
            "near-obstacle": share(FailureKind::NearObstacle),
            "shield-correction": share(FailureKind::ShieldCorrection),
            "worse-than-mpc": share(FailureKind::WorseThanMpc),
        },
    })
}

/// A family's events by their names, `near-obstacle+shield-correction`.
pub fn family_name(family: &[FailureKind]) -> String {
    family
        .iter()
        .map(|k| match k {
            FailureKind::NearObstacle => "near-obstacle",
            FailureKind::ShieldCorrection => "shield-correction",
            FailureKind::WorseThanMpc => "worse-than-mpc",
        })
        .collect::<Vec<_>>()
        .join("+")
}
