//! How well a score separates two kinds of states: the area under the ROC curve and the curve
//! itself (issue 21: the out-of-distribution monitor, out-of-distribution states positive).

use serde::Serialize;

/// One point of a ROC curve: above `threshold`, the share of negatives (false positive rate)
/// and of positives (true positive rate).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RocPoint {
    pub threshold: f64,
    pub false_positive_rate: f64,
    pub true_positive_rate: f64,
}

/// The AUROC: the probability that a random positive scores above a random negative, ties
/// counting half (the Mann–Whitney U statistic over n₊·n₋). 0.5 with either side empty.
pub fn auroc(negatives: &[f64], positives: &[f64]) -> f64 {
    if negatives.is_empty() || positives.is_empty() {
        return 0.5;
    }
    let mut all: Vec<(f64, bool)> = negatives
        .iter()
        .map(|s| (*s, false))
        .chain(positives.iter().map(|s| (*s, true)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Ranks from 1, tied scores sharing their mean rank.
    let mut positive_ranks = 0.0;
    let mut i = 0;
    while i < all.len() {
        let mut j = i;
        while j < all.len() && all[j].0 == all[i].0 {
            j += 1;
        }
        let mean_rank = (i + 1 + j) as f64 / 2.0;
        positive_ranks += mean_rank * all[i..j].iter().filter(|(_, p)| *p).count() as f64;
        i = j;
    }
    let (n_pos, n_neg) = (positives.len() as f64, negatives.len() as f64);
    (positive_ranks - n_pos * (n_pos + 1.0) / 2.0) / (n_pos * n_neg)
}

/// The ROC curve at `points` thresholds spread over the scores' quantiles, from (1, 1) down.
pub fn roc_curve(negatives: &[f64], positives: &[f64], points: usize) -> Vec<RocPoint> {
    let mut scores: Vec<f64> = negatives.iter().chain(positives).copied().collect();
    scores.sort_by(f64::total_cmp);
    if scores.is_empty() {
        return Vec::new();
    }
    let above = |sorted: &[f64], t: f64| {
        let at_most = sorted.partition_point(|s| *s <= t);
        (sorted.len() - at_most) as f64 / sorted.len().max(1) as f64
    };
    let sorted = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v
    };
    let (neg, pos) = (sorted(negatives), sorted(positives));
    let points = points.max(2);
    let mut curve: Vec<RocPoint> = (0..points)
        .map(|k| {
            let index = (k * (scores.len() - 1)) / (points - 1);
            let threshold = scores[index];
            RocPoint {
                threshold,
                false_positive_rate: above(&neg, threshold),
                true_positive_rate: above(&pos, threshold),
            }
        })
        .collect();
    curve.insert(
        0,
        RocPoint {
            threshold: f64::NEG_INFINITY,
            false_positive_rate: 1.0,
            true_positive_rate: 1.0,
        },
    );
    curve
}

/// The rates at one threshold.
pub fn at_threshold(negatives: &[f64], positives: &[f64], threshold: f64) -> RocPoint {
    let share = |v: &[f64]| v.iter().filter(|s| **s > threshold).count() as f64 / v.len().max(1) as f64;
    RocPoint {
        threshold,
        false_positive_rate: share(negatives),
        true_positive_rate: share(positives),
    }
}
