//! Quality indicators: exact hypervolume (2-D sweep, m-D slicing), IGD and spread.
//!
//! All objectives are minimized. The hypervolume counts only the region that is
//! dominated by the set *and* dominates the reference point; points not strictly
//! better than the reference in every objective contribute nothing.

use crate::dominance::dominates;
use crate::error::MooError;

fn check_set(points: &[Vec<f64>], m: usize, what: &'static str) -> Result<(), MooError> {
    for p in points {
        if p.len() != m {
            return Err(MooError::DimensionMismatch {
                what,
                expected: m,
                got: p.len(),
            });
        }
        if p.iter().any(|v| !v.is_finite()) {
            return Err(MooError::NonFinite { what });
        }
    }
    Ok(())
}

/// Exact hypervolume of `points` with respect to `reference`.
///
/// Two objectives use an `O(n log n)` sweep; three or more use exact recursive
/// slicing along the last objective (`O(n^(m-1) log n)`: fine for a few hundred
/// points in 3-D, slow for large sets in 5-D and more). The empty set has volume 0.
///
/// # Errors
/// [`MooError::ObjectiveCount`] for fewer than two objectives,
/// [`MooError::DimensionMismatch`] or [`MooError::NonFinite`] for malformed input.
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> Result<f64, MooError> {
    let m = reference.len();
    if m < 2 {
        return Err(MooError::ObjectiveCount {
            what: "hypervolume",
            expected: "at least 2",
            got: m,
        });
    }
    if reference.iter().any(|v| !v.is_finite()) {
        return Err(MooError::NonFinite {
            what: "hypervolume reference point",
        });
    }
    check_set(points, m, "hypervolume point")?;
    let inside: Vec<&[f64]> = points
        .iter()
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .map(Vec::as_slice)
        .collect();
    Ok(hv_rec(inside, reference))
}

fn hv_rec(mut pts: Vec<&[f64]>, reference: &[f64]) -> f64 {
    let m = reference.len();
    if pts.is_empty() {
        return 0.0;
    }
    if m == 2 {
        return hv2(&mut pts, reference);
    }
    let last = m - 1;
    // Slabs between consecutive values of the last objective: within a slab the
    // dominated region is the (m-1)-D volume of all points below the slab.
    pts.sort_by(|a, b| a[last].total_cmp(&b[last]));
    let mut total = 0.0;
    let mut active: Vec<&[f64]> = Vec::with_capacity(pts.len());
    for i in 0..pts.len() {
        active.push(&pts[i][..last]);
        let top = if i + 1 < pts.len() {
            pts[i + 1][last]
        } else {
            reference[last]
        };
        let depth = top - pts[i][last];
        if depth > 0.0 {
            total += depth * hv_rec(active.clone(), &reference[..last]);
        }
    }
    total
}

fn hv2(pts: &mut [&[f64]], reference: &[f64]) -> f64 {
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut area = 0.0;
    let mut best_f2 = reference[1];
    for p in pts.iter() {
        if p[1] < best_f2 {
            area += (reference[0] - p[0]) * (best_f2 - p[1]);
            best_f2 = p[1];
        }
    }
    area
}

/// Inverted generational distance: the mean, over the `reference_front`, of the
/// Euclidean distance to the nearest point of `front`.
///
/// # Errors
/// [`MooError::EmptySet`] when either set is empty; dimension or NaN errors.
pub fn igd(front: &[Vec<f64>], reference_front: &[Vec<f64>]) -> Result<f64, MooError> {
    if front.is_empty() {
        return Err(MooError::EmptySet("IGD (front)"));
    }
    if reference_front.is_empty() {
        return Err(MooError::EmptySet("IGD (reference front)"));
    }
    let m = reference_front[0].len();
    check_set(front, m, "IGD front point")?;
    check_set(reference_front, m, "IGD reference point")?;
    let sum: f64 = reference_front
        .iter()
        .map(|r| {
            front
                .iter()
                .map(|p| dist(p, r))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    Ok(sum / reference_front.len() as f64)
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Deb's spread `Δ` of a two-objective front (0 = perfectly even and reaching
/// the extremes; about 1 for a badly clustered set).
///
/// The front is sorted by the first objective; `extremes`, if given, are the
/// two end points of the true front, otherwise the end-gap terms are zero.
///
/// # Errors
/// [`MooError::ObjectiveCount`] unless two objectives, [`MooError::EmptySet`] for
/// fewer than two points.
pub fn spread(front: &[Vec<f64>], extremes: Option<[&[f64]; 2]>) -> Result<f64, MooError> {
    if front.len() < 2 {
        return Err(MooError::EmptySet("spread (needs two points)"));
    }
    let m = front[0].len();
    if m != 2 {
        return Err(MooError::ObjectiveCount {
            what: "spread",
            expected: "2",
            got: m,
        });
    }
    check_set(front, 2, "spread point")?;
    let mut sorted: Vec<&[f64]> = front.iter().map(Vec::as_slice).collect();
    sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(b[1].total_cmp(&a[1])));
    let gaps: Vec<f64> = sorted.windows(2).map(|w| dist(w[0], w[1])).collect();
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    let (df, dl) = match extremes {
        Some([first, last]) => {
            // Match each extreme with the end of the sorted front nearest to it.
            let a = dist(first, sorted[0]);
            let b = dist(last, sorted[sorted.len() - 1]);
            (a, b)
        }
        None => (0.0, 0.0),
    };
    let dev: f64 = gaps.iter().map(|g| (g - mean).abs()).sum();
    let denom = df + dl + gaps.len() as f64 * mean;
    if denom <= 0.0 {
        return Ok(0.0);
    }
    Ok((df + dl + dev) / denom)
}

/// Indices of the non-dominated vectors of a set (duplicates keep their first copy).
#[must_use]
pub fn non_dominated_indices(points: &[Vec<f64>]) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            !points
                .iter()
                .enumerate()
                .any(|(j, q)| dominates(q, &points[i]) || (j < i && q == &points[i]))
        })
        .collect()
}
