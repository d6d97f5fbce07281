//! `shared-control serve`: the browser console on the simulated arm, with the shipped policy and
//! the default scene unless told otherwise.

use std::net::SocketAddr;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use shared_control::api::authority::Access;
use shared_control::api::listener::{DEFAULT_MAX_CONNECTIONS, ListenerLimits};
use shared_control::api::{self, Console, ConsoleOptions};
use shared_control::config::embedded;
use shared_control::live::station::StationOptions;
use shared_control::record::store::RecordingStore;

use super::setup::{PolicyArgs, RobotArgs, Ros2Args, SetupArgs, Switch};

#[derive(Args, Debug)]
pub struct ServeArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub addr: SocketAddr,
    #[command(flatten)]
    pub policies: PolicyArgs,
    /// The safety shield under every lane of a live session (every 2 ms sub-step of a
    /// simulated arm) and under every lane on a real arm (`--robot`: every state packet).
    /// Trace sessions on simulated arms play the controllers as they are.
    #[arg(long, value_enum, default_value_t = Switch::On)]
    pub shield: Switch,
    /// With `--robot`, sessions have one lane, which drives that arm.
    #[command(flatten)]
    pub robot: RobotArgs,
    /// Ticks per second of every session's loop (default `[live] rate_hz`, 500 Hz; a CB3 arm
    /// sends its state at 125). Figures are still scored, and recordings sampled, every τs.
    #[arg(long, value_name = "HZ")]
    pub rate_hz: Option<f64>,
    /// Mirror the arms, the reference and the scene to the meshcat server at this ZeroMQ URL
    /// (`meshcat-server` prints it; usually tcp://127.0.0.1:6000). A missing server is a warning.
    #[arg(long, value_name = "URL")]
    pub meshcat: Option<String>,
    #[command(flatten)]
    pub ros2: Ros2Args,
    /// The operator token: only a client presenting it may drive. Required (generated and
    /// printed when not given) with `--robot` or on an address other than loopback.
    #[arg(long, env = "SHARED_CONTROL_TOKEN", value_name = "TOKEN", hide_env_values = true)]
    pub token: Option<String>,
    /// Directory for the Rerun recording of every session (created if needed).
    #[arg(long, value_name = "DIR", default_value = "recordings")]
    pub recordings: PathBuf,
    /// Keep the recordings directory under this size: each new session's file deletes the
    /// oldest finished recordings until the rest fit (never one being written).
    #[arg(long, value_name = "MB", default_value_t = shared_control::record::store::DEFAULT_MAX_MB)]
    pub recordings_max_mb: u64,
    /// Also answer to this host name (repeatable). IP addresses and `localhost` always work;
    /// any other name in a request's Host is refused, against DNS rebinding.
    #[arg(long = "allow-host", value_name = "NAME")]
    pub allow_hosts: Vec<String>,
    /// Open connections at most, websockets included (all but 16 may be websockets).
    #[arg(long, default_value_t = DEFAULT_MAX_CONNECTIONS, value_parser = clap::value_parser!(u16).range(32..))]
    pub max_connections: u16,
    #[command(flatten)]
    pub setup: SetupArgs,
}

