//! Impulsive start against the exact Wagner function, and the dΓ/dt
//! (added-mass) term against the impulse theorem.

mod common;

use std::f64::consts::PI;
use uvlm2d::{ImpulsiveStart, SolverConfig, TeVortexPlacement, WakeModel, solve};

fn wagner_run(n: usize, nt: usize, model: WakeModel) -> uvlm2d::Solution {
    let alpha = 1f64.to_radians();
    let cfg = SolverConfig::default()
        .with_panels(n)
        .with_time_divisor(nt)
        .with_duration(10.0)
        .with_les_factor(0.0)
        .with_wake_model(model);
    solve(&ImpulsiveStart::new(alpha), &cfg).unwrap()
}

/// Lift ratio C_F / C_F,steady at s semichords (nearest step).
fn ratio_at(sol: &uvlm2d::Solution, s: f64) -> f64 {
    let alpha = 1f64.to_radians();
    let steady = 2.0 * PI * alpha.sin() * alpha.cos();
    let h = &sol.history;
    let k =
        h.t.iter()
            .enumerate()
            .min_by(|a, b| (2.0 * a.1 - s).abs().total_cmp(&(2.0 * b.1 - s).abs()))
            .unwrap()
            .0;
    h.c_f[k] / steady
}

#[test]
fn circulatory_lift_follows_wagner_within_one_percent() {
    // N_t = 1: the TE vortex's d/4 offset is then also a quarter of the
    // distance travelled per step (the lumped-vortex rule for the wake).
    let sol = wagner_run(20, 1, WakeModel::Free);
    for (s, phi) in common::WAGNER
        .iter()
        .copied()
        .filter(|(s, _)| (2.0..=20.0).contains(s))
    {
        let r = ratio_at(&sol, s);
        let err = (r - phi).abs() / phi;
        assert!(
            err < 0.01,
            "s = {s}: UVLM {r:.4} vs Wagner {phi:.4} ({:.2} %)",
            100.0 * err
        );
    }
}

#[test]
fn wagner_with_finer_time_steps_and_quarter_step_vortex() {
    let alpha = 1f64.to_radians();
    let cfg = SolverConfig::default()
        .with_time_divisor(2)
        .with_duration(10.0)
        .with_les_factor(0.0)
        .with_wake_model(WakeModel::Frozen)
        .with_te_vortex(TeVortexPlacement::QuarterStep);
    let sol = solve(&ImpulsiveStart::new(alpha), &cfg).unwrap();
    for (s, phi) in common::WAGNER
        .iter()
        .copied()
        .filter(|(s, _)| (2.0..=20.0).contains(s))
    {
        let r = ratio_at(&sol, s);
        assert!((r - phi).abs() / phi < 0.02, "s = {s}: {r:.4} vs {phi:.4}");
    }
}

#[test]
fn frozen_and_free_wake_agree_at_small_angle() {
    // At α = 1° the wake barely deforms: linear theory's planar wake.
    let free = wagner_run(10, 1, WakeModel::Free);
    let frozen = wagner_run(10, 1, WakeModel::Frozen);
    for (a, b) in free.history.c_f.iter().zip(&frozen.history.c_f) {
        assert!((a - b).abs() < 2e-3 * b.abs().max(1e-3));
    }
}

#[test]
fn added_mass_impulse_of_the_start_matches_the_impulse_theorem() {
    // Impulse theorem (fluid at rest at infinity): F = −ρ d/dt Σ Γ_i (Z_i, −X_i).
    // Over the first step the impulse grows from 0 to P_1, so the normal
    // impulse of the dΓ/dt pressure term must equal −2 P_1·n̂ (nondim.). A
    // sign error or a TE-to-LE summation in that term breaks this.
    for n in [1usize, 4, 20] {
        for alpha_deg in [-20.0f64, 5.0, 30.0] {
            let alpha = alpha_deg.to_radians();
            let cfg = SolverConfig::default()
                .with_panels(n)
                .with_duration(0.2)
                .with_les_factor(0.0);
            let sol = solve(&ImpulsiveStart::new(alpha), &cfg).unwrap();
            let h = &sol.history;
            let (nx, nz) = (-alpha.sin(), alpha.cos());
            let expected = -2.0 * (h.impulse_x[0] * nx + h.impulse_z[0] * nz);
            let got = h.c_f_unsteady[0] * sol.dt;
            assert!(
                (got - expected).abs() < 1e-12 * expected.abs().max(1.0),
                "N={n} α={alpha_deg}: {got} vs {expected}"
            );
            // The added-mass impulse pushes the plate against its normal
            // acceleration: same sign as sin α for a plate starting in +X.
            assert!(got * alpha.sin() > 0.0);
        }
    }
}

#[test]
fn force_history_obeys_the_impulse_theorem_after_the_start() {
    // The Bernoulli normal force and −2 dP/dt·n̂ are two independent routes
    // to the same force; on a free-wake impulsive start at 10° they must
    // agree once the start-up step is over.
    let alpha = 10f64.to_radians();
    let cfg = SolverConfig::default()
        .with_panels(20)
        .with_time_divisor(1)
        .with_duration(4.0)
        .with_les_factor(0.0);
    let sol = solve(&ImpulsiveStart::new(alpha), &cfg).unwrap();
    let h = &sol.history;
    let (nx, nz) = (-alpha.sin(), alpha.cos());
    let mut worst: f64 = 0.0;
    for k in 20..h.len() {
        let dpx = (h.impulse_x[k] - h.impulse_x[k - 1]) / sol.dt;
        let dpz = (h.impulse_z[k] - h.impulse_z[k - 1]) / sol.dt;
        let f_impulse = -2.0 * (dpx * nx + dpz * nz);
        worst = worst.max((f_impulse - h.c_f[k]).abs() / h.c_f[k].abs());
    }
    assert!(worst < 0.02, "worst relative mismatch {worst}");
}
