//! Centred L2 discrepancy against scipy and its invariances.

use approx::assert_relative_eq;
use proptest::prelude::*;
use tolerance::{
    PointSet, Sampler, SobolSequence, ToleranceError, centred_l2_discrepancy,
    centred_l2_discrepancy_sq,
};

fn set(rows: &[&[f64]]) -> PointSet {
    PointSet::from_rows(rows).unwrap()
}

#[test]
fn matches_scipy_on_small_sets() {
    // Every constant below is `scipy.stats.qmc.discrepancy(x, method="CD")`
    // computed with scipy 1.17.1 on the same points.
    let a = set(&[
        &[0.1, 0.2],
        &[0.4, 0.9],
        &[0.75, 0.35],
        &[0.55, 0.6],
        &[0.95, 0.05],
    ]);
    assert_relative_eq!(
        centred_l2_discrepancy_sq(&a).unwrap(),
        0.029167361111110734,
        max_relative = 1e-12
    );
    let c = set(&[
        &[0.0, 0.0, 0.0, 0.0],
        &[1.0, 1.0, 1.0, 1.0],
        &[0.5, 0.25, 0.125, 0.9],
        &[0.3, 0.7, 0.2, 0.6],
    ]);
    assert_relative_eq!(
        centred_l2_discrepancy_sq(&c).unwrap(),
        0.3833403107484563,
        max_relative = 1e-12
    );
    // qmc.Sobol(d=3, scramble=False).random(16)
    let s16 = SobolSequence::new(3).unwrap().points(16).unwrap();
    assert_relative_eq!(
        centred_l2_discrepancy_sq(&s16).unwrap(),
        0.00787341567101274,
        max_relative = 1e-12
    );
    // qmc.Sobol(d=11, scramble=False).random(128)
    let s128 = SobolSequence::new(11).unwrap().points(128).unwrap();
    assert_relative_eq!(
        centred_l2_discrepancy_sq(&s128).unwrap(),
        0.023274113535541208,
        max_relative = 1e-11
    );
}

#[test]
fn single_centre_point_closed_form() {
    // One point at the centre of [0,1]^d: CD² = (13/12)^d − 2 + 1.
    for d in 1..6 {
        let p = PointSet::from_row_major(d, vec![0.5; d]).unwrap();
        let expected = (13.0f64 / 12.0).powi(d as i32) - 1.0;
        assert_relative_eq!(
            centred_l2_discrepancy_sq(&p).unwrap(),
            expected,
            max_relative = 1e-13
        );
        assert_relative_eq!(
            centred_l2_discrepancy(&p).unwrap(),
            expected.sqrt(),
            max_relative = 1e-13
        );
    }
}

#[test]
fn sobol_beats_pseudo_random() {
    for (n, d) in [(256usize, 3usize), (1024, 11), (128, 5)] {
        let sobol =
            centred_l2_discrepancy_sq(&Sampler::sobol().unit_points(n, d).unwrap()).unwrap();
        for seed in 0..5 {
            let random =
                centred_l2_discrepancy_sq(&Sampler::pseudo_random(seed).unit_points(n, d).unwrap())
                    .unwrap();
            assert!(
                sobol < random,
                "n {n}, d {d}, seed {seed}: Sobol {sobol} vs random {random}"
            );
        }
        let scrambled =
            centred_l2_discrepancy_sq(&Sampler::sobol_scrambled(7).unit_points(n, d).unwrap())
                .unwrap();
        let random =
            centred_l2_discrepancy_sq(&Sampler::pseudo_random(7).unit_points(n, d).unwrap())
                .unwrap();
        assert!(
            scrambled < random,
            "scrambled {scrambled} vs random {random}"
        );
    }
}

#[test]
fn independent_of_thread_count() {
    let pts = Sampler::pseudo_random(3).unit_points(500, 6).unwrap();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| centred_l2_discrepancy_sq(&pts).unwrap())
    };
    let one = run(1);
    assert_eq!(one.to_bits(), run(2).to_bits());
    assert_eq!(one.to_bits(), run(5).to_bits());
}

#[test]
fn rejects_points_outside_the_cube() {
    let p = set(&[&[0.2, 0.3], &[0.5, 1.5]]);
    assert_eq!(
        centred_l2_discrepancy_sq(&p),
        Err(ToleranceError::OutsideUnitCube {
            point: 1,
            coordinate: 1,
            value: 1.5
        })
    );
    let q = set(&[&[f64::NAN]]);
    assert!(matches!(
        centred_l2_discrepancy_sq(&q),
        Err(ToleranceError::OutsideUnitCube { .. })
    ));
    let empty = PointSet::from_row_major(2, vec![]).unwrap();
    assert_eq!(
        centred_l2_discrepancy_sq(&empty),
        Err(ToleranceError::ZeroSamples)
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// CD is non-negative and invariant under reflecting a coordinate about
    /// 1/2, permuting coordinates and permuting points (its defining
    /// symmetries).
    #[test]
    fn symmetries(
        data in proptest::collection::vec(0.0f64..=1.0, 3 * 12),
        flip in 0usize..3,
        rot in 1usize..3,
    ) {
        let d = 3;
        let base = PointSet::from_row_major(d, data.clone()).unwrap();
        let cd = centred_l2_discrepancy_sq(&base).unwrap();
        prop_assert!(cd >= -1e-15);

        let mut reflected = data.clone();
        for row in reflected.chunks_exact_mut(d) {
            row[flip] = 1.0 - row[flip];
        }
        let r = centred_l2_discrepancy_sq(&PointSet::from_row_major(d, reflected).unwrap()).unwrap();
        prop_assert!((r - cd).abs() <= 1e-12 * cd.abs().max(1.0));

        let mut rotated = data.clone();
        for row in rotated.chunks_exact_mut(d) {
            row.rotate_left(rot);
        }
        let q = centred_l2_discrepancy_sq(&PointSet::from_row_major(d, rotated).unwrap()).unwrap();
        prop_assert!((q - cd).abs() <= 1e-12 * cd.abs().max(1.0));

        let mut reversed: Vec<f64> = Vec::with_capacity(data.len());
        for row in data.chunks_exact(d).rev() {
            reversed.extend_from_slice(row);
        }
        let s = centred_l2_discrepancy_sq(&PointSet::from_row_major(d, reversed).unwrap()).unwrap();
        prop_assert!((s - cd).abs() <= 1e-12 * cd.abs().max(1.0));
    }
}
