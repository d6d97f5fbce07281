//! The shield on a simulated arm ticked at the rate a real arm is commanded: one episode of a
//! controller (one command per control period) with the shield filtering the held command at
//! every sub-step, against the state as it evolves. What the shield's tests and `bench shield`
//! measure, until the shield runs inside the episode loop itself.

use std::time::Instant;

use nalgebra::Point3;

use super::{Shield, Verdict};
use crate::control::{Controller, Observation};
use crate::link::{ArmSetup, LinkError, RobotLink, SimLink};
use crate::robot::JointVector;
use crate::scene::{Clearance, Scene};

/// What one trial came to.
#[derive(Debug, Clone, Default)]
pub struct TrialFigures {
    /// Sub-steps that ended with d_O ≤ 0 (exact geometry, as the reward measures it).
    pub collision_substeps: usize,
    /// The smallest d_O reached (m).
    pub min_distance_m: f64,
    /// Shield calls, and of them those that changed the command or stopped the arm.
    pub calls: usize,
    pub filtered: usize,
    pub relaxed: usize,
    pub stopped: usize,
    /// Time of every shield call (µs).
    pub call_us: Vec<f64>,
}

/// Runs `controller` along `targets` (one per control period) on the simulated arm of `setup`
/// ticked `substeps` times a period, with `shield` (or none) between them.
pub fn run_substepped(
    setup: &ArmSetup,
    scene: &Scene,
    clearance: &Clearance,
    controller: &mut dyn Controller,
    targets: &[Point3<f64>],
    substeps: usize,
    mut shield: Option<&mut Shield>,
) -> Result<TrialFigures, LinkError> {
    let sub_period = setup.period / substeps.max(1) as f64;
    let mut link = SimLink::new(setup.arm.limits().clone(), setup.servo, sub_period, setup.home);
    let mut figures = TrialFigures {
        min_distance_m: f64::INFINITY,
        ..TrialFigures::default()
    };
    let mut sent = JointVector::zeros();
    for (k, p_d) in targets.iter().enumerate() {
        let state = link.state();
        let observation = Observation {
            t: k as f64 * setup.period,
            q: state.q,
            qd: state.qd,
            p_e: setup.arm.tool_position(&state.q),
            p_d: *p_d,
            scene,
        };
        let u_nom = controller.act(&observation);
        for _ in 0..substeps.max(1) {
            let q = link.state().q;
            let u = match shield.as_deref_mut() {
                Some(shield) => {
                    let started = Instant::now();
                    let out = shield.filter(&q, &u_nom, &sent, sub_period);
                    figures.call_us.push(started.elapsed().as_secs_f64() * 1e6);
                    figures.calls += 1;
                    match out.verdict {
                        Verdict::Free | Verdict::Checked => {}
                        Verdict::Filtered => figures.filtered += 1,
                        Verdict::Relaxed => figures.relaxed += 1,
                        Verdict::Stopped => figures.stopped += 1,
                    }
                    out.u
                }
                None => u_nom,
            };
            sent = link.command(&u)?;
            let reached = link.tick()?;
            let d = clearance.min_distance(&setup.arm.pose(&reached.q));
            figures.min_distance_m = figures.min_distance_m.min(d);
            figures.collision_substeps += usize::from(d <= 0.0);
        }
    }
    Ok(figures)
}
