//! `shared-control eval`: controllers × test traces on the simulated arm, in parallel, into a
//! report like the paper's Tables 2 and 3 with its figures (`report.md`, `results.json`, SVGs);
//! `eval merge` combines the outputs of `--shard i/n` runs into one report.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use shared_control::config::{Profile, embedded};
use shared_control::control::ControllerKind;
use shared_control::control::naf::POLICY_CONFIG_FILE;
use shared_control::eval::figures::{self, LabelledCurve};
use shared_control::eval::results::{CURVE_FILE, Output, REPORT_FILE, Results};
use shared_control::eval::{self, Contender, Plan, Scenes, Shard, TraceSource};
use shared_control::record::RecordFile;
use shared_control::reference::synth::TraceSet;

use super::setup::{PolicyArgs, SetupArgs, Switch, check_duration};

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct EvalArgs {
    #[command(subcommand)]
    pub command: Option<EvalCommand>,
    #[command(flatten)]
    pub run: EvalRunArgs,
}

#[derive(Subcommand, Debug)]
pub enum EvalCommand {
    /// Combine the output directories of `eval --shard i/n` runs (all n of them) into one report.
    Merge(MergeArgs),
}

#[derive(Args, Debug)]
pub struct EvalRunArgs {
    /// Controllers to compare, comma-separated: drl, mpc, direct, each also as `drl+shield`
    /// (with the safety shield under it).
    #[arg(long, value_delimiter = ',', default_value = "drl,mpc,direct")]
    pub controllers: Vec<Contender>,
    /// Test sets, comma-separated: set1 (in-distribution), set2 (faster), set3 (higher z), train,
    /// real (recorded human motion: the LASA handwriting demonstrations, 29 shapes × 7).
    #[arg(long, value_delimiter = ',', default_value = "set1,set2,set3")]
    pub sets: Vec<TraceSet>,
    /// Generated trajectories per set.
    #[arg(long, default_value_t = 100)]
    pub trajectories: usize,
    /// Length of each generated trajectory (s), the 5 s idle included.
    #[arg(long, default_value_t = 40.0)]
    pub duration: f64,
    /// Seed of the generated trajectories.
    #[arg(long, default_value_t = 2026)]
    pub seed: u64,
    /// Evaluate the CSV/JSON trace files in this directory instead of generated sets.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["sets", "trajectories", "duration", "seed"])]
    pub traces: Option<PathBuf>,
    #[command(flatten)]
    pub policies: PolicyArgs,
    /// Also draw this training's learning curve (the `learning_curve.csv` beside its
    /// `policy.json`) in the learning-curve figure, beside the evaluated policy's: the paper's
    /// Fig. 4 compares the training on the exact box with the one on its ellipsoid
    /// (`train --obstacle-model ellipsoid`). Repeatable.
    #[arg(long, value_name = "DIR")]
    pub compare_curve: Vec<PathBuf>,
    /// Run only the i-th (from 0) of n disjoint slices of the traces, e.g. 0/4; combine the
    /// outputs with `eval merge`.
    #[arg(long, value_name = "i/n")]
    pub shard: Option<Shard>,
    /// Output directory (created if needed).
    #[arg(long, value_name = "DIR", required = true)]
    pub out: Option<PathBuf>,
    /// Also write every episode to this Rerun recording: one recording per trace (`set1:0`, …),
    /// a lane per controller. About 1 MB per trace and controller for 40 s traces.
    #[arg(long, value_name = "FILE.rrd")]
    pub record: Option<PathBuf>,
    /// `on`: beside every raw controller, the same with the safety shield under it (`drl` and
    /// `drl+shield`, …), every command filtered at 2 ms sub-steps. Off by default: the paper's
    /// tables are of the raw controllers.
    #[arg(long, value_enum, default_value_t = Switch::Off)]
    pub shield: Switch,
    /// `random`: each trace in a scene of its own, 1–3 boxes of random size and place on the
    /// table (some thin posts), drawn from `--seed`; `moving`: the same, the first box crossing
    /// the region back and forth at 0.1–0.3 m/s; `setup`: the scene of `--scene` (or the paper's)
    /// for all.
    #[arg(long, value_enum, default_value_t = SceneChoice::Setup)]
    pub scenes: SceneChoice,
    /// Tick the loop this many times a second, as a console session does (`[live] rate_hz`):
    /// the MPC plans again and the shield filters every tick, a policy acts every τs. Every
    /// figure is still scored every τs. Default: every τs (20 Hz), the paper's loop.
    #[arg(long, value_name = "HZ")]
    pub rate_hz: Option<f64>,
    /// Print the aggregate as one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub setup: SetupArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SceneChoice {
    Setup,
    Random,
    /// Random scenes whose first box crosses the region at 0.1–0.3 m/s.
    Moving,
}

