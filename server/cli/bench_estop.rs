//! `shared-control bench estop`: how long the E-STOP takes to be acknowledged when the arm is
//! the slow part. The console runs in-process on loopback, driving a `sim-robot` child process
//! that is either stopped (SIGSTOP: the kernel still accepts its connections, nothing answers)
//! or slow (every RTDE handshake reply 0.6 s late). Each round piles two new sessions on the arm
//! — their lanes wait for it, or sit in its handshake — then sends the E-STOP over a websocket
//! and times the acknowledgement.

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
                break;
            }
        }
        acks.push(sent.elapsed().as_secs_f64() * 1e3);
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    Ok(acks)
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
        });
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&figures)?);
    } else {
        for f in &figures {
            println!(
                "E-STOP acknowledged, robot {}: median {:.2} ms, p99 {:.2} ms, worst {:.2} ms over {} rounds",
                f.robot, f.ack_ms.p50, f.ack_ms.p99, f.ack_ms.max, f.rounds
            );
        }
    }
    // The lanes still waiting on the stopped arm would hold the runtime's shutdown; they are
    // retired and end by themselves.
    runtime.shutdown_background();
    Ok(())
}
