//! The `shared-control` binary: the `run` contract (JSON summary, summary.json, steps.csv),
//! `traces gen` / `traces check`, and clean failures on bad input.

use std::path::Path;
use std::process::Output;

use nalgebra::Point3;
use shared_control::robot::JointVector;

use crate::common::{setup, shared_control, through_box_trace};

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write_through_box(dir: &Path) -> String {
    let path = dir.join("through-box.csv");
    std::fs::write(&path, through_box_trace().to_csv()).expect("write trace");
    path.display().to_string()
}

const SUMMARY_KEYS: [&str; 13] = [
    "controller",
    "trace",
    "steps",
    "duration_s",
    "J_n",
    "J_hat_n",
    "collisions",
    "min_distance_m",
    "free_space_lag_m",
    "stalled_s",
    "tracking_rmse_m",
    "free_space_error_m",
    "compute_us",
];

#[test]
fn run_json_and_out_dir_follow_the_contract() {
    let dir = tempfile::tempdir().expect("temp dir");
    let trace = write_through_box(dir.path());
    let out = dir.path().join("out");
    let o = shared_control(&[
        "run",
        "--controller",
        "direct",
        "--trace",
        &trace,
        "--json",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object on stdout");
    let object = summary.as_object().expect("an object");
    for key in SUMMARY_KEYS {
        assert!(object.contains_key(key), "missing {key} in {summary}");
    }
    assert_eq!(object.len(), SUMMARY_KEYS.len(), "no unexpected keys: {summary}");
    for axis in ["x", "y", "z", "norm"] {
        assert!(summary["tracking_rmse_m"][axis].is_f64());
    }
    for stat in ["mean", "p50", "p99", "max"] {
        assert!(summary["compute_us"][stat].is_f64());
    }
    assert_eq!(summary["controller"], "direct");
    assert_eq!(summary["steps"], 260);
    assert!(summary["collisions"].as_u64().expect("count") > 0);

    let on_disk: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary.json")).expect("JSON");
    assert_eq!(on_disk, summary);

    let s = setup();
    let mut reader = csv::Reader::from_path(out.join("steps.csv")).expect("steps.csv");
    let header: Vec<String> = reader.headers().expect("header").iter().map(str::to_owned).collect();
    assert_eq!(
        header.join(","),
        "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,pe_x,pe_y,pe_z,pd_x,pd_y,pd_z,r,r_T,r_U,r_O,d_O,collision,compute_us"
    );
    let mut rows = 0;
    let mut j_n = 0.0;
    let mut collisions = 0;
    for record in reader.records() {
        let record = record.expect("row");
        let v: Vec<f64> = record.iter().map(|f| f.parse().expect("number")).collect();
        let q = JointVector::from_column_slice(&v[1..7]);
        let qd = JointVector::from_column_slice(&v[7..13]);
        let p_e = Point3::new(v[13], v[14], v[15]);
        let p_d = Point3::new(v[16], v[17], v[18]);
        let terms = s.params.reward.reward(&p_e, &p_d, &qd, v[23]);
        assert_eq!(
            (terms.r, terms.r_t, terms.r_u, terms.r_o),
            (v[19], v[20], v[21], v[22]),
            "row {rows}"
        );
        assert!((s.arm.tool_position(&q) - p_e).norm() < 1e-12);
        assert_eq!(v[24] == 1.0, v[23] <= 0.0);
        j_n += v[19];
        collisions += v[24] as u64;
        rows += 1;
    }
    assert_eq!(rows, 260);
    assert_eq!(collisions, summary["collisions"].as_u64().expect("count"));
    assert!((j_n - summary["J_n"].as_f64().expect("J_n")).abs() < 1e-6 * j_n.abs());
}

#[test]
fn run_without_a_trace_generates_one() {
    let o = shared_control(&["run", "--synth", "set3", "--seed", "4", "--duration", "12", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(summary["trace"], "set3-seed4-000");
    assert_eq!(summary["steps"], 240);
    let human = shared_control(&["run", "--duration", "8"]);
    assert!(human.status.success(), "{}", stderr(&human));
    assert!(String::from_utf8_lossy(&human.stdout).contains("J_n"));
}

#[test]
fn bad_inputs_fail_cleanly_with_the_parsers_message() {
    let dir = tempfile::tempdir().expect("temp dir");
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "t,x,y,z\n0,0.4,0.1,0.2\n0.05,0.4,oops,0.2\n").expect("write");
    let o = shared_control(&[
        "run",
        "--controller",
        "direct",
        "--trace",
        bad.to_str().expect("utf-8"),
        "--json",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(err.contains("bad.csv:3:3: field `y`: `oops` is not a number"), "{err}");
    assert!(!err.contains("panicked") && o.stdout.is_empty(), "{err}");

    let scene = dir.path().join("scene.toml");
    std::fs::write(
        &scene,
        "[[box]]\nname = \"crate\"\ncenter = [0.4, 0.0, 0.1]\nsize = [0.1, -0.1, 0.1]\n",
    )
    .expect("write");
    let trace = write_through_box(dir.path());
    let o = shared_control(&["run", "--trace", &trace, "--scene", scene.to_str().expect("utf-8")]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("box `crate`") && !stderr(&o).contains("panicked"),
        "{}",
        stderr(&o)
    );

    let o = shared_control(&["run", "--trace", dir.path().join("absent.csv").to_str().expect("utf-8")]);
    assert!(
        !o.status.success() && stderr(&o).contains("absent.csv"),
        "{}",
        stderr(&o)
    );
    let o = shared_control(&["run", "--duration", "NaN"]);
    assert!(
        !o.status.success() && stderr(&o).contains("--duration"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_custom_scene_changes_the_outcome() {
    // Without the box, the only obstacle left is the table: the through-box trace stays clear.
    let dir = tempfile::tempdir().expect("temp dir");
    let trace = write_through_box(dir.path());
    let scene = dir.path().join("empty.json");
    std::fs::write(&scene, r#"{"table": {"height": 0.0}}"#).expect("write");
    let o = shared_control(&[
        "run",
        "--trace",
        &trace,
        "--scene",
        scene.to_str().expect("utf-8"),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(summary["collisions"], 0, "{summary}");
}

/// `traces gen --set set1 --count 3 --seed 7 --duration 40 --out DIR`.
fn gen_set1(out: &Path) -> Output {
    let out = out.to_str().expect("utf-8");
    shared_control(&[
        "traces",
        "gen",
        "--set",
        "set1",
        "--count",
        "3",
        "--seed",
        "7",
        "--duration",
        "40",
        "--out",
        out,
    ])
}

#[test]
fn traces_gen_and_check() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("set1");
    let o = gen_set1(&out);
    assert!(o.status.success(), "{}", stderr(&o));
    let paths: Vec<String> = String::from_utf8_lossy(&o.stdout).lines().map(str::to_owned).collect();
    assert_eq!(paths.len(), 3);
    for path in &paths {
        assert!(Path::new(path).exists(), "{path}");
        let check = shared_control(&["traces", "check", path, "--json"]);
        assert!(check.status.success(), "{}", stderr(&check));
        let report: serde_json::Value = serde_json::from_slice(&check.stdout).expect("JSON");
        assert_eq!(report["samples"], 4001);
        assert!((report["duration_s"].as_f64().expect("duration") - 40.0).abs() < 1e-9);
    }
    // The same command writes the same files.
    let again = dir.path().join("again");
    gen_set1(&again);
    let name = Path::new(&paths[0]).file_name().expect("file name");
    assert_eq!(
        std::fs::read(&paths[0]).expect("read"),
        std::fs::read(again.join(name)).expect("read")
    );

    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "t,x,y,z\n0,0.4,0.1,0.2\n0,0.4,0.1,0.2\n").expect("write");
    let check = shared_control(&["traces", "check", bad.to_str().expect("utf-8")]);
    assert!(!check.status.success());
    assert!(
        stderr(&check).contains("bad.csv:3:1: time 0 s is not after"),
        "{}",
        stderr(&check)
    );
    let o = shared_control(&["traces", "gen", "--set", "set9", "--out", out.to_str().expect("utf-8")]);
    assert!(!o.status.success() && stderr(&o).contains("set9"), "{}", stderr(&o));
}

#[test]
fn run_mpc_reports_its_solver_counters() {
    let dir = tempfile::tempdir().expect("temp dir");
    let trace = write_through_box(dir.path());
    let o = shared_control(&["run", "--controller", "mpc", "--trace", &trace, "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    for key in SUMMARY_KEYS {
        assert!(summary.get(key).is_some(), "missing {key}");
    }
    let mpc = &summary["mpc"];
    assert_eq!(mpc["qp_iterations_mean"], 1.0);
    assert!(
        mpc["relaxed_ticks"].is_u64() && mpc["fallback_ticks"].is_u64(),
        "{summary}"
    );
    assert_eq!(summary["collisions"], 0);

    let o = shared_control(&[
        "run",
        "--controller",
        "mpc",
        "--trace",
        &trace,
        "--json",
        "--mpc-iterations",
        "4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let converging: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let mean = converging["mpc"]["qp_iterations_mean"].as_f64().expect("number");
    assert!(mean > 1.0 && mean <= 4.0, "{converging}");
    let o = shared_control(&["run", "--controller", "mpc", "--mpc-iterations", "0"]);
    assert!(!o.status.success());
}

#[test]
fn bench_mpc_measures_time_quality_and_collisions() {
    let o = shared_control(&["bench", "mpc", "--json", "--traces", "1", "--converged-iterations", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let rti = &report["rti"]["compute_us"];
    assert!(rti["p50"].as_f64().expect("p50") <= rti["max"].as_f64().expect("max"));
    assert_eq!(report["rti"]["steps"], 800);
    assert!(report["j_hat_rti_vs_converged_pct"].is_f64());
    // The stage-wise solver against clarabel on the same episode: the same closed loop.
    let against_clarabel = report["j_hat_stagewise_vs_clarabel_pct"].as_f64().expect("number");
    assert!(against_clarabel.abs() < 0.5, "{report}");
    assert_eq!(report["rti"]["mpc"]["solver"], "stagewise");
    assert_eq!(report["rti_clarabel"]["mpc"]["solver"], "clarabel");
    // The time split covers the controller's time, and no more.
    for case in ["rti", "rti_clarabel", "paper_all", "fine_all"] {
        let split = &report[case]["split_us"];
        let parts: f64 = ["linearise", "assemble", "solve"]
            .iter()
            .map(|p| split[p].as_f64().expect("µs"))
            .sum();
        let mean = report[case]["compute_us"]["mean"].as_f64().expect("mean");
        assert!(
            parts > 0.0 && parts <= mean * 1.01,
            "{case}: parts {parts} µs, tick {mean} µs"
        );
    }
    assert_eq!(report["paper_all"]["collisions"], 0, "{report}");
    assert_eq!(report["fine_all"]["collisions"], 0, "{report}");
    let rates = report["rates"].as_array().expect("rates");
    let steps: Vec<u64> = rates.iter().map(|r| r["steps"].as_u64().expect("steps")).collect();
    assert_eq!(steps, [4000, 20000], "40 s at 100 and 500 Hz");
    assert!(rates.iter().all(|r| r["collisions"] == 0), "{report}");
    let sweep = report["sweep"].as_array().expect("sweep");
    assert_eq!(sweep.len(), 4, "set1, set2, set3, through-box");
    assert!(sweep.iter().all(|s| s["episodes_with_collisions"] == 0), "{report}");
    // The fixed-iteration mode: its own sweep, collision-free, and the same closed loop.
    let fixed_sweep = report["fixed_sweep"].as_array().expect("fixed sweep");
    assert_eq!(fixed_sweep.len(), 4);
    assert!(
        fixed_sweep.iter().all(|s| s["episodes_with_collisions"] == 0),
        "{report}"
    );
    assert!(
        report["j_hat_fixed_vs_rti_pct"].as_f64().expect("number").abs() < 1.0,
        "{report}"
    );
    // The replay: every recorded QP solved again, with the stage-wise solver's flops counted.
    let replay = report["replay"].as_array().expect("replay");
    let names: Vec<&str> = replay.iter().map(|r| r["name"].as_str().expect("name")).collect();
    assert_eq!(
        names,
        [
            "stage-wise",
            "stage-wise, 12 fixed",
            "clarabel",
            "paper cover, all",
            "fine cover, all"
        ]
    );
    for r in replay {
        assert_eq!(r["qps"], 800, "{r}");
        let t = &r["solve_us"];
        assert!(
            t["p50"].as_f64().expect("p50") <= t["max"].as_f64().expect("max"),
            "{r}"
        );
    }
    assert_eq!(
        replay[1]["iterations_max"], 12,
        "the fixed mode takes its 12 iterations"
    );
    assert!(
        replay[0]["gflop_per_s"].as_f64().expect("GFLOP/s") > 0.0,
        "{}",
        replay[0]
    );
    assert!(
        replay[0]["flops_per_iteration"].as_f64().expect("flops") > 1e4,
        "{}",
        replay[0]
    );
}

#[test]
fn run_drl_uses_the_shipped_policy_or_a_given_one() {
    let o = shared_control(&["run", "--controller", "drl", "--duration", "10", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(summary["controller"], "drl");
    assert_eq!(summary["steps"], 200);
    let o = shared_control(&[
        "run",
        "--controller",
        "drl",
        "--policy",
        "/nonexistent/policy",
        "--duration",
        "10",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/nonexistent/policy/policy.json"), "{}", stderr(&o));
}

#[test]
fn train_writes_a_policy_that_run_accepts() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("policy");
    let o = shared_control(&[
        "train",
        "--episodes",
        "4",
        "--seed",
        "2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for file in [
        "policy.safetensors",
        "policy.json",
        "learning_curve.csv",
        "learning_curve.svg",
    ] {
        assert!(out.join(file).exists(), "{file}");
    }
    let curve = std::fs::read_to_string(out.join("learning_curve.csv")).expect("curve");
    assert_eq!(curve.lines().next(), Some("episode,J_n,collisions,wall_s"));
    assert_eq!(curve.lines().count(), 5);
    let config: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("policy.json")).expect("json")).expect("JSON");
    assert_eq!(config["provenance"]["seed"], 2);
    assert!(
        config["provenance"]["command"]
            .as_str()
            .expect("command")
            .contains("train --episodes 4")
    );
    let run = shared_control(&[
        "run",
        "--controller",
        "drl",
        "--policy",
        out.to_str().expect("utf-8"),
        "--duration",
        "8",
        "--json",
    ]);
    assert!(run.status.success(), "{}", stderr(&run));

    // The same command with more episodes continues from the checkpoint.
    let again = shared_control(&[
        "train",
        "--episodes",
        "6",
        "--seed",
        "2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert!(
        stderr(&again).contains("resuming after episode 4"),
        "{}",
        stderr(&again)
    );
    let longer = std::fs::read_to_string(out.join("learning_curve.csv")).expect("curve");
    assert_eq!(longer.lines().count(), 7);
    // A snapshot of the policy at every checkpoint (here: the ends of both runs), runnable.
    for episodes in [4, 6] {
        let snapshot = out.join(format!("snapshots/episode-{episodes:04}"));
        let config: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(snapshot.join("policy.json")).expect("snapshot"))
                .expect("JSON");
        assert_eq!(config["provenance"]["episodes"], episodes);
    }
    assert!(
        longer.starts_with(&curve),
        "the first four episodes are kept as they were"
    );
}

#[test]
fn bench_drl_reports_inference_and_training_figures() {
    let o = shared_control(&["bench", "drl", "--json", "--calls", "20000", "--train-episodes", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let t = &report["inference_us"];
    assert!(t["mean"].as_f64().expect("mean") > 0.0 && t["p50"].as_f64() <= t["max"].as_f64());
    assert!(report["updates_per_s"].as_f64().expect("updates/s") > 0.0);
    assert!(report["env_steps_per_s"].as_f64().expect("steps/s") > 0.0);
}

#[test]
fn bench_serve_reports_jitter_and_latency_for_every_viewer() {
    let o = shared_control(&["bench", "serve", "--json", "--viewers", "4", "--seconds", "1.5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(report["viewers"], 4);
    let expected = report["frames_expected"].as_u64().expect("expected");
    // 1.5 s of frames every 9 ticks of 2 ms (60 a second at most).
    assert_eq!(report["period_ms"], 2.0);
    assert_eq!(expected, 83);
    // Every viewer saw (nearly) every tick of the measured window.
    assert!(
        report["frames_per_viewer_min"].as_u64().expect("frames") * 10 >= expected * 8,
        "{report}"
    );
    for key in ["tick_jitter_ms", "latency_ms"] {
        let t = &report[key];
        assert!(
            t["p50"].as_f64() <= t["p99"].as_f64() && t["p99"].as_f64() <= t["max"].as_f64(),
            "{key}: {t}"
        );
    }
    // The operator drove the live session at 60 Hz, every target accepted.
    let sent = report["operator_targets"].as_u64().expect("targets");
    assert!((100..=170).contains(&sent), "{report}");
    assert_eq!(report["operator_errors"], 0, "{report}");
    assert!(report["peak_rss_mb"].as_f64().expect("memory") > 1.0, "{report}");
}

#[test]
fn bench_shield_times_the_shield_in_a_crowded_scene() {
    let o = shared_control(&[
        "bench",
        "shield",
        "--json",
        "--traces",
        "0",
        "--rtde-seconds",
        "0",
        "--crowded-calls",
        "300",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let crowded = report["crowded"].as_array().expect("crowded cases");
    assert_eq!(crowded.len(), 4, "standing and moving boxes, driven and at random");
    for case in crowded {
        assert_eq!(case["boxes"], 16);
        assert_eq!(case["calls"], 300);
        // The fine cover's 23 spheres against 16 boxes and the table, less the pairs no joint
        // can change.
        assert!(case["rows_min"].as_u64().expect("rows") >= 360, "{case}");
        assert!(case["solved"].as_u64().expect("solved") > 0, "{case}");
        assert_eq!(case["stopped"], 0, "{case}");
        // The screen hands the QP only the rows that may bind within the speed box.
        let (rows, qp_rows) = (
            case["rows_mean"].as_f64().expect("rows"),
            case["qp_rows_mean"].as_f64().expect("QP rows"),
        );
        assert!(qp_rows < rows / 4.0, "{case}");
        // The shield driving the arm among them keeps it clear.
        if case["driven"] == true {
            assert!(case["min_h_m"].as_f64().expect("least h") > 0.0, "{case}");
        }
        let t = &case["per_call"];
        assert!(
            t["p50"].as_f64().expect("p50") <= t["max"].as_f64().expect("max"),
            "{case}"
        );
    }
}
