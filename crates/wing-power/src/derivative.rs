//! Finite-difference time derivatives of sampled histories.

use crate::cycle::{check_count, check_increasing, check_len, check_series};
#[cfg(doc)]
use crate::error::WingPowerError;
use crate::error::{Result, positive};

/// Periodic second-order central difference of uniformly spaced samples of
/// one half-open period: `out[i] = (v[i+1] - v[i-1]) / (2 step)`, indices
/// wrapping around.
///
/// Used to get `Ω̃'` from `Ω̃`. With this derivative the discrete inertial
/// power `Σ Ω̃_i Ω̃'_i` vanishes exactly (the sum telescopes), mirroring the
/// continuous result that inertial power averages to zero over a cycle.
///
/// # Errors
/// [`WingPowerError::TooFewSamples`] below 3 samples,
/// [`WingPowerError::LengthMismatch`] if `out` differs in length,
/// [`WingPowerError::NonFinite`], or [`WingPowerError::NotPositive`] for the step.
pub fn periodic_derivative(values: &[f64], step: f64, out: &mut [f64]) -> Result<()> {
    let n = values.len();
    check_count("values", n, 3)?;
    check_series("values", values, n)?;
    check_len("out", out.len(), n)?;
    let scale = 0.5 / positive("step", step)?;
    for (i, o) in out.iter_mut().enumerate() {
        let next = values[(i + 1) % n];
        let prev = values[(i + n - 1) % n];
        *o = (next - prev) * scale;
    }
    Ok(())
}

/// Second-order derivative of `values(time)` on any strictly increasing grid,
/// without assuming periodicity: three-point central formula inside, three-point
/// one-sided formulas at the ends. Exact for quadratics.
///
/// # Errors
/// [`WingPowerError::TooFewSamples`] below 3 samples,
/// [`WingPowerError::LengthMismatch`], [`WingPowerError::NonFinite`] or
/// [`WingPowerError::NonIncreasingTime`].
pub fn derivative(time: &[f64], values: &[f64], out: &mut [f64]) -> Result<()> {
    let n = time.len();
    check_count("time", n, 3)?;
    check_series("time", time, n)?;
    check_series("values", values, n)?;
    check_len("out", out.len(), n)?;
    check_increasing(time)?;
    for (i, o) in out.iter_mut().enumerate() {
        *o = derivative_at(time, values, i);
    }
    Ok(())
}

/// The three-point derivative at sample `i` of a checked grid (`len ≥ 3`).
pub(crate) fn derivative_at(time: &[f64], values: &[f64], i: usize) -> f64 {
    let n = time.len();
    // Lagrange weights of the parabola through three neighbours, evaluated at t_i.
    let j = i.clamp(1, n - 2);
    let (t0, t1, t2) = (time[j - 1], time[j], time[j + 1]);
    let (v0, v1, v2) = (values[j - 1], values[j], values[j + 1]);
    let t = time[i];
    let w0 = ((t - t1) + (t - t2)) / ((t0 - t1) * (t0 - t2));
    let w1 = ((t - t0) + (t - t2)) / ((t1 - t0) * (t1 - t2));
    let w2 = ((t - t0) + (t - t1)) / ((t2 - t0) * (t2 - t1));
    w0 * v0 + w1 * v1 + w2 * v2
}
