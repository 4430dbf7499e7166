//! Time-marching solver against independent oracles: the steady lattice,
//! Wagner's function, the impulse theorem, lifting-surface theory for the
//! shed circulation; and plumbing checks (the discrete Kelvin residual,
//! which rings satisfy by construction), frame invariance and determinism.

use uvlm3d::{
    Flapping, Fourier, KernelPrecision, Motion, Planform, Pose, Rotation, SolverConfig,
    SpanSpacing, Translation, Uvlm3dError, WakeLimit, WakeModel, Wing, solve, steady_wing,
};

fn impulsive(
    ar: f64,
    m: usize,
    n: usize,
    dt: f64,
    t_end: f64,
    model: WakeModel,
) -> uvlm3d::Solution {
    impulsive_with_core(ar, m, n, dt, t_end, model, 0.0)
}

/// An impulsive start at 5° whose shed vortices are born with core δ.
fn impulsive_with_core(
    ar: f64,
    m: usize,
    n: usize,
    dt: f64,
    t_end: f64,
    model: WakeModel,
    initial_core: f64,
) -> uvlm3d::Solution {
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: ar });
    let cfg = SolverConfig::default()
        .with_lattice(m, n)
        .with_time(dt, t_end)
        .with_les_factor(0.0)
        .with_wake_model(model)
        .with_wake_limit(WakeLimit::Unlimited)
        .with_initial_core(initial_core);
    solve(&wing, &Translation::new(5f64.to_radians()), &cfg).unwrap()
}

#[test]
fn impulsive_start_approaches_the_steady_wing() {
    // Katz & Plotkin's case: AR 8, 4 × 13 rings, U δt/c = 1/16, α = 5°.
    let a = 5f64.to_radians();
    let sol = impulsive(8.0, 4, 13, 1.0 / 16.0, 30.0, WakeModel::Frozen);
    let st = steady_wing(
        &Wing::new(Planform::Rectangular { aspect_ratio: 8.0 }),
        4,
        13,
        SpanSpacing::Uniform,
    )
    .unwrap();
    let steady = st.lift_slope * a.sin() * a.cos();
    let last = *sol.history.c_l.last().unwrap();
    println!("C_L(30) = {last}, steady {steady}");
    assert!((last - steady).abs() / steady < 0.01);
    // Monotone rise after the added-mass impulse of the first step.
    let h = &sol.history.c_l;
    assert!(h[0] > 3.0 * steady);
    assert!(h[16..].windows(2).all(|w| w[1] >= w[0] - 1e-9));
}

#[test]
fn an_initial_core_does_not_move_the_steady_lift() {
    // The newest wake ring's front leg lies on the wing's trailing-edge
    // leg; in steady flow the two are equal and opposite and must cancel
    // whatever the shed vortices' initial core δ. Once it had δ while the
    // wing's leg had none: the pair no longer cancelled at the last
    // collocation points (a quarter panel plus a quarter step away) and a
    // core of 0.05 chord took 17 % off the steady lift here (and 18–36 %
    // off the hover lift). Same case and 1 % bound as the test above.
    let a = 5f64.to_radians();
    let sol = impulsive_with_core(8.0, 4, 13, 1.0 / 16.0, 30.0, WakeModel::Frozen, 0.05);
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: 8.0 });
    let st = steady_wing(&wing, 4, 13, SpanSpacing::Uniform).unwrap();
    let steady = st.lift_slope * a.sin() * a.cos();
    let last = *sol.history.c_l.last().unwrap();
    println!("δ = 0.05: C_L(30) = {last}, steady {steady}");
    assert!((last - steady).abs() / steady < 0.01);
}

