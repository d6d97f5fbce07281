//! What counts as a learned policy failing (issue 42), read off its episode: the events a failure
//! predictor must see coming, the labels it is trained and judged on, and how long before each
//! event it fired (its lead time). One home for the definitions, so that training the predictor,
//! `bench failure` and the evaluation count the same things.
//!
//! Three kinds of event, at a tick of the policy's episode:
//! - **worse than the MPC**: over `compare_s` from the tick, the policy's cost (−Σ r, (26)) is above
//!   the MPC's by more than `cost_ratio` and its mean tracking error above the MPC's by more than
//!   `tracking_margin_m`, the MPC's being what it did from the policy's state at that tick (an MPC
//!   taking over there, branched off the policy's run by `eval/failure.rs`);
//! - **shield correction**: the safety shield changed a command by more than `correction_rad_s`
//!   (the policy asked for something unsafe enough to be corrected hard);
//! - **near an obstacle**: the arm's exact clearance d_O is below `clearance_m` (the safety
//!   margin; with the shield off, the step before a collision).
//!
//! A tick is *positive* when an event happens within `horizon_s` from it (0.5 s: the MPC needs a
//! few of its 50 ms steps to take over bumplessly). The conformal calibration
//! ([`crate::control::naf::conformal`]) sets a predictor's threshold on the episodes without any
//! of its events (the safety events), or on the ticks without one ahead (tracking worse than the
//! MPC; see [`crate::control::naf::failure::AlarmUnit`]).

use super::StepRecord;
pub use crate::control::naf::failure::{FEATURES, FailureKind, FailureModel, FailureParams};

/// What the predictor saw at tick `k` (the policy's own
/// [`crate::control::naf::failure::FailureFeatures`], kept in its watch;
/// `None` when the controller computed none).
pub fn features(steps: &[StepRecord], k: usize) -> Option<[f64; FEATURES]> {
    steps.get(k)?.watch?.failure_features
}

/// A controller's figures over a window of ticks: its cost −Σ r (26) and its mean tracking
/// error ‖p_e − p_d‖ (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowFigures {
    pub cost: f64,
    pub mean_error_m: f64,
}

impl WindowFigures {
    /// Over `steps`; `None` when there are none.
    pub fn of(steps: &[StepRecord]) -> Option<Self> {
        (!steps.is_empty()).then(|| Self {
            cost: -steps.iter().map(|s| s.reward.r).sum::<f64>(),
            mean_error_m: steps.iter().map(|s| (s.p_e - s.p_d).norm()).sum::<f64>() / steps.len() as f64,
        })
    }
}

/// Each tick's event, if any, of the policy's episode `policy`. `mpc[k]`, where given, is what
/// the MPC did over the horizon from the policy's state at tick k (its counterfactual: an MPC
/// taking over there); an empty `mpc` makes no tracking comparison.
pub fn events(
    policy: &[StepRecord],
    mpc: &[Option<WindowFigures>],
    params: &FailureParams,
    period: f64,
) -> Vec<Option<FailureKind>> {
    let window = ((params.compare_s / period).round() as usize).max(1);
    policy
        .iter()
        .enumerate()
        .map(|(k, s)| {
            if s.d_o < params.clearance_m {
                return Some(FailureKind::NearObstacle);
            }
            if s.intervention
                .is_some_and(|i| i.correction_max > params.correction_rad_s)
            {
                return Some(FailureKind::ShieldCorrection);
            }
            let mpc = (*mpc.get(k)?)?;
            let own = WindowFigures::of(&policy[k..(k + window).min(policy.len())])?;
            let worse = own.cost > (1.0 + params.cost_ratio) * mpc.cost
                && own.mean_error_m > mpc.mean_error_m + params.tracking_margin_m;
            worse.then_some(FailureKind::WorseThanMpc)
        })
        .collect()
}

/// Per tick: whether an event happens within `horizon_s` from it (itself included), ticks being
/// `period` seconds apart.
pub fn labels(events: &[Option<FailureKind>], period: f64, horizon_s: f64) -> Vec<bool> {
    let ahead = (horizon_s / period).round() as usize;
    let mut out = vec![false; events.len()];
    // From the end: the distance to the next event.
    let mut next: Option<usize> = None;
    for k in (0..events.len()).rev() {
        if events[k].is_some() {
            next = Some(k);
        }
        out[k] = next.is_some_and(|n| n - k <= ahead);
    }
    out
}

