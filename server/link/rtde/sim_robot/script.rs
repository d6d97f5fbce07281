//! The script port (30003): `speedj`/`stopj` lines, and a program upload taken for ur_rtde's
//! control script.

use std::io::{BufRead, BufReader, Read};
use std::net::TcpStream;
use std::sync::{Arc, Mutex};

use crate::robot::JointVector;
use crate::sync::lock;

use super::RUNTIME_PLAYING;
use super::controller::Controller;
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
pub(super) fn script_session(stream: TcpStream, controller: Arc<Mutex<Controller>>) {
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
