//! The one histogram of compute times (µs) the project keeps: per-tick controller times in an
//! evaluation, the shield's time per call, a link's time per state packet. Logarithmic buckets
//! bound its memory for a session of hours whatever the times are, histograms of disjoint runs
//! merge by adding counts (so shards add up to one run's figures), and a quantile read from it
//! is an upper bound within one bucket (2.3 %).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Buckets per decade: each spans a factor 10^(1/100) ≈ 1.023.
const BUCKETS_PER_DECADE: f64 = 100.0;

/// Times in µs, counted in logarithmic buckets; exact count, sum and maximum.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MicrosHistogram {
    count: u64,
    sum_us: f64,
    max_us: f64,
    /// Bucket index → times; bucket b holds times in [10^(b/100), 10^((b+1)/100)) µs.
    buckets: BTreeMap<i32, u64>,
}

impl MicrosHistogram {
    /// Counts one time; a negative or non-finite one is ignored.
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

    pub fn merge(&mut self, other: &MicrosHistogram) {
        self.count += other.count;
        self.sum_us += other.sum_us;
        self.max_us = self.max_us.max(other.max_us);
        for (bucket, n) in &other.buckets {
            *self.buckets.entry(*bucket).or_default() += n;
        }
    }

    pub fn count(&self) -> u64 {
        self.count
    }

    /// 0 with nothing counted.
    pub fn mean_us(&self) -> f64 {
        self.sum_us / self.count.max(1) as f64
    }

    pub fn max_us(&self) -> f64 {
        self.max_us
    }

    /// The upper edge of the bucket holding the `p`-quantile (nearest rank), capped at the
    /// maximum: an upper bound within one bucket width; 0 with nothing counted.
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
}
