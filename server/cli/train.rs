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
use plotters::prelude::*;
use shared_control::control::naf::Trainer;
use shared_control::control::naf::arm::ArmEnvironment;
use shared_control::control::naf::trainer::EpisodeReport;
use shared_control::scene::ObstacleModel;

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
    /// Directory for the policy and the learning curve (created if needed). A checkpoint is kept
    /// in DIR/checkpoint every 50 episodes; running the same command again resumes from it.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    #[command(flatten)]
    pub setup: SetupArgs,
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
    let setup = args.setup.load()?.with_obstacle_model(model);
    let mut params = setup.params.naf;
    if let Some(episodes) = args.episodes {
        params.episodes = episodes;
    }
    fs::create_dir_all(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut env = ArmEnvironment::new(setup.clone(), args.seed);
    let mut trainer = Trainer::new(&env, params, args.seed);
    tracing::info!(samples = env.training_samples(), "training set generated");
    // A checkpoint in the output directory means: continue that run.
    let checkpoint = args.out.join("checkpoint");
    let curve_path = args.out.join("learning_curve.csv");
    let mut curve: Vec<(EpisodeReport, f64)> = Vec::with_capacity(params.episodes);
    if checkpoint.join("trainer.json").exists() {
        trainer
            .resume(&checkpoint, &mut env)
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
    let earlier_s = curve.last().map_or(0.0, |(_, wall)| *wall);
    // Written as it grows, so that an interrupted run keeps its curve.
    let mut curve_file = std::io::BufWriter::new(
        fs::File::create(&curve_path).with_context(|| format!("cannot write {}", curve_path.display()))?,
    );
    writeln!(curve_file, "episode,J_n,collisions,wall_s")?;
    for (r, wall) in &curve {
        writeln!(curve_file, "{},{},{},{:.3}", r.episode, r.score, r.collisions, wall)?;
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
        writeln!(
            curve_file,
            "{},{},{},{:.3}",
            report.episode, report.score, report.collisions, wall_s
        )?;
        curve_file.flush()?;
        curve.push((report, wall_s));
        if trainer.episodes_done().is_multiple_of(CHECKPOINT_EVERY) || trainer.episodes_done() == params.episodes {
            trainer
                .save(&checkpoint, &env)
                .with_context(|| format!("cannot write {}", checkpoint.display()))?;
        }
    }
    bar.finish();
    let wall_s = earlier_s + started.elapsed().as_secs_f64();
    let curve: Vec<EpisodeReport> = curve.into_iter().map(|(r, _)| r).collect();

    let last = &curve[curve.len().saturating_sub(50)..];
    let mean_last_50 = last.iter().map(|r| r.score).sum::<f64>() / last.len().max(1) as f64;
    let mut policy = trainer.policy();
    let command: Vec<String> = std::env::args().collect();
    let mut config = policy.config().clone();
    config.provenance = serde_json::json!({
        "command": command.join(" "),
        "seed": args.seed,
        "obstacle_model": format!("{:?}", args.obstacle_model).to_lowercase(),
        "episodes": params.episodes,
        "naf": params,
        "training_wall_s": wall_s,
        "mean_J_n_last_50": mean_last_50,
        "version": env!("CARGO_PKG_VERSION"),
    });
    policy = shared_control::control::naf::Policy::new(config, policy.layers().to_vec());
    policy.save(&args.out)?;
    plot_curve(&args.out.join("learning_curve.svg"), &curve)?;
    eprintln!(
        "trained {} episodes in {:.0} s; mean J_n of the last 50: {:.0}; policy in {}",
        params.episodes,
        wall_s,
        mean_last_50,
        args.out.display()
    );
    Ok(())
}

/// Episodes between checkpoints.
const CHECKPOINT_EVERY: usize = 50;

/// The first `episodes` rows of an existing learning curve (episode, J_n, collisions, wall_s).
fn read_curve(path: &Path, episodes: usize) -> Result<Vec<(EpisodeReport, f64)>> {
    let text = fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut rows = Vec::with_capacity(episodes);
    for (number, line) in text.lines().enumerate().skip(1).take(episodes) {
        let fields: Vec<&str> = line.split(',').collect();
        let parse = |i: usize| -> Result<f64> {
            fields.get(i).and_then(|f| f.parse().ok()).with_context(|| {
                format!(
                    "{}:{}: expected episode,J_n,collisions,wall_s",
                    path.display(),
                    number + 1
                )
            })
        };
        let report = EpisodeReport {
            episode: parse(0)? as usize,
            score: parse(1)?,
            collisions: parse(2)? as usize,
            loss: f32::NAN,
            noise: f32::NAN,
            steps: 0,
            play_s: 0.0,
            updates: 0,
            update_s: 0.0,
        };
        rows.push((report, parse(3)?));
    }
    if rows.len() != episodes {
        anyhow::bail!(
            "{} has {} episodes, the checkpoint {episodes}",
            path.display(),
            rows.len()
        );
    }
    Ok(rows)
}

/// The learning curve as an SVG, like the paper's Fig. 4: J_n per episode and its 20-episode
/// moving average; the axis follows the average (single early episodes can be far lower).
fn plot_curve(path: &Path, curve: &[EpisodeReport]) -> Result<()> {
    let plot = |e: &dyn std::fmt::Display| anyhow::anyhow!("cannot draw {}: {e}", path.display());
    let window = 20;
    let average: Vec<(f64, f64)> = (0..curve.len())
        .map(|i| {
            let finite: Vec<f64> = curve[i.saturating_sub(window - 1)..=i]
                .iter()
                .map(|r| r.score)
                .filter(|s| s.is_finite())
                .collect();
            (i as f64, finite.iter().sum::<f64>() / finite.len().max(1) as f64)
        })
        .collect();
    let lowest = average
        .iter()
        .map(|(_, v)| *v)
        .filter(|v| v.is_finite())
        .fold(-1.0f64, f64::min)
        * 1.1;
    let root = SVGBackend::new(path, (800, 450)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "NAF learning curve: J_n per episode, 20-episode average",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0f64..curve.len().max(1) as f64, lowest..0.0)
        .map_err(|e| plot(&e))?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .x_desc("episode")
        .y_desc("J_n")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()
        .map_err(|e| plot(&e))?;
    let points = curve
        .iter()
        .filter(|r| r.score.is_finite() && r.score >= lowest)
        .map(|r| (r.episode as f64, r.score));
    chart
        .draw_series(LineSeries::new(points, RGBColor(230, 150, 150)))
        .map_err(|e| plot(&e))?;
    chart
        .draw_series(LineSeries::new(average, RED.stroke_width(2)))
        .map_err(|e| plot(&e))?;
    root.present().map_err(|e| plot(&e))?;
    Ok(())
}
