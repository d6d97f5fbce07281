//! From per-episode rows to the report's figures: one [`GroupStats`] per (set, controller) —
//! the paper's Tables 2 and 3 and the safety, tracking and timing columns — and the two
//! [`Finding`]s the paper draws from them, checked against our numbers.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::Contender;
use super::stats::{ComputeFigures, MeanStd, compute_figures, relative_change};
use super::{EpisodeRow, Plan, latency_key};
use crate::control::ControllerKind;
use crate::episode::{AxisRmse, FreeSpaceError, FreeSpaceLag, Summary, TimingStats};
use crate::link::FilterFigures;
use crate::timing::MicrosHistogram;

/// The set every other set is compared with (Table 3).
pub const BASE_SET: &str = "set1";

/// Change of the mean cost relative to [`BASE_SET`] (fractions: +0.41 = 41 % more cost).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Change {
    #[serde(rename = "J_n")]
    pub j_n: f64,
    #[serde(rename = "J_hat_n")]
    pub j_hat_n: f64,
}

/// One controller on one set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GroupStats {
    pub set: String,
    pub controller: Contender,
    /// Episodes that ran to their end (the statistics are over these).
    pub episodes: usize,
    /// Episodes that failed (see the rows' `error`).
    pub failed: usize,
    #[serde(rename = "J_n")]
    pub j_n: Option<MeanStd>,
    #[serde(rename = "J_hat_n")]
    pub j_hat_n: Option<MeanStd>,
    /// Against the same controller on set1; absent for set1 itself or without set1.
    pub change_vs_set1: Option<Change>,
    /// Steps with d_O ≤ 0, over all episodes.
    pub collision_steps: usize,
    /// Episodes with at least one such step.
    pub colliding_episodes: usize,
    /// The smallest d_O of any episode (m).
    pub min_distance_m: Option<f64>,
    /// The mean over episodes of each episode's smallest d_O (m).
    pub mean_min_distance_m: Option<f64>,
    /// RMS tracking error over every step of every episode (m).
    pub tracking_rmse_m: Option<AxisRmse>,
    /// The tracking error where the reference is in free space (see
    /// [`crate::episode::FREE_SPACE_M`]).
    #[serde(default)]
    pub free_space_error_m: Option<FreeSpaceFigures>,
    /// How closely the arm followed the hand where that was safe (issue 37): the settled
    /// free-space lag and the time stalled.
    #[serde(default)]
    pub following: Option<FollowingFigures>,
    /// What the shield did, for a shielded contender.
    #[serde(default)]
    pub shield: Option<ShieldGroup>,
    /// Where a `hybrid` handed over to the MPC.
    #[serde(default)]
    pub hand_over: Option<HandOverGroup>,
    pub compute: ComputeFigures,
}

/// A group's tracking error over the steps whose reference is at least
/// [`crate::episode::FREE_SPACE_M`] from
/// every obstacle: the median over episodes of each episode's median, the worst episode's
/// median, and the largest error of any such step (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FreeSpaceFigures {
    pub steps: usize,
    pub median_m: f64,
    pub worst_episode_median_m: f64,
    pub max_m: f64,
}

impl FreeSpaceFigures {
    fn of(episodes: &[&FreeSpaceError]) -> Option<Self> {
        let mut medians: Vec<f64> = episodes.iter().map(|e| e.median_m).collect();
        medians.sort_by(f64::total_cmp);
        Some(Self {
            steps: episodes.iter().map(|e| e.steps).sum(),
            median_m: TimingStats::percentile(&medians, 0.5),
            worst_episode_median_m: *medians.last()?,
            max_m: episodes.iter().map(|e| e.max_m).fold(0.0, f64::max),
        })
    }
}

