//! Solver settings.

use crate::error::Ns2dError;
use serde::{Deserialize, Serialize};

/// Grid, time step and fluid properties of a simulation.
///
/// Lengths are in the body's units and times in the motion's. The grid has
/// `n_theta` nodes around the body and `n_mu` intervals out to `far_radius`
/// body lengths from its centre, uniform in the map's coordinates (so the
/// radial spacing grows in proportion to the distance far away).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverConfig {
    /// Nodes around the body (even, ≥ 16).
    pub n_theta: usize,
    /// Intervals from the body to the outer boundary (≥ 8).
    pub n_mu: usize,
    /// Outer boundary, in body lengths from the centre (> 1).
    pub far_radius: f64,
    /// Kinematic viscosity ν.
    pub viscosity: f64,
    /// Fluid density ρ (forces scale with it).
    pub density: f64,
    /// The fixed time step.
    pub time_step: f64,
    /// The advective Courant number at which a step is refused.
    pub courant_limit: f64,
}

impl SolverConfig {
    /// Settings for kinematic viscosity `viscosity` and time step
    /// `time_step`, on a 256 × 160 grid reaching 30 body lengths, ρ = 1,
    /// refusing steps above Courant number 0.75 (Adams–Bashforth 3 is
    /// stable for central advection up to about 0.72).
    pub fn new(viscosity: f64, time_step: f64) -> Self {
        Self {
            n_theta: 256,
            n_mu: 160,
            far_radius: 30.0,
            viscosity,
            density: 1.0,
            time_step,
            courant_limit: 0.75,
        }
    }

    /// The grid's size: nodes around the body and intervals outwards.
    #[must_use]
    pub fn with_grid(mut self, n_theta: usize, n_mu: usize) -> Self {
        self.n_theta = n_theta;
        self.n_mu = n_mu;
        self
    }

    /// The outer boundary's distance, in body lengths.
    #[must_use]
    pub fn with_far_radius(mut self, far_radius: f64) -> Self {
        self.far_radius = far_radius;
        self
    }

    /// The fluid density.
    #[must_use]
    pub fn with_density(mut self, density: f64) -> Self {
        self.density = density;
        self
    }

    /// The time step.
    #[must_use]
    pub fn with_time_step(mut self, time_step: f64) -> Self {
        self.time_step = time_step;
        self
    }

    /// The Courant number at which a step is refused.
    #[must_use]
    pub fn with_courant_limit(mut self, limit: f64) -> Self {
        self.courant_limit = limit;
        self
    }

    /// Check every setting.
    pub fn validate(&self) -> Result<(), Ns2dError> {
        let bad = |name, value: f64, reason| {
            Err(Ns2dError::InvalidConfig {
                name,
                value,
                reason,
            })
        };
        if self.n_theta < 16 || !self.n_theta.is_multiple_of(2) {
            return bad(
                "n_theta",
                self.n_theta as f64,
                "must be even and at least 16",
            );
        }
        if self.n_mu < 8 {
            return bad("n_mu", self.n_mu as f64, "must be at least 8");
        }
        if !(self.far_radius.is_finite() && self.far_radius > 1.0) {
            return bad(
                "far_radius",
                self.far_radius,
                "must be finite and more than 1 body length",
            );
        }
        for (name, v) in [
            ("viscosity", self.viscosity),
            ("density", self.density),
            ("time_step", self.time_step),
            ("courant_limit", self.courant_limit),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, v, "must be positive and finite");
            }
        }
        Ok(())
    }
}
