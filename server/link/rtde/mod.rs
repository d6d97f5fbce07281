//! UR's RTDE interface (TCP 30004): the byte-level codec ([`codec`]) and the field table
//! ([`fields`]). The client link for real arms and the simulated controller build on these.

pub mod codec;
pub mod fields;

pub use codec::{CodecError, DataType, Direction, MessageLevel, Package, PackageType, Recipe, Value, decode};
