//! Wing planform: length, aspect ratio and the radial moments of area.

use serde::{Deserialize, Serialize};

use crate::error::{Result, WingPowerError, in_range, positive};

/// Wing length `R` used throughout the paper (§Optimization constraints), m.
pub const PAPER_WING_LENGTH: f64 = 0.22;
/// Fruit-fly (robofly) aspect ratio `r_a = R / c̄` (paper §Optimization constraints).
pub const FRUIT_FLY_ASPECT_RATIO: f64 = 3.7425;
/// Fruit-fly non-dimensional second moment of area `r̂2² = r2² / R²` (paper).
pub const FRUIT_FLY_R2_HAT_SQUARED: f64 = 0.472;
/// Fruit-fly non-dimensional third moment of area `r̂3³ = r3³ / R³` (paper).
///
/// The public robofly outline gives 0.2805 (and `r̂2² = 0.392`); the paper's
/// values are the defaults, both are admissible inputs.
pub const FRUIT_FLY_R3_HAT_CUBED: f64 = 0.3415;

/// Planform of one wing, SI units.
///
/// Plain data: build it with [`WingGeometry::fruit_fly`] (or `Default`, the
/// paper's 22 cm fruit-fly wing) and the `with_*` setters. It is checked by
/// [`WingGeometry::validate`], which [`crate::WingModel`] calls when it is built.
///
/// ```
/// use wing_power::WingGeometry;
/// let g = WingGeometry::fruit_fly(0.22);
/// assert!((g.area() - 0.22 * 0.22 / 3.7425).abs() < 1e-15);
/// assert!(g.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WingGeometry {
    /// Wing length `R` from the rotation axis to the tip, m.
    pub length: f64,
    /// Aspect ratio `r_a = R / c̄` (one wing).
    pub aspect_ratio: f64,
    /// `r̂2² = r2² / R²`, with `r2² = (1/S) ∫ r² dS`.
    pub r2_hat_squared: f64,
    /// `r̂3³ = r3³ / R³`, with `r3³ = (1/S) ∫ r³ dS`.
    pub r3_hat_cubed: f64,
}

impl Default for WingGeometry {
    fn default() -> Self {
        Self::fruit_fly(PAPER_WING_LENGTH)
    }
}

impl WingGeometry {
    /// The fruit-fly planform of the paper scaled to wing length `length` (m).
    #[must_use]
    pub fn fruit_fly(length: f64) -> Self {
        Self {
            length,
            aspect_ratio: FRUIT_FLY_ASPECT_RATIO,
            r2_hat_squared: FRUIT_FLY_R2_HAT_SQUARED,
            r3_hat_cubed: FRUIT_FLY_R3_HAT_CUBED,
        }
    }

    /// Sets the wing length `R`, m.
    #[must_use]
    pub fn with_length(mut self, length: f64) -> Self {
        self.length = length;
        self
    }

    /// Sets the aspect ratio `r_a`.
    #[must_use]
    pub fn with_aspect_ratio(mut self, aspect_ratio: f64) -> Self {
        self.aspect_ratio = aspect_ratio;
        self
    }

    /// Sets the radial moments `r̂2²` and `r̂3³`.
    #[must_use]
    pub fn with_moments(mut self, r2_hat_squared: f64, r3_hat_cubed: f64) -> Self {
        self.r2_hat_squared = r2_hat_squared;
        self.r3_hat_cubed = r3_hat_cubed;
        self
    }

    /// Checks every field: positive finite length and aspect ratio, moments
    /// in `(0, 1]` with `r̂2³ ≤ r̂3³ ≤ r̂2²`.
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`], [`WingPowerError::OutOfRange`] or
    /// [`WingPowerError::InconsistentMoments`].
    pub fn validate(&self) -> Result<()> {
        positive("wing length", self.length)?;
        positive("aspect ratio", self.aspect_ratio)?;
        positive("r2_hat_squared", self.r2_hat_squared)?;
        positive("r3_hat_cubed", self.r3_hat_cubed)?;
        in_range("r2_hat_squared", self.r2_hat_squared, 0.0, 1.0)?;
        in_range("r3_hat_cubed", self.r3_hat_cubed, 0.0, 1.0)?;
        // r3 >= r2 (power means) and r^3 <= R r^2 bound r3^3 on both sides;
        // a relative slack of 1e-12 keeps exact-equality cases (a ring) admissible.
        let lower = self.r2_hat_squared.powf(1.5) * (1.0 - 1e-12);
        let upper = self.r2_hat_squared * (1.0 + 1e-12);
        if self.r3_hat_cubed < lower || self.r3_hat_cubed > upper {
            return Err(WingPowerError::InconsistentMoments {
                r2_hat_squared: self.r2_hat_squared,
                r3_hat_cubed: self.r3_hat_cubed,
            });
        }
        Ok(())
    }

    /// Wing area `S = R² / r_a`, m².
    #[must_use]
    pub fn area(&self) -> f64 {
        self.length * self.length / self.aspect_ratio
    }

    /// Mean chord `c̄ = R / r_a`, m (the reference length `L_ref`).
    #[must_use]
    pub fn mean_chord(&self) -> f64 {
        self.length / self.aspect_ratio
    }

    /// `r̂2 = √(r̂2²)`.
    #[must_use]
    pub fn r2_hat(&self) -> f64 {
        self.r2_hat_squared.sqrt()
    }

    /// Radius of the second moment of area `r2 = r̂2 R`, m.
    #[must_use]
    pub fn r2(&self) -> f64 {
        self.r2_hat() * self.length
    }

    /// Non-dimensional period `T̃ = 2 φ0 r̂2 r_a` of one flapping cycle for a
    /// peak-to-peak amplitude `amplitude` (rad). Independent of the frequency.
    #[must_use]
    pub fn nondimensional_period(&self, amplitude: f64) -> f64 {
        2.0 * amplitude * self.r2_hat() * self.aspect_ratio
    }
}
