//! Subcommands of the `shared-control` binary: argument parsing and output at the edge, the
//! work itself in the library.

pub mod bench;
pub mod bench_estop;
pub mod bench_failure;
pub mod bench_latency;
pub mod bench_ood;
pub mod bench_qp;
pub mod bench_ramp;
pub mod bench_serve;
pub mod bench_shield;
pub mod calibrate;
pub mod eval;
pub mod run;
pub mod serve;
pub mod setup;
pub mod sim_robot;
pub mod traces;
pub mod train;
