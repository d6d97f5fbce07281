//! `shared-control run`: one controller, one trace, the simulated arm; prints the summary
//! (`--json`: the machine-readable contract) and optionally writes `summary.json` and
//! `steps.csv`.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use shared_control::config::{PolicyDirs, Profile, Setup};
use shared_control::control::ControllerKind;
use shared_control::episode::{self, EpisodeLog, FREE_SPACE_M, StepRecord, Summary};
use shared_control::link::{LinkSpec, RobotLink, SimLink};
use shared_control::record::{RecordedLane, Recording, RecordingTarget};

use super::setup::{PolicyArgs, RobotArgs, Ros2Args, SetupArgs, Switch, TraceArgs};

#[derive(Args, Debug)]
pub struct RunArgs {
    /// Which controller drives the arm: drl, drl-scene, mpc, direct or hybrid.
    #[arg(long, default_value_t = ControllerKind::Direct)]
    pub controller: ControllerKind,
    #[command(flatten)]
    pub trace: TraceArgs,
    #[command(flatten)]
    pub setup: SetupArgs,
    #[command(flatten)]
    pub policies: PolicyArgs,
    /// MPC: QPs per tick (1 = real-time iteration, more = SQP towards convergence).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..=100))]
    pub mpc_iterations: Option<u32>,
    /// With `--robot`, the episode runs on that arm in real time, from wherever it stands.
    #[command(flatten)]
    pub robot: RobotArgs,
    /// Also publish the episode on a ROS 2 graph as it runs: /joint_states (unless the arm is
    /// on the graph already), the tool pose and the scene, as `serve --ros2` does.
    #[command(flatten)]
    pub ros2: Ros2Args,
    /// Write summary.json and steps.csv into this directory (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,
    /// Write a Rerun recording of the episode to this file (open it with `rerun FILE.rrd`).
    #[arg(long, value_name = "FILE.rrd")]
    pub record: Option<PathBuf>,
    /// The safety shield between the controller and the arm, filtering every 2 ms sub-step of
    /// the simulated arm or every state packet of a real one. On by default with `--robot`;
    /// off on the simulator, so that the paper's numbers stay what they are.
    #[arg(long, value_enum)]
    pub shield: Option<Switch>,
    /// Print the summary as one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &RunArgs) -> Result<()> {
    // A real arm is driven by an operator: the operator's profile unless told otherwise.
    let spec = args.robot.link()?;
    let mut setup = args.robot.for_the_arm(args.setup.load_or(if spec.is_real_time() {
        Profile::Teleop
    } else {
        Profile::Paper
    })?)?;
    if let Some(k) = args.mpc_iterations {
        setup.params.mpc.sqp_iterations = k as usize;
    }
    let trace = args.trace.trace()?;
    let mut recording = match &args.record {
        Some(path) => Some(
            Recording::create(
                path,
                &RecordingTarget::new(format!("{}/{}", args.controller, trace.name()))
                    .named(format!("{} on {}", args.controller, trace.name()))
                    .with("controllers", args.controller)
                    .with("reference", format!("trace {}", trace.name()))
                    .of_setup(&setup),
                &setup,
                &RecordedLane::of(&[(args.controller.to_string(), args.controller)]),
            )
            .with_context(|| format!("--record {}", path.display()))?,
        ),
        None => None,
    };
    #[cfg(feature = "ros2")]
    let mut graph = match args.ros2.ros2.then(|| args.robot.graph.options()).transpose()? {
        Some(options) => {
            let (context, mut node) = options.node()?;
            let on_graph = args.robot.robot.as_deref() == Some("ros2");
            let topics = shared_control::api::ros2::ArmTopics::create(&mut node, &options, !on_graph)?;
            Some((topics, node, context))
        }
        None => None,
    };
    #[cfg(not(feature = "ros2"))]
    if args.ros2.ros2 {
        anyhow::bail!("--ros2 needs a build with the cargo feature `ros2`");
    }
    #[cfg(feature = "ros2")]
    let mut box_centers = Vec::with_capacity(setup.scene.boxes.len());
    // A recording that fails mid-episode does not stop the arm; the error is reported at the end.
    let mut record_error = None;
    let mut on_step = |step: &StepRecord| {
        #[cfg(feature = "ros2")]
        if let Some((topics, _, _)) = graph.as_mut() {
            // Where each box is at the step, into one buffer: no scene is cloned on the loop's path.
            box_centers.clear();
            box_centers.extend(setup.scene.boxes.iter().map(|b| b.placement_at(step.t).0));
            let at = shared_control::api::ros2::ArmInstant {
                q: &step.q,
                qd: &step.qd,
                p_d: step.p_d,
                box_centers: &box_centers,
            };
            let header = shared_control::ros2::msgs::Header::now(shared_control::api::ros2::BASE_FRAME);
            topics.publish(&setup.arm, &setup.scene, &at, &header, std::time::Instant::now());
        }
        if let Some(r) = recording.as_mut()
            && record_error.is_none()
            && let Err(e) = r.lane_step(0, step)
        {
            record_error = Some(e);
        }
    };
    let controllers = setup.controllers(&args.policies.dirs())?;
    // On the simulator the result must not depend on the machine's load; on a real arm every
    // command must be in time for its tick.
    let shielded = args
        .shield
        .unwrap_or(if spec.is_real_time() { Switch::On } else { Switch::Off })
        == Switch::On;
    let mut link: Box<dyn RobotLink> = setup.open_link(&spec, shielded, None).with_context(|| match &spec {
        LinkSpec::Sim => "cannot start the simulated arm".to_owned(),
        real => format!("cannot drive the arm{}", real.whereabouts()),
    })?;
    let log = if spec.is_real_time() {
        // The arm stands wherever it stands: the episode's reference first sweeps from its tool
        // to the trace's first sample at the reference speed limit, so no tick asks for a jump.
        let mut controller = controllers.build_real_time(args.controller);
        episode::run_in_real_time(&setup, &trace, controller.as_mut(), link.as_mut(), &mut on_step)?
    } else {
        let mut controller = controllers.build(args.controller);
        episode::run(&setup, &trace, controller.as_mut(), link.as_mut(), &mut on_step)?
    };
    // The episode's figures are written and printed whatever became of the recording; a
    // recording that failed (a full disk, say) is reported after them.
    let recorded = match (record_error, recording) {
        (Some(e), _) => Err(anyhow::Error::new(e).context("the recording is incomplete")),
        (None, Some(r)) => r.finish().context("cannot finish the recording"),
        (None, None) => Ok(()),
    };