/// For each event's onset: how long before it (s) the score first passed `threshold` — counted
/// from the end of the event before (an alarm raised for that one does not count for this), at
/// most `lookback_s` back — or `None` when it did not pass it before the onset (a missed event;
/// an alarm at the onset tick itself has lead time 0).
pub fn lead_times(
    scores: &[f64],
    threshold: f64,
    events: &[Option<FailureKind>],
    period: f64,
    lookback_s: f64,
) -> Vec<Option<f64>> {
    let back = (lookback_s / period).round() as usize;
    let mut out = Vec::new();
    let mut quiet_from = 0;
    for (k, e) in events.iter().enumerate() {
        let begins = e.is_some() && (k == 0 || events[k - 1].is_none());
        if begins {
            let from = quiet_from.max(k.saturating_sub(back));
            let first = (from..=k).find(|&j| scores.get(j).is_some_and(|s| *s > threshold));
            out.push(first.map(|j| (k - j) as f64 * period));
        }
        if e.is_some() {
            quiet_from = k + 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::*;
    use crate::robot::JointVector;

    fn step(k: usize, error_m: f64, d_o: f64) -> StepRecord {
        let p_d = Point3::new(0.4, 0.1, 0.3);
        let mut s = StepRecord::at_rest(
            k as f64 * 0.05,
            JointVector::zeros(),
            p_d + nalgebra::Vector3::new(error_m, 0.0, 0.0),
            p_d,
        );
        s.d_o = d_o;
        s
    }

    #[test]
    fn events_are_near_obstacles_hard_corrections_and_worse_tracking_than_the_mpc() {
        let cost = |mut s: StepRecord, r: f64| {
            s.reward.r = r;
            s
        };
        // A comparison over one tick (0.05 s): each tick is judged on itself.
        let params = FailureParams {
            horizon_s: 0.05,
            compare_s: 0.05,
            ..FailureParams::default()
        };
        let policy = vec![
            cost(step(0, 0.01, 0.2), -1.0),
            cost(step(1, 0.05, 0.2), -3.0),
            cost(step(2, 0.01, 0.01), -1.0),
            cost(step(3, 0.05, 0.2), -1.1),
        ];
        let mpc: Vec<Option<WindowFigures>> = (0..4)
            .map(|k| WindowFigures::of(&[cost(step(k, 0.0, 0.2), -1.0)]))
            .collect();
        // Tick 1 costs 3× the MPC's and tracks 5 cm worse; tick 3 tracks worse but costs only
        // 10 % more: not an event.
        assert_eq!(
            events(&policy, &mpc, &params, 0.05),
            vec![
                None,
                Some(FailureKind::WorseThanMpc),
                Some(FailureKind::NearObstacle),
                None
            ]
        );
        // Without the MPC's episode, only what the policy's own episode shows.
        assert_eq!(
            events(&policy, &[], &params, 0.05),
            vec![None, None, Some(FailureKind::NearObstacle), None]
        );
        // A hard shield correction.
        let mut corrected = policy.clone();
        corrected[0].intervention = Some(crate::link::Intervention {
            correction_max: 0.5,
            ..Default::default()
        });
        assert_eq!(
            events(&corrected, &[], &params, 0.05)[0],
            Some(FailureKind::ShieldCorrection)
        );
    }

    #[test]
    fn a_bad_parameter_is_refused_by_name() {
        let bad = FailureParams {
            horizon_s: -1.0,
            ..FailureParams::default()
        };
        assert!(bad.validate().unwrap_err().to_string().contains("failure.horizon_s"));
    }

    #[test]
    fn a_tick_is_positive_when_an_event_comes_within_the_horizon() {
        let e = |on: &[usize], n: usize| {
            (0..n)
                .map(|k| on.contains(&k).then_some(FailureKind::NearObstacle))
                .collect::<Vec<_>>()
        };
        // 0.5 s at 50 ms: ten ticks ahead.
        let labels = labels(&e(&[15], 20), 0.05, 0.5);
        let positive: Vec<usize> = labels.iter().enumerate().filter(|(_, l)| **l).map(|(k, _)| k).collect();
        assert_eq!(positive, vec![5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]);
    }

    #[test]
    fn lead_time_counts_from_the_first_alarm_since_the_last_event() {
        let events: Vec<Option<FailureKind>> = (0..30)
            .map(|k| [10, 11, 25].contains(&k).then_some(FailureKind::ShieldCorrection))
            .collect();
        let mut scores = vec![0.0; 30];
        // Fires at 4 (6 ticks = 0.3 s before the first event) and stays high through it;
        // high again at 12–25: an alarm left over from the first event does not count for the
        // second, whose lead is from 12, the tick after the first ended.
        scores[4..=11].fill(2.0);
        scores[12..=25].fill(2.0);
        let lead = lead_times(&scores, 1.0, &events, 0.05, 1.0);
        assert_eq!(lead.len(), 2);
        assert!((lead[0].unwrap() - 0.30).abs() < 1e-9, "{lead:?}");
        assert!((lead[1].unwrap() - 0.65).abs() < 1e-9, "{lead:?}");
        // Never above the threshold: both missed.
        assert_eq!(lead_times(&vec![0.0; 30], 1.0, &events, 0.05, 1.0), vec![None, None]);
    }
}
