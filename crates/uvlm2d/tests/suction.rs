//! Leading-edge suction (Polhamus analogy input) against the exact flat-plate
//! suction. A flat plate with attached flow and the Kutta condition carries a
//! leading-edge suction force C_S = 2π sin²α in steady flow (it turns the
//! normal force into a force perpendicular to the stream). The solver's
//! C_LES = 2 q̃_y Γ̃_1 applies Kutta–Joukowski to the lumped leading-edge
//! panel vortex only, so it captures most but not all of the singular suction;
//! this test pins how much, and that the estimate neither depends on N nor
//! departs from the sin²α law.

use std::f64::consts::PI;
use uvlm2d::{ImpulsiveStart, SolverConfig, WakeLimit, WakeModel, solve};

/// C_LES after an impulsive start has (nearly) reached the steady state.
fn late_suction(n: usize, alpha: f64) -> f64 {
    let cfg = SolverConfig::default()
        .with_panels(n)
        .with_time_divisor(1)
        .with_wake_model(WakeModel::Frozen)
        .with_wake_limit(WakeLimit::Unlimited)
        .with_les_factor(0.0)
        .with_duration(300.0);
    let sol = solve(&ImpulsiveStart::new(alpha), &cfg).unwrap();
    *sol.history.c_les.last().unwrap()
}

#[test]
fn lumped_suction_is_a_fixed_fraction_of_the_exact_suction() {
    let mut ratios = Vec::new();
    for n in [10usize, 20, 40] {
        for deg in [2.0f64, 5.0, 10.0] {
            let a = deg.to_radians();
            let exact = 2.0 * PI * a.sin().powi(2);
            let r = late_suction(n, a) / exact;
            println!("N = {n:2}, α = {deg:4.1}°: C_LES / 2π sin²α = {r:.4}");
            ratios.push(r);
        }
    }
    // Measured 0.882–0.890 (N = 10…80, 2°–10°); the 300-chord start still
    // lacks ≈ 1 % of its final circulation (Wagner), which enters squared.
    for r in &ratios {
        assert!((0.85..0.92).contains(r), "ratio {r}");
    }
    let (lo, hi) = ratios
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &r| (l.min(r), h.max(r)));
    assert!(hi - lo < 0.015, "spread over N and α: {lo}..{hi}");
}

#[test]
fn suction_points_to_the_leading_edge_for_either_sign_of_alpha() {
    // C_LES is a chordwise force towards the LE (positive) whatever the
    // sign of the angle: it scales with sin²α.
    let p = late_suction(20, 0.1);
    let m = late_suction(20, -0.1);
    assert!(p > 0.0 && m > 0.0);
    assert!((p - m).abs() < 1e-9 * p);
}
