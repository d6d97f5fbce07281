//! `sim-robot` spoken to with our own RTDE codec as the client: the handshake (versions,
//! NOT_FOUND for unknown fields, input recipes numbered from 1), output streaming at the
//! requested rate, speedj on the script port, the dashboard, and a malformed stream.

use shared_control::link::{LinkSpec, SimLink};
use shared_control::live::station::StationOptions;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use shared_control::link::rtde::sim_robot::{ControllerVersion, SimRobot, SimRobotOptions, parse_speedj};
use shared_control::link::rtde::{Direction, Package, Recipe, Value, decode};

use crate::common::setup;

/// A sim-robot of the e-Series (500 Hz state packets) on free ports.
pub fn start() -> SimRobot {
    let any: SocketAddr = "127.0.0.1:0".parse().expect("address");
    SimRobot::start(
        &setup().arm_setup(),
        &SimRobotOptions {
            rtde: any,
            dashboard: any,
            script: any,
            version: "5.11.1.108318".parse::<ControllerVersion>().expect("version"),
            reply_delay: Duration::ZERO,
        },
    )
    .expect("binds")
}

struct Client {
    stream: TcpStream,
    buffer: Vec<u8>,
}

impl Client {
    fn connect(addr: SocketAddr) -> Self {
        let stream = TcpStream::connect(addr).expect("connect");
        stream.set_read_timeout(Some(Duration::from_secs(2))).expect("timeout");
        Self {
            stream,
            buffer: Vec::new(),
        }
    }

    fn send(&mut self, p: Package) {
        self.stream.write_all(&p.encode().expect("encodes")).expect("send");
    }

    fn receive(&mut self) -> Package {
        loop {
            if let Ok((p, used)) = decode(&self.buffer, Direction::FromController) {
                self.buffer.drain(..used);
                return p;
            }
            let mut chunk = [0u8; 4096];
            let n = self.stream.read(&mut chunk).expect("reply within 2 s");
            assert!(n > 0, "connection closed");
            self.buffer.extend_from_slice(&chunk[..n]);
        }
    }

    fn ask(&mut self, p: Package) -> Package {
        self.send(p);
        self.receive()
    }
}

