//! The files that configure a run, and the [`Setup`] they make: the robot (`urdf/ur5.urdf`),
//! its sphere covers (`urdf/ur5-spheres-*.toml`), the scene (`urdf/scene.toml`) and the
//! parameters (`urdf/params.toml`: Table 1 of the paper, the servo model, controller gains).
//! The defaults are embedded in the binary, so it runs from anywhere; any of them can be
//! replaced by a file.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use crate::checks::{OutOfRange, count, within};
use crate::control::naf::{POLICY_CONFIG_FILE, POLICY_WEIGHTS_FILE, Policy, PolicyError};
use crate::control::{Controllers, DirectParams, MpcParams, Plant, Policies, RewardParams};
use crate::link::ArmSetup;
use crate::reference::guard::TargetParams;
use crate::robot::{Arm, ArmError, CoverError, JointVector, SphereCover};
use crate::scene::{Clearance, ObstacleModel, Scene, SceneError};
use crate::shield::{Shield, ShieldCover, ShieldParams};
use crate::sim::ServoParams;

/// The default files, as shipped under `urdf/`.
pub mod embedded {
    /// The UR5 (CB3) description.
    pub const URDF: &str = include_str!("../urdf/ur5.urdf");
    /// The paper's scene: table top at z = 0 and one box.
    pub const SCENE: &str = include_str!("../urdf/scene.toml");
    /// Table 1, the servo model and the controllers' parameters.
    pub const PARAMS: &str = include_str!("../urdf/params.toml");
    /// The paper's 7-sphere cover.
    pub const COVER_PAPER: &str = include_str!("../urdf/ur5-spheres-paper.toml");
    /// A finer 23-sphere cover.
    pub const COVER_FINE: &str = include_str!("../urdf/ur5-spheres-fine.toml");
    /// The shipped NAF policy: its description and weights (made by the command in its
    /// `provenance`).
    pub const POLICY_CONFIG: &[u8] = include_bytes!("../urdf/naf-policy/policy.json");
    pub const POLICY_WEIGHTS: &[u8] = include_bytes!("../urdf/naf-policy/policy.safetensors");
    /// The shipped policy's learning curve (`learning_curve.csv` of its training run).
    pub const LEARNING_CURVE: &str = include_str!("../urdf/naf-policy/learning_curve.csv");
    /// The shipped scene-aware policy (`drl-scene`, issue 20): trained on random and moving
    /// scenes with the `scene` features.
    pub const SCENE_POLICY_CONFIG: &[u8] = include_bytes!("../urdf/naf-policy-scene/policy.json");
    pub const SCENE_POLICY_WEIGHTS: &[u8] = include_bytes!("../urdf/naf-policy-scene/policy.safetensors");
    /// Its learning curve.
    pub const SCENE_LEARNING_CURVE: &str = include_str!("../urdf/naf-policy-scene/learning_curve.csv");
}

/// Why a configuration could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("robot {origin}: {source}")]
    Arm {
        origin: String,
        #[source]
        source: ArmError,
    },
    #[error("sphere cover {origin}: {source}")]
    Cover {
        origin: String,
        #[source]
        source: CoverError,
    },
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("parameters {origin}: {message}")]
    Params { origin: String, message: String },
}

/// Episode timing and the start configuration.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpisodeParams {
    /// τs: the control period (s). Table 1: 50 ms.
    pub time_step_s: f64,
    /// Length of a training episode (ticks). Table 1: 360 (18 s).
    pub training_steps: usize,
    /// Where every episode starts (rad): the tool above the front of the box.
    pub home: JointVector,
}

/// Everything tunable, from `urdf/params.toml`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    pub episode: EpisodeParams,
    pub reward: RewardParams,
    pub servo: ServoParams,
    pub direct: DirectParams,
    pub mpc: MpcParams,
    pub naf: crate::control::naf::NafParams,
    /// Bounds on the references a console session follows.
    #[serde(default)]
    pub targets: TargetParams,
    /// The safety shield's barrier (`[shield]`; its defaults when the section is absent).
    #[serde(default)]
    pub shield: ShieldParams,
    /// When the `hybrid` hands over (`[hybrid]`; its defaults when absent).
    #[serde(default)]
    pub hybrid: crate::control::HybridParams,
    /// How a policy's out-of-distribution monitor is calibrated (`[ood]`; defaults when absent).
    #[serde(default)]
    pub ood: crate::control::naf::monitor::CalibrationParams,
}

