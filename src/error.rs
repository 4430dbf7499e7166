//! The facade's error type.

use std::path::Path;

/// Everything that can go wrong in a flapmech workflow.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FlapError {
    /// Bad command-line arguments.
    #[error("usage: {0}")]
    Usage(String),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// JSON (de)serialization failed.
    #[error("json: {0}")]
    Json(#[from] serde_json::Error),
    /// CSV writing failed.
    #[error("csv: {0}")]
    Csv(String),
    /// A figure could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
}

impl FlapError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.display().to_string(),
            source,
        }
    }
}
