//! Small dense LU with partial pivoting, in place and allocation-free.

/// Factorizes the row-major `n`×`n` matrix `a` in place (PA = LU).
///
/// Returns the smallest pivot magnitude, or `None` if a pivot is below
/// `tol` (numerically singular).
pub(crate) fn lu_in_place(a: &mut [f64], n: usize, perm: &mut [usize], tol: f64) -> Option<f64> {
    let a = &mut a[..n * n];
    let perm = &mut perm[..n];
    let mut min_piv = f64::INFINITY;
    for (i, p) in perm.iter_mut().enumerate() {
        *p = i;
    }
    for k in 0..n {
        let mut best = k;
        let mut best_v = a[k * n + k].abs();
        for i in k + 1..n {
            let v = a[i * n + k].abs();
            if v > best_v {
                best = i;
                best_v = v;
            }
        }
        if best_v.is_nan() || best_v <= tol {
            return None;
        }
        min_piv = min_piv.min(best_v);
        if best != k {
            let (top, bottom) = a.split_at_mut(best * n);
            top[k * n..k * n + n].swap_with_slice(&mut bottom[..n]);
            perm.swap(k, best);
        }
        let (upper, lower) = a.split_at_mut((k + 1) * n);
        let pivot_row = &upper[k * n..k * n + n];
        let piv = pivot_row[k];
        for row in lower.chunks_exact_mut(n) {
            let f = row[k] / piv;
            row[k] = f;
            if f != 0.0 {
                for (x, &p) in row[k + 1..].iter_mut().zip(&pivot_row[k + 1..]) {
                    *x -= f * p;
                }
            }
        }
    }
    Some(min_piv)
}

/// Solves `LU x = P b` with factors from [`lu_in_place`]; `b` is overwritten by `x`.
pub(crate) fn lu_solve(a: &[f64], n: usize, perm: &[usize], b: &mut [f64], work: &mut [f64]) {
    let a = &a[..n * n];
    let work = &mut work[..n];
    for (w, &p) in work.iter_mut().zip(&perm[..n]) {
        *w = b[p];
    }
    for i in 0..n {
        let row = &a[i * n..i * n + i];
        let s: f64 = row.iter().zip(&work[..i]).map(|(x, y)| x * y).sum();
        work[i] -= s;
    }
    for i in (0..n).rev() {
        let row = &a[i * n..(i + 1) * n];
        let s: f64 = row[i + 1..]
            .iter()
            .zip(&work[i + 1..])
            .map(|(x, y)| x * y)
            .sum();
        work[i] = (work[i] - s) / row[i];
    }
    b[..n].copy_from_slice(work);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_against_nalgebra() {
        let m = [4.0, -2.0, 1.0, 3.0, 6.0, -4.0, 2.0, 1.0, 8.0];
        let b = [1.0, 2.0, 3.0];
        let mut a = m;
        let mut perm = [0; 3];
        let mut x = b;
        let mut w = [0.0; 3];
        lu_in_place(&mut a, 3, &mut perm, 1e-300).unwrap();
        lu_solve(&a, 3, &perm, &mut x, &mut w);
        let na = nalgebra::Matrix3::from_row_slice(&m);
        let xr = na
            .lu()
            .solve(&nalgebra::Vector3::from_row_slice(&b))
            .unwrap();
        for i in 0..3 {
            assert!((x[i] - xr[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn detects_singular() {
        let mut a = [1.0, 2.0, 2.0, 4.0];
        let mut perm = [0; 2];
        assert!(lu_in_place(&mut a, 2, &mut perm, 1e-12).is_none());
    }
}
