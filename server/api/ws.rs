//! The websocket `/ws`. Server → client: every tick frame of the running session (JSON, see
//! the README's protocol section), session events, and errors about this client's own messages.
//! Client → server: the live target, heartbeats, e-stop and session commands, and claiming or
//! releasing control ([`super::authority`]). A message that cannot be understood, or that a
//! viewer may not send, gets an error reply naming what was wrong; the connection stays open.
//! Browsers may connect only from the console's own origin; every message kind is rate-limited
//! but the E-STOP, whose repeats are acknowledged without being broadcast again.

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
use super::clock::{ClockOffset, now_ms};
use super::listener::ConnectionSlot;
use super::messages::{ClientMessage, SessionRequest};
use super::seats::Seat;
use crate::live::wire::{Role, ServerMessage};
use crate::live::{HEARTBEAT_TIMEOUT, SessionCommand};

/// Largest client message accepted (bytes).
const MAX_MESSAGE_BYTES: usize = 16 * 1024;

/// Messages accepted per second from one connection, of every kind but the E-STOP (an operator
/// streams targets at 60 Hz, or one per animation frame); more are dropped, with one error reply
/// per second.
pub const MAX_MESSAGES_PER_S: f64 = 200.0;

/// Changes that rebuild the controllers or restart the loop accepted per second from one
/// connection: a dragged box let go (`done`), a session command. Each costs the running session
/// a moment and every client an event.
pub const MAX_CHANGES_PER_S: f64 = 5.0;

/// Pings go out this often, so that a client that is gone (a half-open socket, a suspended
/// laptop) is noticed.
const PING_EVERY: Duration = Duration::from_secs(10);

/// A client that sends nothing for this long, not even the pong a browser sends on its own, is
/// gone: its seat is freed.
const SILENCE_LIMIT: Duration = Duration::from_secs(30);

/// A frame the client does not take within this (it stopped reading) ends the connection.
const SEND_TIMEOUT: Duration = Duration::from_secs(5);

/// The upgrade (its Host and Origin are checked by [`super::rest::same_site`] first). A
/// websocket keeps its connection's slot on the listener, and takes a seat
/// ([`super::seats`]): when they are full the longest-connected viewer gives its seat up.
pub async fn upgrade(
    State(console): State<Arc<Console>>,
    ConnectInfo(peer): ConnectInfo<SocketAddr>,
    slot: Option<Extension<ConnectionSlot>>,
    ws: WebSocketUpgrade,
) -> Response {
    let seat = match console.seats().take(peer.ip(), Instant::now()) {
        Ok(seat) => seat,
        Err(refused) => return (StatusCode::SERVICE_UNAVAILABLE, refused.to_string()).into_response(),
    };
    let hold = slot.map(|Extension(slot)| slot.websocket());
    ws.max_message_size(MAX_MESSAGE_BYTES)
        .on_upgrade(move |socket| async move {
            connection(console, socket, peer, seat).await;
            drop(hold);
        })
}

/// A token bucket: `rate` a second, at most `rate` saved up.
struct RateLimit {
    rate: f64,
    budget: f64,
    refilled: Instant,
}

impl RateLimit {
    fn new(rate: f64, now: Instant) -> Self {
        Self {
            rate,
            budget: rate,
            refilled: now,
        }
    }

    /// Spends one; false when the bucket is empty.
    fn spend(&mut self, now: Instant) -> bool {
        let elapsed = now.saturating_duration_since(self.refilled).as_secs_f64();
        self.refilled = now;
        self.budget = (self.budget + elapsed * self.rate).min(self.rate);
        if self.budget >= 1.0 {
            self.budget -= 1.0;
            true
        } else {
            false
        }
    }
}

/// One connection's standing: its lease, if it is the operator, and its message budgets.
struct Client {
    peer: SocketAddr,
    /// What others see of this client when it drives: a name it gave (`claim`'s `name`) or
    /// `client N`, numbered from the server's start.
    name: String,
    lease: Option<String>,
    /// Every message but the E-STOP ([`MAX_MESSAGES_PER_S`]).
    messages: RateLimit,
    /// Drags let go and session commands ([`MAX_CHANGES_PER_S`]).
    changes: RateLimit,
    last_rate_error: Option<Instant>,
    /// The acknowledgement of this client's last E-STOP, and when: a repeat within
    /// [`ESTOP_REPEAT`] trips the latch again and gets the same acknowledgement.
    last_estop: Option<(Instant, Arc<str>)>,
    /// Its clock against the server's ([`super::clock`]), once it has answered a clock message.
    clock: Option<ClockOffset>,
    /// Oldest a stamped target may arrive (ms; `[targets] max_age_ms`).
    max_age_ms: f64,
}

