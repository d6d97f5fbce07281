//! The controllers an arm can be driven with, in one table: the name the command line, the
//! reports and the console use, what the console says of each, and how each is built for a
//! [`Plant`]. Adding a controller means a variant here: the console lists what
//! `GET /api/controllers` serves (whose shape `tests/it/protocol.rs` checks against
//! `web/src/protocol.ts`).

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::naf::failure::FailureParams;
use super::naf::{NafController, Policy};
use super::{Controller, DirectIk, DirectParams, Hybrid, HybridParams, Mpc, MpcParams, Profile, RewardParams};
use crate::robot::{Arm, SphereCover};
use crate::scene::Scene;

/// What a controller is built for: the arm and its sphere cover, the obstacles, the control
/// period τs and the parameters of every controller (`urdf/params.toml`).
#[derive(Clone)]
pub struct Plant {
    pub arm: Arc<Arm>,
    pub cover: Arc<SphereCover>,
    pub scene: Arc<Scene>,
    /// The one reward (26)–(29): the MPC's cost weights are its weights.
    pub reward: RewardParams,
    pub mpc: MpcParams,
    pub direct: DirectParams,
    pub hybrid: HybridParams,
    /// What counts as a learned policy failing, for the failure features of a policy without a
    /// predictor of its own.
    pub failure: FailureParams,
    /// The loop's period (s): τs, or a live session's faster tick.
    pub period: f64,
    /// τs (s): the period the learned policies act at, as they were trained (between their
    /// ticks a faster loop holds their command).
    pub policy_period: f64,
    /// Whose cost the controllers optimise: `mpc` above is already the profile's; the learned
    /// controllers deploy the profile's policies.
    pub profile: Profile,
}

impl Plant {
    /// The MPC (36)–(38) for this plant, bounded by iterations only (offline).
    pub fn mpc(&self) -> Mpc {
        Mpc::new(
            self.arm.clone(),
            self.cover.clone(),
            &self.scene,
            &self.reward,
            self.mpc,
            self.period,
        )
    }

    /// The `direct` baseline for this plant.
    pub fn direct(&self) -> DirectIk {
        DirectIk::new(self.arm.clone(), self.direct, self.period)
    }

    /// `policy` deployed on this plant: over the `direct` tracker when it is an operator's
    /// residual policy.
    fn naf(&self, policy: &Policy) -> NafController {
        let tracker = DirectIk::new(self.arm.clone(), self.direct, self.policy_period);
        NafController::new(policy.clone(), self.arm.clone())
            .over(tracker)
            .acting_every(self.policy_period)
            .watching_failure(self.cover.clone(), self.failure)
    }
}

/// Whether a controller runs offline (its result depends only on its inputs) or against the
/// wall clock (a live session, a real arm), where budgets keep a command inside its tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Timing {
    Offline,
    RealTime,
}

/// The controllers, by the names the command line, the reports and the console use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// The deep-RL policy (NAF), eqs. (31)–(35), trained on the paper's scene: it sees the
    /// first box's centre only.
    Drl,
    /// The same learner trained on random scenes, some moving (issue 20): it sees the three
    /// boxes nearest the tool, their sizes and velocities.
    DrlScene,
    /// Model predictive control, eqs. (36)–(38).
    Mpc,
    /// Damped-least-squares tracking that ignores obstacles (the no-shared-control baseline).
    Direct,
    /// `drl` where its monitor finds the state like its training data, the MPC where not
    /// (issue 21).
    Hybrid,
}

