//! The `shared-control` command line: one subcommand per driver of the closed loop.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Shared control of a UR5 with whole-arm obstacle avoidance: DRL (NAF) and MPC controllers,
/// a simulated arm, and the tools around them.
#[derive(Parser)]
#[command(name = "shared-control", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Serve the browser console: live 3D teleoperation, controllers side by side, live plots.
    Serve(cli::serve::ServeArgs),
    /// Run one controller along one reference trace in simulation and report the episode.
    Run(cli::run::RunArgs),
    /// Generate or check hand-trace files.
    #[command(subcommand)]
    Traces(cli::traces::TracesCommand),
    /// Train the NAF policy in simulation.
    Train(cli::train::TrainArgs),
    /// Give a policy its out-of-distribution monitor (what `hybrid` hands over by).
    Calibrate(cli::calibrate::CalibrateArgs),
    /// Compare controllers on many test traces: tables like the paper's Tables 2 and 3, figures.
    Eval(cli::eval::EvalArgs),
    /// A simulated UR controller (RTDE, dashboard, script port) that real UR clients accept.
    SimRobot(cli::sim_robot::SimRobotArgs),
    /// Measure a controller on fixed episodes: time per tick, quality, collisions.
    #[command(subcommand)]
    Bench(cli::bench::BenchCommand),
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("warn")),
        )
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Serve(args) => cli::serve::run(&args),
        Command::Run(args) => cli::run::run(&args),
        Command::Traces(command) => cli::traces::run(&command),
        Command::Bench(command) => cli::bench::run(&command),
        Command::Train(args) => cli::train::run(&args),
        Command::Calibrate(args) => cli::calibrate::run(&args),
        Command::Eval(args) => cli::eval::run(&args),
        Command::SimRobot(args) => cli::sim_robot::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
