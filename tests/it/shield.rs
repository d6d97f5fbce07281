//! The safety shield (issue 19, first part): transparent in free space, stops a controller that
//! drives into the box short of it, moves an arm that starts inside its margin out, and stops
//! (never passes the command through) when no safe command exists.
//!
//! Past 650 lines on purpose: one file per component under test, and the shield's cases (the
//! QP's verdicts, the sub-stepped simulator, RTDE, the console's lanes, random and moving
//! scenes) share its helpers.

use nalgebra::Point3;
use shared_control::config::Setup;
use shared_control::episode;
use shared_control::link::SUBSTEPS;
use shared_control::link::SimLink;
use shared_control::live::station::StationOptions;
use shared_control::robot::JointVector;
use shared_control::scene::{BoxObstacle, Scene};
use shared_control::shield::guard::Guard;
use shared_control::shield::{Shield, ShieldParams, Verdict};

use crate::common::{setup, shared_control, through_box_trace};

fn shield(s: &Setup, params: ShieldParams) -> Shield {
    Shield::new(s.arm.clone(), s.cover.clone(), s.scene.clone(), params)
}

#[test]
fn with_nothing_near_the_command_passes_unchanged() {
    let s = setup().with_scene(Scene {
        table: None,
        boxes: Vec::new(),
    });
    let mut shield = shield(&s, ShieldParams::default());
    let home = s.params.episode.home;
    let u = JointVector::from_column_slice(&[0.3, -0.2, 0.1, 0.5, -0.4, 0.25]);
    let out = shield.filter(&home, &u, &u, 0.002);
    assert_eq!(out.verdict, Verdict::Free);
    assert_eq!(out.u, u, "bit for bit");
    assert_eq!(out.constraints, 0);
}

#[test]
fn a_joint_state_or_command_that_is_not_a_number_stops_the_arm() {
    let s = setup();
    let mut shield = shield(&s, ShieldParams::default());
    let home = s.params.episode.home;
    let u = JointVector::from_column_slice(&[0.3, -0.2, 0.1, 0.5, -0.4, 0.25]);
    let mut bad = home;
    bad[2] = f64::NAN;
    let mut infinite = u;
    infinite[4] = f64::INFINITY;
    for (q, u_nom, u_prev) in [(bad, u, u), (home, infinite, u), (home, u, infinite)] {
        let out = shield.filter(&q, &u_nom, &u_prev, 0.002);
        assert_eq!(out.verdict, Verdict::Stopped, "{q} {u_nom} {u_prev}");
        assert_eq!(out.u, JointVector::zeros());
    }
    // And the next finite call is filtered as usual.
    assert_ne!(shield.filter(&home, &u, &u, 0.002).verdict, Verdict::Stopped);
}

