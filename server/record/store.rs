//! The console's recordings directory: where each session's `.rrd` goes, and what
//! `GET /api/recordings` lists and serves. Only names this store made up (or that look like
//! them) are ever opened, so no request can reach outside the directory.

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;

/// A recording file, as listed to clients.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordingEntry {
    pub name: String,
    pub bytes: u64,
    /// Last modification, seconds since the Unix epoch.
    pub modified_unix_s: u64,
}

/// Why a recording cannot be served.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum StoreError {
    #[error("`{0}` is not a recording name (letters, digits, `-`, `_`, `.`, ending in `.rrd`)")]
    BadName(String),
    #[error("no recording named `{0}`")]
    NotFound(String),
}

/// A directory of recordings.
#[derive(Debug, Clone)]
pub struct RecordingStore {
    dir: PathBuf,
}

/// A name the store accepts: a plain file name of safe characters ending in `.rrd`.
fn valid_name(name: &str) -> bool {
    name.len() <= 200
        && name.ends_with(".rrd")
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// `YYYYMMDD-HHMMSS` (UTC) of a Unix time, for file names that sort by time.
pub fn utc_stamp(unix_s: u64) -> String {
    let days = (unix_s / 86_400) as i64;
    let secs = unix_s % 86_400;
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}{month:02}{day:02}-{:02}{:02}{:02}",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

impl RecordingStore {
    /// Uses `dir`, creating it if needed.
    pub fn open(dir: &Path) -> std::io::Result<Self> {
        std::fs::create_dir_all(dir)?;
        Ok(Self { dir: dir.to_owned() })
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Where session `id`, started now, is recorded.
    pub fn session_path(&self, id: u64) -> PathBuf {
        let now = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
        self.dir.join(format!("session-{}-{id}.rrd", utc_stamp(now)))
    }

    /// The recordings in the directory, newest first.
    pub fn list(&self) -> Vec<RecordingEntry> {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return Vec::new();
        };
        let mut list: Vec<RecordingEntry> = entries
            .filter_map(Result::ok)
            .filter_map(|entry| {
                let name = entry.file_name().into_string().ok()?;
                let meta = entry.metadata().ok()?;
                (valid_name(&name) && meta.is_file()).then(|| RecordingEntry {
                    name,
                    bytes: meta.len(),
                    modified_unix_s: meta
                        .modified()
                        .ok()
                        .and_then(|m| m.duration_since(UNIX_EPOCH).ok())
                        .map_or(0, |d| d.as_secs()),
                })
            })
            .collect();
        list.sort_by(|a, b| b.modified_unix_s.cmp(&a.modified_unix_s).then(b.name.cmp(&a.name)));
        list
    }

    /// The file of recording `name`, if it is one of ours and exists.
    pub fn path_of(&self, name: &str) -> Result<PathBuf, StoreError> {
        if !valid_name(name) {
            return Err(StoreError::BadName(name.to_owned()));
        }
        let path = self.dir.join(name);
        if path.is_file() {
            Ok(path)
        } else {
            Err(StoreError::NotFound(name.to_owned()))
        }
    }
}
