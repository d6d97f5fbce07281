//! `shared-control sim-robot`: a simulated UR controller on loopback (RTDE, dashboard, script
//! port) that real UR clients accept, for everyone without an arm.

use std::net::{IpAddr, SocketAddr};

use anyhow::{Context, Result};
use clap::Args;
use shared_control::link::rtde::sim_robot::{ControllerVersion, SimRobot, SimRobotOptions};

use super::setup::SetupArgs;

#[derive(Args, Debug)]
pub struct SimRobotArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    host: IpAddr,
    #[arg(long, default_value_t = 30004)]
    rtde_port: u16,
    #[arg(long, default_value_t = 29999)]
    dashboard_port: u16,
    #[arg(long, default_value_t = 30003)]
    script_port: u16,
    /// Controller software version to report: 3.x is a CB3 (RTDE up to 125 Hz), 5.x an e-Series (500 Hz).
    #[arg(long, default_value = "3.15.7.106331")]
    version: ControllerVersion,
    /// Answer every RTDE handshake request this many milliseconds late, like a loaded or
    /// distant controller (to see what a client does meanwhile).
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u64).range(..=10_000))]
    reply_delay_ms: u64,
    #[command(flatten)]
    setup: SetupArgs,
}

pub fn run(args: &SimRobotArgs) -> Result<()> {
    let setup = args.setup.load()?;
    let options = SimRobotOptions {
        rtde: SocketAddr::new(args.host, args.rtde_port),
        dashboard: SocketAddr::new(args.host, args.dashboard_port),
        script: SocketAddr::new(args.host, args.script_port),
        version: args.version,
        reply_delay: std::time::Duration::from_millis(args.reply_delay_ms),
    };
    let robot = SimRobot::start(&setup.arm_setup(), &options)
        .with_context(|| format!("cannot listen on {} (RTDE, dashboard and script ports)", args.host))?;
    eprintln!(
        "simulated UR controller {}.{}.{}: RTDE {}, dashboard {}, script {} (ctrl-c to stop)",
        args.version.major, args.version.minor, args.version.bugfix, robot.rtde, robot.dashboard, robot.script
    );
    loop {
        std::thread::park();
    }
}
