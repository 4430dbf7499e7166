//! Frequency-scaling laws against direct evaluation, and unit conversions.

mod common;

use common::{harmonic, rel};
use wing_power::{CycleSamples, CycleSummary, Flapping, PowerMean, WingModel, units};

/// A design: amplitude and force-coefficient shape.
fn summary(wing: &WingModel, phi0_deg: f64, f: f64, cl_mean: f64, cd: f64) -> CycleSummary {
    let fl = Flapping::from_degrees(phi0_deg, f).unwrap();
    let period = wing.geometry().nondimensional_period(fl.amplitude);
    let h = harmonic(period, 600, 0.0);
    let cl: Vec<f64> = h
        .sweep
        .iter()
        .map(|w| cl_mean * w * w * 8.0 / (std::f64::consts::PI.powi(2)))
        .collect();
    let ch: Vec<f64> = h
        .sweep
        .iter()
        .zip(&h.accel)
        .map(|(w, a)| -cd * w * w.abs() + 0.3 * a)
        .collect();
    let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap();
    wing.evaluate(&cycle, fl).unwrap()
}

#[test]
fn scaling_laws_hold_exactly_when_the_frequency_changes() {
    let wing = WingModel::paper();
    let a = summary(&wing, 125.0, 15.0, 1.6, 2.3);
    let b = summary(&wing, 125.0, 11.3, 1.6, 2.3);
    let r = 11.3 / 15.0;
    assert!(rel(b.mean_lift / a.mean_lift, r * r) < 1e-12);
    assert!(rel(b.mean_power / a.mean_power, r * r * r) < 1e-12);
    assert!(rel(b.mean_positive_power / a.mean_positive_power, r * r * r) < 1e-12);
    assert!(rel(b.peak_input_torque / a.peak_input_torque, r * r) < 1e-12);
    assert!(rel(b.scales.reynolds_number / a.scales.reynolds_number, r) < 1e-12);
    // Mean coefficients do not depend on f at all.
    assert_eq!(a.mean_lift_coefficient, b.mean_lift_coefficient);
}

#[test]
fn rescaling_to_a_target_lift_equals_direct_evaluation() {
    let wing = WingModel::paper();
    let at15 = summary(&wing, 128.0, 15.0, 1.9, 2.2);
    let target = units::gram_force_to_newtons(120.0);
    let point = at15.at_lift(target).unwrap();
    let direct = summary(&wing, 128.0, point.frequency, 1.9, 2.2);
    assert!(rel(direct.mean_lift, target) < 1e-12);
    assert!(rel(direct.mean_power, point.mean_power) < 1e-12);
    assert!(rel(direct.peak_input_torque, point.peak_input_torque) < 1e-12);
    assert!(rel(direct.scales.reynolds_number, point.reynolds_number) < 1e-12);
    assert_eq!(point.mean_lift, target);
    let back = at15.at_frequency(15.0).unwrap();
    assert!(rel(back.mean_power, at15.mean_power) < 1e-14);
}

#[test]
fn equal_lift_power_ratio_matches_direct_evaluation_at_any_lift() {
    let wing = WingModel::paper();
    let reference = summary(&wing, 121.0, 15.0, 1.5, 2.4);
    let design = summary(&wing, 133.0, 15.0, 2.4, 2.1);
    let cmp = design
        .scaling()
        .compare_at_equal_lift(&reference.scaling())
        .unwrap();
    for gf in [60.0, 120.0, 300.0] {
        let lift = units::gram_force_to_newtons(gf);
        let fr = reference.scaling().frequency_for_lift(lift).unwrap();
        let fd = design.scaling().frequency_for_lift(lift).unwrap();
        let r = summary(&wing, 121.0, fr, 1.5, 2.4);
        let d = summary(&wing, 133.0, fd, 2.4, 2.1);
        assert!(rel(r.mean_lift, d.mean_lift) < 1e-12);
        assert!(rel(d.mean_power / r.mean_power, cmp.power_ratio) < 1e-12);
        assert!(
            rel(
                d.peak_input_torque / r.peak_input_torque,
                cmp.peak_torque_ratio
            ) < 1e-12
        );
        assert!(rel(fd / fr, cmp.frequency_ratio) < 1e-12);
    }
    assert!(rel(cmp.power_saving_percent, 100.0 * (1.0 - cmp.power_ratio)) < 1e-12);
    assert!(
        cmp.power_ratio < 1.0,
        "a higher-lift design saves power at equal lift"
    );
    // The paper's formula read literally: (d/d_r)(c_r/c)^{3/2}.
    let (s, sr) = (design.scaling(), reference.scaling());
    assert!(
        rel(
            cmp.power_ratio,
            s.power / sr.power * (sr.lift / s.lift).powf(1.5)
        ) < 1e-14
    );
}

#[test]
fn positive_part_option_feeds_the_scaling() {
    let plain = WingModel::paper();
    let positive = WingModel::builder()
        .power_mean(PowerMean::PositivePart)
        .build()
        .unwrap();
    let a = summary(&plain, 125.0, 15.0, 1.6, 2.3);
    let b = summary(&positive, 125.0, 15.0, 1.6, 2.3);
    assert_eq!(a.design_power(), a.mean_power);
    assert_eq!(b.design_power(), b.mean_positive_power);
    assert!(b.mean_positive_power >= b.mean_power);
    assert!(rel(b.scaling().power, b.mean_positive_power / 15f64.powi(3)) < 1e-14);
}

#[test]
fn unit_conversions_known_values() {
    assert!((units::gram_force_to_newtons(120.0) - 1.176_798).abs() < 1e-9);
    assert!((units::kg_cm_to_newton_metres(1.0) - 0.098_066_5).abs() < 1e-15);
    assert!((units::hertz_to_rad_per_second(1.0) - std::f64::consts::TAU).abs() < 1e-15);
    assert!((units::rpm_to_hertz(900.0) - 15.0).abs() < 1e-15);
    assert!((units::watts_to_milliwatts(0.25) - 250.0).abs() < 1e-12);
    let p = wing_power::OperatingPoint {
        frequency: 14.6,
        mean_lift: 1.176_798,
        mean_power: 23.5,
        peak_input_torque: 0.823_758_6,
        reynolds_number: 3.6e4,
    };
    let b = p.in_builder_units();
    assert!((b.lift_gram_force - 120.0).abs() < 1e-9);
    assert!((b.peak_torque_kg_cm - 8.4).abs() < 1e-9);
}