#[test]
fn large_aspect_ratio_follows_wagner() {
    // Wagner's φ(s), s = 2Ut/c (REFERENCE §7), against C_L(t)/C_L(∞) of an
    // AR 200 wing with one chordwise panel travelled per step. The early
    // error shrinks by a third or more from M = 8 to M = 16 (the lumped ring
    // matches a wake step of one panel, as in 2-D); the late one, about 1 %,
    // is mostly the finite span. The bounds are what M = 16 reaches.
    let table = [
        (2.0, 0.6693, 0.04),
        (4.0, 0.7580, 0.025),
        (10.0, 0.8750, 0.015),
    ];
    let a = 5f64.to_radians();
    let run = |m: usize| {
        let dt = 1.0 / m as f64;
        let sol = impulsive(200.0, m, 24, dt, 5.2, WakeModel::Frozen);
        let st = steady_wing(
            &Wing::new(Planform::Rectangular {
                aspect_ratio: 200.0,
            }),
            m,
            24,
            SpanSpacing::Uniform,
        )
        .unwrap();
        let steady = st.lift_slope * a.sin() * a.cos();
        table.map(|(s, phi, _)| sol.history.c_l[(s / 2.0 / dt).round() as usize] / steady - phi)
    };
    let (coarse, fine) = (run(8), run(16));
    for (k, (s, phi, tol)) in table.iter().enumerate() {
        println!(
            "s = {s}: error {} (M = 8), {} (M = 16) against Wagner {phi}",
            coarse[k], fine[k]
        );
        assert!(fine[k].abs() < *tol, "s = {s}: {}", fine[k]);
        let rate = if *s <= 4.0 { 0.7 } else { 0.95 };
        assert!(
            fine[k].abs() < rate * coarse[k].abs(),
            "s = {s}: no convergence"
        );
    }
}

#[test]
fn force_equals_the_rate_of_change_of_impulse() {
    for model in [WakeModel::Frozen, WakeModel::Free] {
        let dt = 1.0 / 16.0;
        let sol = impulsive(4.0, 4, 10, dt, 4.0, model);
        let h = &sol.history;
        for k in [16usize, 40, 60] {
            let di = (h.impulse[k + 1][2] - h.impulse[k - 1][2]) / (2.0 * dt);
            let from_impulse = -2.0 * di / sol.area;
            println!("{model:?} k={k}: {} vs {from_impulse}", h.c_l[k]);
            assert!(
                (h.c_l[k] - from_impulse).abs() < 0.015 * h.c_l[k].abs(),
                "{model:?} step {k}"
            );
        }
    }
}

fn worst_kelvin(sol: &uvlm3d::Solution) -> f64 {
    sol.history
        .kelvin_residual
        .iter()
        .cloned()
        .fold(0.0, f64::max)
}

fn hover_cfg() -> SolverConfig {
    SolverConfig::default()
        .with_lattice(3, 5)
        .with_steps_per_cycle(40)
        .with_cycles(2.0)
        .with_wake_limit(WakeLimit::Cycles(0.5))
}

#[test]
fn means_over_several_periods_average_the_periods() {
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(8.0, Rotation::Symmetric);
    let cfg = hover_cfg().with_cycles(3.0);
    let sol = solve(&wing, &kin, &cfg).unwrap();
    let one = sol.means().unwrap();
    assert_eq!(sol.means_last(1).unwrap().c_l, one.c_l);
    let two = sol.means_last(2).unwrap();
    let (a, b) = (sol.cycle_means(1).unwrap(), sol.cycle_means(2).unwrap());
    // Equal-length periods: the two-period mean is the mean of the two.
    assert!((two.c_l - 0.5 * (a.c_l + b.c_l)).abs() < 1e-12);
    assert!((two.c_d - 0.5 * (a.c_d + b.c_d)).abs() < 1e-12);
    assert!(sol.means_last(3).is_some());
    assert!(sol.means_last(4).is_none() && sol.means_last(0).is_none());
}

#[test]
fn kelvin_holds_with_truncation() {
    // Plumbing, not physics: vortex rings conserve circulation by
    // construction, so this residual (net Γ into every lattice corner) can
    // only catch an indexing error in assembling the segment grids handed
    // to the kernel, e.g. after truncation. The physics of the shed
    // circulation is checked against an independent oracle by
    // `shed_circulation_carries_the_lifting_surface_lift`.
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Advanced);
    let sol = solve(&wing, &kin, &hover_cfg()).unwrap();
    let worst = worst_kelvin(&sol);
    assert!(worst < 1e-12, "{worst}");
    assert_eq!(*sol.history.wake_rows.last().unwrap(), 20);
}

