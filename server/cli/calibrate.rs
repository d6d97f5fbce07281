//! `shared-control calibrate`: gives a policy its out-of-distribution monitor (issue 21), as
//! `train` does at its end, for a policy made before the monitor existed or to calibrate again
//! with other `[ood]` parameters; with `--failure`, its failure predictor instead (issue 42:
//! fitted on the policy's rollouts, its threshold calibrated conformally). The weights are left
//! as they are.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use shared_control::config::{PolicyDirs, load_policy};
use shared_control::control::naf::failure::FailureKind;
use shared_control::eval::failure;
use shared_control::train::{calibrate, files};

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct CalibrateArgs {
    /// The policy directory; its `policy.json` and `policy.safetensors` are rewritten with the
    /// monitor (or the failure predictor) added or replaced.
    #[arg(long, value_name = "DIR")]
    pub policy: PathBuf,
    /// Seed of the calibration episodes (salted: never a training run's episodes).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Fit the failure predictor rather than the out-of-distribution monitor.
    #[arg(long)]
    pub failure: bool,
    /// With `--failure`: traces per kind of episode to fit on, and as many more to calibrate on.
    #[arg(long, default_value_t = 40, requires = "failure")]
    pub traces: usize,
    /// With `--failure`: the false-alarm rate its threshold guarantees on successful episodes.
    #[arg(long, default_value_t = 0.05, requires = "failure")]
    pub alpha: f64,
    #[command(flatten)]
    pub setup: SetupArgs,
}

/// Length of each generated trace a failure predictor is fitted on (s).
const FAILURE_TRACE_S: f64 = 40.0;

pub fn run(args: &CalibrateArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let policy = load_policy(Some(&args.policy))?;
    let started = Instant::now();
    let origin = args.policy.display();
    if args.failure {
        let setup = setup.with_profile(policy.config().profile);
        let dirs = PolicyDirs {
            paper: Some(args.policy.clone()),
            scene: None,
        };
        let controllers = setup.controllers(&dirs)?;
        let counted = vec![
            FailureKind::NearObstacle,
            FailureKind::ShieldCorrection,
            FailureKind::WorseThanMpc,
        ];
        let model = failure::fit_for_policy(
            &setup,
            &controllers,
            args.traces,
            args.seed,
            FAILURE_TRACE_S,
            args.alpha,
            counted,
        )
        .with_context(|| format!("cannot fit the failure predictor of {origin}"))?;
        for p in &model.predictors {
            eprintln!(
                "{origin}: {} predicted above {:.4} (α = {} per {:?})",
                failure::family_name(&p.events),
                p.threshold,
                model.alpha,
                p.unit
            );
        }
        eprintln!(
            "{origin}: fitted and calibrated in {:.1} s: {}",
            started.elapsed().as_secs_f64(),
            model.calibration
        );
        files::write_policy(&args.policy, &policy.with_failure(Some(model)))?;
        return Ok(());
    }
    let calibrated = calibrate::calibrate(&setup, policy, args.seed)
        .with_context(|| format!("cannot calibrate the monitor of {origin}"))?;
    files::write_policy(&args.policy, &calibrated)?;
    if let Some(monitor) = calibrated.monitor() {
        let config = monitor.config();
        eprintln!(
            "{origin}: out of distribution above {:.3} (the {} quantile of held-out states; {}) in {:.1} s",
            config.threshold,
            config.quantile,
            config.calibration,
            started.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