/// An E-STOP from a client within this of its last one is a repeat (a held key, a flood).
const ESTOP_REPEAT: Duration = Duration::from_millis(250);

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

    /// Whether a message over its budget gets an error reply: one a second, not one per
    /// dropped message.
    fn complain(&mut self, now: Instant) -> bool {
        if self
            .last_rate_error
            .is_some_and(|t| now.saturating_duration_since(t) < Duration::from_secs(1))
        {
            return false;
        }
        self.last_rate_error = Some(now);
        true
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

/// The server's time, for the client to answer with its own ([`super::clock`]).
fn clock_message() -> Message {
    Message::text(ServerMessage::Clock { server_ms: now_ms() }.to_text().as_ref())
}

fn error_message(message: &str) -> Message {
    Message::text(ServerMessage::Error { message }.to_text().as_ref())
}

/// Sends `message` unless the client takes longer than [`SEND_TIMEOUT`]; false when the
/// connection is to end.
async fn send(socket: &mut WebSocket, message: Message) -> bool {
    matches!(
        tokio::time::timeout(SEND_TIMEOUT, socket.send(message)).await,
        Ok(Ok(()))
    )
}

/// Closes the socket with `reason` (cut to what a close frame holds).
async fn close(socket: &mut WebSocket, code: u16, reason: &str) {
    let mut end = reason.len().min(120);
    while !reason.is_char_boundary(end) {
        end -= 1;
    }
    let frame = axum::extract::ws::CloseFrame {
        code,
        reason: reason[..end].into(),
    };
    let _ = tokio::time::timeout(SEND_TIMEOUT, socket.send(Message::Close(Some(frame)))).await;
}

/// Close codes (RFC 6455 §7.4.1): the server is going away from this client (its seat went to
/// a newcomer), and the client went silent.
const CLOSE_EVICTED: u16 = 1013;
const CLOSE_SILENT: u16 = 1001;

async fn connection(console: Arc<Console>, mut socket: WebSocket, peer: SocketAddr, mut seat: Seat) {
    let mut frames = console.station().subscribe();
    let now = Instant::now();
    let mut client = Client {
        peer,
        name: format!("client {}", console.next_client_number()),
        lease: None,
        messages: RateLimit::new(MAX_MESSAGES_PER_S, now),
        changes: RateLimit::new(MAX_CHANGES_PER_S, now),
        last_rate_error: None,
        last_estop: None,
        clock: None,
        max_age_ms: console.station().setup().params.targets.max_age_ms,
    };
    if !send(&mut socket, authority_message(&console, None)).await || !send(&mut socket, clock_message()).await {
        return;
    }
    let mut pings = tokio::time::interval(PING_EVERY);
    pings.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut heard = Instant::now();
    loop {
        tokio::select! {
            reason = &mut seat.evicted => {
                let reason = reason.unwrap_or_else(|_| "the console took this seat back".to_owned());
                tracing::info!("websocket of {peer} evicted: {reason}");
                // Also an error message: a page shows it (a close frame's reason may not reach it).
                let _ = send(&mut socket, error_message(&reason)).await;
                close(&mut socket, CLOSE_EVICTED, &reason).await;
                break;
            }
            _ = pings.tick() => {
                if heard.elapsed() > SILENCE_LIMIT {
                    close(&mut socket, CLOSE_SILENT, "nothing heard for 30 s (not even a pong)").await;
                    break;
                }
                if !send(&mut socket, Message::Ping(Default::default())).await || !send(&mut socket, clock_message()).await {
                    break;
                }
            }
            frame = frames.recv() => match frame {
                Ok(text) => {
                    if !send(&mut socket, Message::text(text.as_ref())).await {
                        break;
                    }
                }
                // This client fell behind: it misses frames, the ticks do not wait for it.
                Err(RecvError::Lagged(_)) => continue,
                Err(RecvError::Closed) => break,
            },
            incoming = socket.recv() => {
                heard = Instant::now();
                match incoming {
                    Some(Ok(Message::Text(text))) => {
                        let had_lease = client.lease.clone();
                        let reply = match handle(&console, &mut client, text.as_str()) {
                            Ok(Some(reply)) => Some(reply),
                            Ok(None) if client.lease != had_lease => Some(authority_message(&console, client.lease.as_deref())),
                            Ok(None) => None,
                            Err(message) => Some(error_message(&message)),
                        };
                        // The operator's seat is never given up to a newcomer.
                        seat.set_operator(client.lease.is_some());
                        if let Some(reply) = reply
                            && !send(&mut socket, reply).await
                        {
                            break;
                        }
                    }
                    Some(Ok(Message::Binary(_))) => {
                        if !send(&mut socket, error_message("binary messages are not understood; send JSON text")).await {
                            break;
                        }
                    }
                    Some(Ok(_)) => {}
                    Some(Err(_)) | None => break,
                }
            }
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
    // The E-STOP is never dropped; everything else spends the client's budget, and what changes
    // the scene or the session its budget of changes too.
    let change = matches!(
        message,
        ClientMessage::MoveBox { done: true, .. } | ClientMessage::Session(_)
    );
    if !matches!(message, ClientMessage::Estop {}) && !client.messages.spend(now) {
        return if client.complain(now) {
            Err(format!(
                "more than {MAX_MESSAGES_PER_S} messages per second: the extra ones are ignored"
            ))
        } else {
            Ok(None)
        };
    }
    if change && !client.changes.spend(now) {
        return if client.complain(now) {
            Err(format!(
                "more than {MAX_CHANGES_PER_S} scene or session changes per second: the extra ones are ignored"
            ))
        } else {
            Ok(None)
        };
    }
    match message {
        ClientMessage::Target { p, sent_ms, input_ms } => {
            let mut stamped_age_ms = None;
            if let Some(sent_ms) = sent_ms {
                if !sent_ms.is_finite() {
                    return Err("a target's sent_ms must be a finite time in ms since the Unix epoch".to_owned());
                }
                let lead_ms = input_lead_ms(input_ms, sent_ms)?;
                // Aged on the server's clock once the offset is known; before the client has
                // answered a clock message its stamps cannot be judged.
                let age_ms = client.clock.map(|clock| clock.age_ms(sent_ms, now_ms()));
                if let Some(age_ms) = age_ms.filter(|age| *age > client.max_age_ms) {
                    return if client.complain(now) {
                        Err(format!(
                            "a target arrived {age_ms:.0} ms after it was sent, later than [targets] max_age_ms = {:.0}: not applied (the network or the page is lagging; the arm stays on the last fresh one)",
                            client.max_age_ms
                        ))
                    } else {
                        Ok(None)
                    };
                }
                stamped_age_ms = age_ms.map(|age| age.max(0.0) + lead_ms);
            } else if input_ms.is_some() {
                return Err("a target's input_ms needs its sent_ms (when the page sent it)".to_owned());
            }
            operate(console, client, now)?;
            console
                .station()
                .set_live_target(Point3::from(p), stamped_age_ms, HEARTBEAT_TIMEOUT, now)?;
        }
        ClientMessage::Clock { server_ms, client_ms } => {
            client.clock = ClockOffset::with_sample(client.clock, server_ms, client_ms, now_ms());
        }
        ClientMessage::Heartbeat {} => {
            operate(console, client, now)?;
            console.station().heartbeat(now, HEARTBEAT_TIMEOUT);
        }
        // Anyone watching may stop the arms; the acknowledgement goes to the sender at once.
        // A repeat trips the latch again and is answered as the first was.
        ClientMessage::Estop {} => {
            if let Some((at, ack)) = &client.last_estop
                && now.saturating_duration_since(*at) < ESTOP_REPEAT
            {
                console.station().estop_again();
                return Ok(Some(Message::text(ack.as_ref())));
            }
            let ack = ServerMessage::Estop(&console.station().estop()).to_text();
            client.last_estop = Some((now, ack.clone()));
            return Ok(Some(Message::text(ack.as_ref())));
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

/// The longest a target's input may come before the page sends it (ms): a hand model on a slow
/// CPU takes a few hundred; more is a stamp from another clock.
const MAX_INPUT_LEAD_MS: f64 = 10_000.0;

/// How long before it was sent (ms) a target's input happened: 0 unless the page said
/// (`input_ms`); an input stamped after the target was sent, or long before, is refused.
fn input_lead_ms(input_ms: Option<f64>, sent_ms: f64) -> Result<f64, String> {
    let Some(input_ms) = input_ms else { return Ok(0.0) };
    if !input_ms.is_finite() {
        return Err("a target's input_ms must be a finite time in ms since the Unix epoch".to_owned());
    }
    let lead_ms = sent_ms - input_ms;
    if !(0.0..=MAX_INPUT_LEAD_MS).contains(&lead_ms) {
        return Err(format!(
            "a target's input_ms must be a time up to {MAX_INPUT_LEAD_MS:.0} ms before its sent_ms, not {lead_ms:.0} ms before"
        ));
    }
    Ok(lead_ms)
}
