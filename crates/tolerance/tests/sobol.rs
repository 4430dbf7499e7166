//! Sobol points against scipy and against the `sobol` crate's iterator, and
//! the net (stratification) property of plain and scrambled points.

use proptest::prelude::*;
use tolerance::{PointSet, Sampler, SobolSequence, ToleranceError};

/// REFERENCE.md §7: first 8 points in 3-D of
/// `scipy.stats.qmc.Sobol(d=3, scramble=False)`.
const SCIPY_3D_FIRST8: [[f64; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [0.5, 0.5, 0.5],
    [0.75, 0.25, 0.25],
    [0.25, 0.75, 0.75],
    [0.375, 0.375, 0.625],
    [0.875, 0.875, 0.125],
    [0.625, 0.125, 0.875],
    [0.125, 0.625, 0.375],
];

/// Produced with scipy 1.17.1:
/// `qmc.Sobol(d=11, scramble=False).random(16)`.
const SCIPY_11D_FIRST16: [[f64; 11]; 16] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5],
    [
        0.75, 0.25, 0.25, 0.25, 0.75, 0.75, 0.25, 0.75, 0.75, 0.75, 0.75,
    ],
    [
        0.25, 0.75, 0.75, 0.75, 0.25, 0.25, 0.75, 0.25, 0.25, 0.25, 0.25,
    ],
    [
        0.375, 0.375, 0.625, 0.875, 0.375, 0.125, 0.375, 0.875, 0.875, 0.625, 0.875,
    ],
    [
        0.875, 0.875, 0.125, 0.375, 0.875, 0.625, 0.875, 0.375, 0.375, 0.125, 0.375,
    ],
    [
        0.625, 0.125, 0.875, 0.625, 0.625, 0.875, 0.125, 0.125, 0.125, 0.375, 0.125,
    ],
    [
        0.125, 0.625, 0.375, 0.125, 0.125, 0.375, 0.625, 0.625, 0.625, 0.875, 0.625,
    ],
    [
        0.1875, 0.3125, 0.9375, 0.4375, 0.5625, 0.3125, 0.4375, 0.9375, 0.9375, 0.3125, 0.6875,
    ],
    [
        0.6875, 0.8125, 0.4375, 0.9375, 0.0625, 0.8125, 0.9375, 0.4375, 0.4375, 0.8125, 0.1875,
    ],
    [
        0.9375, 0.0625, 0.6875, 0.1875, 0.3125, 0.5625, 0.1875, 0.1875, 0.1875, 0.5625, 0.4375,
    ],
    [
        0.4375, 0.5625, 0.1875, 0.6875, 0.8125, 0.0625, 0.6875, 0.6875, 0.6875, 0.0625, 0.9375,
    ],
    [
        0.3125, 0.1875, 0.3125, 0.5625, 0.9375, 0.4375, 0.0625, 0.0625, 0.0625, 0.9375, 0.3125,
    ],
    [
        0.8125, 0.6875, 0.8125, 0.0625, 0.4375, 0.9375, 0.5625, 0.5625, 0.5625, 0.4375, 0.8125,
    ],
    [
        0.5625, 0.4375, 0.0625, 0.8125, 0.1875, 0.6875, 0.3125, 0.8125, 0.8125, 0.1875, 0.5625,
    ],
    [
        0.0625, 0.9375, 0.5625, 0.3125, 0.6875, 0.1875, 0.8125, 0.3125, 0.3125, 0.6875, 0.0625,
    ],
];

/// Produced with scipy 1.17.1:
/// `s = qmc.Sobol(d=11, scramble=False); s.fast_forward(1000); s.random(3)`.
const SCIPY_11D_FROM1000: [[f64; 11]; 3] = [
    [
        0.2197265625,
        0.0966796875,
        0.5185546875,
        0.6767578125,
        0.2802734375,
        0.9072265625,
        0.0458984375,
        0.8994140625,
        0.5009765625,
        0.0693359375,
        0.0849609375,
    ],
    [
        0.7197265625,
        0.5966796875,
        0.0185546875,
        0.1767578125,
        0.7802734375,
        0.4072265625,
        0.5458984375,
        0.3994140625,
        0.0009765625,
        0.5693359375,
        0.5849609375,
    ],
    [
        0.9697265625,
        0.3466796875,
        0.7685546875,
        0.9267578125,
        0.5302734375,
        0.1572265625,
        0.2958984375,
        0.1494140625,
        0.2509765625,
        0.8193359375,
        0.8349609375,
    ],
];

