//! RTDE protocol v2 as bytes (UR's Real-Time Data Exchange, TCP 30004; `shared/ur5-facts.md`
//! §3): the 3-byte header (`u16` size counting the header, `u8` type, big endian), every package
//! type in both directions, the data types, and data packages decoded against a recipe. A pure
//! codec: no I/O, no panics, no allocation larger than the package being read (at most 64 KiB).
//! One file past 500 lines on purpose: each package's encoder and decoder sit side by side, to
//! be read against UR's table of packages, and the fuzz target compiles this file on its own.

use std::fmt;

/// Header bytes: `u16` size (including these 3 bytes) and `u8` type.
pub const HEADER_LEN: usize = 3;
/// The largest package the header can describe.
pub const MAX_PACKAGE_LEN: usize = u16::MAX as usize;
/// UR's limit on the comma-joined list of recipe names (bytes).
pub const MAX_NAMES_LEN: usize = 2048;

/// The package types, by their ASCII letter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PackageType {
    RequestProtocolVersion,
    GetUrcontrolVersion,
    TextMessage,
    DataPackage,
    SetupOutputs,
    SetupInputs,
    Start,
    Pause,
}

impl PackageType {
    pub fn byte(self) -> u8 {
        match self {
            PackageType::RequestProtocolVersion => b'V',
            PackageType::GetUrcontrolVersion => b'v',
            PackageType::TextMessage => b'M',
            PackageType::DataPackage => b'U',
            PackageType::SetupOutputs => b'O',
            PackageType::SetupInputs => b'I',
            PackageType::Start => b'S',
            PackageType::Pause => b'P',
        }
    }

    pub fn from_byte(b: u8) -> Option<Self> {
        Some(match b {
            b'V' => PackageType::RequestProtocolVersion,
            b'v' => PackageType::GetUrcontrolVersion,
            b'M' => PackageType::TextMessage,
            b'U' => PackageType::DataPackage,
            b'O' => PackageType::SetupOutputs,
            b'I' => PackageType::SetupInputs,
            b'S' => PackageType::Start,
            b'P' => PackageType::Pause,
            _ => return None,
        })
    }
}

/// Which way a package travels: its payload layout depends on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Client → controller (requests, input data).
    ToController,
    /// Controller → client (replies, output data).
    FromController,
}

/// RTDE data types (`shared/ur5-facts.md` §3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DataType {
    Bool,
    Uint8,
    Uint32,
    Uint64,
    Int32,
    Double,
    Vector3d,
    Vector6d,
    Vector6Int32,
    Vector6Uint32,
}

impl DataType {
    pub const ALL: [DataType; 10] = [
        DataType::Bool,
        DataType::Uint8,
        DataType::Uint32,
        DataType::Uint64,
        DataType::Int32,
        DataType::Double,
        DataType::Vector3d,
        DataType::Vector6d,
        DataType::Vector6Int32,
        DataType::Vector6Uint32,
    ];

    /// The name in setup replies (`DOUBLE`, `VECTOR6D`, …).
    pub fn name(self) -> &'static str {
        match self {
            DataType::Bool => "BOOL",
            DataType::Uint8 => "UINT8",
            DataType::Uint32 => "UINT32",
            DataType::Uint64 => "UINT64",
            DataType::Int32 => "INT32",
            DataType::Double => "DOUBLE",
            DataType::Vector3d => "VECTOR3D",
            DataType::Vector6d => "VECTOR6D",
            DataType::Vector6Int32 => "VECTOR6INT32",
            DataType::Vector6Uint32 => "VECTOR6UINT32",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        DataType::ALL.into_iter().find(|t| t.name() == name)
    }

    /// Bytes of one value on the wire.
    pub fn size(self) -> usize {
        match self {
            DataType::Bool | DataType::Uint8 => 1,
            DataType::Uint32 | DataType::Int32 => 4,
            DataType::Uint64 | DataType::Double => 8,
            DataType::Vector3d | DataType::Vector6Int32 | DataType::Vector6Uint32 => 24,
            DataType::Vector6d => 48,
        }
    }
}

/// One value of a data package.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Bool(bool),
    Uint8(u8),
    Uint32(u32),
    Uint64(u64),
    Int32(i32),
    Double(f64),
    Vector3d([f64; 3]),
    Vector6d([f64; 6]),
    Vector6Int32([i32; 6]),
    Vector6Uint32([u32; 6]),
}

