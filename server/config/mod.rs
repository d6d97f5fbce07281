//! The files that configure a run, and the [`Setup`] they make: the robot (`urdf/ur5.urdf`),
//! its sphere covers (`urdf/ur5-spheres-*.toml`), the scene (`urdf/scene.toml`) and the
//! parameters (`urdf/params.toml`: Table 1 of the paper, the servo model, controller gains).
//! The defaults are embedded in the binary, so it runs from anywhere; any of them can be
//! replaced by a file.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use crate::checks::{OutOfRange, count, positive, within};
pub use crate::control::Profile;
use crate::control::mpc::qp::ConstraintSelection;
use crate::control::mpc::{MpcObstacle, OverBoxes};
use crate::control::naf::PolicyError;
use crate::control::{Controllers, DirectParams, MpcParams, Plant, RewardParams};
use crate::link::{ArmSetup, COMMAND_LIFE_MIN_S, CommandFilter, Halt, LinkError, LinkSpec, RobotLink, SimLink};
use crate::reference::guard::TargetParams;
use crate::robot::{Arm, ArmError, CoverError, JointVector, SphereCover};
use crate::scene::{Clearance, ObstacleModel, Scene, SceneError};
use crate::shield::guard::Guard;
use crate::shield::{Shield, ShieldCover, ShieldParams};
use crate::sim::ServoParams;

/// The default files, as shipped under `urdf/`.
mod live;
mod policies;
pub use live::LiveParams;
pub use policies::{PolicyDirs, load_policy, load_scene_policy, shipped_policies};

pub mod embedded {
    /// The UR5 (CB3) description.
    pub const URDF: &str = include_str!("../../urdf/ur5.urdf");
    /// The paper's scene: table top at z = 0 and one box.
    pub const SCENE: &str = include_str!("../../urdf/scene.toml");
    /// Table 1, the servo model and the controllers' parameters.
    pub const PARAMS: &str = include_str!("../../urdf/params.toml");
    /// The paper's 7-sphere cover.
    pub const COVER_PAPER: &str = include_str!("../../urdf/ur5-spheres-paper.toml");
    /// A finer 23-sphere cover.
    pub const COVER_FINE: &str = include_str!("../../urdf/ur5-spheres-fine.toml");
    /// The shipped NAF policy: its description and weights (made by the command in its
    /// `provenance`).
    pub const POLICY_CONFIG: &[u8] = include_bytes!("../../urdf/naf-policy/policy.json");
    pub const POLICY_WEIGHTS: &[u8] = include_bytes!("../../urdf/naf-policy/policy.safetensors");
    /// The shipped policy's learning curve (`learning_curve.csv` of its training run).
    pub const LEARNING_CURVE: &str = include_str!("../../urdf/naf-policy/learning_curve.csv");
    /// The shipped scene-aware policy (`drl-scene`, issue 20): trained on random and moving
    /// scenes with the `scene` features.
    pub const SCENE_POLICY_CONFIG: &[u8] = include_bytes!("../../urdf/naf-policy-scene/policy.json");
    pub const SCENE_POLICY_WEIGHTS: &[u8] = include_bytes!("../../urdf/naf-policy-scene/policy.safetensors");
    /// Its learning curve.
    pub const SCENE_LEARNING_CURVE: &str = include_str!("../../urdf/naf-policy-scene/learning_curve.csv");
    /// The operator profile's `drl` and `drl-scene` (issue 37): residual policies over the
    /// `direct` tracker, trained with `--profile teleop`.
    pub const TELEOP_POLICY_CONFIG: &[u8] = include_bytes!("../../urdf/naf-policy-teleop/policy.json");
    pub const TELEOP_POLICY_WEIGHTS: &[u8] = include_bytes!("../../urdf/naf-policy-teleop/policy.safetensors");
    pub const TELEOP_SCENE_POLICY_CONFIG: &[u8] = include_bytes!("../../urdf/naf-policy-scene-teleop/policy.json");
    pub const TELEOP_SCENE_POLICY_WEIGHTS: &[u8] =
        include_bytes!("../../urdf/naf-policy-scene-teleop/policy.safetensors");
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
    /// What each profile changes of the above (`[profile.teleop]`; its defaults when absent).
    #[serde(default)]
    pub profile: ProfileParams,
    /// How fast a console session's loop ticks (`[live]`; its defaults when absent).
    #[serde(default)]
    pub live: LiveParams,
    /// What counts as a learned policy failing, for its failure predictor (`[failure]`; its
    /// defaults when absent).
    #[serde(default)]
    pub failure: crate::control::naf::failure::FailureParams,
}