#[test]
fn the_handshake_and_stream_follow_the_protocol() {
    let robot = start();
    let mut c = Client::connect(robot.rtde);
    assert_eq!(
        c.ask(Package::RequestProtocolVersion { version: 2 }),
        Package::ProtocolVersionReply { accepted: true }
    );
    assert_eq!(
        c.ask(Package::GetUrcontrolVersion),
        Package::UrcontrolVersion {
            major: 5,
            minor: 11,
            bugfix: 1,
            build: 108_318
        }
    );
    let names = ["timestamp", "actual_q", "no_such_field", "runtime_state"]
        .map(String::from)
        .to_vec();
    let Package::SetupOutputsReply { types, .. } = c.ask(Package::SetupOutputs {
        frequency: 125.0,
        names,
    }) else {
        panic!("an output setup reply");
    };
    assert_eq!(types, ["DOUBLE", "VECTOR6D", "NOT_FOUND", "UINT32"]);
    // A recipe with an unknown field cannot start.
    assert_eq!(c.ask(Package::Start), Package::StartReply { accepted: false });

    let names = ["timestamp", "actual_q"].map(String::from).to_vec();
    let Package::SetupOutputsReply { recipe_id, types } = c.ask(Package::SetupOutputs {
        frequency: 125.0,
        names,
    }) else {
        panic!("an output setup reply");
    };
    let recipe = Recipe::from_type_names(recipe_id, &types).expect("known types");
    for expected_id in [1, 2] {
        let reply = c.ask(Package::SetupInputs {
            names: vec!["input_int_register_24".into()],
        });
        assert_eq!(
            reply,
            Package::SetupInputsReply {
                recipe_id: expected_id,
                types: vec!["INT32".into()]
            }
        );
    }
    assert_eq!(c.ask(Package::Start), Package::StartReply { accepted: true });
    let started = Instant::now();
    let mut stamps = Vec::new();
    while started.elapsed() < Duration::from_millis(500) {
        if let Package::DataPackage { payload, .. } = c.receive() {
            let values = recipe.decode(&payload).expect("recipe");
            let (Value::Double(t), Value::Vector6d(q)) = (values[0], values[1]) else {
                panic!("timestamp and actual_q");
            };
            assert!((q[0] - 3.3304).abs() < 1e-9, "home");
            stamps.push(t);
        }
    }
    // 125 Hz for half a second, on a busy machine.
    assert!((40..=80).contains(&stamps.len()), "{} packages", stamps.len());
    assert!(stamps.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(c.ask(Package::Pause), Package::PauseReply { accepted: true });
}

#[test]
fn speedj_on_the_script_port_moves_the_arm_then_it_rests() {
    let robot = start();
    let q0 = robot.q();
    let mut script = TcpStream::connect(robot.script).expect("script port");
    script
        .write_all(b"speedj([0.2, 0, 0, 0, 0, -0.1], 1.0, 0.3)\n")
        .expect("send");
    std::thread::sleep(Duration::from_millis(700));
    let q1 = robot.q();
    // 0.3 s at 0.2 rad/s, less the servo's lag and ramp.
    let moved = q1[0] - q0[0];
    assert!((0.03..0.07).contains(&moved), "joint 1 moved {moved}");
    assert!(
        (q1[5] - q0[5] + moved / 2.0).abs() < 0.01,
        "joint 6 moved half as much, backwards"
    );
    std::thread::sleep(Duration::from_millis(100));
    assert!((robot.q()[0] - q1[0]).abs() < 1e-9, "at rest once t ran out");
    assert_eq!(
        parse_speedj("speedj([1,2,3,4,5,6], a=0.5, t=0.1)").map(|(_, a, t)| (a, t)),
        Some((0.5, 0.1))
    );
    assert!(parse_speedj("speedj([1,2,3], 0.5, 0.1)").is_none());
    assert!(parse_speedj("speedj([nan,0,0,0,0,0], 0.5, 0.1)").is_none());
}

#[test]
fn the_dashboard_answers_and_a_malformed_stream_is_dropped() {
    let robot = start();
    let dashboard = TcpStream::connect(robot.dashboard).expect("dashboard");
    let mut lines = BufReader::new(dashboard.try_clone().expect("clone"));
    let mut line = String::new();
    lines.read_line(&mut line).expect("greeting");
    assert!(line.starts_with("Connected: Universal Robots Dashboard Server"));
    let mut writer = dashboard;
    for (request, reply) in [
        ("PolyscopeVersion", "URSoftware 5.11.1.108318"),
        ("stop", "Stopped"),
        ("bogus", "could not understand"),
    ] {
        writer.write_all(format!("{request}\n").as_bytes()).expect("send");
        line.clear();
        lines.read_line(&mut line).expect("reply");
        assert!(line.starts_with(reply), "{request} → {line}");
    }
    // Garbage on the RTDE port: the server drops that client and keeps serving others.
    let mut bad = TcpStream::connect(robot.rtde).expect("connect");
    bad.set_read_timeout(Some(Duration::from_secs(2))).expect("timeout");
    bad.write_all(&[0, 2, b'V', 0xff, 0xff]).expect("send");
    let mut buf = [0u8; 16];
    assert_eq!(bad.read(&mut buf).unwrap_or(0), 0, "closed");
    let mut good = Client::connect(robot.rtde);
    assert_eq!(
        good.ask(Package::RequestProtocolVersion { version: 2 }),
        Package::ProtocolVersionReply { accepted: true }
    );
}

fn rtde_link(robot: &SimRobot) -> shared_control::link::rtde::RtdeLink {
    let s = setup();
    let address = shared_control::link::rtde::RobotAddress {
        host: "127.0.0.1".into(),
        rtde_port: robot.rtde.port(),
        script_port: robot.script.port(),
    };
    shared_control::link::rtde::RtdeLink::connect(&address, s.arm.limits().clone(), s.period(), None, None)
        .expect("connects")
}

#[test]
fn a_trace_driven_through_rtde_matches_the_in_process_simulator() {
    use shared_control::reference::synth::{self, TraceSet};
    let s = setup();
    let robot = start();
    // A whole 40 s trace, in real time.
    let trace = synth::generate(TraceSet::Set1, 2026, 0, 40.0);
    let mut link = rtde_link(&robot);
    let over_rtde =
        shared_control::episode::run(&s, &trace, &mut s.plant().mpc(), &mut link, &mut |_| {}).expect("runs over RTDE");
    let in_process = shared_control::episode::run(
        &s,
        &trace,
        &mut s.plant().mpc(),
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("runs");
    let (a, b) = (over_rtde.summary, in_process.summary);
    assert_eq!((a.collisions, b.collisions), (0, 0));
    assert!(
        (a.returns.j_n - b.returns.j_n).abs() < 0.05 * b.returns.j_n.abs(),
        "{} vs {}",
        a.returns.j_n,
        b.returns.j_n
    );
    let (qa, qb) = (
        over_rtde.steps.last().expect("steps").q,
        in_process.steps.last().expect("steps").q,
    );
    assert!((qa - qb).amax() < 0.05, "final joints {qa} vs {qb}");
}

#[test]
fn a_controller_that_goes_away_stops_the_episode_within_a_tick() {
    use shared_control::reference::synth::{self, TraceSet};
    let s = setup();
    let robot = start();
    let trace = synth::generate(TraceSet::Set1, 3, 0, 20.0);
    let mut link = rtde_link(&robot);
    let mut controller = s.plant().mpc();
    let killer = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(1000));
        robot.shutdown();
        Instant::now()
    });
    let result = shared_control::episode::run(&s, &trace, &mut controller, &mut link, &mut |_| {});
    let failed_at = Instant::now();
    let killed_at = killer.join().expect("killer");
    let error = result.expect_err("the link fails");
    assert!(error.to_string().contains("connection to the arm lost"), "{error}");
    let delay = failed_at.saturating_duration_since(killed_at);
    assert!(
        delay < Duration::from_millis(150),
        "reported {delay:?} after the controller went away"
    );
}

