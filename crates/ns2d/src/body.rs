//! The body and its conformal map to the O-grid's (μ, θ) coordinates.
//!
//! An ellipse of chord c and thickness t is the image of the line μ = μ₀ of
//! z = a cosh ζ, ζ = μ + iθ, with a = c / (2 cosh μ₀) and tanh μ₀ = t / c; a
//! circle of radius R is the line μ = 0 of z = R e^ζ. Both maps are
//! conformal, so the Laplacian is S⁻¹(∂²_μ + ∂²_θ) with S = |dz/dζ|², and
//! harmonic functions that vanish far away are e^{−|k|μ} e^{ikθ} exactly,
//! which gives the grid's outer boundary its exact condition.

use crate::error::Ns2dError;
use realfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A rigid body whose outline is a coordinate line of a conformal map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Body {
    /// An ellipse with its major axis along the body x-axis. A thin ellipse
    /// (t/c ≤ 0.1) is the usual model of a flat wing.
    Ellipse {
        /// Major axis (the chord).
        chord: f64,
        /// Minor axis (the thickness).
        thickness: f64,
    },
    /// A circular cylinder.
    Circle {
        /// Its diameter.
        diameter: f64,
    },
}

impl Body {
    /// An ellipse of the given chord and thickness (0 < thickness < chord).
    pub fn ellipse(chord: f64, thickness: f64) -> Result<Self, Ns2dError> {
        let ok = chord.is_finite() && thickness.is_finite() && chord > 0.0 && thickness > 0.0;
        if !ok || thickness >= chord {
            return Err(Ns2dError::InvalidBody(format!(
                "an ellipse needs 0 < thickness < chord, got chord {chord}, thickness {thickness}"
            )));
        }
        Ok(Self::Ellipse { chord, thickness })
    }

    /// A circle of the given diameter.
    pub fn circle(diameter: f64) -> Result<Self, Ns2dError> {
        if !(diameter.is_finite() && diameter > 0.0) {
            return Err(Ns2dError::InvalidBody(format!(
                "a circle needs a positive finite diameter, got {diameter}"
            )));
        }
        Ok(Self::Circle { diameter })
    }

    /// The body's length along its x-axis (chord or diameter): the length
    /// that force coefficients are usually made with.
    pub fn length(&self) -> f64 {
        match *self {
            Self::Ellipse { chord, .. } => chord,
            Self::Circle { diameter } => diameter,
        }
    }

    /// The area enclosed by the outline.
    pub fn area(&self) -> f64 {
        match *self {
            Self::Ellipse { chord, thickness } => std::f64::consts::PI * chord * thickness / 4.0,
            Self::Circle { diameter } => std::f64::consts::PI * diameter * diameter / 4.0,
        }
    }

    /// μ₀, the map's coordinate of the body's outline.
    pub(crate) fn mu0(&self) -> f64 {
        match *self {
            Self::Ellipse { chord, thickness } => (thickness / chord).atanh(),
            Self::Circle { .. } => 0.0,
        }
    }

    /// z(ζ), the body-frame position of the grid point ζ = μ + iθ.
    pub(crate) fn map(&self, mu: f64, theta: f64) -> Complex64 {
        let zeta = Complex64::new(mu, theta);
        match *self {
            Self::Ellipse { chord, .. } => self.scale(chord) * zeta.cosh(),
            Self::Circle { diameter } => 0.5 * diameter * zeta.exp(),
        }
    }

    /// dz/dζ at ζ = μ + iθ.
    pub(crate) fn derivative(&self, mu: f64, theta: f64) -> Complex64 {
        let zeta = Complex64::new(mu, theta);
        match *self {
            Self::Ellipse { chord, .. } => self.scale(chord) * zeta.sinh(),
            Self::Circle { diameter } => 0.5 * diameter * zeta.exp(),
        }
    }

    /// μ at which the grid reaches (about) the given radius from the centre.
    pub(crate) fn mu_at_radius(&self, radius: f64) -> f64 {
        match *self {
            Self::Ellipse { chord, .. } => (radius / self.scale(chord)).acosh(),
            Self::Circle { diameter } => (2.0 * radius / diameter).ln(),
        }
    }

    /// The ellipse map's focal half-distance a = c / (2 cosh μ₀).
    fn scale(&self, chord: f64) -> f64 {
        0.5 * chord / self.mu0().cosh()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ellipse_outline_has_the_requested_axes() {
        let b = Body::ellipse(1.0, 0.1).unwrap();
        let mu0 = b.mu0();
        let tip = b.map(mu0, 0.0);
        let top = b.map(mu0, std::f64::consts::FRAC_PI_2);
        assert!((tip.re - 0.5).abs() < 1e-14 && tip.im.abs() < 1e-14);
        assert!(top.re.abs() < 1e-14 && (top.im - 0.05).abs() < 1e-14);
    }

    #[test]
    fn bad_bodies_are_refused() {
        assert!(Body::ellipse(1.0, 1.0).is_err());
        assert!(Body::ellipse(f64::NAN, 0.1).is_err());
        assert!(Body::circle(-1.0).is_err());
    }
}
