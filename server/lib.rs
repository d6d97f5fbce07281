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
//! The modules are layered: each imports only modules on layers below its own. The one table of
//! the layers, with what each module is for and the pairs kept apart, is `ARCHITECTURE.md` at
//! the repository's root; `tests/it/layers.rs` reads it and checks the sources and this list of
//! modules against it.

pub mod api;
pub mod checks;
pub mod config;
pub mod control;
pub mod episode;
pub mod eval;
pub mod link;
pub mod live;
pub mod realtime;
pub mod record;
pub mod reference;
pub mod robot;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod scene;
pub mod shield;
pub mod sim;
pub mod sync;
pub mod timing;
pub mod train;