/// Produced with scipy 1.17.1:
/// `s = qmc.Sobol(d=40, scramble=False); s.fast_forward(777); s.random(1)`.
const SCIPY_40D_AT777: [f64; 40] = [
    0.6923828125,
    0.9365234375,
    0.1630859375,
    0.2744140625,
    0.6357421875,
    0.3564453125,
    0.1904296875,
    0.7626953125,
    0.3486328125,
    0.3232421875,
    0.7451171875,
    0.6962890625,
    0.3837890625,
    0.4736328125,
    0.5693359375,
    0.5146484375,
    0.4033203125,
    0.8642578125,
    0.3701171875,
    0.7529296875,
    0.2373046875,
    0.2724609375,
    0.9462890625,
    0.4814453125,
    0.3447265625,
    0.1455078125,
    0.0595703125,
    0.7802734375,
    0.0634765625,
    0.1103515625,
    0.5419921875,
    0.8994140625,
    0.1123046875,
    0.0029296875,
    0.8056640625,
    0.9462890625,
    0.4619140625,
    0.3505859375,
    0.3427734375,
    0.3583984375,
];

fn assert_rows_eq<const D: usize>(set: &PointSet, expected: &[[f64; D]]) {
    assert_eq!(set.dim(), D);
    assert_eq!(set.len(), expected.len());
    for (i, (got, want)) in set.iter().zip(expected).enumerate() {
        // Sobol points are dyadic rationals: equality is exact.
        assert_eq!(got, &want[..], "point {i}");
    }
}

#[test]
fn first_points_match_scipy_3d() {
    let set = SobolSequence::new(3).unwrap().points(8).unwrap();
    assert_rows_eq(&set, &SCIPY_3D_FIRST8);
}

#[test]
fn first_points_match_scipy_11d() {
    let set = SobolSequence::new(11).unwrap().points(16).unwrap();
    assert_rows_eq(&set, &SCIPY_11D_FIRST16);
}

#[test]
fn skipped_points_match_scipy_11d_and_40d() {
    let seq = SobolSequence::new(11).unwrap();
    assert_rows_eq(&seq.points_from(1000, 3).unwrap(), &SCIPY_11D_FROM1000);
    let mut p = vec![0.0; 40];
    SobolSequence::new(40).unwrap().point(777, &mut p).unwrap();
    assert_eq!(p, SCIPY_40D_AT777);
}

#[test]
fn matches_the_sobol_crate_iterator() {
    // The crate's own Gray-code iterator is an independent generator built
    // on the same direction numbers; it emits point 0 first.
    for (dim, n, table) in [(11usize, 4096usize, 0u8), (300, 64, 1)] {
        let params = if table == 0 {
            sobol::params::JoeKuoD6::minimal()
        } else {
            sobol::params::JoeKuoD6::standard()
        };
        let reference: Vec<Vec<f64>> = sobol::Sobol::<f64>::new(dim, &params).take(n).collect();
        let ours = SobolSequence::new(dim).unwrap().points(n).unwrap();
        for (i, (a, b)) in ours.iter().zip(&reference).enumerate() {
            assert_eq!(a, &b[..], "dim {dim}, point {i}");
        }
    }
}

#[test]
fn random_access_equals_sequential() {
    let seq = SobolSequence::new(7).unwrap().scrambled(3);
    let all = seq.points(300).unwrap();
    let mut p = vec![0.0; 7];
    for i in [0usize, 1, 2, 63, 64, 65, 255, 299] {
        seq.point(i as u64, &mut p).unwrap();
        assert_eq!(&p[..], all.point(i).unwrap(), "point {i}");
    }
    let tail = seq.points_from(100, 200).unwrap();
    assert_eq!(tail.as_slice(), &all.as_slice()[700..]);
}

/// Every 1-D projection of 2^m points has exactly one point in each
/// interval [k/2^m, (k+1)/2^m).
fn assert_stratified_1d(set: &PointSet, m: u32) {
    let n = 1usize << m;
    assert_eq!(set.len(), n);
    for k in 0..set.dim() {
        let mut hit = vec![false; n];
        for p in set {
            assert!((0.0..1.0).contains(&p[k]));
            let cell = (p[k] * n as f64) as usize;
            assert!(!hit[cell], "coordinate {k}: cell {cell} hit twice");
            hit[cell] = true;
        }
    }
}

/// The first two Sobol coordinates form a (0, m, 2)-net: every elementary
/// box [a/2^i, (a+1)/2^i) x [b/2^(m-i), (b+1)/2^(m-i)) holds one point.
fn assert_net_2d(set: &PointSet, m: u32) {
    let n = 1usize << m;
    for i in 0..=m {
        let (nx, ny) = (1usize << i, 1usize << (m - i));
        let mut hit = vec![false; n];
        for p in set {
            let cx = (p[0] * nx as f64) as usize;
            let cy = (p[1] * ny as f64) as usize;
            let cell = cx * ny + cy;
            assert!(!hit[cell], "box ({cx}, {cy}) of split {i} hit twice");
            hit[cell] = true;
        }
    }
}

