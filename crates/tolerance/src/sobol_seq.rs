//! Sobol points with Joe–Kuo direction numbers, optionally scrambled.
//!
//! The direction numbers come from the [`sobol`] crate (the `new-joe-kuo-6`
//! tables of Joe & Kuo 2008, the same tables scipy uses). The crate's own
//! iterator allocates a `Vec` per point and cannot jump to an index, so the
//! points are generated here from its direction numbers: in Gray-code order,
//! exactly like `scipy.stats.qmc.Sobol(scramble=False)`, point 0 included.

use std::sync::OnceLock;

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sobol::params::JoeKuoD6;

use crate::error::{Result, ToleranceError};
use crate::points::PointSet;

/// Binary digits carried per coordinate: the f64 significand, so that every
/// point converts to f64 exactly.
const DIGITS: usize = 53;
/// The digits sit in the top bits of a `u64`; this masks them.
const DIGIT_MASK: u64 = !0u64 << (64 - DIGITS);
/// 2^-53: converts the digits, shifted down to the low 53 bits, to a
/// fraction in [0, 1).
const TO_UNIT: f64 = 1.0 / 9_007_199_254_740_992.0;

/// Exact conversion of top-aligned digits to [0, 1). Shifting first lets the
/// value go through a signed 64-bit conversion, a single instruction, where
/// a `u64 -> f64` cast needs a branchy sequence on x86-64.
#[inline]
fn to_unit(state: u64) -> f64 {
    ((state >> (64 - DIGITS)) as i64) as f64 * TO_UNIT
}

/// The three Joe–Kuo tables shipped by the `sobol` crate, parsed once.
/// Parsing decompresses the table, so it is cached rather than repeated for
/// every design the facade analyses.
fn joe_kuo(dim: usize) -> &'static JoeKuoD6 {
    static MINIMAL: OnceLock<JoeKuoD6> = OnceLock::new();
    static STANDARD: OnceLock<JoeKuoD6> = OnceLock::new();
    static EXTENDED: OnceLock<JoeKuoD6> = OnceLock::new();
    if dim <= 100 {
        MINIMAL.get_or_init(JoeKuoD6::minimal)
    } else if dim <= 1000 {
        STANDARD.get_or_init(JoeKuoD6::standard)
    } else {
        EXTENDED.get_or_init(JoeKuoD6::extended)
    }
}

/// A Sobol sequence generator of fixed dimension.
///
/// Unscrambled, point `i` equals `scipy.stats.qmc.Sobol(d, scramble=False)`
/// point `i` bit for bit, starting with the all-zero point 0. Scrambled
/// ([`SobolSequence::scrambled`]), a random linear matrix scramble plus a
/// random digital shift is applied (the scheme scipy uses, with a different
/// random stream, so scrambled values do not match scipy's). Both are
/// digital-net preserving: the first `2^m` points of either form a
/// `(t, m, d)`-net, so every 1-D projection puts exactly one point in each of
/// the `2^m` intervals `[k/2^m, (k+1)/2^m)`.
///
/// Limits: at most [`SobolSequence::MAX_DIM`] dimensions and `2^53` points.
/// Balance properties hold for `n = 2^m` points starting at index 0; any
/// other `n` (such as the paper's 100) is allowed but only approximately
/// balanced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SobolSpec", into = "SobolSpec")]
pub struct SobolSequence {
    dim: usize,
    seed: Option<u64>,
    /// Direction numbers, digit-major: `directions[j * dim + k]` is the
    /// `j`-th direction number of coordinate `k`, top-aligned.
    directions: Vec<u64>,
    /// Digital shift per coordinate (all zero when unscrambled).
    shift: Vec<u64>,
}

/// Serde form of [`SobolSequence`]: the generator is rebuilt from its
/// dimension and seed, so stored data can never hold inconsistent tables.
#[derive(Serialize, Deserialize)]
struct SobolSpec {
    dim: usize,
    seed: Option<u64>,
}

impl TryFrom<SobolSpec> for SobolSequence {
    type Error = ToleranceError;

    fn try_from(spec: SobolSpec) -> Result<Self> {
        let seq = Self::new(spec.dim)?;
        Ok(match spec.seed {
            Some(seed) => seq.scrambled(seed),
            None => seq,
        })
    }
}

impl From<SobolSequence> for SobolSpec {
    fn from(seq: SobolSequence) -> Self {
        Self {
            dim: seq.dim,
            seed: seq.seed,
        }
    }
}

impl SobolSequence {
    /// Largest supported dimension (size of the Joe–Kuo table).
    pub const MAX_DIM: usize = 21201;
    /// Number of points available before the sequence repeats.
    pub const MAX_POINTS: u64 = 1 << DIGITS;

    /// The unscrambled sequence in `dim` dimensions.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroDimensions`] or
    /// [`ToleranceError::TooManyDimensions`].
    pub fn new(dim: usize) -> Result<Self> {
        if dim == 0 {
            return Err(ToleranceError::ZeroDimensions);
        }
        if dim > Self::MAX_DIM {
            return Err(ToleranceError::TooManyDimensions {
                requested: dim,
                max: Self::MAX_DIM,
            });
        }
        let params = joe_kuo(dim);
        let per_coord = sobol::Sobol::<f64>::init_direction_vals::<u32>(dim, DIGITS, params);
        let mut directions = vec![0u64; DIGITS * dim];
        for (k, dirs) in per_coord.iter().enumerate() {
            for (j, &v) in dirs.iter().enumerate() {
                directions[j * dim + k] = v;
            }
        }
        Ok(Self {
            dim,
            seed: None,
            directions,
            shift: vec![0; dim],
        })
    }