/// The profiles' parameters (`[profile.*]`): the paper's profile is the sections above as
/// they are; the operator's changes what its table names.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileParams {
    #[serde(default)]
    pub teleop: TeleopParams,
}

/// The operator profile (`[profile.teleop]`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeleopParams {
    pub mpc: TeleopMpcParams,
    pub naf: TeleopNafParams,
}

/// How the operator profile's learned controllers are trained (`[profile.teleop.naf]`): as
/// residual policies over the `direct` tracker, u = u_direct + μ(x).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeleopNafParams {
    /// |μ_i| ≤ this share of joint i's speed limit.
    pub residual_limit_share: f64,
    /// The learning reward's price of ‖μ‖², in place of c2‖u‖² (the tracker's speed is the
    /// operator's to ask for; only departing from it costs).
    pub correction_weight: f64,
}

impl Default for TeleopNafParams {
    fn default() -> Self {
        Self {
            residual_limit_share: 0.5,
            correction_weight: 200.0,
        }
    }
}

/// How the operator profile's MPC differs from the paper's (`[profile.teleop.mpc]`).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeleopMpcParams {
    /// Weight of ½‖p_e − p_d‖² in the cost (the paper: c1 = 1000).
    pub tracking_weight: f64,
    /// Price of ‖u‖² (the paper: c2 = 200).
    pub effort_weight: f64,
    /// How fast (1/s) an obstacle margin may shrink along the plan (the paper: no bound).
    pub approach_rate_per_s: f64,
    /// The boxes themselves rather than their ellipsoids.
    pub obstacle: MpcObstacle,
    /// Every obstacle constraint of every step, or the `n` of smallest margin.
    #[serde(with = "crate::control::mpc::constraint_selection")]
    pub constraint_slots: ConstraintSelection,
    /// Clearance added to every sphere (m).
    pub safety_margin_m: f64,
    /// How far ahead (s) the reference is extrapolated (the paper: the whole horizon).
    pub extrapolate_s: f64,
    /// Over the boxes the hand passes through rather than round them (absent: round them).
    pub over_boxes: Option<OverBoxes>,
    /// The spheres it keeps off the obstacles: the shield's (`"shield"`: the finer shipped cover
    /// by default, which hugs the links, so that clear spheres mean a clear arm) or the setup's
    /// (`"setup"`: `--cover`'s, the paper's 7 by default).
    pub cover: MpcCover,
}

/// Which sphere cover the operator profile's MPC constrains.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MpcCover {
    #[default]
    Shield,
    Setup,
}

impl Default for TeleopMpcParams {
    fn default() -> Self {
        Self {
            tracking_weight: 1000.0,
            effort_weight: 1.0,
            approach_rate_per_s: 4.0,
            obstacle: MpcObstacle::Box,
            constraint_slots: ConstraintSelection::All,
            safety_margin_m: 0.02,
            extrapolate_s: 0.5,
            over_boxes: Some(OverBoxes {
                clearance_m: 0.08,
                fade_m: 0.04,
                highest_m: 0.6,
            }),
            cover: MpcCover::Shield,
        }
    }
}

impl ProfileParams {
    pub fn validate(&self) -> Result<(), OutOfRange> {
        let m = &self.teleop.mpc;
        positive("profile.teleop.mpc.tracking_weight", m.tracking_weight, 1e9)?;
        positive("profile.teleop.mpc.effort_weight", m.effort_weight, 1e9)?;
        positive("profile.teleop.mpc.approach_rate_per_s", m.approach_rate_per_s, 1e3)?;
        within("profile.teleop.mpc.safety_margin_m", m.safety_margin_m, 0.0..=0.2)?;
        if let ConstraintSelection::Smallest(slots) = m.constraint_slots {
            count("profile.teleop.mpc.constraint_slots", slots, 1..=256)?;
        }
        within("profile.teleop.mpc.extrapolate_s", m.extrapolate_s, 0.0..=10.0)?;
        if let Some(over) = &m.over_boxes {
            over.validate("profile.teleop.mpc.over_boxes")?;
        }
        let n = &self.teleop.naf;
        positive("profile.teleop.naf.residual_limit_share", n.residual_limit_share, 1.0)?;
        within("profile.teleop.naf.correction_weight", n.correction_weight, 0.0..=1e9)?;
        Ok(())
    }
}

