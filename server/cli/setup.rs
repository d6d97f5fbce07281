//! Command-line options shared by every subcommand that builds a [`Setup`], and the choice of
//! reference trace.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use shared_control::config::{PolicyDirs, Profile, Setup, SetupFiles};
use shared_control::link::LinkSpec;
use shared_control::link::rtde::RobotAddress;
use shared_control::reference::synth::{self, TraceSet};
use shared_control::reference::{MAX_TRACE_DURATION_S, Trace};

/// Files replacing the embedded defaults.
#[derive(Args, Debug, Clone)]
pub struct SetupArgs {
    /// Scene file (TOML or JSON) instead of urdf/scene.toml.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// Parameter file instead of urdf/params.toml.
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// Robot description instead of urdf/ur5.urdf.
    #[arg(long, value_name = "FILE")]
    pub urdf: Option<PathBuf>,
    /// Sphere cover: `paper` (7 spheres), `fine` (23), or a cover file.
    #[arg(long, value_name = "NAME|FILE")]
    pub cover: Option<String>,
    /// Whose cost the shared controllers optimise: `paper` (Table 1, what reproduces its
    /// Tables 2–3; the default offline) or `teleop` (the operator's: the arm follows the hand
    /// wherever that is safe; the default of the console's live sessions and of `--robot`).
    /// `[profile.teleop]` of the parameter file says what it changes.
    #[arg(long, value_name = "paper|teleop")]
    pub profile: Option<Profile>,
}

/// Where the DRL controllers' policies come from.
#[derive(Args, Debug, Clone, Default)]
pub struct PolicyArgs {
    /// `drl`: directory holding policy.json and policy.safetensors (default: the shipped
    /// policy, trained on the paper's scene).
    #[arg(long, value_name = "DIR")]
    pub policy: Option<PathBuf>,
    /// `drl-scene`: the same for the scene-aware policy (default: the shipped one, trained on
    /// random and moving scenes).
    #[arg(long, value_name = "DIR")]
    pub scene_policy: Option<PathBuf>,
}

impl PolicyArgs {
    pub fn dirs(&self) -> PolicyDirs {
        PolicyDirs {
            paper: self.policy.clone(),
            scene: self.scene_policy.clone(),
        }
    }
}

impl SetupArgs {
    /// Loads the setup these options describe, in `--profile` (the paper's when not given).
    pub fn load(&self) -> Result<Setup> {
        self.load_or(Profile::Paper)
    }

    /// Loads the setup, in `--profile` or else in `default`.
    pub fn load_or(&self, default: Profile) -> Result<Setup> {
        let setup = Setup::load(&SetupFiles {
            urdf: self.urdf.clone(),
            scene: self.scene.clone(),
            params: self.params.clone(),
            cover: self.cover.clone(),
        })?;
        Ok(setup.with_profile(self.profile.unwrap_or(default)))
    }
}

/// Checks a requested generated-trace duration.
pub fn check_duration(duration: f64) -> Result<f64> {
    if !(duration.is_finite() && duration > synth::IDLE_S && duration <= MAX_TRACE_DURATION_S) {
        bail!(
            "--duration {duration} must be longer than the {} s idle and at most {MAX_TRACE_DURATION_S} s",
            synth::IDLE_S
        );
    }
    Ok(duration)
}

/// A reference trace: a file, or a generated one.
#[derive(Args, Debug, Clone)]
pub struct TraceArgs {
    /// Hand-trace file (CSV `t,x,y,z` or JSON).
    #[arg(long, value_name = "FILE", conflicts_with = "synth")]
    pub trace: Option<PathBuf>,
    /// Generate the trace instead: train, set1, set2 or set3 (default set1 when no --trace).
    #[arg(long, value_name = "SET")]
    pub synth: Option<TraceSet>,
    /// Seed of the generated trace.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length of the generated trace (s), the 5 s idle included.
    #[arg(long, default_value_t = 40.0)]
    pub duration: f64,
}

impl TraceArgs {
    /// Loads or generates the trace.
    pub fn trace(&self) -> Result<Trace> {
        match &self.trace {
            Some(path) => Trace::load(path).with_context(|| "invalid trace"),
            None => Ok(synth::generate(
                self.synth.unwrap_or(TraceSet::Set1),
                self.seed,
                0,
                check_duration(self.duration)?,
            )),
        }
    }
}

