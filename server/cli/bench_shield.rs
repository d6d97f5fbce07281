//! `shared-control bench shield`: the safety shield's cost per call and what it achieves, on the
//! simulated arm ticked at 500 Hz (2 ms sub-steps): `direct` (which ignores obstacles) along the
//! trace through the box and along set1 traces, through the one episode loop, with and without
//! the shield under it; then the shield in the RTDE link, against a `sim-robot` of the
//! e-Series (500 Hz state packets) in real time: whether every packet is filtered as it comes.

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use shared_control::episode;
use shared_control::link::rtde::PacketFigures;
use shared_control::link::{FilterFigures, SimLink};
use shared_control::reference::synth::{self, TraceSet};
use shared_control::timing::MicrosHistogram;

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct ShieldBenchArgs {
    /// set1 traces to run (besides the one through the box).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(0..=100))]
    traces: u32,
    /// Sub-steps per control period (25: 2 ms at the 50 ms period, a 500 Hz arm).
    #[arg(long, default_value_t = 25, value_parser = clap::value_parser!(u32).range(1..=100))]
    substeps: u32,
    /// Seconds of `direct` over RTDE against an in-process `sim-robot --version 5.11.1` (500 Hz
    /// state packets), the shield at every packet; 0 skips it.
    #[arg(long, default_value_t = 60, value_parser = clap::value_parser!(u32).range(0..=3600))]
    rtde_seconds: u32,
    #[command(flatten)]
    setup: SetupArgs,
    /// Print the results as one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Case {
    name: String,
    /// Ticks with d_O ≤ 0 (exact geometry, as the reward measures it), and the smallest d_O.
    raw_collision_ticks: usize,
    raw_min_distance_m: Option<f64>,
    shielded_collision_ticks: usize,
    shielded_min_distance_m: Option<f64>,
    shield: FilterFigures,
}

#[derive(Serialize)]
struct Timing {
    calls: u64,
    mean_us: f64,
    p50_us: f64,
    p99_us: f64,
    p999_us: f64,
    max_us: f64,
}

#[derive(Serialize)]
struct ShieldBench {
    substeps: u32,
    cases: Vec<Case>,
    /// Every call (free-space ones pass through at once), upper bounds within 2.3 %.
    per_call: Timing,
    /// The shield at every RTDE state packet; `None` when skipped.
    rtde: Option<RtdeCase>,
}

/// `direct` along a set1 trace over RTDE, shielded at every state packet.
#[derive(Serialize)]
struct RtdeCase {
    seconds: f64,
    collision_ticks: usize,
    min_distance_m: Option<f64>,
    /// The shield's figures, and how the state stream kept up (received, missed, late, lines
    /// sent).
    shield: FilterFigures,
    packets: PacketFigures,
}

/// Runs `direct` for `seconds` on a `sim-robot` of the e-Series over RTDE, shielded.
fn over_rtde(setup: &shared_control::config::Setup, seconds: u32) -> Result<RtdeCase> {
    use shared_control::link::LinkSpec;
    use shared_control::link::rtde::RobotAddress;
    use shared_control::link::rtde::sim_robot::{SimRobot, SimRobotOptions};

    let any: std::net::SocketAddr = "127.0.0.1:0".parse()?;
    let robot = SimRobot::start(
        &setup.arm_setup(),
        &SimRobotOptions {
            rtde: any,
            dashboard: any,
            script: any,
            version: "5.11.1".parse().map_err(anyhow::Error::msg)?,
            reply_delay: std::time::Duration::ZERO,
        },
    )?;
    let spec = LinkSpec::Rtde(RobotAddress {
        host: "127.0.0.1".into(),
        rtde_port: robot.rtde.port(),
        script_port: robot.script.port(),
    });
    let mut link = setup.open_link(&spec, true, None)?;
    let trace = synth::generate(TraceSet::Set1, 2026, 0, f64::from(seconds));
    eprintln!("{} s over RTDE…", seconds);
    let log = episode::run_in_real_time(setup, &trace, &mut setup.plant().direct(), link.as_mut(), &mut |_| {})?;
    let (Some(shield), Some(packets)) = (log.summary.link_report.shield, log.summary.link_report.packets) else {
        anyhow::bail!("the RTDE link reported no shield figures");
    };
    Ok(RtdeCase {
        seconds: log.summary.duration_s,
        collision_ticks: log.summary.collisions,
        min_distance_m: log.summary.min_distance_m,
        shield,
        packets,
    })
}

