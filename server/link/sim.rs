//! An in-process link to the simulated UR5 ([`Ur5Sim`]). Unfiltered, each tick integrates one
//! control period of the servo model under the tick's command. With a [`CommandFilter`] (the
//! safety shield) it runs at the rate a real arm is commanded: every period is `substeps`
//! sub-steps, and at each the tick's command is re-checked against the state reached, as the
//! RTDE link re-checks it at every state packet. The episode loop drives it like any link and
//! never knows a filter is there.

use super::pipe::{CommandFilter, CommandPipe, Window};
use super::{ArmSetup, ArmState, Intervention, LinkError, LinkReport, RobotLink};
use crate::robot::{JointLimits, JointVector};
use crate::scene::Scene;
use crate::sim::{ServoParams, Ur5Sim};

/// Sub-steps per control period of a filtered simulated arm: 25 × 2 ms at the paper's 50 ms, a
/// 500 Hz arm (UR e-Series).
pub const SUBSTEPS: usize = 25;

/// A simulated arm behind the [`RobotLink`] interface.
pub struct SimLink {
    sim: Ur5Sim,
    pipe: CommandPipe,
    substeps: usize,
    /// τs / substeps (s).
    sub_period: f64,
    stopping: bool,
}

impl SimLink {
    /// The simulated arm of `setup`, at rest at its home configuration.
    pub fn at_home(setup: &ArmSetup) -> Self {
        Self::new(setup.arm.limits().clone(), setup.servo, setup.period, setup.home)
    }

    /// The simulated arm of `setup` at `q` moving at `qd` (see [`Ur5Sim::moving`]), unfiltered.
    pub fn moving(setup: &ArmSetup, q: JointVector, qd: JointVector) -> Self {
        Self {
            sim: Ur5Sim::moving(setup.arm.limits().clone(), setup.servo, q, qd),
            ..Self::at_home(setup)
        }
    }

    /// A simulated arm at rest at `q`, ticked every `period` seconds.
    pub fn new(limits: JointLimits, servo: ServoParams, period: f64, q: JointVector) -> Self {
        Self {
            sim: Ur5Sim::new(limits.clone(), servo, q),
            pipe: CommandPipe::new(limits, None),
            substeps: 1,
            sub_period: period,
            stopping: false,
        }
    }

    /// The simulated arm of `setup` at rest at home; with a `filter`, sub-stepped at the rate a
    /// real arm is commanded (every servo sub-step, 2 ms: [`SUBSTEPS`] per period of τs = 50 ms,
    /// one per tick of a 500 Hz loop).
    pub fn for_setup(setup: &ArmSetup, filter: Option<Box<dyn CommandFilter>>) -> Self {
        match filter {
            Some(filter) => {
                let substeps = (setup.period / setup.servo.substep_s).round().max(1.0) as usize;
                Self::filtered(setup, filter, substeps)
            }
            None => Self::at_home(setup),
        }
    }

    /// The simulated arm of `setup` at rest at home, its command re-checked by `filter` every
    /// `τs / substeps`.
    pub fn filtered(setup: &ArmSetup, filter: Box<dyn CommandFilter>, substeps: usize) -> Self {
        let substeps = substeps.max(1);
        let sub_period = setup.period / substeps as f64;
        Self {
            sim: Ur5Sim::new(setup.arm.limits().clone(), setup.servo, setup.home),
            pipe: CommandPipe::new(setup.arm.limits().clone(), Some(filter)),
            substeps,
            sub_period,
            stopping: false,
        }
    }
}

impl RobotLink for SimLink {
    fn state(&self) -> ArmState {
        ArmState {
            t: self.sim.time(),
            q: self.sim.q(),
            qd: self.sim.qd(),
        }
    }

    /// The tick's command is held for the period; what goes out now is its first sub-step's.
    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        self.stopping = false;
        let sent = self.pipe.begin_tick(qd, &self.sim.q(), Window::every(self.sub_period));
        self.sim.set_speed_reference(&sent);
        Ok(sent)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        for i in 0..self.substeps {
            if i > 0 && !self.stopping {
                let q = self.sim.q();
                if let Some(u) = self.pipe.recheck(&q, Window::every(self.sub_period), 0.0) {
                    self.sim.set_speed_reference(&u);
                }
            }
            self.sim.advance(self.sub_period);
        }
        Ok(self.state())
    }

    /// A stop is a stop: the servo decelerates within its limits, and a filter stands aside.
    fn stop(&mut self) -> Result<(), LinkError> {
        self.stopping = true;
        self.pipe.stop();
        self.sim.set_speed_reference(&JointVector::zeros());
        Ok(())
    }

    fn intervention(&self) -> Option<Intervention> {
        self.pipe.intervention()
    }

    fn observe_scene(&mut self, now: &Scene) {
        self.pipe.observe_scene(now);
    }

    fn report(&self) -> LinkReport {
        LinkReport {
            shield: self.pipe.figures(),
            packets: None,
        }
    }
}
