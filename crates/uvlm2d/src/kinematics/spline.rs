//! Periodic cubic spline on a uniform grid, with exact derivative and integral.

use serde::{Deserialize, Serialize};

use crate::error::UvlmError;

/// Interpolating cubic spline through `M` uniform samples of one period,
/// periodic in value, slope and curvature (so the derivative used for Ω̃' is
/// continuous). Evaluation, derivative and integral are exact for the spline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PeriodicSpline {
    period: f64,
    h: f64,
    y: Vec<f64>,
    /// Second derivatives at the knots.
    m: Vec<f64>,
    /// Integral from 0 to knot i (length M + 1).
    cumulative: Vec<f64>,
}

impl PeriodicSpline {
    /// Builds the spline through `samples[i]` at `t_i = i·period/M`,
    /// `i = 0..M` (the sample at `t = period` is the first one again and must
    /// not be repeated).
    pub fn new(period: f64, samples: &[f64]) -> Result<Self, UvlmError> {
        let n = samples.len();
        if n < 4 {
            return Err(UvlmError::TooFewSamples(n));
        }
        if let Some(index) = samples.iter().position(|v| !v.is_finite()) {
            return Err(UvlmError::NonFiniteSample { index });
        }
        if !(period.is_finite() && period > 0.0) {
            return Err(UvlmError::InvalidParameter {
                name: "period",
                value: period,
                reason: "must be finite and > 0",
            });
        }
        let h = period / n as f64;
        let rhs: Vec<f64> = (0..n)
            .map(|i| {
                let prev = samples[(i + n - 1) % n];
                let next = samples[(i + 1) % n];
                6.0 * (next - 2.0 * samples[i] + prev) / (h * h)
            })
            .collect();
        let m = solve_cyclic_141(&rhs);
        let mut cumulative = Vec::with_capacity(n + 1);
        let mut acc = 0.0;
        cumulative.push(0.0);
        for i in 0..n {
            let j = (i + 1) % n;
            acc += h * (samples[i] + samples[j]) / 2.0 - h * h * h * (m[i] + m[j]) / 24.0;
            cumulative.push(acc);
        }
        Ok(Self {
            period,
            h,
            y: samples.to_vec(),
            m,
            cumulative,
        })
    }

    /// The period.
    #[must_use]
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The samples the spline interpolates.
    #[must_use]
    pub fn samples(&self) -> &[f64] {
        &self.y
    }

    /// Mean value over one period (exact for the spline).
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.cumulative[self.y.len()] / self.period
    }

    fn locate(&self, t: f64) -> (usize, f64, f64) {
        let n = self.y.len();
        let cycles = (t / self.period).floor();
        let tau = t - cycles * self.period;
        let i = ((tau / self.h) as usize).min(n - 1);
        let s = (tau - i as f64 * self.h).clamp(0.0, self.h);
        (i, s, cycles)
    }

    /// Value, first derivative and integral from 0 to `t` (any real `t`).
    #[must_use]
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let n = self.y.len();
        let (i, s, cycles) = self.locate(t);
        let j = (i + 1) % n;
        let h = self.h;
        let r = h - s;
        let (mi, mj) = (self.m[i], self.m[j]);
        let a = self.y[i] / h - mi * h / 6.0;
        let b = self.y[j] / h - mj * h / 6.0;
        let value = mi * r * r * r / (6.0 * h) + mj * s * s * s / (6.0 * h) + a * r + b * s;
        let slope = -mi * r * r / (2.0 * h) + mj * s * s / (2.0 * h) - a + b;
        let h4 = h * h * h * h;
        let partial = mi * (h4 - r * r * r * r) / (24.0 * h)
            + mj * s * s * s * s / (24.0 * h)
            + a * (h * s - s * s / 2.0)
            + b * s * s / 2.0;
        let integral = cycles * self.cumulative[n] + self.cumulative[i] + partial;
        (value, slope, integral)
    }
}

/// Solves the cyclic system `m[i-1] + 4 m[i] + m[i+1] = r[i]` (Sherman–Morrison
/// on the Thomas algorithm; the matrix is strictly diagonally dominant).
fn solve_cyclic_141(r: &[f64]) -> Vec<f64> {
    let n = r.len();
    // Corner entries alpha = A[n-1][0] = 1 and beta = A[0][n-1] = 1.
    let gamma = -4.0;
    let mut diag = vec![4.0; n];
    diag[0] -= gamma;
    diag[n - 1] -= 1.0 / gamma;
    let x = thomas(&diag, r);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = 1.0;
    let z = thomas(&diag, &u);
    let fact = (x[0] + x[n - 1] / gamma) / (1.0 + z[0] + z[n - 1] / gamma);
    x.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect()
}

/// Tridiagonal solve with unit off-diagonals.
fn thomas(diag: &[f64], r: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    c[0] = 1.0 / diag[0];
    d[0] = r[0] / diag[0];
    for i in 1..n {
        let den = diag[i] - c[i - 1];
        c[i] = 1.0 / den;
        d[i] = (r[i] - d[i - 1]) / den;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = d[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = d[i] - c[i] * x[i + 1];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_smooth_periodic_function_and_its_calculus() {
        // Oracle: sin has known derivative and integral; a cubic spline on
        // 200 knots is accurate to O(h^4) in value.
        let period = 3.0;
        let w = std::f64::consts::TAU / period;
        let m = 200;
        let ys: Vec<f64> = (0..m)
            .map(|i| (w * i as f64 * period / m as f64).sin() + 0.3)
            .collect();
        let s = PeriodicSpline::new(period, &ys).unwrap();
        for k in 0..97 {
            let t = -2.0 + 0.1237 * k as f64;
            let (v, d, int) = s.eval(t);
            assert!((v - (w * t).sin() - 0.3).abs() < 1e-7);
            assert!((d - w * (w * t).cos()).abs() < 1e-4);
            let exact = (1.0 - (w * t).cos()) / w + 0.3 * t;
            assert!((int - exact).abs() < 1e-7, "{t}: {int} vs {exact}");
        }
        assert!((s.mean() - 0.3).abs() < 1e-9);
    }

    #[test]
    fn interpolates_the_knots_exactly() {
        let ys = [1.0, -2.0, 0.5, 3.0, 0.0];
        let s = PeriodicSpline::new(5.0, &ys).unwrap();
        for (i, y) in ys.iter().enumerate() {
            assert!((s.eval(i as f64).0 - y).abs() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_samples() {
        assert_eq!(
            PeriodicSpline::new(1.0, &[1.0, 2.0, 3.0]),
            Err(UvlmError::TooFewSamples(3))
        );
        assert_eq!(
            PeriodicSpline::new(1.0, &[1.0, 2.0, f64::NAN, 3.0]),
            Err(UvlmError::NonFiniteSample { index: 2 })
        );
    }
}