pub fn run(args: &ShieldBenchArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let mut traces = vec![{
        let b = setup
            .scene
            .boxes
            .first()
            .ok_or_else(|| anyhow::anyhow!("the scene has no box to run through"))?;
        synth::through_box(&b.name, b.center, b.size)?
    }];
    for i in 0..args.traces {
        traces.push(synth::generate(TraceSet::Set1, 2026, i, 40.0));
    }
    let mut cases = Vec::new();
    let mut times = MicrosHistogram::default();
    for trace in &traces {
        eprintln!("{}…", trace.name());
        let mut controller = setup.plant().direct();
        let raw = episode::run(
            &setup,
            trace,
            &mut controller,
            &mut SimLink::at_home(&setup.arm_setup()),
            &mut |_| {},
        )?;
        let mut link = setup.shielded_link_substepped(args.substeps as usize);
        let shielded = episode::run(&setup, trace, &mut controller, &mut link, &mut |_| {})?;
        let shield = shielded
            .summary
            .link_report
            .shield
            .ok_or_else(|| anyhow::anyhow!("the shielded link reported no shield figures"))?;
        times.merge(&shield.call_times);
        cases.push(Case {
            name: trace.name().to_owned(),
            raw_collision_ticks: raw.summary.collisions,
            raw_min_distance_m: raw.summary.min_distance_m,
            shielded_collision_ticks: shielded.summary.collisions,
            shielded_min_distance_m: shielded.summary.min_distance_m,
            shield,
        });
    }
    let bench = ShieldBench {
        substeps: args.substeps,
        per_call: Timing {
            calls: times.count(),
            mean_us: times.mean_us(),
            p50_us: times.quantile_us(0.5),
            p99_us: times.quantile_us(0.99),
            p999_us: times.quantile_us(0.999),
            max_us: times.max_us(),
        },
        cases,
        rtde: (args.rtde_seconds > 0)
            .then(|| over_rtde(&setup, args.rtde_seconds))
            .transpose()?,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&bench)?);
        return Ok(());
    }
    let t = &bench.per_call;
    let solved: usize = bench.cases.iter().map(|c| c.shield.modified_substeps).sum();
    println!("shield benchmark: direct at {} sub-steps per period", bench.substeps);
    println!(
        "  per call   mean {:.1} µs  median {:.0}  p99 {:.0}  p99.9 {:.0}  worst {:.1}  ({solved} of {} calls solved the QP)",
        t.mean_us, t.p50_us, t.p99_us, t.p999_us, t.max_us, t.calls
    );
    let mm = |d: Option<f64>| d.map_or("–".to_owned(), |d| format!("{:.1} mm", d * 1000.0));
    for c in &bench.cases {
        println!(
            "  {:<24} raw {:>4} collision ticks (min d_O {}); shielded {} (min d_O {}, min h {}), {} sub-steps changed, {} relaxed, {} stopped",
            c.name,
            c.raw_collision_ticks,
            mm(c.raw_min_distance_m),
            c.shielded_collision_ticks,
            mm(c.shielded_min_distance_m),
            mm(c.shield.min_h_m),
            c.shield.modified_substeps,
            c.shield.relaxed_substeps,
            c.shield.stopped_substeps
        );
    }
    if let Some(r) = &bench.rtde {
        let (p, s) = (&r.packets, &r.shield);
        println!(
            "  over RTDE  {:.0} s at {} Hz: {} packets, {} missed, {} late, {} lines sent by the shield; handling mean {:.1} µs, worst {:.0}; shield per call p99 {} µs, worst {:.0}; {} collision ticks (min d_O {}), {} stopped",
            r.seconds,
            p.frequency_hz,
            p.packets,
            p.missed,
            p.late,
            p.lines_sent,
            p.handling_mean_us,
            p.handling_max_us,
            s.compute_p99_us,
            s.compute_max_us,
            r.collision_ticks,
            mm(r.min_distance_m),
            s.stopped_substeps,
        );
    }
    Ok(())
}