#[test]
fn the_console_drives_the_arm_behind_rtde_with_one_lane() {
    use shared_control::api::{Console, ConsoleOptions};
    use shared_control::config::embedded;
    use shared_control::control::ControllerKind;
    use shared_control::link::rtde::RobotAddress;
    use shared_control::live::{SessionSpec, SourceSpec};
    let s = setup();
    let robot = start();
    let address = RobotAddress {
        host: "127.0.0.1".into(),
        rtde_port: robot.rtde.port(),
        script_port: robot.script.port(),
    };
    let controllers = s.controllers(&Default::default()).expect("policy");
    let console = Console::start_with(
        s.clone(),
        controllers,
        embedded::URDF.to_owned(),
        ConsoleOptions {
            station: StationOptions {
                robot: LinkSpec::Rtde(address),
                recordings: None,
                ..StationOptions::default()
            },
            meshcat: None,
            ..ConsoleOptions::default()
        },
    )
    .expect("console");
    let two = SessionSpec {
        lanes: vec![ControllerKind::Drl, ControllerKind::Mpc],
        source: SourceSpec::Trace { id: "set1:0".into() },
        speed: 1.0,
        shield: None,
        profile: None,
    };
    let refused = console.station().start_session(two).expect_err("one arm, one lane");
    assert!(refused.to_string().contains("exactly one lane"), "{refused}");
    // The shield on a real arm is not a client's to switch.
    let unshielded = SessionSpec {
        lanes: vec![ControllerKind::Direct],
        source: SourceSpec::Live,
        speed: 1.0,
        shield: Some(vec![false]),
        profile: None,
    };
    let refused = console
        .station()
        .start_session(unshielded)
        .expect_err("the console sets the shield");
    assert!(refused.to_string().contains("not by a session"), "{refused}");
    // A scene with a moving box is a virtual obstacle the shield would dodge with the real arm:
    // refused, unless the console was started to take tracked obstacles.
    let mut crossing = (*s.scene).clone();
    crossing.boxes[0].velocity = nalgebra::Vector3::new(0.0, 0.2, 0.0);
    let refused = console
        .station()
        .replace_scene(crossing, console.station().estop_epoch())
        .expect_err("a moving box on a real arm");
    assert!(
        refused.to_string().contains("box `box` moves") && refused.to_string().contains("--tracked-obstacles"),
        "{refused}"
    );
    let q0 = robot.q();
    let one = SessionSpec {
        lanes: vec![ControllerKind::Mpc],
        source: SourceSpec::Trace { id: "set1:0".into() },
        speed: 1.0,
        shield: None,
        profile: None,
    };
    let status = console.station().start_session(one).expect("session");
    let mut frames = console.station().subscribe();
    let deadline = Instant::now() + Duration::from_secs(3);
    let mut last = serde_json::Value::Null;
    while Instant::now() < deadline {
        if let Ok(text) = frames.try_recv() {
            let frame: serde_json::Value = serde_json::from_str(&text).expect("JSON");
            if frame["type"] == "tick" && frame["session"]["id"] == status.id {
                last = frame;
            }
        } else {
            std::thread::sleep(Duration::from_millis(5));
        }
    }
    assert_eq!(last["lanes"][0]["error"], serde_json::Value::Null, "{last}");
    assert!(last["lanes"][0]["steps"].as_u64().expect("steps") > 30, "{last}");
    assert_eq!(last["lanes"][0]["shielded"], true, "every lane on a real arm: {last}");
    assert!((robot.q() - q0).amax() > 0.01, "the arm behind RTDE moved");
    // The controller goes away: the lane stops and says why.
    robot.shutdown();
    std::thread::sleep(Duration::from_millis(400));
    let mut reason = None;
    while let Ok(text) = frames.try_recv() {
        let frame: serde_json::Value = serde_json::from_str(&text).expect("JSON");
        if frame["type"] == "tick"
            && let Some(e) = frame["lanes"][0]["error"].as_str()
        {
            reason = Some(e.to_owned());
        }
    }
    let reason = reason.expect("the lane reports the lost arm");
    assert!(reason.contains("connection to the arm lost"), "{reason}");
    console.shutdown();
}

