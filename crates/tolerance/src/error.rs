//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong in this crate.
///
/// Every fallible function returns this type; nothing in the crate panics on
/// bad input and no routine silently returns NaN.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ToleranceError {
    /// A tolerance band was built without any component.
    #[error("the tolerance band has no components")]
    EmptyBand,
    /// A component's nominal value is NaN or infinite.
    #[error("component {index} ({name}): nominal value {value} is not finite")]
    NonFiniteNominal {
        /// Position of the component in the band.
        index: usize,
        /// Name of the component.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A component's half-width is negative, NaN or infinite.
    #[error("component {index} ({name}): half-width {value} must be finite and >= 0")]
    InvalidHalfWidth {
        /// Position of the component in the band.
        index: usize,
        /// Name of the component.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// Zero samples were requested.
    #[error("at least one sample is required")]
    ZeroSamples,
    /// A point set or generator of dimension zero was requested.
    #[error("the dimension must be at least 1")]
    ZeroDimensions,
    /// More dimensions than the generator supports.
    #[error("{requested} dimensions requested, at most {max} are supported")]
    TooManyDimensions {
        /// Requested dimension.
        requested: usize,
        /// Largest supported dimension.
        max: usize,
    },
    /// More points than the generator can produce without repeating.
    #[error("{requested} points requested, at most {max} are available")]
    TooManySamples {
        /// Requested number of points (first index + count).
        requested: u64,
        /// Largest number of points.
        max: u64,
    },
    /// Two pieces of data disagree about the dimension.
    #[error("dimension mismatch: expected {expected}, found {found}")]
    DimensionMismatch {
        /// The dimension that was expected.
        expected: usize,
        /// The dimension that was found.
        found: usize,
    },
    /// A coordinate of a point that must lie in the unit cube does not.
    #[error("point {point}, coordinate {coordinate}: {value} is not in [0, 1]")]
    OutsideUnitCube {
        /// Index of the point.
        point: usize,
        /// Index of the coordinate.
        coordinate: usize,
        /// The offending value.
        value: f64,
    },
    /// A metric value returned by an evaluation is NaN or infinite.
    #[error("sample {sample}: metric {name} = {value} is not finite")]
    NonFiniteMetric {
        /// Index of the sample.
        sample: usize,
        /// Name of the metric.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// The same constraint or metric name appears twice in one outcome.
    #[error("sample {sample}: name {name} appears more than once")]
    DuplicateName {
        /// Index of the sample.
        sample: usize,
        /// The repeated name.
        name: String,
    },
    /// A requested quantile level is not in [0, 1].
    #[error("quantile level {0} is not in [0, 1]")]
    InvalidQuantile(f64),
    /// A reference value for relative metrics is zero, NaN or infinite.
    #[error("reference value {value} for metric {name} must be finite and non-zero")]
    InvalidReference {
        /// Name of the metric.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A normal quantile for a confidence interval is not finite and > 0.
    #[error("normal quantile z = {0} must be finite and > 0")]
    InvalidZ(f64),
    /// A relative metric was requested for a name no sample reports.
    #[error("no sample reports a metric named {0}")]
    UnknownMetric(String),
    /// The data handed to a statistics routine is empty.
    #[error("no data to summarize")]
    EmptyData,
    /// A triangle given to the included-angle rule is degenerate or invalid.
    #[error("invalid triangle: {0}")]
    InvalidTriangle(String),
    /// A thread pool could not be created.
    #[error("thread pool: {0}")]
    ThreadPool(String),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, ToleranceError>;
