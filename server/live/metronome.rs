//! The metronome: the session's clock thread. Every tick (`[live] rate_hz`, 500 Hz by default)
//! it decides the tick's reference p_d (the trace's, or the operator's target, bounded by
//! [`TargetParams`]) and hands it to every lane; one tick later it publishes what the lanes
//! reached: to viewers as one JSON frame on the broadcast channel at most
//! [`super::MAX_VIEWER_RATE_HZ`] times a second (the latest state, never a backlog), and to the
//! recording every τs (the grid the figures are scored on). Nothing a client does can delay a
//! tick: frames are fire-and-forget, and a lane that is still busy simply misses the tick.

use std::sync::mpsc::{self, TrySendError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use nalgebra::Point3;
use tokio::sync::broadcast;

use super::lane::{Lane, LaneFrame, TickOrder};
use super::playback::{Playback, SessionState};
use super::wire::{ServerMessage, SessionEvent, TickFrame};
use super::{Operator, StatusSeed};
use crate::episode::ScoringGrid;
use crate::link::Halt;
use crate::record::LaneSample;
use crate::record::events::{LaneMoment, SessionMoment};
use crate::record::sink::{SessionRecorder, SessionTick};
use crate::reference::Trace;
use crate::reference::guard::{TargetParams, step_towards};
use crate::sync::lock;
use crate::timing::MicrosHistogram;

pub(super) struct Metronome {
    pub(super) lanes: Vec<Lane>,
    /// Bounds on the reference, and the table they keep live targets above.
    pub(super) targets: TargetParams,
    pub(super) table_height: Option<f64>,
    /// The reference of the last tick, and the trace time it was for.
    pub(super) reference: Option<(f64, Point3<f64>)>,
    pub(super) playback: Arc<Mutex<Playback>>,
    pub(super) halt: Halt,
    pub(super) trace: Option<Arc<Trace>>,
    pub(super) operator: Arc<Mutex<Operator>>,
    pub(super) frames: broadcast::Sender<Arc<str>>,
    pub(super) ticks: super::TickWatch,
    pub(super) started: Instant,
    pub(super) period: f64,
    /// The τs grid the recording samples.
    pub(super) scoring: ScoringGrid,
    /// Viewers get every this many ticks.
    pub(super) publish_every: u64,
    /// |interval between consecutive ticks − the period| (µs), since it was last taken.
    pub(super) jitter: Arc<Mutex<MicrosHistogram>>,
    pub(super) status: StatusSeed,
    pub(super) recorder: Option<SessionRecorder>,
    /// Controller steps of each lane at the last recorded tick: a lane is recorded when it stepped.
    pub(super) recorded_steps: Vec<usize>,
    /// Dropped when the recording is finished.
    pub(super) recorded: mpsc::Sender<()>,
}

impl Metronome {
    /// Where the tools stand before the first tick: the first lane's, once every lane that has
    /// not failed is connected to its arm and has reported its state; `None` until then.
    fn tool_start(&self) -> Option<Point3<f64>> {
        let mut start = None;
        for lane in &self.lanes {
            let frame = lock(&lane.frame);
            match (frame.connected, frame.error.is_some()) {
                (true, _) => start = start.or(Some(frame.reached.p_e)),
                (false, true) => {}
                (false, false) => return None,
            }
        }
        start
    }

    /// Whether every lane that works (connected, not failed) has carried out the order of tick `k`.
    fn lanes_at(&self, k: u64) -> bool {
        self.lanes.iter().all(|lane| {
            let frame = lock(&lane.frame);
            !frame.connected || frame.error.is_some() || frame.tick.is_some_and(|t| t >= k)
        })
    }

    /// The first lane's tool as it last reported it.
    fn lane_tool(&self) -> Point3<f64> {
        self.lanes
            .first()
            .map_or_else(Point3::origin, |lane| lock(&lane.frame).reached.p_e)
    }

    /// What the recording gets of this tick: every lane that stepped since the last tick, and
    /// the reference it was scored against (the tick's `p_d` when none stepped).
    fn stepped(&mut self, p_d: Point3<f64>, lanes: &[LaneFrame]) -> (Point3<f64>, Vec<Option<LaneSample>>) {
        let mut reference = p_d;
        let samples = lanes
            .iter()
            .zip(&mut self.recorded_steps)
            .map(|(frame, steps)| {
                let stepped = frame.figures.steps > *steps;
                *steps = frame.figures.steps;
                stepped.then(|| {
                    reference = frame.reached.p_d;
                    LaneSample {
                        reached: frame.reached,
                        returns: frame.figures.returns,
                    }
                })
            })
            .collect();
        (reference, samples)
    }

    /// Tells viewers once that the trace has played to its end (again after a replay).
    fn announce_finish(&self, state: SessionState, announced: &mut bool) {
        if state == SessionState::Finished && !*announced {
            *announced = true;
            let event = ServerMessage::Session {
                event: SessionEvent::Finished,
                session: &self.session_status(),
            };
            let _ = self.frames.send(event.to_text());
        } else if state != SessionState::Finished {
            *announced = false;
        }
    }

    /// The session's status as viewers and the recording get it: built only on the ticks they
    /// get (at 500 Hz most ticks go to neither).
    fn session_status(&self) -> super::SessionStatus {
        self.status.status(&lock(&self.playback), &self.halt)
    }

    pub(super) fn run(mut self) {
        crate::realtime::raise_current_thread();
        let period = Duration::from_secs_f64(self.period);
        let mut deadline = Instant::now();
        let mut finished_announced = false;
        let mut publish_due: Option<u64> = None;
        let mut last_wake: Option<Instant> = None;
        for k in 0u64.. {
            if self.halt.retired() {
                break;
            }
            let now = Instant::now();
            let (operator_target, operator_target_at, operator_target_age, operator_active) = {
                let operator = lock(&self.operator);
                (
                    operator.target,
                    operator.target_at,
                    operator.target_age_ms,
                    operator.active(now),
                )
            };
            // This tick's reference, and whether the arms are held.
            let waiting;
            let (order, state) = {
                let mut p = lock(&self.playback);
                if self.halt.estopped() {
                    p.state = SessionState::Stopped;
                } else if !self.lanes.is_empty() && self.lanes.iter().all(|lane| lock(&lane.frame).error.is_some()) {
                    // A session whose every lane is dead (a real arm lost) says so, rather than
                    // playing on with nothing behind it.
                    p.state = SessionState::Failed;
                }
                let max_step = self.targets.max_step(self.period);
                // The reference starts where the tools stand (a real arm may stand anywhere),
                // once every lane knows; until then the arms are held.
                let start = match self.reference {
                    Some(_) => None,
                    None => self.tool_start(),
                };
                waiting = self.reference.is_none() && start.is_none();
                let order = match (&self.trace, self.reference.or(start.map(|tool| (f64::NAN, tool)))) {
                    (_, None) => {
                        let p_d = self.lane_tool();
                        p.approaching = self.trace.is_some();
                        TickOrder {
                            p_d,
                            p_d_next: Some(p_d),
                            hold: true,
                            issued: now,
                            k,
                            target_at: None,
                            target_age_ms: None,
                        }
                    }
                    (None, Some((_, last))) => {
                        // Whoever sent it, the target is moved into the workspace and reached at
                        // no more than the speed limit.
                        let p_d = self
                            .targets
                            .live_reference(&last, &operator_target, self.table_height, self.period);
                        self.reference = Some((p.ref_t, p_d));
                        TickOrder {
                            p_d,
                            p_d_next: None,
                            hold: !operator_active || p.state != SessionState::Playing,
                            issued: now,
                            k,
                            target_at: operator_target_at,
                            target_age_ms: operator_target_age,
                        }
                    }
                    (Some(trace), Some((t, last))) => {
                        let playing = p.state == SessionState::Playing;
                        let wanted = trace.position_at(p.ref_t);
                        // What the last tick promised for this time; after the start or a seek,
                        // a step of the sweep to the trace's point.
                        let p_d = if t == p.ref_t {
                            last
                        } else {
                            step_towards(&last, &wanted, max_step)
                        };
                        // Until the reference is on the trace it moves there at the speed limit
                        // ("moving to the start"), and the trace's time waits for it.
                        if p.approaching {
                            p.approaching = (p_d - wanted).norm() > 1e-9;
                        }
                        let step = if playing && !p.approaching {
                            p.speed * self.period
                        } else {
                            0.0
                        };
                        let p_d_next = if playing {
                            step_towards(&p_d, &trace.position_at(p.ref_t + step), max_step)
                        } else {
                            p_d
                        };
                        self.reference = Some((p.ref_t + step, p_d_next));
                        let order = TickOrder {
                            p_d,
                            p_d_next: Some(p_d_next),
                            hold: !playing,
                            issued: now,
                            k,
                            target_at: None,
                            target_age_ms: None,
                        };
                        p.advance(step, Some(trace.duration()));
                        order
                    }
                };
                if self.trace.is_none() {
                    p.advance(self.period, None);
                }
                // Stopped above when e-stopped.
                (order, p.state)
            };
            for lane in &mut self.lanes {
                match lane.orders.try_send(order) {
                    Ok(()) => {}
                    Err(TrySendError::Full(_)) => lane.missed += 1,
                    Err(TrySendError::Disconnected(_)) => {}
                }
            }

            deadline += period;
            let now = Instant::now();
            if deadline > now {
                std::thread::sleep(deadline - now);
            } else if now - deadline > period {
                // Far behind (the machine stalled): start counting periods from now.
                deadline = now;
            }
            let woke = Instant::now();
            if let Some(last) = last_wake.replace(woke) {
                let interval = woke.duration_since(last).as_secs_f64();
                lock(&self.jitter).record((interval - self.period).abs() * 1e6);
            }

            let record = self.recorder.is_some() && self.scoring.reached((k + 1) as f64 * self.period);
            // Viewers get a tick every `publish_every`, once every working lane has carried out
            // its order (at 500 Hz a lane may still be computing when the tick is over): the
            // lanes at one tick, so that two lanes that move alike are drawn alike. A lane later
            // than that is shown as it stands.
            if k % self.publish_every == 0 {
                publish_due.get_or_insert(k);
            }
            let publish = publish_due.is_some_and(|due| k >= due + self.publish_every - 1 || self.lanes_at(k));
            if publish {
                publish_due = None;
            }
            if !(record || publish) {
                self.announce_finish(state, &mut finished_announced);
                continue;
            }
            let status = self.session_status();
            let lanes: Vec<LaneFrame> = self
                .lanes
                .iter()
                .map(|lane| {
                    let mut frame = lock(&lane.frame).clone();
                    frame.missed_ticks = lane.missed;
                    frame
                })
                .collect();
            // Before the lanes know where their arms stand the reference is held at the first
            // lane's tool: shown where it is now, so that a lane connecting during the period
            // does not show its arm and a reference from before side by side.
            let p_d = match (waiting, lanes.first()) {
                (true, Some(first)) => first.reached.p_e,
                _ => order.p_d,
            };
            if record {
                let (reference, samples) = self.stepped(p_d, &lanes);
                let t = k as f64 * self.period;
                // Every lane has the operator's drags from its next tick: the first lane's boxes
                // are the session's.
                let boxes = lanes.first().map(|f| f.box_centers.clone()).unwrap_or_default();
                let moment = SessionMoment {
                    state: status.state.name(),
                    estop: status.estop,
                    operator_active: self.trace.is_none().then_some(operator_active),
                    lanes: lanes
                        .iter()
                        .map(|f| LaneMoment {
                            held: f.held,
                            missed_ticks: f.missed_ticks,
                            overruns: f.overruns,
                            error: f.error.clone(),
                        })
                        .collect(),
                    unrecorded_ticks: 0,
                };
                if let Some(recorder) = &mut self.recorder {
                    recorder.tick(SessionTick {
                        k,
                        t,
                        p_d: reference,
                        boxes,
                        lanes: samples,
                        moment,
                    });
                }
            }
            if !publish {
                self.announce_finish(state, &mut finished_announced);
                continue;
            }
            let frame = ServerMessage::Tick(TickFrame {
                t: self.started.elapsed().as_secs_f64(),
                k,
                session: &status,
                p_d,
                operator_active,
                lanes: &lanes,
            });
            // No receiver is fine: nobody is watching.
            let _ = self.frames.send(frame.to_text());
            if !self.ticks.is_closed() {
                self.ticks.send_replace(Some(Arc::new(super::LiveTick {
                    session: status.id,
                    state: status.state,
                    k,
                    p_d,
                    operator_active,
                    estop: status.estop,
                    lanes,
                })));
            }
            self.announce_finish(state, &mut finished_announced);
        }
        // The recording is finished off the control threads, and only after the last tick.
        drop(self.recorder.take());
        drop(self.recorded);
        // Closing the order channels ends the lane threads, which stop their arms.
        for lane in &mut self.lanes {
            let (dead, _) = mpsc::sync_channel(1);
            lane.orders = dead;
            if let Some(thread) = lane.thread.take()
                && thread.join().is_err()
            {
                tracing::error!("lane thread panicked");
            }
        }
    }
}