#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Output directories of the shards.
    #[arg(required = true, value_name = "DIR")]
    pub shards: Vec<PathBuf>,
    /// Where the merged report goes.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print the aggregate as one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &EvalArgs) -> Result<()> {
    match &args.command {
        Some(EvalCommand::Merge(merge)) => run_merge(merge),
        None => run_eval(&args.run),
    }
}

/// The files a setup came from, each with the SHA-256 of its contents, for the report and for
/// checking that shards match: two shards run with different files at the same path do not.
fn setup_description(args: &EvalRunArgs) -> Result<serde_json::Value> {
    let file = |p: &Option<PathBuf>| -> Result<String> {
        match p {
            None => Ok("embedded".to_owned()),
            Some(p) => Ok(format!("{} (sha256 {})", p.display(), digest(std::slice::from_ref(p))?)),
        }
    };
    let cover = match args.setup.cover.as_deref() {
        None => "paper".to_owned(),
        Some(name @ ("paper" | "fine")) => name.to_owned(),
        Some(path) => file(&Some(PathBuf::from(path)))?,
    };
    let policy = |dir: &Option<PathBuf>| -> Result<String> {
        Ok(match dir {
            None => "embedded".to_owned(),
            Some(dir) => format!(
                "{} (sha256 {})",
                dir.display(),
                digest(&[dir.join("policy.json"), dir.join("policy.safetensors")])?
            ),
        })
    };
    let mut description = serde_json::json!({
        "scene": file(&args.setup.scene)?,
        "params": file(&args.setup.params)?,
        "urdf": file(&args.setup.urdf)?,
        "cover": cover,
        "policy": policy(&args.policies.policy)?,
        "scene_policy": policy(&args.policies.scene_policy)?,
    });
    // The paper's profile is what every earlier output was made in: it leaves the description
    // as it was, so those outputs still merge and compare byte for byte.
    if let (Some(profile), Some(map)) = (
        args.setup.profile.filter(|p| *p != Profile::Paper),
        description.as_object_mut(),
    ) {
        map.insert("profile".to_owned(), profile.name().into());
    }
    // Likewise the paper's loop at τs; a faster one is named, so shards of two rates never merge.
    if let (Some(rate), Some(map)) = (args.rate_hz, description.as_object_mut()) {
        map.insert("rate_hz".to_owned(), rate.into());
    }
    Ok(description)
}

