//! `shared-control bench serve`: the console under many viewers. Starts the server in-process on
//! a loopback port, plays a DRL-vs-MPC session on a built-in trace, connects N websocket
//! viewers, and measures (1) tick jitter: how far the interval between the metronome's frames
//! strays from the control period, and (2) tick-to-client latency: from the moment a frame is
//! published to the moment each viewer has read it.

use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use clap::Args;
use futures_util::StreamExt;
use serde::Serialize;
use shared_control::api::{self, Console};
use shared_control::config::{Controllers, embedded};
use shared_control::episode::TimingStats;
use tokio_tungstenite::tungstenite::Message;

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct ServeBenchArgs {
    /// Websocket viewers connected at once.
    #[arg(long, default_value_t = 50)]
    viewers: usize,
    /// Seconds measured (after a 1 s settling time).
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    /// Lanes of the played session, comma-separated.
    #[arg(long, default_value = "drl,mpc")]
    lanes: String,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct ServeBench {
    viewers: usize,
    seconds: f64,
    period_ms: f64,
    /// |interval between consecutive frames − period| at the server (ms).
    tick_jitter_ms: TimingStats,
    /// Frame published → read by a viewer (ms), over every frame of every viewer.
    latency_ms: TimingStats,
    frames_per_viewer_min: usize,
    frames_expected: usize,
}

/// What one viewer saw: (server time of the frame, local receive time since server start).
type Seen = Vec<(f64, f64)>;

async fn viewer(url: String, started: Instant, until: Instant) -> Result<Seen> {
    let (mut socket, _) = tokio_tungstenite::connect_async(&url)
        .await
        .context("viewer cannot connect")?;
    let mut seen = Vec::new();
    while Instant::now() < until {
        let Ok(Some(message)) = tokio::time::timeout(Duration::from_secs(1), socket.next()).await else {
            break;
        };
        let received = started.elapsed().as_secs_f64();
        if let Ok(Message::Text(text)) = message {
            let frame: serde_json::Value = serde_json::from_str(text.as_str()).context("frame is not JSON")?;
            if frame["type"] == "tick"
                && let Some(t) = frame["t"].as_f64()
            {
                seen.push((t, received));
            }
        }
    }
    Ok(seen)
}

pub fn run(args: &ServeBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let period = setup.period();
    let controllers = Controllers::new(&setup, None)?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let result = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
        let addr = listener.local_addr()?;
        let console: Arc<Console> = Console::start(controllers, embedded::URDF.to_owned())?;
        let started = console.started();
        tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
        let lanes: Vec<_> = args
            .lanes
            .split(',')
            .map(|s| s.trim().parse())
            .collect::<Result<_, String>>()
            .map_err(anyhow::Error::msg)?;
        let spec = api::session::SessionSpec {
            lanes,
            source: api::session::SourceSpec::Trace {
                id: "set1:0".to_owned(),
            },
            speed: 1.0,
        };
        let session_console = console.clone();
        tokio::task::spawn_blocking(move || session_console.start_session(spec)).await??;
        let settle = Instant::now() + Duration::from_secs(1);
        let until = settle + Duration::from_secs_f64(args.seconds);
        let url = format!("ws://{addr}/ws");
        let handles: Vec<_> = (0..args.viewers)
            .map(|_| tokio::spawn(viewer(url.clone(), started, until)))
            .collect();
        let mut all: Vec<Seen> = Vec::new();
        for h in handles {
            all.push(h.await??);
        }
        let settle_s = (settle - started).as_secs_f64();
        let mut latency = Vec::new();
        for seen in &all {
            latency.extend(
                seen.iter()
                    .filter(|(t, _)| *t >= settle_s)
                    .map(|(t, received)| (received - t) * 1e3),
            );
        }
        // Server-side jitter from the frames' own times (the first viewer saw them all).
        let times: Vec<f64> = all
            .first()
            .map(|s| s.iter().filter(|(t, _)| *t >= settle_s).map(|(t, _)| *t).collect())
            .unwrap_or_default();
        let jitter: Vec<f64> = times.windows(2).map(|w| ((w[1] - w[0]) - period).abs() * 1e3).collect();
        let min_frames = all
            .iter()
            .map(|s| s.iter().filter(|(t, _)| *t >= settle_s).count())
            .min()
            .unwrap_or(0);
        console.shutdown();
        Ok::<_, anyhow::Error>(ServeBench {
            viewers: args.viewers,
            seconds: args.seconds,
            period_ms: period * 1e3,
            tick_jitter_ms: TimingStats::from_samples(&jitter),
            latency_ms: TimingStats::from_samples(&latency),
            frames_per_viewer_min: min_frames,
            frames_expected: (args.seconds / period).floor() as usize,
        })
    })?;
    if args.json {
        println!("{}", serde_json::to_string(&result)?);
    } else {
        let (j, l) = (&result.tick_jitter_ms, &result.latency_ms);
        println!(
            "{} viewers, {} s, period {} ms",
            result.viewers, result.seconds, result.period_ms
        );
        println!(
            "tick jitter   mean {:.3} ms, p50 {:.3}, p99 {:.3}, max {:.3}",
            j.mean, j.p50, j.p99, j.max
        );
        println!(
            "latency       mean {:.3} ms, p50 {:.3}, p99 {:.3}, max {:.3}",
            l.mean, l.p50, l.p99, l.max
        );
        println!(
            "frames        at least {} per viewer of {} expected",
            result.frames_per_viewer_min, result.frames_expected
        );
    }
    Ok(())
}
