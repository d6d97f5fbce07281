//! The training driver: the simulated arm as the NAF learner's environment ([`arm`]), each
//! training episode one run of the same episode loop ([`crate::episode::run`]) with the same
//! reward that evaluation and the console use; and the run's files ([`files`]: checkpoints and
//! the policy it ships), and the calibration of a policy's out-of-distribution monitor
//! ([`calibrate`]). `shared-control train` and `shared-control calibrate` drive them.

pub mod arm;
pub mod calibrate;
pub mod files;

use crate::control::naf::network::{HalfGradient, Split};

/// The two halves of each NAF minibatch on two cores (rayon's pool): how training uses both.
#[derive(Debug, Clone, Copy, Default)]
pub struct TwoCores;

impl Split for TwoCores {
    fn both(
        &self,
        first: &(dyn Fn() -> HalfGradient + Sync),
        second: &(dyn Fn() -> HalfGradient + Sync),
    ) -> (HalfGradient, HalfGradient) {
        rayon::join(first, second)
    }
}
