//! A simulated UR controller for everyone without an arm: the RTDE server (30004) that real
//! clients such as ur_rtde accept, the dashboard server (29999) and the script port (30003),
//! with [`crate::sim::Ur5Sim`] integrating behind them at 500 Hz.
//!
//! Script lines `speedj([6 speeds], a, t)` and `stopj(a)` drive the arm directly (each line
//! pre-empts the previous one; when `t` runs out the arm is brought to rest). A `def …` program
//! upload is taken for ur_rtde's control script, whose register protocol is emulated
//! (`shared/ur5-facts.md` §4.2–§4.3): `output_int_register_0` says ready (1) or done (2);
//! `input_int_register_0` carries the command — 9 speedJ (qd = double registers 0–5, a = 6,
//! t = 7), 15 speedStop, 255 stop script, 0 clear.
//!
//! The three servers share one simulated controller and its lock ([`controller`]); each is a
//! short loop over it, in a file of its own: [`rtde`], [`dashboard`], [`script`].

mod controller;
mod dashboard;
mod rtde;
mod script;

use controller::Controller;
use dashboard::dashboard_session;
use rtde::rtde_session;
use script::script_session;
pub use script::{MAX_SCRIPT_LINE, parse_speedj};

use std::io::ErrorKind;
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::link::ArmSetup;
use crate::robot::JointVector;
use crate::sim::Ur5Sim;
use crate::sync::lock;
/// The physics rate (Hz), an e-Series controller's.
pub const PHYSICS_HZ: f64 = 500.0;

/// robot_mode RUNNING, safety_mode NORMAL; runtime_state STOPPED / PLAYING.
const ROBOT_MODE_RUNNING: i32 = 7;
const SAFETY_MODE_NORMAL: i32 = 1;
const RUNTIME_STOPPED: u32 = 1;
const RUNTIME_PLAYING: u32 = 2;

/// A controller software version, e.g. 3.15.7 (CB3) or 5.11.1 (e-Series).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ControllerVersion {
    pub major: u32,
    pub minor: u32,
    pub bugfix: u32,
    pub build: u32,
}

impl std::str::FromStr for ControllerVersion {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<u32> = s
            .split('.')
            .map(|p| p.parse::<u32>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("version `{s}` must be numbers like 3.15.7 or 5.11.1"))?;
        match parts[..] {
            [major, minor, bugfix] => Ok(Self {
                major,
                minor,
                bugfix,
                build: 0,
            }),
            [major, minor, bugfix, build] => Ok(Self {
                major,
                minor,
                bugfix,
                build,
            }),
            _ => Err(format!("version `{s}` must have three or four parts")),
        }
    }
}

/// Where the simulated controller listens.
#[derive(Debug, Clone)]
pub struct SimRobotOptions {
    pub rtde: SocketAddr,
    pub dashboard: SocketAddr,
    pub script: SocketAddr,
    pub version: ControllerVersion,
    /// How late every RTDE handshake reply comes, as from a loaded or distant controller (0:
    /// at once). For testing what a client does while it waits.
    pub reply_delay: Duration,
}
/// A running simulated controller; [`SimRobot::shutdown`] stops its threads.
pub struct SimRobot {
    controller: Arc<Mutex<Controller>>,
    running: Arc<AtomicBool>,
    pub rtde: SocketAddr,
    pub dashboard: SocketAddr,
    pub script: SocketAddr,
}

impl SimRobot {
    /// Binds the three ports and starts the physics at the setup's home configuration.
    pub fn start(setup: &ArmSetup, options: &SimRobotOptions) -> std::io::Result<Self> {
        let controller = Arc::new(Mutex::new(Controller {
            sim: Ur5Sim::new(setup.arm.limits().clone(), setup.servo, setup.home),
            arm: setup.arm.clone(),
            command: None,
            runtime_state: RUNTIME_STOPPED,
            input_int: [0; 48],
            input_double: [0.0; 48],
            output_int: [0; 48],
            output_double: [0.0; 48],
        }));
        let running = Arc::new(AtomicBool::new(true));
        let rtde = TcpListener::bind(options.rtde)?;
        let dashboard = TcpListener::bind(options.dashboard)?;
        let script = TcpListener::bind(options.script)?;
        let robot = Self {
            rtde: rtde.local_addr()?,
            dashboard: dashboard.local_addr()?,
            script: script.local_addr()?,
            controller: controller.clone(),
            running: running.clone(),
        };
        {
            let (controller, running) = (controller.clone(), running.clone());
            std::thread::spawn(move || physics(controller, running));
        }
        let version = options.version;
        let reply_delay = options.reply_delay;
        spawn_acceptor(rtde, running.clone(), controller.clone(), move |s, c, r| {
            rtde_session(s, c, r, version, reply_delay)
        });
        spawn_acceptor(dashboard, running.clone(), controller.clone(), move |s, c, _| {
            dashboard_session(s, c, version)
        });
        spawn_acceptor(script, running, controller, |s, c, _| script_session(s, c));
        Ok(robot)
    }

    /// The simulated joint positions now.
    pub fn q(&self) -> JointVector {
        lock(&self.controller).sim.q()
    }

    pub fn shutdown(&self) {
        self.running.store(false, Ordering::SeqCst);
    }
}

impl Drop for SimRobot {
    fn drop(&mut self) {
        self.shutdown();
    }
}

fn physics(controller: Arc<Mutex<Controller>>, running: Arc<AtomicBool>) {
    let period = Duration::from_secs_f64(1.0 / PHYSICS_HZ);
    let mut next = Instant::now();
    while running.load(Ordering::SeqCst) {
        lock(&controller).step(period.as_secs_f64());
        next += period;
        let now = Instant::now();
        if next > now {
            std::thread::sleep(next - now);
        } else {
            next = now;
        }
    }
}

fn spawn_acceptor(
    listener: TcpListener,
    running: Arc<AtomicBool>,
    controller: Arc<Mutex<Controller>>,
    serve: impl Fn(TcpStream, Arc<Mutex<Controller>>, Arc<AtomicBool>) + Send + Sync + Clone + 'static,
) {
    std::thread::spawn(move || {
        if listener.set_nonblocking(true).is_err() {
            return;
        }
        while running.load(Ordering::SeqCst) {
            match listener.accept() {
                Ok((stream, _)) => {
                    let _ = stream.set_nonblocking(false);
                    let (controller, running, serve) = (controller.clone(), running.clone(), serve.clone());
                    std::thread::spawn(move || serve(stream, controller, running));
                }
                Err(e) if e.kind() == ErrorKind::WouldBlock => std::thread::sleep(Duration::from_millis(10)),
                Err(_) => std::thread::sleep(Duration::from_millis(10)),
            }
        }
    });
}
