//! Space-filling check: Hickernell's centred L2 discrepancy.

use rayon::prelude::*;

use crate::error::{Result, ToleranceError};
use crate::points::PointSet;

/// Partners processed together in the double sum.
const BLOCK: usize = 64;

/// Squared centred L2 discrepancy `CD²` of points in `[0, 1]^d`
/// (Hickernell 1998, closed form), the value
/// `scipy.stats.qmc.discrepancy(x, method="CD")` returns:
///
/// `CD² = (13/12)^d − (2/n) Σᵢ Πₖ (1 + |zᵢₖ|/2 − zᵢₖ²/2)
///        + (1/n²) Σᵢ Σⱼ Πₖ (1 + |zᵢₖ|/2 + |zⱼₖ|/2 − |xᵢₖ − xⱼₖ|/2)`,
/// with `z = x − 1/2`. Lower is more uniform.
///
/// Cost `O(n² d)`; the rows of the double sum run in parallel and are added
/// in row order, so the result does not depend on the thread count.
///
/// # Errors
/// [`ToleranceError::ZeroSamples`] for an empty set,
/// [`ToleranceError::OutsideUnitCube`] for a coordinate outside `[0, 1]`.
pub fn centred_l2_discrepancy_sq(points: &PointSet) -> Result<f64> {
    if points.is_empty() {
        return Err(ToleranceError::ZeroSamples);
    }
    points.check_unit_cube()?;
    let n = points.len();
    let d = points.dim();
    let x = points.as_slice();
    let half_abs_z: Vec<f64> = x.iter().map(|&v| 0.5 * (v - 0.5).abs()).collect();

    let single: f64 = half_abs_z
        .chunks_exact(d)
        .map(|hz| hz.iter().map(|&h| 1.0 + h - 2.0 * h * h).product::<f64>())
        .sum();

    // Coordinate-major copies, so that for one point i the inner loop runs
    // over a contiguous block of partners j and vectorizes; blocking keeps
    // BLOCK independent products in flight instead of one serial chain.
    let mut xc = vec![0.0; n * d];
    let mut hc = vec![0.0; n * d];
    for j in 0..n {
        for k in 0..d {
            xc[k * n + j] = x[j * d + k];
            hc[k * n + j] = half_abs_z[j * d + k];
        }
    }

    // Symmetric double sum: diagonal once, upper triangle twice.
    let rows: Vec<f64> = (0..n)
        .into_par_iter()
        .map(|i| {
            let xi = &x[i * d..(i + 1) * d];
            let hi = &half_abs_z[i * d..(i + 1) * d];
            let diag: f64 = hi.iter().map(|&h| 1.0 + 2.0 * h).product();
            let mut upper = 0.0;
            let mut prod = [0.0f64; BLOCK];
            let mut j0 = i + 1;
            while j0 < n {
                let len = BLOCK.min(n - j0);
                let p = &mut prod[..len];
                p.fill(1.0);
                for k in 0..d {
                    let (xik, hik) = (xi[k], hi[k]);
                    let xs = &xc[k * n + j0..k * n + j0 + len];
                    let hs = &hc[k * n + j0..k * n + j0 + len];
                    for ((pj, &xj), &hj) in p.iter_mut().zip(xs).zip(hs) {
                        *pj *= 1.0 + hik + hj - 0.5 * (xik - xj).abs();
                    }
                }
                upper += p.iter().sum::<f64>();
                j0 += len;
            }
            diag + 2.0 * upper
        })
        .collect();
    let double: f64 = rows.iter().sum();

    let nf = n as f64;
    Ok((13.0f64 / 12.0).powi(d as i32) - 2.0 / nf * single + double / (nf * nf))
}

/// Centred L2 discrepancy `CD` (the square root of
/// [`centred_l2_discrepancy_sq`]).
///
/// # Errors
/// As [`centred_l2_discrepancy_sq`].
pub fn centred_l2_discrepancy(points: &PointSet) -> Result<f64> {
    // Rounding can push a near-zero CD² a hair below zero.
    Ok(centred_l2_discrepancy_sq(points)?.max(0.0).sqrt())
}
