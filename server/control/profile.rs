//! Whose cost the shared controllers optimise: the paper's, or the operator's (issue 37). One
//! word that the setup, the registry, the policies' files and the console's sessions carry.

use serde::{Deserialize, Serialize};

/// Whose cost the shared controllers optimise (issue 37).
///
/// `paper` is the paper's, eqs. (26)–(29) and (36)–(38) with Table 1's weights: what reproduces
/// its Tables 2–3, the default offline (`run`, `eval`, `train`, `bench`). `teleop` is the
/// operator's: tracking first, so that the arm follows the hand wherever that is safe and only
/// the obstacles hold it back; the default of the console's live sessions and of real arms.
/// Every J_n is scored with the paper's reward (26) in either, so that the profiles compare.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Profile {
    #[default]
    Paper,
    Teleop,
}

impl Profile {
    pub fn name(self) -> &'static str {
        match self {
            Profile::Paper => "paper",
            Profile::Teleop => "teleop",
        }
    }
}

impl std::fmt::Display for Profile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Profile {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "paper" => Ok(Profile::Paper),
            "teleop" => Ok(Profile::Teleop),
            _ => Err(format!("unknown profile `{s}` (expected paper or teleop)")),
        }
    }
}
