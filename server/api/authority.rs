//! Who may drive: everyone connected is a viewer (watches every frame, changes nothing); one
//! client at a time is the operator, holding a lease it renews with its heartbeats. Driving
//! the arms (live targets, session commands) and changing the console (sessions, scene,
//! traces) need the lease, or, for a REST client when nobody holds it, the operator token.
//! The e-stop is open to every viewer: stopping is always safe, and anyone watching a real arm
//! must be able to stop it.
//!
//! With a token (`serve --token`, `SHARED_CONTROL_TOKEN`, or one generated for a real arm or a
//! non-loopback address) a client becomes operator only by presenting it; without one (the
//! simulator on loopback) the lease is free for the asking, but it is the same lease: two
//! browser tabs never drive at once.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use rand::Rng;
use serde::Serialize;

use crate::sync::lock;

/// A lease not renewed for this long lapses, and another client may take control.
pub const LEASE_TIMEOUT: Duration = Duration::from_secs(2);

/// Who may take control.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Access {
    /// Anyone may become operator (the simulator on loopback).
    #[default]
    Open,
    /// Only a client presenting this token.
    Token(String),
}

impl Access {
    /// A fresh random token (128 bits, hex).
    pub fn generated() -> Self {
        let bits: u128 = rand::rng().random();
        Self::Token(format!("{bits:032x}"))
    }

    pub fn token(&self) -> Option<&str> {
        match self {
            Self::Open => None,
            Self::Token(t) => Some(t),
        }
    }
}

/// Why a client may not do what it asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AuthorityError {
    #[error("the operator token is missing or wrong: viewers may watch, not drive")]
    BadToken,
    #[error(
        "{holder} is the operator; control frees up when they release it or {lapses_in_s:.1} s after their last heartbeat"
    )]
    Held { holder: String, lapses_in_s: f64 },
    #[error("this client is a viewer: take control first (send {{\"type\": \"claim\"}} with the operator token)")]
    NotOperator,
}

#[derive(Debug, Clone)]
struct Lease {
    id: String,
    holder: String,
    renewed: Instant,
}

impl Lease {
    /// The refusal another client gets while this lease is current.
    fn held(&self, now: Instant) -> AuthorityError {
        AuthorityError::Held {
            holder: self.holder.clone(),
            lapses_in_s: LEASE_TIMEOUT
                .saturating_sub(now.saturating_duration_since(self.renewed))
                .as_secs_f64(),
        }
    }
}

/// What clients are told about control.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct AuthorityStatus {
    pub token_required: bool,
    /// Who holds control now, if anyone.
    pub operator: Option<String>,
}

/// The console's one operator lease.
#[derive(Debug)]
pub struct Authority {
    access: Access,
    lease: Mutex<Option<Lease>>,
}

/// Constant-time comparison, so that the token cannot be guessed byte by byte from timing.
fn same(a: &str, b: &str) -> bool {
    a.len() == b.len() && a.bytes().zip(b.bytes()).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

impl Authority {
    pub fn new(access: Access) -> Self {
        Self {
            access,
            lease: Mutex::new(None),
        }
    }

    pub fn access(&self) -> &Access {
        &self.access
    }

    fn token_ok(&self, token: Option<&str>) -> bool {
        match &self.access {
            Access::Open => true,
            Access::Token(t) => token.is_some_and(|given| same(given, t)),
        }
    }

    /// The current lease, if it has not lapsed.
    fn current(lease: &mut Option<Lease>, now: Instant) -> Option<&mut Lease> {
        if lease
            .as_ref()
            .is_some_and(|l| now.saturating_duration_since(l.renewed) >= LEASE_TIMEOUT)
        {
            *lease = None;
        }
        lease.as_mut()
    }

    /// Takes control for `holder` (a description shown to others, e.g. its address); returns
    /// the lease id. Refused while another client's lease is current.
    pub fn claim(&self, token: Option<&str>, holder: &str, now: Instant) -> Result<String, AuthorityError> {
        if !self.token_ok(token) {
            return Err(AuthorityError::BadToken);
        }
        let mut lease = lock(&self.lease);
        if let Some(current) = Self::current(&mut lease, now) {
            return Err(current.held(now));
        }
        let bits: u128 = rand::rng().random();
        let id = format!("{bits:032x}");
        *lease = Some(Lease {
            id: id.clone(),
            holder: holder.to_owned(),
            renewed: now,
        });
        Ok(id)
    }

    /// Renews lease `id` (every operator message does); fails if it lapsed or was taken.
    pub fn renew(&self, id: &str, now: Instant) -> Result<(), AuthorityError> {
        let mut lease = lock(&self.lease);
        match Self::current(&mut lease, now) {
            Some(l) if same(&l.id, id) => {
                l.renewed = now;
                Ok(())
            }
            Some(l) => Err(l.held(now)),
            None => Err(AuthorityError::NotOperator),
        }
    }

    /// Gives lease `id` up (a closed connection, or the operator's choice).
    pub fn release(&self, id: &str) {
        let mut lease = lock(&self.lease);
        if lease.as_ref().is_some_and(|l| same(&l.id, id)) {
            *lease = None;
        }
    }

    /// May a REST request change the console? With its lease (header), yes; without one, only
    /// when nobody holds control and it carries the token (or none is required).
    pub fn check(&self, lease_id: Option<&str>, token: Option<&str>, now: Instant) -> Result<(), AuthorityError> {
        if let Some(id) = lease_id
            && self.renew(id, now).is_ok()
        {
            return Ok(());
        }
        if !self.token_ok(token) {
            return Err(AuthorityError::BadToken);
        }
        let mut lease = lock(&self.lease);
        match Self::current(&mut lease, now) {
            Some(l) => Err(l.held(now)),
            None => Ok(()),
        }
    }

    pub fn status(&self, now: Instant) -> AuthorityStatus {
        let mut lease = lock(&self.lease);
        AuthorityStatus {
            token_required: matches!(self.access, Access::Token(_)),
            operator: Self::current(&mut lease, now).map(|l| l.holder.clone()),
        }
    }
}
