//! The websocket `/ws`. Server → client: every tick frame of the running session (JSON, see
//! the README's protocol section), session events, and errors about this client's own messages.
//! Client → server: the live target, heartbeats, e-stop and session commands, and claiming or
//! releasing control ([`super::authority`]). A message that cannot be understood, or that a
//! viewer may not send, gets an error reply naming what was wrong; the connection stays open.
//! Browsers may connect only from the console's own origin; live targets are rate-limited.

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::Extension;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{ConnectInfo, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use nalgebra::Point3;
use tokio::sync::broadcast::error::RecvError;

use super::Console;
use super::authority::{Access, AuthorityError};
use super::listener::ConnectionSlot;
use super::messages::{ClientMessage, SessionRequest};
use crate::live::wire::{Role, ServerMessage};
use crate::live::{HEARTBEAT_TIMEOUT, SessionCommand};

/// Largest client message accepted (bytes).
const MAX_MESSAGE_BYTES: usize = 16 * 1024;

/// Live targets accepted per second from one connection (an operator streams at 60 Hz); more
/// are dropped with one error reply per second.
pub const MAX_TARGETS_PER_S: f64 = 200.0;

/// The upgrade (its Host and Origin are checked by [`super::rest::same_site`] first). A
/// websocket keeps its connection's slot on the listener; websockets may hold all but
/// [`super::listener::RESERVED_FOR_REQUESTS`] of them.
pub async fn upgrade(
    State(console): State<Arc<Console>>,
    ConnectInfo(peer): ConnectInfo<SocketAddr>,
    slot: Option<Extension<ConnectionSlot>>,
    ws: WebSocketUpgrade,
) -> Response {
    let seat = match slot {
        Some(Extension(slot)) => match slot.websocket(console.limits.max_websockets()) {
            Some(seat) => Some(seat),
            None => {
                return (
                    StatusCode::SERVICE_UNAVAILABLE,
                    format!(
                        "{} websockets are open, the most this console takes; close a tab and retry",
                        console.limits.max_websockets()
                    ),
                )
                    .into_response();
            }
        },
        None => None,
    };
    ws.max_message_size(MAX_MESSAGE_BYTES)
        .on_upgrade(move |socket| async move {
            connection(console, socket, peer).await;
            drop(seat);
        })
}

/// One connection's standing: its lease, if it is the operator, and its target budget.
struct Client {
    peer: SocketAddr,
    /// What others see of this client when it drives: a name it gave (`claim`'s `name`) or
    /// `client N`, numbered from the server's start.
    name: String,
    lease: Option<String>,
    budget: f64,
    refilled: Instant,
    last_rate_error: Option<Instant>,
}

/// Longest name a client may give itself (characters).
const MAX_NAME_CHARS: usize = 40;

/// A name as others will read it: trimmed, 1 to [`MAX_NAME_CHARS`] characters, no control
/// characters.
fn readable_name(name: &str) -> Result<String, String> {
    let name = name.trim();
    if name.is_empty() || name.chars().count() > MAX_NAME_CHARS || name.chars().any(char::is_control) {
        return Err(format!(
            "a name must be 1 to {MAX_NAME_CHARS} printable characters, not {:?}",
            name.chars().take(MAX_NAME_CHARS + 1).collect::<String>()
        ));
    }
    Ok(name.to_owned())
}

impl Client {
    /// Who this client is to the others: its name and address.
    fn holder(&self) -> String {
        format!("{} at {}", self.name, self.peer.ip())
    }

    /// Spends one live-target message; false when over [`MAX_TARGETS_PER_S`].
    fn spend(&mut self, now: Instant) -> bool {
        let elapsed = now.saturating_duration_since(self.refilled).as_secs_f64();
        self.refilled = now;
        self.budget = (self.budget + elapsed * MAX_TARGETS_PER_S).min(MAX_TARGETS_PER_S);
        if self.budget >= 1.0 {
            self.budget -= 1.0;
            true
        } else {
            false
        }
    }
}

fn authority_message(console: &Console, lease: Option<&str>) -> Message {
    let status = console.authority().status(Instant::now());
    let message = ServerMessage::Authority {
        role: if lease.is_some() { Role::Operator } else { Role::Viewer },
        lease,
        token_required: status.token_required,
        operator: status.operator.as_deref(),
    };
    Message::text(message.to_text().as_ref())
}

fn error_message(message: &str) -> Message {
    Message::text(ServerMessage::Error { message }.to_text().as_ref())
}

async fn connection(console: Arc<Console>, mut socket: WebSocket, peer: SocketAddr) {
    let mut frames = console.station().subscribe();
    let mut client = Client {
        peer,
        name: format!("client {}", console.next_client_number()),
        lease: None,
        budget: MAX_TARGETS_PER_S,
        refilled: Instant::now(),
        last_rate_error: None,
    };
    if socket.send(authority_message(&console, None)).await.is_err() {
        return;
    }
    loop {
        tokio::select! {
            frame = frames.recv() => match frame {
                Ok(text) => {
                    if socket.send(Message::text(text.as_ref())).await.is_err() {
                        break;
                    }
                }
                // This client fell behind: it misses frames, the ticks do not wait for it.
                Err(RecvError::Lagged(_)) => continue,
                Err(RecvError::Closed) => break,
            },
            incoming = socket.recv() => match incoming {
                Some(Ok(Message::Text(text))) => {
                    let had_lease = client.lease.clone();
                    let reply = match handle(&console, &mut client, text.as_str()) {
                        Ok(Some(reply)) => Some(reply),
                        Ok(None) if client.lease != had_lease => Some(authority_message(&console, client.lease.as_deref())),
                        Ok(None) => None,
                        Err(message) => Some(error_message(&message)),
                    };
                    if let Some(reply) = reply
                        && socket.send(reply).await.is_err()
                    {
                        break;
                    }
                }
                Some(Ok(Message::Binary(_))) => {
                    if socket.send(error_message("binary messages are not understood; send JSON text")).await.is_err() {
                        break;
                    }
                }
                Some(Ok(_)) => {}
                Some(Err(_)) | None => break,
            },
        }
    }
    // A closed connection gives control up at once; its arms hold on the heartbeat timeout.
    if let Some(lease) = client.lease {
        console.authority().release(&lease);
    }
}

/// Makes sure `client` holds control: renews its lease, or, when none is required, takes the
/// free lease for it.
fn operate(console: &Console, client: &mut Client, now: Instant) -> Result<(), String> {
    let authority = console.authority();
    if let Some(lease) = &client.lease {
        match authority.renew(lease, now) {
            Ok(()) => return Ok(()),
            Err(e) => {
                client.lease = None;
                return Err(e.to_string());
            }
        }
    }
    if *authority.access() == Access::Open {
        client.lease = Some(
            authority
                .claim(None, &client.holder(), now)
                .map_err(|e| e.to_string())?,
        );
        return Ok(());
    }
    Err(AuthorityError::NotOperator.to_string())
}

/// Applies one client message; the reply, or the error text, goes back to the client.
fn handle(console: &Console, client: &mut Client, text: &str) -> Result<Option<Message>, String> {
    let message = ClientMessage::parse(text)?;
    let now = Instant::now();
    match message {
        ClientMessage::Target { p } => {
            if !client.spend(now) {
                // One complaint per second, not one per dropped message.
                if client
                    .last_rate_error
                    .is_some_and(|t| now.saturating_duration_since(t) < Duration::from_secs(1))
                {
                    return Ok(None);
                }
                client.last_rate_error = Some(now);
                return Err(format!(
                    "more than {MAX_TARGETS_PER_S} targets per second: the extra ones are ignored"
                ));
            }
            operate(console, client, now)?;
            console
                .station()
                .set_live_target(Point3::from(p), HEARTBEAT_TIMEOUT, now)?;
        }
        ClientMessage::Heartbeat {} => {
            operate(console, client, now)?;
            console.station().heartbeat(now, HEARTBEAT_TIMEOUT);
        }
        // Anyone watching may stop the arms; the acknowledgement goes to the sender at once.
        ClientMessage::Estop {} => {
            let ack = console.station().estop();
            return Ok(Some(Message::text(ServerMessage::Estop(&ack).to_text().as_ref())));
        }
        ClientMessage::Claim { token, name } => {
            if let Some(name) = name {
                client.name = readable_name(&name)?;
            }
            if let Some(lease) = &client.lease
                && console.authority().renew(lease, now).is_ok()
            {
                return Ok(None);
            }
            client.lease = Some(
                console
                    .authority()
                    .claim(token.as_deref(), &client.holder(), now)
                    .map_err(|e| e.to_string())?,
            );
        }
        ClientMessage::Release {} => {
            if let Some(lease) = client.lease.take() {
                console.authority().release(&lease);
            }
        }
        ClientMessage::MoveBox { name, center, done } => {
            // Drags share the targets' rate limit: both are streams of a pointer's motion.
            if !client.spend(now) && !done {
                return Ok(None);
            }
            operate(console, client, now)?;
            console.station().move_box(&name, Point3::from(center), done, now)?;
        }
        ClientMessage::Session(request) => {
            operate(console, client, now)?;
            let command = match request {
                SessionRequest::Play {} => SessionCommand::Play,
                SessionRequest::Pause {} => SessionCommand::Pause,
                SessionRequest::Stop {} => SessionCommand::Stop,
                SessionRequest::Seek { t } => SessionCommand::Seek { t },
                SessionRequest::Speed { speed } => SessionCommand::Speed { speed },
            };
            console
                .station()
                .with_session(0, |s| s.command(command))
                .map_err(|e| e.to_string())?;
        }
    }
    Ok(None)
}