impl Value {
    pub fn data_type(&self) -> DataType {
        match self {
            Value::Bool(_) => DataType::Bool,
            Value::Uint8(_) => DataType::Uint8,
            Value::Uint32(_) => DataType::Uint32,
            Value::Uint64(_) => DataType::Uint64,
            Value::Int32(_) => DataType::Int32,
            Value::Double(_) => DataType::Double,
            Value::Vector3d(_) => DataType::Vector3d,
            Value::Vector6d(_) => DataType::Vector6d,
            Value::Vector6Int32(_) => DataType::Vector6Int32,
            Value::Vector6Uint32(_) => DataType::Vector6Uint32,
        }
    }

    fn write(&self, out: &mut Vec<u8>) {
        match self {
            Value::Bool(v) => out.push(u8::from(*v)),
            Value::Uint8(v) => out.push(*v),
            Value::Uint32(v) => out.extend(v.to_be_bytes()),
            Value::Uint64(v) => out.extend(v.to_be_bytes()),
            Value::Int32(v) => out.extend(v.to_be_bytes()),
            Value::Double(v) => out.extend(v.to_be_bytes()),
            Value::Vector3d(v) => v.iter().for_each(|x| out.extend(x.to_be_bytes())),
            Value::Vector6d(v) => v.iter().for_each(|x| out.extend(x.to_be_bytes())),
            Value::Vector6Int32(v) => v.iter().for_each(|x| out.extend(x.to_be_bytes())),
            Value::Vector6Uint32(v) => v.iter().for_each(|x| out.extend(x.to_be_bytes())),
        }
    }
}

/// Severity of a text message (v2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MessageLevel {
    Exception,
    Error,
    Warning,
    Info,
}

impl MessageLevel {
    fn byte(self) -> u8 {
        match self {
            MessageLevel::Exception => 0,
            MessageLevel::Error => 1,
            MessageLevel::Warning => 2,
            MessageLevel::Info => 3,
        }
    }

    fn from_byte(b: u8) -> Option<Self> {
        Some(match b {
            0 => MessageLevel::Exception,
            1 => MessageLevel::Error,
            2 => MessageLevel::Warning,
            3 => MessageLevel::Info,
            _ => return None,
        })
    }
}

/// Every RTDE package, with the payload it has in its direction.
#[derive(Debug, Clone, PartialEq)]
pub enum Package {
    /// `V` →: the protocol version the client wants (2).
    RequestProtocolVersion { version: u16 },
    /// `V` ←.
    ProtocolVersionReply { accepted: bool },
    /// `v` →.
    GetUrcontrolVersion,
    /// `v` ←: e.g. 3.15.7.106331 for a CB3.
    UrcontrolVersion {
        major: u32,
        minor: u32,
        bugfix: u32,
        build: u32,
    },
    /// `M`, both ways.
    TextMessage {
        message: String,
        source: String,
        level: MessageLevel,
    },
    /// `O` →: output frequency (Hz) and field names.
    SetupOutputs { frequency: f64, names: Vec<String> },
    /// `O` ←: recipe id and one type name per field (`NOT_FOUND` for unknown names).
    SetupOutputsReply { recipe_id: u8, types: Vec<String> },
    /// `I` →: input field names.
    SetupInputs { names: Vec<String> },
    /// `I` ←: recipe id and types (`IN_USE` / `NOT_FOUND` for refused names).
    SetupInputsReply { recipe_id: u8, types: Vec<String> },
    /// `S` →.
    Start,
    /// `S` ←.
    StartReply { accepted: bool },
    /// `P` →.
    Pause,
    /// `P` ←.
    PauseReply { accepted: bool },
    /// `U`, both ways: a recipe id and the values' bytes (decode with [`Recipe::decode`]).
    DataPackage { recipe_id: u8, payload: Vec<u8> },
}

/// Why bytes are not a valid package.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CodecError {
    /// More bytes are needed (streaming: read more and try again).
    #[error("incomplete package: {needed} bytes needed, {available} available")]
    Incomplete { needed: usize, available: usize },
    #[error("package size {0} is smaller than the 3-byte header")]
    SizeTooSmall(usize),
    #[error("unknown package type 0x{0:02x}")]
    UnknownType(u8),
    #[error("{kind} package: payload of {found} bytes where {expected} were expected")]
    PayloadLength { kind: char, expected: String, found: usize },
    #[error("{kind} package: {what} is not ASCII/UTF-8 text")]
    NotText { kind: char, what: &'static str },
    #[error("text message level {0} is not 0–3")]
    MessageLevel(u8),
    #[error("package of {0} bytes exceeds the 65 535-byte maximum")]
    TooLarge(usize),
    #[error("field name list of {0} bytes exceeds UR's 2 048-byte limit")]
    NamesTooLong(usize),
    #[error("{field}: value of type {found} where the recipe has {expected}")]
    ValueType {
        field: usize,
        expected: &'static str,
        found: &'static str,
    },
    #[error("recipe of {expected} values, {found} given")]
    ValueCount { expected: usize, found: usize },
    #[error("unknown data type `{0}`")]
    UnknownDataType(String),
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Direction::ToController => "client → controller",
            Direction::FromController => "controller → client",
        })
    }
}

