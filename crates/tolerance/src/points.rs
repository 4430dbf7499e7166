//! A dense, row-major set of points.

use serde::{Deserialize, Serialize};

use crate::error::{Result, ToleranceError};

/// `n` points of dimension `d`, stored row-major in one allocation.
///
/// Used both for points in the unit cube (from a [`crate::Sampler`]) and for
/// sample vectors in physical units (from [`crate::ToleranceBand::map`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PointSetData")]
pub struct PointSet {
    dim: usize,
    data: Vec<f64>,
}

/// Unvalidated serde form of [`PointSet`].
#[derive(Deserialize)]
struct PointSetData {
    dim: usize,
    data: Vec<f64>,
}

impl TryFrom<PointSetData> for PointSet {
    type Error = ToleranceError;

    fn try_from(raw: PointSetData) -> Result<Self> {
        Self::from_row_major(raw.dim, raw.data)
    }
}

impl PointSet {
    /// Wraps row-major data of dimension `dim`.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroDimensions`] if `dim == 0`,
    /// [`ToleranceError::DimensionMismatch`] if `data.len()` is not a multiple
    /// of `dim`.
    pub fn from_row_major(dim: usize, data: Vec<f64>) -> Result<Self> {
        if dim == 0 {
            return Err(ToleranceError::ZeroDimensions);
        }
        if !data.len().is_multiple_of(dim) {
            return Err(ToleranceError::DimensionMismatch {
                expected: dim,
                found: data.len() % dim,
            });
        }
        Ok(Self { dim, data })
    }

    /// Builds a set from a slice of rows, all of the same length.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroSamples`] for no rows,
    /// [`ToleranceError::ZeroDimensions`] for empty rows and
    /// [`ToleranceError::DimensionMismatch`] for rows of unequal length.
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Result<Self> {
        let first = rows.first().ok_or(ToleranceError::ZeroSamples)?;
        let dim = first.as_ref().len();
        if dim == 0 {
            return Err(ToleranceError::ZeroDimensions);
        }
        let mut data = Vec::with_capacity(dim * rows.len());
        for row in rows {
            let row = row.as_ref();
            if row.len() != dim {
                return Err(ToleranceError::DimensionMismatch {
                    expected: dim,
                    found: row.len(),
                });
            }
            data.extend_from_slice(row);
        }
        Ok(Self { dim, data })
    }

    /// Dimension of each point.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.data.len() / self.dim
    }

    /// True when the set holds no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Point `i`, or `None` past the end.
    #[must_use]
    pub fn point(&self, i: usize) -> Option<&[f64]> {
        let start = i.checked_mul(self.dim)?;
        self.data.get(start..start + self.dim)
    }

    /// Iterator over the points in order.
    pub fn iter(&self) -> std::slice::ChunksExact<'_, f64> {
        self.data.chunks_exact(self.dim)
    }

    /// The row-major data.
    #[must_use]
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// Consumes the set and returns its row-major data.
    #[must_use]
    pub fn into_vec(self) -> Vec<f64> {
        self.data
    }

    /// Checks that every coordinate lies in the closed unit interval.
    ///
    /// # Errors
    /// [`ToleranceError::OutsideUnitCube`] naming the first offending
    /// coordinate (NaN counts as outside).
    pub fn check_unit_cube(&self) -> Result<()> {
        for (point, row) in self.iter().enumerate() {
            for (coordinate, &value) in row.iter().enumerate() {
                if !(0.0..=1.0).contains(&value) {
                    return Err(ToleranceError::OutsideUnitCube {
                        point,
                        coordinate,
                        value,
                    });
                }
            }
        }
        Ok(())
    }
}

impl<'a> IntoIterator for &'a PointSet {
    type Item = &'a [f64];
    type IntoIter = std::slice::ChunksExact<'a, f64>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}
