//! Bad input returns a typed error, never a panic or a NaN.

mod common;

use common::harmonic;
use wing_power::quasi_steady::{PitchSweepSamples, QuasiSteadyModel, SectionKinematics};
use wing_power::{
    CycleSamples, Flapping, Fluid, WingGeometry, WingModel, WingPowerError, WingStructure,
    periodic_derivative,
};

#[test]
fn non_positive_or_nan_parameters_are_rejected() {
    let bad_geometry = [
        WingGeometry::default().with_length(0.0),
        WingGeometry::default().with_length(-0.1),
        WingGeometry::default().with_length(f64::NAN),
        WingGeometry::default().with_aspect_ratio(f64::INFINITY),
        WingGeometry::default().with_moments(0.0, 0.3),
    ];
    for g in bad_geometry {
        let e = WingModel::builder().geometry(g).build().unwrap_err();
        assert!(matches!(e, WingPowerError::NotPositive { .. }), "{e:?}");
    }
    let e = WingModel::builder()
        .geometry(WingGeometry::default().with_moments(1.2, 0.3))
        .build()
        .unwrap_err();
    assert!(matches!(e, WingPowerError::OutOfRange { .. }), "{e:?}");
    // r3 < r2 is impossible for any planform.
    let e = WingModel::builder()
        .geometry(WingGeometry::default().with_moments(0.472, 0.2))
        .build()
        .unwrap_err();
    assert!(
        matches!(e, WingPowerError::InconsistentMoments { .. }),
        "{e:?}"
    );

    for s in [
        WingStructure::default().with_membrane(0.0, 1390.0),
        WingStructure::default().with_membrane(10e-6, -1.0),
    ] {
        let e = WingModel::builder().structure(s).build().unwrap_err();
        assert!(matches!(e, WingPowerError::NotPositive { .. }), "{e:?}");
    }
    let e = WingModel::builder()
        .structure(WingStructure::default().with_rods(0.8e-3, f64::NAN))
        .build()
        .unwrap_err();
    assert!(matches!(e, WingPowerError::OutOfRange { .. }), "{e:?}");
    for f in [
        Fluid::air().with_density(0.0),
        Fluid::air().with_kinematic_viscosity(f64::NAN),
    ] {
        let e = WingModel::builder().fluid(f).build().unwrap_err();
        assert!(matches!(e, WingPowerError::NotPositive { .. }), "{e:?}");
    }
    // A membrane-only wing is fine.
    assert!(
        WingModel::builder()
            .structure(WingStructure::membrane_only(20e-6, 1390.0))
            .build()
            .is_ok()
    );
    assert!(Flapping::new(2.0, 0.0).is_err());
    assert!(Flapping::new(-2.0, 15.0).is_err());
    assert!(Flapping::new(f64::NAN, 15.0).is_err());
    assert!(matches!(
        Flapping::from_degrees(400.0, 15.0),
        Err(WingPowerError::OutOfRange { .. })
    ));
}

#[test]
fn paper_defaults_are_valid() {
    assert_eq!(WingModel::builder().build().unwrap(), WingModel::paper());
}

#[test]
fn malformed_series_are_rejected() {
    let t = [0.0, 1.0, 2.0, 3.0];
    let v = [0.0; 4];
    let e = CycleSamples::new(&[], &[], &[], &[], &[]).unwrap_err();
    assert!(matches!(e, WingPowerError::TooFewSamples { found: 0, .. }));
    let e = CycleSamples::new(&t, &v, &v[..3], &v, &v).unwrap_err();
    assert!(matches!(
        e,
        WingPowerError::LengthMismatch {
            name: "sweep_accel",
            ..
        }
    ));
    let nan = [0.0, 0.0, f64::NAN, 0.0];
    let e = CycleSamples::new(&t, &v, &v, &nan, &v).unwrap_err();
    assert!(matches!(
        e,
        WingPowerError::NonFinite {
            name: "lift_coeff",
            index: 2,
            ..
        }
    ));
    let e = CycleSamples::new(&[0.0, 1.0, 1.0, 2.0], &v, &v, &v, &v).unwrap_err();
    assert!(matches!(e, WingPowerError::NonIncreasingTime { index: 2 }));
    let e = CycleSamples::new(&[0.0, 1.0, 2.5, 3.0], &v, &v, &v, &v).unwrap_err();
    assert!(
        matches!(e, WingPowerError::NonUniformTime { index: 1, .. }),
        "{e:?}"
    );
    // Display works and names the problem.
    assert!(e.to_string().contains("uniform"));
}

