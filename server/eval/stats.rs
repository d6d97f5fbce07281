//! The arithmetic of a report: mean and standard deviation over episodes, the change relative
//! to set1 (as the paper's Table 3 discusses it), and the figures of a compute-time histogram
//! ([`MicrosHistogram`], mergeable, so that shards run apart add up to the same figures as one
//! run).

use serde::{Deserialize, Serialize};

use crate::timing::MicrosHistogram;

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

/// Compute time per tick of one controller over many episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComputeFigures {
    pub ticks: u64,
    pub mean_us: f64,
    /// Upper bound of the 99th percentile, within one bucket (see [`MicrosHistogram::quantile_us`]).
    pub p99_us: f64,
    pub max_us: f64,
}

/// The summary a report prints of a histogram of per-tick compute times.
pub fn compute_figures(times: &MicrosHistogram) -> ComputeFigures {
    ComputeFigures {
        ticks: times.count(),
        mean_us: times.mean_us(),
        p99_us: times.quantile_us(0.99),
        max_us: times.max_us(),
    }
}
