//! Hypervolume, IGD, spread, non-dominated sorting and crowding against
//! hand-computed values, analytic fronts and brute-force oracles.

mod common;

use approx::assert_relative_eq;
use moo_search::dominance::{crowding_distance, dominates, non_dominated_sort};
use moo_search::indicators::{hypervolume, igd, non_dominated_indices, spread};
use moo_search::problems::{Dtlz2, Zdt1, Zdt2};
use moo_search::{MooError, ParetoArchive, Point};
use proptest::prelude::*;

#[test]
fn hypervolume_2d_hand_made() {
    // Staircase of three boxes: 1*1 + 1*2 + 1*3 = 6.
    let pts = vec![vec![1.0, 3.0], vec![2.0, 2.0], vec![3.0, 1.0]];
    assert_relative_eq!(hypervolume(&pts, &[4.0, 4.0]).unwrap(), 6.0);
    // A dominated point and a point outside the reference box add nothing.
    let mut more = pts.clone();
    more.push(vec![3.5, 3.5]);
    more.push(vec![0.5, 4.5]);
    assert_relative_eq!(hypervolume(&more, &[4.0, 4.0]).unwrap(), 6.0);
    assert_eq!(hypervolume(&[], &[1.0, 1.0]).unwrap(), 0.0);
}

#[test]
fn hypervolume_3d_hand_made() {
    let r = [2.0, 2.0, 2.0];
    let a = vec![1.0, 0.0, 0.0];
    let b = vec![0.0, 1.0, 0.0];
    // vol(a) = 1*2*2 = 4, vol(b) = 2*1*2 = 4, overlap = 1*1*2 = 2.
    assert_relative_eq!(hypervolume(std::slice::from_ref(&a), &r).unwrap(), 4.0);
    assert_relative_eq!(hypervolume(&[a, b], &r).unwrap(), 6.0);
}

#[test]
fn hypervolume_of_analytic_fronts() {
    // Sampling a continuous front from below converges to its exact volume;
    // the staircase error is bounded by max|f2'| / (2 N) summed: O(1/N).
    let z1 = hypervolume(&Zdt1::true_front(100_001), &[1.1, 1.1]).unwrap();
    assert!(z1 < common::ZDT1_HV && common::ZDT1_HV - z1 < 2e-5, "{z1}");
    let z2 = hypervolume(&Zdt2::true_front(100_001), &[1.1, 1.1]).unwrap();
    assert!(z2 < common::ZDT2_HV && common::ZDT2_HV - z2 < 2e-5, "{z2}");
    // DTLZ2, 3 objectives: 1.331 - pi/6 (REFERENCE section 7). A 60 x 60
    // angular grid is a staircase under the sphere, so it is a little low.
    let exact = 1.331 - std::f64::consts::PI / 6.0;
    let coarse = hypervolume(&Dtlz2::true_front_3d(30), &[1.1; 3]).unwrap();
    let fine = hypervolume(&Dtlz2::true_front_3d(60), &[1.1; 3]).unwrap();
    assert!(coarse < fine && fine < exact, "{coarse} {fine} {exact}");
    assert!((exact - fine) / exact < 0.02, "{fine} vs {exact}");
}

#[test]
fn hypervolume_rejects_bad_input() {
    assert!(matches!(
        hypervolume(&[vec![1.0]], &[2.0]),
        Err(MooError::ObjectiveCount { .. })
    ));
    assert!(matches!(
        hypervolume(&[vec![1.0, f64::NAN]], &[2.0, 2.0]),
        Err(MooError::NonFinite { .. })
    ));
    assert!(matches!(
        hypervolume(&[vec![1.0, 1.0, 1.0]], &[2.0, 2.0]),
        Err(MooError::DimensionMismatch { .. })
    ));
}

/// Inclusion–exclusion over all subsets: volume of the union of the boxes
/// `[p, r]`; exponential, but independent of the slicing algorithm.
fn hv_inclusion_exclusion(pts: &[Vec<f64>], r: &[f64]) -> f64 {
    let n = pts.len();
    let mut total = 0.0;
    for mask in 1u32..(1 << n) {
        let mut corner = vec![f64::NEG_INFINITY; r.len()];
        for (i, p) in pts.iter().enumerate() {
            if mask & (1 << i) != 0 {
                for k in 0..r.len() {
                    corner[k] = corner[k].max(p[k]);
                }
            }
        }
        let vol: f64 = corner
            .iter()
            .zip(r)
            .map(|(c, rk)| (rk - c).max(0.0))
            .product();
        if mask.count_ones() % 2 == 1 {
            total += vol;
        } else {
            total -= vol;
        }
    }
    total
}