/// Reads big-endian fields off a payload.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let slice = self.bytes.get(self.at..self.at + N)?;
        self.at += N;
        slice.try_into().ok()
    }

    fn rest(&mut self) -> &'a [u8] {
        let rest = &self.bytes[self.at.min(self.bytes.len())..];
        self.at = self.bytes.len();
        rest
    }

    fn slice(&mut self, n: usize) -> Option<&'a [u8]> {
        let slice = self.bytes.get(self.at..self.at + n)?;
        self.at += n;
        Some(slice)
    }
}

fn text(kind: char, what: &'static str, bytes: &[u8]) -> Result<String, CodecError> {
    std::str::from_utf8(bytes)
        .map(str::to_owned)
        .map_err(|_| CodecError::NotText { kind, what })
}

/// Comma-separated names, dropping empty tokens (clients send a trailing comma).
pub fn split_names(text: &str) -> Vec<String> {
    text.split(',').filter(|s| !s.is_empty()).map(str::to_owned).collect()
}

fn exact(kind: char, payload: &[u8], expected: usize) -> Result<(), CodecError> {
    if payload.len() == expected {
        Ok(())
    } else {
        Err(CodecError::PayloadLength {
            kind,
            expected: expected.to_string(),
            found: payload.len(),
        })
    }
}

fn accepted(kind: char, payload: &[u8]) -> Result<bool, CodecError> {
    exact(kind, payload, 1)?;
    Ok(payload[0] != 0)
}

/// Decodes the first package of `bytes`, travelling `direction`. Returns it and the bytes it
/// used; [`CodecError::Incomplete`] when `bytes` holds only part of it.
pub fn decode(bytes: &[u8], direction: Direction) -> Result<(Package, usize), CodecError> {
    if bytes.len() < HEADER_LEN {
        return Err(CodecError::Incomplete {
            needed: HEADER_LEN,
            available: bytes.len(),
        });
    }
    let size = usize::from(u16::from_be_bytes([bytes[0], bytes[1]]));
    if size < HEADER_LEN {
        return Err(CodecError::SizeTooSmall(size));
    }
    let kind = PackageType::from_byte(bytes[2]).ok_or(CodecError::UnknownType(bytes[2]))?;
    if bytes.len() < size {
        return Err(CodecError::Incomplete {
            needed: size,
            available: bytes.len(),
        });
    }
    let payload = &bytes[HEADER_LEN..size];
    let letter = char::from(kind.byte());
    let mut r = Reader { bytes: payload, at: 0 };
    use Direction::{FromController as From, ToController as To};
    let package = match (kind, direction) {
        (PackageType::RequestProtocolVersion, To) => {
            exact(letter, payload, 2)?;
            Package::RequestProtocolVersion {
                version: u16::from_be_bytes([payload[0], payload[1]]),
            }
        }
        (PackageType::RequestProtocolVersion, From) => Package::ProtocolVersionReply {
            accepted: accepted(letter, payload)?,
        },
        (PackageType::GetUrcontrolVersion, To) => {
            exact(letter, payload, 0)?;
            Package::GetUrcontrolVersion
        }
        (PackageType::GetUrcontrolVersion, From) => {
            exact(letter, payload, 16)?;
            let mut word = || r.take::<4>().map(u32::from_be_bytes).unwrap_or_default();
            Package::UrcontrolVersion {
                major: word(),
                minor: word(),
                bugfix: word(),
                build: word(),
            }
        }
        (PackageType::TextMessage, _) => {
            let malformed = || CodecError::PayloadLength {
                kind: letter,
                expected: "u8 length + message + u8 length + source + u8 level".to_owned(),
                found: payload.len(),
            };
            let message_len = usize::from(r.take::<1>().ok_or_else(malformed)?[0]);
            let message = text(letter, "message", r.slice(message_len).ok_or_else(malformed)?)?;
            let source_len = usize::from(r.take::<1>().ok_or_else(malformed)?[0]);
            let source = text(letter, "source", r.slice(source_len).ok_or_else(malformed)?)?;
            let level_byte = r.take::<1>().ok_or_else(malformed)?[0];
            if r.at != payload.len() {
                return Err(malformed());
            }
            Package::TextMessage {
                message,
                source,
                level: MessageLevel::from_byte(level_byte).ok_or(CodecError::MessageLevel(level_byte))?,
            }
        }
        (PackageType::SetupOutputs, To) => {
            let frequency = r.take::<8>().map(f64::from_be_bytes).ok_or(CodecError::PayloadLength {
                kind: letter,
                expected: "at least 8 (the frequency)".to_owned(),
                found: payload.len(),
            })?;
            let names = r.rest();
            if names.len() > MAX_NAMES_LEN {
                return Err(CodecError::NamesTooLong(names.len()));
            }
            Package::SetupOutputs {
                frequency,
                names: split_names(&text(letter, "field names", names)?),
            }
        }
        (PackageType::SetupInputs, To) => {
            if payload.len() > MAX_NAMES_LEN {
                return Err(CodecError::NamesTooLong(payload.len()));
            }
            Package::SetupInputs {
                names: split_names(&text(letter, "field names", payload)?),
            }
        }
        (PackageType::SetupOutputs | PackageType::SetupInputs, From) => {
            let recipe_id = r.take::<1>().ok_or(CodecError::PayloadLength {
                kind: letter,
                expected: "at least 1 (the recipe id)".to_owned(),
                found: 0,
            })?[0];
            let types = split_names(&text(letter, "type names", r.rest())?);
            if kind == PackageType::SetupOutputs {
                Package::SetupOutputsReply { recipe_id, types }
            } else {
                Package::SetupInputsReply { recipe_id, types }
            }
        }
        (PackageType::Start, To) => {
            exact(letter, payload, 0)?;
            Package::Start
        }
        (PackageType::Start, From) => Package::StartReply {
            accepted: accepted(letter, payload)?,
        },
        (PackageType::Pause, To) => {
            exact(letter, payload, 0)?;
            Package::Pause
        }
        (PackageType::Pause, From) => Package::PauseReply {
            accepted: accepted(letter, payload)?,
        },
        (PackageType::DataPackage, _) => {
            let recipe_id = r.take::<1>().ok_or(CodecError::PayloadLength {
                kind: letter,
                expected: "at least 1 (the recipe id)".to_owned(),
                found: 0,
            })?[0];
            Package::DataPackage {
                recipe_id,
                payload: r.rest().to_vec(),
            }
        }
    };
    Ok((package, size))
}

