//! `shared-control calibrate`: gives a policy its out-of-distribution monitor (issue 21), as
//! `train` does at its end: for a policy made before the monitor existed, or to calibrate again
//! with other `[ood]` parameters. The weights are left as they are.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use shared_control::config::load_policy;
use shared_control::train::{calibrate, files};

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct CalibrateArgs {
    /// The policy directory; its `policy.json` and `policy.safetensors` are rewritten with the
    /// monitor added (or replaced).
    #[arg(long, value_name = "DIR")]
    pub policy: PathBuf,
    /// Seed of the calibration episodes (salted: never a training run's episodes).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[command(flatten)]
    pub setup: SetupArgs,
}

pub fn run(args: &CalibrateArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let policy = load_policy(Some(&args.policy))?;
    let started = Instant::now();
    let calibrated = calibrate::calibrate(&setup, policy, args.seed)
        .with_context(|| format!("cannot calibrate the monitor of {}", args.policy.display()))?;
    files::write_policy(&args.policy, &calibrated)?;
    if let Some(monitor) = calibrated.monitor() {
        let config = monitor.config();
        eprintln!(
            "{}: out of distribution above {:.3} (the {} quantile of held-out states; {}) in {:.1} s",
            args.policy.display(),
            config.threshold,
            config.quantile,
            config.calibration,
            started.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