/// SHA-256 of the files' contents, one after the other, in hex.
fn digest(files: &[PathBuf]) -> Result<String> {
    use sha2::{Digest, Sha256};
    let mut hash = Sha256::new();
    for path in files {
        let mut file = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
        std::io::copy(&mut file, &mut hash).with_context(|| format!("cannot read {}", path.display()))?;
    }
    Ok(hash.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// What a `policy.json` says its training's reward measured the obstacle distance to.
fn obstacle_model(config: &[u8]) -> Option<String> {
    let json: serde_json::Value = serde_json::from_slice(config).ok()?;
    json["provenance"]["obstacle_model"].as_str().map(str::to_owned)
}

/// The learning curve of the policy in `dir` (none if it has no `learning_curve.csv`), named by
/// its training's obstacle model.
fn training_curve(dir: &Path) -> Result<Option<LabelledCurve>> {
    let path = dir.join(CURVE_FILE);
    if !path.exists() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    let points = figures::parse_curve(&text, &path.display().to_string())?;
    let config = std::fs::read(dir.join(POLICY_CONFIG_FILE)).unwrap_or_default();
    Ok(Some(LabelledCurve::of_training(
        obstacle_model(&config).as_deref(),
        points,
    )))
}

/// The learning curve of the evaluated policy (the shipped one's, or the one beside a policy
/// given with `--policy`; none if it has none), then those of `compared` trainings.
fn learning_curves(policy: Option<&Path>, compared: &[PathBuf]) -> Result<Vec<LabelledCurve>> {
    let mut curves = Vec::new();
    match policy {
        None => curves.push(LabelledCurve::of_training(
            obstacle_model(embedded::POLICY_CONFIG).as_deref(),
            figures::parse_curve(
                embedded::LEARNING_CURVE,
                "urdf/naf-policy/learning_curve.csv (embedded)",
            )?,
        )),
        Some(dir) => curves.extend(training_curve(dir)?),
    }
    for dir in compared {
        let mut curve = training_curve(dir)?
            .with_context(|| format!("--compare-curve {}: no {CURVE_FILE} there", dir.display()))?;
        // Two trainings on the same obstacle model are told apart by their directories.
        if curves.iter().any(|c| c.label == curve.label) {
            let name = dir
                .file_name()
                .map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into_owned());
            curve.label = format!("{} ({name})", curve.label);
        }
        curves.push(curve);
    }
    Ok(curves)
}

fn run_eval(args: &EvalRunArgs) -> Result<()> {
    let out = args.out.as_ref().context("--out DIR is required")?;
    let source = match &args.traces {
        Some(dir) => TraceSource::directory(dir)?,
        None => {
            if args.trajectories == 0 {
                anyhow::bail!("--trajectories must be at least 1");
            }
            TraceSource::Generated {
                sets: args.sets.clone(),
                trajectories: args.trajectories,
                duration_s: check_duration(args.duration)?,
                seed: args.seed,
            }
        }
    };
    let mut controllers_in_order = Vec::new();
    let mut add = |c: Contender| {
        if !controllers_in_order.contains(&c) {
            controllers_in_order.push(c);
        }
    };
    for &c in &args.controllers {
        add(c);
    }
    if args.shield == Switch::On {
        for c in &args.controllers {
            add(Contender::shielded(c.controller));
        }
    }
    let mut setup = args.setup.load()?;
    if let Some(rate) = args.rate_hz {
        setup = setup.with_live_rate(rate).context("--rate-hz")?.live();
    }
    let plan = Plan {
        controllers: controllers_in_order,
        source,
        setup: setup_description(args)?,
        scenes: match args.scenes {
            SceneChoice::Setup => Scenes::Setup,
            SceneChoice::Random => Scenes::Random { seed: args.seed },
            SceneChoice::Moving => Scenes::Moving { seed: args.seed },
        },
        table_height_m: setup.scene.table.map(|t| t.height),
    };
    let controllers = setup.controllers(&args.policies.dirs())?;
    let curves = if plan.controllers.iter().any(|c| c.controller == ControllerKind::Drl) {
        learning_curves(args.policies.policy.as_deref(), &args.compare_curve)?
    } else {
        Vec::new()
    };

    let traces = plan
        .source
        .traces()
        .into_iter()
        .filter(|t| args.shard.is_none_or(|s| s.holds(t)))
        .count();
    let bar = ProgressBar::new(traces as u64);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{bar:30}} {{pos}}/{{len}} traces × {} controllers  [{{elapsed_precise}}, ETA {{eta}}]",
            plan.controllers.len()
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let record = match &args.record {
        Some(path) => Some(RecordFile::create(path).with_context(|| format!("--record {}", path.display()))?),
        None => None,
    };
    let started = Instant::now();
    let mut evaluation = eval::evaluate(&plan, args.shard, &setup, &controllers, record.as_ref(), &|| bar.inc(1))?;
    bar.finish_and_clear();
    // Dropping the last handle finishes the file.
    drop(record);
    let record_errors = std::mem::take(&mut evaluation.record_errors);
    let wall_s = started.elapsed().as_secs_f64();
    let output = Output {
        results: Results::new(plan, args.shard, &evaluation, rayon::current_num_threads(), wall_s),
        series: evaluation.series,
        learning_curves: curves,
    };
    finish(&output, out, args.json)?;
    if let Some(first) = record_errors.first() {
        anyhow::bail!(
            "the results are written, but the recording {} is incomplete ({} errors; first: {first})",
            args.record
                .as_deref()
                .map_or_else(String::new, |p| p.display().to_string()),
            record_errors.len()
        );
    }
    Ok(())
}

fn run_merge(args: &MergeArgs) -> Result<()> {
    // Writing the report over one of its inputs would destroy that shard's results.
    if let Ok(out) = args.out.canonicalize() {
        for shard in &args.shards {
            if shard.canonicalize().is_ok_and(|s| s == out) {
                anyhow::bail!(
                    "--out {} is one of the shard outputs being merged; choose another directory",
                    args.out.display()
                );
            }
        }
    }
    let parts = args
        .shards
        .iter()
        .map(|dir| Output::read(dir).with_context(|| format!("cannot read the shard output in {}", dir.display())))
        .collect::<Result<Vec<_>>>()?;
    let merged = Output::merge(parts)?;
    finish(&merged, &args.out, args.json)
}

/// Writes the output directory, then prints the aggregate (`--json`) or where the report is.
fn finish(output: &Output, out: &Path, json: bool) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    output.write(out)?;
    let r = &output.results;
    if json {
        println!("{}", serde_json::to_string(&r.aggregate_json())?);
    } else {
        let episodes = r.episodes.len();
        eprintln!(
            "{episodes} episodes in {:.1} s; report in {}",
            r.wall_s,
            out.join(REPORT_FILE).display()
        );
        for f in &r.findings {
            let verdict = match f.reproduced {
                Some(true) => "reproduced",
                Some(false) => "not reproduced",
                None => "not evaluated",
            };
            eprintln!("  {verdict}: {}", f.claim);
        }
    }
    Ok(())
}
