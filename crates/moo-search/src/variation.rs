//! Variation operators shared by the evolutionary solver: bounded simulated
//! binary crossover and polynomial mutation (Deb & Agrawal 1995; Deb 2001).

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Bounded SBX on one pair of parents, in place.
pub(crate) fn sbx(
    a: &mut [f64],
    b: &mut [f64],
    bounds: &[(f64, f64)],
    eta: f64,
    rng: &mut ChaCha8Rng,
) {
    let expo = 1.0 / (eta + 1.0);
    for ((xa, xb), &(lo, hi)) in a.iter_mut().zip(b.iter_mut()).zip(bounds) {
        // Draw both numbers unconditionally so the stream does not depend on the data.
        let swap_var: f64 = rng.random();
        let u: f64 = rng.random();
        let side: bool = rng.random();
        if swap_var > 0.5 || (*xa - *xb).abs() <= 1e-14 || hi <= lo {
            continue;
        }
        let (y1, y2) = if *xa < *xb { (*xa, *xb) } else { (*xb, *xa) };
        let d = y2 - y1;
        let betaq = |beta: f64| {
            let alpha = 2.0 - beta.powf(-(eta + 1.0));
            if u <= 1.0 / alpha {
                (u * alpha).powf(expo)
            } else {
                (1.0 / (2.0 - u * alpha)).powf(expo)
            }
        };
        let c1 = 0.5 * ((y1 + y2) - betaq(1.0 + 2.0 * (y1 - lo) / d) * d);
        let c2 = 0.5 * ((y1 + y2) + betaq(1.0 + 2.0 * (hi - y2) / d) * d);
        let (c1, c2) = (c1.clamp(lo, hi), c2.clamp(lo, hi));
        if side {
            *xa = c2;
            *xb = c1;
        } else {
            *xa = c1;
            *xb = c2;
        }
    }
}

/// Bounded polynomial mutation, in place, each variable with probability `prob`.
pub(crate) fn polynomial_mutation(
    x: &mut [f64],
    bounds: &[(f64, f64)],
    prob: f64,
    eta: f64,
    rng: &mut ChaCha8Rng,
) {
    let expo = 1.0 / (eta + 1.0);
    for (v, &(lo, hi)) in x.iter_mut().zip(bounds) {
        let p: f64 = rng.random();
        let r: f64 = rng.random();
        if p >= prob || hi <= lo {
            continue;
        }
        let range = hi - lo;
        let d1 = (*v - lo) / range;
        let d2 = (hi - *v) / range;
        let dq = if r < 0.5 {
            let val = 2.0 * r + (1.0 - 2.0 * r) * (1.0 - d1).powf(eta + 1.0);
            val.powf(expo) - 1.0
        } else {
            let val = 2.0 * (1.0 - r) + 2.0 * (r - 0.5) * (1.0 - d2).powf(eta + 1.0);
            1.0 - val.powf(expo)
        };
        *v = (*v + dq * range).clamp(lo, hi);
    }
}

/// A uniformly random point in the box.
pub(crate) fn random_point(bounds: &[(f64, f64)], rng: &mut ChaCha8Rng) -> Vec<f64> {
    bounds
        .iter()
        .map(|&(lo, hi)| {
            let u: f64 = rng.random();
            lo + u * (hi - lo)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::SeedableRng;

    proptest! {
        #[test]
        fn operators_stay_in_bounds(seed in 0u64..1000, a in prop::collection::vec(-3.0f64..3.0, 4), b in prop::collection::vec(-3.0f64..3.0, 4)) {
            let bounds = [(-3.0, 3.0), (-1.0, 1.0), (0.0, 0.0), (-3.0, 3.0)];
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut a = a;
            let mut b = b;
            for (v, &(lo, hi)) in a.iter_mut().chain(b.iter_mut()).zip(bounds.iter().cycle()) {
                *v = v.clamp(lo, hi);
            }
            sbx(&mut a, &mut b, &bounds, 15.0, &mut rng);
            polynomial_mutation(&mut a, &bounds, 1.0, 20.0, &mut rng);
            for (v, &(lo, hi)) in a.iter().chain(b.iter()).zip(bounds.iter().cycle()) {
                prop_assert!(v.is_finite() && *v >= lo && *v <= hi);
            }
        }
    }

    #[test]
    fn sbx_preserves_the_parent_mean() {
        // Unbounded-interior SBX is symmetric about the parents' midpoint:
        // c1 + c2 = y1 + y2 whenever neither child is clamped.
        let bounds = [(-1e6, 1e6)];
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..1000 {
            let (mut a, mut b) = ([0.2], [0.7]);
            sbx(&mut a, &mut b, &bounds, 15.0, &mut rng);
            assert!((a[0] + b[0] - 0.9).abs() < 1e-12);
        }
    }

    #[test]
    fn mutation_is_centred_and_scales_with_eta() {
        // The polynomial distribution is symmetric about the parent away from
        // the bounds, and concentrates as eta grows (mean |delta| ~ 1/(eta+2)).
        let bounds = [(-1e3, 1e3)];
        let spread = |eta: f64| {
            let mut rng = ChaCha8Rng::seed_from_u64(9);
            let (mut sum, mut abs) = (0.0, 0.0);
            for _ in 0..20_000 {
                let mut x = [0.0];
                polynomial_mutation(&mut x, &bounds, 1.0, eta, &mut rng);
                sum += x[0];
                abs += x[0].abs();
            }
            (sum / 20_000.0 / 2e3, abs / 20_000.0 / 2e3)
        };
        let (m5, a5) = spread(5.0);
        let (m50, a50) = spread(50.0);
        assert!(m5.abs() < 0.01 && m50.abs() < 0.002);
        // E|delta| = 1/(eta + 2) for the unbounded polynomial distribution.
        assert!((a5 - 1.0 / 7.0).abs() < 0.01, "{a5}");
        assert!((a50 - 1.0 / 52.0).abs() < 0.002, "{a50}");
    }
}
