//! Resolution convergence (paper S1) on the standard hover case. The full
//! N × N_t grid is too slow for CI; it is in the `validation` example and
//! docs/validation.md. Here the paper's chosen resolution
//! (N = 20, N_t = 2) is checked against twice the panels.

use uvlm2d::{FruitFlyPitch, Hover, PitchRotation, SinusoidalSweep, SolverConfig, solve};

#[test]
fn paper_resolution_mean_lift_is_within_0_03_of_the_refined_one() {
    let kin = Hover::new(
        SinusoidalSweep::standard(),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    let coarse = solve(&kin, &SolverConfig::default()).unwrap().means();
    let fine = solve(&kin, &SolverConfig::default().with_panels(40))
        .unwrap()
        .means();
    eprintln!("C_L (20,2) = {:.4}, (40,2) = {:.4}", coarse.c_l, fine.c_l);
    assert!((coarse.c_l - fine.c_l).abs() < 0.03);
    assert!((coarse.c_d - fine.c_d).abs() < 0.05);
}
