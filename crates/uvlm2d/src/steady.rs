//! Steady lumped-vortex solution of a flat plate (the starting point of any
//! UVLM and an exact oracle: Γ = π U c sin α for any panel count).

use std::f64::consts::TAU;

use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use serde::{Deserialize, Serialize};

use crate::error::UvlmError;

/// Steady flat plate at angle of attack α in a unit stream, no wake (the
/// starting vortex is at infinity).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyPlate {
    /// Panel circulations from LE to TE (counter-clockwise positive, for a
    /// plate moving in +X).
    pub gamma: Vec<f64>,
    /// Total circulation Σ Γ_j.
    pub circulation: f64,
    /// Kutta–Joukowski lift coefficient 2Γ (normal to the stream).
    pub c_l: f64,
    /// Pressure normal-force coefficient 2Γ cos α.
    pub c_n: f64,
    /// Centre of pressure, fraction of chord from the LE (each panel's load
    /// acts at its lumped vortex).
    pub x_cp: f64,
}

/// Solves the steady lumped-vortex flat plate with `panels` panels at angle
/// `alpha` (radians).
pub fn steady_flat_plate(panels: usize, alpha: f64) -> Result<SteadyPlate, UvlmError> {
    if panels == 0 {
        return Err(UvlmError::ZeroPanels);
    }
    if !alpha.is_finite() {
        return Err(UvlmError::InvalidParameter {
            name: "alpha",
            value: alpha,
            reason: "must be finite",
        });
    }
    let n = panels;
    let d = 1.0 / n as f64;
    let a = Mat::<f64>::from_fn(n, n, |j, i| {
        1.0 / (TAU * ((i as f64 + 0.25) * d - (j as f64 + 0.75) * d))
    });
    let inv = a.partial_piv_lu().inverse();
    // Plate moving at unit speed in +X: body normal velocity −sin α.
    let gamma: Vec<f64> = (0..n)
        .map(|j| (0..n).map(|i| inv[(j, i)] * -alpha.sin()).sum())
        .collect();
    let circulation: f64 = gamma.iter().sum();
    let moment: f64 = gamma
        .iter()
        .enumerate()
        .map(|(i, g)| g * (i as f64 + 0.25) * d)
        .sum();
    Ok(SteadyPlate {
        x_cp: moment / circulation,
        c_l: 2.0 * circulation,
        c_n: 2.0 * circulation * alpha.cos(),
        circulation,
        gamma,
    })
}