impl Params {
    /// The MPC's parameters in `profile`.
    pub fn mpc_in(&self, profile: Profile) -> MpcParams {
        match profile {
            Profile::Paper => self.mpc,
            Profile::Teleop => {
                let t = &self.profile.teleop.mpc;
                MpcParams {
                    tracking_weight: Some(t.tracking_weight),
                    effort_weight: Some(t.effort_weight),
                    approach_rate_per_s: Some(t.approach_rate_per_s),
                    obstacle: t.obstacle,
                    constraint_slots: t.constraint_slots,
                    safety_margin_m: t.safety_margin_m,
                    over_boxes: t.over_boxes,
                    extrapolate_s: Some(t.extrapolate_s),
                    ..self.mpc
                }
            }
        }
    }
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
        self.ood.validate()?;
        self.live.validate(period)?;
        self.failure.validate()?;
        self.profile.validate()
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
    /// The parameters as the files give them; [`Setup::plant`] applies the profile's.
    pub params: Params,
    /// Whose cost the controllers optimise ([`Setup::with_profile`]; the paper's by default).
    pub profile: Profile,
    /// The loop's tick (s) when it is faster than τs ([`Setup::ticking_at`], a live session's
    /// `[live] rate_hz`); `None`: every τs.
    tick_s: Option<f64>,
}

