//! `report.md`: the evaluation as a reader wants it — the plan, Table 2 (set1), Table 3 (every
//! set, and the change relative to set1), whether the paper's findings reproduce, collisions and
//! tracking, compute time, and the figures (drawn here, by [`super::figures`]).

use std::fmt::Write as _;
use std::path::Path;

use super::aggregate::{self, BASE_SET, FollowingFigures, GroupStats};
use super::export::{self, ExportError};
use super::figures;
use super::results::{Output, OutputError};
use super::series::Series;
use super::stats::MeanStd;
use super::{Contender, RANDOM_SCENE_HOME_CLEARANCE_M, Scenes, TraceSource};
use crate::episode::{FREE_SPACE_M, SETTLE_S, STALL_ERROR_M, STALL_SPEED_M_S};
use crate::reference::synth::TraceSet;

/// The figures drawn into an output directory.
#[derive(Debug, Clone)]
pub struct DrawnFigures {
    /// The SVGs' file names.
    pub svgs: Vec<String>,
    /// Every SVG also has its PDF and PNG beside it; or why not.
    pub print_copies: Result<(), String>,
}

impl DrawnFigures {
    /// Every file written: each SVG, and its PDF and PNG when they were made.
    pub fn files(&self) -> Vec<String> {
        let with = |svg: &String| -> Vec<String> {
            let mut files = vec![svg.clone()];
            if self.print_copies.is_ok() {
                let stem = svg.trim_end_matches(".svg");
                files.extend([format!("{stem}.pdf"), format!("{stem}.png")]);
            }
            files
        };
        self.svgs.iter().flat_map(with).collect()
    }
}

/// Draws every figure the output has data for into `dir`, each as SVG and, where the machine
/// has a font to set its text in, as PDF and PNG beside it ([`export`]).
pub fn draw_figures(dir: &Path, output: &Output) -> Result<DrawnFigures, OutputError> {
    let mut files = Vec::new();
    for set in output.results.plan.source.sets() {
        let series: Vec<&Series> = output.series.iter().filter(|s| s.set == set).collect();
        if series.is_empty() {
            continue;
        }
        let name = format!("tracking_{set}.svg");
        figures::tracking(&dir.join(&name), &set, &series, output.results.plan.table_height_m)?;
        files.push(name);
        let name = format!("joint_speeds_{set}.svg");
        figures::joint_speeds(&dir.join(&name), &set, &series)?;
        files.push(name);
    }
    if !output.learning_curves.is_empty() {
        let name = "learning_curve.svg".to_owned();
        figures::learning_curve(&dir.join(&name), &output.learning_curves)?;
        files.push(name);
    }
    let mut print_copies = Ok(());
    for svg in &files {
        match export::print_copies(&dir.join(svg)) {
            Ok(_) => {}
            Err(e @ ExportError::NoFonts) => {
                tracing::warn!("{e}");
                print_copies = Err(e.to_string());
                break;
            }
            Err(e) => return Err(OutputError::Export(e)),
        }
    }
    Ok(DrawnFigures {
        svgs: files,
        print_copies,
    })
}

/// ×10⁴, as the paper's tables print J_n.
fn e4(value: Option<MeanStd>, pick: fn(MeanStd) -> f64) -> String {
    value.map_or("–".to_owned(), |v| format!("{:.3}", pick(v) / 1e4))
}

fn percent(value: Option<f64>) -> String {
    value.map_or("–".to_owned(), |v| format!("{:+.1} %", v * 100.0))
}

fn millimetres(value: Option<f64>) -> String {
    value.map_or("–".to_owned(), |v| format!("{:.1}", v * 1e3))
}