fn cycle_error(
    flapping: Flapping,
    sweep_map: impl Fn(f64) -> f64,
    n: usize,
    period_factor: f64,
) -> WingPowerError {
    let wing = WingModel::paper();
    let period = wing.geometry().nondimensional_period(flapping.amplitude) * period_factor;
    let h = harmonic(period, n, 0.0);
    let sweep: Vec<f64> = h.sweep.iter().map(|&w| sweep_map(w)).collect();
    let c = vec![1.0; n];
    let cycle = CycleSamples::new(&h.t, &sweep, &h.accel, &c, &c).unwrap();
    wing.evaluate(&cycle, flapping).unwrap_err()
}

#[test]
fn cycles_inconsistent_with_the_stroke_are_rejected() {
    let fl = Flapping::from_degrees(125.0, 15.0).unwrap();
    // Amplitude given in degrees where radians belong: the period is off.
    let deg = Flapping::new(125.0, 15.0);
    assert!(deg.is_err()); // 125 rad is over 2π already
    let e = cycle_error(fl, |w| w, 700, 1.05);
    assert!(matches!(e, WingPowerError::PeriodMismatch { .. }), "{e:?}");
    // A sweep that drifts: not closed.
    let e = cycle_error(fl, |w| w + 0.1, 700, 1.0);
    assert!(matches!(e, WingPowerError::CycleNotClosed { .. }), "{e:?}");
    // Half the sweep the amplitude claims.
    let e = cycle_error(fl, |w| 0.5 * w, 700, 1.0);
    assert!(
        matches!(e, WingPowerError::SweepBelowAmplitude { .. }),
        "{e:?}"
    );
    // No motion at all.
    let e = cycle_error(fl, |_| 0.0, 700, 1.0);
    assert!(
        matches!(e, WingPowerError::SweepBelowAmplitude { .. }),
        "{e:?}"
    );
    // The history buffer is left empty on error.
    let wing = WingModel::paper();
    let h = harmonic(1.0, 10, 0.0);
    let c = vec![1.0; 10];
    let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &c, &c).unwrap();
    let mut hist = wing_power::CycleHistory::default();
    assert!(wing.evaluate_history_into(&cycle, fl, &mut hist).is_err());
    assert!(hist.power.is_empty());
}

#[test]
fn scaling_rejects_bad_targets_and_liftless_designs() {
    let wing = WingModel::paper();
    let fl = Flapping::from_degrees(125.0, 15.0).unwrap();
    let period = wing.geometry().nondimensional_period(fl.amplitude);
    let h = harmonic(period, 100, 0.0);
    let cl = vec![-0.3; 100];
    let ch = vec![0.0; 100];
    let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap();
    let s = wing.evaluate(&cycle, fl).unwrap();
    assert!(matches!(
        s.at_lift(1.0),
        Err(WingPowerError::NonPositiveLift { .. })
    ));
    assert!(matches!(
        s.at_lift(0.0),
        Err(WingPowerError::NotPositive { .. })
    ));
    assert!(matches!(
        s.at_lift(f64::NAN),
        Err(WingPowerError::NotPositive { .. })
    ));
    assert!(matches!(
        s.at_frequency(-1.0),
        Err(WingPowerError::NotPositive { .. })
    ));
    let sc = s.scaling();
    assert!(sc.compare_at_equal_lift(&sc).is_err());
}

