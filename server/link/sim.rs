//! An in-process link to the simulated UR5 ([`Ur5Sim`]): each tick integrates one control
//! period of the servo model.

use super::{ArmSetup, ArmState, CommandLimiter, LinkError, RobotLink};
use crate::robot::{JointLimits, JointVector};
use crate::sim::{ServoParams, Ur5Sim};

/// A simulated arm behind the [`RobotLink`] interface.
#[derive(Debug, Clone)]
pub struct SimLink {
    sim: Ur5Sim,
    limiter: CommandLimiter,
    period: f64,
}

impl SimLink {
    /// The simulated arm of `setup`, at rest at its home configuration.
    pub fn at_home(setup: &ArmSetup) -> Self {
        Self::new(setup.arm.limits().clone(), setup.servo, setup.period, setup.home)
    }

    /// A simulated arm at rest at `q`, ticked every `period` seconds.
    pub fn new(limits: JointLimits, servo: ServoParams, period: f64, q: JointVector) -> Self {
        Self {
            sim: Ur5Sim::new(limits.clone(), servo, q),
            limiter: CommandLimiter::new(limits, period),
            period,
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

    fn command(&mut self, qd: &JointVector) -> Result<JointVector, LinkError> {
        let sent = self.limiter.clamp(qd, &self.sim.q());
        self.sim.set_speed_reference(&sent);
        Ok(sent)
    }

    fn tick(&mut self) -> Result<ArmState, LinkError> {
        self.sim.advance(self.period);
        Ok(self.state())
    }

    fn stop(&mut self) -> Result<(), LinkError> {
        self.sim.set_speed_reference(&JointVector::zeros());
        self.limiter.reset();
        Ok(())
    }
}
