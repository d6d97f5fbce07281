//! shared-control: semi-autonomous teleoperation of a UR5. The operator's hand gives the
//! end-effector reference p_d; a controller turns it into joint-speed commands that track it
//! while the whole arm avoids the table and a box and respects its joint limits.
//!
//! Everything runs one closed loop ([`episode::run`]): reference ([`reference`]) → controller
//! ([`control`]) → link to an arm ([`link`], simulated by [`sim`]) → reward
//! ([`control::reward`]), over the arm model ([`robot`]) and its surroundings ([`scene`]),
//! configured by [`config`], whose numbers are range-checked with [`checks`]. Equation numbers
//! refer to the paper (`shared/paper.md`).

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
pub mod scene;
pub mod sim;
pub mod sync;
pub mod train;
