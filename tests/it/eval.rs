//! Evaluation: the report's arithmetic against hand-computed numbers, shards that merge into
//! exactly what one run produces, and the `eval` command's report with every table and figure.
//! Past 500 lines on purpose: the shard, merge and determinism tests share one plan-and-compare
//! helper set, which a split would have to make public to both halves.

use std::path::Path;

use shared_control::config::Setup;
use shared_control::control::reward::Returns;
use shared_control::control::{ControllerKind, Controllers};
use shared_control::episode::{AxisRmse, Summary, TimingStats};
use shared_control::eval::aggregate::{self, GroupStats};
use shared_control::eval::results::{Output, Results};
use shared_control::eval::stats::{MeanStd, compute_figures, relative_change};
use shared_control::eval::{self, Contender, EpisodeRow, Plan, Shard, TraceSource};
use shared_control::reference::synth::{self, TraceSet};
use shared_control::timing::MicrosHistogram;

use crate::common::{setup, shared_control};

fn summary(j_n: f64, j_hat_n: f64, collisions: usize, min_distance: f64, rmse_x: f64, steps: usize) -> Summary {
    Summary {
        controller: String::new(),
        trace: String::new(),
        steps,
        duration_s: steps as f64 * 0.05,
        returns: Returns { j_n, j_hat_n },
        collisions,
        min_distance_m: Some(min_distance),
        tracking_rmse_m: AxisRmse {
            x: rmse_x,
            y: 0.0,
            z: 0.0,
            norm: rmse_x,
        },
        free_space_error_m: None,
        free_space_lag_m: None,
        stalled_s: 0.0,
        compute_us: TimingStats {
            mean: 1.0,
            p50: 1.0,
            p99: 1.0,
            max: 1.0,
        },
        controller_report: Default::default(),
        link_report: Default::default(),
    }
}

fn row(set: &str, index: usize, controller: ControllerKind, s: Summary) -> EpisodeRow {
    EpisodeRow {
        set: set.to_owned(),
        trace_index: index,
        controller: controller.into(),
        summary: Some(s),
        error: None,
    }
}