/// The report's text; `figures` are what [`draw_figures`] wrote.
pub fn markdown(output: &Output, figures: &DrawnFigures) -> String {
    let figure_files = &figures.svgs;
    let r = &output.results;
    let mut md = String::new();
    let controllers: Vec<String> = r.plan.controllers.iter().map(|c| c.to_string()).collect();
    let sets = r.plan.source.sets();
    let _ = writeln!(md, "# Evaluation: {} on {}\n", controllers.join(", "), sets.join(", "));
    if r.plan.controllers.iter().any(|c| c.shielded) {
        let _ = writeln!(
            md,
            "**`+shield`** marks a controller with the safety shield under it: every command filtered against the scene at the arm's 2 ms sub-steps. The raw controllers are the paper's; Tables 2 and 3 are theirs. Each shielded episode's shield figures are under `shield` in `results.json`.\n"
        );
    }
    match &r.plan.source {
        TraceSource::Generated {
            trajectories,
            duration_s,
            seed,
            sets,
        } => {
            let _ = writeln!(
                md,
                "{trajectories} generated trajectories of {duration_s} s per set (seed {seed}), every controller on every trajectory, on the simulated UR5 from its home configuration."
            );
            if sets.contains(&TraceSet::Real) {
                let _ = writeln!(
                    md,
                    "\n**`real`** is recorded human motion, not generated: the LASA handwriting demonstrations (29 shapes, 7 demonstrations each; `urdf/traces/lasa.csv`) mapped into the training set's ranges and speed, each as long as it lasts (seed and duration do not apply; trajectory i is shape i mod 29)."
                );
            }
        }
        TraceSource::Files { set, files } => {
            let _ = writeln!(
                md,
                "{} user trace files (set `{set}`), every controller on every trace, on the simulated UR5 from its home configuration.",
                files.len()
            );
        }
    }
    let random = |seed: u64, moving: &str| {
        format!(
            "**Random scenes{moving}** (seed {seed}): each trace runs in a scene of its own, one to three boxes of random size and place on the table, a third of them thin posts, the arm at home at least {:.0} cm from each. The paper's DRL policy (`drl`) observes only the first box; the scene-aware one (`drl-scene`) the three nearest the tool.",
            RANDOM_SCENE_HOME_CLEARANCE_M * 100.0
        )
    };
    match r.plan.scenes {
        Scenes::Setup => {}
        Scenes::Random { seed } => {
            let _ = writeln!(md, "{}", random(seed, ""));
        }
        Scenes::Moving { seed } => {
            let _ = writeln!(
                md,
                "{} The first box of each crosses the region back and forth at 0.1–0.3 m/s (the arm at home clear of it all the way); the MPC predicts it at constant velocity (38d).",
                random(seed, " with a moving box")
            );
        }
    }
    let shard = r
        .shard
        .map_or(String::new(), |s| format!(" This is shard {s} of the plan."));
    let _ = writeln!(
        md,
        "Setup: `{}`. shared-control {}, {} worker thread(s), {:.1} s of evaluation.{shard}\n",
        r.plan.setup, r.version, r.threads, r.wall_s
    );
    let _ = writeln!(
        md,
        "J_n (39) sums the reward (26)–(29) over an episode, Ĵ_n (40) the MPC's quadratic reward (36); both are costs, so higher (closer to 0) is better. Standard deviations are over episodes (n − 1).\n"
    );

    let failed: usize = r.groups.iter().map(|g| g.failed).sum();
    if failed > 0 {
        let _ = writeln!(
            md,
            "**{failed} episode(s) failed** and are left out of the statistics:\n"
        );
        for row in r.episodes.iter().filter_map(|e| e.error.as_ref().map(|err| (e, err))) {
            let _ = writeln!(
                md,
                "- {} {} #{}: {}",
                row.0.controller, row.0.set, row.0.trace_index, row.1
            );
        }
        md.push('\n');
    }

    let base: Vec<&GroupStats> = r.groups.iter().filter(|g| g.set == BASE_SET).collect();
    if !base.is_empty() {
        let _ = writeln!(md, "## Table 2: set1 (in-distribution)\n");
        let _ = writeln!(
            md,
            "| controller | episodes | J_n mean (×10⁴) | J_n std | Ĵ_n mean (×10⁴) | Ĵ_n std |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|");
        for g in &base {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} |",
                g.controller,
                g.episodes,
                e4(g.j_n, |v| v.mean),
                e4(g.j_n, |v| v.std),
                e4(g.j_hat_n, |v| v.mean),
                e4(g.j_hat_n, |v| v.std)
            );
        }
        let _ = writeln!(
            md,
            "\nThe paper (25 runs of 40 s on the real arm): DRL −1.70 ± 0.22, MPC −1.84 ± 0.25 (J_n); DRL −2.24 ± 0.32, MPC −2.48 ± 0.32 (Ĵ_n). In its simulator, on 500 test trajectories of 40 s: DRL −1.69 ± 0.27 (J_n), no collisions. Our synthetic sets and scene differ from the paper's recorded hand motion, so compare the ordering and the relative changes rather than the magnitudes.\n"
        );
    }

    let _ = writeln!(md, "## Table 3: every set\n");
    let _ = writeln!(
        md,
        "| set | controller | J_n mean (×10⁴) | Ĵ_n mean (×10⁴) | J_n vs set1 | Ĵ_n vs set1 |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|");
    for g in &r.groups {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            g.set,
            g.controller,
            e4(g.j_n, |v| v.mean),
            e4(g.j_hat_n, |v| v.mean),
            percent(g.change_vs_set1.map(|c| c.j_n)),
            percent(g.change_vs_set1.map(|c| c.j_hat_n))
        );
    }
    let _ = writeln!(
        md,
        "\n\"vs set1\" is the change of the mean cost's magnitude against the same controller on set1 (+41 % = 41 % more cost). The paper: set2 DRL −3.91, MPC −4.16; set3 DRL −2.70 (+41 %), MPC −1.72 (−19 %) (J_n, ×10⁴).\n"
    );

    let _ = writeln!(md, "## Do the paper's findings reproduce?\n");
    for f in &r.findings {
        let verdict = match f.reproduced {
            Some(true) => "**Yes.**",
            Some(false) => "**No.**",
            None => "**Not evaluated.**",
        };
        let _ = writeln!(md, "- {verdict} {}. Ours: {}. Paper: {}.", f.claim, f.ours, f.paper);
    }
    md.push('\n');

    let _ = writeln!(md, "## Collisions and tracking\n");
    let _ = writeln!(
        md,
        "| set | controller | collision steps | colliding episodes | min d_O (mm) | mean of episode min d_O (mm) | RMSE x (mm) | RMSE y (mm) | RMSE z (mm) | RMSE ‖e‖ (mm) | free-space ‖e‖ median (mm) | worst episode's (mm) |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for g in &r.groups {
        let e = g.tracking_rmse_m;
        let free = g.free_space_error_m;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} / {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            g.set,
            g.controller,
            g.collision_steps,
            g.colliding_episodes,
            g.episodes,
            millimetres(g.min_distance_m),
            millimetres(g.mean_min_distance_m),
            millimetres(e.map(|e| e.x)),
            millimetres(e.map(|e| e.y)),
            millimetres(e.map(|e| e.z)),
            millimetres(e.map(|e| e.norm)),
            millimetres(free.map(|f| f.median_m)),
            millimetres(free.map(|f| f.worst_episode_median_m))
        );
    }
    let _ = writeln!(
        md,
        "\nA collision step is one with d_O ≤ 0: the arm's exact geometry touches the table or the box. The free-space error is ‖p_e − p_d‖ over the steps whose reference is at least {:.0} cm from every obstacle (the table included), where nothing stops a controller from tracking: the median over episodes of each episode's median, and the worst episode's.\n",
        FREE_SPACE_M * 100.0
    );

    let _ = writeln!(md, "## Following the hand\n");
    let _ = writeln!(
        md,
        "| set | controller | free-space lag median (mm) | worst episode's (mm) | lag p90 (mm) | worst episode's p90 (mm) | stalled (s, all episodes) | worst episode stalled |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|");
    for g in &r.groups {
        let f = g.following;
        let lag = |v: fn(&FollowingFigures) -> f64| millimetres(f.filter(|f| f.episodes > 0).as_ref().map(v));
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            g.set,
            g.controller,
            lag(|f| f.lag_median_m),
            lag(|f| f.worst_episode_lag_median_m),
            lag(|f| f.lag_p90_m),
            lag(|f| f.worst_episode_lag_p90_m),
            f.map_or_else(|| "–".to_owned(), |f| format!("{:.2}", f.stalled_s)),
            f.map_or_else(
                || "–".to_owned(),
                |f| format!("{:.1} %", f.worst_episode_stalled_share * 100.0)
            )
        );
    }
    let _ = writeln!(
        md,
        "\nThe operator's figures: the lag is ‖p_e − p_d‖ over the steps whose reference has been at least {:.0} cm from every obstacle for the last {:.0} s (catching up after an obstacle is not counted), per episode, then the median over episodes (and the worst episode). Stalled: the tool stood still (below {:.0} cm/s) more than {:.0} cm from a reference in free space. J_n above is the paper's reward (26) whatever the profile, so profiles compare.\n",
        FREE_SPACE_M * 100.0,
        SETTLE_S,
        STALL_SPEED_M_S * 100.0,
        STALL_ERROR_M * 100.0
    );

    let shielded: Vec<_> = r.groups.iter().filter_map(|g| Some((g, g.shield?))).collect();
    if !shielded.is_empty() {
        let _ = writeln!(
            md,
            "## The safety shield
"
        );
        let _ = writeln!(
            md,
            "| set | controller | J_n mean (×10⁴) | raw J_n mean (×10⁴) | ticks changed | stalled (s, all episodes) | worst episode stalled (s) | relaxed sub-steps | stopped sub-steps | min h (mm) | call mean (µs) | call p99, worst episode (µs) | worst call (µs) |"
        );
        let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        for (g, s) in shielded {
            let raw = r
                .groups
                .iter()
                .find(|b| b.set == g.set && b.controller == Contender::raw(g.controller.controller));
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {:.1} % | {:.2} | {:.2} | {} | {} | {} | {:.1} | {:.0} | {:.0} |",
                g.set,
                g.controller,
                e4(g.j_n, |v| v.mean),
                e4(raw.and_then(|b| b.j_n), |v| v.mean),
                s.modified_tick_share * 100.0,
                s.stalled_s,
                s.worst_episode_stalled_s,
                s.relaxed_substeps,
                s.stopped_substeps,
                millimetres(s.min_h_m),
                s.compute_mean_us,
                s.compute_p99_us,
                s.compute_max_us
            );
        }
        let _ = writeln!(
            md,
            "\nStalled: sub-steps where the controller's command would move the tool and the filtered one keeps less than a tenth of that speed (no motion towards the reference was safe). h is the shield's own clearance, cover sphere to obstacle, at every 2 ms sub-step (it keeps `[shield] margin_m`). Relaxed: the barrier met with slack, braking as hard as the joints can; stopped: no safe command found.\n"
        );
    }

    let handed: Vec<_> = r.groups.iter().filter_map(|g| Some((g, g.hand_over?))).collect();
    if !handed.is_empty() {
        let _ = writeln!(md, "## The hybrid's hand-overs\n");
        let _ = writeln!(
            md,
            "| set | controller | ticks by the MPC | episodes with a hand-over | hand-overs (either way) | cost ÷ better of DRL, MPC | episodes within 2 % of the better | MPC better than DRL |"
        );
        let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|");
        for (g, h) in handed {
            let best = aggregate::against_best(&r.episodes, &g.set, g.controller);
            let _ = writeln!(
                md,
                "| {} | {} | {:.1} % | {} / {} | {} | {} | {} | {} |",
                g.set,
                g.controller,
                h.handed_over_share * 100.0,
                h.episodes_handed_over,
                g.episodes,
                h.switches,
                best.map_or("–".to_owned(), |b| format!("{:.3}", b.cost_ratio)),
                best.map_or("–".to_owned(), |b| format!("{} / {}", b.within_2_percent, b.episodes)),
                best.map_or("–".to_owned(), |b| format!("{} / {}", b.mpc_better, b.episodes)),
            );
        }
        let _ = writeln!(
            md,
            "\nThe hybrid runs `drl` and hands over to the MPC at the first tick its failure predictor fires (the policy predicted, within half a second, to come near an obstacle, need a hard shield correction, or track worse than the MPC taking over would), back once it has been quiet (`[hybrid]` in `urdf/params.toml`); a policy without a failure predictor hands over on its out-of-distribution score. Cost ÷ better: the hybrid's mean cost −J_n (39) over the lower of `drl`'s and `mpc`'s mean costs on the same traces (1: as good as the better; the same shield setting); within 2 %: episodes whose cost is at most 1.02 × the better of the two on that trace. Each episode's figures are under `hybrid` in `results.json`.\n"
        );
    }

    let _ = writeln!(md, "## Compute time per tick\n");
    let _ = writeln!(md, "| controller | ticks | mean (µs) | p99 (µs) | worst (µs) |");
    let _ = writeln!(md, "|---|---:|---:|---:|---:|");
    for c in &r.compute_by_controller {
        let f = c.figures;
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} | {:.1} | {:.1} |",
            c.controller, f.ticks, f.mean_us, f.p99_us, f.max_us
        );
    }
    let _ = writeln!(
        md,
        "\nMeasured inside the episodes, with {} worker thread(s) busy; p99 is an upper bound within 12 % (histogram buckets).\n",
        r.threads
    );

    if !figure_files.is_empty() {
        let _ = writeln!(md, "## Figures\n");
        let _ = writeln!(
            md,
            "The first trajectory of each set; the step-by-step data is in `series/`.\n"
        );
        match &figures.print_copies {
            Ok(()) => {
                let _ = writeln!(
                    md,
                    "Each figure is also beside its SVG as a PDF (vector, 7 in wide, no text under 8 pt) and a PNG (2× the SVG's pixels).\n"
                );
            }
            Err(why) => {
                let _ = writeln!(md, "PDF and PNG copies: {why}.\n");
            }
        }
        for f in figure_files {
            let _ = writeln!(md, "![{f}]({f})\n");
        }
    }
    md
}