/// A real arm to drive instead of the simulator.
#[derive(Args, Debug, Clone)]
pub struct RobotArgs {
    /// Drive a real arm instead of the in-process simulator: `ur://HOST` (a UR controller, or
    /// `sim-robot`, over RTDE), or `ros2` (an arm on the ROS 2 graph of `--ros-domain-id` and
    /// `--ros-namespace`, as `ur_robot_driver` offers it: its /joint_states read, joint speeds
    /// sent to /forward_velocity_controller/commands).
    #[arg(long, value_name = "ur://HOST|ros2")]
    pub robot: Option<String>,
    /// RTDE port of the robot (`--robot ur://…`).
    #[arg(long, default_value_t = 30004, requires = "robot")]
    pub rtde_port: u16,
    /// Script port of the robot (`--robot ur://…`).
    #[arg(long, default_value_t = 30003, requires = "robot")]
    pub script_port: u16,
    /// The fastest any point of the arm may go (m/s) under a command the shield changed (near
    /// an obstacle or a joint limit, or out of a box's way); default `[shield]
    /// evasive_speed_m_s`, else 0.25, ISO 10218's reduced speed.
    #[arg(long, value_name = "M_S", requires = "robot")]
    pub evasive_speed: Option<f64>,
    /// The scene's moving boxes stand for obstacles someone tracks (their paths and velocities
    /// follow real objects). Without it a scene with a moving box is refused on a real arm: its
    /// shield would dodge an obstacle that is not there.
    #[arg(long, requires = "robot")]
    pub tracked_obstacles: bool,
    #[command(flatten)]
    pub graph: Ros2GraphArgs,
}

impl RobotArgs {
    /// `setup` as a real arm runs it: the shield's evasive motions capped (see
    /// [`RobotArgs::evasive_speed`]), and a scene whose boxes move refused unless they are
    /// declared tracked. The simulator's setup is left as it is.
    pub fn for_the_arm(&self, mut setup: Setup) -> Result<Setup> {
        if self.robot.is_none() {
            return Ok(setup);
        }
        let shield = &mut setup.params.shield;
        shield.evasive_speed_m_s = Some(
            self.evasive_speed
                .or(shield.evasive_speed_m_s)
                .unwrap_or(shared_control::shield::ROBOT_EVASIVE_SPEED_M_S),
        );
        shield.validate().context("--evasive-speed")?;
        if !self.tracked_obstacles
            && let Some(moving) = setup.scene.boxes.iter().find(|b| b.moves())
        {
            bail!(
                "box `{}` of the scene moves: on a real arm the shield would move the arm out of the way of an obstacle that may not be there; pass --tracked-obstacles if the scene's moving boxes follow real objects",
                moving.name
            );
        }
        Ok(setup)
    }

    /// The arm to drive: the simulator unless `--robot` names one.
    pub fn link(&self) -> Result<LinkSpec> {
        match self.robot.as_deref() {
            None => Ok(LinkSpec::Sim),
            #[cfg(feature = "ros2")]
            Some("ros2") => Ok(LinkSpec::Ros2(self.graph.options()?)),
            #[cfg(not(feature = "ros2"))]
            Some("ros2") => bail!("--robot ros2 needs a build with the cargo feature `ros2`"),
            Some(url) => Ok(LinkSpec::Rtde(
                RobotAddress::parse(url, self.rtde_port, self.script_port).map_err(anyhow::Error::msg)?,
            )),
        }
    }
}

/// The ROS 2 graph shared-control joins (with `--ros2` or `--robot ros2`).
#[derive(Args, Debug, Clone)]
pub struct Ros2GraphArgs {
    /// The ROS 2 domain (DDS domain id) to join.
    #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
    pub ros_domain_id: u16,
    /// The node's namespace: every topic is under it (e.g. /cell1/joint_states).
    #[arg(long, default_value = "/")]
    pub ros_namespace: String,
}

#[cfg(feature = "ros2")]
impl Ros2GraphArgs {
    /// The node's domain and namespace, checked.
    pub fn options(&self) -> Result<shared_control::ros2::Ros2Options> {
        let options = shared_control::ros2::Ros2Options {
            domain_id: self.ros_domain_id,
            namespace: self.ros_namespace.clone(),
        };
        Ok(options.checked()?)
    }
}

/// The console on a ROS 2 graph (`--ros2`).
#[derive(Args, Debug, Clone)]
pub struct Ros2Args {
    /// Join a ROS 2 graph (`--ros-domain-id`, `--ros-namespace`) as the node `shared_control`:
    /// publish /joint_states, the tool pose, a status and the scene, and take live targets from
    /// /shared_control/target (see `server/api/ros2.rs`). No ROS install is needed.
    #[arg(long)]
    pub ros2: bool,
}

/// On or off (`--shield on|off`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Switch {
    On,
    Off,
}
