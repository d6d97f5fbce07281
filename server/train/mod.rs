//! The training driver: the simulated arm as the NAF learner's environment ([`arm`]), each
//! training episode one run of the same episode loop ([`crate::episode::run`]) with the same
//! reward that evaluation and the console use; and the run's files ([`files`]: checkpoints and
//! the policy it ships). `shared-control train` drives it.

pub mod arm;
pub mod files;
