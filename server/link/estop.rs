//! The E-STOP latch, and the last check before a command leaves for an arm.
//!
//! An E-STOP must stop every arm at once and *stay* stopped: no order queued before it, no
//! reconnect, no scene change may move an arm again. So it is a latch that is tripped without
//! taking any lock (a slow robot or controller may hold one), and that every lane reads before
//! every command. A session remembers the latch's trip count when it was asked for
//! ([`EstopLatch::epoch`]); any trip after that stops it for good. The only reset is a new
//! session, which an operator starts explicitly, and which remembers the new count.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use super::{ArmState, LinkError, RobotLink};
use crate::robot::JointVector;

/// The console's one E-STOP: counts how often it was pressed.
#[derive(Debug, Clone, Default)]
pub struct EstopLatch {
    trips: Arc<AtomicU64>,
}

impl EstopLatch {
    /// Trips the latch: every [`EstopEpoch`] taken before this call is stopped from now on.
    /// Lock-free, so it is never held up by a lane, a robot or a session being replaced.
    pub fn trip(&self) {
        self.trips.fetch_add(1, Ordering::SeqCst);
    }

    /// The latch as it is now: a session started from this epoch runs until the next trip.
    pub fn epoch(&self) -> EstopEpoch {
        EstopEpoch {
            trips: self.trips.clone(),
            at: self.trips.load(Ordering::SeqCst),
        }
    }
}

/// The latch as a session saw it when it was asked for.
#[derive(Debug, Clone)]
pub struct EstopEpoch {
    trips: Arc<AtomicU64>,
    at: u64,
}

impl EstopEpoch {
    /// The E-STOP was pressed since this epoch was taken.
    pub fn tripped(&self) -> bool {
        self.trips.load(Ordering::SeqCst) != self.at
    }
}

/// Everything that forbids a lane to move its arm: the E-STOP since its session was asked for,
/// or its session having been retired (replaced, stopped for shutdown).
#[derive(Debug, Clone)]
pub struct Halt {
    estop: EstopEpoch,
    retired: Arc<AtomicBool>,
}

impl Halt {
    pub fn new(estop: EstopEpoch) -> Self {
        Self {
            estop,
            retired: Arc::new(AtomicBool::new(false)),
        }
    }

    /// The session is over: its lanes may only stop their arms.
    pub fn retire(&self) {
        self.retired.store(true, Ordering::SeqCst);
    }

    pub fn estopped(&self) -> bool {
        self.estop.tripped()
    }

    pub fn retired(&self) -> bool {
        self.retired.load(Ordering::SeqCst)
    }

    /// No motion may be commanded any more.
    pub fn is_set(&self) -> bool {
        self.estopped() || self.retired()
    }
}

/// A link whose every command is checked against a [`Halt`] at the last moment before it is
/// sent: once halted, a motion command becomes a stop, whatever the caller believed when it
/// computed it.
pub struct HaltedLink {
    inner: Box<dyn RobotLink>,
    halt: Halt,
}

impl HaltedLink {
    pub fn new(inner: Box<dyn RobotLink>, halt: Halt) -> Self {
        Self { inner, halt }
    }
}

impl RobotLink for HaltedLink {
    fn state(&self) -> ArmState {
        self.inner.state()
    }

    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        if self.halt.is_set() {
            self.inner.stop()?;
            return Ok(JointVector::zeros());
        }
        self.inner.command(qd)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        self.inner.tick()
    }

    fn paced_by_caller(&mut self) {
        self.inner.paced_by_caller();
    }

    fn stop(&mut self) -> Result<(), LinkError> {
        self.inner.stop()
    }

    fn report(&self) -> super::LinkReport {
        self.inner.report()
    }

    fn intervention(&self) -> Option<super::Intervention> {
        self.inner.intervention()
    }

    fn observe_scene(&mut self, now: &crate::scene::Scene) {
        self.inner.observe_scene(now);
    }
}
