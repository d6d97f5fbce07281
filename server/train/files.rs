//! The files of a training run: a checkpoint is a directory holding the parts of a
//! [`TrainerCheckpoint`] under their names, a policy a directory holding its two files. `control/`
//! makes and reads the bytes; this is where they meet the disk.

use std::path::{Path, PathBuf};

use crate::control::naf::network::{NETWORKS_PART, OPTIMIZER_PART};
use crate::control::naf::replay::REPLAY_PART;
use crate::control::naf::trainer::{AVERAGE_PART, STATE_PART};
use crate::control::naf::{
    CheckpointError, POLICY_CONFIG_FILE, POLICY_WEIGHTS_FILE, Policy, PolicyBytes, PolicyError, TrainerCheckpoint,
};

/// Why a training run's files could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum FilesError {
    #[error("cannot write {path}: {source}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("cannot read {path}: {source}")]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("checkpoint {dir}: {source}")]
    Checkpoint {
        dir: String,
        #[source]
        source: CheckpointError,
    },
    #[error(transparent)]
    Policy(#[from] PolicyError),
}

fn write(path: PathBuf, bytes: &[u8]) -> Result<(), FilesError> {
    std::fs::write(&path, bytes).map_err(|source| FilesError::Write {
        path: path.display().to_string(),
        source,
    })
}

fn create_dir(dir: &Path) -> Result<(), FilesError> {
    std::fs::create_dir_all(dir).map_err(|source| FilesError::Write {
        path: dir.display().to_string(),
        source,
    })
}

fn read(path: PathBuf) -> Result<Vec<u8>, FilesError> {
    std::fs::read(&path).map_err(|source| FilesError::Read {
        path: path.display().to_string(),
        source,
    })
}

/// Writes `policy` into `dir` (created if needed) as [`POLICY_CONFIG_FILE`] and
/// [`POLICY_WEIGHTS_FILE`], the files `config::load_policy` reads.
pub fn write_policy(dir: &Path, policy: &Policy) -> Result<(), FilesError> {
    write_policy_bytes(dir, &policy.to_bytes()?)
}

fn write_policy_bytes(dir: &Path, files: &PolicyBytes) -> Result<(), FilesError> {
    create_dir(dir)?;
    write(dir.join(POLICY_WEIGHTS_FILE), &files.weights)?;
    write(dir.join(POLICY_CONFIG_FILE), files.config.as_bytes())
}

/// Writes a checkpoint into `dir` (created if needed), one file per part.
pub fn write_checkpoint(dir: &Path, checkpoint: &TrainerCheckpoint) -> Result<(), FilesError> {
    create_dir(dir)?;
    write(dir.join(NETWORKS_PART), &checkpoint.networks)?;
    write(dir.join(OPTIMIZER_PART), &checkpoint.optimizer)?;
    write(dir.join(REPLAY_PART), &checkpoint.replay)?;
    if let Some(average) = &checkpoint.average {
        write_policy_bytes(&dir.join(AVERAGE_PART), average)?;
    }
    let state = serde_json::to_string(&checkpoint.state).map_err(|e| FilesError::Checkpoint {
        dir: dir.display().to_string(),
        source: CheckpointError::new(STATE_PART, e),
    })?;
    write(dir.join(STATE_PART), state.as_bytes())
}

/// Reads what [`write_checkpoint`] wrote.
pub fn read_checkpoint(dir: &Path) -> Result<TrainerCheckpoint, FilesError> {
    let state = serde_json::from_slice(&read(dir.join(STATE_PART))?).map_err(|e| FilesError::Checkpoint {
        dir: dir.display().to_string(),
        source: CheckpointError::new(STATE_PART, e),
    })?;
    let average_dir = dir.join(AVERAGE_PART);
    let average = if average_dir.is_dir() {
        let config = read(average_dir.join(POLICY_CONFIG_FILE))?;
        Some(PolicyBytes {
            config: String::from_utf8(config).map_err(|_| FilesError::Checkpoint {
                dir: dir.display().to_string(),
                source: CheckpointError::new(AVERAGE_PART, format!("{POLICY_CONFIG_FILE} is not UTF-8")),
            })?,
            weights: read(average_dir.join(POLICY_WEIGHTS_FILE))?,
        })
    } else {
        None
    };
    Ok(TrainerCheckpoint {
        state,
        networks: read(dir.join(NETWORKS_PART))?,
        optimizer: read(dir.join(OPTIMIZER_PART))?,
        replay: read(dir.join(REPLAY_PART))?,
        average,
    })
}
