//! `shared-control bench ramp`: a trace session never starts with a jump (issue 37). Each round
//! stands an in-process `sim-robot` at a random collision-free pose, points a console at it
//! (`serve --robot`'s path: one lane on a real-time link), starts a trace session over REST and
//! reads the first ticks off the websocket: the largest step of p_d from one tick to the next,
//! the first measured from where the tool stood, against the speed limit × τs.

use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Args;
use futures_util::StreamExt;
use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use shared_control::api::{self, Console, ConsoleOptions};
use shared_control::config::{Setup, embedded};
use shared_control::control::Controllers;
use shared_control::episode::TimingStats;
use shared_control::link::LinkSpec;
use shared_control::link::rtde::RobotAddress;
use shared_control::link::rtde::sim_robot::{SimRobot, SimRobotOptions};
use shared_control::live::station::StationOptions;
use shared_control::robot::JointVector;
use tokio_tungstenite::tungstenite::Message;

use super::setup::{PolicyArgs, SetupArgs};

#[derive(Args, Debug)]
pub struct RampBenchArgs {
    /// Sessions started, each from a random pose.
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    sessions: u32,
    /// Ticks read from each session.
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u32).range(2..=10_000))]
    ticks: u32,
    /// Seed of the random poses.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    #[command(flatten)]
    policies: PolicyArgs,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct RampFigures {
    sessions: u32,
    ticks_per_session: u32,
    /// max_speed × τs (m): the most a reference may move in a tick.
    limit_m: f64,
    /// Per session, the largest step of p_d between ticks (the first from the tool) (m).
    largest_step_m: TimingStats,
    /// The first tick's p_d from the tool, per session (m).
    first_step_m: TimingStats,
    /// The trace's first sample from the tool, per session (m): the jump there would have been.
    start_distance_m: TimingStats,
    /// Sessions whose largest step exceeded the limit by more than 1 mm.
    over_limit: usize,
    /// Sessions that reported "moving to the start" on their first tick.
    approaching_first: usize,
}

/// A pose whose every link is clear of the scene by 5 cm and whose tool is inside the
/// reference workspace.
fn random_pose(setup: &Setup, rng: &mut ChaCha8Rng) -> Result<JointVector> {
    let limits = setup.arm.limits();
    let targets = setup.params.targets;
    for _ in 0..10_000 {
        let mut q = setup.params.episode.home;
        for i in 0..q.len() {
            let spread = if i < 3 { 1.2 } else { 1.5 };
            q[i] = (q[i] + rng.random_range(-spread..spread)).clamp(limits.lower[i], limits.upper[i]);
        }
        let tool = setup.arm.tool_position(&q);
        let clear = setup.clearance.min_distance(&setup.arm.pose(&q)) > 0.05;
        if clear && (tool - targets.workspace_center).norm() < targets.workspace_radius_m {
            return Ok(q);
        }
    }
    bail!("no clear random pose found in 10 000 draws")
}

