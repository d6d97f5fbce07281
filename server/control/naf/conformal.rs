//! Conformal calibration of an alarm threshold (issue 42): the threshold that a score passes on at
//! most a share α of the episodes in which nothing went wrong, with the finite-sample guarantee of
//! split conformal prediction (Vovk et al. 2005; as FIPER, NeurIPS 2025, and FAIL-Detect, RSS 2025,
//! calibrate failure detectors for robot policies).
//!
//! An episode's *score* is the largest value its detector reached (the detector alarms at the first
//! tick above the threshold, so an episode raises a false alarm exactly when its largest score
//! passes it). Given n calibration episodes that succeeded, exchangeable with a new successful
//! one, the threshold is their k-th smallest score with k = ⌈(n + 1)(1 − α)⌉. Then
//!
//!   P(new episode's score > threshold) ≤ α,
//!
//! whatever the scores' distribution (and ≥ α − 1/(n + 1) when there are no ties). With
//! k > n there is no such threshold: too few episodes for that α, and [`threshold`] says so
//! rather than return one without the guarantee.

/// Why no threshold can be given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    #[error("α = {0} is not in (0, 1)")]
    Alpha(f64),
    #[error("calibration episode {0}'s score is not a number")]
    NotANumber(usize),
    #[error(
        "{episodes} calibration episodes cannot guarantee α = {alpha}: at least {needed} are needed (⌈(n + 1)(1 − α)⌉ ≤ n)"
    )]
    TooFew { episodes: usize, alpha: f64, needed: usize },
}

/// The calibrated threshold and what it rests on.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Calibration {
    /// Alarm when a score is above this.
    pub threshold: f64,
    /// The false-alarm rate guaranteed (at most), and the calibration episodes it rests on.
    pub alpha: f64,
    pub episodes: usize,
}

/// The rank (1-based, among n sorted scores) whose score is the threshold: ⌈(n + 1)(1 − α)⌉.
pub fn rank(episodes: usize, alpha: f64) -> usize {
    // The small slack keeps (n + 1)(1 − α) that is an integer in exact arithmetic (n = 19,
    // α = 0.05: 19) from rounding up through floating-point error.
    ((episodes as f64 + 1.0) * (1.0 - alpha) - 1e-9).ceil().max(1.0) as usize
}

/// The threshold for false-alarm rate `alpha` from the scores of successful calibration episodes
/// (each the largest score of its episode).
pub fn threshold(scores: &[f64], alpha: f64) -> Result<Calibration, CalibrationError> {
    if !(alpha > 0.0 && alpha < 1.0) {
        return Err(CalibrationError::Alpha(alpha));
    }
    if let Some(i) = scores.iter().position(|s| s.is_nan()) {
        return Err(CalibrationError::NotANumber(i));
    }
    let n = scores.len();
    let k = rank(n, alpha);
    if k > n {
        // The smallest n with ⌈(n + 1)(1 − α)⌉ ≤ n.
        let needed = (1..).find(|&m| rank(m, alpha) <= m).unwrap_or(usize::MAX);
        return Err(CalibrationError::TooFew {
            episodes: n,
            alpha,
            needed,
        });
    }
    let mut sorted = scores.to_vec();
    sorted.sort_by(f64::total_cmp);
    Ok(Calibration {
        threshold: sorted[k - 1],
        alpha,
        episodes: n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_rank_is_the_conformal_one() {
        assert_eq!(rank(19, 0.05), 19);
        assert_eq!(rank(99, 0.05), 95);
        assert_eq!(rank(100, 0.05), 96);
        assert_eq!(rank(9, 0.1), 9);
        assert_eq!(rank(10, 0.5), 6);
    }

    #[test]
    fn too_few_episodes_give_no_threshold_and_say_how_many_are_needed() {
        let e = threshold(&[1.0; 18], 0.05).unwrap_err();
        assert_eq!(
            e,
            CalibrationError::TooFew {
                episodes: 18,
                alpha: 0.05,
                needed: 19
            }
        );
        assert!(threshold(&[1.0; 19], 0.05).is_ok());
        assert_eq!(
            threshold(&[1.0, f64::NAN], 0.5).unwrap_err(),
            CalibrationError::NotANumber(1)
        );
        assert!(matches!(threshold(&[1.0], 0.0), Err(CalibrationError::Alpha(_))));
    }

    /// The guarantee, checked exactly: for continuous scores the new episode's rank among the
    /// n + 1 is uniform, so P(score > k-th of n) = (n + 1 − k)/(n + 1), which must be ≤ α and
    /// > α − 1/(n + 1).
    #[test]
    fn the_false_alarm_rate_is_exactly_bounded() {
        for n in [19, 20, 50, 99, 100, 437] {
            for alpha in [0.01, 0.05, 0.1, 0.2, 0.5] {
                let k = rank(n, alpha);
                if k > n {
                    continue;
                }
                let rate = (n + 1 - k) as f64 / (n + 1) as f64;
                assert!(rate <= alpha + 1e-12, "n {n} α {alpha}: {rate}");
                assert!(
                    rate > alpha - 1.0 / (n + 1) as f64 - 1e-12,
                    "n {n} α {alpha}: {rate} is needlessly low"
                );
            }
        }
    }

    /// And by simulation on a skewed score distribution: calibrate on n, count alarms on fresh
    /// successful episodes, over many repetitions.
    #[test]
    fn on_a_synthetic_score_distribution_the_realised_rate_is_within_the_bound() {
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        let (n, alpha, repetitions, fresh) = (59, 0.05, 2000, 50);
        let mut alarms = 0usize;
        for _ in 0..repetitions {
            // A log-normal-like score: the largest of an episode's ticks is skewed.
            let draw = |rng: &mut ChaCha8Rng| (rng.random::<f64>() * 2.0 - 1.0 + rng.random::<f64>()).exp();
            let scores: Vec<f64> = (0..n).map(|_| draw(&mut rng)).collect();
            let t = threshold(&scores, alpha).unwrap().threshold;
            alarms += (0..fresh).filter(|_| draw(&mut rng) > t).count();
        }
        let rate = alarms as f64 / (repetitions * fresh) as f64;
        // Exact expectation (n + 1 − k)/(n + 1) = 3/60 = 0.05; the standard error here ≈ 0.0007
        // (the threshold varies between repetitions too: a few of them).
        assert!((rate - 0.05).abs() < 0.004, "realised false-alarm rate {rate}");
    }
}
