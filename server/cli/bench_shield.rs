//! `shared-control bench shield`: the safety shield's cost per call and what it achieves, on the
//! simulated arm ticked at 500 Hz (2 ms sub-steps): `direct` (which ignores obstacles) along the
//! trace through the box and along set1 traces, through the one episode loop, with and without
//! the shield under it; then the shield in the RTDE link, against a `sim-robot` of the
//! e-Series (500 Hz state packets) in real time: whether every packet is filtered as it comes;
//! and the shield alone in a crowded scene ([`crowded`]): `--boxes` boxes around the arm (the
//! scene limit, 16, by default), standing still and moving, every sphere–obstacle pair a barrier
//! row (with the fine cover, 23 × 17 = 391 barrier rows and 12 bounds: over 400 rows a call),
//! at random poses and commands.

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
    /// Boxes of the crowded scene (0 skips it; at most the scene limit).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(0..=16))]
    boxes: u32,
    /// Shield calls timed in each case of the crowded scene (boxes standing and moving; the
    /// shield driving the arm, and every call at random).
    #[arg(long, default_value_t = 20_000, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    crowded_calls: u32,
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
    /// The shield alone in the crowded scene, its boxes standing still and moving.
    crowded: Vec<CrowdedCase>,
}

/// The shield in a scene of many boxes, every pair a row.
#[derive(Serialize)]
struct CrowdedCase {
    name: String,
    boxes: usize,
    moving: bool,
    /// The shield drove the arm (each command the last one's successor) or every call was drawn
    /// at random.
    driven: bool,
    calls: usize,
    /// Barrier rows per call (obstacle pairs; the 12 speed bounds besides): mean and least.
    rows_mean: f64,
    rows_min: usize,
    /// Of those, the rows that may bind within the call's speed box, which the QP solves with
    /// (the others are redundant there): mean per call that solved the QP.
    qp_rows_mean: f64,
    /// Calls that solved the QP (the others met every row as they were), relaxed, stopped.
    solved: usize,
    relaxed: usize,
    stopped: usize,
    /// The least clearance h of the shield's model over the calls (m): negative is a collision.
    min_h_m: f64,
    /// Time per call (µs).
    per_call: shared_control::episode::TimingStats,
}

/// Crowded calls made untimed before the timed cases.
const WARM_UP_CALLS: usize = 5000;
/// Calls per driven episode (1 s at 500 Hz), after which the arm starts again elsewhere and the
/// boxes where they were.
const DRIVEN_EPISODE_CALLS: usize = 500;
/// A driven episode's nominal command changes this often (calls; 0.25 s): a fresh random speed
/// per joint, up to its limit, whatever is in the way.
const DRIVEN_COMMAND_CALLS: usize = 125;
/// Where a driven episode starts: clear of every box by this much (m), so that standing still
/// meets even a moving box's barrier (its margin grows by the way it covers in the lead time).
const DRIVEN_START_CLEARANCE_M: f64 = 0.25;
/// Poses drawn for a driven start before the clearest of them is taken.
const DRIVEN_START_ATTEMPTS: usize = 2000;

