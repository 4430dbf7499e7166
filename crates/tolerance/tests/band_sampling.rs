//! Tolerance bands, the included-angle rule and the point samplers.

use approx::assert_relative_eq;
use proptest::prelude::*;
use tolerance::{
    Component, PointSet, Quantity, Sampler, ToleranceBand, ToleranceError,
    included_angle_half_width,
};

fn band() -> ToleranceBand {
    ToleranceBand::builder()
        .length("l12", 1.0, 0.05)
        .length("l23", 3.5, 0.05)
        .angle("a345", 1.1, 0.02)
        .build()
        .unwrap()
}

#[test]
fn maps_corners_centre_and_sobol_origin() {
    let b = band();
    let mut out = [0.0; 3];
    b.map_point(&[0.0, 0.0, 0.0], &mut out).unwrap();
    assert_eq!(out, [0.95, 3.45, 1.08]);
    b.map_point(&[1.0, 1.0, 1.0], &mut out).unwrap();
    assert_relative_eq!(out[0], 1.05, epsilon = 1e-15);
    assert_relative_eq!(out[1], 3.55, epsilon = 1e-15);
    assert_relative_eq!(out[2], 1.12, epsilon = 1e-15);
    b.map_point(&[0.5, 0.5, 0.5], &mut out).unwrap();
    assert_eq!(out.to_vec(), b.nominal());

    // REFERENCE §4: the unscrambled point 0 is the all-minimum corner.
    let samples = b.sample(&Sampler::sobol(), 100).unwrap();
    assert_eq!(samples.len(), 100);
    assert_eq!(samples.point(0).unwrap(), &[0.95, 3.45, 1.08]);
    assert_eq!(b.components()[2].quantity, Quantity::Angle);
}

#[test]
fn samples_stay_in_band_and_cover_it() {
    let b = band();
    for sampler in [
        Sampler::sobol(),
        Sampler::sobol_scrambled(5),
        Sampler::pseudo_random(5),
        Sampler::latin_hypercube(5),
    ] {
        let s = b.sample(&sampler, 128).unwrap();
        for (k, c) in b.components().iter().enumerate() {
            let col: Vec<f64> = s.iter().map(|p| p[k]).collect();
            let lo = col.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert!(lo >= c.nominal - c.half_width && hi <= c.nominal + c.half_width);
            // 128 stratified or uniform points reach within 5 % of each edge.
            assert!(lo < c.nominal - 0.9 * c.half_width, "{sampler:?}");
            assert!(hi > c.nominal + 0.9 * c.half_width, "{sampler:?}");
        }
    }
}

#[test]
fn zero_half_width_fixes_a_component() {
    let b = ToleranceBand::from_slices(&[1.0, 2.0], &[0.0, 0.1]).unwrap();
    let s = b.sample(&Sampler::sobol(), 16).unwrap();
    assert!(s.iter().all(|p| p[0] == 1.0));
    assert_eq!(b.components()[1].name, "x1");
}

