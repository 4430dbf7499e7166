//! Closed-form checks of the power, torque and mass-property formulas.

mod common;

use std::f64::consts::PI;

use common::{harmonic, rel};
use wing_power::{
    CycleSamples, Flapping, WingModel, WingStructure, derivative, periodic_derivative,
};

fn paper_flapping() -> Flapping {
    Flapping::from_degrees(125.0, 15.0).unwrap()
}

/// `ρ Ω_ref³ R³ S` of the paper's wing, typed from the paper's constants.
fn power_scale(flapping: Flapping) -> f64 {
    let (rho, r, ra): (f64, f64, f64) = (1.225, 0.22, 3.7425);
    let w = 2.0 * flapping.amplitude * flapping.frequency;
    rho * w.powi(3) * r.powi(3) * (r * r / ra)
}

const R3_HAT_CUBED: f64 = 0.3415;

#[test]
fn wing_mass_properties_match_hand_computation() {
    let wing = WingModel::paper();
    // l_c = 6 R + (2/5) R / r_a; rods of 0.4 mm radius at 1600 kg/m³.
    let (r, ra): (f64, f64) = (0.22, 3.7425);
    let area = r * r / ra;
    let rod_length = 6.0 * r + 0.4 * r / ra;
    let m_c = rod_length * PI * 0.4e-3_f64.powi(2) * 1600.0;
    let membrane = 1390.0 * area * 10e-6;
    let mass = m_c + membrane;
    assert!(rel(wing.wing_mass(), mass) < 1e-12);
    assert!((mass - 1.260e-3).abs() < 1e-5, "mass {mass}");
    let inertia = mass * 0.472 * r * r;
    assert!(rel(wing.moment_of_inertia(), inertia) < 1e-12);
    let rho_w = mass / (area * 10e-6);
    assert!((rho_w - 9745.0).abs() < 5.0, "wing density {rho_w}");
    let g = wing.geometry();
    let s = WingStructure::paper();
    assert!(rel(s.wing_density(g), rho_w) < 1e-12);
}

#[test]
fn reference_scales_match_reference_notes() {
    let wing = WingModel::paper();
    let scales = wing.reference_scales(paper_flapping()).unwrap();
    // REFERENCE §1: T̃ ≈ 11.2 and Re ≈ 3.7e4 at φ0 = 125°, f = 15 Hz.
    assert!((scales.nondimensional_period - 11.2).abs() < 0.05);
    assert!((scales.reynolds_number - 3.7e4).abs() < 0.05e4);
    // T̃ = 1 / (f T_ref) exactly.
    assert!(rel(scales.nondimensional_period, 1.0 / (15.0 * scales.time)) < 1e-12);
}

fn evaluate(
    wing: &WingModel,
    flapping: Flapping,
    n: usize,
    accel_on: bool,
    ch: impl Fn(f64) -> f64,
) -> wing_power::CycleSummary {
    let period = wing.geometry().nondimensional_period(flapping.amplitude);
    let h = harmonic(period, n, 0.0);
    let accel = if accel_on {
        h.accel.clone()
    } else {
        vec![0.0; n]
    };
    let cl = vec![1.0; n];
    let chv: Vec<f64> = h.sweep.iter().map(|&w| ch(w)).collect();
    let cycle = CycleSamples::new(&h.t, &h.sweep, &accel, &cl, &chv).unwrap();
    wing.evaluate(&cycle, flapping).unwrap()
}

#[test]
fn constant_horizontal_coefficient_on_a_sinusoid() {
    // Ω̃ = (π/2) sin θ, C_H = -k: P = A (k/2) r̂3³ Ω̃, so the plain mean is 0
    // and the positive-part mean is A (k/2) r̂3³ (π/2) / π = A k r̂3³ / 4.
    let wing = WingModel::paper();
    let fl = paper_flapping();
    let k = 1.3;
    let s = evaluate(&wing, fl, 700, false, |_| -k);
    let a = power_scale(fl);
    let positive = a * k * R3_HAT_CUBED / 4.0;
    assert!(s.mean_power.abs() < 1e-12 * positive);
    let err = rel(s.mean_positive_power, positive);
    println!("positive-part mean: relative error {err:.2e}");
    assert!(err < 1e-4, "positive-part mean off by {err}");
    // Peak: A (k/2) r̂3³ π/2 at θ = π/2 (a sample at n = 700).
    assert!(rel(s.peak_power, a * k / 2.0 * R3_HAT_CUBED * PI / 2.0) < 1e-12);
}