#[test]
fn shed_circulation_carries_the_lifting_surface_lift() {
    // Oracle: lifting-surface theory, Tuck's (1993) AR 8 slope (his fit,
    // good to about 1 % at AR 6–8, tests/steady.rs). An AR 8 rectangle
    // started impulsively at 5° (8 × 30 rings, cosine spacing, frozen
    // wake, one chordwise panel travelled per step, 25 chords): the
    // circulation the wing has shed into the newest wake row (each strip's
    // trailing-edge ring, by the Kutta condition its bound circulation),
    // summed over the row's own widths, is the Kutta–Joukowski lift
    // C_L = 2 Σ Γ_j Δr_j / S, independent of the pressure integration; it
    // and the pressure C_L must both reach the lifting-surface lift. Band
    // −1 % / +3.5 %: below, the fit's accuracy (the lattice converges from
    // above, docs/validation.md); above, this lattice's discretization
    // excess (+1.7 % in `steady_wing`, +1.3 % at 8 × 40 in the steady table)
    // plus the start-up remainder and the sin α / α difference (0.1 %).
    // Measured: +1.6 % (Kutta–Joukowski), +1.3 % (pressure).
    let ar = 8.0;
    let a = 5f64.to_radians();
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: ar });
    let cfg = SolverConfig::default()
        .with_lattice(8, 30)
        .with_spacing(SpanSpacing::Cosine)
        .with_time(0.125, 25.0)
        .with_les_factor(0.0)
        .with_wake_model(WakeModel::Frozen)
        .with_wake_limit(WakeLimit::Unlimited);
    let sol = solve(&wing, &Translation::new(a), &cfg).unwrap();
    let w = &sol.wake;
    let strips = w.row_len - 1;
    let rows = w.gamma.len() / strips;
    assert_eq!(rows, sol.history.t.len(), "one row shed per step");
    let gamma = &w.gamma[(rows - 1) * strips..];
    let corners = &w.points[(rows - 1) * w.row_len..];
    let circulation: f64 = (0..strips)
        .map(|j| {
            let (p, q) = (corners[j], corners[j + 1]);
            let width =
                ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)).sqrt();
            gamma[j] * width
        })
        .sum();
    let kutta_joukowski = 2.0 * circulation / sol.area / a.sin();
    let pressure = sol.history.c_l.last().unwrap() / (a.sin() * a.cos());
    let pi = std::f64::consts::PI;
    let tuck = 2.0 * pi - pi / ar * (ar.ln() + 2.5620) + 1.404 / (ar * ar) * (ar.ln() + 3.645);
    println!(
        "AR 8 slope: Kutta–Joukowski {kutta_joukowski:.4}, pressure {pressure:.4}, Tuck {tuck:.4}"
    );
    for (what, v) in [("Kutta–Joukowski", kutta_joukowski), ("pressure", pressure)] {
        let r = v / tuck;
        assert!((0.99..1.035).contains(&r), "{what}: {v} vs Tuck {tuck}");
    }
}

#[test]
fn coefficients_do_not_depend_on_the_frame() {
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: 3.0 });
    let cfg = SolverConfig::default()
        .with_lattice(3, 6)
        .with_time(0.1, 3.0);
    let a = solve(&wing, &Translation::new(0.3), &cfg).unwrap();
    let b = solve(&wing, &Translation::new(0.3).with_heading(2.1), &cfg).unwrap();
    for (k, (x, y)) in a.history.c_l.iter().zip(&b.history.c_l).enumerate() {
        assert!(
            (x - y).abs() < 1e-10 * (1.0 + x.abs()),
            "step {k}: {x} vs {y}"
        );
    }
    for (x, y) in a.history.c_d.iter().zip(&b.history.c_d) {
        assert!((x - y).abs() < 1e-10 * (1.0 + x.abs()), "{x} vs {y}");
    }
    // A hover stroke turned about the stroke axis, with a frozen wake. (In a
    // free hover wake on this coarse step the round-off of the rotated
    // coordinates grows to 1e-4 within two periods, the roll-up of a vortex
    // sheet amplifying perturbations; the free wake's frame invariance is
    // the translation case above.)
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Symmetric);
    let mut turned = kin.clone();
    turned.stroke.mean += 0.9;
    for (model, tol) in [(WakeModel::Frozen, 1e-10)] {
        let cfg = hover_cfg().with_wake_model(model);
        let a = solve(&wing, &kin, &cfg).unwrap();
        let b = solve(&wing, &turned, &cfg).unwrap();
        for (x, y) in a.history.c_l.iter().zip(&b.history.c_l) {
            assert!(
                (x - y).abs() < tol * (1.0 + x.abs()),
                "{model:?}: {x} vs {y}"
            );
        }
        for (x, y) in a.history.c_q.iter().zip(&b.history.c_q) {
            assert!(
                (x - y).abs() < tol * (1.0 + x.abs()),
                "{model:?}: {x} vs {y}"
            );
        }
    }
}