/// The operator's figures over a group's episodes (issue 37): each episode's settled free-space
/// lag ([`FreeSpaceLag`]) — the median over episodes of its median and of its 90th percentile,
/// and the worst episode's — and the time the arm stalled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FollowingFigures {
    /// Episodes whose reference settled in free space at all (the lag is over these).
    pub episodes: usize,
    pub steps: usize,
    pub lag_median_m: f64,
    pub worst_episode_lag_median_m: f64,
    pub lag_p90_m: f64,
    pub worst_episode_lag_p90_m: f64,
    /// Time stalled over every episode (s), and the largest share of one episode's duration.
    pub stalled_s: f64,
    pub worst_episode_stalled_share: f64,
}

impl FollowingFigures {
    fn of(summaries: &[&Summary]) -> Option<Self> {
        let lags: Vec<&FreeSpaceLag> = summaries.iter().filter_map(|s| s.free_space_lag_m.as_ref()).collect();
        if summaries.is_empty() {
            return None;
        }
        let sorted = |f: fn(&FreeSpaceLag) -> f64| {
            let mut v: Vec<f64> = lags.iter().map(|l| f(l)).collect();
            v.sort_by(f64::total_cmp);
            v
        };
        let (medians, p90s) = (sorted(|l| l.median_m), sorted(|l| l.p90_m));
        Some(Self {
            episodes: lags.len(),
            steps: lags.iter().map(|l| l.steps).sum(),
            lag_median_m: TimingStats::percentile(&medians, 0.5),
            worst_episode_lag_median_m: medians.last().copied().unwrap_or(0.0),
            lag_p90_m: TimingStats::percentile(&p90s, 0.5),
            worst_episode_lag_p90_m: p90s.last().copied().unwrap_or(0.0),
            stalled_s: summaries.iter().map(|s| s.stalled_s).sum(),
            worst_episode_stalled_share: summaries
                .iter()
                .map(|s| s.stalled_s / s.duration_s.max(1e-9))
                .fold(0.0, f64::max),
        })
    }
}

/// A `hybrid`'s hand-overs over a group's episodes (its summaries' `"hybrid"`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandOverGroup {
    /// Ticks the MPC commanded, of all ticks.
    pub handed_over_share: f64,
    /// Episodes in which the MPC commanded at all, and hand-overs either way.
    pub episodes_handed_over: usize,
    pub switches: usize,
}

impl HandOverGroup {
    /// `None` when no episode carries hybrid figures.
    fn of(summaries: &[&Summary]) -> Option<Self> {
        let counts: Vec<(usize, usize, usize)> = summaries
            .iter()
            .filter_map(|s| s.controller_report.hybrid)
            .map(|h| (h.ticks, h.mpc_ticks, h.switches))
            .collect();
        if counts.is_empty() {
            return None;
        }
        let ticks: usize = counts.iter().map(|c| c.0).sum();
        Some(Self {
            handed_over_share: counts.iter().map(|c| c.1).sum::<usize>() as f64 / ticks.max(1) as f64,
            episodes_handed_over: counts.iter().filter(|c| c.1 > 0).count(),
            switches: counts.iter().map(|c| c.2).sum(),
        })
    }
}

/// The shield's figures over a group's episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShieldGroup {
    /// Share of the control periods in which the shield changed a command.
    pub modified_tick_share: f64,
    /// Time the tool was held back (no motion towards the reference was safe), over all
    /// episodes and in the worst one (s).
    pub stalled_s: f64,
    pub worst_episode_stalled_s: f64,
    pub relaxed_substeps: usize,
    pub stopped_substeps: usize,
    /// The smallest h the shield saw at any sub-step of any episode (m).
    pub min_h_m: Option<f64>,
    /// Time per call (µs): the mean over every call, the worst episode's p99, the worst call.
    pub compute_mean_us: f64,
    pub compute_p99_us: f64,
    pub compute_max_us: f64,
}

