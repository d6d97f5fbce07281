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
//! One file past 500 lines on purpose: the three servers share one simulated controller and its
//! lock, and each is a short loop over it.

use std::io::{BufRead, BufReader, ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::codec::{self, DataType, Direction, Package, Recipe, Value};
use super::fields;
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

/// A running speed command: joint speeds until `until` (sim time), then rest.
#[derive(Debug, Clone, Copy)]
struct SpeedCommand {
    qd: JointVector,
    until: f64,
}

/// The controller's state, shared by its servers and the physics thread.
struct Controller {
    sim: Ur5Sim,
    arm: Arc<crate::robot::Arm>,
    command: Option<SpeedCommand>,
    runtime_state: u32,
    input_int: [i32; 48],
    input_double: [f64; 48],
    output_int: [i32; 48],
    output_double: [f64; 48],
}

impl Controller {
    fn speedj(&mut self, qd: JointVector, t: f64) {
        let t = if t > 0.0 { t } else { f64::INFINITY };
        self.command = Some(SpeedCommand {
            qd,
            until: self.sim.time() + t,
        });
    }

    fn stop(&mut self) {
        self.command = None;
    }

    fn step(&mut self, dt: f64) {
        let now = self.sim.time();
        let reference = match self.command {
            Some(c) if now < c.until => c.qd,
            _ => JointVector::zeros(),
        };
        self.sim.set_speed_reference(&reference);
        self.sim.advance(dt);
    }

    /// The tool pose as UR reports it: position and rotation vector (axis × angle).
    fn tcp_pose(&self, q: &JointVector) -> [f64; 6] {
        let pose = self.arm.pose(q);
        let iso = pose.link(self.arm.tool_link());
        let (t, r) = (iso.translation.vector, iso.rotation.scaled_axis());
        [t.x, t.y, t.z, r.x, r.y, r.z]
    }

    /// The value of output field `name` now (its type from the field table).
    fn output(&self, name: &str, data_type: DataType) -> Value {
        let q = self.sim.q();
        let qd = self.sim.qd();
        let six = |v: JointVector| Value::Vector6d([v[0], v[1], v[2], v[3], v[4], v[5]]);
        let register = |prefix: &str| name.strip_prefix(prefix).and_then(|n| n.parse::<usize>().ok());
        match name {
            "timestamp" => Value::Double(self.sim.time()),
            "actual_q" | "target_q" => six(q),
            "actual_qd" | "target_qd" => six(qd),
            "actual_TCP_pose" | "target_TCP_pose" => Value::Vector6d(self.tcp_pose(&q)),
            "robot_mode" => Value::Int32(ROBOT_MODE_RUNNING),
            "safety_mode" | "safety_status" => Value::Int32(SAFETY_MODE_NORMAL),
            "runtime_state" => Value::Uint32(self.runtime_state),
            "speed_scaling" | "target_speed_fraction" => Value::Double(1.0),
            // Power on, program running when it is; no teach or power button pressed.
            "robot_status_bits" => Value::Uint32(1 | if self.runtime_state == RUNTIME_PLAYING { 2 } else { 0 }),
            // Normal, nothing stopped.
            "safety_status_bits" => Value::Uint32(1),
            "joint_mode" => Value::Vector6Int32([253; 6]),
            _ => {
                if let Some(i) = register("output_int_register_").filter(|i| *i < 48) {
                    Value::Int32(self.output_int[i])
                } else if let Some(i) = register("output_double_register_").filter(|i| *i < 48) {
                    Value::Double(self.output_double[i])
                } else {
                    zero(data_type)
                }
            }
        }
    }

    /// An input field written by a client.
    fn input(&mut self, name: &str, value: &Value) {
        let register = |prefix: &str| name.strip_prefix(prefix).and_then(|n| n.parse::<usize>().ok());
        match value {
            Value::Int32(v) => {
                if let Some(i) = register("input_int_register_").filter(|i| *i < 48) {
                    self.input_int[i] = *v;
                }
            }
            Value::Double(v) => {
                if let Some(i) = register("input_double_register_").filter(|i| *i < 48) {
                    self.input_double[i] = *v;
                }
            }
            _ => {}
        }
    }

    /// ur_rtde's control script, emulated after every input package (§4.3 item 4).
    fn run_script_command(&mut self) {
        if self.runtime_state != RUNTIME_PLAYING {
            return;
        }
        let d = self.input_double;
        match self.input_int[0] {
            0 => self.output_int[0] = 1,
            9 => {
                self.speedj(JointVector::from_column_slice(&d[0..6]), d[7]);
                self.output_int[0] = 1;
            }
            15 => {
                self.stop();
                self.output_int[0] = 2;
            }
            255 => {
                self.stop();
                self.runtime_state = RUNTIME_STOPPED;
            }
            _ => self.output_int[0] = 2,
        }
    }
}

fn zero(t: DataType) -> Value {
    match t {
        DataType::Bool => Value::Bool(false),
        DataType::Uint8 => Value::Uint8(0),
        DataType::Uint32 => Value::Uint32(0),
        DataType::Uint64 => Value::Uint64(0),
        DataType::Int32 => Value::Int32(0),
        DataType::Double => Value::Double(0.0),
        DataType::Vector3d => Value::Vector3d([0.0; 3]),
        DataType::Vector6d => Value::Vector6d([0.0; 6]),
        DataType::Vector6Int32 => Value::Vector6Int32([0; 6]),
        DataType::Vector6Uint32 => Value::Vector6Uint32([0; 6]),
    }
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

/// One RTDE client: answer each request with exactly one reply (ur_rtde reads one packet per
/// request), then stream the output recipe at its frequency and apply input packages.
fn rtde_session(
    mut stream: TcpStream,
    controller: Arc<Mutex<Controller>>,
    running: Arc<AtomicBool>,
    version: ControllerVersion,
    reply_delay: Duration,
) {
    let _ = stream.set_nodelay(true);
    let _ = stream.set_read_timeout(Some(Duration::from_millis(1)));
    let mut buffer: Vec<u8> = Vec::with_capacity(4096);
    let mut chunk = [0u8; 4096];
    let mut outputs: Option<OutputPlan> = None;
    let mut inputs: Vec<(Recipe, Vec<String>)> = Vec::new();
    let max_hz = if version.major < 5 { 125.0 } else { 500.0 };
    let Ok(writer) = stream.try_clone() else {
        return;
    };
    let writer = Arc::new(Mutex::new(writer));
    // The stream is written by its own thread, on its own clock: reading (with its
    // coarse timeout) never delays a state package.
    let streaming: Arc<Mutex<Option<OutputPlan>>> = Arc::new(Mutex::new(None));
    let session_open = Arc::new(AtomicBool::new(true));
    let _close = CloseOnDrop(session_open.clone());
    {
        let (controller, running, writer, streaming, open) = (
            controller.clone(),
            running.clone(),
            writer.clone(),
            streaming.clone(),
            session_open.clone(),
        );
        std::thread::spawn(move || stream_outputs(controller, running, open, writer, streaming));
    }
    while running.load(Ordering::SeqCst) {
        match stream.read(&mut chunk) {
            Ok(0) => return,
            Ok(n) => buffer.extend_from_slice(&chunk[..n]),
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
            Err(_) => return,
        }
        loop {
            let (package, used) = match codec::decode(&buffer, Direction::ToController) {
                Ok(ok) => ok,
                Err(codec::CodecError::Incomplete { .. }) => break,
                Err(e) => {
                    tracing::warn!("sim-robot: malformed RTDE package, closing: {e}");
                    return;
                }
            };
            buffer.drain(..used);
            let reply = match package {
                Package::RequestProtocolVersion { version } => Some(Package::ProtocolVersionReply {
                    accepted: version == 1 || version == 2,
                }),
                Package::GetUrcontrolVersion => Some(Package::UrcontrolVersion {
                    major: version.major,
                    minor: version.minor,
                    bugfix: version.bugfix,
                    build: version.build,
                }),
                Package::SetupOutputs { frequency, names } => {
                    let types: Vec<String> = names
                        .iter()
                        .map(|n| fields::output_type(n).map_or("NOT_FOUND", |t| t.name()).to_owned())
                        .collect();
                    // A UR controller streams at 1 Hz to its maximum; anything else is clamped
                    // (a frequency near 0 would be a period of centuries).
                    let frequency = if frequency.is_finite() && frequency > 0.0 {
                        frequency.clamp(1.0, max_hz)
                    } else {
                        max_hz
                    };
                    outputs = Recipe::from_type_names(1, &types).ok().map(|recipe| OutputPlan {
                        recipe,
                        names: names.clone(),
                        frequency,
                    });
                    Some(Package::SetupOutputsReply { recipe_id: 1, types })
                }
                Package::SetupInputs { names } => {
                    let types: Vec<String> = names
                        .iter()
                        .map(|n| fields::input_type(n).map_or("NOT_FOUND", |t| t.name()).to_owned())
                        .collect();
                    let id = u8::try_from(inputs.len() + 1).unwrap_or(u8::MAX);
                    if let Ok(recipe) = Recipe::from_type_names(id, &types) {
                        inputs.push((recipe, names));
                    } else {
                        inputs.push((Recipe { id, types: vec![] }, vec![]));
                    }
                    Some(Package::SetupInputsReply { recipe_id: id, types })
                }
                Package::Start => {
                    *lock(&streaming) = outputs.clone();
                    Some(Package::StartReply {
                        accepted: outputs.is_some(),
                    })
                }
                Package::Pause => {
                    *lock(&streaming) = None;
                    Some(Package::PauseReply { accepted: true })
                }
                Package::DataPackage { recipe_id, payload } => {
                    if let Some((recipe, names)) = inputs.iter().find(|(r, _)| r.id == recipe_id)
                        && let Ok(values) = recipe.decode(&payload)
                    {
                        let mut c = lock(&controller);
                        for (name, value) in names.iter().zip(&values) {
                            c.input(name, value);
                        }
                        c.run_script_command();
                    }
                    None
                }
                Package::TextMessage { .. } => None,
                _ => None,
            };
            if reply.is_some() && !reply_delay.is_zero() {
                std::thread::sleep(reply_delay);
            }
            if let Some(reply) = reply
                && let Ok(bytes) = reply.encode()
                && lock(&writer).write_all(&bytes).is_err()
            {
                return;
            }
        }
    }
}

/// What a session streams once started: the output recipe, its field names and rate.
#[derive(Clone)]
struct OutputPlan {
    recipe: Recipe,
    names: Vec<String>,
    frequency: f64,
}

/// Marks the session closed when its reader returns, which ends its streaming thread.
struct CloseOnDrop(Arc<AtomicBool>);

impl Drop for CloseOnDrop {
    fn drop(&mut self) {
        self.0.store(false, Ordering::SeqCst);
    }
}

/// Streams the session's output recipe at its rate while it is started: one package every
/// period on the controller's schedule (late ones go out at once, as a burst).
fn stream_outputs(
    controller: Arc<Mutex<Controller>>,
    running: Arc<AtomicBool>,
    open: Arc<AtomicBool>,
    writer: Arc<Mutex<TcpStream>>,
    streaming: Arc<Mutex<Option<OutputPlan>>>,
) {
    let mut next = Instant::now();
    while running.load(Ordering::SeqCst) && open.load(Ordering::SeqCst) {
        let Some(plan) = lock(&streaming).clone() else {
            std::thread::sleep(Duration::from_millis(1));
            next = Instant::now();
            continue;
        };
        let values: Vec<Value> = {
            let c = lock(&controller);
            plan.names
                .iter()
                .zip(&plan.recipe.types)
                .map(|(n, t)| c.output(n, *t))
                .collect()
        };
        if let Ok(bytes) = plan.recipe.encode(&values).and_then(|p| p.encode())
            && lock(&writer).write_all(&bytes).is_err()
        {
            return;
        }
        next += Duration::from_secs_f64(1.0 / plan.frequency);
        let now = Instant::now();
        if next > now {
            std::thread::sleep(next - now);
        }
    }
}

/// The dashboard: one reply line per request line.
fn dashboard_session(stream: TcpStream, controller: Arc<Mutex<Controller>>, version: ControllerVersion) {
    let Ok(mut writer) = stream.try_clone() else {
        return;
    };
    if writer
        .write_all(b"Connected: Universal Robots Dashboard Server\n")
        .is_err()
    {
        return;
    }
    for line in BufReader::new(stream).lines() {
        let Ok(line) = line else {
            return;
        };
        let request = line.trim();
        let reply = match request {
            "PolyscopeVersion" => format!(
                "URSoftware {}.{}.{}.{} (Jan 01 2024)",
                version.major, version.minor, version.bugfix, version.build
            ),
            "get serial number" => "20235500001".to_owned(),
            "is in remote control" => "true".to_owned(),
            "robotmode" => "Robotmode: RUNNING".to_owned(),
            "safetymode" | "safetystatus" => "Safetymode: NORMAL".to_owned(),
            "stop" => {
                let mut c = lock(&controller);
                c.stop();
                c.runtime_state = RUNTIME_STOPPED;
                "Stopped".to_owned()
            }
            "programState" => {
                let playing = lock(&controller).runtime_state == RUNTIME_PLAYING;
                if playing { "PLAYING" } else { "STOPPED" }.to_owned()
            }
            "quit" => return,
            other => format!("could not understand: '{other}'"),
        };
        if writer.write_all(format!("{reply}\n").as_bytes()).is_err() {
            return;
        }
    }
}

/// Parses `speedj([q1,…,q6], a, t)` (positional, or `a=`/`t=`); `None` if it is not one.
pub fn parse_speedj(line: &str) -> Option<(JointVector, f64, f64)> {
    let body = line.trim().strip_prefix("speedj(")?.strip_suffix(')')?;
    let open = body.find('[')?;
    let close = body.find(']')?;
    let speeds: Vec<f64> = body
        .get(open + 1..close)?
        .split(',')
        .map(|v| v.trim().parse::<f64>().ok())
        .collect::<Option<_>>()?;
    if speeds.len() != 6 || !speeds.iter().all(|v| v.is_finite()) {
        return None;
    }
    let rest: Vec<&str> = body
        .get(close + 1..)?
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let number = |s: &str| {
        let s = s.strip_prefix("a=").or_else(|| s.strip_prefix("t=")).unwrap_or(s);
        s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
    };
    let a = rest.first().and_then(|s| number(s)).unwrap_or(1.4);
    let t = rest.get(1).and_then(|s| number(s)).unwrap_or(0.0);
    Some((JointVector::from_column_slice(&speeds), a, t))
}

/// Longest script line taken (bytes); a client sending more without a newline is dropped,
/// instead of being buffered without end.
pub const MAX_SCRIPT_LINE: u64 = 64 * 1024;

/// The script port: `speedj`/`stopj`/`speedl` lines, or a whole `def …` program (ur_rtde's).
/// Every motion command is logged at debug level (`RUST_LOG=shared_control=debug`), so what a
/// client sent can be read back.
fn script_session(stream: TcpStream, controller: Arc<Mutex<Controller>>) {
    let mut reader = BufReader::new(stream);
    let mut bytes = Vec::new();
    loop {
        bytes.clear();
        match (&mut reader).take(MAX_SCRIPT_LINE + 1).read_until(b'\n', &mut bytes) {
            Ok(0) | Err(_) => return,
            Ok(_) if !bytes.ends_with(b"\n") && bytes.len() as u64 > MAX_SCRIPT_LINE => {
                tracing::warn!("sim-robot: a script line over {MAX_SCRIPT_LINE} bytes; closing the script connection");
                return;
            }
            Ok(_) => {}
        }
        let Ok(line) = std::str::from_utf8(&bytes) else {
            tracing::warn!("sim-robot: a script line that is not UTF-8; closing the script connection");
            return;
        };
        let line = line.trim();
        if line.starts_with("speed") || line.starts_with("stop") {
            tracing::debug!("sim-robot script: {line}");
        }
        let mut c = lock(&controller);
        if line.starts_with("def ") {
            // A program upload: take it for ur_rtde's control script, now running and ready.
            c.stop();
            c.runtime_state = RUNTIME_PLAYING;
            c.output_int[0] = 1;
        } else if let Some((qd, _a, t)) = parse_speedj(line) {
            c.speedj(qd, t);
        } else if line.starts_with("stopj(") || line.starts_with("stopl(") {
            c.stop();
        } else if line.starts_with("speedl(") {
            tracing::warn!("sim-robot: speedl is not simulated; the arm stops");
            c.stop();
        }
    }
}
