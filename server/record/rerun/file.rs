//! The one `.rrd` file several recordings write into, and its sink.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use re_sdk::log::LogMsg;
use re_sdk::sink::{FileSink, LogSink, SinkFlushError};

use crate::record::RecordError;

/// One `.rrd` file that several recordings may write into (the file sink is shared; the file
/// is finished, with its footer, when the last of them is dropped).
#[derive(Clone)]
pub struct SharedFile {
    pub(super) sink: Arc<FileSink>,
    pub(super) path: PathBuf,
    pub(super) blueprint_sent: Arc<AtomicBool>,
}

impl SharedFile {
    pub fn create(path: &Path) -> Result<Self, RecordError> {
        let sink = FileSink::new(path).map_err(|e| RecordError::Create {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        Ok(Self {
            sink: Arc::new(sink),
            path: path.to_owned(),
            blueprint_sent: Arc::new(AtomicBool::new(false)),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// What a recording stream writes through: the shared file.
pub(super) struct SharedSink(pub(super) Arc<FileSink>);

impl LogSink for SharedSink {
    fn send(&self, msg: LogMsg) {
        self.0.send(msg);
    }

    fn flush_blocking(&self, timeout: Duration) -> Result<(), SinkFlushError> {
        self.0
            .flush_blocking(timeout)
            .map_err(|e| SinkFlushError::failed(e.to_string()))
    }
}
