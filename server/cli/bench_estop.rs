//! `shared-control bench estop`: how long the E-STOP takes to be acknowledged when the arm is
//! the slow part. The console runs in-process on loopback, driving a `sim-robot` child process
//! that is either stopped (SIGSTOP: the kernel still accepts its connections, nothing answers)
//! or slow (every RTDE handshake reply 0.6 s late). Each round piles two new sessions on the arm
//! — their lanes wait for it, or sit in its handshake — then sends the E-STOP over a websocket
//! and times the acknowledgement. Then the same on simulated arms while `--flood` viewers send
//! E-STOPs as fast as their sockets take them, a quiet viewer counting the ticks it misses.

use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Args;
use futures_util::{SinkExt, StreamExt};
use serde::Serialize;
use shared_control::api::{self, Console, ConsoleOptions};
use shared_control::config::{Setup, embedded};
use shared_control::control::ControllerKind;
use shared_control::control::Controllers;
use shared_control::episode::TimingStats;
use shared_control::link::LinkSpec;
use shared_control::link::rtde::RobotAddress;
use shared_control::live::station::StationOptions;
use shared_control::live::{SessionSpec, SourceSpec};
use tokio_tungstenite::tungstenite::Message;

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct EstopBenchArgs {
    /// E-STOPs timed per kind of robot.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=1000))]
    rounds: u32,
    /// Viewers flooding E-STOPs in the last measurement.
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..=200))]
    flood: u32,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct EstopFigures {
    robot: &'static str,
    rounds: u32,
    /// E-STOP sent → acknowledgement read, over the websocket (ms).
    ack_ms: TimingStats,
    /// Under the flood: the ticks a quiet viewer did not get.
    #[serde(skip_serializing_if = "Option::is_none")]
    ticks_lost: Option<u64>,
}

/// A `sim-robot` child process on free ports.
struct RobotProcess {
    child: Child,
    address: RobotAddress,
}

