//! Calibrating a policy's out-of-distribution monitor ([`crate::control::naf::monitor`],
//! issue 21). The policy plays episodes like its training ones, without exploration noise: the
//! same kind of scene (the setup's for a `paper` policy, the varied ones for a `scene` policy)
//! and references of the training distribution, from another seed, so that none is an episode
//! it learnt from. The states it meets are its training distribution as deployed. The even
//! episodes are fitted; the odd ones, held out, set the threshold.

use crate::config::Setup;
use crate::control::naf::Policy;
use crate::control::naf::features::FeatureLayout;
use crate::control::naf::monitor::{MonitorError, OodMonitor};
use crate::control::naf::trainer::Environment;

use super::arm::{ArmEnvironment, TrainingScenes};

/// Salt of the calibration episodes' seed: never the training run's streams.
const CALIBRATION_SALT: u64 = 0x6f6f_645f_6361_6c69;

/// `policy` with a monitor calibrated on `setup.params.ood.episodes` episodes from `seed`.
pub fn calibrate(setup: &Setup, policy: Policy, seed: u64) -> Result<Policy, MonitorError> {
    // The episodes of the profile the policy was trained for (an operator's residual policy
    // plays over the tracker).
    let setup = &setup.with_profile(policy.config().profile);
    let params = setup.params.ood;
    let layout = policy.config().features;
    let scenes = match layout {
        FeatureLayout::Paper => TrainingScenes::Setup,
        FeatureLayout::Scene | FeatureLayout::Links => TrainingScenes::Varied,
    };
    let mut env = ArmEnvironment::with_scenes(setup.clone(), seed ^ CALIBRATION_SALT, scenes).with_features(layout);
    let mut actor = policy.clone();
    let mut action = vec![0.0; policy.config().action_limit.len()];
    let (mut fit, mut held_out) = (Vec::new(), Vec::new());
    for episode in 0..params.episodes {
        let played = env.episode(episode, &mut |features| {
            actor.act(features, &mut action);
            action.clone()
        });
        let states = if episode % 2 == 0 { &mut fit } else { &mut held_out };
        for transition in &played.transitions {
            states.push(policy.config().normalised(&transition.observation).collect());
        }
    }
    let calibration = serde_json::json!({
        "episodes": params.episodes,
        "scenes": format!("{scenes:?}").to_lowercase(),
        "seed": seed,
        "fitted_states": fit.len(),
        "held_out_states": held_out.len(),
    });
    let groups = policy.config().features.groups();
    let monitor = OodMonitor::fit(&fit, &held_out, &groups, &params, seed, calibration)?;
    Ok(policy.with_monitor(Some(monitor)))
}
