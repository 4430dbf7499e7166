//! Quasi-steady model: Dickinson fits, mirror symmetry, thin-airfoil limits.

use std::f64::consts::{FRAC_PI_2, PI};

use wing_power::quasi_steady::{
    PitchSweepSamples, QuasiSteadyModel, SectionKinematics, signed_angle_of_attack,
    translational_drag_coefficient, translational_lift_coefficient,
};

fn steady(sweep_rate: f64, pitch: f64) -> SectionKinematics {
    SectionKinematics {
        sweep_rate,
        sweep_accel: 0.0,
        pitch,
        pitch_rate: 0.0,
        pitch_accel: 0.0,
    }
}

#[test]
fn fits_reproduce_published_values() {
    // Evaluated in degrees as published: 40° gives C_L = 0.225 + 1.58 sin 78°,
    // C_D = 1.92 - 1.55 cos 71.78°.
    let deg = |x: f64| x.to_radians();
    for a in [0.0, 10.0, 25.0, 40.0, 45.0, 60.0, 90.0] {
        let cl = 0.225 + 1.58 * deg(2.13 * a - 7.20).sin();
        let cd = 1.92 - 1.55 * deg(2.04 * a - 9.82).cos();
        assert!((translational_lift_coefficient(deg(a)) - cl).abs() < 1e-14);
        assert!((translational_drag_coefficient(deg(a)) - cd).abs() < 1e-14);
    }
    assert!((translational_lift_coefficient(deg(40.0)) - 1.7705).abs() < 1e-4);
    assert!((translational_drag_coefficient(deg(40.0)) - 1.4353).abs() < 1e-4);
}

#[test]
fn steady_translation_reproduces_the_fits_exactly() {
    let qs = QuasiSteadyModel::default();
    for i in 1..90 {
        let a = (i as f64).to_radians();
        for u in [1.0, 0.37, 1.9] {
            // Forward stroke at chord angle a.
            let f = qs.section(&steady(u, a)).unwrap();
            assert_eq!(f.angle_of_attack, a);
            assert!((f.lift_coeff - u * u * translational_lift_coefficient(a)).abs() < 1e-14);
            assert!((f.horizontal_coeff + u * u * translational_drag_coefficient(a)).abs() < 1e-14);
            // Backward stroke with the wing flipped: same lift, drag reversed.
            let b = qs.section(&steady(-u, PI - a)).unwrap();
            assert!((b.lift_coeff - f.lift_coeff).abs() < 1e-14);
            assert!((b.horizontal_coeff + f.horizontal_coeff).abs() < 1e-14);
            // C_D = -sign(U) C_H is the fit in both half-strokes.
            assert!((b.horizontal_coeff - u * u * translational_drag_coefficient(a)).abs() < 1e-14);
        }
    }
    // Unit speed: bit-for-bit the fit.
    let a = 0.7;
    let f = qs.section(&steady(1.0, a)).unwrap();
    assert_eq!(f.lift_coeff, translational_lift_coefficient(a));
    assert_eq!(f.horizontal_coeff, -translational_drag_coefficient(a));
}

#[test]
fn angle_of_attack_convention() {
    let d = |x: f64| x.to_radians();
    assert!((signed_angle_of_attack(d(40.0), 1.0) - d(40.0)).abs() < 1e-15);
    assert!((signed_angle_of_attack(d(140.0), -1.0) - d(40.0)).abs() < 1e-15);
    // Forward stroke with the chord past vertical: trailing edge leads, front edge down.
    assert!((signed_angle_of_attack(d(120.0), 1.0) + d(60.0)).abs() < 1e-14);
    // That gives negative lift (the fit reflected), drag still opposing motion.
    let f = QuasiSteadyModel::default()
        .section(&steady(1.0, d(120.0)))
        .unwrap();
    assert!((f.lift_coeff + translational_lift_coefficient(d(60.0))).abs() < 1e-14);
    assert!(f.horizontal_coeff < 0.0);
}

