//! shared-control: semi-autonomous teleoperation of a UR5. The operator's hand gives the
//! end-effector reference p_d; a controller turns it into joint-speed commands that track it
//! while the whole arm avoids the table and a box and respects its joint limits.
//!
//! Everything runs one closed loop ([`episode::run`], or [`episode::Episode`] a tick at a
//! time): reference ([`reference`]) → controller ([`control`], built by name from its registry)
//! → link to an arm ([`link`], simulated by [`sim`]) → reward ([`control::reward`]), over the
//! arm model ([`robot`]) and its surroundings ([`scene`]). Equation numbers refer to the paper
//! (`shared/paper.md`).
//!
//! The modules are layered (`shared/DESIGN.md`, "Layers"); a module imports only its own layer
//! and those below, which `tests/it/layers.rs` checks over the sources:
//!
//! ```text
//! 5  cli/                      the binary's commands (argument parsing, output)
//! 4  api/  eval/  train/  live/ routes, websocket and the ROS 2 bridge; test sets → tables; NAF
//!                               training and its files; the real-time console session
//! 3  record/  episode  config  recordings; the closed loop and its tally; the files under
//!                               urdf/ loaded into a Setup (the parameters of every layer below)
//! 2  control/  link/  ros2/    controllers and their registry (no I/O, no threads); arms; ROS 2
//!                               nodes, topics and messages
//! 1  reference/  scene/  sim/  hand traces; obstacles and distances; the servo model
//! 0  robot/  checks  sync      URDF chain, FK, limits, covers; range checks; lock helpers
//! ```
//!
//! `config` sits on layer 3, not below `control` as DESIGN.md first drew it: a `Setup` holds the
//! controllers' parameter types, so it is composed above them, and nothing under it reads it
//! (a controller is built from a [`control::Plant`], a link from a [`link::ArmSetup`]).

pub mod api;
pub mod checks;
pub mod config;
pub mod control;
pub mod episode;
pub mod eval;
pub mod link;
pub mod live;
pub mod record;
pub mod reference;
pub mod robot;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod scene;
pub mod shield;
pub mod sim;
pub mod sync;
pub mod train;
