//! Small-amplitude harmonic plunge and pitch against Theodorsen's theory:
//! lift amplitude within 3 % and phase within 3° after transients.

mod common;

use common::{C, harmonic, theodorsen_lift};
use uvlm2d::TeVortexPlacement::{self, QuarterPanel};
use uvlm2d::{HarmonicPlungePitch, Kinematics, SolverConfig, WakeLimit, WakeModel, solve};

/// Runs `cycles` periods and returns (UVLM, Theodorsen) complex lift
/// amplitudes from the last period.
fn compare(k: f64, plunge: f64, pitch: f64, phase: f64, model: WakeModel, cycles: f64) -> (C, C) {
    compare_with(k, plunge, pitch, phase, model, cycles, 20, 1, QuarterPanel)
}

#[allow(clippy::too_many_arguments)]
fn compare_with(
    k: f64,
    plunge: f64,
    pitch: f64,
    phase: f64,
    model: WakeModel,
    cycles: f64,
    n: usize,
    nt: usize,
    te: TeVortexPlacement,
) -> (C, C) {
    let kin = HarmonicPlungePitch::with_reduced_frequency(k)
        .plunge(plunge)
        .pitch(pitch, phase);
    let cfg = SolverConfig::default()
        .with_panels(n)
        .with_time_divisor(nt)
        .with_te_vortex(te)
        .with_cycles(cycles)
        .with_les_factor(0.0)
        .with_wake_model(model)
        .with_wake_limit(WakeLimit::Unlimited);
    let sol = solve(&kin, &cfg).unwrap();
    let last = sol.last_cycle();
    let omega = 2.0 * k;
    let uvlm = harmonic(last.t, last.c_l, omega);
    // Default pivot: quarter chord from the LE, i.e. x_a = 0.25 ahead of mid-chord.
    let x_a = 0.5 - cfg.pivot;
    let exact = theodorsen_lift(k, plunge, C(pitch * phase.cos(), pitch * phase.sin()), x_a);
    assert!(kin.period().is_some());
    (uvlm, exact)
}

fn check(label: &str, (uvlm, exact): (C, C)) {
    let amp_err = (uvlm.abs() - exact.abs()).abs() / exact.abs();
    let mut dphi = (uvlm.arg() - exact.arg()).to_degrees();
    if dphi > 180.0 {
        dphi -= 360.0;
    }
    if dphi < -180.0 {
        dphi += 360.0;
    }
    eprintln!(
        "{label}: |C_L| {:.5} vs {:.5} ({:+.2} %), phase {:+.2}°",
        uvlm.abs(),
        exact.abs(),
        100.0 * amp_err,
        dphi
    );
    assert!(
        amp_err < 0.03,
        "{label}: amplitude error {:.2} %",
        100.0 * amp_err
    );
    assert!(dphi.abs() < 3.0, "{label}: phase error {dphi:.2}°");
}

#[test]
fn plunge_low_k_frozen_wake() {
    check(
        "plunge k=0.1",
        compare(0.1, 0.02, 0.0, 0.0, WakeModel::Frozen, 4.0),
    );
    check(
        "plunge k=0.2",
        compare(0.2, 0.02, 0.0, 0.0, WakeModel::Frozen, 4.0),
    );
}

#[test]
fn plunge_high_k_free_wake() {
    // From k ≈ 0.5 the added-mass part is large and the lumped-vortex
    // discretization of it converges as O(1/N) (N = 20: +3.0 % at k = 0.5,
    // +5.5 % at k = 1; see docs/validation.md), so these
    // points use N = 40.
    check(
        "plunge k=0.5 (N=40)",
        compare_with(
            0.5,
            0.01,
            0.0,
            0.0,
            WakeModel::Free,
            5.0,
            40,
            1,
            QuarterPanel,
        ),
    );
    check(
        "plunge k=1.0 (N=40)",
        compare_with(
            1.0,
            0.01,
            0.0,
            0.0,
            WakeModel::Free,
            6.0,
            40,
            1,
            QuarterPanel,
        ),
    );
}

#[test]
fn pitch_about_quarter_chord() {
    let a = 1f64.to_radians();
    check(
        "pitch k=0.1",
        compare(0.1, 0.0, a, 0.0, WakeModel::Frozen, 4.0),
    );
    check(
        "pitch k=0.3",
        compare(0.3, 0.0, a, 0.0, WakeModel::Free, 5.0),
    );
    check(
        "pitch k=1.0 (N=40)",
        compare_with(1.0, 0.0, a, 0.0, WakeModel::Free, 6.0, 40, 1, QuarterPanel),
    );
}

#[test]
fn combined_plunge_and_pitch() {
    let a = 1f64.to_radians();
    check(
        "plunge+pitch k=0.5 (N=40)",
        compare_with(
            0.5,
            0.01,
            a,
            std::f64::consts::FRAC_PI_2,
            WakeModel::Free,
            5.0,
            40,
            1,
            QuarterPanel,
        ),
    );
}
