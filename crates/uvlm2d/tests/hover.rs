//! Hover: the paper's standard case, periodicity with wake truncation, the
//! sampled (mechanism) sweep path and typed errors for bad input.

use std::f64::consts::{FRAC_PI_2, TAU};
use uvlm2d::{
    FruitFlyPitch, Hover, ImpulsiveStart, Kinematics, PitchRotation, SampledSweep, SinusoidalSweep,
    SolverConfig, UvlmError, WakeLimit, WakeModel, solve,
};

fn standard() -> Hover<SinusoidalSweep, FruitFlyPitch> {
    Hover::new(
        SinusoidalSweep::standard(),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    )
}

#[test]
fn standard_case_means_and_periodicity() {
    let sol = solve(&standard(), &SolverConfig::default()).unwrap();
    let cycles = sol.cycle_means();
    assert_eq!(cycles.len(), 3);
    let m = sol.means();
    eprintln!("standard case: cycles {cycles:?}");
    // Oracle of magnitude: a 2D inviscid wing at the 40° translational angle
    // has the quasi-steady normal force 2π sin α cos α (plus the suction
    // term), so the mean lift is of order ⟨Ω̃²⟩·C_N cos α ≈ 2.9 without wake
    // losses and must be clearly positive and below it with its own wake.
    let qs = (std::f64::consts::PI.powi(2) / 8.0)
        * TAU
        * 40f64.to_radians().sin()
        * 40f64.to_radians().cos()
        * 40f64.to_radians().cos();
    assert!(
        m.c_l > 0.5 * qs && m.c_l < qs,
        "C_L {} vs quasi-steady {qs}",
        m.c_l
    );
    assert!(m.c_d > 1.0 && m.c_d < 3.5, "C_D {}", m.c_d);
    // Symmetric kinematics: no net horizontal force over a cycle.
    assert!(m.c_h.abs() < 0.05 * m.c_d, "C_H {}", m.c_h);
    // Periodic from cycle 2 to 3 with truncation on (paper S1).
    assert!((cycles[2].c_l - cycles[1].c_l).abs() < 0.15 * m.c_l);
    // The last-cycle view has the power model's slices at common instants.
    let last = sol.last_cycle();
    assert_eq!(last.t.len(), sol.steps_per_cycle.unwrap());
    let period = sol.period.unwrap();
    assert!((last.t[last.t.len() - 1] - 3.0 * period).abs() < 1e-9);
    for (k, &t) in last.t.iter().enumerate() {
        let s = standard().state(t);
        assert_eq!(last.sweep[k], s.u);
        assert_eq!(last.sweep_accel[k], s.du);
    }
}

#[test]
fn sampled_sweep_reproduces_the_analytic_sweep() {
    // Oracle: the same kinematics through the closed form and through the
    // periodic spline of 360 samples must give the same aerodynamics.
    let sin = SinusoidalSweep::new(6.0);
    let m = 360;
    let samples: Vec<f64> = (0..m)
        .map(|i| FRAC_PI_2 * (TAU * i as f64 / m as f64).sin())
        .collect();
    let sampled = SampledSweep::new(6.0, &samples).unwrap();
    let (up, down) = sampled.reversals().unwrap();
    assert!(up.abs() < 1e-9 || (up - 1.0).abs() < 1e-9, "up {up}");
    assert!((down - 0.5).abs() < 1e-9, "down {down}");
    let pitch = FruitFlyPitch::with_reversals(PitchRotation::Advanced, 0.0, down).unwrap();
    let cfg = SolverConfig::default()
        .with_panels(10)
        .with_cycles(2.0)
        .with_wake_model(WakeModel::Frozen);
    let a = solve(
        &Hover::new(sin, FruitFlyPitch::new(PitchRotation::Advanced)),
        &cfg,
    )
    .unwrap();
    let b_kin = Hover::new(sampled, pitch);
    let b = solve(&b_kin, &cfg).unwrap();
    let (ma, mb) = (a.means(), b.means());
    assert!((ma.c_l - mb.c_l).abs() < 1e-6, "{} vs {}", ma.c_l, mb.c_l);
    assert!((ma.c_d - mb.c_d).abs() < 1e-6, "{} vs {}", ma.c_d, mb.c_d);
    // With the free wake, round-off-level differences in the input are
    // amplified by close vortex encounters; the means still agree closely.
    let free = cfg.clone().with_wake_model(WakeModel::Free);
    let sin = SinusoidalSweep::new(6.0);
    let fa = solve(
        &Hover::new(sin, FruitFlyPitch::new(PitchRotation::Advanced)),
        &free,
    )
    .unwrap();
    let fb = solve(&b_kin, &free).unwrap();
    assert!((fa.means().c_l - fb.means().c_l).abs() < 0.01 * fa.means().c_l);
}

