//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong in `wing-power`.
///
/// Every fallible function in the crate returns this type. Bad input is
/// reported here; nothing panics on it and nothing returns a silent NaN.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum WingPowerError {
    /// [`crate::PowerAccounting::Total`] needs the pitch's power, and the
    /// samples carry none ([`crate::CycleSamples::with_pitch_power`]).
    #[error("the total power needs the pitch's power series, and the aerodynamic model gave none")]
    MissingPitchPower,
    /// A parameter that must be strictly positive and finite is not.
    #[error("{name} must be positive and finite, got {value}")]
    NotPositive {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter lies outside its admissible closed interval (or is NaN).
    #[error("{name} = {value} lies outside [{min}, {max}]")]
    OutOfRange {
        /// Which parameter.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// Smallest admissible value.
        min: f64,
        /// Largest admissible value.
        max: f64,
    },
    /// The planform moments violate `r̂2³ ≤ r̂3³ ≤ r̂2²`, which every planform
    /// spanning radii in `[0, R]` satisfies (power-mean inequality and `r ≤ R`).
    #[error(
        "planform moments are inconsistent: need r2_hat^3 <= r3_hat^3 <= r2_hat^2, got r2_hat^2 = {r2_hat_squared}, r3_hat^3 = {r3_hat_cubed}"
    )]
    InconsistentMoments {
        /// The given `r̂2²`.
        r2_hat_squared: f64,
        /// The given `r̂3³`.
        r3_hat_cubed: f64,
    },
    /// A time series has too few samples (an empty one included).
    #[error("{name} has {found} samples, at least {needed} are needed")]
    TooFewSamples {
        /// Which series.
        name: &'static str,
        /// Minimum number of samples.
        needed: usize,
        /// Number of samples given.
        found: usize,
    },
    /// Two series (or a series and an output buffer) differ in length.
    #[error("{name} has {found} samples, expected {expected} (the length of the time series)")]
    LengthMismatch {
        /// Which series or buffer.
        name: &'static str,
        /// Length of the time series.
        expected: usize,
        /// Length found.
        found: usize,
    },
    /// A sample is NaN or infinite.
    #[error("{name}[{index}] is not finite ({value})")]
    NonFinite {
        /// Which series.
        name: &'static str,
        /// Index of the first bad sample.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The time samples do not increase strictly.
    #[error("time must increase strictly, but t[{index}] <= t[{}]", index - 1)]
    NonIncreasingTime {
        /// Index of the first sample not after its predecessor (always >= 1).
        index: usize,
    },
    /// The time samples are not uniformly spaced.
    #[error("time steps must be uniform: step {index} is {step}, the mean step is {expected}")]
    NonUniformTime {
        /// Index of the first step (`t[index+1] - t[index]`) off the mean step.
        index: usize,
        /// That step.
        step: f64,
        /// The mean step.
        expected: f64,
    },
    /// The samples do not span one flapping period `T̃ = 2 φ0 r̂2 r_a`.
    #[error(
        "the samples span a non-dimensional period of {found}, but one cycle is 2 phi0 r2_hat r_a = {expected} (check the units of phi0 and t)"
    )]
    PeriodMismatch {
        /// `T̃` implied by the amplitude and the planform.
        expected: f64,
        /// Period spanned by the samples.
        found: f64,
    },
    /// The sweep does not return to its start over the cycle.
    #[error(
        "the cycle is not closed: net sweep {net_sweep} against a total sweep of {total_sweep} (non-dimensional)"
    )]
    CycleNotClosed {
        /// `∫ Ω̃ dt̃` over the cycle.
        net_sweep: f64,
        /// `∫ |Ω̃| dt̃` over the cycle.
        total_sweep: f64,
    },
    /// The sweep covers less angle than the stated amplitude implies.
    #[error(
        "the sweep rate has cycle mean |Omega~| = {mean_abs_sweep_rate}, below 1: the data sweeps less than twice the stated amplitude per cycle"
    )]
    SweepBelowAmplitude {
        /// Cycle mean of `|Ω̃|` (exactly 1 for a stroke of the stated amplitude).
        mean_abs_sweep_rate: f64,
    },
    /// A design whose mean lift is not positive cannot be scaled to a target lift.
    #[error(
        "mean lift {mean_lift} N is not positive, so no frequency reaches a positive target lift"
    )]
    NonPositiveLift {
        /// The design's mean lift (or lift constant).
        mean_lift: f64,
    },
    /// A result overflowed to infinity or NaN (inputs finite but extreme).
    #[error("{quantity} is not finite: the inputs are finite but too large to combine")]
    NonFiniteResult {
        /// Which result.
        quantity: &'static str,
    },
}

/// Shorthand for `Result<T, WingPowerError>`.
pub type Result<T> = core::result::Result<T, WingPowerError>;

/// `value` if it is finite and > 0, else [`WingPowerError::NotPositive`].
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(WingPowerError::NotPositive { name, value })
    }
}

/// `value` if it lies in `[min, max]` (NaN never does).
pub(crate) fn in_range(name: &'static str, value: f64, min: f64, max: f64) -> Result<f64> {
    if value >= min && value <= max {
        Ok(value)
    } else {
        Err(WingPowerError::OutOfRange {
            name,
            value,
            min,
            max,
        })
    }
}

/// `value` if finite, else [`WingPowerError::NonFiniteResult`].
pub(crate) fn finite_result(quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(WingPowerError::NonFiniteResult { quantity })
    }
}
