//! Descriptive statistics of a metric over the samples.

use serde::{Deserialize, Serialize};

use crate::error::{Result, ToleranceError};

/// One quantile of a sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quantile {
    /// Level in `[0, 1]` (0.5 is the median).
    pub level: f64,
    /// Value at that level.
    pub value: f64,
}

/// Mean, spread, range and quantiles of a list of finite values.
///
/// Conventions: `std_dev` is the sample standard deviation (divisor
/// `n − 1`, `0` for a single value); quantiles interpolate linearly between
/// order statistics at position `level · (n − 1)` (Hyndman–Fan type 7, the
/// default of `numpy.quantile` and of R).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Number of values.
    pub count: usize,
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub std_dev: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Requested quantiles, in the order requested.
    pub quantiles: Vec<Quantile>,
}

impl Summary {
    /// Summarizes `values` with the quantile `levels`.
    ///
    /// # Errors
    /// [`ToleranceError::EmptyData`] for no values,
    /// [`ToleranceError::NonFiniteMetric`] (sample = position, name empty)
    /// for a NaN or infinite value, [`ToleranceError::InvalidQuantile`] for
    /// a level outside `[0, 1]`.
    pub fn from_values(values: &[f64], levels: &[f64]) -> Result<Self> {
        if values.is_empty() {
            return Err(ToleranceError::EmptyData);
        }
        if let Some((sample, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(ToleranceError::NonFiniteMetric {
                sample,
                name: String::new(),
                value,
            });
        }
        if let Some(&level) = levels.iter().find(|l| !(0.0..=1.0).contains(*l)) {
            return Err(ToleranceError::InvalidQuantile(level));
        }
        let n = values.len();
        let mean = neumaier_sum(values.iter().copied()) / n as f64;
        let std_dev = if n > 1 {
            let ss = neumaier_sum(values.iter().map(|&v| (v - mean) * (v - mean)));
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let quantiles = levels
            .iter()
            .map(|&level| Quantile {
                level,
                value: quantile_sorted(&sorted, level),
            })
            .collect();
        Ok(Self {
            count: n,
            mean,
            std_dev,
            min: sorted[0],
            max: sorted[n - 1],
            quantiles,
        })
    }

    /// The value at quantile `level`, if it was requested.
    #[must_use]
    pub fn quantile(&self, level: f64) -> Option<f64> {
        self.quantiles
            .iter()
            .find(|q| q.level == level)
            .map(|q| q.value)
    }
}

/// Type-7 quantile of ascending, non-empty, finite data; `level` in [0, 1].
fn quantile_sorted(sorted: &[f64], level: f64) -> f64 {
    let h = level * (sorted.len() - 1) as f64;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    let frac = h - lo as f64;
    sorted[lo] + frac * (sorted[hi] - sorted[lo])
}

/// Compensated summation: the report should not depend on how large the
/// metric's offset is relative to its spread.
fn neumaier_sum(values: impl Iterator<Item = f64>) -> f64 {
    let mut sum = 0.0f64;
    let mut comp = 0.0f64;
    for v in values {
        let t = sum + v;
        if sum.abs() >= v.abs() {
            comp += (sum - t) + v;
        } else {
            comp += (v - t) + sum;
        }
        sum = t;
    }
    sum + comp
}
