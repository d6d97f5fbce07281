//! The console's live loop (`[live]` in params.toml): the rate its sessions tick at, checked
//! against the paper's period τs and the fastest a UR controller takes commands.

use serde::Deserialize;

use super::MIN_PERIOD_S;
use crate::checks::{OutOfRange, within};

/// The console's live loop (`[live]`): the rate its sessions tick at. Each tick reads the
/// reference and commands every arm; rewards and figures are still scored every τs, a learned
/// policy still acts every τs (the period it was trained at), and the MPC still predicts in
/// steps of τs (38c) while it plans again every tick. Offline (`run`, `eval`, training) the
/// loop ticks at τs, as in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LiveParams {
    /// Ticks per second (Hz), at most: 500 is a UR e-Series' RTDE rate; on a real arm the loop
    /// ticks no faster than its controller sends its state (a CB3: 125 Hz).
    pub rate_hz: f64,
}

impl Default for LiveParams {
    fn default() -> Self {
        Self { rate_hz: 500.0 }
    }
}

impl LiveParams {
    /// From 1/τs (the paper's loop) to 500 Hz (the fastest a UR controller takes commands).
    pub fn validate(&self, period: f64) -> Result<(), OutOfRange> {
        within("live.rate_hz", self.rate_hz, (1.0 / period)..=(1.0 / MIN_PERIOD_S))
    }
}