#[test]
fn drag_opposing_the_motion_gives_analytic_mean_power() {
    let wing = WingModel::paper();
    let fl = paper_flapping();
    let a = power_scale(fl);
    let cd = 2.3;
    // C_H = -C_D sign(Ω̃): mean P = A (C_D/2) r̂3³ mean|Ω̃| = A (C_D/2) r̂3³.
    let s = evaluate(&wing, fl, 700, false, |w| -cd * w.signum());
    let err = rel(s.mean_power, a * cd / 2.0 * R3_HAT_CUBED);
    println!("sign-drag mean power: relative error {err:.2e}");
    assert!(err < 1e-4, "sign-drag mean power off by {err}");
    assert!((s.mean_drag_coefficient - cd).abs() < 1e-2 * cd);
    // C_H = -C_D Ω̃|Ω̃| (quasi-steady drag): mean|Ω̃|³ = (π/2)³ 4/(3π) = π²/6.
    let s = evaluate(&wing, fl, 700, false, |w| -cd * w * w.abs());
    let err = rel(s.mean_power, a * cd / 2.0 * R3_HAT_CUBED * PI * PI / 6.0);
    println!("quadratic-drag mean power: relative error {err:.2e}");
    assert!(err < 1e-4, "quadratic-drag mean power off by {err}");
    assert!(rel(s.mean_aerodynamic_power, s.mean_power) < 1e-12);
}

#[test]
fn inertial_power_of_a_harmonic_sweep() {
    // φ = -(φ0/2) cos(2π f t): P = I Ω̇ Ω = I π³ φ0² f³ sin(4π f t),
    // peak I π³ φ0² f³, τ0 = I π² φ0² f² / 2, cycle mean 0.
    let wing = WingModel::paper();
    let fl = paper_flapping();
    let s = evaluate(&wing, fl, 800, true, |_| 0.0);
    let i = wing.moment_of_inertia();
    let (phi0, f) = (fl.amplitude, fl.frequency);
    let peak = i * PI.powi(3) * phi0 * phi0 * f.powi(3);
    assert!(
        rel(s.peak_power, peak) < 1e-12,
        "peak {} vs {peak}",
        s.peak_power
    );
    assert!(rel(s.peak_input_torque, i * PI * PI * phi0 * phi0 * f * f / 2.0) < 1e-12);
    assert!(s.mean_power.abs() < 1e-12 * peak);
    assert!(s.mean_inertial_power.abs() < 1e-12 * peak);
}

