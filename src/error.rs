//! The facade's error type.

use std::path::Path;

/// Everything that can go wrong in a flapmech workflow.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FlapError {
    /// Bad command-line arguments.
    #[error("usage: {0}")]
    Usage(String),
    /// An invalid configuration or design vector.
    #[error("configuration: {0}")]
    Config(String),
    /// A design could not be evaluated.
    #[error("evaluation: {0}")]
    Evaluation(String),
    /// The mechanism model or its simulation failed.
    #[error("mechanism: {0}")]
    Mechanism(#[from] linkage_fem::ModelError),
    /// The aerodynamic solver failed.
    #[error("aerodynamics: {0}")]
    Uvlm(#[from] uvlm2d::UvlmError),
    /// The lift/power model failed.
    #[error("wing power: {0}")]
    WingPower(#[from] wing_power::WingPowerError),
    /// The search failed.
    #[error("search: {0}")]
    Search(#[from] moo_search::MooError),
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