/// `calls` shield calls among `boxes` boxes placed around the arm (moving at 0.3 m/s when
/// `moving`), with the activation distance so large that every pair is a row. `driven`: the
/// shield drives the arm at 500 Hz, the nominal command a random one that ignores the boxes,
/// each filtered command the next call's last command (what a real arm's calls are). Otherwise
/// each call at random: joint positions clear of every obstacle by the barrier's margin,
/// nominal commands up to the speed limits, last commands within one acceleration step of them —
/// most of them an arm arriving too fast to stop, the relaxed QP's worst case.
fn crowded(
    setup: &shared_control::config::Setup,
    boxes: usize,
    moving: bool,
    driven: bool,
    calls: usize,
) -> Result<CrowdedCase> {
    use nalgebra::{Point3, Vector3};
    use rand::{Rng, SeedableRng};
    use shared_control::robot::JointVector;
    use shared_control::scene::{BoxObstacle, Scene};
    use shared_control::shield::{Shield, Verdict};

    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2026);
    let mut scene: Scene = (*setup.scene).clone();
    scene.boxes = (0..boxes)
        .map(|i| {
            // On a ring around the base, at three heights, 10 cm cubes.
            let angle = i as f64 / boxes.max(1) as f64 * std::f64::consts::TAU;
            let radius = 0.45 + 0.1 * (i % 3) as f64;
            let velocity = if moving {
                Vector3::new(-angle.sin(), angle.cos(), 0.0) * 0.3
            } else {
                Vector3::zeros()
            };
            BoxObstacle {
                name: format!("crowd-{i}"),
                center: Point3::new(radius * angle.cos(), radius * angle.sin(), 0.15 + 0.2 * (i % 3) as f64),
                size: Vector3::new(0.1, 0.1, 0.1),
                velocity,
                path: None,
            }
        })
        .collect();
    // Through the parser, so that the scene meets every limit a user's would.
    let scene = Scene::parse(&serde_json::to_string(&scene)?, "crowded scene")?;
    let mut params = setup.params.shield;
    params.activation_m = 100.0;
    let mut shield = Shield::new(
        setup.arm.clone(),
        setup.shield_cover.clone(),
        std::sync::Arc::new(scene.clone()),
        params,
    );
    shield.set_scene(&scene.at(0.0));
    let limits = setup.arm.limits().clone();
    let dt = 0.002;
    let mut draw_pose = || {
        JointVector::from_fn(|i, _| {
            rng.random_range(limits.lower[i].max(-std::f64::consts::PI)..limits.upper[i].min(std::f64::consts::PI))
        })
    };
    // The first drawn pose clear by `clearance`, or the clearest of `attempts` (a driven start
    // among 16 boxes is not always that clear).
    let mut random_pose = |shield: &mut Shield, clearance: f64, attempts: usize| {
        let mut best = (f64::NEG_INFINITY, JointVector::zeros());
        for attempt in 0.. {
            let q = draw_pose();
            let h = shield.min_clearance(&q);
            if h > best.0 {
                best = (h, q);
            }
            if h > clearance || (attempt >= attempts && best.0 > 0.0) {
                break;
            }
        }
        best.1
    };
    let mut commands = rand_chacha::ChaCha8Rng::seed_from_u64(2027);
    let random_command = |commands: &mut rand_chacha::ChaCha8Rng| {
        JointVector::from_fn(|i, _| commands.random_range(-1.0..1.0) * limits.velocity[i])
    };
    let (mut times, mut rows) = (Vec::with_capacity(calls), Vec::with_capacity(calls));
    let (mut solved, mut relaxed, mut stopped, mut qp_rows) = (0, 0, 0, 0);
    let mut min_h = f64::INFINITY;
    let (mut q, mut u_nom, mut u_prev) = (JointVector::zeros(), JointVector::zeros(), JointVector::zeros());
    for call in 0..calls {
        if driven {
            if call % DRIVEN_EPISODE_CALLS == 0 {
                shield.set_scene(&scene.at(0.0));
                q = random_pose(&mut shield, DRIVEN_START_CLEARANCE_M, DRIVEN_START_ATTEMPTS);
                u_prev = JointVector::zeros();
            }
            if call % DRIVEN_COMMAND_CALLS == 0 {
                u_nom = random_command(&mut commands);
            }
        } else {
            // A pose clear of every box and the table by the barrier's margin (an arm the
            // shield has kept safe so far).
            q = random_pose(&mut shield, params.margin_m, usize::MAX);
            u_nom = random_command(&mut commands);
            u_prev = JointVector::from_fn(|i, _| {
                let step = limits.acceleration[i] * dt;
                (u_nom[i] + commands.random_range(-step..step)).clamp(-limits.velocity[i], limits.velocity[i])
            });
        }
        let started = std::time::Instant::now();
        let out = shield.filter(&q, &u_nom, &u_prev, dt);
        times.push(started.elapsed().as_secs_f64() * 1e6);
        rows.push(out.constraints.saturating_sub(12));
        min_h = min_h.min(out.min_h);
        match out.verdict {
            Verdict::Filtered | Verdict::Relaxed | Verdict::Stopped => {
                solved += 1;
                qp_rows += shield.qp_rows();
                relaxed += usize::from(out.verdict == Verdict::Relaxed);
                stopped += usize::from(out.verdict == Verdict::Stopped);
            }
            Verdict::Free | Verdict::Checked => {}
        }
        if driven {
            q += out.u * dt;
            u_prev = out.u;
            shield.age_scene(dt);
        }
    }
    Ok(CrowdedCase {
        name: format!(
            "{}, {}",
            if moving { "moving boxes" } else { "boxes standing" },
            if driven { "driven" } else { "random calls" }
        ),
        boxes,
        moving,
        driven,
        calls,
        rows_mean: rows.iter().sum::<usize>() as f64 / calls.max(1) as f64,
        rows_min: rows.iter().copied().min().unwrap_or(0),
        qp_rows_mean: qp_rows as f64 / solved.max(1) as f64,
        solved,
        relaxed,
        stopped,
        min_h_m: min_h,
        per_call: shared_control::episode::TimingStats::from_samples(&times),
    })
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
        crowded: if args.boxes > 0 {
            eprintln!("crowded scene: {} boxes…", args.boxes);
            // Untimed first: the first case of a process ran a third slower than the same
            // case after it.
            crowded(&setup, args.boxes as usize, false, true, WARM_UP_CALLS)?;
            [(false, true), (true, true), (false, false), (true, false)]
                .into_iter()
                .map(|(moving, driven)| {
                    crowded(&setup, args.boxes as usize, moving, driven, args.crowded_calls as usize)
                })
                .collect::<Result<_>>()?
        } else {
            Vec::new()
        },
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
    for c in &bench.crowded {
        let t = &c.per_call;
        println!(
            "  crowded, {} {:<28} {} calls, {:.0} barrier rows per call (least {}), {:.1} in the QP: mean {:.1} µs  median {:.1}  p99 {:.1}  worst {:.1}; {} solved the QP, {} relaxed, {} stopped; least h {}",
            c.boxes,
            c.name,
            c.calls,
            c.rows_mean,
            c.rows_min,
            c.qp_rows_mean,
            t.mean,
            t.p50,
            t.p99,
            t.max,
            c.solved,
            c.relaxed,
            c.stopped,
            mm(Some(c.min_h_m)),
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
