//! [`RtdeLink`]: a real UR arm (or `sim-robot`) behind the [`RobotLink`] interface. State comes
//! from RTDE (30004) at the controller's rate; commands go out as URScript `speedj` lines on the
//! script port (30003).
//!
//! Why speedj lines and not an uploaded register-driven program: a line needs nothing installed
//! on the controller, and its `t` argument is a dead-man's switch — each line runs for at most
//! two control periods, so if commands stop (this process dies, the network drops) the arm
//! decelerates by itself. The cost is that the controller compiles each line (a few ms), which is
//! well inside a 50 ms period. Every command passes the link's [`CommandPipe`] before it leaves.
//!
//! With a [`CommandFilter`] (the safety shield), the tick's command is re-checked against every
//! state packet as it arrives (125 Hz on a CB3, 500 Hz on an e-Series), and a new line goes out
//! whenever the filtered command changes; such a line runs only until the tick's own line would
//! have lapsed, so the dead-man's switch is unchanged. Each line is clamped for as long as it may
//! run: a tick's for its two periods, a re-checked one until the tick's would have lapsed.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::codec::{self, Direction, Package, Recipe, Value};
use crate::link::{
    ArmState, COMMAND_LIFE_MIN_S, CommandFilter, CommandPipe, Halt, Intervention, LinkError, LinkReport, RobotLink,
    STATE_SILENCE_MIN_S, Window,
};
use crate::robot::{JointLimits, JointVector};
use crate::scene::Scene;
use crate::sync::lock;

/// The fields read from the controller.
const OUTPUTS: [&str; 7] = [
    "timestamp",
    "actual_q",
    "actual_qd",
    "robot_mode",
    "safety_mode",
    "runtime_state",
    "speed_scaling",
];
const ROBOT_MODE_RUNNING: i32 = 7;
/// safety_mode NORMAL and REDUCED let the arm move; everything else is a stop or a fault.
const SAFETY_MOVING: [i32; 2] = [1, 2];

/// The latest state the reader thread has seen.
#[derive(Debug, Clone)]
struct Latest {
    state: Option<ArmState>,
    robot_mode: i32,
    safety_mode: i32,
    /// The controller's speed slider × safety scaling (1 = full speed).
    speed_scaling: f64,
    received: Instant,
    /// Why the stream ended, once it has.
    closed: Option<String>,
}

/// Where a UR controller listens: `ur://HOST`, with its RTDE and script ports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RobotAddress {
    pub host: String,
    pub rtde_port: u16,
    pub script_port: u16,
}

impl RobotAddress {
    /// `ur://HOST` with the given ports.
    pub fn parse(url: &str, rtde_port: u16, script_port: u16) -> Result<Self, String> {
        let host = url
            .strip_prefix("ur://")
            .filter(|h| !h.is_empty() && !h.contains('/'))
            .ok_or_else(|| format!("robot `{url}`: expected ur://HOST"))?;
        Ok(Self {
            host: host.to_owned(),
            rtde_port,
            script_port,
        })
    }
}

/// A filtered command that differs from the last line by less than this (rad/s, any joint) is
/// not sent again: a real controller compiles every line.
const RESEND_TOLERANCE: f64 = 1e-4;

/// How the state stream kept up, with a filter: every packet was filtered as it arrived.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PacketFigures {
    /// State packets received, and the stream's rate (Hz).
    pub packets: u64,
    pub frequency_hz: f64,
    /// Packets the controller's clock says it sent that never arrived: the periods its
    /// timestamps span, less the packets received.
    pub missed: u64,
    /// Packets whose filtering and sending took longer than the packet period (the reader
    /// would fall behind the stream).
    pub late: u64,
    /// Lines sent by the filter between the ticks' own lines.
    pub lines_sent: u64,
    /// Time to filter a packet and send its line (µs): mean and worst.
    pub handling_mean_us: f64,
    pub handling_max_us: f64,
}

/// What the tick's command and the filter share between the control thread and the reader.
struct Commanding {
    script: TcpStream,
    pipe: CommandPipe,
    /// Once set (an E-STOP, the session retired), the filter sends nothing more: the lane
    /// stops the arm at its next tick, and no line may go out in between.
    halt: Option<Halt>,
    /// When the tick's line lapses; `None` once stopped (the filter sends nothing then).
    lapses: Option<Instant>,
    acceleration: f64,
    packets: PacketFigures,
    handling_sum_us: f64,
    first_timestamp: Option<f64>,
}