impl RobotProcess {
    fn start(reply_delay_ms: u64) -> Result<Self> {
        let port = || -> Result<u16> { Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port()) };
        let (rtde, dashboard, script) = (port()?, port()?, port()?);
        let child = Command::new(std::env::current_exe().context("cannot find this program")?)
            .args(["sim-robot", "--rtde-port", &rtde.to_string()])
            .args(["--dashboard-port", &dashboard.to_string()])
            .args(["--script-port", &script.to_string()])
            .args(["--reply-delay-ms", &reply_delay_ms.to_string()])
            .stderr(Stdio::null())
            .spawn()
            .context("cannot start sim-robot")?;
        let deadline = Instant::now() + Duration::from_secs(10);
        while std::net::TcpStream::connect(("127.0.0.1", script)).is_err() {
            if Instant::now() > deadline {
                bail!("sim-robot did not listen within 10 s");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(Self {
            child,
            address: RobotAddress {
                host: "127.0.0.1".into(),
                rtde_port: rtde,
                script_port: script,
            },
        })
    }

    fn signal(&self, signal: &str) -> Result<()> {
        let status = Command::new("kill")
            .args([signal, &self.child.id().to_string()])
            .status()?;
        if !status.success() {
            bail!("kill {signal} failed");
        }
        Ok(())
    }
}

impl Drop for RobotProcess {
    fn drop(&mut self) {
        let _ = self.signal("-CONT");
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A websocket to the console.
type Socket = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// Sends the E-STOP over `socket`; the time until its acknowledgement came back (ms).
async fn estop_ack_ms(socket: &mut Socket) -> Result<f64> {
    let sent = Instant::now();
    socket.send(Message::text(r#"{"type": "estop"}"#)).await?;
    loop {
        let message = tokio::time::timeout(Duration::from_secs(10), socket.next())
            .await
            .context("no E-STOP acknowledgement within 10 s")?
            .context("the websocket closed")??;
        if let Message::Text(text) = message
            && serde_json::from_str::<serde_json::Value>(text.as_str())?["type"] == "estop"
        {
            return Ok(sent.elapsed().as_secs_f64() * 1e3);
        }
    }
}

/// Times `rounds` E-STOPs against `robot`, each after two new sessions.
async fn time_estops(
    setup: Setup,
    controllers: Controllers,
    robot: &RobotProcess,
    stopped: bool,
    rounds: u32,
) -> Result<Vec<f64>> {
    let options = ConsoleOptions {
        station: StationOptions {
            robot: LinkSpec::Rtde(robot.address.clone()),
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    let console: Arc<Console> = Console::start_with(setup, controllers, embedded::URDF.to_owned(), options)?;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
    let addr = listener.local_addr()?;
    tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
    let (mut socket, _) = tokio_tungstenite::connect_async(format!("ws://{addr}/ws")).await?;
    // The default session's lane connects to the arm first; then the arm stops.
    tokio::time::sleep(Duration::from_secs(1)).await;
    if stopped {
        robot.signal("-STOP")?;
    }
    let spec = SessionSpec {
        lanes: vec![ControllerKind::Direct],
        source: SourceSpec::Trace { id: "set1:0".into() },
        speed: 1.0,
        shield: None,
        profile: None,
    };
    let mut acks = Vec::new();
    for _ in 0..rounds {
        for _ in 0..2 {
            let (console, spec) = (console.clone(), spec.clone());
            tokio::task::spawn_blocking(move || console.station().start_session(spec)).await??;
        }
        acks.push(estop_ack_ms(&mut socket).await?);
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    Ok(acks)
}

/// Times `rounds` E-STOPs (each a client's first) on simulated arms while `flood` viewers send
/// E-STOPs without pause; also the ticks a quiet viewer missed meanwhile.
async fn time_estops_under_flood(
    setup: Setup,
    controllers: Controllers,
    flood: u32,
    rounds: u32,
) -> Result<(Vec<f64>, u64)> {
    let console: Arc<Console> =
        Console::start_with(setup, controllers, embedded::URDF.to_owned(), ConsoleOptions::default())?;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
    let addr = listener.local_addr()?;
    tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
    let url = format!("ws://{addr}/ws");
    let (mut probe, _) = tokio_tungstenite::connect_async(&url).await?;
    let (mut quiet, _) = tokio_tungstenite::connect_async(&url).await?;
    let done = Arc::new(std::sync::atomic::AtomicBool::new(false));
    for _ in 0..flood {
        let (mut socket, _) = tokio_tungstenite::connect_async(&url).await?;
        let done = done.clone();
        tokio::spawn(async move {
            let estop = Message::text(r#"{"type":"estop"}"#);
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                if socket.send(estop.clone()).await.is_err() {
                    break;
                }
                while let Ok(Some(_)) = tokio::time::timeout(Duration::ZERO, socket.next()).await {}
            }
        });
    }
    let counting = {
        let done = done.clone();
        tokio::spawn(async move {
            let (mut last, mut lost) = (None::<u64>, 0);
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                let Ok(Some(Ok(Message::Text(text)))) =
                    tokio::time::timeout(Duration::from_secs(1), quiet.next()).await
                else {
                    continue;
                };
                let frame: serde_json::Value = serde_json::from_str(text.as_str()).unwrap_or_default();
                if let Some(k) = frame["k"].as_u64().filter(|_| frame["type"] == "tick") {
                    lost += last.map_or(0, |l| k.saturating_sub(l + 1));
                    last = Some(k);
                }
            }
            lost
        })
    };
    let mut acks = Vec::new();
    for _ in 0..rounds {
        // Apart by more than a repeat's window: each is a first E-STOP.
        tokio::time::sleep(Duration::from_millis(300)).await;
        acks.push(estop_ack_ms(&mut probe).await?);
    }
    done.store(true, std::sync::atomic::Ordering::Relaxed);
    let lost = counting.await?;
    console.shutdown();
    Ok((acks, lost))
}

pub fn run(args: &EstopBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let controllers = setup.controllers(&Default::default())?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let mut figures = Vec::new();
    for (robot, reply_delay_ms, stopped) in [("stopped (SIGSTOP)", 0, true), ("slow (0.6 s per reply)", 600, false)] {
        let process = RobotProcess::start(reply_delay_ms)?;
        let acks = runtime.block_on(time_estops(
            setup.clone(),
            controllers.clone(),
            &process,
            stopped,
            args.rounds,
        ))?;
        figures.push(EstopFigures {
            robot,
            rounds: args.rounds,
            ack_ms: TimingStats::from_samples(&acks),
            ticks_lost: None,
        });
    }
    let (acks, lost) = runtime.block_on(time_estops_under_flood(
        setup.clone(),
        controllers.clone(),
        args.flood,
        args.rounds,
    ))?;
    figures.push(EstopFigures {
        robot: "simulated, viewers flooding E-STOPs (--flood)",
        rounds: args.rounds,
        ack_ms: TimingStats::from_samples(&acks),
        ticks_lost: Some(lost),
    });
    if args.json {
        println!("{}", serde_json::to_string_pretty(&figures)?);
    } else {
        for f in &figures {
            let lost = f
                .ticks_lost
                .map(|n| format!("; {n} ticks lost by a quiet viewer"))
                .unwrap_or_default();
            println!(
                "E-STOP acknowledged, robot {}: median {:.2} ms, p99 {:.2} ms, worst {:.2} ms over {} rounds{lost}",
                f.robot, f.ack_ms.p50, f.ack_ms.p99, f.ack_ms.max, f.rounds
            );
        }
    }
    // The lanes still waiting on the stopped arm would hold the runtime's shutdown; they are
    // retired and end by themselves.
    runtime.shutdown_background();
    Ok(())
}