#[test]
fn power_history_matches_the_nondimensional_power_equation() {
    // The model works with dimensional torques; Eq. power is the oracle.
    let wing = WingModel::paper();
    let fl = Flapping::from_degrees(131.0, 12.5).unwrap();
    let period = wing.geometry().nondimensional_period(fl.amplitude);
    let n = 333;
    let h = harmonic(period, n, 0.3);
    let cl: Vec<f64> = h.sweep.iter().map(|w| 1.7 * w * w).collect();
    let ch: Vec<f64> = h
        .sweep
        .iter()
        .zip(&h.accel)
        .map(|(w, a)| -1.9 * w * w.abs() + 0.2 * a)
        .collect();
    let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap();
    let (summary, hist) = wing.evaluate_history(&cycle, fl).unwrap();

    let (rho, r, ra, t_w): (f64, f64, f64, f64) = (1.225, 0.22, 3.7425, 10e-6);
    let chord = r / ra;
    let area = r * r / ra;
    let rho_w = wing.wing_mass() / (area * t_w);
    let k_inertial = rho_w / rho * (t_w / chord) * 0.472_f64.powf(1.5);
    assert!(rel(wing.inertia_parameter(), k_inertial) < 1e-12);
    let a = power_scale(fl);
    let w_ref = 2.0 * fl.amplitude * fl.frequency;
    let mut mean = 0.0;
    for i in 0..n {
        let p = a * (k_inertial * h.accel[i] - ch[i] / 2.0 * R3_HAT_CUBED) * h.sweep[i];
        assert!((hist.power[i] - p).abs() < 1e-12 * a, "sample {i}");
        let lift = cl[i] * rho / 2.0 * w_ref * w_ref * 0.472 * r * r * area;
        assert!((hist.lift[i] - lift).abs() < 1e-12 * lift.abs().max(1e-3));
        let tau_in = p / (2.0 * PI * fl.frequency);
        assert!((hist.input_torque[i] - tau_in).abs() < 1e-12 * a);
        // Equation of motion: τ_aero + τ_mech = τ_inertial.
        let balance =
            hist.aerodynamic_torque[i] + hist.mechanism_torque[i] - hist.inertial_torque[i];
        assert!(balance.abs() < 1e-14);
        mean += p / n as f64;
    }
    assert!((summary.mean_power - mean).abs() < 1e-12 * a);
    // Dimensional time: t = t̃ T_ref, so the cycle lasts 1/f.
    assert!(
        rel(
            hist.time[n - 1] + summary.scales.time * cycle.step(),
            1.0 / fl.frequency
        ) < 1e-12
    );
}

#[test]
fn closed_sampling_gives_the_same_means_as_half_open() {
    let wing = WingModel::paper();
    let fl = paper_flapping();
    let period = wing.geometry().nondimensional_period(fl.amplitude);
    let n = 500;
    // Re-time the n+1 samples so the last one lands on T̃ (closed cycle).
    let t: Vec<f64> = (0..=n).map(|i| i as f64 * period / n as f64).collect();
    let w = std::f64::consts::TAU / period;
    let sweep: Vec<f64> = t.iter().map(|&t| PI / 2.0 * (w * t).sin()).collect();
    let accel: Vec<f64> = t.iter().map(|&t| PI / 2.0 * w * (w * t).cos()).collect();
    let cl: Vec<f64> = t.iter().map(|&t| 1.5 + (w * t).cos()).collect();
    let ch: Vec<f64> = sweep.iter().map(|&s| -2.0 * s * s.abs()).collect();
    let closed = CycleSamples::new(&t, &sweep, &accel, &cl, &ch).unwrap();
    let open = CycleSamples::new(&t[..n], &sweep[..n], &accel[..n], &cl[..n], &ch[..n]).unwrap();
    let a = wing.evaluate(&closed, fl).unwrap();
    let b = wing.evaluate(&open, fl).unwrap();
    assert_eq!(a.samples_used, n);
    assert_eq!(b.samples_used, n);
    assert!(rel(a.mean_power, b.mean_power) < 1e-14);
    assert!(rel(a.mean_lift, b.mean_lift) < 1e-14);
    assert!((a.mean_lift_coefficient - 1.5).abs() < 1e-12);
}

#[test]
fn derivatives_are_exact_where_they_should_be() {
    // Three-point formulas are exact for quadratics on any grid.
    let t = [0.0, 0.3, 0.35, 1.0, 1.8, 2.0];
    let v: Vec<f64> = t.iter().map(|&x| 2.0 - 3.0 * x + 0.7 * x * x).collect();
    let mut d = vec![0.0; t.len()];
    derivative(&t, &v, &mut d).unwrap();
    for (x, dv) in t.iter().zip(&d) {
        assert!((dv - (-3.0 + 1.4 * x)).abs() < 1e-12);
    }
    // Periodic central difference of sin: error (h²/6) cos; telescoping sum.
    let n = 64;
    let step = std::f64::consts::TAU / n as f64;
    let v: Vec<f64> = (0..n).map(|i| (i as f64 * step).sin()).collect();
    let mut d = vec![0.0; n];
    periodic_derivative(&v, step, &mut d).unwrap();
    for (i, dv) in d.iter().enumerate() {
        let exact = (i as f64 * step).cos();
        assert!((dv - exact * step.sin() / step).abs() < 1e-12);
    }
}
