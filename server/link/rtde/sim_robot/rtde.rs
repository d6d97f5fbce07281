//! The RTDE server (30004): the handshake, the recipes, and the output stream at the frequency
//! asked for.

use std::io::{ErrorKind, Read, Write};
use std::net::TcpStream;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::link::rtde::codec::{self, Direction, Package, Recipe, Value};
use crate::link::rtde::fields;
use crate::sync::lock;

use super::ControllerVersion;
use super::controller::Controller;
/// One RTDE client: answer each request with exactly one reply (ur_rtde reads one packet per
/// request), then stream the output recipe at its frequency and apply input packages.
pub(super) fn rtde_session(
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
            Err(e)
                if matches!(
                    e.kind(),
                    ErrorKind::WouldBlock | ErrorKind::TimedOut | ErrorKind::Interrupted
                ) => {}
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