impl Commanding {
    fn send(&mut self, u: &JointVector, t: f64) -> Result<(), LinkError> {
        let v: Vec<String> = u.iter().map(|v| format!("{v:.6}")).collect();
        let line = format!("speedj([{}], {:.3}, {t:.4})\n", v.join(","), self.acceleration);
        self.script
            .write_all(line.as_bytes())
            .map_err(|e| LinkError::Disconnected(format!("script port: {e}")))
    }

    /// A state packet at controller time `timestamp`: count it, and re-filter the tick's
    /// command against it.
    fn packet(&mut self, q: &JointVector, timestamp: f64) -> Result<(), LinkError> {
        let started = Instant::now();
        let frequency = self.packets.frequency_hz;
        let first = *self.first_timestamp.get_or_insert(timestamp);
        let sent = self.refilter(q, started);
        let us = started.elapsed().as_secs_f64() * 1e6;
        self.handling_sum_us += us;
        let p = &mut self.packets;
        p.packets += 1;
        let spanned = ((timestamp - first) * frequency).round().max(0.0) as u64 + 1;
        p.missed = spanned.saturating_sub(p.packets);
        p.handling_max_us = p.handling_max_us.max(us);
        p.handling_mean_us = self.handling_sum_us / p.packets as f64;
        p.late += u64::from(us > 1e6 / frequency);
        sent
    }

    /// While the tick's line runs, the filter's command against the state at `q`, sent when it
    /// changed, to run until the tick's line would have lapsed.
    fn refilter(&mut self, q: &JointVector, now: Instant) -> Result<(), LinkError> {
        if self.halt.as_ref().is_some_and(Halt::is_set) {
            self.lapses = None;
            return Ok(());
        }
        let Some(lapses) = self.lapses else {
            return Ok(());
        };
        let remaining = lapses.saturating_duration_since(now).as_secs_f64();
        if remaining <= 0.0 {
            return Ok(());
        }
        let packet = 1.0 / self.packets.frequency_hz;
        let window = Window {
            since_last: packet,
            runs_for: remaining,
            next_check: packet,
        };
        if let Some(u) = self.pipe.recheck(q, window, RESEND_TOLERANCE) {
            self.send(&u, remaining)?;
            self.packets.lines_sent += 1;
        }
        Ok(())
    }
}

/// How long a connection to the controller's ports may take.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(2);

/// An RTDE connection whose protocol is agreed, and the state rate its controller offers.
struct Handshake {
    rtde: TcpStream,
    buffer: Vec<u8>,
    rtde_addr: SocketAddr,
    script_addr: SocketAddr,
    /// 500 Hz on an e-Series (controller 5.x), 125 Hz on a CB3.
    frequency: f64,
}

/// Sends `p` and reads the controller's answer.
fn ask(rtde: &mut TcpStream, buffer: &mut Vec<u8>, rtde_addr: SocketAddr, p: Package) -> Result<Package, LinkError> {
    let bytes = p
        .encode()
        .map_err(|e| LinkError::Disconnected(format!("cannot encode: {e}")))?;
    rtde.write_all(&bytes).map_err(io("RTDE write to", rtde_addr))?;
    receive(rtde, buffer)
}

/// Connects to RTDE at `address`, agrees protocol 2 and asks the controller's version.
fn handshake(address: &RobotAddress) -> Result<Handshake, LinkError> {
    let host = address.host.as_str();
    let resolve = |port: u16| -> Result<SocketAddr, LinkError> {
        (host, port)
            .to_socket_addrs()
            .map_err(io("cannot resolve", host))?
            .next()
            .ok_or_else(|| LinkError::Disconnected(format!("no address for {host}")))
    };
    let (rtde_addr, script_addr) = (resolve(address.rtde_port)?, resolve(address.script_port)?);
    let mut rtde =
        TcpStream::connect_timeout(&rtde_addr, CONNECT_TIMEOUT).map_err(io("cannot connect to RTDE at", rtde_addr))?;
    rtde.set_read_timeout(Some(Duration::from_millis(2500)))
        .map_err(io("RTDE socket", rtde_addr))?;
    let _ = rtde.set_nodelay(true);
    let mut buffer = Vec::new();
    match ask(
        &mut rtde,
        &mut buffer,
        rtde_addr,
        Package::RequestProtocolVersion { version: 2 },
    )? {
        Package::ProtocolVersionReply { accepted: true } => {}
        other => {
            return Err(LinkError::Disconnected(format!(
                "controller refused RTDE protocol 2: {other:?}"
            )));
        }
    }
    let frequency = match ask(&mut rtde, &mut buffer, rtde_addr, Package::GetUrcontrolVersion)? {
        Package::UrcontrolVersion { major, .. } if major >= 5 => 500.0,
        Package::UrcontrolVersion { .. } => 125.0,
        other => return Err(LinkError::Disconnected(format!("no controller version: {other:?}"))),
    };
    Ok(Handshake {
        rtde,
        buffer,
        rtde_addr,
        script_addr,
        frequency,
    })
}