impl ShieldGroup {
    /// `None` when no episode carries shield figures.
    fn of(summaries: &[&Summary]) -> Option<Self> {
        let figures: Vec<(usize, &FilterFigures)> = summaries
            .iter()
            .filter_map(|s| Some((s.steps, s.link_report.shield.as_ref()?)))
            .collect();
        if figures.is_empty() {
            return None;
        }
        let ticks: usize = figures.iter().map(|(steps, _)| steps).sum();
        let calls: usize = figures.iter().map(|(_, f)| f.calls).sum();
        Some(Self {
            modified_tick_share: figures.iter().map(|(_, f)| f.modified_ticks).sum::<usize>() as f64
                / ticks.max(1) as f64,
            stalled_s: figures.iter().map(|(_, f)| f.stalled_s).sum(),
            worst_episode_stalled_s: figures.iter().map(|(_, f)| f.stalled_s).fold(0.0, f64::max),
            relaxed_substeps: figures.iter().map(|(_, f)| f.relaxed_substeps).sum(),
            stopped_substeps: figures.iter().map(|(_, f)| f.stopped_substeps).sum(),
            min_h_m: figures.iter().filter_map(|(_, f)| f.min_h_m).reduce(f64::min),
            compute_mean_us: figures
                .iter()
                .map(|(_, f)| f.compute_mean_us * f.calls as f64)
                .sum::<f64>()
                / calls.max(1) as f64,
            compute_p99_us: figures.iter().map(|(_, f)| f.compute_p99_us).fold(0.0, f64::max),
            compute_max_us: figures.iter().map(|(_, f)| f.compute_max_us).fold(0.0, f64::max),
        })
    }
}

/// The groups of `plan` over `rows`, sets in plan order, controllers in plan order within each.
pub fn groups(plan: &Plan, rows: &[EpisodeRow], latency: &BTreeMap<String, MicrosHistogram>) -> Vec<GroupStats> {
    let mut out: Vec<GroupStats> = Vec::new();
    for set in plan.source.sets() {
        for &controller in &plan.controllers {
            let mine: Vec<&EpisodeRow> = rows
                .iter()
                .filter(|r| r.set == set && r.controller == controller)
                .collect();
            let done: Vec<_> = mine.iter().filter_map(|r| r.summary.as_ref()).collect();
            let j_n: Vec<f64> = done.iter().map(|s| s.returns.j_n).collect();
            let j_hat_n: Vec<f64> = done.iter().map(|s| s.returns.j_hat_n).collect();
            let minima: Vec<f64> = done.iter().filter_map(|s| s.min_distance_m).collect();
            let steps: usize = done.iter().map(|s| s.steps).sum();
            let pooled = |axis: fn(&AxisRmse) -> f64| {
                (done
                    .iter()
                    .map(|s| axis(&s.tracking_rmse_m).powi(2) * s.steps as f64)
                    .sum::<f64>()
                    / steps as f64)
                    .sqrt()
            };
            out.push(GroupStats {
                set: set.clone(),
                controller,
                episodes: done.len(),
                failed: mine.len() - done.len(),
                j_n: MeanStd::of(&j_n),
                j_hat_n: MeanStd::of(&j_hat_n),
                change_vs_set1: None,
                collision_steps: done.iter().map(|s| s.collisions).sum(),
                colliding_episodes: done.iter().filter(|s| s.collisions > 0).count(),
                min_distance_m: minima.iter().copied().reduce(f64::min),
                mean_min_distance_m: MeanStd::of(&minima).map(|m| m.mean),
                tracking_rmse_m: (steps > 0).then(|| AxisRmse {
                    x: pooled(|e| e.x),
                    y: pooled(|e| e.y),
                    z: pooled(|e| e.z),
                    norm: pooled(|e| e.norm),
                }),
                free_space_error_m: FreeSpaceFigures::of(
                    &done
                        .iter()
                        .filter_map(|s| s.free_space_error_m.as_ref())
                        .collect::<Vec<_>>(),
                ),
                following: FollowingFigures::of(&done),
                shield: ShieldGroup::of(&done),
                hand_over: HandOverGroup::of(&done),
                compute: latency
                    .get(&latency_key(controller, &set))
                    .map(compute_figures)
                    .unwrap_or_else(|| compute_figures(&MicrosHistogram::default())),
            });
        }
    }
    let bases: Vec<GroupStats> = out.iter().filter(|g| g.set == BASE_SET).cloned().collect();
    for group in out.iter_mut().filter(|g| g.set != BASE_SET) {
        let base = bases.iter().find(|b| b.controller == group.controller);
        group.change_vs_set1 = base.and_then(|b| {
            Some(Change {
                j_n: relative_change(group.j_n?.mean, b.j_n?.mean)?,
                j_hat_n: relative_change(group.j_hat_n?.mean, b.j_hat_n?.mean)?,
            })
        });
    }
    out
}

