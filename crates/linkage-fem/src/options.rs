//! Simulation options: stiffnesses, step count, solver and classification limits.

use serde::{Deserialize, Serialize};

use crate::error::ModelError;

/// Stiffness parameters of the FEM (paper §Optimization constraints; only
/// their ratios matter).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stiffness {
    /// Soft input spring K_in.
    pub k_in: f64,
    /// Stiff output spring K_out (locked state only).
    pub k_out: f64,
    /// Ternary angle spring K_tern.
    pub k_tern: f64,
    /// Axial truss stiffness G = E A₀.
    pub g: f64,
}

impl Default for Stiffness {
    fn default() -> Self {
        Stiffness {
            k_in: 1.0,
            k_out: 1e8,
            k_tern: 1e8,
            g: 1e9,
        }
    }
}

/// Sense in which the crank is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrankDirection {
    /// Counter-clockwise (θ increasing), the default.
    #[default]
    Ccw,
    /// Clockwise (θ decreasing).
    Cw,
}

/// Options of [`crate::simulate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimOptions {
    /// Crank steps per revolution M (default 360, see docs/conventions).
    pub steps: usize,
    /// FEM stiffnesses.
    pub stiffness: Stiffness,
    /// Crank direction.
    pub direction: CrankDirection,
    /// Newton iteration cap per solve.
    pub max_iterations: usize,
    /// Residual acceptance floor as a multiple of `ε · max(G, K_tern) · L`
    /// (round-off in the stiff members sets this floor, not the load).
    pub residual_factor: f64,
    /// Largest relative rigid-length (and absolute ternary-angle) drift accepted.
    pub max_length_drift: f64,
    /// Largest accepted lag (rad) of the crank behind its spring's rest angle.
    pub max_crank_lag: f64,
    /// FTI below this counts as a singular (non-transmitting) position.
    pub min_fti: f64,
    /// A step moving a node more than this factor times the previous step's
    /// motion (plus `2 |Δθ| L`) is a branch jump.
    pub jump_factor: f64,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            steps: 360,
            stiffness: Stiffness::default(),
            direction: CrankDirection::Ccw,
            max_iterations: 30,
            residual_factor: 0.125,
            max_length_drift: 1e-6,
            max_crank_lag: 1e-3,
            min_fti: 1e-4,
            jump_factor: 6.0,
        }
    }
}

impl SimOptions {
    /// Sets the number of crank steps M.
    #[must_use]
    pub fn with_steps(mut self, steps: usize) -> Self {
        self.steps = steps;
        self
    }
    /// Sets the stiffnesses.
    #[must_use]
    pub fn with_stiffness(mut self, stiffness: Stiffness) -> Self {
        self.stiffness = stiffness;
        self
    }
    /// Sets the crank direction.
    #[must_use]
    pub fn with_direction(mut self, direction: CrankDirection) -> Self {
        self.direction = direction;
        self
    }

    pub(crate) fn check(&self) -> Result<(), ModelError> {
        let s = self.stiffness;
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if self.steps < 8 || self.steps > 1_000_000 {
            return Err(ModelError::BadOption("steps must be in 8..=1e6"));
        }
        if !(pos(s.k_in) && pos(s.k_out) && pos(s.k_tern) && pos(s.g)) {
            return Err(ModelError::BadOption(
                "stiffnesses must be finite and positive",
            ));
        }
        if self.max_iterations == 0 {
            return Err(ModelError::BadOption("max_iterations must be positive"));
        }
        if !(pos(self.residual_factor)
            && pos(self.max_length_drift)
            && pos(self.max_crank_lag)
            && self.min_fti.is_finite()
            && self.min_fti >= 0.0
            && pos(self.jump_factor))
        {
            return Err(ModelError::BadOption("limits must be finite and positive"));
        }
        Ok(())
    }
}
