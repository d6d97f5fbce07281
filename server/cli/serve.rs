//! `shared-control serve`: the browser console on the simulated arm, with the shipped policy and
//! the default scene unless told otherwise.

use std::net::SocketAddr;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use shared_control::api::{self, Console};
use shared_control::config::{Controllers, embedded};

use super::setup::{RobotArgs, SetupArgs};

#[derive(Args, Debug)]
pub struct ServeArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub addr: SocketAddr,
    /// DRL: directory holding policy.json and policy.safetensors (default: the shipped policy).
    #[arg(long, value_name = "DIR")]
    pub policy: Option<PathBuf>,
    /// With `--robot`, sessions have one lane, which drives that arm.
    #[command(flatten)]
    pub robot: RobotArgs,
    #[command(flatten)]
    pub setup: SetupArgs,
}

pub fn run(args: &ServeArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let controllers = Controllers::new(&setup, args.policy.as_deref())?;
    let urdf = match &args.setup.urdf {
        Some(path) => std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?,
        None => embedded::URDF.to_owned(),
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind(args.addr)
            .await
            .with_context(|| format!("cannot listen on {}", args.addr))?;
        let addr = listener.local_addr()?;
        let console = Console::start_with_robot(controllers, urdf, args.robot.address()?)?;
        eprintln!("shared-control console on http://{addr}/  (ctrl-c to stop)");
        api::serve(console, listener, async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
        .context("server failed")
    })
}