#[test]
fn broadside_acceleration_has_the_flat_plate_added_mass() {
    // A plate normal to its motion, accelerating from rest: F = -(ρ π c²/4) a,
    // i.e. C_H = -(π/2) Ω̃' in the crate's normalisation (½ ρ U_ref² c̄).
    let qs = QuasiSteadyModel::default();
    let f = qs
        .section(&SectionKinematics {
            sweep_rate: 0.0,
            sweep_accel: 1.0,
            pitch: FRAC_PI_2,
            pitch_rate: 0.0,
            pitch_accel: 0.0,
        })
        .unwrap();
    assert!((f.horizontal_coeff + FRAC_PI_2).abs() < 1e-15);
    assert!(f.lift_coeff.abs() < 1e-15);
}

#[test]
fn small_pitch_oscillation_matches_theodorsen_quasi_steady_limit() {
    // REFERENCE §7 with C(k) = 1 and no plunge, pitch about x_a = (1/2 - x̂0) c
    // ahead of mid-chord: the non-translational lift is
    // L = π ρ U c (c/4 + x_a) α̇ + (π/4) ρ c² (U α̇ + x_a α̈),
    // i.e. C = 2π (1/4 + x̂a) α̇ + (π/2)(α̇ + x̂a α̈) at U = c = 1.
    let amp = 1e-5;
    let k = 0.6; // reduced frequency ω c / U
    for x0 in [0.0, 0.25, 0.5, 0.8] {
        let qs = QuasiSteadyModel::default().with_pitch_axis(x0);
        let xa = 0.5 - x0;
        for j in 0..16 {
            let t = j as f64 * 0.41;
            let pitch = amp * (1.0 + (k * t).cos());
            let rate = -amp * k * (k * t).sin();
            let accel = -amp * k * k * (k * t).cos();
            let f = qs
                .section(&SectionKinematics {
                    sweep_rate: 1.0,
                    sweep_accel: 0.0,
                    pitch,
                    pitch_rate: rate,
                    pitch_accel: accel,
                })
                .unwrap();
            let non_translational = f.lift_coeff - f.translational_lift;
            let oracle = 2.0 * PI * (0.25 + xa) * rate + FRAC_PI_2 * (rate + xa * accel);
            assert!(
                (non_translational - oracle).abs() < 1e-6 * amp * k,
                "x0 = {x0}: {non_translational} vs {oracle}"
            );
        }
    }
}

#[test]
fn mirrored_stroke_history_keeps_lift_and_flips_horizontal_force() {
    let n = 257;
    let period = 11.2;
    let w = std::f64::consts::TAU / period;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * period / (n - 1) as f64).collect();
    let sweep: Vec<f64> = t
        .iter()
        .map(|&t| FRAC_PI_2 * (w * t).sin() + 0.2 * (2.0 * w * t).sin())
        .collect();
    let accel: Vec<f64> = t
        .iter()
        .map(|&t| FRAC_PI_2 * w * (w * t).cos() + 0.4 * w * (2.0 * w * t).cos())
        .collect();
    let amp = 0.9;
    let pitch: Vec<f64> = t
        .iter()
        .map(|&t| FRAC_PI_2 - amp * (w * t + 0.4).sin())
        .collect();
    let rate: Vec<f64> = t.iter().map(|&t| -amp * w * (w * t + 0.4).cos()).collect();
    let neg = |v: &[f64]| v.iter().map(|x| -x).collect::<Vec<f64>>();
    let m_pitch: Vec<f64> = pitch.iter().map(|a| PI - a).collect();
    let (m_sweep, m_accel, m_rate) = (neg(&sweep), neg(&accel), neg(&rate));
    let qs = QuasiSteadyModel::default().with_pitch_axis(0.3);
    let a = qs
        .coefficients(&PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &rate).unwrap())
        .unwrap();
    let b = qs
        .coefficients(&PitchSweepSamples::new(&t, &m_sweep, &m_accel, &m_pitch, &m_rate).unwrap())
        .unwrap();
    for i in 0..n {
        assert!((a.lift_coeff[i] - b.lift_coeff[i]).abs() < 1e-12);
        assert!((a.horizontal_coeff[i] + b.horizontal_coeff[i]).abs() < 1e-12);
    }
    // A symmetric flapping stroke (second half the mirror of the first) has
    // zero mean horizontal force and drag opposing the sweep on average.
    let half = 200;
    let period = 10.0;
    let w = std::f64::consts::TAU / period;
    let t: Vec<f64> = (0..2 * half)
        .map(|i| i as f64 * period / (2 * half) as f64)
        .collect();
    let sweep: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * (w * t).sin()).collect();
    let accel: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * w * (w * t).cos()).collect();
    let pitch: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 - amp * (w * t).sin()).collect();
    let rate: Vec<f64> = t.iter().map(|&t| -amp * w * (w * t).cos()).collect();
    let accel_pitch: Vec<f64> = t.iter().map(|&t| amp * w * w * (w * t).sin()).collect();
    let s = PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &rate)
        .unwrap()
        .with_pitch_accel(&accel_pitch)
        .unwrap();
    let h = QuasiSteadyModel::default().coefficients(&s).unwrap();
    let mean_ch: f64 = h.horizontal_coeff.iter().sum::<f64>() / t.len() as f64;
    let mean_cl: f64 = h.lift_coeff.iter().sum::<f64>() / t.len() as f64;
    assert!(mean_ch.abs() < 1e-12);
    assert!(mean_cl > 0.5, "mean lift coefficient {mean_cl}");
    for i in 0..half {
        assert!((h.lift_coeff[i] - h.lift_coeff[i + half]).abs() < 1e-12);
        assert!((h.horizontal_coeff[i] + h.horizontal_coeff[i + half]).abs() < 1e-12);
    }
}

