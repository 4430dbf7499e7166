//! Wing structure: membrane plus carbon-rod skeleton, smeared into one density.

use serde::{Deserialize, Serialize};

use crate::WingGeometry;
use crate::error::{Result, in_range, positive};

/// Membrane thickness `t_w` of the paper's wing (10 µm mylar), m.
pub const PAPER_MEMBRANE_THICKNESS: f64 = 10e-6;
/// Density of the mylar membrane, kg/m³.
///
/// **Not given by the paper**; 1390 kg/m³ is the usual figure for PET film
/// (REFERENCE §2 default).
pub const MYLAR_DENSITY: f64 = 1390.0;
/// Density of the carbon-fibre rods, kg/m³.
///
/// **Not given by the paper**; 1600 kg/m³ is a typical pultruded carbon rod
/// (REFERENCE §2 default).
pub const CARBON_ROD_DENSITY: f64 = 1600.0;
/// Rod *diameter* of the paper's skeleton (0.8 mm; REFERENCE §2 ruling: the
/// paper's "0.8 mm diameter" is the diameter, so `r_c = 0.4 mm`), m.
pub const PAPER_ROD_DIAMETER: f64 = 0.8e-3;
/// Number of spanwise rods of length `R` in the paper's skeleton.
pub const PAPER_SPAR_RODS: u32 = 6;
/// Number of short chordwise rods in the paper's skeleton.
pub const PAPER_CROSS_RODS: u32 = 2;
/// Length of each short rod as a fraction of the mean chord (paper: 1/5).
pub const PAPER_CROSS_ROD_CHORD_FRACTION: f64 = 0.2;

/// Structure of one wing, SI units.
///
/// Following the paper (§Computation of inertial torque and power), the rod
/// mass is spread uniformly over the wing area, so the wing is a uniform
/// sheet of thickness `t_w` and density
/// `ρ_w = m_c / (S t_w) + ρ_membrane`, `m_c = l_c π r_c² ρ_c`,
/// `l_c = n_spar R + n_cross f_cross c̄` (paper: `6R + (2/5) R/r_a`).
/// Its moment of inertia about the stroke axis is `I = ρ_w S t_w r2²`.
///
/// ```
/// use wing_power::{WingGeometry, WingStructure};
/// let g = WingGeometry::default();
/// let s = WingStructure::default();
/// // 6 x 0.22 m + 2 x c̄/5 of 0.8 mm carbon rod: about 1.08 g of skeleton.
/// assert!((s.skeleton_mass(&g) - 1.0805e-3).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WingStructure {
    /// Membrane thickness `t_w`, m (also the smeared wing thickness).
    pub membrane_thickness: f64,
    /// Membrane density, kg/m³.
    pub membrane_density: f64,
    /// Number of spanwise rods, each of length `R`.
    pub spar_rods: u32,
    /// Number of chordwise rods, each of length `cross_rod_chord_fraction · c̄`.
    pub cross_rods: u32,
    /// Length of a chordwise rod over the mean chord.
    pub cross_rod_chord_fraction: f64,
    /// Rod diameter `2 r_c`, m.
    pub rod_diameter: f64,
    /// Rod density `ρ_c`, kg/m³.
    pub rod_density: f64,
}

impl Default for WingStructure {
    fn default() -> Self {
        Self::paper()
    }
}

impl WingStructure {
    /// The paper's wing: 10 µm mylar on six spars and two chordwise rods of
    /// 0.8 mm carbon fibre (densities are the documented defaults).
    #[must_use]
    pub fn paper() -> Self {
        Self {
            membrane_thickness: PAPER_MEMBRANE_THICKNESS,
            membrane_density: MYLAR_DENSITY,
            spar_rods: PAPER_SPAR_RODS,
            cross_rods: PAPER_CROSS_RODS,
            cross_rod_chord_fraction: PAPER_CROSS_ROD_CHORD_FRACTION,
            rod_diameter: PAPER_ROD_DIAMETER,
            rod_density: CARBON_ROD_DENSITY,
        }
    }

    /// A bare membrane without rods.
    #[must_use]
    pub fn membrane_only(thickness: f64, density: f64) -> Self {
        Self {
            membrane_thickness: thickness,
            membrane_density: density,
            spar_rods: 0,
            cross_rods: 0,
            ..Self::paper()
        }
    }

    /// Sets the membrane thickness (m) and density (kg/m³).
    #[must_use]
    pub fn with_membrane(mut self, thickness: f64, density: f64) -> Self {
        self.membrane_thickness = thickness;
        self.membrane_density = density;
        self
    }

    /// Sets the rod counts: `spar_rods` of length `R`, `cross_rods` of length
    /// `cross_rod_chord_fraction · c̄`.
    #[must_use]
    pub fn with_rod_layout(
        mut self,
        spar_rods: u32,
        cross_rods: u32,
        cross_rod_chord_fraction: f64,
    ) -> Self {
        self.spar_rods = spar_rods;
        self.cross_rods = cross_rods;
        self.cross_rod_chord_fraction = cross_rod_chord_fraction;
        self
    }

    /// Sets the rod diameter (m) and density (kg/m³).
    #[must_use]
    pub fn with_rods(mut self, diameter: f64, density: f64) -> Self {
        self.rod_diameter = diameter;
        self.rod_density = density;
        self
    }

    /// Checks the fields: positive membrane thickness and density; rod
    /// diameter, density and chord fraction finite and non-negative.
    ///
    /// # Errors
    /// [`crate::WingPowerError::NotPositive`] or [`crate::WingPowerError::OutOfRange`].
    pub fn validate(&self) -> Result<()> {
        positive("membrane thickness", self.membrane_thickness)?;
        positive("membrane density", self.membrane_density)?;
        in_range("rod diameter", self.rod_diameter, 0.0, f64::MAX)?;
        in_range("rod density", self.rod_density, 0.0, f64::MAX)?;
        in_range(
            "cross-rod chord fraction",
            self.cross_rod_chord_fraction,
            0.0,
            f64::MAX,
        )?;
        Ok(())
    }

    /// Total rod length `l_c`, m.
    #[must_use]
    pub fn rod_length(&self, geometry: &WingGeometry) -> f64 {
        f64::from(self.spar_rods) * geometry.length
            + f64::from(self.cross_rods) * self.cross_rod_chord_fraction * geometry.mean_chord()
    }

    /// Skeleton mass `m_c = l_c π r_c² ρ_c`, kg.
    #[must_use]
    pub fn skeleton_mass(&self, geometry: &WingGeometry) -> f64 {
        let r_c = 0.5 * self.rod_diameter;
        self.rod_length(geometry) * core::f64::consts::PI * r_c * r_c * self.rod_density
    }

    /// Smeared wing density `ρ_w = m_c / (S t_w) + ρ_membrane`, kg/m³.
    #[must_use]
    pub fn wing_density(&self, geometry: &WingGeometry) -> f64 {
        self.skeleton_mass(geometry) / (geometry.area() * self.membrane_thickness)
            + self.membrane_density
    }

    /// Wing mass `ρ_w S t_w`, kg.
    #[must_use]
    pub fn wing_mass(&self, geometry: &WingGeometry) -> f64 {
        self.wing_density(geometry) * geometry.area() * self.membrane_thickness
    }

    /// Moment of inertia about the stroke axis `I = ρ_w S t_w r2²`, kg·m².
    #[must_use]
    pub fn moment_of_inertia(&self, geometry: &WingGeometry) -> f64 {
        self.wing_mass(geometry) * geometry.r2_hat_squared * geometry.length * geometry.length
    }
}