#[test]
fn pitch_flips_follow_the_reversals_of_an_asymmetric_sweep() {
    // A quick-return sweep: +X half-stroke lasts 0.45 of the period.
    let m = 400;
    let frac = 0.45;
    let samples: Vec<f64> = (0..m)
        .map(|i| {
            let p = i as f64 / m as f64;
            if p < frac {
                (std::f64::consts::PI * p / frac).sin()
            } else {
                -(std::f64::consts::PI * (p - frac) / (1.0 - frac)).sin()
            }
        })
        .collect();
    let sweep = SampledSweep::new(8.0, &samples).unwrap();
    let (up, down) = sweep.reversals().unwrap();
    assert!((down - frac).abs() < 1e-3, "{down}");
    let pitch = FruitFlyPitch::with_reversals(PitchRotation::Symmetric, up, down).unwrap();
    let kin = Hover::new(sweep, pitch);
    // The one-call mechanism constructor builds the same kinematics.
    let same = Hover::from_sweep_samples(8.0, &samples, PitchRotation::Symmetric).unwrap();
    assert_eq!(same, kin);
    // α = 90° exactly at both reversals; wing leads with its LE in each half.
    for (t, sign) in [(0.2 * 8.0, 1.0), (0.7 * 8.0, -1.0)] {
        let s = kin.state(t);
        assert!(s.u * sign > 0.0 && (s.alpha.cos() * sign) > 0.0);
    }
    assert!((kin.state(down * 8.0).alpha - FRAC_PI_2).abs() < 1e-9);
    let sol = solve(
        &kin,
        &SolverConfig::default().with_panels(8).with_cycles(1.0),
    )
    .unwrap();
    assert!(sol.means().c_l > 0.0);
}

#[test]
fn truncation_off_changes_the_later_cycles() {
    let kin = Hover::new(
        SinusoidalSweep::new(6.0),
        FruitFlyPitch::new(PitchRotation::Symmetric),
    );
    let base = SolverConfig::default().with_panels(10).with_cycles(3.0);
    let on = solve(&kin, &base).unwrap().cycle_means();
    let off = solve(&kin, &base.clone().with_wake_limit(WakeLimit::Unlimited))
        .unwrap()
        .cycle_means();
    // Identical until the first merge (after 1.5 cycles)...
    assert!((on[0].c_l - off[0].c_l).abs() < 1e-12);
    // ...different afterwards, since merged vortices no longer induce.
    assert!((on[2].c_l - off[2].c_l).abs() > 1e-4);
}