/// Compute time per tick of each controller over all its sets.
pub fn compute_by_controller(
    plan: &Plan,
    latency: &BTreeMap<String, MicrosHistogram>,
) -> Vec<(Contender, ComputeFigures)> {
    plan.controllers
        .iter()
        .map(|&controller| {
            let mut all = MicrosHistogram::default();
            for set in plan.source.sets() {
                if let Some(h) = latency.get(&latency_key(controller, &set)) {
                    all.merge(h);
                }
            }
            (controller, compute_figures(&all))
        })
        .collect()
}

/// Growth of |J_n| from set1 to set3 above which a controller counts as degraded.
pub const DEGRADATION_THRESHOLD: f64 = 0.10;

/// One of the paper's conclusions, and whether our numbers bear it out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    pub claim: String,
    /// What the paper measured.
    pub paper: String,
    /// What we measured; or why the plan cannot say.
    pub ours: String,
    /// `None` when the plan lacks the controllers or sets the claim needs.
    pub reproduced: Option<bool>,
}

/// The paper's two findings: DRL beats MPC in-distribution (Table 2, Set 1 of Table 3), and DRL
/// degrades out of distribution (set3) while MPC does not (Table 3).
pub fn findings(groups: &[GroupStats]) -> Vec<Finding> {
    let find = |set: &str, controller: Contender| {
        groups
            .iter()
            .find(|g| g.set == set && g.controller == controller && g.episodes > 0)
    };
    let mut out = Vec::new();

    let claim = "DRL achieves a better (higher) J_n and Ĵ_n than MPC in-distribution (set1)".to_owned();
    let paper = "25 real-arm runs: J_n −1.70·10⁴ (DRL) vs −1.84·10⁴ (MPC), Ĵ_n −2.24 vs −2.48·10⁴".to_owned();
    out.push(match (find(BASE_SET, Contender::raw(ControllerKind::Drl)), find(BASE_SET, Contender::raw(ControllerKind::Mpc))) {
        (Some(drl), Some(mpc)) => {
            let (d, m) = (drl.j_n.map_or(f64::NAN, |v| v.mean), mpc.j_n.map_or(f64::NAN, |v| v.mean));
            let (dh, mh) = (
                drl.j_hat_n.map_or(f64::NAN, |v| v.mean),
                mpc.j_hat_n.map_or(f64::NAN, |v| v.mean),
            );
            Finding {
                claim,
                paper,
                ours: format!(
                    "{} set1 traces: J_n {:.3}·10⁴ (DRL) vs {:.3}·10⁴ (MPC), DRL's |J_n| {:+.1} % against MPC's; Ĵ_n {:.3} vs {:.3}·10⁴, {:+.1} %",
                    drl.episodes,
                    d / 1e4,
                    m / 1e4,
                    (d / m - 1.0) * 100.0,
                    dh / 1e4,
                    mh / 1e4,
                    (dh / mh - 1.0) * 100.0,
                ),
                reproduced: Some(d > m && dh > mh),
            }
        }
        _ => Finding {
            claim,
            paper,
            ours: "not evaluated: needs drl and mpc on set1".to_owned(),
            reproduced: None,
        },
    });

    let claim = format!(
        "DRL degrades out of distribution (set3, higher z) while MPC does not: |J_n| grows by more than {:.0} % from set1 to set3 for DRL, by at most that for MPC",
        DEGRADATION_THRESHOLD * 100.0
    );
    let paper = "|J_n| +41 % (DRL) and −19 % (MPC) from Set 1 to Set 3; |Ĵ_n| +67 % and −22 %".to_owned();
    out.push(match (find("set3", Contender::raw(ControllerKind::Drl)), find("set3", Contender::raw(ControllerKind::Mpc))) {
        (Some(drl), Some(mpc)) => match (drl.change_vs_set1, mpc.change_vs_set1) {
            (Some(d), Some(m)) => Finding {
                claim,
                paper,
                ours: format!(
                    "|J_n| {:+.0} % (DRL) and {:+.0} % (MPC); |Ĵ_n| {:+.0} % and {:+.0} %; on set3 J_n {:.3}·10⁴ (DRL) vs {:.3}·10⁴ (MPC)",
                    d.j_n * 100.0,
                    m.j_n * 100.0,
                    d.j_hat_n * 100.0,
                    m.j_hat_n * 100.0,
                    drl.j_n.map_or(f64::NAN, |v| v.mean) / 1e4,
                    mpc.j_n.map_or(f64::NAN, |v| v.mean) / 1e4,
                ),
                reproduced: Some(d.j_n > DEGRADATION_THRESHOLD && m.j_n <= DEGRADATION_THRESHOLD),
            },
            _ => Finding {
                claim,
                paper,
                ours: "not evaluated: needs drl and mpc on set1 as well".to_owned(),
                reproduced: None,
            },
        },
        _ => Finding {
            claim,
            paper,
            ours: "not evaluated: needs drl and mpc on set3".to_owned(),
            reproduced: None,
        },
    });
    out
}

