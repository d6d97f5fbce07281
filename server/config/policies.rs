//! Where the DRL controllers' learnt policies come from: the ones shipped under `urdf/` for each
//! profile, or a directory of the user's (`--policy`, `--scene-policy`), each checked to be
//! trained for the profile it drives.

use std::path::{Path, PathBuf};

use super::embedded;
use crate::control::naf::{POLICY_CONFIG_FILE, POLICY_WEIGHTS_FILE, Policy, PolicyError};
use crate::control::registry::ProfilePolicies;
use crate::control::{Policies, Profile};

/// Where the DRL controllers' policies come from: a directory each, or the shipped ones.
#[derive(Debug, Clone, Default)]
pub struct PolicyDirs {
    /// `drl`'s (`--policy`).
    pub paper: Option<PathBuf>,
    /// `drl-scene`'s (`--scene-policy`).
    pub scene: Option<PathBuf>,
}

impl PolicyDirs {
    /// The shipped policies of both profiles, with the ones named here in place of those of
    /// `profile` (each checked to be trained for it), or with `profile` `None` of the profile
    /// each was trained for. One without an out-of-distribution monitor (made before issue 21)
    /// loads, and says what that means.
    ///
    /// Each is checked to be deployable on joints of speed limits `velocity` (rad/s; see
    /// [`Policy::check_deployable`]).
    pub fn load(&self, profile: Option<Profile>, velocity: &[f64]) -> Result<ProfilePolicies, PolicyError> {
        let mut policies = ProfilePolicies {
            paper: shipped_policies(Profile::Paper)?,
            teleop: shipped_policies(Profile::Teleop)?,
        };
        for (dir, flag, hybrid) in [
            (
                &self.paper,
                "--policy",
                ", and `hybrid` over it runs the MPC throughout",
            ),
            (&self.scene, "--scene-policy", ""),
        ] {
            let Some(dir) = dir else { continue };
            let policy = load_policy(Some(dir))?;
            let origin = dir.display().to_string();
            policy.check_deployable(velocity, &origin)?;
            let slot = match profile {
                Some(profile) => {
                    policy.check_profile(profile, &origin)?;
                    profile
                }
                None => policy.config().profile,
            };
            if policy.monitor().is_none() {
                tracing::warn!(
                    "{flag} {origin} has no out-of-distribution monitor (made before issue 21): it shows no score{hybrid}; \
                     `shared-control calibrate --policy DIR` adds one"
                );
            }
            if flag == "--policy" && policy.failure().is_none() {
                tracing::warn!(
                    "{flag} {origin} has no failure predictor (made before issue 42): `hybrid` over it hands over on its \
                     out-of-distribution score; `shared-control calibrate --failure --policy DIR` fits one"
                );
            }
            let target = match slot {
                Profile::Paper => &mut policies.paper,
                Profile::Teleop => &mut policies.teleop,
            };
            if flag == "--policy" {
                target.paper = policy;
            } else {
                target.scene = policy;
            }
        }
        Ok(policies)
    }
}

/// The shipped `drl` and `drl-scene` policies of `profile`.
pub fn shipped_policies(profile: Profile) -> Result<Policies, PolicyError> {
    let embedded = |config: &[u8], weights: &[u8], origin: &str| Policy::from_bytes(config, weights, origin);
    Ok(match profile {
        Profile::Paper => Policies {
            paper: embedded(
                embedded::POLICY_CONFIG,
                embedded::POLICY_WEIGHTS,
                "urdf/naf-policy (embedded)",
            )?,
            scene: embedded(
                embedded::SCENE_POLICY_CONFIG,
                embedded::SCENE_POLICY_WEIGHTS,
                "urdf/naf-policy-scene (embedded)",
            )?,
        },
        Profile::Teleop => Policies {
            paper: embedded(
                embedded::TELEOP_POLICY_CONFIG,
                embedded::TELEOP_POLICY_WEIGHTS,
                "urdf/naf-policy-teleop (embedded)",
            )?,
            scene: embedded(
                embedded::TELEOP_SCENE_POLICY_CONFIG,
                embedded::TELEOP_SCENE_POLICY_WEIGHTS,
                "urdf/naf-policy-scene-teleop (embedded)",
            )?,
        },
    })
}

/// The shipped NAF policy, or the one in `dir` (its `policy.json` and `policy.safetensors`).
pub fn load_policy(dir: Option<&Path>) -> Result<Policy, PolicyError> {
    let Some(dir) = dir else {
        return Policy::from_bytes(
            embedded::POLICY_CONFIG,
            embedded::POLICY_WEIGHTS,
            "urdf/naf-policy (embedded)",
        );
    };
    let policy = read_policy(dir)?;
    policy.check_arm_features(&dir.display().to_string())?;
    Ok(policy)
}

/// The shipped scene-aware policy, or the one in `dir`.
pub fn load_scene_policy(dir: Option<&Path>) -> Result<Policy, PolicyError> {
    match dir {
        None => Policy::from_bytes(
            embedded::SCENE_POLICY_CONFIG,
            embedded::SCENE_POLICY_WEIGHTS,
            "urdf/naf-policy-scene (embedded)",
        ),
        Some(dir) => load_policy(Some(dir)),
    }
}

/// The policy files in `dir`, as they are.
fn read_policy(dir: &Path) -> Result<Policy, PolicyError> {
    let file = |name: &str| {
        let path = dir.join(name);
        std::fs::read(&path).map_err(|source| PolicyError::Io {
            path: path.display().to_string(),
            source,
        })
    };
    Policy::from_bytes(
        &file(POLICY_CONFIG_FILE)?,
        &file(POLICY_WEIGHTS_FILE)?,
        &dir.display().to_string(),
    )
}
