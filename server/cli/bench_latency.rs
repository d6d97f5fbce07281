//! `shared-control bench latency`: how long the operator waits, stage by stage. The console runs
//! in-process on loopback with one live lane of `--controller` under the shield (a simulated
//! arm, or with `--robot sim` a simulated e-Series controller in this process over RTDE and its
//! script port, the command's stage ending when its `speedj` line is written); a websocket client sends a new target every 1/60 s along a circle in free space (each
//! one a heartbeat too, as the page's are). Each tick frame carries the lane's stages of the
//! latest target's way to the arm (see `live::lane::Latency`). Each tick uses the freshest
//! target, so what is measured is that one's way. Reported per stage: median, p99 and worst.
//!
//! With `--hand N`, also the operator's hand: the real hand clip through headless Chromium's fake
//! camera, the page's Hand Landmarker on it (lite and full models), from each camera frame to the
//! target sent and to the command on the link, over N frames (`web/e2e/hand.mjs --bench`, which
//! runs this binary's console; it needs Node.js, `npm ci` in `web/`, and Chromium).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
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
    /// Also the real hand clip through headless Chromium (its fake camera), over this many of
    /// the hand tracker's frames per model.
    #[arg(long, value_name = "FRAMES")]
    hand: Option<usize>,
    /// The front end's folder, for `--hand` (`npm ci` run in it).
    #[arg(long, value_name = "DIR", default_value = "web")]
    web: PathBuf,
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
    /// With `--hand`: per model (`lite`, `full`), the model's time per frame and a camera frame's
    /// way to the target sent and to the link (ms; median, p90, worst), as hand.mjs reports them.
    #[serde(skip_serializing_if = "Option::is_none")]
    hand: Option<serde_json::Value>,
}

/// The hand clip's figures: `web/e2e/hand.mjs --bench FRAMES` run against this binary, with the
/// lane's controller and the loop's rate of this bench.
fn hand_clip(args: &LatencyBenchArgs, frames: usize, rate_hz: f64) -> Result<serde_json::Value> {
    let script = args.web.join("e2e/hand.mjs");
    if !script.is_file() {
        bail!(
            "--hand: no {} (run from the repository, or give --web DIR)",
            script.display()
        );
    }
    if !args.web.join("node_modules/playwright-core").is_dir() {
        bail!(
            "--hand: no {} (run `npm ci` in {})",
            args.web.join("node_modules/playwright-core").display(),
            args.web.display()
        );
    }
    let out = std::env::temp_dir().join(format!("hand-bench-{}.json", std::process::id()));
    let binary = std::env::current_exe().context("--hand: cannot find this binary to serve the console")?;
    let status = Command::new("node")
        .arg("e2e/hand.mjs")
        .arg("--bench")
        .arg(frames.to_string())
        .current_dir(&args.web)
        .env("SHARED_CONTROL_BIN", &binary)
        .env("HAND_BENCH_OUT", &out)
        .env("HAND_BENCH_CONTROLLER", args.controller.to_string())
        .env("HAND_BENCH_RATE_HZ", rate_hz.to_string())
        .status()
        .context("--hand: cannot run node (Node.js is needed for the hand clip)")?;
    if !status.success() {
        bail!(
            "--hand: {} failed ({status}); is Chromium installed (CHROMIUM=path, default /usr/bin/chromium)?",
            script.display()
        );
    }
    read_hand_figures(&out)
}

fn read_hand_figures(path: &Path) -> Result<serde_json::Value> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("--hand: hand.mjs wrote no {}", path.display()))?;
    let _ = std::fs::remove_file(path);
    serde_json::from_str(&text).with_context(|| format!("--hand: {} is not JSON", path.display()))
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
    let hand = match args.hand {
        Some(frames) => Some(hand_clip(args, frames, 1e3 / period_ms)?),
        None => None,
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
        hand,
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
    if let Some(hand) = &figures.hand {
        print_hand(hand);
    }
    Ok(())
}

/// The hand clip's figures, a line per stage and model.
fn print_hand(hand: &serde_json::Value) {
    println!("the hand clip in headless Chromium, the Hand Landmarker in the page (stage: median / p90 / worst, ms)");
    for model in ["lite", "full"] {
        for (key, name) in [
            ("model_ms", "the model, per frame"),
            ("frame_to_target_sent_ms", "camera frame → target sent"),
            ("frame_to_link_ms", "camera frame → command on the link"),
        ] {
            let s = &hand[model][key];
            let figure = |k: &str| s[k].as_f64().map_or("–".to_owned(), |v| format!("{v:.1}"));
            println!(
                "  {model} {name:<45} {:>7} / {:>7} / {:>7}",
                figure("median"),
                figure("p90"),
                figure("worst")
            );
        }
    }
}