    if let Some(dir) = &args.out {
        write_outputs(dir, &log)?;
    }
    let mut stdout = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer(&mut stdout, &log.summary)?;
        writeln!(stdout)?;
    } else {
        print_summary(&mut stdout, &log.summary)?;
    }
    recorded
}

/// One episode of `kind` along `trace` on the simulated arm, from the home configuration.
pub fn simulate(
    setup: &Setup,
    kind: ControllerKind,
    policies: &PolicyDirs,
    trace: &shared_control::reference::Trace,
) -> Result<EpisodeLog> {
    let mut controller = setup.controllers(policies)?.build(kind);
    Ok(episode::run(
        setup,
        trace,
        controller.as_mut(),
        &mut SimLink::at_home(&setup.arm_setup()),
        &mut |_| {},
    )?)
}

fn write_outputs(dir: &Path, log: &EpisodeLog) -> Result<()> {
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let summary_path = dir.join("summary.json");
    fs::write(&summary_path, serde_json::to_string_pretty(&log.summary)? + "\n")
        .with_context(|| format!("cannot write {}", summary_path.display()))?;
    let steps_path = dir.join("steps.csv");
    let file = fs::File::create(&steps_path).with_context(|| format!("cannot write {}", steps_path.display()))?;
    write_steps_csv(std::io::BufWriter::new(file), &log.steps)
        .with_context(|| format!("cannot write {}", steps_path.display()))
}