/// How often the controller at `address` sends its state (Hz), asked over RTDE and hung up:
/// what a console's loop may tick at on that arm.
pub fn state_rate_hz(address: &RobotAddress) -> Result<f64, LinkError> {
    Ok(handshake(address)?.frequency)
}

/// A UR arm over RTDE and URScript.
pub struct RtdeLink {
    commanding: Arc<Mutex<Commanding>>,
    latest: Arc<Mutex<Latest>>,
    running: Arc<AtomicBool>,
    period: Duration,
    next_tick: Instant,
    /// The caller paces the ticks ([`RobotLink::paced_by_caller`]): `tick` does not wait.
    paced_by_caller: bool,
    started: Instant,
}

fn io(what: &str, addr: impl std::fmt::Display) -> impl Fn(std::io::Error) -> LinkError {
    let what = format!("{what} {addr}");
    move |e| LinkError::Disconnected(format!("{what}: {e}"))
}

/// Reads packages until `want` says it has the one it expects.
fn receive(stream: &mut TcpStream, buffer: &mut Vec<u8>) -> Result<Package, LinkError> {
    let mut chunk = [0u8; 4096];
    loop {
        match codec::decode(buffer, Direction::FromController) {
            Ok((p, used)) => {
                buffer.drain(..used);
                return Ok(p);
            }
            Err(codec::CodecError::Incomplete { .. }) => {}
            Err(e) => return Err(LinkError::Disconnected(format!("malformed RTDE data: {e}"))),
        }
        let n = match stream.read(&mut chunk) {
            Ok(n) => n,
            // A signal (the process paused and resumed, a debugger) interrupted the read: the
            // connection is as it was.
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(LinkError::Disconnected(format!("RTDE read: {e}"))),
        };
        if n == 0 {
            return Err(LinkError::Disconnected(
                "the controller closed the RTDE connection".into(),
            ));
        }
        buffer.extend_from_slice(&chunk[..n]);
    }
}