#[test]
fn unscrambled_points_are_stratified() {
    for m in [1u32, 4, 7, 10] {
        let set = SobolSequence::new(11).unwrap().points(1 << m).unwrap();
        assert_stratified_1d(&set, m);
        assert_net_2d(&set, m);
    }
}

#[test]
fn scrambled_points_are_stratified_and_seeded() {
    for seed in [0u64, 1, 42, u64::MAX] {
        let seq = SobolSequence::new(11).unwrap().scrambled(seed);
        assert_eq!(seq.seed(), Some(seed));
        for m in [3u32, 8, 10] {
            let set = seq.points(1 << m).unwrap();
            assert_stratified_1d(&set, m);
            assert_net_2d(&set, m);
        }
    }
    let a = Sampler::sobol_scrambled(9).unit_points(64, 5).unwrap();
    let b = Sampler::sobol_scrambled(9).unit_points(64, 5).unwrap();
    let c = Sampler::sobol_scrambled(10).unit_points(64, 5).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
    // Scrambling moves the origin away from point 0.
    assert!(a.point(0).unwrap().iter().all(|&x| x != 0.0));
    // Re-scrambling starts from the plain sequence, not from the last scramble.
    let twice = SobolSequence::new(5).unwrap().scrambled(10).scrambled(9);
    assert_eq!(twice.points(64).unwrap(), a);
}

#[test]
fn paper_sample_count_is_allowed() {
    let set = Sampler::sobol().unit_points(100, 11).unwrap();
    assert_eq!(set.len(), 100);
    assert_eq!(set.point(0).unwrap(), &[0.0; 11]);
}

#[test]
fn bad_requests_are_typed_errors() {
    assert_eq!(SobolSequence::new(0), Err(ToleranceError::ZeroDimensions));
    assert!(matches!(
        SobolSequence::new(SobolSequence::MAX_DIM + 1),
        Err(ToleranceError::TooManyDimensions { .. })
    ));
    let seq = SobolSequence::new(3).unwrap();
    assert_eq!(seq.points(0), Err(ToleranceError::ZeroSamples));
    assert!(matches!(
        seq.points_from(SobolSequence::MAX_POINTS - 1, 2),
        Err(ToleranceError::TooManySamples { .. })
    ));
    let mut wrong = vec![0.0; 4];
    assert!(matches!(
        seq.point(0, &mut wrong),
        Err(ToleranceError::DimensionMismatch { .. })
    ));
    assert!(seq.points_from(SobolSequence::MAX_POINTS - 2, 2).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Any seed, any dimension: scrambled points stay in [0, 1), keep the
    /// 1-D stratification of 2^m points and the (0, m, 2)-net of the first
    /// two coordinates. (The 1-D check alone cannot tell a correct
    /// lower-triangular scramble from a wrong upper-triangular one; the
    /// 2-D check can.)
    #[test]
    fn scramble_keeps_stratification(seed in any::<u64>(), dim in 1usize..20, m in 0u32..9) {
        let set = SobolSequence::new(dim).unwrap().scrambled(seed).points(1 << m).unwrap();
        assert_stratified_1d(&set, m);
        if dim >= 2 {
            assert_net_2d(&set, m);
        }
    }
}

#[test]
fn serde_rebuilds_generators_and_validates_point_sets() {
    let seq = SobolSequence::new(6).unwrap().scrambled(77);
    let json = serde_json::to_string(&seq).unwrap();
    assert!(json.len() < 40, "only dim and seed are stored: {json}");
    let back: SobolSequence = serde_json::from_str(&json).unwrap();
    assert_eq!(back, seq);
    assert!(serde_json::from_str::<SobolSequence>(r#"{"dim":0,"seed":null}"#).is_err());

    let pts = seq.points(8).unwrap();
    let back: PointSet = serde_json::from_str(&serde_json::to_string(&pts).unwrap()).unwrap();
    assert_eq!(back, pts);
    assert!(serde_json::from_str::<PointSet>(r#"{"dim":0,"data":[]}"#).is_err());
    assert!(serde_json::from_str::<PointSet>(r#"{"dim":2,"data":[1.0,2.0,3.0]}"#).is_err());
}

#[test]
fn largest_dimension_is_available() {
    // The extended Joe–Kuo table must cover MAX_DIM, or construction would
    // index past it.
    let seq = SobolSequence::new(SobolSequence::MAX_DIM).unwrap();
    let mut p = vec![0.0; SobolSequence::MAX_DIM];
    seq.point(1, &mut p).unwrap();
    assert!(p.iter().all(|&x| x == 0.5));
    // Point 2 of every coordinate is 1/4 or 3/4 (first two direction numbers).
    seq.point(2, &mut p).unwrap();
    assert!(p.iter().all(|&x| x == 0.25 || x == 0.75));
}