impl Package {
    pub fn package_type(&self) -> PackageType {
        match self {
            Package::RequestProtocolVersion { .. } | Package::ProtocolVersionReply { .. } => {
                PackageType::RequestProtocolVersion
            }
            Package::GetUrcontrolVersion | Package::UrcontrolVersion { .. } => PackageType::GetUrcontrolVersion,
            Package::TextMessage { .. } => PackageType::TextMessage,
            Package::SetupOutputs { .. } | Package::SetupOutputsReply { .. } => PackageType::SetupOutputs,
            Package::SetupInputs { .. } | Package::SetupInputsReply { .. } => PackageType::SetupInputs,
            Package::Start | Package::StartReply { .. } => PackageType::Start,
            Package::Pause | Package::PauseReply { .. } => PackageType::Pause,
            Package::DataPackage { .. } => PackageType::DataPackage,
        }
    }

    /// The package's bytes, header included.
    pub fn encode(&self) -> Result<Vec<u8>, CodecError> {
        let mut out = vec![0, 0, self.package_type().byte()];
        let short_text = |s: &str, out: &mut Vec<u8>| -> Result<(), CodecError> {
            let len = u8::try_from(s.len()).map_err(|_| CodecError::TooLarge(s.len()))?;
            out.push(len);
            out.extend(s.as_bytes());
            Ok(())
        };
        match self {
            Package::RequestProtocolVersion { version } => out.extend(version.to_be_bytes()),
            Package::ProtocolVersionReply { accepted }
            | Package::StartReply { accepted }
            | Package::PauseReply { accepted } => out.push(u8::from(*accepted)),
            Package::GetUrcontrolVersion | Package::Start | Package::Pause => {}
            Package::UrcontrolVersion {
                major,
                minor,
                bugfix,
                build,
            } => {
                for w in [major, minor, bugfix, build] {
                    out.extend(w.to_be_bytes());
                }
            }
            Package::TextMessage { message, source, level } => {
                short_text(message, &mut out)?;
                short_text(source, &mut out)?;
                out.push(level.byte());
            }
            Package::SetupOutputs { frequency, names } => {
                out.extend(frequency.to_be_bytes());
                let joined = names.join(",");
                if joined.len() > MAX_NAMES_LEN {
                    return Err(CodecError::NamesTooLong(joined.len()));
                }
                out.extend(joined.as_bytes());
            }
            Package::SetupInputs { names } => {
                let joined = names.join(",");
                if joined.len() > MAX_NAMES_LEN {
                    return Err(CodecError::NamesTooLong(joined.len()));
                }
                out.extend(joined.as_bytes());
            }
            Package::SetupOutputsReply { recipe_id, types } | Package::SetupInputsReply { recipe_id, types } => {
                out.push(*recipe_id);
                out.extend(types.join(",").as_bytes());
            }
            Package::DataPackage { recipe_id, payload } => {
                out.push(*recipe_id);
                out.extend(payload);
            }
        }
        let size = u16::try_from(out.len()).map_err(|_| CodecError::TooLarge(out.len()))?;
        out[..2].copy_from_slice(&size.to_be_bytes());
        Ok(out)
    }
}