/// A `hybrid`'s J_n (39) against the better of `drl` and `mpc` (with the same shield) on the
/// same traces of a set: what issue 42 asks of it (within 2 % per set and per episode).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AgainstBest {
    /// Traces all three ran to their end on.
    pub episodes: usize,
    /// The hybrid's mean cost −J_n over the better of the other two's mean costs (1: as good).
    pub cost_ratio: f64,
    /// Episodes whose cost is within 2 % of the better of the two on that trace.
    pub within_2_percent: usize,
    /// Episodes the MPC did better than `drl` on.
    pub mpc_better: usize,
}

/// Per set, the hybrid contender `hybrid` against the better of `drl` and `mpc` with its shield
/// setting; `None` without both of them on any trace.
pub fn against_best(episodes: &[EpisodeRow], set: &str, hybrid: Contender) -> Option<AgainstBest> {
    let cost = |kind: ControllerKind, index: usize| {
        episodes
            .iter()
            .find(|e| {
                e.set == set
                    && e.trace_index == index
                    && e.controller
                        == Contender {
                            controller: kind,
                            shielded: hybrid.shielded,
                        }
            })
            .and_then(|e| Some(-e.summary.as_ref()?.returns.j_n))
    };
    let triples: Vec<(f64, f64, f64)> = episodes
        .iter()
        .filter(|e| e.set == set && e.controller == hybrid)
        .filter_map(|e| {
            let index = e.trace_index;
            Some((
                -e.summary.as_ref()?.returns.j_n,
                cost(ControllerKind::Drl, index)?,
                cost(ControllerKind::Mpc, index)?,
            ))
        })
        .collect();
    if triples.is_empty() {
        return None;
    }
    let mean = |pick: fn(&(f64, f64, f64)) -> f64| triples.iter().map(pick).sum::<f64>() / triples.len() as f64;
    let better = mean(|t| t.1).min(mean(|t| t.2));
    Some(AgainstBest {
        episodes: triples.len(),
        cost_ratio: mean(|t| t.0) / better.max(1e-12),
        within_2_percent: triples.iter().filter(|t| t.0 <= 1.02 * t.1.min(t.2)).count(),
        mpc_better: triples.iter().filter(|t| t.2 < t.1).count(),
    })
}