#[test]
fn differenced_pitch_acceleration_converges_to_the_exact_one() {
    let period = 10.0;
    let w = std::f64::consts::TAU / period;
    let amp = 0.9;
    let mut errs = Vec::new();
    for n in [100usize, 200, 400] {
        let t: Vec<f64> = (0..n).map(|i| i as f64 * period / (n - 1) as f64).collect();
        let sweep: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * (w * t).sin()).collect();
        let accel: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * w * (w * t).cos()).collect();
        let pitch: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 - amp * (w * t).sin()).collect();
        let rate: Vec<f64> = t.iter().map(|&t| -amp * w * (w * t).cos()).collect();
        let pacc: Vec<f64> = t.iter().map(|&t| amp * w * w * (w * t).sin()).collect();
        let qs = QuasiSteadyModel::default().with_pitch_axis(0.0);
        let s = PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &rate).unwrap();
        let approx = qs.coefficients(&s).unwrap();
        let exact = qs
            .coefficients(&s.with_pitch_accel(&pacc).unwrap())
            .unwrap();
        let err = approx
            .lift_coeff
            .iter()
            .zip(&exact.lift_coeff)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        errs.push(err);
    }
    // Second order: halving the step divides the error by about 4.
    assert!(
        errs[0] / errs[1] > 3.5 && errs[1] / errs[2] > 3.5,
        "{errs:?}"
    );
}

#[test]
fn terms_can_be_switched_off() {
    let k = SectionKinematics {
        sweep_rate: 0.8,
        sweep_accel: 0.5,
        pitch: 1.0,
        pitch_rate: 0.3,
        pitch_accel: -0.2,
    };
    let full = QuasiSteadyModel::default().section(&k).unwrap();
    let bare = QuasiSteadyModel::default()
        .with_rotational(false)
        .with_added_mass(false)
        .section(&k)
        .unwrap();
    assert_eq!(bare.lift_coeff, bare.translational_lift);
    assert_eq!(bare.rotational_normal, 0.0);
    assert_eq!(bare.added_mass_normal, 0.0);
    let normal = full.rotational_normal + full.added_mass_normal;
    assert!((full.lift_coeff - bare.lift_coeff - normal * k.pitch.cos()).abs() < 1e-15);
    // C_rot = π (3/4 - x̂0) = π/2 at the quarter chord.
    assert!((QuasiSteadyModel::default().rotational_coefficient() - FRAC_PI_2).abs() < 1e-15);
}
