//! The dashboard server (29999): the commands ur_rtde's dashboard client sends.

use std::io::{BufRead, BufReader, Write};
use std::net::TcpStream;
use std::sync::{Arc, Mutex};

use crate::sync::lock;

use super::controller::Controller;
use super::{ControllerVersion, RUNTIME_PLAYING, RUNTIME_STOPPED};
/// The dashboard: one reply line per request line.
pub(super) fn dashboard_session(stream: TcpStream, controller: Arc<Mutex<Controller>>, version: ControllerVersion) {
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