impl Params {
    /// Parses and checks a parameter file; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, ConfigError> {
        let fail = |message: String| ConfigError::Params {
            origin: origin.to_owned(),
            message,
        };
        let params: Params = toml::from_str(text).map_err(|e| fail(e.to_string()))?;
        params.validate().map_err(|e| fail(e.to_string()))?;
        Ok(params)
    }

    /// Every section's own checks, and the ones between sections (a servo sub-step and a QP
    /// budget within the control period).
    pub fn validate(&self) -> Result<(), OutOfRange> {
        self.episode.validate()?;
        let period = self.episode.time_step_s;
        self.reward.validate()?;
        self.servo.validate(period)?;
        self.direct.validate()?;
        self.mpc.validate(period)?;
        self.naf.validate()?;
        self.targets.validate()?;
        self.shield.validate()?;
        self.hybrid.validate()?;
        self.ood.validate()
    }
}

impl EpisodeParams {
    /// A control period from 2 ms (the fastest a UR controller takes commands) to 0.5 s, and a
    /// home of six finite angles (checked against the arm's limits by [`Setup::load`]).
    pub fn validate(&self) -> Result<(), OutOfRange> {
        within("episode.time_step_s", self.time_step_s, MIN_PERIOD_S..=MAX_PERIOD_S)?;
        count("episode.training_steps", self.training_steps, 1..=1_000_000)?;
        for (i, q) in self.home.iter().enumerate() {
            within(&format!("episode.home[{i}]"), *q, -4.0 * PI..=4.0 * PI)?;
        }
        Ok(())
    }
}

/// Shortest control period accepted (s): a UR e-Series takes commands at 500 Hz.
pub const MIN_PERIOD_S: f64 = 0.002;
/// Longest control period accepted (s).
pub const MAX_PERIOD_S: f64 = 0.5;

/// Which files to load instead of the embedded defaults.
#[derive(Debug, Clone, Default)]
pub struct SetupFiles {
    pub urdf: Option<PathBuf>,
    pub scene: Option<PathBuf>,
    pub params: Option<PathBuf>,
    /// `paper` (default), `fine`, or a path to a cover file.
    pub cover: Option<String>,
}

/// A loaded configuration: the arm, its scene and cover, and the parameters.
#[derive(Clone)]
pub struct Setup {
    pub arm: Arc<Arm>,
    pub cover: Arc<SphereCover>,
    /// The spheres the safety shield checks (`[shield] cover`): the finer shipped cover, or
    /// `cover` itself.
    pub shield_cover: Arc<SphereCover>,
    pub scene: Arc<Scene>,
    pub clearance: Arc<Clearance>,
    pub params: Params,
}

fn read(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
        path: path.display().to_string(),
        source,
    })
}

impl Setup {
    /// The shipped defaults: UR5, the paper's scene, cover and parameters.
    pub fn embedded() -> Result<Self, ConfigError> {
        Self::load(&SetupFiles::default())
    }

    /// The defaults, with each file named in `files` loaded in its place.
    pub fn load(files: &SetupFiles) -> Result<Self, ConfigError> {
        let (urdf, urdf_origin) = match &files.urdf {
            Some(path) => (read(path)?, path.display().to_string()),
            None => (embedded::URDF.to_owned(), "urdf/ur5.urdf (embedded)".to_owned()),
        };
        let arm = Arm::from_urdf_str(&urdf, None, None).map_err(|source| ConfigError::Arm {
            origin: urdf_origin,
            source,
        })?;
        let (cover_text, cover_origin) = match files.cover.as_deref() {
            None | Some("paper") => (embedded::COVER_PAPER.to_owned(), "paper (embedded)".to_owned()),
            Some("fine") => (embedded::COVER_FINE.to_owned(), "fine (embedded)".to_owned()),
            Some(path) => (read(Path::new(path))?, path.to_owned()),
        };
        let cover = SphereCover::from_toml(&cover_text, &arm).map_err(|source| ConfigError::Cover {
            origin: cover_origin,
            source,
        })?;
        let scene = match &files.scene {
            Some(path) => Scene::load(path)?,
            None => Scene::parse(embedded::SCENE, "urdf/scene.toml (embedded)")?,
        };
        let (params_text, params_origin) = match &files.params {
            Some(path) => (read(path)?, path.display().to_string()),
            None => (embedded::PARAMS.to_owned(), "urdf/params.toml (embedded)".to_owned()),
        };
        let params = Params::parse(&params_text, &params_origin)?;
        let limits = arm.limits();
        for (i, q) in params.episode.home.iter().enumerate() {
            if !(limits.lower[i]..=limits.upper[i]).contains(q) {
                return Err(ConfigError::Params {
                    origin: params_origin,
                    message: format!(
                        "episode.home[{i}] = {q} is outside joint {i}'s limits ({} to {} rad)",
                        limits.lower[i], limits.upper[i]
                    ),
                });
            }
        }
        let shield_cover =
            match params.shield.cover {
                ShieldCover::Setup => None,
                ShieldCover::Fine => Some(SphereCover::from_toml(embedded::COVER_FINE, &arm).map_err(|source| {
                    ConfigError::Cover {
                        origin: "fine (embedded), the shield's: set `[shield] cover = \"setup\"` to use --cover's"
                            .to_owned(),
                        source,
                    }
                })?),
            };
        let setup = Self::new(arm, cover, scene, params);
        Ok(match shield_cover {
            Some(cover) => Self {
                shield_cover: Arc::new(cover),
                ..setup
            },
            None => setup,
        })
    }

