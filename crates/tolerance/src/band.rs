//! Tolerance bands: a nominal design vector with a ± half-width per entry.

use serde::{Deserialize, Serialize};

use crate::error::{Result, ToleranceError};
use crate::points::PointSet;
use crate::sampling::Sampler;

/// What physical quantity a band component is; informs reports only, the
/// mapping is the same for all.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Quantity {
    /// A length or coordinate (e.g. in crank units or mm).
    #[default]
    Length,
    /// An angle (radians unless the caller says otherwise).
    Angle,
    /// Anything else.
    Other,
}

/// One entry of a tolerance band: the value varies uniformly over
/// `[nominal - half_width, nominal + half_width]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Component {
    /// Name used in reports (e.g. `"l23"`).
    pub name: String,
    /// Nominal (design) value.
    pub nominal: f64,
    /// Half-width of the band, in the same unit as `nominal`; `0` fixes it.
    pub half_width: f64,
    /// Kind of quantity.
    pub quantity: Quantity,
}

impl Component {
    /// A component of kind [`Quantity::Length`].
    pub fn length(name: impl Into<String>, nominal: f64, half_width: f64) -> Self {
        Self {
            name: name.into(),
            nominal,
            half_width,
            quantity: Quantity::Length,
        }
    }

    /// A component of kind [`Quantity::Angle`].
    pub fn angle(name: impl Into<String>, nominal: f64, half_width: f64) -> Self {
        Self {
            name: name.into(),
            nominal,
            half_width,
            quantity: Quantity::Angle,
        }
    }
}

/// A validated tolerance band: every nominal is finite and every half-width
/// finite and non-negative.
///
/// A unit-cube point `u` maps to `nominal + (2u - 1) * half_width`
/// component-wise, so the unscrambled Sobol point 0 is the all-minimum
/// corner of the band and `u = 1/2` the nominal design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Vec<Component>", into = "Vec<Component>")]
pub struct ToleranceBand {
    components: Vec<Component>,
}

impl TryFrom<Vec<Component>> for ToleranceBand {
    type Error = ToleranceError;

    fn try_from(components: Vec<Component>) -> Result<Self> {
        Self::new(components)
    }
}

impl From<ToleranceBand> for Vec<Component> {
    fn from(band: ToleranceBand) -> Self {
        band.components
    }
}

impl ToleranceBand {
    /// Validates and wraps a list of components.
    ///
    /// # Errors
    /// [`ToleranceError::EmptyBand`], [`ToleranceError::NonFiniteNominal`]
    /// or [`ToleranceError::InvalidHalfWidth`].
    pub fn new(components: Vec<Component>) -> Result<Self> {
        if components.is_empty() {
            return Err(ToleranceError::EmptyBand);
        }
        for (index, c) in components.iter().enumerate() {
            if !c.nominal.is_finite() {
                return Err(ToleranceError::NonFiniteNominal {
                    index,
                    name: c.name.clone(),
                    value: c.nominal,
                });
            }
            if !(c.half_width.is_finite() && c.half_width >= 0.0) {
                return Err(ToleranceError::InvalidHalfWidth {
                    index,
                    name: c.name.clone(),
                    value: c.half_width,
                });
            }
        }
        Ok(Self { components })
    }

    /// Starts a builder.
    pub fn builder() -> BandBuilder {
        BandBuilder::default()
    }

    /// A band with per-component half-widths; components are named
    /// `x0, x1, …` and of kind [`Quantity::Length`].
    ///
    /// # Errors
    /// [`ToleranceError::DimensionMismatch`] when the slices differ in
    /// length, otherwise as [`ToleranceBand::new`].
    pub fn from_slices(nominal: &[f64], half_widths: &[f64]) -> Result<Self> {
        if nominal.len() != half_widths.len() {
            return Err(ToleranceError::DimensionMismatch {
                expected: nominal.len(),
                found: half_widths.len(),
            });
        }
        Self::new(
            nominal
                .iter()
                .zip(half_widths)
                .enumerate()
                .map(|(i, (&n, &h))| Component::length(format!("x{i}"), n, h))
                .collect(),
        )
    }

    /// A band with the same half-width on every component.
    ///
    /// # Errors
    /// As [`ToleranceBand::from_slices`].
    pub fn uniform(nominal: &[f64], half_width: f64) -> Result<Self> {
        Self::from_slices(nominal, &vec![half_width; nominal.len()])
    }

