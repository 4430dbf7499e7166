//! Steady flat plate: Γ = π sin α, C_L = 2π sin α (Kutta–Joukowski) and the
//! centre of pressure at c/4, exactly, for any panel count.

use proptest::prelude::*;
use std::f64::consts::PI;
use uvlm2d::{UvlmError, steady_flat_plate};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn lumped_vortex_plate_is_exact_for_any_n(n in 1usize..60, alpha in -0.5f64..0.5) {
        prop_assume!(alpha.abs() > 1e-3);
        let s = steady_flat_plate(n, alpha).unwrap();
        let tol = 1e-12;
        prop_assert!((s.c_l - 2.0 * PI * alpha.sin()).abs() < tol);
        prop_assert!((s.c_n - 2.0 * PI * alpha.sin() * alpha.cos()).abs() < tol);
        prop_assert!((s.x_cp - 0.25).abs() < 1e-12, "x_cp = {}", s.x_cp);
    }
}

#[test]
fn zero_panels_is_a_typed_error() {
    assert_eq!(
        steady_flat_plate(0, 0.1).unwrap_err(),
        UvlmError::ZeroPanels
    );
    assert!(steady_flat_plate(4, f64::NAN).is_err());
}
