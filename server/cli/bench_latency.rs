//! `shared-control bench latency`: how long the operator waits, stage by stage. The console runs
//! in-process on loopback with one live lane of `--controller` under the shield (a simulated
//! arm, or with `--robot sim` a simulated e-Series controller in this process over RTDE and its
//! script port, the command's stage ending when its `speedj` line is written); a websocket client sends a new target every 1/60 s along a circle in free space (each
//! one a heartbeat too, as the page's are). Each tick frame carries the lane's stages of the
//! latest target's way to the arm (see `live::lane::Latency`). Each tick uses the freshest
//! target, so what is measured is that one's way. Reported per stage: median, p99 and worst.

use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use clap::Args;
use futures_util::{SinkExt, StreamExt};
use serde::Serialize;
use shared_control::api::{self, Console, ConsoleOptions};
use shared_control::config::embedded;
use shared_control::control::ControllerKind;
use shared_control::episode::TimingStats;
use shared_control::link::LinkSpec;
use shared_control::link::rtde::RobotAddress;
use shared_control::link::rtde::sim_robot::{SimRobot, SimRobotOptions};
use shared_control::live::{SessionSpec, SourceSpec};
use tokio_tungstenite::tungstenite::Message;

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct LatencyBenchArgs {
    /// The live lane's controller.
    #[arg(long, default_value = "direct")]
    controller: ControllerKind,
    /// How long targets are sent (s).
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    /// The live loop's rate (default `[live] rate_hz`, 500 Hz; 20 is the paper's τs).
    #[arg(long, value_name = "HZ")]
    rate_hz: Option<f64>,
    #[command(flatten)]
    setup: SetupArgs,
    /// `sim`: drive a simulated UR e-Series controller (as `sim-robot` runs it, RTDE at 500 Hz)
    /// over the network instead of the in-process arm.
    #[arg(long, value_enum)]
    robot: Option<BenchRobot>,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum BenchRobot {
    Sim,
}

/// Each stage's distribution (ms), as the lane reports them.
#[derive(Serialize)]
struct LatencyFigures {
    controller: ControllerKind,
    period_ms: f64,
    targets: usize,
    target_to_tick_ms: TimingStats,
    tick_to_lane_ms: TimingStats,
    controller_ms: TimingStats,
    link_ms: TimingStats,
    /// Target received → command on the link.
    total_ms: TimingStats,
    /// Then the command on the link → the arm's first state after it.
    link_to_arm_ms: TimingStats,
}

pub fn run(args: &LatencyBenchArgs) -> Result<()> {
    let mut setup = args.setup.load()?;
    if let Some(rate) = args.rate_hz {
        setup = setup.with_live_rate(rate).context("--rate-hz")?;
    }
    let controllers = setup.controllers(&Default::default())?;
    let period_ms = setup.live().period() * 1e3;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let robot = match args.robot {
        Some(BenchRobot::Sim) => {
            let loopback = |port| std::net::SocketAddr::from(([127, 0, 0, 1], port));
            let options = SimRobotOptions {
                rtde: loopback(0),
                dashboard: loopback(0),
                script: loopback(0),
                version: "5.11.1".parse().map_err(anyhow::Error::msg)?,
                reply_delay: Duration::ZERO,
            };
            Some(SimRobot::start(&setup.arm_setup(), &options).context("cannot start the simulated controller")?)
        }
        None => None,
    };
    let mut options = ConsoleOptions::default();
    if let Some(robot) = &robot {
        options.station.robot = LinkSpec::Rtde(RobotAddress {
            host: "127.0.0.1".to_owned(),
            rtde_port: robot.rtde.port(),
            script_port: robot.script.port(),
        });
    }
    let stages = runtime.block_on(async {
        let console: Arc<Console> = Console::start_with(setup, controllers, embedded::URDF.to_owned(), options)?;
        let spec = SessionSpec {
            lanes: vec![args.controller],
            source: SourceSpec::Live,
            speed: 1.0,
            shield: None,
            profile: None,
        };
        let starting = console.clone();
        tokio::task::spawn_blocking(move || starting.station().start_session(spec)).await??;
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
        let addr = listener.local_addr()?;
        tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
        let (socket, _) = tokio_tungstenite::connect_async(format!("ws://{addr}/ws")).await?;
        let (mut sender, mut frames) = socket.split();
        let seconds = args.seconds;
        let driving = tokio::spawn(async move {
            let started = Instant::now();
            let mut ticker = tokio::time::interval(Duration::from_secs_f64(1.0 / 60.0));
            while started.elapsed().as_secs_f64() < seconds {
                ticker.tick().await;
                // A 10 cm circle in front of the arm, once every 4 s.
                let phase = started.elapsed().as_secs_f64() * std::f64::consts::TAU / 4.0;
                let p = [0.45 + 0.1 * phase.cos(), 0.2 + 0.1 * phase.sin(), 0.45];
                let target = serde_json::json!({ "type": "target", "p": p });
                if sender.send(Message::text(target.to_string())).await.is_err() {
                    break;
                }
            }
        });
        let mut stages = Vec::new();
        let mut last: Option<serde_json::Value> = None;
        let deadline = Instant::now() + Duration::from_secs_f64(args.seconds + 1.0);
        while Instant::now() < deadline {
            let Ok(Some(Ok(Message::Text(text)))) = tokio::time::timeout(Duration::from_secs(1), frames.next()).await
            else {
                continue;
            };
            let frame: serde_json::Value = serde_json::from_str(text.as_str())?;
            let latency = &frame["lanes"][0]["latency"];
            if frame["type"] != "tick" || latency.is_null() || last.as_ref() == Some(latency) {
                continue;
            }
            last = Some(latency.clone());
            stages.push(latency.clone());
        }
        driving.await?;
        console.shutdown();
        anyhow::Ok(stages)
    })?;
    let stage = |name: &str| {
        let samples: Vec<f64> = stages.iter().filter_map(|s| s[name].as_f64()).collect();
        TimingStats::from_samples(&samples)
    };
    let figures = LatencyFigures {
        controller: args.controller,
        period_ms,
        targets: stages.len(),
        target_to_tick_ms: stage("target_to_tick_ms"),
        tick_to_lane_ms: stage("tick_to_lane_ms"),
        controller_ms: stage("controller_ms"),
        link_ms: stage("link_ms"),
        total_ms: stage("total_ms"),
        link_to_arm_ms: stage("link_to_arm_ms"),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&figures)?);
        return Ok(());
    }
    let arm = match args.robot {
        Some(BenchRobot::Sim) => "sim-robot (e-Series) over RTDE",
        None => "simulated arm",
    };
    println!(
        "{} live, shielded, {arm}, a tick every {:.0} ms: {} targets measured (stage: median / p99 / worst, ms)",
        figures.controller, figures.period_ms, figures.targets
    );
    for (name, s) in [
        ("target received → the tick that read it", &figures.target_to_tick_ms),
        ("tick → the lane took its order", &figures.tick_to_lane_ms),
        ("the controller", &figures.controller_ms),
        ("command → handed to the link", &figures.link_ms),
        ("total: target received → command on the link", &figures.total_ms),
        (
            "then: command on the link → the arm's next state",
            &figures.link_to_arm_ms,
        ),
    ] {
        println!("  {name:<50} {:>7.2} / {:>7.2} / {:>7.2}", s.p50, s.p99, s.max);
    }
    Ok(())
}
