//! What an evaluation compares: a controller as the paper runs it (raw), or the same controller
//! with the safety shield under it. `drl`, `mpc`, `direct` name the raw ones, so the paper's
//! Tables 2 and 3 keep their rows; `drl+shield`, `mpc+shield`, `direct+shield` stand beside them.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::control::ControllerKind;

/// The suffix that names a shielded contender.
const SHIELDED: &str = "+shield";

/// A controller, raw or shielded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Contender {
    pub controller: ControllerKind,
    /// Every command filtered by the safety shield at the arm's 2 ms sub-steps.
    pub shielded: bool,
}

impl Contender {
    /// As figures name it: "DRL", "MPC + shield".
    pub fn label(&self) -> String {
        let shield = if self.shielded { " + shield" } else { "" };
        format!("{}{shield}", self.controller.label())
    }

    /// The controller as the paper runs it.
    pub const fn raw(controller: ControllerKind) -> Self {
        Self {
            controller,
            shielded: false,
        }
    }

    /// The controller with the shield under it.
    pub const fn shielded(controller: ControllerKind) -> Self {
        Self {
            controller,
            shielded: true,
        }
    }
}

impl From<ControllerKind> for Contender {
    fn from(controller: ControllerKind) -> Self {
        Self::raw(controller)
    }
}

impl fmt::Display for Contender {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.controller, if self.shielded { SHIELDED } else { "" })
    }
}

impl FromStr for Contender {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let (name, shielded) = match s.strip_suffix(SHIELDED) {
            Some(name) => (name, true),
            None => (s, false),
        };
        let controller = ControllerKind::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| {
                let names: Vec<String> = ControllerKind::ALL.iter().map(|k| k.name().to_owned()).collect();
                format!(
                    "unknown controller `{s}`: one of {}, each optionally with `{SHIELDED}`",
                    names.join(", ")
                )
            })?;
        Ok(Self { controller, shielded })
    }
}

impl Serialize for Contender {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Contender {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}
