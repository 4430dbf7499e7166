//! The surrounding fluid.

use serde::{Deserialize, Serialize};

use crate::error::{Result, positive};

/// Air density used by the paper, kg/m³ (1.225e-3 g/cm³).
pub const AIR_DENSITY: f64 = 1.225;
/// Kinematic viscosity of air used by the paper, m²/s (0.1568 cm²/s).
pub const AIR_KINEMATIC_VISCOSITY: f64 = 1.568e-5;

/// Density and kinematic viscosity of the fluid, SI units. `Default` is the
/// paper's air.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fluid {
    /// Density `ρ`, kg/m³.
    pub density: f64,
    /// Kinematic viscosity `ν`, m²/s.
    pub kinematic_viscosity: f64,
}

impl Default for Fluid {
    fn default() -> Self {
        Self::air()
    }
}

impl Fluid {
    /// The paper's air: `ρ = 1.225 kg/m³`, `ν = 1.568e-5 m²/s`.
    #[must_use]
    pub fn air() -> Self {
        Self {
            density: AIR_DENSITY,
            kinematic_viscosity: AIR_KINEMATIC_VISCOSITY,
        }
    }

    /// Sets the density, kg/m³.
    #[must_use]
    pub fn with_density(mut self, density: f64) -> Self {
        self.density = density;
        self
    }

    /// Sets the kinematic viscosity, m²/s.
    #[must_use]
    pub fn with_kinematic_viscosity(mut self, kinematic_viscosity: f64) -> Self {
        self.kinematic_viscosity = kinematic_viscosity;
        self
    }

    /// Checks that both properties are positive and finite.
    ///
    /// # Errors
    /// [`crate::WingPowerError::NotPositive`].
    pub fn validate(&self) -> Result<()> {
        positive("fluid density", self.density)?;
        positive("kinematic viscosity", self.kinematic_viscosity)?;
        Ok(())
    }
}