    /// Number of components.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.components.len()
    }

    /// The components in order.
    #[must_use]
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// The nominal design vector.
    #[must_use]
    pub fn nominal(&self) -> Vec<f64> {
        self.components.iter().map(|c| c.nominal).collect()
    }

    /// Maps one unit-cube point to a sample vector, writing into `out`.
    ///
    /// # Errors
    /// [`ToleranceError::DimensionMismatch`] when `unit` or `out` is not of
    /// length [`Self::dim`]; [`ToleranceError::OutsideUnitCube`] (with
    /// `point = 0`) for a coordinate outside `[0, 1]` or NaN.
    pub fn map_point(&self, unit: &[f64], out: &mut [f64]) -> Result<()> {
        for len in [unit.len(), out.len()] {
            if len != self.dim() {
                return Err(ToleranceError::DimensionMismatch {
                    expected: self.dim(),
                    found: len,
                });
            }
        }
        for (coordinate, ((o, &u), c)) in out.iter_mut().zip(unit).zip(&self.components).enumerate()
        {
            if !(0.0..=1.0).contains(&u) {
                return Err(ToleranceError::OutsideUnitCube {
                    point: 0,
                    coordinate,
                    value: u,
                });
            }
            *o = c.nominal + (2.0 * u - 1.0) * c.half_width;
        }
        Ok(())
    }

    /// Maps a unit-cube point set to sample vectors in the band.
    ///
    /// # Errors
    /// [`ToleranceError::DimensionMismatch`] or
    /// [`ToleranceError::OutsideUnitCube`].
    pub fn map(&self, unit: &PointSet) -> Result<PointSet> {
        if unit.dim() != self.dim() {
            return Err(ToleranceError::DimensionMismatch {
                expected: self.dim(),
                found: unit.dim(),
            });
        }
        let mut data = vec![0.0; unit.as_slice().len()];
        for (point, (u, out)) in unit
            .iter()
            .zip(data.chunks_exact_mut(self.dim()))
            .enumerate()
        {
            self.map_point(u, out).map_err(|e| match e {
                ToleranceError::OutsideUnitCube {
                    coordinate, value, ..
                } => ToleranceError::OutsideUnitCube {
                    point,
                    coordinate,
                    value,
                },
                other => other,
            })?;
        }
        PointSet::from_row_major(self.dim(), data)
    }

    /// Draws `n` sample vectors in the band with `sampler`.
    ///
    /// # Errors
    /// As [`Sampler::unit_points`].
    pub fn sample(&self, sampler: &Sampler, n: usize) -> Result<PointSet> {
        self.map(&sampler.unit_points(n, self.dim())?)
    }
}

/// Builder for [`ToleranceBand`]; validation happens in
/// [`BandBuilder::build`].
#[derive(Debug, Clone, Default)]
#[must_use]
pub struct BandBuilder {
    components: Vec<Component>,
}

impl BandBuilder {
    /// Adds a length component.
    pub fn length(mut self, name: impl Into<String>, nominal: f64, half_width: f64) -> Self {
        self.components
            .push(Component::length(name, nominal, half_width));
        self
    }

    /// Adds an angle component.
    pub fn angle(mut self, name: impl Into<String>, nominal: f64, half_width: f64) -> Self {
        self.components
            .push(Component::angle(name, nominal, half_width));
        self
    }

    /// Adds an arbitrary component.
    pub fn component(mut self, component: Component) -> Self {
        self.components.push(component);
        self
    }

    /// Validates the components.
    ///
    /// # Errors
    /// As [`ToleranceBand::new`].
    pub fn build(self) -> Result<ToleranceBand> {
        ToleranceBand::new(self.components)
    }
}

/// Half-width of an included angle whose opposite side carries a length
/// tolerance `t` (REFERENCE §4 ruling for the angle ∠345 of a ternary link).
///
/// The triangle has sides `a` and `b` enclosing `angle` (radians); the third
/// side is `c = sqrt(a² + b² − 2ab cos angle)`. Differentiating the law of
/// cosines, `2c dc = 2ab sin(angle) d(angle)`, so a change `±t` of `c`
/// moves the angle by `±t c / (a b sin angle)` to first order.
///
/// # Errors
/// [`ToleranceError::InvalidTriangle`] unless `a, b > 0`, `t >= 0` (all
/// finite) and `0 < angle < π` with `sin(angle)` not vanishing (a collinear
/// ternary link has no well-defined angle tolerance).
pub fn included_angle_half_width(t: f64, a: f64, b: f64, angle: f64) -> Result<f64> {
    if !(t.is_finite() && t >= 0.0) {
        return Err(ToleranceError::InvalidTriangle(format!(
            "tolerance {t} must be finite and >= 0"
        )));
    }
    if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0) {
        return Err(ToleranceError::InvalidTriangle(format!(
            "sides {a}, {b} must be finite and > 0"
        )));
    }
    let s = angle.sin();
    if !(angle.is_finite() && angle > 0.0 && angle < std::f64::consts::PI && s > 1e-12) {
        return Err(ToleranceError::InvalidTriangle(format!(
            "included angle {angle} rad must lie strictly inside (0, π)"
        )));
    }
    let c = (a * a + b * b - 2.0 * a * b * angle.cos()).max(0.0).sqrt();
    Ok(t * c / (a * b * s))
}