#[test]
fn bad_bands_are_typed_errors() {
    assert_eq!(ToleranceBand::new(vec![]), Err(ToleranceError::EmptyBand));
    assert_eq!(
        ToleranceBand::builder().build(),
        Err(ToleranceError::EmptyBand)
    );
    assert!(matches!(
        ToleranceBand::builder().length("a", 1.0, -0.1).build(),
        Err(ToleranceError::InvalidHalfWidth { index: 0, .. })
    ));
    assert!(matches!(
        ToleranceBand::builder()
            .length("a", 1.0, 0.1)
            .length("b", f64::NAN, 0.1)
            .build(),
        Err(ToleranceError::NonFiniteNominal { index: 1, .. })
    ));
    assert!(matches!(
        ToleranceBand::uniform(&[1.0], f64::INFINITY),
        Err(ToleranceError::InvalidHalfWidth { .. })
    ));
    assert!(matches!(
        ToleranceBand::uniform(&[1.0], f64::NAN),
        Err(ToleranceError::InvalidHalfWidth { .. })
    ));
    assert!(matches!(
        ToleranceBand::from_slices(&[1.0, 2.0], &[0.1]),
        Err(ToleranceError::DimensionMismatch { .. })
    ));
    let b = band();
    assert_eq!(
        b.sample(&Sampler::sobol(), 0),
        Err(ToleranceError::ZeroSamples)
    );
    let mut out = [0.0; 3];
    assert!(matches!(
        b.map_point(&[0.5, 0.5], &mut out),
        Err(ToleranceError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        b.map_point(&[0.5, 1.5, 0.5], &mut out),
        Err(ToleranceError::OutsideUnitCube { coordinate: 1, .. })
    ));
    let wrong = PointSet::from_row_major(2, vec![0.5; 4]).unwrap();
    assert!(matches!(
        b.map(&wrong),
        Err(ToleranceError::DimensionMismatch { .. })
    ));
    let bad_point = PointSet::from_rows(&[[0.5, 0.5, 0.5], [0.5, 0.5, -0.1]]).unwrap();
    assert!(matches!(
        b.map(&bad_point),
        Err(ToleranceError::OutsideUnitCube {
            point: 1,
            coordinate: 2,
            ..
        })
    ));
}

#[test]
fn band_serde_round_trip_and_validation() {
    let b = band();
    let json = serde_json::to_string(&b).unwrap();
    let back: ToleranceBand = serde_json::from_str(&json).unwrap();
    assert_eq!(back, b);
    let bad = r#"[{"name":"a","nominal":1.0,"half_width":-1.0,"quantity":"Length"}]"#;
    assert!(serde_json::from_str::<ToleranceBand>(bad).is_err());
    let c: Component =
        serde_json::from_str(r#"{"name":"a","nominal":1.0,"half_width":0.5,"quantity":"Angle"}"#)
            .unwrap();
    assert_eq!(c, Component::angle("a", 1.0, 0.5));
}

/// Exact angle opposite side `c` in a triangle with sides `a`, `b`.
fn angle_from_sides(a: f64, b: f64, c: f64) -> f64 {
    ((a * a + b * b - c * c) / (2.0 * a * b)).acos()
}

#[test]
fn included_angle_rule_closed_forms() {
    let t = 0.05;
    // Right isosceles triangle: c = √2, sin = 1 → Δ = √2 t.
    assert_relative_eq!(
        included_angle_half_width(t, 1.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap(),
        std::f64::consts::SQRT_2 * t,
        max_relative = 1e-14
    );
    // Equilateral: c = 1, sin 60° = √3/2 → Δ = 2t/√3.
    assert_relative_eq!(
        included_angle_half_width(t, 1.0, 1.0, std::f64::consts::FRAC_PI_3).unwrap(),
        2.0 * t / 3f64.sqrt(),
        max_relative = 1e-14
    );
    assert_eq!(included_angle_half_width(0.0, 2.0, 3.0, 1.0).unwrap(), 0.0);
}

#[test]
fn included_angle_rule_bad_input() {
    for (t, a, b, ang) in [
        (-0.1, 1.0, 1.0, 1.0),
        (f64::NAN, 1.0, 1.0, 1.0),
        (0.1, 0.0, 1.0, 1.0),
        (0.1, 1.0, -2.0, 1.0),
        (0.1, 1.0, 1.0, 0.0),
        (0.1, 1.0, 1.0, std::f64::consts::PI),
        (0.1, 1.0, 1.0, 4.0),
        (0.1, 1.0, 1.0, f64::NAN),
    ] {
        assert!(
            matches!(
                included_angle_half_width(t, a, b, ang),
                Err(ToleranceError::InvalidTriangle(_))
            ),
            "{t} {a} {b} {ang}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The rule is the first-order change of the exact law-of-cosines angle
    /// when the opposite side changes by ±t.
    #[test]
    fn included_angle_rule_is_first_order_exact(
        a in 0.5f64..5.0,
        b in 0.5f64..5.0,
        angle in 0.2f64..2.9,
    ) {
        let t = 1e-6;
        let c = (a * a + b * b - 2.0 * a * b * angle.cos()).sqrt();
        let exact = 0.5 * (angle_from_sides(a, b, c + t) - angle_from_sides(a, b, c - t));
        let rule = included_angle_half_width(t, a, b, angle).unwrap();
        prop_assert!((rule - exact).abs() <= 1e-6 * rule, "rule {} exact {}", rule, exact);
    }
}

fn stratified(set: &PointSet) -> bool {
    let n = set.len();
    (0..set.dim()).all(|k| {
        let mut hit = vec![false; n];
        set.iter().all(|p| {
            let cell = (p[k] * n as f64) as usize;
            !std::mem::replace(&mut hit[cell], true)
        })
    })
}

#[test]
fn latin_hypercube_is_stratified_for_any_n() {
    for n in [1usize, 7, 100, 128, 1000] {
        let set = Sampler::latin_hypercube(11).unit_points(n, 6).unwrap();
        assert!(stratified(&set), "n = {n}");
        assert!(set.check_unit_cube().is_ok());
    }
    let centred = Sampler::LatinHypercube {
        seed: 2,
        centred: true,
    }
    .unit_points(10, 3)
    .unwrap();
    for k in 0..3 {
        let mut col: Vec<f64> = centred.iter().map(|p| p[k]).collect();
        col.sort_by(f64::total_cmp);
        for (i, x) in col.iter().enumerate() {
            assert_relative_eq!(*x, (i as f64 + 0.5) / 10.0, epsilon = 1e-15);
        }
    }
}

#[test]
fn pseudo_random_is_seeded_uniform_and_not_stratified() {
    let a = Sampler::pseudo_random(1).unit_points(1024, 4).unwrap();
    assert_eq!(a, Sampler::pseudo_random(1).unit_points(1024, 4).unwrap());
    assert_ne!(a, Sampler::pseudo_random(2).unit_points(1024, 4).unwrap());
    assert!(a.iter().flatten().all(|x| (0.0..1.0).contains(x)));
    // Negative control for the stratification checks: 1024 independent
    // uniforms in 1024 cells collide with probability 1 − 1024!/1024^1024.
    assert!(!stratified(&a));
    let mean = a.as_slice().iter().sum::<f64>() / a.as_slice().len() as f64;
    // Standard error of the mean of 4096 uniforms is 0.0045.
    assert!((mean - 0.5).abs() < 0.02);
    assert!(stratified(&Sampler::sobol().unit_points(1024, 4).unwrap()));
}

#[test]
fn sampler_bad_input() {
    for s in [
        Sampler::sobol(),
        Sampler::pseudo_random(0),
        Sampler::latin_hypercube(0),
    ] {
        assert_eq!(s.unit_points(0, 3), Err(ToleranceError::ZeroSamples));
        assert_eq!(s.unit_points(3, 0), Err(ToleranceError::ZeroDimensions));
    }
    assert_eq!(Sampler::default(), Sampler::sobol());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Latin hypercube stratification holds for every n, dimension and seed.
    #[test]
    fn latin_hypercube_stratified_for_any_seed(seed in any::<u64>(), n in 1usize..300, d in 1usize..8) {
        let set = Sampler::latin_hypercube(seed).unit_points(n, d).unwrap();
        prop_assert!(stratified(&set));
    }

    /// Every sample of any band lies inside it, and the mapping is the
    /// affine map of the unit point.
    #[test]
    fn samples_lie_in_any_band(
        comps in proptest::collection::vec((-1e3f64..1e3, 0.0f64..10.0), 1..12),
        seed in any::<u64>(),
    ) {
        let nominal: Vec<f64> = comps.iter().map(|c| c.0).collect();
        let half: Vec<f64> = comps.iter().map(|c| c.1).collect();
        let band = ToleranceBand::from_slices(&nominal, &half).unwrap();
        let unit = Sampler::sobol_scrambled(seed).unit_points(32, band.dim()).unwrap();
        let s = band.map(&unit).unwrap();
        for (p, u) in s.iter().zip(&unit) {
            for k in 0..band.dim() {
                prop_assert!(p[k] >= nominal[k] - half[k] && p[k] <= nominal[k] + half[k]);
                let expected = nominal[k] + (2.0 * u[k] - 1.0) * half[k];
                prop_assert!((p[k] - expected).abs() <= 1e-12 * (1.0 + expected.abs()));
            }
        }
    }
}