#[test]
fn runs_are_bit_identical() {
    let wing = Wing::robofly();
    let kin = Flapping::harmonic(12.0, 2.4, 0.7);
    let a = solve(&wing, &kin, &hover_cfg()).unwrap();
    let b = solve(&wing, &kin, &hover_cfg()).unwrap();
    assert_eq!(a, b);
    let m = a.means().unwrap();
    assert!(m.c_l > 0.0 && m.c_d > 0.0, "{m:?}");
}

struct Broken;
impl Motion for Broken {
    fn pose(&self, t: f64) -> Pose {
        let mut p = Translation::new(0.1).pose(t);
        if t > 0.25 {
            p.velocity[0] = f64::NAN;
        }
        p
    }
    fn period(&self) -> Option<f64> {
        None
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: 2.0 });
    let cfg = SolverConfig::default().with_lattice(2, 2);
    assert_eq!(
        solve(&wing, &Translation::new(0.1), &cfg).unwrap_err(),
        Uvlm3dError::MissingDuration
    );
    let cfg = cfg.with_time(0.1, 1.0);
    assert!(matches!(
        solve(&wing, &Broken, &cfg),
        Err(Uvlm3dError::InvalidPose { .. })
    ));
    assert!(matches!(
        solve(
            &wing,
            &Translation::new(0.1),
            &cfg.clone().with_lattice(0, 3)
        ),
        Err(Uvlm3dError::EmptyLattice { .. })
    ));
    assert!(matches!(
        solve(
            &wing,
            &Translation::new(0.1),
            &cfg.clone().with_reynolds(-1.0)
        ),
        Err(Uvlm3dError::InvalidParameter {
            name: "reynolds",
            ..
        })
    ));
    let mut long = cfg.clone();
    long.max_steps = 5;
    assert!(matches!(
        solve(&wing, &Translation::new(0.1), &long),
        Err(Uvlm3dError::TooManySteps { .. })
    ));
    let bad_period = Flapping {
        stroke: Fourier::constant(0.0, -1.0),
        pitch: Fourier::constant(1.0, -1.0),
        deviation: Fourier::constant(0.0, -1.0),
    };
    assert!(matches!(
        solve(
            &wing,
            &bad_period,
            &SolverConfig::default().with_lattice(2, 2)
        ),
        Err(Uvlm3dError::InvalidParameter { name: "period", .. })
    ));
}

#[test]
fn quarter_step_rear_legs_converge_in_the_time_step() {
    // docs/conventions.md: the TE rings' rear legs a quarter of the step's
    // travel behind the TE make the hover means independent of the step at a
    // fixed lattice; a quarter panel does not.
    let wing = Wing::robofly();
    let r2 = wing.resolve().unwrap().r2();
    let amp = Flapping::fruit_fly(1.0, Rotation::Symmetric).stroke_amplitude();
    let kin = Flapping::fruit_fly(2.0 * amp * r2, Rotation::Symmetric);
    let mean = |steps: usize, te: uvlm3d::TeOffset| {
        let cfg = SolverConfig::default()
            .with_lattice(4, 6)
            .with_steps_per_cycle(steps)
            .with_cycles(1.0)
            .with_te_offset(te);
        solve(&wing, &kin, &cfg).unwrap().means().unwrap().c_l
    };
    let change = |te| (mean(80, te) / mean(40, te) - 1.0).abs();
    let (step, panel) = (
        change(uvlm3d::TeOffset::QuarterStep),
        change(uvlm3d::TeOffset::QuarterPanel),
    );
    println!("40 → 80 steps: quarter step {step:.4}, quarter panel {panel:.4}");
    assert!(step < 0.02, "{step}");
    assert!(panel > 2.0 * step, "{panel} vs {step}");
}

#[test]
fn solves_are_deterministic_across_threads() {
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Advanced);
    for kernel in [KernelPrecision::Double, KernelPrecision::Mixed] {
        let cfg = hover_cfg().with_kernel(kernel);
        let reference = solve(&wing, &kin, &cfg).unwrap();
        let results: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..3)
                .map(|_| s.spawn(|| solve(&wing, &kin, &cfg).unwrap()))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for r in results {
            assert_eq!(r.history, reference.history, "{kernel:?}");
        }
    }
}

#[cfg(feature = "rayon")]
#[test]
fn in_solve_parallelism_is_bit_identical_to_serial() {
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Advanced);
    for kernel in [KernelPrecision::Double, KernelPrecision::Mixed] {
        let cfg = hover_cfg().with_kernel(kernel);
        let serial = solve(&wing, &kin, &cfg).unwrap();
        let par_cfg = cfg.with_parallel_min_wake(8);
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| solve(&wing, &kin, &par_cfg).unwrap())
        };
        // Each target's sum is done by one thread in the serial order.
        assert_eq!(run(1).history, serial.history, "{kernel:?}");
        assert_eq!(run(2).history, serial.history, "{kernel:?}");
    }
}

