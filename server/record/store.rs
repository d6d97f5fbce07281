//! The console's recordings directory: where each session's `.rrd` goes, and what
//! `GET /api/recordings` lists and serves. Only names this store made up (or that look like
//! them) are ever opened, so no request can reach outside the directory; and only files that
//! are what the server writes — regular files (no symlink, no second hard link), owned by the
//! server's user, beginning with Rerun's file header — are listed or served, so a link or a
//! foreign file planted in the directory is never handed out, nor one without a header yet (a
//! file just created, or one whose write failed at once). Each session's file is created
//! exclusively, so two servers on one directory never write the same file. The directory is
//! kept under a size limit: each new session's file deletes the oldest finished recordings
//! until the rest fit, never one being written.

use std::collections::BTreeSet;
use std::fs::Metadata;
use std::io::{Read, Seek, SeekFrom};
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;

use crate::sync::lock;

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

/// How every `.rrd` file begins (Rerun's stream header: magic and version).
const RRD_MAGIC: &[u8; 4] = b"RRF2";

/// The user this server runs as.
fn server_uid() -> u32 {
    // SAFETY: geteuid has no preconditions and cannot fail.
    unsafe { libc::geteuid() }
}

/// Whether `meta` (from `symlink_metadata`) is a file this server could have written.
fn is_ours(meta: &Metadata) -> bool {
    meta.file_type().is_file() && meta.nlink() == 1 && meta.uid() == server_uid()
}

/// Opens `path` for reading without following a symlink (nor blocking on a FIFO), if it is one
/// of ours and begins with the Rerun header (a file just created has no header yet; it is not
/// served until it has).
fn open_ours(path: &Path) -> std::io::Result<Option<std::fs::File>> {
    let mut file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NOFOLLOW | libc::O_NONBLOCK)
        .open(path)?;
    if !is_ours(&file.metadata()?) {
        return Ok(None);
    }
    let mut magic = [0u8; 4];
    if file.read_exact(&mut magic).is_err() || &magic != RRD_MAGIC {
        return Ok(None);
    }
    file.seek(SeekFrom::Start(0))?;
    Ok(Some(file))
}

/// The directory's size limit by default (`serve --recordings-max-mb`): 2 GiB, about 800
/// four-lane sessions of a minute.
pub const DEFAULT_MAX_MB: u64 = 2048;

/// A directory of recordings.
#[derive(Debug, Clone)]
pub struct RecordingStore {
    dir: PathBuf,
    max_bytes: u64,
    /// The files sessions are writing now: never deleted to make room.
    writing: Arc<Mutex<BTreeSet<PathBuf>>>,
}

/// A session's file, marked as being written for as long as this lives.
#[derive(Debug)]
pub struct SessionFile {
    path: PathBuf,
    writing: Arc<Mutex<BTreeSet<PathBuf>>>,
}

impl SessionFile {
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for SessionFile {
    fn drop(&mut self) {
        lock(&self.writing).remove(&self.path);
    }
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
    /// Uses `dir`, creating it if needed, kept under [`DEFAULT_MAX_MB`].
    pub fn open(dir: &Path) -> std::io::Result<Self> {
        std::fs::create_dir_all(dir)?;
        Ok(Self {
            dir: dir.to_owned(),
            max_bytes: DEFAULT_MAX_MB * 1024 * 1024,
            writing: Arc::default(),
        })
    }

    /// The same store kept under `mb` MiB.
    pub fn with_max_mb(mut self, mb: u64) -> Self {
        self.max_bytes = mb.saturating_mul(1024 * 1024);
        self
    }

    /// Deletes the oldest recordings not being written until the rest fit the size limit, and
    /// files without a header that nothing writes (a failed start). Returns what was deleted.
    fn prune(&self) -> Vec<String> {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return Vec::new();
        };
        let writing = lock(&self.writing).clone();
        let mut files: Vec<(u64, SystemTime, String, PathBuf)> = entries
            .filter_map(Result::ok)
            .filter_map(|entry| {
                let name = entry.file_name().into_string().ok()?;
                let meta = entry.metadata().ok()?;
                (valid_name(&name) && is_ours(&meta)).then(|| {
                    let modified = meta.modified().unwrap_or(UNIX_EPOCH);
                    (meta.len(), modified, name, entry.path())
                })
            })
            .collect();
        let mut total: u64 = files.iter().map(|f| f.0).sum();
        files.sort_by(|a, b| a.1.cmp(&b.1).then(a.2.cmp(&b.2)));
        let mut deleted = Vec::new();
        for (bytes, _, name, path) in files {
            if writing.contains(&path) {
                continue;
            }
            let headless = matches!(open_ours(&path), Ok(None));
            if total <= self.max_bytes && !headless {
                continue;
            }
            match std::fs::remove_file(&path) {
                Ok(()) => {
                    total = total.saturating_sub(bytes);
                    deleted.push(name);
                }
                Err(e) => tracing::warn!(
                    "{}: cannot delete it to keep the recordings under their limit: {e}",
                    path.display()
                ),
            }
        }
        deleted
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Creates the file session `id`, started now, is recorded in: `session-STAMP-ID.rrd`, or
    /// `session-STAMP-ID-N.rrd` when another server took that name. Created exclusively, so no
    /// two sessions ever write one file, and never through a link planted in the directory;
    /// then the oldest finished recordings are deleted until the directory fits its limit.
    pub fn create_session_file(&self, id: u64) -> std::io::Result<SessionFile> {
        let path = self.create_exclusively(id)?;
        lock(&self.writing).insert(path.clone());
        let file = SessionFile {
            path,
            writing: self.writing.clone(),
        };
        let deleted = self.prune();
        if !deleted.is_empty() {
            tracing::info!(
                "deleted {} recording(s) to keep {} under {} MiB: {}",
                deleted.len(),
                self.dir.display(),
                self.max_bytes / (1024 * 1024),
                deleted.join(", ")
            );
        }
        Ok(file)
    }

    fn create_exclusively(&self, id: u64) -> std::io::Result<PathBuf> {
        let now = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
        let stem = format!("session-{}-{id}", utc_stamp(now));
        for n in 1..=1000 {
            let name = if n == 1 {
                format!("{stem}.rrd")
            } else {
                format!("{stem}-{n}.rrd")
            };
            let path = self.dir.join(name);
            match std::fs::OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(_) => return Ok(path),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(e),
            }
        }
        Err(std::io::Error::other(format!(
            "1000 files named {stem}*.rrd exist already"
        )))
    }

    /// The recordings in the directory that can be read, newest first.
    pub fn list(&self) -> Vec<RecordingEntry> {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return Vec::new();
        };
        let mut list: Vec<RecordingEntry> = entries
            .filter_map(Result::ok)
            .filter_map(|entry| {
                let name = entry.file_name().into_string().ok()?;
                // `DirEntry::metadata` does not follow symlinks.
                let meta = entry.metadata().ok()?;
                // A file with no header yet (just created, or failed at once) is no download.
                let readable = || matches!(open_ours(&entry.path()), Ok(Some(_)));
                (valid_name(&name) && is_ours(&meta) && readable()).then(|| RecordingEntry {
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

    /// Recording `name`, opened for reading, if it is one of ours (see the module's comment).
    pub fn open_recording(&self, name: &str) -> Result<std::fs::File, StoreError> {
        if !valid_name(name) {
            return Err(StoreError::BadName(name.to_owned()));
        }
        match open_ours(&self.dir.join(name)) {
            Ok(Some(file)) => Ok(file),
            _ => Err(StoreError::NotFound(name.to_owned())),
        }
    }
}