impl ControllerKind {
    /// Every kind, in the order reports and the console list them.
    pub const ALL: [ControllerKind; 5] = [
        ControllerKind::Drl,
        ControllerKind::DrlScene,
        ControllerKind::Mpc,
        ControllerKind::Direct,
        ControllerKind::Hybrid,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Drl => "drl",
            ControllerKind::DrlScene => "drl-scene",
            ControllerKind::Mpc => "mpc",
            ControllerKind::Direct => "direct",
            ControllerKind::Hybrid => "hybrid",
        }
    }

    /// How figures, tables and the viewers' legends name it: the paper's "DRL" and "MPC".
    pub fn label(self) -> &'static str {
        match self {
            ControllerKind::Drl => "DRL",
            ControllerKind::DrlScene => "DRL (scenes)",
            ControllerKind::Mpc => "MPC",
            ControllerKind::Direct => "direct",
            ControllerKind::Hybrid => "hybrid",
        }
    }

    /// Its colour (sRGB), the same in the console, the recordings, the meshcat mirror and the
    /// figures, whatever lane it runs in: MPC is green everywhere. Red stays for contacts and
    /// orange for the reference.
    pub fn colour(self) -> Rgb {
        match self {
            ControllerKind::Drl => Rgb([31, 119, 180]),
            ControllerKind::DrlScene => Rgb([148, 103, 189]),
            ControllerKind::Mpc => Rgb([44, 160, 44]),
            ControllerKind::Direct => Rgb([140, 86, 75]),
            ControllerKind::Hybrid => Rgb([227, 119, 194]),
        }
    }

    /// The colour of its `occurrence`-th lane in a session that runs it more than once (0: the
    /// first): lighter and darker shades of [`ControllerKind::colour`], so that two MPC lanes
    /// are both green and still told apart.
    pub fn lane_colour(self, occurrence: usize) -> Rgb {
        const SHADES: [f64; 4] = [0.0, 0.45, -0.35, 0.7];
        self.colour().shaded(SHADES[occurrence % SHADES.len()])
    }

    /// Whether its every tick carries a learned policy's out-of-distribution score
    /// ([`super::Controller::watch`]): the console plots it for these lanes.
    pub fn watched(self) -> bool {
        matches!(
            self,
            ControllerKind::Drl | ControllerKind::DrlScene | ControllerKind::Hybrid
        )
    }

    /// Whether it hands over between a policy and the MPC (the console shows who commands).
    pub fn hands_over(self) -> bool {
        matches!(self, ControllerKind::Hybrid)
    }

    /// One line for the console's controller picker (`GET /api/controllers`).
    pub fn description(self) -> &'static str {
        match self {
            ControllerKind::Drl => "deep RL (NAF) policy, eqs. (31)–(35), trained on the paper's scene",
            ControllerKind::DrlScene => {
                "deep RL (NAF) policy trained on random and moving scenes: sees every nearby box"
            }
            ControllerKind::Mpc => "model predictive control, eqs. (36)–(38)",
            ControllerKind::Direct => "tracking that ignores obstacles (no shared control)",
            ControllerKind::Hybrid => {
                "the deep RL policy, handing over to the MPC where its state is out of distribution"
            }
        }
    }

    /// A controller of this kind in its initial state. `policies` are the learnt μ the DRL
    /// controllers deploy; in real time the MPC's QP gets its wall-clock budget.
    pub fn build(self, plant: &Plant, policies: &Policies, timing: Timing) -> Box<dyn Controller> {
        match (self, timing) {
            (ControllerKind::Drl, _) => Box::new(plant.naf(&policies.paper)),
            (ControllerKind::DrlScene, _) => Box::new(plant.naf(&policies.scene).named("drl-scene")),
            (ControllerKind::Mpc, Timing::Offline) => Box::new(plant.mpc()),
            (ControllerKind::Mpc, Timing::RealTime) => Box::new(plant.mpc().with_time_budget()),
            (ControllerKind::Direct, _) => Box::new(plant.direct()),
            (ControllerKind::Hybrid, timing) => {
                let mpc = match timing {
                    Timing::Offline => plant.mpc(),
                    Timing::RealTime => plant.mpc().with_time_budget(),
                };
                Box::new(Hybrid::new(
                    plant.naf(&policies.paper),
                    mpc,
                    plant.hybrid,
                    plant.arm.limits().acceleration,
                    plant.period,
                ))
            }
        }
    }
}

/// The colour of each lane of a session or a recording that runs `lanes` in this order: its
/// controller's, shaded where the controller ran in an earlier lane too.
pub fn lane_colours(lanes: &[ControllerKind]) -> Vec<Rgb> {
    lanes
        .iter()
        .enumerate()
        .map(|(i, kind)| kind.lane_colour(lanes[..i].iter().filter(|k| *k == kind).count()))
        .collect()
}

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub [u8; 3]);

impl Rgb {
    /// Mixed towards white (`amount` > 0) or black (< 0) by |`amount`| ∈ [0, 1].
    pub fn shaded(self, amount: f64) -> Self {
        let target = if amount >= 0.0 { 255.0 } else { 0.0 };
        let t = amount.abs().min(1.0);
        Self(
            self.0
                .map(|c| (f64::from(c) + (target - f64::from(c)) * t).round() as u8),
        )
    }

    /// As CSS writes it: `#2ca02c`.
    pub fn hex(self) -> String {
        let [r, g, b] = self.0;
        format!("#{r:02x}{g:02x}{b:02x}")
    }
}

impl Serialize for Rgb {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.hex())
    }
}

impl fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ControllerKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ControllerKind::ALL
            .into_iter()
            .find(|kind| kind.name() == s)
            .ok_or_else(|| format!("unknown controller `{s}` (expected drl, drl-scene, mpc, direct or hybrid)"))
    }
}