impl RtdeLink {
    /// Connects to the controller at `address`, negotiates protocol 2 and starts the state
    /// stream. Commands are sent every `period` s, through a pipe with `filter` re-checking the
    /// command at every state packet until `halt` (if any) is set.
    pub fn connect(
        address: &RobotAddress,
        limits: JointLimits,
        period: f64,
        filter: Option<Box<dyn CommandFilter>>,
        halt: Option<Halt>,
    ) -> Result<Self, LinkError> {
        let Handshake {
            mut rtde,
            mut buffer,
            rtde_addr,
            script_addr,
            frequency,
        } = handshake(address)?;
        if period * frequency < 1.0 - 1e-9 {
            return Err(LinkError::Unsupported(format!(
                "the controller sends its state at {frequency} Hz, slower than the loop's {:.0} Hz tick: \
                 set `[live] rate_hz` to at most {frequency} (`serve --rate-hz {frequency}`)",
                1.0 / period
            )));
        }
        let names = OUTPUTS.iter().map(|s| s.to_string()).collect();
        let recipe = match ask(
            &mut rtde,
            &mut buffer,
            rtde_addr,
            Package::SetupOutputs { frequency, names },
        )? {
            Package::SetupOutputsReply { recipe_id, types } => Recipe::from_type_names(recipe_id, &types)
                .map_err(|e| LinkError::Disconnected(format!("controller lacks a field we need: {e}")))?,
            other => return Err(LinkError::Disconnected(format!("no output setup reply: {other:?}"))),
        };
        match ask(&mut rtde, &mut buffer, rtde_addr, Package::Start)? {
            Package::StartReply { accepted: true } => {}
            other => {
                return Err(LinkError::Disconnected(format!(
                    "controller refused to start RTDE: {other:?}"
                )));
            }
        }
        let script = TcpStream::connect_timeout(&script_addr, CONNECT_TIMEOUT)
            .map_err(io("cannot connect to the script port at", script_addr))?;
        let _ = script.set_nodelay(true);

        let latest = Arc::new(Mutex::new(Latest {
            state: None,
            robot_mode: -1,
            safety_mode: 0,
            speed_scaling: 1.0,
            received: Instant::now(),
            closed: None,
        }));
        let running = Arc::new(AtomicBool::new(true));
        let commanding = Arc::new(Mutex::new(Commanding {
            script,
            acceleration: limits.acceleration.max(),
            pipe: CommandPipe::new(limits, filter),
            halt,
            lapses: None,
            packets: PacketFigures {
                frequency_hz: frequency,
                ..PacketFigures::default()
            },
            handling_sum_us: 0.0,
            first_timestamp: None,
        }));
        {
            let (latest, running, commanding) = (latest.clone(), running.clone(), commanding.clone());
            let stream = StateStream {
                recipe,
                latest,
                commanding,
            };
            std::thread::spawn(move || read_states(rtde, buffer, stream, running));
        }
        let period = Duration::from_secs_f64(period);
        let link = Self {
            commanding,
            latest,
            running,
            period,
            next_tick: Instant::now(),
            paced_by_caller: false,
            started: Instant::now(),
        };
        // The first state, within the RTDE read timeout.
        let deadline = Instant::now() + Duration::from_millis(2500);
        while lock(&link.latest).state.is_none() {
            if let Some(reason) = lock(&link.latest).closed.clone() {
                return Err(LinkError::Disconnected(reason));
            }
            if Instant::now() > deadline {
                return Err(LinkError::Disconnected("no RTDE data within 2.5 s of starting".into()));
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        Ok(link)
    }

    /// How old the latest state may be before the arm counts as lost: two periods, and at a
    /// fast tick no less than [`STATE_SILENCE_MIN_S`] (a packet late by a scheduler's hiccup is not a
    /// lost controller).
    fn stale_after(&self) -> Duration {
        (2 * self.period).max(Duration::from_secs_f64(STATE_SILENCE_MIN_S))
    }

    /// The latest state, or why there is none to trust (closed, stale, stopped or faulted).
    fn checked(&self) -> Result<ArmState, LinkError> {
        let mut l = lock(&self.latest).clone();
        // A stale state gets one more period to be refreshed before the arm counts as lost:
        // after this process was paused (SIGSTOP, a debugger, a stalled machine) the reader
        // thread has the controller's buffered packets to catch up on, and this thread may
        // have woken first. A controller that is really gone is still noticed within three.
        let grace = Instant::now() + self.period.max(Duration::from_secs_f64(COMMAND_LIFE_MIN_S / 2.0));
        let stale = self.stale_after();
        while l.closed.is_none() && l.received.elapsed() > stale && Instant::now() < grace {
            std::thread::sleep(Duration::from_millis(1));
            l = lock(&self.latest).clone();
        }
        if let Some(reason) = l.closed {
            return Err(LinkError::Disconnected(reason));
        }
        let age = l.received.elapsed();
        if age > stale {
            return Err(LinkError::Disconnected(format!(
                "no state from the controller for {} ms",
                age.as_millis()
            )));
        }
        if !SAFETY_MOVING.contains(&l.safety_mode) {
            return Err(LinkError::Fault(format!(
                "safety mode {} (protective or emergency stop)",
                l.safety_mode
            )));
        }
        if l.speed_scaling <= 0.0 {
            return Err(LinkError::Fault(
                "speed scaling is 0 (the speed slider or a safety plane stops the arm)".into(),
            ));
        }
        if l.robot_mode != ROBOT_MODE_RUNNING {
            return Err(LinkError::Fault(format!("robot mode {} (not running)", l.robot_mode)));
        }
        l.state.ok_or_else(|| LinkError::Disconnected("no state yet".into()))
    }
}

/// What the reader thread works with.
struct StateStream {
    recipe: Recipe,
    latest: Arc<Mutex<Latest>>,
    commanding: Arc<Mutex<Commanding>>,
}

fn read_states(mut stream: TcpStream, mut buffer: Vec<u8>, states: StateStream, running: Arc<AtomicBool>) {
    let StateStream {
        recipe,
        latest,
        commanding,
    } = states;
    let started = Instant::now();
    while running.load(Ordering::SeqCst) {
        let package = match receive(&mut stream, &mut buffer) {
            Ok(p) => p,
            Err(e) => {
                lock(&latest).closed = Some(e.to_string());
                return;
            }
        };
        let Package::DataPackage { payload, .. } = package else {
            continue;
        };
        let Ok(values) = recipe.decode(&payload) else {
            lock(&latest).closed = Some("a data package did not match the recipe".into());
            return;
        };
        if let [
            Value::Double(timestamp),
            Value::Vector6d(q),
            Value::Vector6d(qd),
            Value::Int32(robot_mode),
            Value::Int32(safety_mode),
            Value::Uint32(_),
            Value::Double(speed_scaling),
        ] = values[..]
        {
            let mut l = lock(&latest);
            l.state = Some(ArmState {
                t: started.elapsed().as_secs_f64(),
                q: JointVector::from_column_slice(&q),
                qd: JointVector::from_column_slice(&qd),
            });
            l.robot_mode = robot_mode;
            l.safety_mode = safety_mode;
            l.speed_scaling = speed_scaling;
            l.received = Instant::now();
            drop(l);
            let q = JointVector::from_column_slice(&q);
            if let Err(e) = lock(&commanding).packet(&q, timestamp) {
                lock(&latest).closed = Some(e.to_string());
                return;
            }
        } else {
            lock(&latest).closed = Some(format!("the controller sent fields of unexpected types: {values:?}"));
            return;
        }
    }
}

impl RobotLink for RtdeLink {
    fn state(&self) -> ArmState {
        lock(&self.latest).state.unwrap_or(ArmState {
            t: self.started.elapsed().as_secs_f64(),
            q: JointVector::zeros(),
            qd: JointVector::zeros(),
        })
    }

    /// Passes the command through the pipe against the latest state and sends it as a line
    /// that runs for two periods unless the next tick's replaces it.
    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        let state = self.checked()?;
        let period = self.period.as_secs_f64();
        let hold = (2.0 * period).max(COMMAND_LIFE_MIN_S);
        let mut c = lock(&self.commanding);
        let window = Window {
            since_last: period,
            runs_for: hold,
            next_check: 1.0 / c.packets.frequency_hz,
        };
        let u = c.pipe.begin_tick(qd, &state.q, window);
        c.send(&u, hold)?;
        c.lapses = Some(Instant::now() + Duration::from_secs_f64(hold));
        Ok(u)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        if self.paced_by_caller {
            return self.checked();
        }
        self.next_tick += self.period;
        let now = Instant::now();
        if self.next_tick > now {
            std::thread::sleep(self.next_tick - now);
        } else {
            self.next_tick = now;
        }
        self.checked()
    }

    fn stop(&mut self) -> Result<(), LinkError> {
        let mut c = lock(&self.commanding);
        let a = c.acceleration;
        c.lapses = None;
        c.pipe.stop();
        c.script
            .write_all(format!("stopj({a:.3})\n").as_bytes())
            .map_err(|e| LinkError::Disconnected(format!("script port: {e}")))
    }

    fn intervention(&self) -> Option<Intervention> {
        lock(&self.commanding).pipe.intervention()
    }

    /// The shield filters every state packet in the receiving thread, so nothing here needs to
    /// wait between the caller's ticks.
    fn paced_by_caller(&mut self) {
        self.paced_by_caller = true;
    }

    fn observe_scene(&mut self, now: &Scene) {
        lock(&self.commanding).pipe.observe_scene(now);
    }

    /// The filter's figures, with how the state stream kept up.
    fn report(&self) -> LinkReport {
        let c = lock(&self.commanding);
        let shield = c.pipe.figures();
        LinkReport {
            packets: shield.is_some().then(|| c.packets.clone()),
            shield,
        }
    }
}

impl Drop for RtdeLink {
    fn drop(&mut self) {
        let _ = self.stop();
        self.running.store(false, Ordering::SeqCst);
    }
}
