//! Periodic spectral differentiation (real DFT, O(M²), no allocation beyond the result).

use std::f64::consts::TAU;

/// First and second derivatives, with respect to the sample index, of the
/// trigonometric interpolant of the periodic samples `f`. The Nyquist mode
/// (even M) is dropped, as is standard for odd derivatives.
pub(crate) fn periodic_derivatives(f: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let m = f.len();
    let (cos_t, sin_t): (Vec<f64>, Vec<f64>) = (0..m)
        .map(|j| {
            let a = TAU * j as f64 / m as f64;
            (a.cos(), a.sin())
        })
        .unzip();
    let kmax = (m - 1) / 2;
    let mut re = vec![0.0; kmax + 1];
    let mut im = vec![0.0; kmax + 1];
    for k in 1..=kmax {
        let (mut sr, mut si) = (0.0, 0.0);
        let mut idx = 0;
        for &v in f {
            sr += v * cos_t[idx];
            si -= v * sin_t[idx];
            idx += k;
            if idx >= m {
                idx -= m;
            }
        }
        re[k] = sr;
        im[k] = si;
    }
    let mut d1 = vec![0.0; m];
    let mut d2 = vec![0.0; m];
    let w = TAU / m as f64;
    for k in 1..=kmax {
        let kw = k as f64 * w;
        let (a, b) = (re[k], im[k]);
        let mut idx = 0;
        for j in 0..m {
            // f = (2/M) Σ Re(F_k e^{i k w j}); derivatives multiply by (i k w)^p.
            let (c, s) = (cos_t[idx], sin_t[idx]);
            let rp = a * c - b * s;
            let ip = a * s + b * c;
            d1[j] += -kw * ip;
            d2[j] += -kw * kw * rp;
            idx += k;
            if idx >= m {
                idx -= m;
            }
        }
    }
    let s = 2.0 / m as f64;
    d1.iter_mut().for_each(|v| *v *= s);
    d2.iter_mut().for_each(|v| *v *= s);
    (d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differentiates_trig_polynomial_exactly() {
        let m = 64;
        let f: Vec<f64> = (0..m)
            .map(|j| {
                let t = TAU * j as f64 / m as f64;
                (3.0 * t).sin() + 0.5 * (7.0 * t).cos()
            })
            .collect();
        let (d1, d2) = periodic_derivatives(&f);
        let w = TAU / m as f64;
        for j in 0..m {
            let t = TAU * j as f64 / m as f64;
            let e1 = (3.0 * (3.0 * t).cos() - 3.5 * (7.0 * t).sin()) * w;
            let e2 = (-9.0 * (3.0 * t).sin() - 24.5 * (7.0 * t).cos()) * w * w;
            assert!((d1[j] - e1).abs() < 1e-12, "{j}");
            assert!((d2[j] - e2).abs() < 1e-12, "{j}");
        }
    }
}