/// `direct` along the trace that runs through the box, with the shield between it and the arm at
/// every 2 ms sub-step: it touches nothing, while unshielded it hits the box.
#[test]
fn a_controller_driving_into_the_box_is_stopped_short_of_it() {
    let s = setup();
    let trace = through_box_trace();
    let mut controller = s.plant().direct();
    let raw = episode::run(
        &s,
        &trace,
        &mut controller,
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("simulated");
    assert!(raw.summary.collisions > 0, "unshielded, direct hits the box");
    let mut link = SimLink::filtered(
        &s.arm_setup(),
        Box::new(Guard::new(shield(&s, ShieldParams::default()))),
        SUBSTEPS,
    );
    let shielded = episode::run(&s, &trace, &mut controller, &mut link, &mut |_| {}).expect("simulated");
    let figures = shielded.summary.link_report.shield.clone().expect("shield figures");
    assert_eq!(
        shielded.summary.collisions, 0,
        "shielded, nothing is touched (closest {:?} m)",
        shielded.summary.min_distance_m
    );
    // At every sub-step, not only at the ticks: the shield's own clearance stayed positive.
    let min_h = figures.min_h_m.expect("obstacles near");
    assert!(min_h > 0.0, "every sub-step kept clear of the obstacles: h ≥ {min_h} m");
    assert_eq!(figures.stopped_substeps, 0, "a safe command exists at every sub-step");
    // The trace arrives at the box fast; the rows bind from the moment the approach speed
    // reaches the barrier's rate, so braking never needs more than the joints can give.
    assert_eq!(
        figures.relaxed_substeps, 0,
        "the barrier is met at every sub-step, without slack"
    );
    assert!(figures.modified_substeps > 0, "the shield acted");
    assert_eq!(figures.calls, shielded.steps.len() * SUBSTEPS);
}

/// The scene with one box whose face is `gap` metres from the tool-most sphere at home.
fn box_beside_the_tool(s: &Setup, gap: f64) -> (Setup, Point3<f64>) {
    let home = s.params.episode.home;
    let pose = s.arm.pose(&home);
    let (centre, radius) = s
        .cover
        .world_spheres(&pose)
        .max_by(|a, b| a.0.z.total_cmp(&b.0.z))
        .expect("a sphere");
    let size = 0.1;
    let b = BoxObstacle::fixed(
        "beside",
        Point3::new(centre.x, centre.y, centre.z + radius + gap + size / 2.0),
        nalgebra::Vector3::new(size, size, size),
    );
    let scene = Scene {
        table: None,
        boxes: vec![b],
    };
    (s.with_scene(scene), centre)
}

#[test]
fn an_arm_started_inside_the_margin_is_moved_out() {
    let (s, _) = box_beside_the_tool(&setup(), 0.005);
    let params = ShieldParams::default();
    let mut shield = shield(&s, params);
    let mut q = s.params.episode.home;
    let first = shield.filter(&q, &JointVector::zeros(), &JointVector::zeros(), 0.002);
    assert!(
        first.min_h < params.margin_m,
        "starts inside the margin: h = {}",
        first.min_h
    );
    let mut u_prev = JointVector::zeros();
    let mut h = first.min_h;
    for _ in 0..500 {
        let out = shield.filter(&q, &JointVector::zeros(), &u_prev, 0.002);
        assert_ne!(out.verdict, Verdict::Stopped);
        q += out.u * 0.002;
        u_prev = out.u;
        h = out.min_h;
    }
    assert!(
        h > first.min_h + 0.5 * (params.margin_m - first.min_h),
        "h grew from {} towards the margin {}: {h}",
        first.min_h,
        params.margin_m
    );
}

#[test]
fn when_the_barrier_cannot_be_met_it_brakes_hardest_or_stops_never_passing_the_command_through() {
    // The tool-most sphere inside a box, and a barrier asking for more speed out of it than the
    // joints can reach in one sub-step: the hardest move out the bounds allow, not u_nom.
    let (s, _) = box_beside_the_tool(&setup(), -0.06);
    let params = ShieldParams {
        alpha: 1000.0,
        ..ShieldParams::default()
    };
    let mut shield = shield(&s, params);
    let home = s.params.episode.home;
    let u_nom = JointVector::from_element(0.5);
    let out = shield.filter(&home, &u_nom, &JointVector::zeros(), 0.002);
    assert_eq!(out.verdict, Verdict::Relaxed, "{out:?}");
    assert_ne!(out.u, u_nom);
    let limits = s.arm.limits();
    for j in 0..6 {
        assert!(
            out.u[j].abs() <= limits.acceleration[j] * 0.002 + 1e-6,
            "within one sub-step's acceleration: {out:?}"
        );
    }
    let after = shield.filter(&(home + out.u * 0.002), &JointVector::zeros(), &out.u, 0.002);
    assert!(
        after.min_h > out.min_h,
        "it moves out: h {} then {}",
        out.min_h,
        after.min_h
    );
    // A joint coming at its limit faster than its barrier allows, beyond what one sub-step
    // can undo: it brakes as hard as it can (not a stop the servo would have to clamp).
    let mut near_limit = home;
    near_limit[0] = limits.upper[0] - 0.05;
    let mut coming = JointVector::zeros();
    coming[0] = 2.0;
    let empty = s.with_scene(Scene {
        table: None,
        boxes: vec![],
    });
    let mut free = empty.shield();
    let out = free.filter(&near_limit, &coming, &coming, 0.002);
    assert_eq!(out.verdict, Verdict::Relaxed, "{out:?}");
    assert!(
        (out.u[0] - (2.0 - limits.acceleration[0] * 0.002)).abs() < 1e-9,
        "{out:?}"
    );
    // Bounds that contradict each other (a last command far beyond the speed limit): a stop.
    let wild = JointVector::from_element(50.0);
    let out = shield.filter(&home, &u_nom, &wild, 0.002);
    assert_eq!(out.verdict, Verdict::Stopped, "{out:?}");
    assert_eq!(out.u, JointVector::zeros());
}

#[test]
fn near_an_obstacle_a_command_that_keeps_clear_passes_unchanged() {
    let (s, _) = box_beside_the_tool(&setup(), 0.06);
    let params = ShieldParams::default();
    let mut shield = shield(&s, params);
    let home = s.params.episode.home;
    let still = shield.filter(&home, &JointVector::zeros(), &JointVector::zeros(), 0.002);
    assert!(
        still.min_h > params.margin_m && still.min_h < params.activation_m,
        "h = {}",
        still.min_h
    );
    assert_eq!(still.verdict, Verdict::Checked);
    assert_eq!(still.u, JointVector::zeros());
    assert!(still.constraints > 0);
}

/// `run --shield on`: `direct`, which hits the table and the box on this set1 trace, touches
/// nothing, and the summary carries the shield's figures; a real arm is refused until the
/// shield runs in the RTDE link.
#[test]
fn run_with_the_shield_on_touches_nothing_and_reports_it() {
    let run = |shield: &str| {
        let o = shared_control(&[
            "run",
            "--controller",
            "direct",
            "--synth",
            "set1",
            "--seed",
            "3",
            "--shield",
            shield,
            "--json",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).expect("the summary is JSON")
    };
    let raw = run("off");
    assert!(raw["collisions"].as_u64().expect("collisions") > 0, "{raw}");
    assert!(raw.get("shield").is_none(), "no shield figures without the shield");
    let shielded = run("on");
    assert_eq!(shielded["collisions"], 0, "{shielded}");
    let figures = &shielded["shield"];
    assert_eq!(
        figures["calls"],
        800 * 25,
        "every 2 ms sub-step of the 40 s episode: {figures}"
    );
    assert!(figures["modified_substeps"].as_u64().expect("a count") > 0, "{figures}");
    assert_eq!(figures["stopped_substeps"], 0, "{figures}");
    assert!(figures["compute_p99_us"].as_f64().expect("a time") > 0.0, "{figures}");
}

/// The trace through the box from 1 s before its move: 9 s in real time.
fn short_through_box() -> shared_control::reference::Trace {
    use shared_control::reference::{Trace, TraceSample};
    let full = through_box_trace();
    let samples = full
        .samples()
        .iter()
        .filter(|p| p.t >= 4.0)
        .map(|p| TraceSample { t: p.t - 4.0, p: p.p })
        .collect();
    Trace::new("through-box-short", samples).expect("valid")
}

/// On a real arm the shield runs in the RTDE link at every state packet: `direct` driven
/// through the box over RTDE touches nothing, every 500 Hz packet is filtered as it arrives,
/// and when the episode ends the arm comes to rest (the shield's lines never outlive the
/// tick's own).
#[test]
fn over_rtde_the_shield_filters_every_state_packet_and_keeps_the_arm_out_of_the_box() {
    use shared_control::link::LinkSpec;
    use shared_control::link::rtde::RobotAddress;

    let s = setup();
    let robot = crate::sim_robot::start();
    let spec = LinkSpec::Rtde(RobotAddress {
        host: "127.0.0.1".into(),
        rtde_port: robot.rtde.port(),
        script_port: robot.script.port(),
    });
    let trace = short_through_box();
    let mut link = s.open_link(&spec, true, None).expect("connects");
    let log = episode::run(&s, &trace, &mut s.plant().direct(), link.as_mut(), &mut |_| {}).expect("runs");
    assert_eq!(log.summary.collisions, 0, "closest {:?} m", log.summary.min_distance_m);
    let shield = log.summary.link_report.shield.as_ref().expect("shield figures");
    let packets = log.summary.link_report.packets.as_ref().expect("packet figures");
    assert_eq!(packets.frequency_hz, 500.0, "{packets:?}");
    let received = packets.packets;
    let expected = (log.summary.duration_s * 500.0) as u64;
    assert!(
        received >= expected * 9 / 10,
        "{received} packets in {} s",
        log.summary.duration_s
    );
    assert!(packets.lines_sent > 0, "the shield corrected between ticks");
    // Every packet while a tick's line runs, and every tick's own command.
    let calls = shield.calls as u64;
    assert!(
        calls >= expected * 9 / 10 && calls <= received + log.steps.len() as u64,
        "{shield:?}"
    );
    assert_eq!(shield.stopped_substeps, 0, "{shield:?}");
    link.stop().expect("stops");
    std::thread::sleep(std::time::Duration::from_millis(300));
    let q = robot.q();
    std::thread::sleep(std::time::Duration::from_millis(200));
    assert!((robot.q() - q).amax() < 1e-6, "the arm is at rest after the stop");
}

/// `run --robot` puts the shield under the arm unless told `--shield off`.
#[test]
fn run_on_a_robot_is_shielded_by_default() {
    let robot = crate::sim_robot::start();
    let dir = tempfile::tempdir().expect("tempdir");
    let trace = dir.path().join("short.csv");
    std::fs::write(&trace, short_through_box().to_csv()).expect("written");
    let (rtde, script) = (robot.rtde.port().to_string(), robot.script.port().to_string());
    let on_the_arm = |more: &[&str]| {
        let mut args = vec![
            "run",
            "--controller",
            "direct",
            "--trace",
            trace.to_str().expect("utf-8"),
            "--robot",
            "ur://127.0.0.1",
            "--rtde-port",
            &rtde,
            "--script-port",
            &script,
        ];
        args.extend_from_slice(more);
        shared_control(&args)
    };
    let run = |shield: &[&str]| {
        let o = on_the_arm(&[&["--json"], shield].concat());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).expect("the summary is JSON")
    };
    let shielded = run(&[]);
    assert_eq!(shielded["collisions"], 0, "{shielded}");
    assert!(shielded["packets"]["packets"].as_u64().expect("a count") > 0);
    let raw = run(&["--shield", "off"]);
    assert!(raw.get("shield").is_none(), "{raw}");
    // A scene whose box moves is refused on a real arm unless its moving boxes are declared
    // tracked: the shield would dodge an obstacle that is not there.
    let scene = dir.path().join("crossing.toml");
    std::fs::write(
        &scene,
        "[table]\nheight = 0.0\n[[box]]\nname = \"cart\"\ncenter = [0.45, 0.15, 0.15]\nsize = [0.2, 0.3, 0.3]\nvelocity = [0.0, 0.1, 0.0]\n",
    )
    .expect("written");
    let o = on_the_arm(&["--scene", scene.to_str().expect("utf-8")]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{stderr}");
    assert!(
        stderr.contains("box `cart` of the scene moves") && stderr.contains("--tracked-obstacles"),
        "{stderr}"
    );
}

/// An evaluation of `direct` and `direct+shield` side by side: the shielded episodes carry the
/// shield's figures and touch nothing on traces where the raw controller collides.
#[test]
fn a_shielded_contender_runs_beside_the_raw_one_and_keeps_clear() {
    use shared_control::control::ControllerKind;
    use shared_control::eval::{self, Contender, Plan, TraceSource};
    use shared_control::reference::synth::TraceSet;

    let s = setup();
    let controllers = s.controllers(&Default::default()).expect("shipped policy");
    let (raw, shielded) = (
        Contender::raw(ControllerKind::Direct),
        Contender::shielded(ControllerKind::Direct),
    );
    let plan = Plan {
        controllers: vec![raw, shielded],
        source: TraceSource::Generated {
            sets: vec![TraceSet::Set1],
            trajectories: 2,
            duration_s: 20.0,
            seed: 5,
        },
        setup: serde_json::json!({ "scene": "embedded" }),
        scenes: Default::default(),
        table_height_m: Some(0.0),
    };
    let rows = eval::evaluate(&plan, None, &s, &controllers, None, &|| {})
        .expect("runs")
        .rows;
    let of = |contender: Contender| -> Vec<(usize, bool)> {
        rows.iter()
            .filter(|row| row.controller == contender)
            .map(|row| {
                let summary = row.summary.as_ref().expect("the episode ran");
                (summary.collisions, summary.link_report.shield.is_some())
            })
            .collect()
    };
    let (raw, shielded) = (of(raw), of(shielded));
    assert_eq!((raw.len(), shielded.len()), (2, 2), "both contenders on both traces");
    assert!(
        raw.iter().any(|(c, _)| *c > 0),
        "unshielded, direct collides on these traces: {raw:?}"
    );
    assert!(raw.iter().all(|(_, figures)| !figures));
    assert!(shielded.iter().all(|(c, figures)| *c == 0 && *figures), "{shielded:?}");
    assert_eq!(
        "direct+shield".parse::<Contender>(),
        Ok(Contender::shielded(ControllerKind::Direct))
    );
    assert!(
        "mpc+sheild"
            .parse::<Contender>()
            .unwrap_err()
            .contains("unknown controller `mpc+sheild`")
    );
}

/// `serve` shields live sessions by default: their lanes say so in every frame; a trace
/// session plays the controllers as they are.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn live_lanes_run_under_the_shield_and_trace_lanes_do_not() {
    use crate::api::{next, send_json, start_console, websocket};
    use shared_control::api::ConsoleOptions;

    let options = ConsoleOptions {
        station: StationOptions {
            shield_live: true,
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    let addr = start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        options,
    )
    .await;
    let mut socket = websocket(addr).await;
    let tick = next(&mut socket, "tick").await;
    assert_eq!(tick["session"]["source"]["kind"], "live");
    assert_eq!(tick["lanes"][0]["shielded"], true, "{}", tick["lanes"][0]);
    let spec = serde_json::json!({ "lanes": ["direct"], "source": { "kind": "trace", "id": "set1:0" } });
    let (status, session) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{session}");
    loop {
        let tick = next(&mut socket, "tick").await;
        if tick["session"]["id"] == session["id"] {
            assert_eq!(tick["lanes"][0]["shielded"], false);
            break;
        }
    }

    // Per lane: `direct` twice on the same trace, the first shielded. Its frames say what the
    // shield did and which spheres it held back; the raw lane's say nothing.
    let spec = serde_json::json!({
        "lanes": ["direct", "direct"],
        "shield": [true, false],
        "source": { "kind": "trace", "id": "set1:0" },
        "speed": 4.0,
    });
    let (status, session) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{session}");
    let mut acted = None;
    for _ in 0..400 {
        let tick = next(&mut socket, "tick").await;
        if tick["session"]["id"] != session["id"] {
            continue;
        }
        let (shielded, raw) = (&tick["lanes"][0], &tick["lanes"][1]);
        assert_eq!(
            (shielded["shielded"].as_bool(), raw["shielded"].as_bool()),
            (Some(true), Some(false))
        );
        if shielded["held"] == true {
            // The operator's heartbeat lapsed under load: a held lane steps nothing to filter.
            continue;
        }
        assert!(
            raw["intervention"].is_null() && raw["shield_spheres"] == serde_json::json!([]),
            "{raw}"
        );
        assert_eq!(shielded["collision"], false, "{shielded}");
        let modified = shielded["intervention"]["modified"]
            .as_u64()
            .unwrap_or_else(|| panic!("the shield's figures: {shielded}"));
        let spheres = shielded["shield_spheres"].as_array().expect("spheres").clone();
        if modified > 0 && !spheres.is_empty() {
            acted = Some((shielded.clone(), spheres));
            break;
        }
    }
    let (lane, spheres) = acted.expect("the shield held the arm back within the trace");
    assert!(
        lane["intervention"]["correction_max"].as_f64().expect("a number") > 0.0,
        "{lane}"
    );
    for sphere in &spheres {
        let v: Vec<f64> = sphere
            .as_array()
            .expect("[x, y, z, r]")
            .iter()
            .filter_map(|v| v.as_f64())
            .collect();
        assert_eq!(v.len(), 4, "{sphere}");
        assert!(v[3] > 0.0 && v.iter().all(|x| x.is_finite()), "{sphere}");
    }

    // One flag per lane, and none from a client for a real arm (checked in the sessions API).
    let wrong = serde_json::json!({ "lanes": ["drl", "mpc"], "shield": [true], "source": { "kind": "live" } });
    let (status, error) = send_json(addr, "POST", "/api/sessions", &wrong).await;
    assert_eq!(status, 400, "{error}");
    assert!(
        error.to_string().contains("`shield` names 1 lanes, the session has 2"),
        "{error}"
    );
}

/// The free-space tracking error counts exactly the steps whose reference is at least 10 cm
/// from every obstacle (the table included), and `direct` tracks there to well under 1 cm.
#[test]
fn the_free_space_error_counts_only_steps_whose_reference_is_clear_of_every_obstacle() {
    use shared_control::episode::FREE_SPACE_M;
    use shared_control::reference::synth::{self, TraceSet};

    let s = setup();
    let trace = synth::generate(TraceSet::Set1, 2026, 1, 20.0);
    let run = |s: &Setup| {
        let mut controller = s.plant().direct();
        episode::run(
            s,
            &trace,
            &mut controller,
            &mut SimLink::at_home(&s.arm_setup()),
            &mut |_| {},
        )
        .expect("simulated")
    };
    let log = run(&s);
    let free = log.summary.free_space_error_m.expect("some steps are in free space");
    let mut expected: Vec<f64> = log
        .steps
        .iter()
        .filter(|step| s.scene.distance_to_point(&step.p_d) >= FREE_SPACE_M)
        .map(|step| (step.p_e - step.p_d).norm())
        .collect();
    expected.sort_by(f64::total_cmp);
    assert!(
        0 < free.steps && free.steps < log.steps.len(),
        "the trace passes near the box and the table: {} of {} steps free",
        free.steps,
        log.steps.len()
    );
    assert_eq!(free.steps, expected.len());
    assert_eq!(free.median_m, expected[expected.len().div_ceil(2) - 1]);
    assert_eq!(free.max_m, expected[expected.len() - 1]);
    assert!(free.median_m < 0.01, "direct tracks in free space: {} m", free.median_m);

    // With nothing around, every step is in free space.
    let empty = s.with_scene(Scene {
        table: None,
        boxes: vec![],
    });
    let log = run(&empty);
    assert_eq!(log.summary.free_space_error_m.map(|f| f.steps), Some(log.steps.len()));
}

/// `eval --shield on` puts every controller's shielded version beside the raw one, and the
/// report and results say what the shield did and cost.
#[test]
fn eval_with_the_shield_adds_shielded_contenders_beside_the_raw_ones() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("report");
    let o = shared_control(&[
        "eval",
        "--controllers",
        "direct",
        "--sets",
        "set1",
        "--trajectories",
        "2",
        "--duration",
        "20",
        "--seed",
        "5",
        "--shield",
        "on",
        "--out",
        &out.display().to_string(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let aggregate: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    let groups = aggregate["groups"].as_array().expect("groups");
    let names: Vec<&str> = groups.iter().filter_map(|g| g["controller"].as_str()).collect();
    assert_eq!(names, ["direct", "direct+shield"]);
    let (raw, shielded) = (&groups[0], &groups[1]);
    assert!(raw["collision_steps"].as_u64().expect("count") > 0, "{raw}");
    assert!(raw["shield"].is_null(), "the raw controller has no shield figures");
    assert_eq!(shielded["collision_steps"], 0, "{shielded}");
    let figures = &shielded["shield"];
    assert_eq!(figures["stopped_substeps"], 0, "{figures}");
    assert!(figures["min_h_m"].as_f64().expect("h") > 0.0, "{figures}");
    assert!(figures["compute_max_us"].as_f64().expect("time") > 0.0, "{figures}");
    for g in groups {
        let median = g["free_space_error_m"]["median_m"]
            .as_f64()
            .expect("a free-space median");
        assert!(median < 0.01, "{} tracks in free space: {median} m", g["controller"]);
    }
    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    assert!(report.contains("## The safety shield"), "{report}");
    assert!(report.contains("| set1 | direct+shield |"), "{report}");
    assert!(out.join("series").join("set1_direct+shield.csv").exists());
}

/// Random scenes are reproducible, stand on the table away from the base, leave the arm at
/// home clear, and vary (boxes and thin posts); in them the shield keeps `direct` clear where
/// it collides raw.
#[test]
fn in_random_scenes_the_shield_keeps_direct_clear() {
    use shared_control::control::ControllerKind;
    use shared_control::eval::{self, Contender, Plan, RANDOM_SCENE_HOME_CLEARANCE_M, Scenes, TraceId, TraceSource};
    use shared_control::reference::synth::TraceSet;
    use shared_control::scene::Clearance;

    let s = setup();
    let scenes = Scenes::Random { seed: 9 };
    let home = s.arm.pose(&s.arm_setup().home);
    let mut posts = 0;
    let mut counts = std::collections::BTreeSet::new();
    for ordinal in 0..30 {
        let t = TraceId {
            ordinal,
            set: "set1".into(),
            index: ordinal,
        };
        let own = scenes.setup_for(&s, &t).expect("a scene").expect("random");
        let again = scenes.setup_for(&s, &t).expect("a scene").expect("random");
        assert_eq!(own.scene, again.scene, "the same scene for the same trace");
        let boxes = &own.scene.boxes;
        assert!((1..=3).contains(&boxes.len()), "{boxes:?}");
        counts.insert(boxes.len());
        for b in boxes {
            assert!(
                (b.center.z - b.size.z / 2.0).abs() < 1e-12,
                "{} stands on the table",
                b.name
            );
            assert!(b.center.coords.xy().norm() > 0.2, "{} is away from the base", b.name);
            posts += usize::from(b.name.starts_with("post"));
        }
        assert!(Clearance::new(&own.arm, &own.scene).min_distance(&home) >= RANDOM_SCENE_HOME_CLEARANCE_M);
    }
    assert!(posts > 0 && counts.len() == 3, "posts and 1, 2 and 3 boxes all occur");

    let controllers = s.controllers(&Default::default()).expect("shipped policy");
    let plan = Plan {
        controllers: vec![
            Contender::raw(ControllerKind::Direct),
            Contender::shielded(ControllerKind::Direct),
        ],
        source: TraceSource::Generated {
            sets: vec![TraceSet::Set1],
            trajectories: 3,
            duration_s: 20.0,
            seed: 4,
        },
        setup: serde_json::json!({ "scene": "embedded" }),
        scenes,
        table_height_m: Some(0.0),
    };
    let rows = eval::evaluate(&plan, None, &s, &controllers, None, &|| {})
        .expect("runs")
        .rows;
    let collisions = |shielded: bool| -> usize {
        rows.iter()
            .filter(|r| r.controller.shielded == shielded)
            .map(|r| r.summary.as_ref().expect("ran").collisions)
            .sum()
    };
    assert!(collisions(false) > 0, "raw direct runs into the random obstacles");
    assert_eq!(collisions(true), 0);
}

/// The scene of the measurement: the paper's box and a thin post beside it, which the
/// shipped policy never saw, and a figure-eight through both (5 s still, then 30 s of loops).
fn two_obstacle_figure_eight(s: &Setup) -> (Setup, shared_control::reference::Trace) {
    use shared_control::reference::{Trace, TraceSample};
    use std::f64::consts::TAU;

    let mut scene = (*s.scene).clone();
    scene.boxes.push(BoxObstacle::fixed(
        "post",
        Point3::new(0.35, -0.15, 0.25),
        nalgebra::Vector3::new(0.08, 0.08, 0.50),
    ));
    let centre = Point3::new(0.40, 0.05, 0.30);
    let samples = (0..=3500)
        .map(|k| {
            let t = k as f64 / 100.0;
            let phase = TAU * (t - 5.0).max(0.0) / 10.0;
            TraceSample {
                t,
                p: centre + nalgebra::Vector3::new(0.0, 0.30 * phase.sin(), 0.10 * (2.0 * phase).sin()),
            }
        })
        .collect();
    (
        s.with_scene(scene),
        Trace::new("figure-eight", samples).expect("a valid trace"),
    )
}

#[test]
fn the_policy_runs_the_figure_eight_past_an_obstacle_it_never_saw_without_touching_it() {
    let (s, trace) = two_obstacle_figure_eight(&setup());
    let controllers = s.controllers(&Default::default()).expect("shipped policy");
    let mut drl = controllers.build(shared_control::control::ControllerKind::Drl);
    let raw = episode::run(
        &s,
        &trace,
        drl.as_mut(),
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("simulated");
    assert!(raw.summary.collisions > 0, "raw, the policy runs into the post");
    let mut drl = controllers.build(shared_control::control::ControllerKind::Drl);
    let mut link = s.simulated_link(true);
    let shielded = episode::run(&s, &trace, drl.as_mut(), &mut link, &mut |_| {}).expect("simulated");
    assert_eq!(
        shielded.summary.collisions, 0,
        "shielded: {} collision steps raw, none now (closest {:?} m)",
        raw.summary.collisions, shielded.summary.min_distance_m
    );
    let figures = shielded.summary.link_report.shield.expect("shield figures");
    assert_eq!(figures.stopped_substeps, 0, "{figures:?}");
    assert!(figures.min_h_m.is_some_and(|h| h > 0.0), "{figures:?}");
}

/// The shield checks the finer shipped cover by default, while the loop (the MPC, the drawn
/// cover) keeps the paper's; `[shield] cover = "setup"` makes it check the loop's.
#[test]
fn the_shield_checks_the_fine_cover_unless_told_to_use_the_loops() {
    use shared_control::config::{SetupFiles, embedded};
    let s = setup();
    assert_eq!((s.cover.spheres().len(), s.shield_cover.spheres().len()), (7, 23));
    let dir = tempfile::tempdir().expect("tempdir");
    let params = dir.path().join("params.toml");
    std::fs::write(
        &params,
        embedded::PARAMS.replace("cover = \"fine\"", "cover = \"setup\""),
    )
    .expect("written");
    let own = Setup::load(&SetupFiles {
        params: Some(params),
        ..SetupFiles::default()
    })
    .expect("loads");
    assert_eq!(own.shield_cover.spheres().len(), 7);
    // The fine cover's spheres are smaller: it stands closer to the arm.
    let largest = |s: &Setup| s.shield_cover.spheres().iter().map(|c| c.radius).fold(0.0, f64::max);
    assert!(largest(&s) < largest(&own), "{} vs {}", largest(&s), largest(&own));
}

/// The fastest a sphere centre or the tool moves (m/s) from `q` under `u` for `dt`.
fn fastest_point(s: &Setup, q: &JointVector, u: &JointVector, dt: f64) -> f64 {
    let (before, after) = (s.arm.pose(q), s.arm.pose(&(q + u * dt)));
    let spheres = s
        .cover
        .world_spheres(&before)
        .zip(s.cover.world_spheres(&after))
        .map(|((a, _), (b, _))| (b - a).norm() / dt);
    let tool = (s.arm.tool_position(&(q + u * dt)) - s.arm.tool_position(q)).norm() / dt;
    spheres.fold(tool, f64::max)
}

#[test]
fn a_box_coming_at_a_still_arm_is_dodged_no_faster_than_the_evasive_cap() {
    // A box dropping onto the arm's top sphere at 0.6 m/s while the controller holds still:
    // the shield moves the arm away; capped (as on a real arm), no point of it faster than 0.25 m/s.
    let (s, _) = box_beside_the_tool(&setup(), 0.12);
    let dodge = |cap: Option<f64>| {
        let params = ShieldParams {
            evasive_speed_m_s: cap,
            ..ShieldParams::default()
        };
        let mut shield = shield(&s, params);
        let mut q = s.params.episode.home;
        let mut u_prev = JointVector::zeros();
        let mut fastest: f64 = 0.0;
        let dt = 0.002;
        let falling = nalgebra::Vector3::new(0.0, 0.0, -0.6);
        for k in 0..500 {
            let mut now = (*s.scene).clone();
            now.boxes[0].center += falling * (k as f64 * dt);
            now.boxes[0].velocity = falling;
            shield.set_scene(&now);
            let out = shield.filter(&q, &JointVector::zeros(), &u_prev, dt);
            fastest = fastest.max(fastest_point(&s, &q, &out.u, dt));
            q += out.u * dt;
            u_prev = out.u;
        }
        fastest
    };
    let uncapped = dodge(None);
    assert!(
        uncapped > 0.3,
        "the scenario makes an uncapped shield dodge fast: {uncapped:.2} m/s"
    );
    let capped = dodge(Some(0.25));
    // Measured over each 2 ms step, a hair above the instantaneous speed the cap bounds.
    assert!(capped <= 0.25 * 1.01, "a capped dodge at {capped:.3} m/s");
    assert!(capped > 0.05, "it still dodges: {capped:.3} m/s");
}
