//! Point generators for the unit cube: Sobol, pseudo-random, Latin hypercube.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Result, ToleranceError};
use crate::points::PointSet;
use crate::sobol_seq::SobolSequence;

/// How sample points in the unit cube `[0, 1)^d` are drawn.
///
/// Every variant is deterministic: the same variant, `n` and `d` always give
/// the same points, on any machine and with any thread count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Sampler {
    /// The Sobol sequence (Joe–Kuo direction numbers), from point 0, as the
    /// paper does. `scramble: Some(seed)` applies a seeded linear matrix
    /// scramble plus digital shift; `None` matches scipy's unscrambled
    /// sequence exactly, whose point 0 is the all-zero corner.
    Sobol {
        /// Scrambling seed, `None` for the plain sequence.
        scramble: Option<u64>,
    },
    /// Independent uniform points from ChaCha8 seeded with `seed`.
    PseudoRandom {
        /// Seed of the random stream.
        seed: u64,
    },
    /// Latin hypercube: in every coordinate each of the `n` strata
    /// `[k/n, (k+1)/n)` holds exactly one point.
    LatinHypercube {
        /// Seed of the random stream (permutations and jitter).
        seed: u64,
        /// Put each point at the centre of its stratum instead of a uniform
        /// position inside it.
        centred: bool,
    },
}

impl Default for Sampler {
    /// The paper's choice: the unscrambled Sobol sequence.
    fn default() -> Self {
        Self::Sobol { scramble: None }
    }
}

impl Sampler {
    /// Unscrambled Sobol points (the paper's sampler).
    #[must_use]
    pub fn sobol() -> Self {
        Self::Sobol { scramble: None }
    }

    /// Scrambled Sobol points.
    #[must_use]
    pub fn sobol_scrambled(seed: u64) -> Self {
        Self::Sobol {
            scramble: Some(seed),
        }
    }

    /// Pseudo-random uniform points.
    #[must_use]
    pub fn pseudo_random(seed: u64) -> Self {
        Self::PseudoRandom { seed }
    }

    /// Latin hypercube points, jittered inside their strata.
    #[must_use]
    pub fn latin_hypercube(seed: u64) -> Self {
        Self::LatinHypercube {
            seed,
            centred: false,
        }
    }

    /// Draws `n` points of dimension `dim` in the unit cube.
    ///
    /// # Errors
    /// [`ToleranceError::ZeroSamples`], [`ToleranceError::ZeroDimensions`],
    /// [`ToleranceError::TooManyDimensions`] (Sobol only) or
    /// [`ToleranceError::TooManySamples`] when `n * dim` does not fit.
    pub fn unit_points(&self, n: usize, dim: usize) -> Result<PointSet> {
        if n == 0 {
            return Err(ToleranceError::ZeroSamples);
        }
        if dim == 0 {
            return Err(ToleranceError::ZeroDimensions);
        }
        let len = n.checked_mul(dim).ok_or(ToleranceError::TooManySamples {
            requested: n as u64,
            max: (usize::MAX / dim) as u64,
        })?;
        match *self {
            Self::Sobol { scramble } => {
                let seq = SobolSequence::new(dim)?;
                let seq = match scramble {
                    Some(seed) => seq.scrambled(seed),
                    None => seq,
                };
                seq.points(n)
            }
            Self::PseudoRandom { seed } => {
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let data = (0..len).map(|_| rng.random::<f64>()).collect();
                PointSet::from_row_major(dim, data)
            }
            Self::LatinHypercube { seed, centred } => {
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let mut data = vec![0.0; len];
                let mut perm: Vec<usize> = (0..n).collect();
                let inv_n = 1.0 / n as f64;
                for k in 0..dim {
                    // Fisher–Yates, written out so the stream is fixed by
                    // this crate rather than by a library's shuffle.
                    for i in (1..n).rev() {
                        let j = rng.random_range(0..=i);
                        perm.swap(i, j);
                    }
                    for (i, &stratum) in perm.iter().enumerate() {
                        let offset = if centred { 0.5 } else { rng.random::<f64>() };
                        let mut x = (stratum as f64 + offset) * inv_n;
                        // Rounding can lift (k + u)/n onto the next stratum's
                        // edge; step back to the largest float inside.
                        let upper = (stratum + 1) as f64 * inv_n;
                        if x >= upper {
                            x = f64::from_bits(upper.to_bits() - 1);
                        }
                        data[i * dim + k] = x;
                    }
                }
                PointSet::from_row_major(dim, data)
            }
        }
    }
}