fn read(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// How far (m) the arm at home must be from a random scene's boxes: every episode starts free.
pub const RANDOM_SCENE_HOME_CLEARANCE_M: f64 = 0.05;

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
            profile: Profile::Paper,
            tick_s: None,
        }
    }

    /// The same setup with its loop ticking `rate_hz` times a second (a live session's `[live]
    /// rate_hz`), rewards still scored every τs ([`Setup::scoring_period`]). At 1/τs or below
    /// it is the setup itself.
    pub fn ticking_at(&self, rate_hz: f64) -> Self {
        let tick = 1.0 / rate_hz;
        Self {
            tick_s: (tick.is_finite() && tick < self.scoring_period() - 1e-12).then_some(tick.max(MIN_PERIOD_S)),
            ..self.clone()
        }
    }

    /// The same setup with live sessions ticking `rate_hz` times a second instead of `[live]
    /// rate_hz` (`serve --rate-hz`), checked as the file's value is.
    pub fn with_live_rate(&self, rate_hz: f64) -> Result<Self, OutOfRange> {
        let live = LiveParams { rate_hz };
        live.validate(self.scoring_period())?;
        let mut setup = self.clone();
        setup.params.live = live;
        Ok(setup)
    }

    /// The same setup ticking at its `[live] rate_hz`: what a console session runs.
    pub fn live(&self) -> Self {
        self.ticking_at(self.params.live.rate_hz)
    }

    /// The same setup with the controllers built for `profile`.
    pub fn with_profile(&self, profile: Profile) -> Self {
        Self {
            profile,
            ..self.clone()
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

    /// The period the loop ticks at (s): τs, or a live session's faster tick
    /// ([`Setup::ticking_at`]). Each tick observes, commands and lets this much time pass.
    pub fn period(&self) -> f64 {
        self.tick_s.unwrap_or(self.params.episode.time_step_s)
    }

    /// τs (s), Table 1: the grid the reward (26) and every figure are scored on, the period a
    /// learned policy acts at (it was trained at it) and the MPC's model step (38c). The loop's
    /// own period when it ticks at τs.
    pub fn scoring_period(&self) -> f64 {
        self.params.episode.time_step_s
    }

    /// What the controllers are built for: the arm, cover, scene, period and their parameters.
    pub fn plant(&self) -> Plant {
        let cover = match (self.profile, self.params.profile.teleop.mpc.cover) {
            (Profile::Teleop, MpcCover::Shield) => self.shield_cover.clone(),
            _ => self.cover.clone(),
        };
        let mut mpc = self.params.mpc_in(self.profile);
        if let Some(tick) = self.tick_s {
            // Ticking faster than τs, the MPC keeps its model step and horizon (N·τ ahead) and
            // plans again every tick, each QP within the same share of a live command's
            // deadline (the tick, and no less than a command lives) as of τs.
            let step = mpc.prediction_step(self.scoring_period());
            mpc.solver_time_limit_s *= tick.max(COMMAND_LIFE_MIN_S) / self.scoring_period();
            mpc.prediction_step_s = Some(step);
        }
        Plant {
            arm: self.arm.clone(),
            cover,
            scene: self.scene.clone(),
            reward: self.params.reward,
            mpc,
            direct: self.params.direct,
            hybrid: self.params.hybrid,
            failure: self.params.failure,
            period: self.period(),
            policy_period: self.scoring_period(),
            profile: self.profile,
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

    /// Whether the arm at home is [`RANDOM_SCENE_HOME_CLEARANCE_M`] from every box of the
    /// scene, and its shield's cover outside the shield's margin, wherever the boxes go (checked
    /// every 50 ms over a moving box's whole cycle): the test every random scene of evaluation
    /// and training passes, so that every episode starts free.
    pub fn home_is_clear(&self) -> bool {
        let home_q = self.arm_setup().home;
        let home = self.arm.pose(&home_q);
        let mut shield = self.shield();
        let cycle = self
            .scene
            .boxes
            .iter()
            .filter_map(|b| b.path.as_ref()?.waypoints.last().map(|w| 2.0 * w.t))
            .fold(0.0, f64::max);
        let samples = (cycle / 0.05).ceil() as usize;
        (0..=samples).all(|k| {
            let now = self.scene.at(k as f64 * 0.05);
            shield.set_scene(&now);
            self.clearance.min_distance_in(&home, &now) >= RANDOM_SCENE_HOME_CLEARANCE_M
                && shield.min_clearance(&home_q) > self.params.shield.margin_m
        })
    }

    /// Opens the link `spec` names to this setup's arm, with this setup's shield as the filter
    /// of its pipe when `shielded`: the one place every driver (the console's lanes, `run`,
    /// `bench shield`; `eval` through [`Setup::simulated_link`]) assembles its way to the arm.
    pub fn open_link(
        &self,
        spec: &LinkSpec,
        shielded: bool,
        halt: Option<&Halt>,
    ) -> Result<Box<dyn RobotLink>, LinkError> {
        spec.open(&self.arm_setup(), self.filter(shielded), halt)
    }

    /// The simulated arm of [`Setup::open_link`] (which cannot fail to open).
    pub fn simulated_link(&self, shielded: bool) -> SimLink {
        SimLink::for_setup(&self.arm_setup(), self.filter(shielded))
    }

    /// The shielded simulated arm of [`Setup::simulated_link`], re-checked `substeps` times per
    /// period instead of [`crate::link::SUBSTEPS`] (`bench shield --substeps`).
    pub fn shielded_link_substepped(&self, substeps: usize) -> SimLink {
        SimLink::filtered(&self.arm_setup(), Box::new(Guard::new(self.shield())), substeps)
    }

    /// The filter of a pipe to the arm: this setup's shield, when `shielded`.
    fn filter(&self, shielded: bool) -> Option<Box<dyn CommandFilter>> {
        shielded.then(|| Box::new(Guard::new(self.shield())) as Box<dyn CommandFilter>)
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
    /// shipped ones where `None`), each of which must have been trained for this setup's
    /// profile.
    pub fn controllers(&self, policy_dirs: &PolicyDirs) -> Result<Controllers, PolicyError> {
        self.controllers_in(policy_dirs, Some(self.profile))
    }

    /// [`Setup::controllers`] for a driver that runs either profile (the console): with
    /// `profile` `None`, each policy of `policy_dirs` serves the profile it was trained for.
    pub fn controllers_in(
        &self,
        policy_dirs: &PolicyDirs,
        profile: Option<Profile>,
    ) -> Result<Controllers, PolicyError> {
        let velocity = self.arm.limits().velocity;
        Ok(Controllers::new(
            self.plant(),
            policy_dirs.load(profile, velocity.as_slice())?,
        ))
    }
}