    /// Assembles a setup from its parts; the shield checks `cover` too.
    pub fn new(arm: Arm, cover: SphereCover, scene: Scene, params: Params) -> Self {
        let clearance = Clearance::new(&arm, &scene);
        let cover = Arc::new(cover);
        Self {
            arm: Arc::new(arm),
            shield_cover: cover.clone(),
            cover,
            scene: Arc::new(scene),
            clearance: Arc::new(clearance),
            params,
        }
    }

    /// The same setup with distances (reward and collisions) measured to `model` of each box.
    pub fn with_obstacle_model(&self, model: ObstacleModel) -> Self {
        Self {
            clearance: Arc::new(Clearance::with_model(&self.arm, &self.scene, model)),
            ..self.clone()
        }
    }

    /// The same arm, cover and parameters in another scene.
    pub fn with_scene(&self, scene: Scene) -> Self {
        Self {
            clearance: Arc::new(Clearance::new(&self.arm, &scene)),
            scene: Arc::new(scene),
            ..self.clone()
        }
    }

    /// The control period τs (s).
    pub fn period(&self) -> f64 {
        self.params.episode.time_step_s
    }

    /// What the controllers are built for: the arm, cover, scene, period and their parameters.
    pub fn plant(&self) -> Plant {
        Plant {
            arm: self.arm.clone(),
            cover: self.cover.clone(),
            scene: self.scene.clone(),
            reward: self.params.reward,
            mpc: self.params.mpc,
            direct: self.params.direct,
            hybrid: self.params.hybrid,
            period: self.period(),
        }
    }

    /// What a link drives: the arm's limits, the servo model, the period and home.
    pub fn arm_setup(&self) -> ArmSetup {
        ArmSetup {
            arm: self.arm.clone(),
            servo: self.params.servo,
            period: self.period(),
            home: self.params.episode.home,
        }
    }

    /// The safety shield for this arm, cover and scene.
    pub fn shield(&self) -> Shield {
        Shield::new(
            self.arm.clone(),
            self.shield_cover.clone(),
            self.scene.clone(),
            self.params.shield,
        )
    }

    /// Every controller for this setup, the DRL ones with the policies in `policy_dirs` (the
    /// shipped ones where `None`).
    pub fn controllers(&self, policy_dirs: &PolicyDirs) -> Result<Controllers, PolicyError> {
        Ok(Controllers::new(self.plant(), policy_dirs.load()?))
    }
}

/// Where the DRL controllers' policies come from: a directory each, or the shipped ones.
#[derive(Debug, Clone, Default)]
pub struct PolicyDirs {
    /// `drl`'s (`--policy`).
    pub paper: Option<PathBuf>,
    /// `drl-scene`'s (`--scene-policy`).
    pub scene: Option<PathBuf>,
}

impl PolicyDirs {
    /// Both policies. One without an out-of-distribution monitor (made before issue 21) loads,
    /// and says what that means.
    pub fn load(&self) -> Result<Policies, PolicyError> {
        let policies = Policies {
            paper: load_policy(self.paper.as_deref())?,
            scene: load_scene_policy(self.scene.as_deref())?,
        };
        let named = [
            (
                &policies.paper,
                &self.paper,
                "--policy",
                ", and `hybrid` over it runs the MPC throughout",
            ),
            (&policies.scene, &self.scene, "--scene-policy", ""),
        ];
        for (policy, dir, flag, hybrid) in named {
            if policy.monitor().is_none() {
                let dir = dir
                    .as_ref()
                    .map_or_else(|| "the shipped policy".to_owned(), |d| d.display().to_string());
                tracing::warn!(
                    "{flag} {dir} has no out-of-distribution monitor (made before issue 21): it shows no score{hybrid}; \
                     `shared-control calibrate --policy DIR` adds one"
                );
            }
        }
        Ok(policies)
    }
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