#[test]
fn quasi_steady_rejects_bad_input() {
    let t = [0.0, 0.5, 1.0];
    let z = [0.0; 3];
    let pitch = [0.5, 4.0, 0.5];
    let e = PitchSweepSamples::new(&t, &z, &z, &pitch, &z).unwrap_err();
    assert!(matches!(
        e,
        WingPowerError::OutOfRange {
            name: "pitch angle",
            ..
        }
    ));
    let ok = [0.5; 3];
    let e = PitchSweepSamples::new(&t[..2], &z[..2], &z[..2], &ok[..2], &z[..2]).unwrap_err();
    assert!(matches!(e, WingPowerError::TooFewSamples { .. }));
    let e = PitchSweepSamples::new(&[0.0, 1.0, 0.5], &z, &z, &ok, &z).unwrap_err();
    assert!(matches!(e, WingPowerError::NonIncreasingTime { index: 2 }));
    let s = PitchSweepSamples::new(&t, &z, &z, &ok, &z).unwrap();
    assert!(s.with_pitch_accel(&z[..2]).is_err());
    let mut short = [0.0; 2];
    let mut out = [0.0; 3];
    let e = QuasiSteadyModel::default()
        .coefficients_into(&s, &mut short, &mut out)
        .unwrap_err();
    assert!(matches!(
        e,
        WingPowerError::LengthMismatch {
            name: "lift_coeff",
            ..
        }
    ));
    let e = QuasiSteadyModel::default()
        .with_pitch_axis(1.5)
        .coefficients(&s)
        .unwrap_err();
    assert!(matches!(
        e,
        WingPowerError::OutOfRange {
            name: "pitch axis",
            ..
        }
    ));
    let k = SectionKinematics {
        sweep_rate: f64::NAN,
        sweep_accel: 0.0,
        pitch: 1.0,
        pitch_rate: 0.0,
        pitch_accel: 0.0,
    };
    assert!(matches!(
        QuasiSteadyModel::default().section(&k),
        Err(WingPowerError::NonFinite { .. })
    ));
    let mut d = [0.0; 3];
    assert!(periodic_derivative(&[1.0, 2.0, 3.0], 0.0, &mut d).is_err());
    assert!(periodic_derivative(&[1.0, 2.0], 1.0, &mut d[..2]).is_err());
}

#[test]
fn serde_round_trip_and_validated_deserialisation() {
    let wing = WingModel::builder()
        .geometry(WingGeometry::fruit_fly(0.1))
        .build()
        .unwrap();
    let json = serde_json::to_string(&wing).unwrap();
    let back: WingModel = serde_json::from_str(&json).unwrap();
    assert_eq!(back, wing);
    let broken = json.replace("\"length\":0.1", "\"length\":-0.1");
    assert_ne!(broken, json);
    assert!(serde_json::from_str::<WingModel>(&broken).is_err());
}

#[test]
fn overflowing_inputs_give_an_error_not_infinity() {
    let wing = WingModel::paper();
    let fl = Flapping::from_degrees(125.0, 15.0).unwrap();
    let period = wing.geometry().nondimensional_period(fl.amplitude);
    let h = harmonic(period, 100, 0.0);
    let big: Vec<f64> = h.sweep.iter().map(|w| w * 1e200).collect();
    let accel: Vec<f64> = h.accel.iter().map(|a| a * 1e200).collect();
    let c = vec![1e200; 100];
    let cycle = CycleSamples::new(&h.t, &big, &accel, &c, &c).unwrap();
    let e = wing.evaluate(&cycle, fl).unwrap_err();
    assert!(matches!(e, WingPowerError::NonFiniteResult { .. }), "{e:?}");
    let cl = vec![1.0; 100];
    let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &cl).unwrap();
    let s = wing.evaluate(&cycle, fl).unwrap();
    assert!(matches!(
        s.at_frequency(1e200),
        Err(WingPowerError::NonFiniteResult { .. })
    ));
    let k = SectionKinematics {
        sweep_rate: 1e200,
        sweep_accel: 0.0,
        pitch: 1.0,
        pitch_rate: 0.0,
        pitch_accel: 0.0,
    };
    assert!(matches!(
        QuasiSteadyModel::default().section(&k),
        Err(WingPowerError::NonFiniteResult { .. })
    ));
}
