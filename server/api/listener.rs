//! The console's HTTP listener: accepts connections and serves them with hyper, within bounds a
//! hostile or careless client cannot push it past. Every connection must send its request head
//! within the header timeout (also the idle limit between keep-alive requests), and every
//! request must finish within the request timeout (so a body trickled in byte by byte is cut
//! off); at most `max_connections` are open at once.
//!
//! The E-STOP stays reachable when the listener is full: the page sends it over the websocket it
//! already holds, and a new client still gets in, because a connection arriving at the cap
//! evicts the oldest one that is not serving anything (half-open, or idle between requests), and
//! websockets may hold all but [`RESERVED_FOR_REQUESTS`] of the slots ([`super::seats`] gives
//! them out).

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use axum::Router;
use axum::extract::ConnectInfo;
use hyper::body::Incoming;
use hyper_util::rt::{TokioIo, TokioTimer};
use tokio::net::TcpListener;
use tokio::sync::oneshot;
use tower::ServiceExt;

use crate::sync::lock;

/// Slots that websockets may never take, so that plain requests (a page load, a REST E-STOP)
/// always find room.
pub const RESERVED_FOR_REQUESTS: usize = 16;

/// Open connections at most, by default: well inside the usual limit of 1 024 open files.
pub const DEFAULT_MAX_CONNECTIONS: u16 = 256;

/// The listener's bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ListenerLimits {
    /// Open connections at most, websockets included.
    pub max_connections: usize,
    /// A request head must arrive within this, and a kept-alive connection may idle this long.
    pub header_timeout: Duration,
    /// A request, its body included, must be served within this (downloads stream after it).
    pub request_timeout: Duration,
}

impl Default for ListenerLimits {
    fn default() -> Self {
        Self {
            max_connections: usize::from(DEFAULT_MAX_CONNECTIONS),
            header_timeout: Duration::from_secs(10),
            request_timeout: Duration::from_secs(30),
        }
    }
}

impl ListenerLimits {
    /// Websockets open at most.
    pub fn max_websockets(&self) -> usize {
        self.max_connections.saturating_sub(RESERVED_FOR_REQUESTS)
    }
}

struct Entry {
    opened: Instant,
    /// Requests in flight on the connection, and a websocket upgraded from it.
    busy: Arc<AtomicUsize>,
    evict: Option<oneshot::Sender<()>>,
}

/// The open connections.
#[derive(Default)]
pub struct Connections {
    entries: Mutex<BTreeMap<u64, Entry>>,
    next: AtomicU64,
}

/// A connection's place in [`Connections`]; the place is freed when the last holder (the
/// connection's task, or a websocket upgraded from it) lets it go.
pub struct Slot {
    id: u64,
    busy: Arc<AtomicUsize>,
    connections: Arc<Connections>,
}

impl Drop for Slot {
    fn drop(&mut self) {
        lock(&self.connections.entries).remove(&self.id);
    }
}

/// Marks a slot as serving something (a request, a websocket) for as long as it lives.
pub struct Busy(Arc<AtomicUsize>);

impl Busy {
    fn new(counter: &Arc<AtomicUsize>) -> Self {
        counter.fetch_add(1, Ordering::SeqCst);
        Self(counter.clone())
    }
}

impl Drop for Busy {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// The request's connection, as a request extension (see [`Slot::websocket`]).
#[derive(Clone)]
pub struct ConnectionSlot(pub Arc<Slot>);

/// A websocket's hold on its connection's slot: busy for as long as the websocket lives, so
/// that the listener never evicts it as idle (the websocket seats are [`super::seats`]'s).
pub struct WebsocketHold {
    _slot: Arc<Slot>,
    _busy: Busy,
}

impl ConnectionSlot {
    /// Holds this connection's slot for a websocket upgraded from it.
    pub fn websocket(&self) -> WebsocketHold {
        WebsocketHold {
            _slot: self.0.clone(),
            _busy: Busy::new(&self.0.busy),
        }
    }
}

impl Connections {
    /// A slot for a new connection, evicting the oldest idle one when `max` are open; `None`
    /// when every open connection is busy.
    fn admit(self: &Arc<Self>, max: usize) -> Option<(Arc<Slot>, oneshot::Receiver<()>)> {
        let mut entries = lock(&self.entries);
        if entries.len() >= max {
            let idle = entries
                .iter()
                .filter(|(_, e)| e.busy.load(Ordering::SeqCst) == 0)
                .min_by_key(|(_, e)| e.opened)
                .map(|(id, _)| *id)?;
            if let Some(mut victim) = entries.remove(&idle)
                && let Some(evict) = victim.evict.take()
            {
                let _ = evict.send(());
            }
        }
        let id = self.next.fetch_add(1, Ordering::SeqCst);
        let busy = Arc::new(AtomicUsize::new(0));
        let (evict, evicted) = oneshot::channel();
        entries.insert(
            id,
            Entry {
                opened: Instant::now(),
                busy: busy.clone(),
                evict: Some(evict),
            },
        );
        Some((
            Arc::new(Slot {
                id,
                busy,
                connections: self.clone(),
            }),
            evicted,
        ))
    }
}

/// Serves `app` on `listener` within `limits` until `shutdown` completes.
pub async fn serve(
    listener: TcpListener,
    app: Router,
    limits: ListenerLimits,
    connections: Arc<Connections>,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let mut shutdown = std::pin::pin!(shutdown);
    let mut http = hyper::server::conn::http1::Builder::new();
    http.timer(TokioTimer::new()).header_read_timeout(limits.header_timeout);
    loop {
        let accepted = tokio::select! {
            accepted = listener.accept() => accepted,
            () = &mut shutdown => return Ok(()),
        };
        let (stream, peer) = match accepted {
            Ok(accepted) => accepted,
            Err(e) => {
                // Out of file descriptors, or a connection reset before it was taken: wait a
                // moment instead of spinning, and go on.
                tracing::warn!("cannot accept a connection: {e}");
                tokio::time::sleep(Duration::from_millis(50)).await;
                continue;
            }
        };
        let Some((slot, evicted)) = connections.admit(limits.max_connections) else {
            // Every slot is serving: this one is closed at once (dropped) rather than queued.
            continue;
        };
        let _ = stream.set_nodelay(true);
        let app = app.clone();
        let http = http.clone();
        tokio::spawn(async move {
            let connection_slot = ConnectionSlot(slot.clone());
            let service = hyper::service::service_fn(move |mut request: hyper::Request<Incoming>| {
                request.extensions_mut().insert(ConnectInfo(peer));
                request.extensions_mut().insert(connection_slot.clone());
                let busy = Busy::new(&connection_slot.0.busy);
                let app = app.clone();
                async move {
                    let response = app.oneshot(request.map(axum::body::Body::new)).await;
                    drop(busy);
                    response
                }
            });
            let connection = http.serve_connection(TokioIo::new(stream), service).with_upgrades();
            tokio::select! {
                _ = connection => {}
                _ = evicted => {}
            }
            drop(slot);
        });
    }
}