#[test]
fn coarsening_halves_the_old_wake_and_keeps_kelvin() {
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Symmetric);
    let base = hover_cfg().with_wake_limit(WakeLimit::Cycles(1.5));
    let full = solve(&wing, &kin, &base).unwrap();
    let coarse = solve(&wing, &kin, &base.clone().with_wake_coarsening(0.5)).unwrap();
    // Plumbing: merged rows must still close their rings (an indexing
    // check, see `kelvin_holds_with_truncation`); the physics is the
    // C_L comparison below.
    let worst = worst_kelvin(&coarse);
    assert!(worst < 1e-12, "{worst}");
    // 40 steps per period, 1.5 periods kept: 60 rows, of which the 40 older
    // than half a period become 20.
    assert_eq!(*full.history.wake_rows.last().unwrap(), 60);
    let rows = *coarse.history.wake_rows.last().unwrap();
    assert!((40..=41).contains(&rows), "{rows}");
    let (a, b) = (full.means().unwrap(), coarse.means().unwrap());
    println!("C_L {} → {}, C_D {} → {}", a.c_l, b.c_l, a.c_d, b.c_d);
    assert!((a.c_l - b.c_l).abs() < 0.02 * a.c_l, "{a:?} vs {b:?}");
}

#[test]
fn the_mixed_kernel_reproduces_the_f64_impulsive_start() {
    // A free wake that rolls up but is not chaotic: the f32 sums must leave
    // the lift history where f64 has it, to a few f32 roundings.
    let wing = Wing::new(Planform::Rectangular { aspect_ratio: 4.0 });
    let cfg = SolverConfig::default()
        .with_lattice(4, 10)
        .with_time(0.1, 6.0)
        .with_les_factor(0.0)
        .with_wake_limit(WakeLimit::Unlimited);
    let kin = Translation::new(5f64.to_radians());
    let d = solve(&wing, &kin, &cfg).unwrap();
    let m = solve(
        &wing,
        &kin,
        &cfg.clone().with_kernel(KernelPrecision::Mixed),
    )
    .unwrap();
    let scale = d.history.c_l.last().unwrap().abs();
    let worst = d
        .history
        .c_l
        .iter()
        .zip(&m.history.c_l)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-5 * scale, "{worst:e} of {scale}");
    assert_ne!(
        d.history.c_l, m.history.c_l,
        "the kernels must differ in round-off"
    );
    // Plumbing: Kelvin's theorem is a property of the rings, not of the
    // sums, so this only checks the mixed path's segment assembly.
    assert!(worst_kelvin(&m) < 1e-12);
}

#[test]
fn the_mixed_kernel_follows_the_f64_hover() {
    let wing = Wing::robofly();
    let kin = Flapping::fruit_fly(12.0, Rotation::Advanced);
    let cfg = hover_cfg().with_cycles(1.0);
    let d = solve(&wing, &kin, &cfg).unwrap();
    let mixed = cfg.clone().with_kernel(KernelPrecision::Mixed);
    let m = solve(&wing, &kin, &mixed).unwrap();
    let (a, b) = (d.means().unwrap(), m.means().unwrap());
    // Even this short hover amplifies round-off (a 1e-12 change in one
    // input moves its means by ~2e-4): the mixed kernel must stay within
    // a few times what such changes do to the f64 run.
    let spread = [1e-12, 1e-9, 1e-6]
        .iter()
        .map(|eps| {
            let mut c = cfg.clone();
            c.bound_core *= 1.0 + eps;
            let p = solve(&wing, &kin, &c).unwrap().means().unwrap();
            ((p.c_l - a.c_l) / a.c_l)
                .abs()
                .max(((p.c_d - a.c_d) / a.c_d).abs())
        })
        .fold(0.0, f64::max);
    assert!(spread > 0.0 && spread < 1e-3, "{spread:e}");
    assert!(
        (a.c_l - b.c_l).abs() < 3.0 * spread * a.c_l,
        "{a:?} vs {b:?}, {spread:e}"
    );
    assert!(
        (a.c_d - b.c_d).abs() < 3.0 * spread * a.c_d,
        "{a:?} vs {b:?}, {spread:e}"
    );
}
