//! `shared-control bench serve`: the console under load. Starts the server in-process on a
//! loopback port with a DRL-vs-MPC session, connects N websocket viewers and, by default, an
//! operator who drives the live session by streaming targets (along a built-in trace) at 60 Hz,
//! and measures (1) tick jitter: how far the interval between two of the metronome's ticks
//! strays from the loop's period (`[live] rate_hz`), as the metronome measures it, (2)
//! frame-to-client latency: from the moment a frame is published (at most 60 a second) to the
//! moment each viewer has read it, (3) ticks missed by the lanes and frames lost, and (4) the
//! process's memory.

use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use clap::Args;
use futures_util::StreamExt;
use serde::Serialize;
use shared_control::api::{self, Console};
use shared_control::config::embedded;
use shared_control::episode::TimingStats;
use tokio_tungstenite::tungstenite::Message;

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct ServeBenchArgs {
    /// Websocket viewers connected at once.
    #[arg(long, default_value_t = 100)]
    viewers: usize,
    /// Live targets per second from an operator driving the session (0: no operator; the
    /// session then plays the trace).
    #[arg(long, default_value_t = 60.0)]
    operator_hz: f64,
    /// Seconds measured (after a 1 s settling time).
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    /// Lanes of the played session, comma-separated.
    #[arg(long, default_value = "drl,mpc")]
    lanes: String,
    /// The live loop's rate (default `[live] rate_hz`, 500 Hz).
    #[arg(long, value_name = "HZ")]
    rate_hz: Option<f64>,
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
    /// |interval between consecutive ticks − period| at the server (ms).
    tick_jitter_ms: TimingStats,
    /// Frame published → read by a viewer (ms), over every frame of every viewer.
    latency_ms: TimingStats,
    frames_per_viewer_min: usize,
    frames_expected: usize,
    /// Gaps in the tick numbers the first viewer saw (frames the server did not send).
    frames_lost: u64,
    /// Ticks the lanes missed because they were still busy (summed over lanes).
    missed_ticks: u64,
    operator_hz: f64,
    /// Targets the operator sent, and error replies it got.
    operator_targets: usize,
    operator_errors: usize,
    /// Resident memory at the end, and its peak (MB; Linux).
    rss_mb: Option<f64>,
    peak_rss_mb: Option<f64>,
}

/// A `/proc/self/status` field in MB (`VmRSS`, `VmHWM`).
fn memory_mb(field: &str) -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// The operator: streams targets along `trace` at `hz` until `until`; returns (sent, errors).
async fn operator(
    url: String,
    trace: shared_control::reference::Trace,
    hz: f64,
    until: Instant,
) -> Result<(usize, usize)> {
    use futures_util::SinkExt;
    let (socket, _) = tokio_tungstenite::connect_async(&url)
        .await
        .context("operator cannot connect")?;
    let (mut tx, mut rx) = socket.split();
    let errors = tokio::spawn(async move {
        let mut errors = 0;
        while let Some(Ok(message)) = rx.next().await {
            if let Message::Text(text) = message
                && serde_json::from_str::<serde_json::Value>(text.as_str()).is_ok_and(|v| v["type"] == "error")
            {
                errors += 1;
            }
        }
        errors
    });
    let start = Instant::now();
    let mut every = tokio::time::interval(Duration::from_secs_f64(1.0 / hz));
    let mut sent = 0;
    while Instant::now() < until {
        every.tick().await;
        let p = trace.position_at(start.elapsed().as_secs_f64() % trace.duration());
        let message = serde_json::json!({ "type": "target", "p": [p.x, p.y, p.z] }).to_string();
        tx.send(Message::text(message)).await.context("operator send")?;
        sent += 1;
    }
    tx.close().await.ok();
    let errors = tokio::time::timeout(Duration::from_secs(2), errors)
        .await
        .ok()
        .and_then(Result::ok)
        .unwrap_or(0);
    Ok((sent, errors))
}

/// What one viewer saw: (server time of the frame, local receive time since server start, tick
/// number, missed ticks summed over the lanes).
type Seen = Vec<(f64, f64, u64, u64)>;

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
                let k = frame["k"].as_u64().unwrap_or(0);
                let missed = frame["lanes"]
                    .as_array()
                    .map_or(0, |lanes| lanes.iter().filter_map(|l| l["missed_ticks"].as_u64()).sum());
                seen.push((t, received, k, missed));
            }
        }
    }
    Ok(seen)
}