    /// The same sequence scrambled with `seed` (linear matrix scramble and
    /// digital shift, drawn from ChaCha8 seeded with `seed`).
    ///
    /// The scramble always starts from the unscrambled sequence, so calling
    /// this twice with the same seed gives the same points.
    #[must_use]
    pub fn scrambled(self, seed: u64) -> Self {
        let base = if self.seed.is_none() {
            self
        } else {
            // `dim` was validated when `self` was built, so this cannot fail.
            match Self::new(self.dim) {
                Ok(base) => base,
                Err(_) => return self,
            }
        };
        let dim = base.dim;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut directions = base.directions;
        let mut shift = vec![0u64; dim];
        let mut rows = [0u64; DIGITS];
        for k in 0..dim {
            // Row r of a random lower-triangular binary matrix with unit
            // diagonal: output digit r depends on input digits 0..=r only,
            // which keeps every elementary interval mapped onto one.
            for (r, row) in rows.iter_mut().enumerate() {
                let above = if r == 0 { 0 } else { !0u64 << (64 - r) };
                *row = (rng.next_u64() & above) | (1u64 << (63 - r));
            }
            for j in 0..DIGITS {
                let v = directions[j * dim + k];
                let mut out = 0u64;
                for (r, row) in rows.iter().enumerate() {
                    out |= u64::from((row & v).count_ones() & 1) << (63 - r);
                }
                directions[j * dim + k] = out;
            }
            shift[k] = rng.next_u64() & DIGIT_MASK;
        }
        Self {
            dim,
            seed: Some(seed),
            directions,
            shift,
        }
    }

    /// Dimension of the points.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The scrambling seed, `None` when unscrambled.
    #[must_use]
    pub fn seed(&self) -> Option<u64> {
        self.seed
    }

    fn check_range(&self, start: u64, count: u64) -> Result<()> {
        match start.checked_add(count) {
            Some(end) if end <= Self::MAX_POINTS => Ok(()),
            _ => Err(ToleranceError::TooManySamples {
                requested: start.saturating_add(count),
                max: Self::MAX_POINTS,
            }),
        }
    }

    /// Integer state of point `index` (Gray-code order).
    fn state_at(&self, index: u64, state: &mut [u64]) {
        state.copy_from_slice(&self.shift);
        let mut gray = index ^ (index >> 1);
        while gray != 0 {
            let j = gray.trailing_zeros() as usize;
            let v = &self.directions[j * self.dim..(j + 1) * self.dim];
            for (s, &d) in state.iter_mut().zip(v) {
                *s ^= d;
            }
            gray &= gray - 1;
        }
    }

    /// Writes point `index` into `out` (length [`Self::dim`]), without
    /// allocating; cost `O(dim · log2 index)`.
    ///
    /// # Errors
    /// [`ToleranceError::DimensionMismatch`] for a wrong `out` length,
    /// [`ToleranceError::TooManySamples`] for `index >= 2^53`.
    pub fn point(&self, index: u64, out: &mut [f64]) -> Result<()> {
        if out.len() != self.dim {
            return Err(ToleranceError::DimensionMismatch {
                expected: self.dim,
                found: out.len(),
            });
        }
        self.check_range(index, 1)?;
        let gray = index ^ (index >> 1);
        for (k, x) in out.iter_mut().enumerate() {
            let mut s = self.shift[k];
            let mut bits = gray;
            while bits != 0 {
                let j = bits.trailing_zeros() as usize;
                s ^= self.directions[j * self.dim + k];
                bits &= bits - 1;
            }
            *x = to_unit(s);
        }
        Ok(())
    }

    /// Writes consecutive points `start, start + 1, …` row-major into `out`,
    /// whose length must be a multiple of [`Self::dim`]. Allocation-free
    /// apart from one `dim`-sized state buffer.
    ///
    /// # Errors
    /// [`ToleranceError::DimensionMismatch`] or
    /// [`ToleranceError::TooManySamples`].
    pub fn fill(&self, start: u64, out: &mut [f64]) -> Result<()> {
        let dim = self.dim;
        if !out.len().is_multiple_of(dim) {
            return Err(ToleranceError::DimensionMismatch {
                expected: dim,
                found: out.len() % dim,
            });
        }
        let count = (out.len() / dim) as u64;
        self.check_range(start, count)?;
        let mut state = vec![0u64; dim];
        self.state_at(start, &mut state);
        for (offset, row) in out.chunks_exact_mut(dim).enumerate() {
            let index = start + offset as u64;
            if offset > 0 {
                // Consecutive Gray codes differ in the bit at ctz(index).
                let j = index.trailing_zeros() as usize;
                let v = &self.directions[j * dim..(j + 1) * dim];
                for (s, &d) in state.iter_mut().zip(v) {
                    *s ^= d;
                }
            }
            for (x, &s) in row.iter_mut().zip(&state) {
                *x = to_unit(s);
            }
        }
        Ok(())
    }

    /// The first `n` points.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroSamples`] for `n == 0`, or as [`Self::fill`].
    pub fn points(&self, n: usize) -> Result<PointSet> {
        self.points_from(0, n)
    }

    /// `n` consecutive points starting at index `start`.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroSamples`] for `n == 0`, or as [`Self::fill`].
    pub fn points_from(&self, start: u64, n: usize) -> Result<PointSet> {
        if n == 0 {
            return Err(ToleranceError::ZeroSamples);
        }
        self.check_range(start, n as u64)?;
        let len = n
            .checked_mul(self.dim)
            .ok_or(ToleranceError::TooManySamples {
                requested: n as u64,
                max: Self::MAX_POINTS,
            })?;
        let mut data = vec![0.0; len];
        self.fill(start, &mut data)?;
        PointSet::from_row_major(self.dim, data)
    }
}