fn point_set(m: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(0.0f64..1.0, m), 1..8)
}

proptest! {
    #[test]
    fn hypervolume_matches_inclusion_exclusion_2d(pts in point_set(2)) {
        let hv = hypervolume(&pts, &[1.0, 1.0]).unwrap();
        let ie = hv_inclusion_exclusion(&pts, &[1.0, 1.0]);
        prop_assert!((hv - ie).abs() < 1e-12, "{hv} vs {ie}");
    }

    #[test]
    fn hypervolume_matches_inclusion_exclusion_3d(pts in point_set(3)) {
        let hv = hypervolume(&pts, &[1.0; 3]).unwrap();
        let ie = hv_inclusion_exclusion(&pts, &[1.0; 3]);
        prop_assert!((hv - ie).abs() < 1e-12, "{hv} vs {ie}");
    }

    #[test]
    fn hypervolume_matches_inclusion_exclusion_4d(pts in point_set(4)) {
        let hv = hypervolume(&pts, &[1.0; 4]).unwrap();
        let ie = hv_inclusion_exclusion(&pts, &[1.0; 4]);
        prop_assert!((hv - ie).abs() < 1e-12, "{hv} vs {ie}");
    }

    #[test]
    fn hypervolume_is_monotone(pts in point_set(3), extra in prop::collection::vec(0.0f64..1.0, 3)) {
        let before = hypervolume(&pts, &[1.0; 3]).unwrap();
        let mut more = pts.clone();
        more.push(extra);
        prop_assert!(hypervolume(&more, &[1.0; 3]).unwrap() >= before - 1e-15);
    }

    #[test]
    fn sorting_matches_brute_force(pts in prop::collection::vec(prop::collection::vec(0u8..5, 2..4), 1..30)) {
        // Small integer grids make ties and duplicates common.
        let m = pts[0].len();
        let pts: Vec<Vec<f64>> = pts.into_iter().filter(|p| p.len() == m)
            .map(|p| p.into_iter().map(f64::from).collect()).collect();
        let fronts = non_dominated_sort(&pts);
        let mut seen = vec![false; pts.len()];
        let mut rank = vec![0usize; pts.len()];
        for (r, f) in fronts.iter().enumerate() {
            for &i in f {
                prop_assert!(!seen[i]);
                seen[i] = true;
                rank[i] = r;
            }
        }
        prop_assert!(seen.iter().all(|&s| s));
        // Brute force: rank 0 = dominated by nobody; rank r+1 = dominated by
        // someone of rank r and by nobody of rank >= r+1.
        for i in 0..pts.len() {
            let dominators: Vec<usize> = (0..pts.len()).filter(|&j| dominates(&pts[j], &pts[i])).collect();
            if rank[i] == 0 {
                prop_assert!(dominators.is_empty());
            } else {
                prop_assert!(dominators.iter().any(|&j| rank[j] == rank[i] - 1));
                prop_assert!(dominators.iter().all(|&j| rank[j] < rank[i]));
            }
        }
        let nd = non_dominated_indices(&pts);
        prop_assert!(nd.iter().all(|&i| rank[i] == 0));
    }

    #[test]
    fn archive_stays_mutually_non_dominated(pts in prop::collection::vec(prop::collection::vec(0.0f64..1.0, 2), 1..60)) {
        let mut a = ParetoArchive::new(10);
        for (i, f) in pts.iter().enumerate() {
            a.insert(&Point { x: vec![i as f64], objectives: Some(f.clone()), constraints: vec![], violation: 0.0, failure: None });
        }
        prop_assert!(a.len() <= 10 && !a.is_empty());
        let objs = a.objectives();
        for p in &objs { for q in &objs { prop_assert!(!dominates(p, q)); } }
        // Crowding never evicts an extreme: the best point at minimal f1 stays.
        let min_f1 = pts.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        let best_at_min: Vec<&Vec<f64>> = pts.iter().filter(|p| p[0] == min_f1).collect();
        let min_f2_there = best_at_min.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        prop_assert!(objs.iter().any(|o| o[0] == min_f1 && o[1] == min_f2_there));
    }
}