/// The learnt policies the DRL controllers deploy, in one profile.
#[derive(Debug, Clone)]
pub struct Policies {
    /// `drl`'s: trained on the paper's scene (the shipped one, or `--policy`).
    pub paper: Policy,
    /// `drl-scene`'s: trained on random and moving scenes (the shipped one, or `--scene-policy`).
    pub scene: Policy,
}

/// The policies of both profiles: a console runs sessions in either.
#[derive(Debug, Clone)]
pub struct ProfilePolicies {
    pub paper: Policies,
    pub teleop: Policies,
}

impl ProfilePolicies {
    /// The policies `profile` deploys.
    pub fn of(&self, profile: Profile) -> &Policies {
        match profile {
            Profile::Paper => &self.paper,
            Profile::Teleop => &self.teleop,
        }
    }
}

/// Builds a controller for a plant: how [`Controllers::replace`] plugs in another controller.
pub type ControllerFactory = Arc<dyn Fn(&Plant) -> Box<dyn Controller> + Send + Sync>;

/// Fresh controllers of every kind for one plant. The NAF policy is parsed once, before, so that
/// building a controller cannot fail and many episodes share one policy.
#[derive(Clone)]
pub struct Controllers {
    plant: Plant,
    policies: ProfilePolicies,
    replaced: Vec<(ControllerKind, ControllerFactory)>,
}

impl Controllers {
    /// Controllers for `plant`, the DRL ones deploying the policies of its profile.
    pub fn new(plant: Plant, policies: ProfilePolicies) -> Self {
        Self {
            plant,
            policies,
            replaced: Vec::new(),
        }
    }

    /// Builds `kind` with `factory` from now on: your own controller in the console, `run` or
    /// `eval` under one of the registry's names (and how the tests inject faulty ones).
    pub fn replace(&mut self, kind: ControllerKind, factory: ControllerFactory) {
        self.replaced.retain(|(k, _)| *k != kind);
        self.replaced.push((kind, factory));
    }

    /// The same, every policy without its failure predictor: what fitting a new one plays (its
    /// features then computed as the setup's `[failure]` says, not as an older predictor's).
    pub fn without_failure_predictors(mut self) -> Self {
        for policies in [&mut self.policies.paper, &mut self.policies.teleop] {
            for policy in [&mut policies.paper, &mut policies.scene] {
                *policy = policy.clone().with_failure(None);
            }
        }
        self
    }

    /// The same policy and replacements, for another plant (e.g. after the scene changed).
    pub fn with_plant(&self, plant: Plant) -> Self {
        Self {
            plant,
            policies: self.policies.clone(),
            replaced: self.replaced.clone(),
        }
    }

    /// Per lane, why `scene` is not one its learned policy was trained in (the console's notice
    /// on the lane); `None` for a lane without a policy, a replaced controller, or a scene its
    /// policy knows. See [`crate::control::naf::scene_fit`].
    pub fn scene_notices(&self, lanes: &[ControllerKind], scene: &Scene) -> Vec<Option<String>> {
        let policies = self.policies.of(self.plant.profile);
        lanes
            .iter()
            .map(|kind| {
                if self.replaced.iter().any(|(k, _)| k == kind) {
                    return None;
                }
                match kind {
                    ControllerKind::Drl | ControllerKind::Hybrid => policies.paper.scene_notice(scene),
                    ControllerKind::DrlScene => policies.scene.scene_notice(scene),
                    ControllerKind::Mpc | ControllerKind::Direct => None,
                }
            })
            .collect()
    }

    /// A controller of `kind` for real time (a live session, a real arm): with the wall-clock
    /// budgets that keep a command inside its tick (the MPC's QP time limit). Offline drivers
    /// use [`Controllers::build`], whose results never depend on the machine's load.
    pub fn build_real_time(&self, kind: ControllerKind) -> Box<dyn Controller> {
        self.build_for(kind, Timing::RealTime)
    }

    /// A controller of `kind`, in its initial state, for offline runs: bounded by iterations,
    /// never by the wall clock.
    pub fn build(&self, kind: ControllerKind) -> Box<dyn Controller> {
        self.build_for(kind, Timing::Offline)
    }

    fn build_for(&self, kind: ControllerKind, timing: Timing) -> Box<dyn Controller> {
        match self.replaced.iter().find(|(k, _)| *k == kind) {
            Some((_, factory)) => factory(&self.plant),
            None => kind.build(&self.plant, self.policies.of(self.plant.profile), timing),
        }
    }
}