#[test]
fn bad_input_gives_typed_errors() {
    let kin = standard();
    let e = solve(&kin, &SolverConfig::default().with_panels(0)).unwrap_err();
    assert_eq!(e, UvlmError::ZeroPanels);
    let e = solve(&kin, &SolverConfig::default().with_time_divisor(0)).unwrap_err();
    assert_eq!(e, UvlmError::ZeroTimeDivisor);
    assert!(matches!(
        solve(&kin, &SolverConfig::default().with_squire(f64::NAN)),
        Err(UvlmError::InvalidParameter { name: "squire", .. })
    ));
    assert!(matches!(
        solve(&kin, &SolverConfig::default().with_pivot(f64::INFINITY)),
        Err(UvlmError::InvalidParameter { name: "pivot", .. })
    ));
    assert_eq!(
        solve(&ImpulsiveStart::new(0.1), &SolverConfig::default()).unwrap_err(),
        UvlmError::MissingDuration
    );
    assert!(matches!(
        solve(
            &ImpulsiveStart {
                speed: 0.0,
                alpha: 0.1
            },
            &SolverConfig::default().with_duration(1.0)
        ),
        Err(UvlmError::BadReferenceSpeed(_))
    ));
    assert!(matches!(
        SampledSweep::new(5.0, &[0.0; 16]),
        Err(UvlmError::BadReferenceSpeed(_))
    ));
    assert_eq!(
        SampledSweep::new(5.0, &[1.0, f64::NAN, -1.0, 0.5]).unwrap_err(),
        UvlmError::NonFiniteSample { index: 1 }
    );
    assert!(matches!(
        SampledSweep::new(5.0, &[1.0, 2.0, 1.0, 3.0])
            .unwrap()
            .reversals(),
        Err(UvlmError::BadReversals(0))
    ));
    assert!(matches!(
        solve(&kin, &SolverConfig::default().with_max_steps(100)),
        Err(UvlmError::TooManySteps { .. })
    ));
}

#[test]
fn non_finite_kinematics_are_reported() {
    struct Bad;
    impl Kinematics for Bad {
        fn state(&self, t: f64) -> uvlm2d::KinematicState {
            uvlm2d::KinematicState {
                x: t,
                u: 1.0,
                alpha: if t > 0.5 { f64::NAN } else { 0.1 },
                ..Default::default()
            }
        }
        fn reference_speed(&self) -> f64 {
            1.0
        }
        fn period(&self) -> Option<f64> {
            None
        }
    }
    let e = solve(&Bad, &SolverConfig::default().with_duration(1.0)).unwrap_err();
    assert!(matches!(e, UvlmError::NonFiniteKinematics { .. }));
}

#[test]
fn solution_round_trips_through_serde() {
    let kin = Hover::new(
        SinusoidalSweep::new(3.0),
        FruitFlyPitch::new(PitchRotation::Delayed),
    );
    let sol = solve(
        &kin,
        &SolverConfig::default().with_panels(4).with_cycles(1.0),
    )
    .unwrap();
    let json = serde_json::to_string(&sol).unwrap();
    let back: uvlm2d::Solution = serde_json::from_str(&json).unwrap();
    assert_eq!(back.history.len(), sol.history.len());
    // JSON keeps f64 to within one unit in the last place.
    let (a, b) = (back.means(), sol.means());
    assert!((a.c_l - b.c_l).abs() < 1e-14 && (a.c_d - b.c_d).abs() < 1e-14);
}

#[test]
fn frequency_enters_only_through_reynolds_and_barely_matters() {
    // Paper Tab. S2: C̄_L changes < 1 % between 10 and 20 Hz. With the
    // aerodynamics non-dimensional, f enters only through Re ∝ f
    // (3.7e4 at 15 Hz for the standard wing).
    let kin = standard();
    let re15 = 3.7e4;
    let lo = solve(
        &kin,
        &SolverConfig::default().with_reynolds(re15 * 10.0 / 15.0),
    )
    .unwrap()
    .means();
    let hi = solve(
        &kin,
        &SolverConfig::default().with_reynolds(re15 * 20.0 / 15.0),
    )
    .unwrap()
    .means();
    eprintln!("C_L 10 Hz {:.4}, 20 Hz {:.4}", lo.c_l, hi.c_l);
    assert!((lo.c_l - hi.c_l).abs() < 0.01 * hi.c_l);
}