/// POSTs `body` (JSON) to `path` and returns the response's body.
fn post(addr: std::net::SocketAddr, path: &str, body: &str) -> Result<String> {
    use std::io::{Read, Write};
    let mut stream = std::net::TcpStream::connect(addr)?;
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    write!(
        stream,
        "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )?;
    let mut response = String::new();
    stream.read_to_string(&mut response)?;
    let (head, body) = response
        .split_once("\r\n\r\n")
        .with_context(|| format!("not an HTTP response: {response}"))?;
    if !head.starts_with("HTTP/1.1 2") {
        bail!("POST {path}: {head}: {body}");
    }
    Ok(body.to_owned())
}

fn point(value: &serde_json::Value) -> Option<Point3<f64>> {
    let v = value.as_array()?;
    Some(Point3::new(
        v.first()?.as_f64()?,
        v.get(1)?.as_f64()?,
        v.get(2)?.as_f64()?,
    ))
}

/// One session from `q`: (largest step, first step, start distance, approaching at first).
async fn one_session(
    setup: &Setup,
    controllers: &Controllers,
    q: JointVector,
    ticks: u32,
) -> Result<(f64, f64, f64, bool)> {
    let arm_setup = shared_control::link::ArmSetup {
        home: q,
        ..setup.arm_setup()
    };
    let any = "127.0.0.1:0".parse()?;
    let robot = SimRobot::start(
        &arm_setup,
        &SimRobotOptions {
            rtde: any,
            dashboard: any,
            script: any,
            version: "5.11.1.108318".parse().map_err(anyhow::Error::msg)?,
            reply_delay: Duration::ZERO,
        },
    )
    .context("cannot start the simulated robot")?;
    let options = ConsoleOptions {
        station: StationOptions {
            robot: LinkSpec::Rtde(RobotAddress {
                host: "127.0.0.1".into(),
                rtde_port: robot.rtde.port(),
                script_port: robot.script.port(),
            }),
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    let console: Arc<Console> =
        Console::start_with(setup.clone(), controllers.clone(), embedded::URDF.to_owned(), options)?;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
    let addr = listener.local_addr()?;
    let server = tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
    let (mut socket, _) = tokio_tungstenite::connect_async(format!("ws://{addr}/ws")).await?;
    let tool = setup.arm.tool_position(&q);
    let response = tokio::task::spawn_blocking(move || {
        post(
            addr,
            "/api/sessions",
            r#"{"lanes":["mpc"],"source":{"kind":"trace","id":"set1:0"}}"#,
        )
    })
    .await??;
    let id = serde_json::from_str::<serde_json::Value>(&response)?["id"]
        .as_u64()
        .with_context(|| format!("POST /api/sessions: {response}"))?;
    let first_sample = shared_control::live::traces::builtin("set1:0")
        .context("no built-in trace set1:0")?
        .position_at(0.0);
    let deadline = Instant::now() + Duration::from_secs(30);
    let (mut last, mut largest, mut first, mut approaching) = (tool, 0.0f64, None, false);
    let mut read = 0;
    while read < ticks {
        let message = tokio::time::timeout_at(deadline.into(), socket.next())
            .await
            .context("the session sent no ticks for 30 s")?
            .context("the websocket closed")??;
        let Message::Text(text) = message else { continue };
        let frame: serde_json::Value = serde_json::from_str(&text)?;
        if frame["type"] != "tick" || frame["session"]["id"].as_u64() != Some(id) {
            continue;
        }
        let p_d = point(&frame["p_d"]).context("a tick without p_d")?;
        // Ticks before the lane reported where the arm stands (while it connects) show the
        // lane's placeholder pose, held: the ramp starts from the first that shows the arm.
        let lane_tool = point(&frame["lanes"][0]["p_e"]).context("a lane without p_e")?;
        if first.is_none() && (lane_tool - tool).norm() > 1e-3 {
            continue;
        }
        if first.is_none() {
            first = Some((p_d - tool).norm());
            approaching = frame["session"]["approaching"] == true;
        }
        largest = largest.max((p_d - last).norm());
        last = p_d;
        read += 1;
    }
    console.shutdown();
    server.abort();
    robot.shutdown();
    Ok((largest, first.unwrap_or(0.0), (first_sample - tool).norm(), approaching))
}

pub fn run(args: &RampBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let controllers = setup.controllers(&args.policies.dirs())?;
    let mut rng = ChaCha8Rng::seed_from_u64(args.seed);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let (mut largest, mut first, mut start) = (Vec::new(), Vec::new(), Vec::new());
    let mut approaching_first = 0;
    let limit = setup.params.targets.max_step(setup.period());
    for i in 0..args.sessions {
        let q = random_pose(&setup, &mut rng)?;
        let (l, f, s, a) = runtime
            .block_on(one_session(&setup, &controllers, q, args.ticks))
            .with_context(|| format!("session {i}"))?;
        largest.push(l);
        first.push(f);
        start.push(s);
        approaching_first += usize::from(a);
        eprintln!(
            "session {i}: start {:.3} m from the trace, largest step {:.2} mm",
            s,
            l * 1e3
        );
    }
    let figures = RampFigures {
        sessions: args.sessions,
        ticks_per_session: args.ticks,
        limit_m: limit,
        over_limit: largest.iter().filter(|l| **l > limit + 1e-3).count(),
        largest_step_m: TimingStats::from_samples(&largest),
        first_step_m: TimingStats::from_samples(&first),
        start_distance_m: TimingStats::from_samples(&start),
        approaching_first,
    };
    if args.json {
        println!("{}", serde_json::to_string(&figures)?);
    } else {
        let mm = |s: &TimingStats| format!("median {:.2} mm, worst {:.2} mm", s.p50 * 1e3, s.max * 1e3);
        println!("trace-start ramp over {} sessions from random poses", figures.sessions);
        println!("  limit (max speed × τs)   {:.2} mm", limit * 1e3);
        println!("  largest p_d step         {}", mm(&figures.largest_step_m));
        println!("  first p_d from the tool  {}", mm(&figures.first_step_m));
        println!(
            "  tool to the trace start  median {:.3} m, worst {:.3} m",
            figures.start_distance_m.p50, figures.start_distance_m.max
        );
        println!("  sessions over the limit + 1 mm: {}", figures.over_limit);
        println!(
            "  sessions moving to the start at their first tick: {}",
            figures.approaching_first
        );
    }
    Ok(())
}