/// The field types of one data-package recipe, in order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Recipe {
    pub id: u8,
    pub types: Vec<DataType>,
}

impl Recipe {
    /// A recipe from a setup reply's type names (an unknown name, e.g. `NOT_FOUND`, is an error).
    pub fn from_type_names(id: u8, names: &[String]) -> Result<Self, CodecError> {
        let types = names
            .iter()
            .map(|n| DataType::from_name(n).ok_or_else(|| CodecError::UnknownDataType(n.clone())))
            .collect::<Result<_, _>>()?;
        Ok(Self { id, types })
    }

    /// Bytes of one data package's values.
    pub fn payload_len(&self) -> usize {
        self.types.iter().map(|t| t.size()).sum()
    }

    /// The values of a data package's payload.
    pub fn decode(&self, payload: &[u8]) -> Result<Vec<Value>, CodecError> {
        if payload.len() != self.payload_len() {
            return Err(CodecError::PayloadLength {
                kind: 'U',
                expected: self.payload_len().to_string(),
                found: payload.len(),
            });
        }
        let mut r = Reader { bytes: payload, at: 0 };
        // Lengths were checked above, so each take succeeds; defaults keep this panic-free.
        let f64s = |r: &mut Reader<'_>| r.take::<8>().map(f64::from_be_bytes).unwrap_or_default();
        let values = self
            .types
            .iter()
            .map(|t| match t {
                DataType::Bool => Value::Bool(r.take::<1>().is_some_and(|b| b[0] != 0)),
                DataType::Uint8 => Value::Uint8(r.take::<1>().map_or(0, |b| b[0])),
                DataType::Uint32 => Value::Uint32(r.take::<4>().map(u32::from_be_bytes).unwrap_or_default()),
                DataType::Uint64 => Value::Uint64(r.take::<8>().map(u64::from_be_bytes).unwrap_or_default()),
                DataType::Int32 => Value::Int32(r.take::<4>().map(i32::from_be_bytes).unwrap_or_default()),
                DataType::Double => Value::Double(f64s(&mut r)),
                DataType::Vector3d => Value::Vector3d(std::array::from_fn(|_| f64s(&mut r))),
                DataType::Vector6d => Value::Vector6d(std::array::from_fn(|_| f64s(&mut r))),
                DataType::Vector6Int32 => Value::Vector6Int32(std::array::from_fn(|_| {
                    r.take::<4>().map(i32::from_be_bytes).unwrap_or_default()
                })),
                DataType::Vector6Uint32 => Value::Vector6Uint32(std::array::from_fn(|_| {
                    r.take::<4>().map(u32::from_be_bytes).unwrap_or_default()
                })),
            })
            .collect();
        Ok(values)
    }

    /// A data package of `values`, which must match the recipe's types.
    pub fn encode(&self, values: &[Value]) -> Result<Package, CodecError> {
        if values.len() != self.types.len() {
            return Err(CodecError::ValueCount {
                expected: self.types.len(),
                found: values.len(),
            });
        }
        let mut payload = Vec::with_capacity(self.payload_len());
        for (field, (value, expected)) in values.iter().zip(&self.types).enumerate() {
            if value.data_type() != *expected {
                return Err(CodecError::ValueType {
                    field,
                    expected: expected.name(),
                    found: value.data_type().name(),
                });
            }
            value.write(&mut payload);
        }
        Ok(Package::DataPackage {
            recipe_id: self.id,
            payload,
        })
    }
}
