//! Property tests of the invariants.

mod common;

use std::f64::consts::{PI, TAU};

use proptest::prelude::*;
use wing_power::quasi_steady::{QuasiSteadyModel, SectionKinematics};
use wing_power::{CycleSamples, Flapping, WingModel, periodic_derivative, units};

/// A periodic sweep `Σ b_k sin(k θ + p_k)` on `n` half-open samples, with its
/// exact derivative, normalised so that the cycle mean of |Ω̃| is 1.
fn fourier_sweep(coeffs: &[(f64, f64)], period: f64, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let w = TAU / period;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * period / n as f64).collect();
    let eval = |t: f64| -> (f64, f64) {
        coeffs
            .iter()
            .enumerate()
            .fold((0.0, 0.0), |(s, d), (k, &(b, p))| {
                let m = (k + 1) as f64;
                (
                    s + b * (m * w * t + p).sin(),
                    d + b * m * w * (m * w * t + p).cos(),
                )
            })
    };
    let raw: Vec<(f64, f64)> = t.iter().map(|&t| eval(t)).collect();
    let mean_abs = raw.iter().map(|r| r.0.abs()).sum::<f64>() / n as f64;
    let sweep = raw.iter().map(|r| r.0 / mean_abs).collect();
    let accel = raw.iter().map(|r| r.1 / mean_abs).collect();
    (t, sweep, accel)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn inertial_power_of_any_periodic_sweep_averages_to_zero(
        coeffs in prop::collection::vec((0.1f64..1.0, 0.0f64..TAU), 1..6),
        phi0_deg in 90.0f64..170.0,
        f in 5.0f64..40.0,
    ) {
        let wing = WingModel::paper();
        let fl = Flapping::from_degrees(phi0_deg, f).unwrap();
        let period = wing.geometry().nondimensional_period(fl.amplitude);
        let n = 512;
        let (t, sweep, accel) = fourier_sweep(&coeffs, period, n);
        let zero = vec![0.0; n];
        let cycle = CycleSamples::new(&t, &sweep, &accel, &zero, &zero).unwrap();
        let s = wing.evaluate(&cycle, fl).unwrap();
        prop_assert!(s.mean_inertial_power.abs() <= 1e-10 * s.peak_power);
        // With the periodic central difference the discrete mean vanishes exactly.
        let mut fd = vec![0.0; n];
        periodic_derivative(&sweep, cycle.step(), &mut fd).unwrap();
        let cycle = CycleSamples::new(&t, &sweep, &fd, &zero, &zero).unwrap();
        let s = wing.evaluate(&cycle, fl).unwrap();
        prop_assert!(s.mean_inertial_power.abs() <= 1e-12 * s.peak_power);
    }

    #[test]
    fn scaling_laws_are_exact_for_any_frequency_pair(
        f1 in 2.0f64..50.0, f2 in 2.0f64..50.0, phi0_deg in 100.0f64..160.0, cl in 0.2f64..3.0,
    ) {
        let wing = WingModel::paper();
        let fl1 = Flapping::from_degrees(phi0_deg, f1).unwrap();
        let period = wing.geometry().nondimensional_period(fl1.amplitude);
        let h = common::harmonic(period, 256, 0.0);
        let clv = vec![cl; 256];
        let ch: Vec<f64> = h.sweep.iter().map(|w| -2.0 * w * w.abs()).collect();
        let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &clv, &ch).unwrap();
        let a = wing.evaluate(&cycle, fl1).unwrap();
        let b = wing.evaluate(&cycle, fl1.at_frequency(f2).unwrap()).unwrap();
        let p = a.at_frequency(f2).unwrap();
        prop_assert!(common::rel(p.mean_lift, b.mean_lift) < 1e-12);
        prop_assert!(common::rel(p.mean_power, b.mean_power) < 1e-12);
        prop_assert!(common::rel(p.peak_input_torque, b.peak_input_torque) < 1e-12);
    }

    #[test]
    fn means_do_not_depend_on_time_origin_or_cyclic_shift(
        shift in 0usize..400, origin in -50.0f64..50.0, cl0 in 0.5f64..2.5,
    ) {
        let wing = WingModel::paper();
        let fl = Flapping::from_degrees(125.0, 15.0).unwrap();
        let period = wing.geometry().nondimensional_period(fl.amplitude);
        let n = 400;
        let h = common::harmonic(period, n, 0.0);
        let cl: Vec<f64> = h.sweep.iter().map(|w| cl0 * w * w).collect();
        let ch: Vec<f64> = h.sweep.iter().zip(&h.accel).map(|(w, a)| -2.0 * w * w.abs() + 0.1 * a).collect();
        let base = wing
            .evaluate(&CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap(), fl)
            .unwrap();
        let rot = |v: &[f64]| { let mut v = v.to_vec(); v.rotate_left(shift); v };
        let t: Vec<f64> = h.t.iter().map(|t| t + origin).collect();
        let (sw, ac, l, c) = (rot(&h.sweep), rot(&h.accel), rot(&cl), rot(&ch));
        let moved = wing.evaluate(&CycleSamples::new(&t, &sw, &ac, &l, &c).unwrap(), fl).unwrap();
        prop_assert!(common::rel(moved.mean_power, base.mean_power) < 1e-12);
        prop_assert!(common::rel(moved.mean_lift, base.mean_lift) < 1e-12);
        prop_assert!(common::rel(moved.peak_input_torque, base.peak_input_torque) < 1e-14);
    }

    #[test]
    fn unit_conversions_round_trip(x in -1e6f64..1e6) {
        let tol = 1e-12 * x.abs().max(1e-300);
        prop_assert!((units::newtons_to_gram_force(units::gram_force_to_newtons(x)) - x).abs() <= tol);
        prop_assert!((units::newton_metres_to_kg_cm(units::kg_cm_to_newton_metres(x)) - x).abs() <= tol);
        prop_assert!((units::rad_per_second_to_hertz(units::hertz_to_rad_per_second(x)) - x).abs() <= tol);
        prop_assert!((units::hertz_to_rpm(units::rpm_to_hertz(x)) - x).abs() <= tol);
        prop_assert!((units::watts_to_milliwatts(units::milliwatts_to_watts(x)) - x).abs() <= tol);
    }

    #[test]
    fn quasi_steady_mirror_symmetry(
        u in -3.0f64..3.0, du in -5.0f64..5.0, alpha in 0.0f64..PI,
        rate in -2.0f64..2.0, acc in -4.0f64..4.0, x0 in 0.0f64..1.0,
    ) {
        let qs = QuasiSteadyModel::default().with_pitch_axis(x0);
        let k = SectionKinematics { sweep_rate: u, sweep_accel: du, pitch: alpha, pitch_rate: rate, pitch_accel: acc };
        let m = SectionKinematics { sweep_rate: -u, sweep_accel: -du, pitch: PI - alpha, pitch_rate: -rate, pitch_accel: -acc };
        let a = qs.section(&k).unwrap();
        let b = qs.section(&m).unwrap();
        let scale = 1.0 + a.lift_coeff.abs() + a.horizontal_coeff.abs();
        // At exactly zero sweep or a vertical chord the branch choice is a tie;
        // away from those sets the mirror must hold to rounding.
        if u.abs() > 1e-9 && (alpha - PI / 2.0).abs() > 1e-9 {
            prop_assert!((a.lift_coeff - b.lift_coeff).abs() < 1e-12 * scale);
            prop_assert!((a.horizontal_coeff + b.horizontal_coeff).abs() < 1e-12 * scale);
        }
        prop_assert!(a.lift_coeff.is_finite() && a.horizontal_coeff.is_finite());
    }

    #[test]
    fn arbitrary_parameters_never_panic(
        x in prop::collection::vec(prop_oneof![-1.0f64..2.0, Just(f64::NAN), Just(0.0), Just(f64::INFINITY)], 12),
        rods in 0u32..10,
    ) {
        let g = wing_power::WingGeometry { length: x[0], aspect_ratio: x[1] * 5.0, r2_hat_squared: x[2], r3_hat_cubed: x[3] };
        let st = wing_power::WingStructure::paper()
            .with_membrane(x[4] * 1e-5, x[5] * 1e3)
            .with_rods(x[6] * 1e-3, x[7] * 1e3)
            .with_rod_layout(rods, rods, x[8]);
        let fluid = wing_power::Fluid { density: x[9], kinematic_viscosity: x[10] * 1e-5 };
        if let Ok(model) = WingModel::builder().geometry(g).structure(st).fluid(fluid).build() {
            prop_assert!(model.moment_of_inertia().is_finite() && model.moment_of_inertia() > 0.0);
            let fl = Flapping { amplitude: x[11] * 3.0, frequency: 15.0 };
            if let Ok(sc) = model.reference_scales(fl) {
                prop_assert!(sc.reynolds_number.is_finite() && sc.reynolds_number > 0.0);
            }
        }
    }

    #[test]
    fn arbitrary_input_never_panics(
        t in prop::collection::vec(prop_oneof![-10.0f64..10.0, Just(f64::NAN), Just(f64::INFINITY)], 0..12),
        v in prop::collection::vec(prop_oneof![-10.0f64..10.0, Just(f64::NAN)], 0..12),
        amp in prop_oneof![-1.0f64..7.0, Just(f64::NAN)],
        f in prop_oneof![-1.0f64..30.0, Just(f64::INFINITY)],
    ) {
        let wing = WingModel::paper();
        if let Ok(cycle) = CycleSamples::new(&t, &v, &v, &v, &v) {
            let fl = wing_power::Flapping { amplitude: amp, frequency: f };
            if let Ok(s) = wing.evaluate(&cycle, fl) {
                prop_assert!(s.mean_power.is_finite() && s.mean_lift.is_finite());
                let _ = s.at_lift(1.0);
            }
        }
        if let Ok(s) = wing_power::quasi_steady::PitchSweepSamples::new(&t, &v, &v, &v, &v) {
            let h = QuasiSteadyModel::default().coefficients(&s).unwrap();
            prop_assert!(h.lift_coeff.iter().all(|x| x.is_finite()));
        }
    }
}
