//! Plain kinematic criteria: Grashof with offset, link ratios, polygon box.

use linkage_fem::{
    Mechanism, SimOptions, grashof_margin, link_ratios, point_in_polygon, polygon_violation,
    qrr_crank_rocker, qrr_crank_slider, rectangle, simulate,
};
use proptest::prelude::*;

#[test]
fn grashof_margin_matches_textbook_rule() {
    // s + l ≤ p + q with the crank the shortest link.
    assert!((grashof_margin(1.0, 3.2, 2.5, 3.0, 0.0) - (8.7 - 1.0 - 6.4)).abs() < 1e-15);
    assert!(grashof_margin(1.0, 2.0, 1.5, 3.2, 0.0) < 0.0); // 1 + 3.2 > 2 + 1.5
    // The offset tightens the criterion (enforces it strictly).
    let m0 = grashof_margin(1.0, 3.0, 1.5, 3.4, 0.0);
    assert!(m0 > 0.0 && grashof_margin(1.0, 3.0, 1.5, 3.4, 0.4) < 0.0);
}

#[test]
fn closed_form_qrr_limits() {
    // Symmetric in-line cases have no quick return.
    assert!((qrr_crank_slider(1.0, 3.0, 0.0).unwrap() - 1.0).abs() < 1e-15);
    assert!(qrr_crank_slider(1.0, 0.5, 0.0).is_none());
    assert!(qrr_crank_slider(1.0, 3.0, 2.5).is_none());
    assert!(qrr_crank_rocker(1.0, 2.0, 1.5, 3.2).is_none());
    // Offset slider-crank, by hand: θ1 = acos(0.5/4), θ2 = acos(0.5/2) + π.
    let (t1, t2) = (
        (0.5f64 / 4.0).acos(),
        (0.5f64 / 2.0).acos() + std::f64::consts::PI,
    );
    let q = (t2 - t1) / (std::f64::consts::TAU - (t2 - t1));
    assert!((qrr_crank_slider(1.0, 3.0, 0.5).unwrap() - q).abs() < 1e-15);
}

fn four_bar() -> Mechanism {
    Mechanism::builder()
        .node(1, 0.0, 0.0)
        .node(2, 1.0, 0.0)
        .node(3, 1.0, 3.0)
        .node(4, 3.0, 0.0)
        .ground(1)
        .ground(4)
        .crank(1, 2)
        .binary(2, 3)
        .binary(4, 3)
        .output(4, 3)
        .build()
        .unwrap()
}

#[test]
fn link_ratios_include_ground_links() {
    let r = link_ratios(&four_bar()).unwrap();
    assert_eq!(r.crank, 1.0);
    assert_eq!(r.min, (1.0, 1, 2));
    let l43 = 13f64.sqrt();
    assert!((r.max.0 - l43).abs() < 1e-15 && (r.max.1, r.max.2) == (4, 3));
    assert!(r.satisfies(3.7) && !r.satisfies(3.5));
}

#[test]
fn box_containment_over_a_cycle() {
    let c = simulate(&four_bar(), &SimOptions::default()).unwrap();
    // Bounding box of the simulated positions, by hand.
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &c.positions {
        for i in 0..2 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    assert_eq!(c.box_violation(&rectangle(lo[0], lo[1], hi[0], hi[1])), 0.0);
    let v = c.box_violation(&rectangle(lo[0], lo[1], hi[0], hi[1] - 0.25));
    assert!((v - 0.25).abs() < 1e-12, "{v}");
}

proptest! {
    #[test]
    fn polygon_test_agrees_with_rectangle(x in -3.0f64..3.0, y in -3.0f64..3.0) {
        let r = rectangle(-1.0, -2.0, 2.0, 1.5);
        let inside = (-1.0..=2.0).contains(&x) && (-2.0..=1.5).contains(&y);
        prop_assert_eq!(point_in_polygon(&r, [x, y]), inside);
        // Outside distance equals the distance to the clamped point.
        let d = (x - x.clamp(-1.0, 2.0)).hypot(y - y.clamp(-2.0, 1.5));
        prop_assert!((polygon_violation(&r, &[[x, y]]) - d).abs() < 1e-12);
    }

    #[test]
    fn concave_polygon_notch_is_outside(x in 0.0f64..4.0, y in 0.0f64..4.0) {
        // An L-shape: the square [0,4]² minus the quadrant [2,4]×[2,4].
        let l = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [2.0, 2.0], [2.0, 4.0], [0.0, 4.0]];
        let inside = !(x > 2.0 && y > 2.0);
        prop_assert_eq!(point_in_polygon(&l, [x, y]), inside);
    }
}