pub fn run(args: &ServeArgs) -> Result<()> {
    let mut setup = args.robot.for_the_arm(args.setup.load()?)?;
    if let Some(rate) = args.rate_hz {
        setup = setup.with_live_rate(rate).context("--rate-hz")?;
    }
    // The console runs sessions in either profile: each `--policy` serves the profile it was
    // trained for, unless `--profile` names the one every session runs.
    let controllers = setup.controllers_in(&args.policies.dirs(), args.setup.profile)?;
    let urdf = match &args.setup.urdf {
        Some(path) => std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?,
        None => embedded::URDF.to_owned(),
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind(args.addr)
            .await
            .with_context(|| format!("cannot listen on {}", args.addr))?;
        let addr = listener.local_addr()?;
        let recordings = if cfg!(feature = "record") {
            Some(
                RecordingStore::open(&args.recordings)
                    .with_context(|| format!("cannot use {} for recordings", args.recordings.display()))?
                    .with_max_mb(args.recordings_max_mb),
            )
        } else {
            eprintln!("this build has no Rerun recording (cargo feature `record`): sessions are not recorded");
            None
        };
        let options = ConsoleOptions {
            station: StationOptions {
                robot: args.robot.link()?,
                recordings,
                shield_live: args.shield == Switch::On,
                tracked_obstacles: args.robot.tracked_obstacles,
                profile: args.setup.profile,
            },
            meshcat: args.meshcat.clone(),
            access: access(args)?,
            allowed_hosts: args.allow_hosts.clone(),
            limits: ListenerLimits {
                max_connections: usize::from(args.max_connections),
                ..ListenerLimits::default()
            },
        };
        if options.meshcat.is_some() && !cfg!(feature = "meshcat") {
            anyhow::bail!("--meshcat needs a build with the cargo feature `meshcat`");
        }
        let console = Console::start_with(setup, controllers, urdf, options)?;
        match console.authority().access().token() {
            Some(token) => eprintln!(
                "shared-control console on http://{addr}/  (ctrl-c to stop)\n\
                 operator token required: open http://{addr}/#token={token} to drive"
            ),
            None => eprintln!("shared-control console on http://{addr}/  (ctrl-c to stop)"),
        }
        if let Some(url) = &args.meshcat {
            eprintln!("mirroring to meshcat at {url} (a missing server is a warning, retried every 5 s)");
        }
        #[cfg(feature = "ros2")]
        let _bridge = match args.ros2.ros2.then(|| args.robot.graph.options()).transpose()? {
            Some(options) => {
                let bridge = shared_control::api::ros2::ConsoleBridge::start(console.clone(), &options)?;
                eprintln!(
                    "on ROS 2 domain {} as {}/{}: targets on {}",
                    options.domain_id,
                    options.namespace.trim_end_matches('/'),
                    shared_control::ros2::NODE_NAME,
                    options.topic("shared_control/target")?
                );
                Some(bridge)
            }
            None => None,
        };
        #[cfg(not(feature = "ros2"))]
        if args.ros2.ros2 {
            anyhow::bail!("--ros2 needs a build with the cargo feature `ros2`");
        }
        if let Some(store) = console.station().recordings() {
            eprintln!(
                "session recordings in {}/  (open one with `rerun FILE.rrd`)",
                store.dir().display()
            );
        }
        api::serve(console, listener, shutdown_requested())
            .await
            .context("server failed")
    })
}

/// Resolves on ctrl-c (SIGINT) or SIGTERM (what `kill` and `docker stop` send): either way the
/// console shuts down in order, stopping the arms and finishing every recording with its footer.
async fn shutdown_requested() {
    let interrupt = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
        Ok(mut terminate) => {
            tokio::select! {
                () = interrupt => {}
                _ = terminate.recv() => eprintln!("SIGTERM: shutting down (stopping the arms, finishing the recordings)"),
            }
        }
        Err(e) => {
            eprintln!("cannot listen for SIGTERM ({e}); only ctrl-c shuts the console down in order");
            interrupt.await;
        }
    }
    #[cfg(not(unix))]
    interrupt.await;
}

/// Who may drive: the given token; a generated one for a real arm or a non-loopback address
/// (anyone who can reach it could otherwise move the arm); open on loopback with the simulator.
fn access(args: &ServeArgs) -> Result<Access> {
    match &args.token {
        Some(token) if token.len() < 8 || token.chars().any(|c| c.is_whitespace() || c.is_control()) => {
            anyhow::bail!("--token: the operator token needs at least 8 characters and no spaces")
        }
        Some(token) => Ok(Access::Token(token.clone())),
        None if args.robot.robot.is_some() || !args.addr.ip().is_loopback() => Ok(Access::generated()),
        None => Ok(Access::Open),
    }
}
