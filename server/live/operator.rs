//! What the operator of a live session has given it: the latest target (with when it arrived
//! and how old its input was), the heartbeat that keeps the arms moving, and the boxes dragged
//! in the running session. The websocket and ROS 2 handlers write it; the metronome and the
//! lanes read it every tick.

use std::time::{Duration, Instant};

use nalgebra::Point3;

/// The operator of live sessions: the latest target and heartbeat.
#[derive(Debug, Clone)]
pub struct Operator {
    pub target: Point3<f64>,
    /// When the server received `target` (for the latency stamps of the ticks that use it).
    pub target_at: Option<Instant>,
    /// How long the page took from the input that made `target` to the server (ms, on the
    /// server's clock by the connection's offset); `None` when it was not stamped.
    pub target_age_ms: Option<f64>,
    /// The operator counts as present until then: the last heartbeat plus its source's timeout
    /// ([`super::HEARTBEAT_TIMEOUT`] for the console's clients, 0.1 s for a ROS 2 topic).
    pub alive_until: Option<Instant>,
    /// Boxes the operator has dragged in the running session (issue 20).
    pub placed: BoxPlacements,
}

/// Where the operator has put boxes, by index into the scene's boxes: every lane moves its
/// box there at its next tick (the generation tells a lane what is new).
#[derive(Debug, Clone, Default)]
pub struct BoxPlacements {
    pub generation: u64,
    /// Per box: the latest centre, the drag's velocity, and when it was placed.
    pub boxes: Vec<Option<Placement>>,
}

/// One box put somewhere by the operator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub center: Point3<f64>,
    pub velocity: nalgebra::Vector3<f64>,
    pub at: Instant,
    /// The generation it was placed in.
    pub generation: u64,
}

impl BoxPlacements {
    /// Box `index` is now at `center` (checked by the caller); its velocity is the drag's since
    /// the last placement (at most [`crate::scene::MAX_BOX_SPEED_M_S`]; zero when the last one
    /// is older than [`crate::episode::DRAG_VELOCITY_HOLD_S`]).
    pub fn place(&mut self, index: usize, center: Point3<f64>, now: Instant) {
        if self.boxes.len() <= index {
            self.boxes.resize(index + 1, None);
        }
        let velocity = match self.boxes[index] {
            Some(last) => {
                let dt = now.saturating_duration_since(last.at).as_secs_f64();
                if dt > 1e-3 && dt < crate::episode::DRAG_VELOCITY_HOLD_S {
                    let v = (center - last.center) / dt;
                    v * (crate::scene::MAX_BOX_SPEED_M_S / v.norm().max(crate::scene::MAX_BOX_SPEED_M_S))
                } else {
                    nalgebra::Vector3::zeros()
                }
            }
            None => nalgebra::Vector3::zeros(),
        };
        self.generation += 1;
        self.boxes[index] = Some(Placement {
            center,
            velocity,
            at: now,
            generation: self.generation,
        });
    }
}

impl Operator {
    pub fn active(&self, now: Instant) -> bool {
        self.alive_until.is_some_and(|until| now < until)
    }

    /// A heartbeat at `now` from a source whose silence for `timeout` means the operator is lost.
    pub fn heartbeat(&mut self, now: Instant, timeout: Duration) {
        self.alive_until = Some(now + timeout);
    }
}
