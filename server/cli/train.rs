//! `shared-control train`: NAF in the simulator, episode after episode, with a progress bar;
//! writes the policy (`policy.safetensors` + `policy.json`, with the command and seed that made
//! it), `learning_curve.csv` and `learning_curve.svg` (like the paper's Fig. 4).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use shared_control::control::naf::features::FeatureLayout;
use shared_control::control::naf::trainer::STATE_PART;
use shared_control::control::naf::{NafParams, Policy, Trainer};
use shared_control::eval::figures::{self, CurvePoint};
use shared_control::scene::{ObstacleModel, Scene};
use shared_control::train::arm::{ArmEnvironment, TrainingScenes};
use shared_control::train::{TwoCores, calibrate, files};

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Training episodes (default: `[naf] episodes`, the paper's 700).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Seed of the training set, the network initialisation and the exploration.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// What the reward's obstacle distance is measured to: the box (`exact`), or its
    /// over-approximating ellipsoid (`ellipsoid`, the paper's blue curve).
    #[arg(long, value_enum, default_value_t = ObstacleArg::Exact)]
    pub obstacle_model: ObstacleArg,
    /// `setup`: every episode in the setup's scene, the paper's features (the `drl` policy);
    /// `varied`: a scene drawn per episode (the setup's, random boxes and posts, a box crossing),
    /// the scene features (the `drl-scene` policy).
    #[arg(long, value_enum, default_value_t = ScenesArg::Setup)]
    pub scenes: ScenesArg,
    /// What the policy sees (default: `paper` with `--scenes setup`, `scene` with `varied`):
    /// `links` adds, for seven points along the arm (the joints from the shoulder lift on, the
    /// middles of the upper arm and the forearm), the distance to the nearest box and the
    /// direction away from it.
    #[arg(long, value_enum)]
    pub features: Option<FeaturesArg>,
    /// Learning reward less this for every step in contact (default: `[naf] contact_penalty`).
    #[arg(long, value_name = "P")]
    pub contact_penalty: Option<f64>,
    /// Directory for the policy and the learning curve (created if needed). A checkpoint is kept
    /// in DIR/checkpoint every 50 episodes (running the same command again resumes from it), and
    /// the policy as it was then in DIR/snapshots/episode-NNNN.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    #[command(flatten)]
    pub setup: SetupArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScenesArg {
    Setup,
    Varied,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FeaturesArg {
    Paper,
    Scene,
    Links,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ObstacleArg {
    Exact,
    Ellipsoid,
}

pub fn run(args: &TrainArgs) -> Result<()> {
    let model = match args.obstacle_model {
        ObstacleArg::Exact => ObstacleModel::Exact,
        ObstacleArg::Ellipsoid => ObstacleModel::Ellipsoid,
    };
    let mut setup = args.setup.load()?.with_obstacle_model(model);
    if let Some(penalty) = args.contact_penalty {
        // The environment scores the learning reward with it: the setup carries it.
        setup.params.naf.contact_penalty = penalty;
        setup.params.naf.validate()?;
    }
    let mut params = setup.params.naf;
    if let Some(episodes) = args.episodes {
        params.episodes = episodes;
    }
    fs::create_dir_all(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let scenes = match args.scenes {
        ScenesArg::Setup => TrainingScenes::Setup,
        ScenesArg::Varied => TrainingScenes::Varied,
    };
    let mut env = ArmEnvironment::with_scenes(setup.clone(), args.seed, scenes);
    if let Some(features) = args.features {
        env = env.with_features(match features {
            FeaturesArg::Paper => FeatureLayout::Paper,
            FeaturesArg::Scene => FeatureLayout::Scene,
            FeaturesArg::Links => FeatureLayout::Links,
        });
    }
    let run = TrainingRun {
        args,
        params: &params,
        scene: &setup.scene,
    };
    let mut trainer = Trainer::new(&env, params, args.seed).with_split(std::sync::Arc::new(TwoCores));
    tracing::info!(samples = env.training_samples(), "training set generated");
    // A checkpoint in the output directory means: continue that run.
    let checkpoint = args.out.join("checkpoint");
    let curve_path = args.out.join("learning_curve.csv");
    let mut curve: Vec<CurvePoint> = Vec::with_capacity(params.episodes);
    if checkpoint.join(STATE_PART).exists() {
        let state = files::read_checkpoint(&checkpoint)?;
        trainer
            .restore(&state, &mut env)
            .with_context(|| format!("cannot resume from {}", checkpoint.display()))?;
        curve = read_curve(&curve_path, trainer.episodes_done())?;
        eprintln!(
            "resuming after episode {} from {}",
            trainer.episodes_done(),
            checkpoint.display()
        );
    }

    let bar = ProgressBar::new(params.episodes as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} episodes  {msg}  [{elapsed_precise}, ETA {eta}]")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let started = Instant::now();
    let earlier_s = curve.last().map_or(0.0, |p| p.wall_s);
    // Written as it grows, so that an interrupted run keeps its curve.
    let mut curve_file = std::io::BufWriter::new(
        fs::File::create(&curve_path).with_context(|| format!("cannot write {}", curve_path.display()))?,
    );
    writeln!(curve_file, "{}", figures::CURVE_HEADER)?;
    for point in &curve {
        writeln!(curve_file, "{}", point.csv_line())?;
    }
    bar.set_position(trainer.episodes_done() as u64);
    while trainer.episodes_done() < params.episodes {
        let report = trainer.train_episode(&mut env);
        let wall_s = earlier_s + started.elapsed().as_secs_f64();
        bar.set_message(format!(
            "J_n {:>8.0}  collisions {:>3}",
            report.score, report.collisions
        ));
        bar.inc(1);
        let point = CurvePoint {
            episode: report.episode,
            j_n: report.score,
            collisions: report.collisions,
            wall_s,
        };
        writeln!(curve_file, "{}", point.csv_line())?;
        curve_file.flush()?;
        curve.push(point);
        if trainer.episodes_done().is_multiple_of(CHECKPOINT_EVERY) || trainer.episodes_done() == params.episodes {
            let state = trainer
                .checkpoint(&env)
                .with_context(|| format!("cannot make the checkpoint for {}", checkpoint.display()))?;
            files::write_checkpoint(&checkpoint, &state)?;
            // μ as it was here (not averaged), to compare on validation traces later.
            let snapshot = args
                .out
                .join(format!("snapshots/episode-{:04}", trainer.episodes_done()));
            save_policy(&trainer.online_policy(), 0, &run, &curve, wall_s, &snapshot)?;
        }
    }
    bar.finish();
    let wall_s = earlier_s + started.elapsed().as_secs_f64();
    let averaged = trainer.averaged_episodes();
    // The shipped policy carries its out-of-distribution monitor (what `hybrid` hands over by).
    let policy = calibrate::calibrate(&setup, trainer.policy(), args.seed)
        .context("cannot calibrate the policy's out-of-distribution monitor")?;
    let mean_last_50 = save_policy(&policy, averaged, &run, &curve, wall_s, &args.out)?;
    let model = format!("{:?}", args.obstacle_model).to_lowercase();
    figures::learning_curve(
        &args.out.join("learning_curve.svg"),
        &[figures::LabelledCurve::of_training(Some(&model), curve.clone())],
    )?;
    eprintln!(
        "trained {} episodes in {:.0} s; mean J_n of the last 50: {:.0}; policy (μ averaged over the last {averaged} episodes) in {}",
        params.episodes,
        wall_s,
        mean_last_50,
        args.out.display()
    );
    Ok(())
}

/// What a training run was asked for, as its policies' provenance records it.
struct TrainingRun<'a> {
    args: &'a TrainArgs,
    params: &'a NafParams,
    /// The scene of every episode with `--scenes setup` (what the console compares a live
    /// scene with, [`shared_control::control::naf::scene_fit`]).
    scene: &'a Scene,
}

/// Writes `policy` (μ averaged over `averaged` last episodes, 0: μ as it was) into `dir` with how
/// it was made; returns the mean J_n of the last 50 episodes.
fn save_policy(
    policy: &Policy,
    averaged: usize,
    run: &TrainingRun,
    curve: &[CurvePoint],
    wall_s: f64,
    dir: &Path,
) -> Result<f64> {
    let last = &curve[curve.len().saturating_sub(50)..];
    let mean_last_50 = last.iter().map(|p| p.j_n).sum::<f64>() / last.len().max(1) as f64;
    let TrainingRun { args, params, scene } = run;
    let command: Vec<String> = std::env::args().collect();
    let mut provenance = serde_json::json!({
        "command": command.join(" "),
        "seed": args.seed,
        "obstacle_model": format!("{:?}", args.obstacle_model).to_lowercase(),
        "scenes": format!("{:?}", args.scenes).to_lowercase(),
        "episodes": curve.len(),
        "averaged_episodes": averaged,
        "naf": params,
        "training_wall_s": wall_s,
        "mean_J_n_last_50": mean_last_50,
        "version": env!("CARGO_PKG_VERSION"),
    });
    if matches!(args.scenes, ScenesArg::Setup) {
        provenance["training_scene"] = serde_json::to_value(scene)?;
    }
    files::write_policy(dir, &policy.clone().with_provenance(provenance))?;
    Ok(mean_last_50)
}

/// Episodes between checkpoints (and policy snapshots).
const CHECKPOINT_EVERY: usize = 50;

/// The first `episodes` rows of an existing learning curve.
fn read_curve(path: &Path, episodes: usize) -> Result<Vec<CurvePoint>> {
    let text = fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut rows = figures::parse_curve(&text, &path.display().to_string())?;
    if rows.len() < episodes {
        anyhow::bail!(
            "{} has {} episodes, the checkpoint {episodes}",
            path.display(),
            rows.len()
        );
    }
    rows.truncate(episodes);
    Ok(rows)
}