#[test]
fn a_frequency_near_zero_and_an_endless_script_line_are_survived() {
    let robot = start();
    let mut c = Client::connect(robot.rtde);
    assert_eq!(
        c.ask(Package::RequestProtocolVersion { version: 2 }),
        Package::ProtocolVersionReply { accepted: true }
    );
    let names = ["timestamp"].map(String::from).to_vec();
    let Package::SetupOutputsReply { .. } = c.ask(Package::SetupOutputs {
        frequency: 1e-300,
        names,
    }) else {
        panic!("an output setup reply");
    };
    assert_eq!(c.ask(Package::Start), Package::StartReply { accepted: true });
    // Streamed at 1 Hz, the slowest a controller does: the first package comes at once.
    assert!(matches!(c.receive(), Package::DataPackage { .. }));

    // A script client that never ends its line is dropped once it passes the line limit.
    let mut script = TcpStream::connect(robot.script).expect("script port");
    script.set_read_timeout(Some(Duration::from_secs(5))).expect("timeout");
    let chunk = vec![b'x'; 16 * 1024];
    let mut sent = 0u64;
    let cut = loop {
        if script.write_all(&chunk).is_err() {
            break true;
        }
        sent += chunk.len() as u64;
        if sent > 4 * shared_control::link::rtde::sim_robot::MAX_SCRIPT_LINE {
            let mut buf = [0u8; 1];
            break matches!(script.read(&mut buf), Ok(0) | Err(_));
        }
    };
    assert!(cut, "the endless line was not cut off");
    // And the controller still takes commands.
    let mut fresh = TcpStream::connect(robot.script).expect("script port");
    let q0 = robot.q();
    fresh
        .write_all(b"speedj([0.2, 0, 0, 0, 0, 0], 1.0, 0.3)\n")
        .expect("send");
    std::thread::sleep(Duration::from_millis(500));
    assert!(robot.q()[0] - q0[0] > 0.02);
}
