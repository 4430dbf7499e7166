//! Shared helpers: synthetic cycles built from closed-form kinematics.
#![allow(dead_code, unreachable_pub)]

use std::f64::consts::{FRAC_PI_2, TAU};

/// One half-open cycle of a harmonic sweep `Ω̃ = (π/2) sin(2π t̃/T̃ + phase)`,
/// whose cycle mean of |Ω̃| is exactly 1 (a stroke of the stated amplitude).
pub struct Harmonic {
    pub t: Vec<f64>,
    pub sweep: Vec<f64>,
    pub accel: Vec<f64>,
}

pub fn harmonic(period: f64, n: usize, phase: f64) -> Harmonic {
    let w = TAU / period;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * period / n as f64).collect();
    let sweep = t
        .iter()
        .map(|&t| FRAC_PI_2 * (w * t + phase).sin())
        .collect();
    let accel = t
        .iter()
        .map(|&t| FRAC_PI_2 * w * (w * t + phase).cos())
        .collect();
    Harmonic { t, sweep, accel }
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
