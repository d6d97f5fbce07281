//! The console's websocket seats: who holds one, and who gives one up when they are full. A
//! websocket is how a page gets the ticks, drives and sends its E-STOP, so no client may keep the
//! operator out by holding seats: when every seat is taken, or one address holds its share, the
//! longest-connected viewer (a socket without control) gives its seat up to the newcomer, and is
//! told why. The operator's socket is never the one to go. A socket is refused only when no
//! viewer is left to evict, which one operator among hundreds of seats cannot cause.

use std::collections::BTreeMap;
use std::net::IpAddr;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use tokio::sync::oneshot;

use crate::sync::lock;

/// One address may hold at most this share of the seats (a lab's machines, a NAT, one client
/// opening many tabs): a quarter.
const ADDRESS_SHARE: usize = 4;

struct Held {
    address: IpAddr,
    opened: Instant,
    operator: Arc<AtomicBool>,
    /// Told why, when the seat is given up to a newcomer.
    evict: Option<oneshot::Sender<String>>,
}

/// The seats, at most `max` of them.
pub struct Seats {
    max: usize,
    per_address: usize,
    held: Mutex<BTreeMap<u64, Held>>,
    next: AtomicU64,
}

/// A websocket's seat, given back when dropped.
pub struct Seat {
    id: u64,
    seats: Arc<Seats>,
    operator: Arc<AtomicBool>,
    /// Resolves, with the reason, when the seat was given up to a newcomer.
    pub evicted: oneshot::Receiver<String>,
}

impl Drop for Seat {
    fn drop(&mut self) {
        lock(&self.seats.held).remove(&self.id);
    }
}

impl Seat {
    /// Whether this socket holds control (a lease): an operator's seat is never given up.
    pub fn set_operator(&self, operator: bool) {
        self.operator.store(operator, Ordering::SeqCst);
    }
}

/// No seat: every one is held by a socket that may not be evicted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("all {max} websocket seats of this console are held by operators; retry later")]
pub struct NoSeat {
    pub max: usize,
}

impl Seats {
    /// `max` seats, a quarter of them (at least one) for any one address.
    pub fn new(max: usize) -> Arc<Self> {
        Arc::new(Self {
            max,
            per_address: (max / ADDRESS_SHARE).max(1),
            held: Mutex::new(BTreeMap::new()),
            next: AtomicU64::new(0),
        })
    }

    /// Seats held now.
    pub fn held(&self) -> usize {
        lock(&self.held).len()
    }

    /// A seat for a socket from `address`, evicting the longest-connected viewer of that address
    /// when it holds its share, or of all when every seat is held.
    pub fn take(self: &Arc<Self>, address: IpAddr, now: Instant) -> Result<Seat, NoSeat> {
        let mut held = lock(&self.held);
        let from_address = held.values().filter(|h| h.address == address).count();
        if from_address >= self.per_address {
            let reason = format!(
                "{address} holds {from_address} of this console's websockets, the most one address may: the longest-connected viewer gave its seat up to a new one"
            );
            evict_oldest_viewer(&mut held, Some(address), reason).ok_or(NoSeat { max: self.max })?;
        }
        if held.len() >= self.max {
            let reason = format!(
                "all {} websocket seats of this console are held: the longest-connected viewer gave its seat up to a new one",
                self.max
            );
            evict_oldest_viewer(&mut held, None, reason).ok_or(NoSeat { max: self.max })?;
        }
        let id = self.next.fetch_add(1, Ordering::SeqCst);
        let operator = Arc::new(AtomicBool::new(false));
        let (evict, evicted) = oneshot::channel();
        held.insert(
            id,
            Held {
                address,
                opened: now,
                operator: operator.clone(),
                evict: Some(evict),
            },
        );
        Ok(Seat {
            id,
            seats: self.clone(),
            operator,
            evicted,
        })
    }
}

/// Evicts the longest-connected socket without control (of `address`, if given); `None` when
/// there is none.
fn evict_oldest_viewer(held: &mut BTreeMap<u64, Held>, address: Option<IpAddr>, reason: String) -> Option<()> {
    let oldest = held
        .iter()
        .filter(|(_, h)| !h.operator.load(Ordering::SeqCst) && address.is_none_or(|a| a == h.address))
        .min_by_key(|(id, h)| (h.opened, **id))
        .map(|(id, _)| *id)?;
    if let Some(mut victim) = held.remove(&oldest)
        && let Some(evict) = victim.evict.take()
    {
        let _ = evict.send(reason);
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::net::Ipv4Addr;

    fn ip(last: u8) -> IpAddr {
        IpAddr::V4(Ipv4Addr::new(10, 0, 0, last))
    }

    #[test]
    fn a_full_console_evicts_its_longest_connected_viewer_never_the_operator() {
        let seats = Seats::new(8);
        let now = Instant::now();
        let mut kept: Vec<Seat> = (1..=8).map(|i| seats.take(ip(i), now).expect("free seat")).collect();
        kept[0].set_operator(true);
        let newcomer = seats.take(ip(20), now).expect("a viewer makes room");
        assert_eq!(seats.held(), 8);
        // The operator (the oldest) stays; the next oldest went, and was told why.
        assert!(kept[0].evicted.try_recv().is_err(), "the operator keeps its seat");
        let reason = kept[1].evicted.try_recv().expect("the oldest viewer was evicted");
        assert!(reason.contains("all 8 websocket seats"), "{reason}");
        drop(newcomer);
        assert_eq!(seats.held(), 7);
    }

    #[test]
    fn one_address_holds_at_most_its_share_and_evicts_its_own() {
        let seats = Seats::new(8);
        let now = Instant::now();
        let mut other = seats.take(ip(1), now).expect("seat");
        let mut flood: Vec<Seat> = (0..2).map(|_| seats.take(ip(9), now).expect("seat")).collect();
        // The third from 10.0.0.9 evicts 10.0.0.9's oldest, not 10.0.0.1.
        flood.push(seats.take(ip(9), now).expect("seat"));
        assert!(other.evicted.try_recv().is_err());
        let reason = flood[0].evicted.try_recv().expect("its own oldest went");
        assert!(reason.contains("10.0.0.9 holds 2"), "{reason}");
    }

    #[test]
    fn seats_held_only_by_operators_refuse_with_the_reason() {
        let seats = Seats::new(1);
        let operator = seats.take(ip(1), Instant::now()).expect("seat");
        operator.set_operator(true);
        let refused = seats
            .take(ip(2), Instant::now())
            .map(|_| ())
            .expect_err("no viewer to evict");
        assert_eq!(refused, NoSeat { max: 1 });
    }
}
