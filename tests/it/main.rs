//! Integration tests, as one test binary (one link step for all of them).

mod api;
mod authority;
mod cli;
mod common;
mod cover;
mod episode;
mod estop;
mod eval;
mod failure;
mod faults;
mod hostile;
mod hybrid;
mod kinematics;
mod layers;
mod limits;
mod live;
mod meshes;
mod monitor;
mod moving;
mod mpc;
mod naf;
mod pendulum;
mod pipe;
mod protocol;
// Recording tests need the cargo feature `record` (on by default).
#[cfg(feature = "record")]
mod record;
mod reward;
#[cfg(feature = "ros2")]
mod ros2;
mod rtde;
mod scene;
mod shield;
mod shield_pairs;
mod shield_qp;
mod sim;
mod sim_robot;
mod teleop;
mod traces;