fn plan(controllers: Vec<ControllerKind>, sets: Vec<TraceSet>, trajectories: usize, duration_s: f64) -> Plan {
    Plan {
        controllers: controllers.into_iter().map(Contender::from).collect(),
        source: TraceSource::Generated {
            sets,
            trajectories,
            duration_s,
            seed: 11,
        },
        setup: serde_json::json!({ "scene": "embedded" }),
        scenes: Default::default(),
        table_height_m: Some(0.0),
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9 * b.abs().max(1.0)
}

#[test]
fn mean_std_and_relative_change_match_hand_computation() {
    let m = MeanStd::of(&[-1.0, -2.0, -3.0, -6.0]).expect("values");
    assert!(close(m.mean, -3.0));
    // Σ(v − mean)² = 4 + 1 + 0 + 9 = 14, over n − 1 = 3.
    assert!(close(m.std, (14.0f64 / 3.0).sqrt()));
    assert_eq!(MeanStd::of(&[5.0]).map(|m| m.std), Some(0.0));
    assert_eq!(MeanStd::of(&[]), None);
    // The paper's set3 DRL figure: −2.70 against −1.91 is 41 % more cost; MPC −1.72 is 10 % less.
    assert!(close(relative_change(-2.70, -1.91).expect("base"), 0.79 / 1.91));
    assert!(close(relative_change(-1.72, -2.13).expect("base"), -0.41 / 2.13));
    assert_eq!(relative_change(-1.0, 0.0), None);
}

#[test]
fn groups_aggregate_rows_per_set_and_controller() {
    let plan = plan(
        vec![ControllerKind::Drl, ControllerKind::Mpc],
        vec![TraceSet::Set1, TraceSet::Set3],
        2,
        40.0,
    );
    let (drl, mpc) = (ControllerKind::Drl, ControllerKind::Mpc);
    let rows = vec![
        row("set1", 0, drl, summary(-10.0, -20.0, 0, 0.05, 0.3, 100)),
        row("set1", 0, mpc, summary(-12.0, -30.0, 3, 0.0, 0.1, 100)),
        row("set1", 1, drl, summary(-20.0, -40.0, 0, 0.02, 0.4, 300)),
        row("set1", 1, mpc, summary(-14.0, -30.0, 0, 0.01, 0.1, 300)),
        row("set3", 0, drl, summary(-30.0, -60.0, 0, 0.04, 0.5, 100)),
        EpisodeRow {
            set: "set3".to_owned(),
            trace_index: 1,
            controller: drl.into(),
            summary: None,
            error: Some("link failed".to_owned()),
        },
        row("set3", 0, mpc, summary(-13.0, -33.0, 0, 0.03, 0.2, 100)),
        row("set3", 1, mpc, summary(-13.0, -33.0, 0, 0.03, 0.2, 100)),
    ];
    let groups = aggregate::groups(&plan, &rows, &Default::default());
    let names: Vec<(String, ControllerKind)> = groups
        .iter()
        .map(|g| (g.set.clone(), g.controller.controller))
        .collect();
    assert_eq!(
        names,
        vec![
            ("set1".to_owned(), drl),
            ("set1".to_owned(), mpc),
            ("set3".to_owned(), drl),
            ("set3".to_owned(), mpc)
        ]
    );
    let g: &GroupStats = &groups[0];
    assert_eq!((g.episodes, g.failed), (2, 0));
    assert!(close(g.j_n.expect("j_n").mean, -15.0));
    assert!(close(g.j_n.expect("j_n").std, 50f64.sqrt()));
    assert!(close(g.j_hat_n.expect("j_hat_n").mean, -30.0));
    assert_eq!(g.min_distance_m, Some(0.02));
    assert!(close(g.mean_min_distance_m.expect("min"), 0.035));
    // Pooled over steps: √((0.3²·100 + 0.4²·300) / 400).
    assert!(close(
        g.tracking_rmse_m.expect("rmse").x,
        ((0.09 * 100.0 + 0.16 * 300.0) / 400.0f64).sqrt()
    ));
    assert_eq!(g.change_vs_set1, None);

    let m = &groups[1];
    assert_eq!((m.collision_steps, m.colliding_episodes), (3, 1));
    assert_eq!(m.min_distance_m, Some(0.0));

    let d3 = &groups[2];
    assert_eq!((d3.episodes, d3.failed), (1, 1));
    let change = d3.change_vs_set1.expect("set3 against set1");
    assert!(close(change.j_n, -30.0 / -15.0 - 1.0));
    assert!(close(change.j_hat_n, -60.0 / -30.0 - 1.0));
    let m3 = groups[3].change_vs_set1.expect("set3 against set1");
    assert!(close(m3.j_n, -13.0 / -13.0 - 1.0));

    // DRL better on set1 (−15 > −13? no: MPC −13 is better), so finding 1 does not reproduce;
    // DRL +100 % on set3 against MPC 0 %: finding 2 does.
    let findings = aggregate::findings(&groups);
    assert_eq!(findings.len(), 2);
    assert_eq!(findings[0].reproduced, Some(false));
    assert_eq!(findings[1].reproduced, Some(true));
    let only_drl = aggregate::groups(&plan_with(vec![drl], vec![TraceSet::Set1]), &rows, &Default::default());
    assert!(aggregate::findings(&only_drl).iter().all(|f| f.reproduced.is_none()));
}

fn plan_with(controllers: Vec<ControllerKind>, sets: Vec<TraceSet>) -> Plan {
    plan(controllers, sets, 2, 40.0)
}

#[test]
fn latency_histogram_bounds_quantiles_and_merges_exactly() {
    let times: Vec<f64> = (1..=1000).map(|i| i as f64).collect();
    let mut all = MicrosHistogram::default();
    let (mut a, mut b) = (MicrosHistogram::default(), MicrosHistogram::default());
    for (i, t) in times.iter().enumerate() {
        all.record(*t);
        if i % 3 == 0 { a.record(*t) } else { b.record(*t) }
    }
    all.record(f64::NAN);
    assert_eq!(all.count(), 1000);
    assert!(close(all.mean_us(), 500.5));
    assert_eq!(all.max_us(), 1000.0);
    let p99 = all.quantile_us(0.99);
    assert!((990.0..=990.0 * 1.024).contains(&p99), "p99 bound {p99}");
    let p50 = all.quantile_us(0.5);
    assert!((500.0..=500.0 * 1.024).contains(&p50), "p50 bound {p50}");
    a.merge(&b);
    assert_eq!(a.count(), all.count());
    for p in [0.01, 0.25, 0.5, 0.9, 0.99, 1.0] {
        assert_eq!(a.quantile_us(p), all.quantile_us(p), "quantile {p} after the merge");
    }
}

#[test]
fn shards_parse_and_split_the_plan_disjointly() {
    assert_eq!("1/4".parse::<Shard>(), Ok(Shard { index: 1, count: 4 }));
    for bad in ["4/4", "0/0", "1", "a/b", "-1/2"] {
        let e = bad.parse::<Shard>().expect_err(bad);
        assert!(e.contains("i/n"), "{e}");
    }
    let p = plan(
        vec![ControllerKind::Direct],
        vec![TraceSet::Set1, TraceSet::Set2],
        5,
        10.0,
    );
    let traces = p.source.traces();
    assert_eq!(traces.len(), 10);
    for t in &traces {
        let holders = (0..3).filter(|i| Shard { index: *i, count: 3 }.holds(t)).count();
        assert_eq!(holders, 1);
    }
}

/// An output with the timing (the only thing that differs between runs) taken out.
fn without_timing(mut output: Output) -> Output {
    let r = &mut output.results;
    r.wall_s = 0.0;
    r.threads = 0;
    r.latency.clear();
    for g in &mut r.groups {
        g.compute = compute_figures(&MicrosHistogram::default());
    }
    for c in &mut r.compute_by_controller {
        c.figures = compute_figures(&MicrosHistogram::default());
    }
    for e in &mut r.episodes {
        if let Some(s) = &mut e.summary {
            s.compute_us = TimingStats::from_samples(&[]);
        }
    }
    output
}

fn run_plan(plan: &Plan, shard: Option<Shard>, setup: &Setup, controllers: &Controllers, dir: &Path) -> Output {
    let evaluation = eval::evaluate(plan, shard, setup, controllers, None, &|| {}).expect("evaluation runs");
    let output = Output {
        results: Results::new(plan.clone(), shard, &evaluation, 1, 1.0),
        series: evaluation.series,
        learning_curves: Vec::new(),
    };
    output.write(dir).expect("output written");
    Output::read(dir).expect("output reads back")
}

#[test]
fn merged_shards_equal_one_unsharded_run() {
    let setup = setup();
    let controllers = setup.controllers(&Default::default()).expect("shipped policy");
    let plan = plan(
        vec![ControllerKind::Drl, ControllerKind::Mpc, ControllerKind::Direct],
        vec![TraceSet::Set1, TraceSet::Set3],
        3,
        8.0,
    );
    let tmp = tempfile::tempdir().expect("tempdir");
    let whole = run_plan(&plan, None, &setup, &controllers, &tmp.path().join("whole"));
    assert_eq!(whole.results.episodes.len(), 18);
    assert_eq!(whole.series.len(), 6, "first trace of each set, every controller");
    let shards: Vec<Output> = (0..2)
        .map(|i| {
            let shard = Shard { index: i, count: 2 };
            run_plan(
                &plan,
                Some(shard),
                &setup,
                &controllers,
                &tmp.path().join(format!("shard{i}")),
            )
        })
        .collect();
    assert_eq!(shards[0].results.episodes.len() + shards[1].results.episodes.len(), 18);
    // Given in either order.
    let merged = Output::merge(vec![shards[1].clone(), shards[0].clone()]).expect("merge");
    let (merged, whole) = (without_timing(merged), without_timing(whole));
    assert_eq!(merged.results, whole.results);
    assert_eq!(merged.series, whole.series);

    // Refused: a missing shard, a shard twice, a different plan.
    let e = Output::merge(vec![shards[0].clone()]).expect_err("missing shard");
    assert!(e.to_string().contains("missing shard(s) 1/2"), "{e}");
    let e = Output::merge(vec![shards[0].clone(), shards[0].clone()]).expect_err("twice");
    assert!(e.to_string().contains("given twice"), "{e}");
    let mut other = shards[1].clone();
    other.results.plan.controllers.pop();
    let e = Output::merge(vec![shards[0].clone(), other]).expect_err("other plan");
    assert!(e.to_string().contains("different plan"), "{e}");
}

#[test]
fn eval_command_writes_every_table_and_figure() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("report");
    let o = shared_control(&[
        "eval",
        "--trajectories",
        "4",
        "--duration",
        "20",
        "--out",
        &out.display().to_string(),
        "--compare-curve",
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("urdf/naf-policy-scene")
            .display()
            .to_string(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let aggregate: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    let groups = aggregate["groups"].as_array().expect("groups");
    assert_eq!(groups.len(), 9, "3 sets × 3 controllers");
    assert!(groups.iter().all(|g| g["episodes"] == 4));
    assert_eq!(aggregate["findings"].as_array().map(Vec::len), Some(2));

    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    for heading in [
        "## Table 2",
        "## Table 3",
        "## Do the paper's findings reproduce?",
        "## Collisions and tracking",
        "## Compute time per tick",
        "## Figures",
    ] {
        assert!(report.contains(heading), "report lacks {heading}");
    }
    for set in ["set1", "set2", "set3"] {
        for figure in [format!("tracking_{set}.svg"), format!("joint_speeds_{set}.svg")] {
            let svg = std::fs::read_to_string(out.join(&figure)).expect("figure written");
            assert!(svg.contains("<svg") && svg.contains("<polyline"), "{figure} has lines");
            assert!(report.contains(&format!("]({figure})")), "report links {figure}");
            printable(&out.join(&figure));
        }
        let tracking = std::fs::read_to_string(out.join(format!("tracking_{set}.svg"))).expect("figure");
        // Fig. 7's overlay: every controller in one panel per axis, named as the paper does.
        for label in ["DRL p<tspan", "MPC p<tspan", "direct p<tspan"] {
            assert!(tracking.contains(label), "tracking_{set}.svg lacks {label}");
        }
        assert!(
            !tracking.contains(" — "),
            "tracking_{set}.svg still titles panels per controller"
        );
        for controller in ["drl", "mpc", "direct"] {
            assert!(out.join("series").join(format!("{set}_{controller}.csv")).exists());
            assert!(report.contains(&format!("| {set} | {controller} |")));
        }
    }
    assert!(out.join("learning_curve.svg").exists() && report.contains("](learning_curve.svg)"));
    printable(&out.join("learning_curve.svg"));
    assert!(report.contains("also beside its SVG as a PDF"), "{report}");
    // Both trainings' curves, as Fig. 4 compares them, each with its legend entry.
    let curve = std::fs::read_to_string(out.join("learning_curve.svg")).expect("curve");
    for label in [
        "exact box: J",
        "exact box (naf-policy-scene): J",
        "20-episode average",
        "×10⁴",
    ] {
        assert!(curve.contains(label), "learning_curve.svg lacks {label}");
    }
    let read = Output::read(&out).expect("output read back");
    let labels: Vec<&str> = read.learning_curves.iter().map(|c| c.label.as_str()).collect();
    assert_eq!(labels, ["exact box", "exact box (naf-policy-scene)"]);
    assert!(read.learning_curves.iter().all(|c| c.points.len() >= 100));
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).expect("results.json")).expect("JSON");
    let episodes = results["episodes"].as_array().expect("episodes");
    assert_eq!(episodes.len(), 36);
    assert!(
        episodes
            .iter()
            .all(|e| e["summary"]["J_n"].as_f64().is_some_and(f64::is_finite))
    );
}

#[test]
fn eval_command_takes_user_traces_and_shards_merge_on_the_command_line() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let traces = tmp.path().join("recorded");
    std::fs::create_dir(&traces).expect("mkdir");
    for i in 0..3 {
        let trace = synth::generate(TraceSet::Set2, 5, i, 10.0);
        std::fs::write(traces.join(format!("hand-{i}.csv")), trace.to_csv()).expect("write");
    }
    let dir = |name: &str| tmp.path().join(name).display().to_string();
    let traces_arg = traces.display().to_string();
    let base = ["eval", "--controllers", "direct,drl", "--traces", &traces_arg];
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = base.to_vec();
        args.extend_from_slice(extra);
        let o = shared_control(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        o
    };
    run(&["--out", &dir("whole")]);
    run(&["--shard", "0/2", "--out", &dir("s0")]);
    run(&["--shard", "1/2", "--out", &dir("s1")]);
    let o = shared_control(&["eval", "merge", &dir("s0"), &dir("s1"), "--out", &dir("merged")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |d: &str| without_timing(Output::read(Path::new(&dir(d))).expect("output"));
    let (whole, merged) = (read("whole"), read("merged"));
    assert_eq!(merged.results, whole.results);
    assert_eq!(whole.results.episodes.len(), 6);
    assert_eq!(whole.results.plan.source.sets(), vec!["recorded".to_owned()]);
    let report = std::fs::read_to_string(tmp.path().join("merged/report.md")).expect("report");
    assert!(report.contains("3 user trace files"));
    assert!(report.contains("tracking_recorded.svg"));

    // The merged report cannot be written over one of its inputs.
    let before = std::fs::read(tmp.path().join("s1/results.json")).expect("results");
    let o = shared_control(&["eval", "merge", &dir("s0"), &dir("s1"), "--out", &dir("s1")]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("is one of the shard outputs"));
    let after = std::fs::read(tmp.path().join("s1/results.json")).expect("results");
    assert!(before == after, "the shard's results are intact");
    // Shards run with different parameters at the same path do not merge.
    let params = tmp.path().join("params.toml");
    let params_arg = params.display().to_string();
    std::fs::write(&params, shared_control::config::embedded::PARAMS).expect("write");
    run(&["--shard", "0/2", "--params", &params_arg, "--out", &dir("p0")]);
    std::fs::write(
        &params,
        shared_control::config::embedded::PARAMS.replace("gain = 8.0", "gain = 0.5"),
    )
    .expect("write");
    run(&["--shard", "1/2", "--params", &params_arg, "--out", &dir("p1")]);
    let o = shared_control(&["eval", "merge", &dir("p0"), &dir("p1"), "--out", &dir("pm")]);
    assert!(!o.status.success(), "gains 8.0 and 0.5 merged");
    assert!(String::from_utf8_lossy(&o.stderr).contains("different plan"));

    // A malformed file stops the run with its name and line, before anything runs.
    std::fs::write(traces.join("broken.csv"), "t,x,y,z\n0,0.4,0.1,0.3\n0.1,0.4,oops,0.3\n").expect("write");
    let o = shared_control(&[
        "eval",
        "--controllers",
        "direct",
        "--traces",
        &traces_arg,
        "--out",
        &dir("bad"),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("broken.csv:3"), "{err}");
    assert!(!tmp.path().join("bad/results.json").exists());
    // Sets and user traces do not mix; a shard must be i/n.
    let o = shared_control(&["eval", "--traces", &traces_arg, "--sets", "set1", "--out", &dir("x")]);
    assert!(!o.status.success());
    let o = shared_control(&["eval", "--shard", "2/2", "--out", &dir("x")]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("i/n"));
}

#[test]
fn an_evaluation_without_controllers_or_traces_is_refused() {
    let setup = setup();
    let controllers = setup.controllers(&Default::default()).expect("shipped policy");
    let none = plan(vec![], vec![TraceSet::Set1], 1, 10.0);
    assert!(eval::evaluate(&none, None, &setup, &controllers, None, &|| {}).is_err());
    let empty = plan(vec![ControllerKind::Direct], vec![], 1, 10.0);
    assert!(eval::evaluate(&empty, None, &setup, &controllers, None, &|| {}).is_err());
}

/// Two processes that keep both cores busy while they live.
struct Load(Vec<std::process::Child>);

impl Load {
    fn start() -> Self {
        Self(
            (0..2)
                .map(|_| {
                    std::process::Command::new("sh")
                        .args(["-c", "while :; do :; done"])
                        .spawn()
                        .expect("a busy loop starts")
                })
                .collect(),
        )
    }
}

impl Drop for Load {
    fn drop(&mut self) {
        for child in &mut self.0 {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

#[test]
fn the_same_evaluation_gives_the_same_numbers_alone_and_on_a_loaded_machine() {
    let tmp = tempfile::tempdir().expect("tempdir");
    // A QP budget no solve meets (1 µs): were it applied offline, every MPC tick would fall back.
    let params = tmp.path().join("params.toml");
    std::fs::write(
        &params,
        shared_control::config::embedded::PARAMS
            .replace("solver_time_limit_s = 0.03", "solver_time_limit_s = 0.000001"),
    )
    .expect("write");
    let dir = |name: &str| tmp.path().join(name).display().to_string();
    let params_arg = params.display().to_string();
    // The same command each time; `threads` sets rayon's worker threads.
    let eval = |out: &str, params: Option<&str>, threads: Option<&str>| {
        let out = dir(out);
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_shared-control"));
        command.args([
            "eval",
            "--controllers",
            "drl,mpc",
            "--sets",
            "set1,set2",
            "--trajectories",
            "2",
        ]);
        command.args(["--duration", "12", "--seed", "2026", "--out", out.as_str()]);
        if let Some(p) = params {
            command.args(["--params", p]);
        }
        if let Some(n) = threads {
            command.env("RAYON_NUM_THREADS", n);
        }
        let o = command.output().expect("eval runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        without_timing(Output::read(Path::new(&out)).expect("output"))
    };
    let alone = eval("alone", Some(&params_arg), None);
    let loaded = {
        let _load = Load::start();
        eval("loaded", Some(&params_arg), None)
    };
    assert_eq!(alone.results, loaded.results, "the load changed the numbers");
    assert_eq!(alone.series, loaded.series);
    // Nor does the number of worker threads (rayon's split of the traces, and the order in
    // which episodes finish).
    let one = eval("one", Some(&params_arg), Some("1"));
    assert_eq!(alone.results, one.results, "one worker thread changed the numbers");
    // And the budget never acted: the episodes are those of the shipped parameters.
    let shipped = eval("shipped", None, None);
    assert_eq!(alone.results.episodes, shipped.results.episodes);
    for episode in &alone.results.episodes {
        let summary = episode.summary.as_ref().expect("summary");
        if let Some(mpc) = summary.controller_report.mpc {
            assert_eq!(mpc.fallback_ticks, 0, "{mpc:?}");
        }
    }
}

#[test]
fn training_writes_the_same_policy_alone_and_on_a_loaded_machine() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let train = |out: &str| {
        let out = tmp.path().join(out);
        let o = shared_control(&[
            "train",
            "--episodes",
            "6",
            "--seed",
            "3",
            "--out",
            out.to_str().expect("path"),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out.join("policy.safetensors")).expect("policy written")
    };
    let alone = train("alone");
    let loaded = {
        let _load = Load::start();
        train("loaded")
    };
    assert!(alone == loaded, "the policy depends on the machine's load");
}

/// A figure that prints as it is at a paper's 7 in width: no text under 8 pt there, real
/// subscripts, and its PDF (7 in wide) and PNG (twice its pixels) beside it.
fn printable(svg_path: &Path) {
    use shared_control::eval::figures::{PX_PER_INCH, WIDTH};
    let svg = std::fs::read_to_string(svg_path).expect("svg");
    let name = svg_path.display();
    assert!(
        svg.contains(&format!(r#"width="{WIDTH}""#)),
        "{name} is not {WIDTH} px wide"
    );
    let sizes: Vec<f64> = svg
        .split("font-size=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .filter(|size| !size.ends_with('%'))
        .map(|size| size.trim_end_matches("px").parse().expect("a font size"))
        .collect();
    assert!(!sizes.is_empty(), "{name} has no text");
    let smallest_pt = sizes.iter().copied().fold(f64::INFINITY, f64::min) * 72.0 / f64::from(PX_PER_INCH);
    assert!(smallest_pt >= 8.0, "{name}: text of {smallest_pt:.1} pt at 7 in");
    assert!(
        svg.contains(r#"<tspan baseline-shift="sub""#)
            && ["p_d", "p_e", "q̇_d", "J_n"].iter().all(|raw| !svg.contains(raw)),
        "{name}: p_d without a subscript"
    );
    let pdf = std::fs::read(svg_path.with_extension("pdf")).expect("pdf beside the svg");
    assert!(pdf.starts_with(b"%PDF-"), "{name}: not a PDF");
    let text = String::from_utf8_lossy(&pdf);
    let page_width: f64 = text
        .split("/MediaBox [0 0 ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|w| w.parse().ok())
        .expect("a MediaBox");
    assert!(
        (page_width - 504.0).abs() < 0.01,
        "{name}: the PDF is {page_width} pt wide, not 7 in (504 pt)"
    );
    assert!(
        text.contains("/FontFile2") || text.contains("/FontFile3"),
        "{name}: the PDF embeds no font (its text would be lost)"
    );
    let png = std::fs::read(svg_path.with_extension("png")).expect("png beside the svg");
    assert!(png.starts_with(b"\x89PNG"), "{name}: not a PNG");
    let width = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
    assert_eq!(width, 2 * WIDTH, "{name}: the PNG is {width} px wide");
}

#[test]
fn figure_text_gets_real_subscripts_but_tags_do_not() {
    use shared_control::eval::export::subscripts;
    assert_eq!(
        subscripts(r#"<text id="a_b">p_d and q̇_d, J_n</text>"#),
        r#"<text id="a_b">p<tspan baseline-shift="sub" font-size="75%">d</tspan> and q̇<tspan baseline-shift="sub" font-size="75%">d</tspan>, J<tspan baseline-shift="sub" font-size="75%">n</tspan></text>"#
    );
    assert_eq!(
        subscripts("<text>snake _case 3_4</text>"),
        "<text>snake _case 3_4</text>"
    );
}

#[test]
fn a_line_that_retraces_an_earlier_one_is_drawn_dashed_over_it_in_the_tracking_figure() {
    use shared_control::control::ControllerKind;
    use shared_control::eval::Contender;
    use shared_control::eval::figures;
    use shared_control::eval::series::{Series, SeriesSample};
    let samples = |offset: f64| -> Vec<SeriesSample> {
        (0..200)
            .map(|i| {
                let t = i as f64 * 0.05;
                let p = nalgebra::Point3::new(0.4 + 0.1 * t.sin() + offset, 0.1, 0.3);
                SeriesSample {
                    t,
                    p_d: p,
                    p_e: p,
                    qd: Default::default(),
                    mpc_in_charge: false,
                }
            })
            .collect()
    };
    let series = |kind, offset| Series {
        set: "set1".into(),
        controller: Contender::raw(kind),
        samples: samples(offset),
    };
    // DRL, the hybrid on exactly DRL's path, and the MPC elsewhere.
    let (drl, mut hybrid, mpc) = (
        series(ControllerKind::Drl, 0.0),
        series(ControllerKind::Hybrid, 0.0),
        series(ControllerKind::Mpc, 0.05),
    );
    // The hybrid hands over from 3 s to 5 s.
    for x in &mut hybrid.samples {
        x.mpc_in_charge = (3.0..5.0).contains(&x.t);
    }
    let dir = std::env::temp_dir().join(format!("retrace-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("tracking.svg");
    figures::tracking(&path, "set1", &[&drl, &hybrid, &mpc], Some(0.0)).expect("figure");
    let svg = std::fs::read_to_string(&path).expect("svg");
    // Paths in a colour: one polyline a panel for a solid line, many short ones for a dashed.
    let strokes = |kind: ControllerKind| {
        let [r, g, b] = kind.colour().0;
        svg.matches(&format!("stroke=\"#{r:02X}{g:02X}{b:02X}\"")).count()
    };
    assert!(
        strokes(ControllerKind::Hybrid) > 10 * strokes(ControllerKind::Drl),
        "the hybrid's line is not dashed"
    );
    assert!(strokes(ControllerKind::Mpc) < 10, "a line of its own stays solid");
    assert!(
        svg.contains("= an earlier line"),
        "the legend says which line retraces another"
    );
    // The hand-over is shaded in each panel (and the legend), and the table top drawn in z.
    assert!(
        svg.contains("MPC in charge of hybrid"),
        "the legend names the hand-over"
    );
    let light = ControllerKind::Mpc
        .colour()
        .0
        .map(|c| (255.0 - (255.0 - f64::from(c)) * 0.35).round() as u8);
    let fill = format!("fill=\"#{:02X}{:02X}{:02X}\"", light[0], light[1], light[2]);
    let bands = regex_lite_count(&svg, "<rect ", &fill);
    assert!(
        bands >= 4,
        "{bands} rectangles in {fill}: a band per panel and the legend's"
    );
    assert!(svg.contains("table top"), "the legend names the table top");
    assert!(svg.contains("stroke=\"#8C6239\""), "the table top is drawn");
    std::fs::remove_dir_all(&dir).ok();
}

/// How many of `text`'s elements that start with `start` carry `attribute` (`<rect ` with a fill).
fn regex_lite_count(text: &str, start: &str, attribute: &str) -> usize {
    text.split(start)
        .skip(1)
        .filter(|element| element.split('>').next().is_some_and(|e| e.contains(attribute)))
        .count()
}

#[test]
fn a_joint_speed_panel_of_a_small_range_prints_every_tick_label_once() {
    use shared_control::control::ControllerKind;
    use shared_control::eval::Contender;
    use shared_control::eval::figures;
    use shared_control::eval::series::{Series, SeriesSample};
    // Set 3's slow joints: speeds within ±0.1 rad/s, which one decimal printed as 0.1, 0.1, 0.0, …
    let samples = (0..200)
        .map(|i| {
            let t = i as f64 * 0.05;
            let p = nalgebra::Point3::new(0.4, 0.1, 0.3);
            let qd = shared_control::robot::JointVector::from_element(0.1 * (t * 0.7).sin());
            SeriesSample {
                t,
                p_d: p,
                p_e: p,
                qd,
                mpc_in_charge: false,
            }
        })
        .collect();
    let series = Series {
        set: "set3".into(),
        controller: Contender::raw(ControllerKind::Mpc),
        samples,
    };
    let dir = std::env::temp_dir().join(format!("labels-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("joint_speeds.svg");
    figures::joint_speeds(&path, "set3", &[&series]).expect("figure");
    let svg = std::fs::read_to_string(&path).expect("svg");
    // The y labels are the texts with a decimal point (the time axis prints whole seconds).
    let labels: Vec<&str> = svg
        .split("</text>")
        .filter_map(|t| t.rsplit('>').next().map(str::trim))
        .filter(|t| t.contains('.') && t.trim_start_matches('-').parse::<f64>().is_ok())
        .collect();
    assert!(labels.len() >= 4, "y labels {labels:?}");
    let mut unique = labels.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), labels.len(), "y labels printed alike: {labels:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_real_set_runs_recorded_human_motion_beside_the_generated_ones() {
    let setup = setup();
    let controllers = setup.controllers(&Default::default()).expect("shipped policy");
    let plan = plan(
        vec![ControllerKind::Mpc, ControllerKind::Direct],
        vec![TraceSet::Set1, TraceSet::Real],
        2,
        8.0,
    );
    let tmp = tempfile::tempdir().expect("tempdir");
    let output = run_plan(&plan, None, &setup, &controllers, tmp.path());
    let real: Vec<_> = output.results.episodes.iter().filter(|e| e.set == "real").collect();
    assert_eq!(real.len(), 4, "2 traces × 2 controllers");
    for e in &real {
        let s = e.summary.as_ref().expect("the episode ran");
        // Two different shapes, each as long as it lasts (not the 8 s of the generated ones).
        assert!(
            s.steps as f64 * 0.05 > 10.0,
            "trace {}: {} steps",
            e.trace_index,
            s.steps
        );
        // The MPC keeps the arm off the box the hand's drawing passes through (`direct` does not).
        if e.controller.controller == ControllerKind::Mpc {
            assert_eq!(s.collisions, 0, "mpc on real trace {}", e.trace_index);
        }
    }
    let report = std::fs::read_to_string(tmp.path().join("report.md")).expect("report.md");
    assert!(
        report.contains("**`real`** is recorded human motion"),
        "the report says what `real` is"
    );
    // The CLI takes it by name.
    assert_eq!("real".parse::<TraceSet>(), Ok(TraceSet::Real));
}

#[test]
fn the_shipped_failure_parameters_are_the_defaults() {
    assert_eq!(
        setup().params.failure,
        shared_control::episode::failure::FailureParams::default()
    );
}
