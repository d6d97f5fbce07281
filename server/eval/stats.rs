//! The arithmetic of a report: mean and standard deviation over episodes, the change relative
//! to set1 (as the paper's Table 3 discusses it), and a mergeable histogram of compute time per
//! tick, so that shards run apart add up to the same figures as one run.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Mean and sample standard deviation (n − 1 in the denominator; 0 for a single value) of a
/// list of per-episode figures, e.g. J_n (39).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanStd {
    pub mean: f64,
    pub std: f64,
}

impl MeanStd {
    /// `None` for an empty list.
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() {
            return None;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = if values.len() > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        Some(Self { mean, std })
    }
}

/// The change of a mean cost relative to a base, as a fraction: −2.70 against −1.91 is +0.41,
/// "a 41 % increase of the average magnitude" in the paper's words for set3 against set1.
/// `None` when the base is zero.
pub fn relative_change(value: f64, base: f64) -> Option<f64> {
    (base != 0.0).then(|| value / base - 1.0)
}

/// Buckets per decade of the compute-time histogram: each spans a factor 10^(1/20) ≈ 1.12, so a
/// quantile read from it is at most 12 % above the true one.
const BUCKETS_PER_DECADE: f64 = 20.0;

/// Compute time per tick (µs), counted in logarithmic buckets; exact count, sum and maximum.
/// Histograms of disjoint episode sets merge by adding counts.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LatencyHistogram {
    pub count: u64,
    pub sum_us: f64,
    pub max_us: f64,
    /// Bucket index → ticks; bucket b holds times in [10^(b/20), 10^((b+1)/20)) µs.
    pub buckets: BTreeMap<i32, u64>,
}

impl LatencyHistogram {
    pub fn record(&mut self, us: f64) {
        if !us.is_finite() || us < 0.0 {
            return;
        }
        self.count += 1;
        self.sum_us += us;
        self.max_us = self.max_us.max(us);
        let bucket = (us.max(1e-3).log10() * BUCKETS_PER_DECADE).floor() as i32;
        *self.buckets.entry(bucket).or_default() += 1;
    }

    pub fn merge(&mut self, other: &LatencyHistogram) {
        self.count += other.count;
        self.sum_us += other.sum_us;
        self.max_us = self.max_us.max(other.max_us);
        for (bucket, n) in &other.buckets {
            *self.buckets.entry(*bucket).or_default() += n;
        }
    }

    pub fn mean_us(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum_us / self.count as f64
        }
    }

    /// The upper edge of the bucket holding the `p`-quantile (nearest rank), capped at the
    /// maximum: an upper bound within one bucket width.
    pub fn quantile_us(&self, p: f64) -> f64 {
        let rank = ((p * self.count as f64).ceil() as u64).clamp(1, self.count.max(1));
        let mut seen = 0;
        for (bucket, n) in &self.buckets {
            seen += n;
            if seen >= rank {
                return 10f64.powf(f64::from(bucket + 1) / BUCKETS_PER_DECADE).min(self.max_us);
            }
        }
        self.max_us
    }

    /// The summary a report prints.
    pub fn figures(&self) -> ComputeFigures {
        ComputeFigures {
            ticks: self.count,
            mean_us: self.mean_us(),
            p99_us: self.quantile_us(0.99),
            max_us: self.max_us,
        }
    }
}

/// Compute time per tick of one controller over many episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComputeFigures {
    pub ticks: u64,
    pub mean_us: f64,
    /// Upper bound of the 99th percentile, within 12 % (see [`LatencyHistogram::quantile_us`]).
    pub p99_us: f64,
    pub max_us: f64,
}