/// Column names of `steps.csv`.
pub const STEP_COLUMNS: [&str; 26] = [
    "t",
    "q1",
    "q2",
    "q3",
    "q4",
    "q5",
    "q6",
    "qd1",
    "qd2",
    "qd3",
    "qd4",
    "qd5",
    "qd6",
    "pe_x",
    "pe_y",
    "pe_z",
    "pd_x",
    "pd_y",
    "pd_z",
    "r",
    "r_T",
    "r_U",
    "r_O",
    "d_O",
    "collision",
    "compute_us",
];

fn write_steps_csv(out: impl Write, steps: &[StepRecord]) -> Result<()> {
    let mut writer = csv::Writer::from_writer(out);
    writer.write_record(STEP_COLUMNS)?;
    for s in steps {
        let mut row: Vec<String> = Vec::with_capacity(STEP_COLUMNS.len());
        row.push(s.t.to_string());
        row.extend(s.q.iter().chain(s.qd.iter()).map(f64::to_string));
        row.extend(s.p_e.iter().chain(s.p_d.iter()).map(f64::to_string));
        row.extend([s.reward.r, s.reward.r_t, s.reward.r_u, s.reward.r_o, s.d_o].map(|v| v.to_string()));
        row.push(u8::from(s.collision).to_string());
        row.push(s.compute_us.to_string());
        writer.write_record(&row)?;
    }
    writer.flush()?;
    Ok(())
}

fn print_summary(out: &mut impl Write, s: &Summary) -> Result<()> {
    writeln!(out, "controller   {}", s.controller)?;
    writeln!(
        out,
        "trace        {} ({} steps, {:.2} s)",
        s.trace, s.steps, s.duration_s
    )?;
    writeln!(out, "J_n          {:.1}", s.returns.j_n)?;
    writeln!(out, "J_hat_n      {:.1}", s.returns.j_hat_n)?;
    let min_distance = s
        .min_distance_m
        .map_or("none".to_owned(), |d| format!("{:.1} mm", d * 1e3));
    writeln!(
        out,
        "collisions   {} steps (min distance {})",
        s.collisions, min_distance
    )?;
    let e = &s.tracking_rmse_m;
    writeln!(
        out,
        "tracking     RMSE x {:.1} y {:.1} z {:.1} mm, |e| {:.1} mm",
        e.x * 1e3,
        e.y * 1e3,
        e.z * 1e3,
        e.norm * 1e3
    )?;
    match &s.free_space_error_m {
        Some(f) => writeln!(
            out,
            "free space   |e| median {:.1} mm, p95 {:.1}, max {:.1} over {} steps with the reference ≥ {:.0} cm from every obstacle",
            f.median_m * 1e3,
            f.p95_m * 1e3,
            f.max_m * 1e3,
            f.steps,
            FREE_SPACE_M * 100.0
        )?,
        None => writeln!(
            out,
            "free space   no step with the reference ≥ {:.0} cm from every obstacle",
            FREE_SPACE_M * 100.0
        )?,
    }
    match &s.free_space_lag_m {
        Some(l) => writeln!(
            out,
            "following    lag median {:.1} mm, p90 {:.1}, max {:.1} over {} settled free-space steps; stalled {:.2} s",
            l.median_m * 1e3,
            l.p90_m * 1e3,
            l.max_m * 1e3,
            l.steps,
            s.stalled_s
        )?,
        None => writeln!(
            out,
            "following    the reference never settled in free space; stalled {:.2} s",
            s.stalled_s
        )?,
    }
    let c = &s.compute_us;
    writeln!(
        out,
        "compute      mean {:.1} µs, p50 {:.1}, p99 {:.1}, max {:.1}",
        c.mean, c.p50, c.p99, c.max
    )?;
    if let Some(f) = &s.link_report.shield {
        writeln!(
            out,
            "shield       {} of {} sub-steps changed ({} ticks; {} relaxed, {} stopped; tool held back {:.2} s), |u − u_nom| mean {:.3} max {:.3} rad/s; per call mean {:.1} µs, p99 {:.0}, max {:.0}",
            f.modified_substeps,
            f.calls,
            f.modified_ticks,
            f.relaxed_substeps,
            f.stopped_substeps,
            f.stalled_s,
            f.correction_mean,
            f.correction_max,
            f.compute_mean_us,
            f.compute_p99_us,
            f.compute_max_us,
        )?;
    }
    Ok(())
}