#[test]
fn sorting_hand_made() {
    let pts = vec![
        vec![1.0, 5.0], // 0: front 0
        vec![2.0, 2.0], // 1: front 0
        vec![3.0, 3.0], // 2: dominated by 1
        vec![5.0, 1.0], // 3: front 0
        vec![4.0, 4.0], // 4: dominated by 1, 2
        vec![2.0, 2.0], // 5: duplicate of 1, same front
    ];
    assert_eq!(
        non_dominated_sort(&pts),
        vec![vec![0, 1, 3, 5], vec![2], vec![4]]
    );
}

#[test]
fn crowding_hand_made() {
    let pts = [[0.0, 4.0], [1.0, 3.0], [3.0, 1.0], [4.0, 0.0]];
    let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
    let cd = crowding_distance(&refs);
    assert!(cd[0].is_infinite() && cd[3].is_infinite());
    // Point 1: neighbours 0 and 2 -> (3 - 0)/4 + (4 - 1)/4 = 1.5; point 2 the same.
    assert_relative_eq!(cd[1], 1.5);
    assert_relative_eq!(cd[2], 1.5);
}

#[test]
fn igd_and_spread() {
    let front = Zdt1::true_front(101);
    assert_eq!(igd(&front, &front).unwrap(), 0.0);
    // A copy shifted by d in f2 is at distance <= d from each reference point,
    // and exactly d from the interior ones where the curve is steep enough.
    let d = 0.01;
    let shifted: Vec<Vec<f64>> = front.iter().map(|p| vec![p[0], p[1] + d]).collect();
    let v = igd(&shifted, &front).unwrap();
    assert!(v > 0.5 * d && v <= d + 1e-12, "{v}");
    // An evenly spaced line has zero spread; extremes enter the numerator.
    let line: Vec<Vec<f64>> = (0..11).map(|i| vec![i as f64, 10.0 - i as f64]).collect();
    assert_relative_eq!(spread(&line, None).unwrap(), 0.0, epsilon = 1e-12);
    let sp = spread(&line[1..10], Some([&[0.0, 10.0], &[10.0, 0.0]])).unwrap();
    // d_f = d_l = sqrt(2), gaps all sqrt(2): (2 sqrt2) / (2 sqrt2 + 8 sqrt2) = 0.2.
    assert_relative_eq!(sp, 0.2, epsilon = 1e-12);
    assert!(matches!(igd(&[], &front), Err(MooError::EmptySet(_))));
}

fn any_point() -> impl Strategy<Value = Point> {
    (0u8..3, prop::collection::vec(0u8..4, 2), 0u8..3).prop_map(|(kind, f, v)| {
        let objectives = Some(f.into_iter().map(f64::from).collect());
        match kind {
            0 => Point {
                x: vec![],
                objectives,
                constraints: vec![0.0],
                violation: 0.0,
                failure: None,
            },
            1 => Point {
                x: vec![],
                objectives: None,
                constraints: vec![1.0 + f64::from(v)],
                violation: 1.0 + f64::from(v),
                failure: None,
            },
            _ => Point {
                x: vec![],
                objectives: None,
                constraints: vec![],
                violation: f64::INFINITY,
                failure: Some("failed".into()),
            },
        }
    })
}

proptest! {
    #[test]
    fn constrained_domination_is_a_strict_partial_order(a in any_point(), b in any_point(), c in any_point()) {
        use moo_search::dominance::constrained_dominates as d;
        prop_assert!(!d(&a, &a));
        prop_assert!(!(d(&a, &b) && d(&b, &a)));
        if d(&a, &b) && d(&b, &c) {
            prop_assert!(d(&a, &c));
        }
        // Feasible beats infeasible beats failed.
        if a.is_feasible() && !b.is_feasible() {
            prop_assert!(d(&a, &b));
        }
        if !a.is_failed() && b.is_failed() {
            prop_assert!(d(&a, &b));
        }
    }
}