pub fn run(args: &ServeBenchArgs) -> Result<()> {
    let mut setup = args.setup.load()?;
    if let Some(rate) = args.rate_hz {
        setup = setup.with_live_rate(rate).context("--rate-hz")?;
    }
    let period = setup.live().period();
    let stride = shared_control::live::viewer_stride(period);
    let controllers = setup.controllers(&Default::default())?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let result = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
        let addr = listener.local_addr()?;
        // Every viewer comes from loopback, one address: its seats (a quarter of the websockets)
        // must hold them all, and the operator.
        let options = api::ConsoleOptions {
            limits: api::ListenerLimits {
                max_connections: 4 * (args.viewers + 2) + 16,
                ..Default::default()
            },
            ..Default::default()
        };
        let console: Arc<Console> =
            Console::start_with(setup.clone(), controllers, embedded::URDF.to_owned(), options)?;
        let started = console.station().started();
        tokio::spawn(api::serve(console.clone(), listener, std::future::pending()));
        let lanes: Vec<_> = args
            .lanes
            .split(',')
            .map(|s| s.trim().parse())
            .collect::<Result<_, String>>()
            .map_err(anyhow::Error::msg)?;
        let live = args.operator_hz > 0.0;
        let spec = shared_control::live::SessionSpec {
            lanes,
            source: if live {
                shared_control::live::SourceSpec::Live
            } else {
                shared_control::live::SourceSpec::Trace {
                    id: "set1:0".to_owned(),
                }
            },
            speed: 1.0,
            shield: None,
            profile: None,
        };
        let session_console = console.clone();
        tokio::task::spawn_blocking(move || session_console.station().start_session(spec)).await??;
        let settle = Instant::now() + Duration::from_secs(1);
        let until = settle + Duration::from_secs_f64(args.seconds);
        let jitter_console = console.clone();
        let jitter = tokio::spawn(async move {
            let take = |console: &Console| {
                console
                    .station()
                    .with_session(0, |s| Ok(s.take_tick_jitter()))
                    .unwrap_or_default()
            };
            tokio::time::sleep_until(settle.into()).await;
            take(&jitter_console);
            tokio::time::sleep_until(until.into()).await;
            take(&jitter_console)
        });
        let url = format!("ws://{addr}/ws");
        let handles: Vec<_> = (0..args.viewers)
            .map(|_| tokio::spawn(viewer(url.clone(), started, until)))
            .collect();
        let driver = live.then(|| {
            let trace = shared_control::reference::synth::generate(
                shared_control::reference::synth::TraceSet::Set1,
                2026,
                0,
                40.0,
            );
            tokio::spawn(operator(url.clone(), trace, args.operator_hz, until))
        });
        let mut all: Vec<Seen> = Vec::new();
        for h in handles {
            all.push(h.await??);
        }
        let (operator_targets, operator_errors) = match driver {
            Some(h) => h.await??,
            None => (0, 0),
        };
        let settle_s = (settle - started).as_secs_f64();
        let mut latency = Vec::new();
        for seen in &all {
            latency.extend(
                seen.iter()
                    .filter(|(t, ..)| *t >= settle_s)
                    .map(|(t, received, ..)| (received - t) * 1e3),
            );
        }
        // Server-side jitter from the frames' own times (the first viewer saw them all).
        let first: Vec<_> = all
            .first()
            .map(|s| s.iter().filter(|(t, ..)| *t >= settle_s).copied().collect())
            .unwrap_or_default();
        // A frame waits up to a stride for the lanes to finish their tick; a longer gap is frames
        // the server did not send.
        let frames_lost = first
            .windows(2)
            .map(|w| (w[1].2.saturating_sub(w[0].2) / stride).saturating_sub(1))
            .sum();
        let missed_ticks = match (first.first(), first.last()) {
            (Some(a), Some(b)) => b.3.saturating_sub(a.3),
            _ => 0,
        };
        let jitter = jitter.await?;
        let min_frames = all
            .iter()
            .map(|s| s.iter().filter(|(t, ..)| *t >= settle_s).count())
            .min()
            .unwrap_or(0);
        console.shutdown();
        Ok::<_, anyhow::Error>(ServeBench {
            viewers: args.viewers,
            seconds: args.seconds,
            period_ms: period * 1e3,
            tick_jitter_ms: TimingStats {
                mean: jitter.mean_us() / 1e3,
                p50: jitter.quantile_us(0.5) / 1e3,
                p99: jitter.quantile_us(0.99) / 1e3,
                max: jitter.max_us() / 1e3,
            },
            latency_ms: TimingStats::from_samples(&latency),
            frames_per_viewer_min: min_frames,
            frames_expected: (args.seconds / (period * stride as f64)).floor() as usize,
            frames_lost,
            missed_ticks,
            operator_hz: args.operator_hz,
            operator_targets,
            operator_errors,
            rss_mb: memory_mb("VmRSS:"),
            peak_rss_mb: memory_mb("VmHWM:"),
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
            "frames        at least {} per viewer of {} expected; {} lost, {} ticks missed by the lanes",
            result.frames_per_viewer_min, result.frames_expected, result.frames_lost, result.missed_ticks
        );
        if result.operator_hz > 0.0 {
            println!(
                "operator      {} targets at {} Hz, {} errors",
                result.operator_targets, result.operator_hz, result.operator_errors
            );
        }
        if let (Some(rss), Some(peak)) = (result.rss_mb, result.peak_rss_mb) {
            println!("memory        {rss:.0} MB resident, {peak:.0} MB peak");
        }
    }
    Ok(())
}
