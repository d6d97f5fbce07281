//! UR's RTDE interface (TCP 30004): the byte-level codec ([`codec`]) and the field table
//! ([`fields`]), the link to a real arm ([`client`]), and a simulated UR controller speaking it
//! ([`sim_robot`]).

pub mod client;
pub mod codec;
pub mod fields;
pub mod sim_robot;

pub use client::{PacketFigures, RobotAddress, RtdeLink};
pub use codec::{CodecError, DataType, Direction, MessageLevel, Package, PackageType, Recipe, Value, decode};
