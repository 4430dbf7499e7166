//! The hovering ellipse on a coarse grid: the two force estimates agree,
//! mirror-image motions give mirror-image forces, and bad input is refused
//! with typed errors.

use ns2d::{Body, BodyState, HarmonicStroke, Motion, Ns2dError, Simulation, SolverConfig};
use proptest::prelude::*;

fn coarse(stroke: HarmonicStroke, steps: f64) -> SolverConfig {
    SolverConfig::new(stroke.max_speed() / 75.0, stroke.period() / steps)
        .with_grid(64, 48)
        .with_far_radius(12.0)
}

fn means(sim: &Simulation<impl Motion>, t0: f64, t1: f64) -> ([f64; 2], [f64; 2]) {
    let w = sim.history().window(t0, t1);
    let (mut s, mut i, mut n) = ([0.0; 2], [0.0; 2], 0.0);
    for x in w.iter().filter(|x| x.impulse_force.is_some()) {
        let f = x.impulse_force.unwrap();
        for k in 0..2 {
            s[k] += x.force[k];
            i[k] += f[k];
        }
        n += 1.0;
    }
    ([s[0] / n, s[1] / n], [i[0] / n, i[1] / n])
}

/// Surface integration (pressure from the wall's vorticity flux) and the
/// impulse of the whole vorticity field are independent: their cycle means
/// agree to a few per cent once the start-up has passed (4 % on a 64 × 48
/// grid, 0.2 % on 128 × 96).
#[test]
fn surface_and_impulse_forces_agree() {
    let stroke = HarmonicStroke::wang_birch_dickinson(1.0, 0.0);
    let cfg = coarse(stroke, 2400.0).with_grid(96, 72);
    let mut sim = Simulation::new(Body::ellipse(1.0, 0.1).unwrap(), stroke, cfg).unwrap();
    let t = stroke.period();
    sim.run_until(2.0 * t).unwrap();
    let (surface, impulse) = means(&sim, t, 2.0 * t);
    let scale = surface[1].abs();
    assert!(surface[1] > 0.5, "hover makes lift: {surface:?}");
    assert!(
        (surface[1] - impulse[1]).abs() < 0.03 * scale,
        "lift {surface:?} against {impulse:?}"
    );
    // The mean horizontal force is small for a symmetric stroke, so compare
    // the magnitude of the stroke-resolved drag instead.
    let drag = |sim: &Simulation<HarmonicStroke>, use_impulse: bool| {
        let w = sim.history().window(t, 2.0 * t);
        w.iter()
            .filter_map(|x| {
                let f = if use_impulse {
                    x.impulse_force?
                } else {
                    x.force
                };
                Some(-f[0] * stroke.state(x.t).velocity[0].signum())
            })
            .sum::<f64>()
            / w.len() as f64
    };
    let (ds, di) = (drag(&sim, false), drag(&sim, true));
    assert!((ds - di).abs() < 0.03 * ds.abs(), "drag {ds} against {di}");
}

/// The stroke reflected in the vertical axis (x → −x, α → π − α) must give
/// the same lift and the opposite horizontal force at every step: the
/// discretization is symmetric, so only round-off differs.
#[test]
fn mirrored_motion_gives_mirrored_forces() {
    let stroke = HarmonicStroke::wang_birch_dickinson(1.0, 0.3);
    let mirror = move |t: f64| {
        let s = stroke.state(t);
        BodyState {
            position: [-s.position[0], s.position[1]],
            velocity: [-s.velocity[0], s.velocity[1]],
            acceleration: [-s.acceleration[0], s.acceleration[1]],
            angle: std::f64::consts::PI - s.angle,
            angular_velocity: -s.angular_velocity,
            angular_acceleration: -s.angular_acceleration,
        }
    };
    let cfg = coarse(stroke, 1600.0);
    let body = Body::ellipse(1.0, 0.1).unwrap();
    let (mut a, mut b) = (
        Simulation::new(body, stroke, cfg).unwrap(),
        Simulation::new(body, mirror, cfg).unwrap(),
    );
    a.run_until(0.3 * stroke.period()).unwrap();
    b.run_until(0.3 * stroke.period()).unwrap();
    let scale = a
        .history()
        .samples
        .iter()
        .map(|s| s.force[1].abs())
        .fold(0.0, f64::max);
    for (x, y) in a.history().samples.iter().zip(&b.history().samples) {
        assert!(
            (x.force[1] - y.force[1]).abs() < 1e-8 * scale,
            "lift {} vs {}",
            x.force[1],
            y.force[1]
        );
        assert!(
            (x.force[0] + y.force[0]).abs() < 1e-8 * scale,
            "drag {} vs {}",
            x.force[0],
            y.force[0]
        );
        assert!(
            (x.moment + y.moment).abs() < 1e-8 * scale,
            "moment {} vs {}",
            x.moment,
            y.moment
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]
    /// A circle's drag does not depend on the fixed angle its frame is
    /// turned to, nor on the direction it translates in.
    #[test]
    fn circle_forces_do_not_depend_on_orientation(angle in 0.0..std::f64::consts::TAU, heading in 0.0..std::f64::consts::TAU) {
        let cfg = SolverConfig::new(0.02, 0.02).with_grid(32, 32).with_far_radius(10.0);
        let run = |angle: f64, heading: f64| {
            let m = ns2d::Translation { velocity: [heading.cos(), heading.sin()], angle };
            let mut sim = Simulation::new(Body::circle(1.0).unwrap(), m, cfg).unwrap();
            sim.run_until(1.0).unwrap();
            let f = sim.history().samples.last().unwrap().force;
            // The force's components along and across the motion.
            (f[0] * heading.cos() + f[1] * heading.sin(), -f[0] * heading.sin() + f[1] * heading.cos())
        };
        let (d0, l0) = run(0.0, 0.0);
        let (d, l) = run(angle, heading);
        prop_assert!((d - d0).abs() < 2e-3 * d0.abs(), "drag {} against {}", d, d0);
        prop_assert!((l - l0).abs() < 2e-3 * d0.abs(), "side force {} against {}", l, l0);
    }
}

#[test]
fn bad_input_is_refused() {
    let stroke = HarmonicStroke::wang_birch_dickinson(1.0, 0.0);
    let body = Body::ellipse(1.0, 0.1).unwrap();
    let bad = [
        coarse(stroke, 1600.0).with_grid(63, 48),
        coarse(stroke, 1600.0).with_grid(64, 4),
        coarse(stroke, 1600.0).with_far_radius(0.5),
        coarse(stroke, 1600.0).with_time_step(f64::NAN),
        coarse(stroke, 1600.0).with_density(-1.0),
    ];
    for cfg in bad {
        assert!(
            matches!(
                Simulation::new(body, stroke, cfg),
                Err(Ns2dError::InvalidConfig { .. })
            ),
            "{cfg:?}"
        );
    }
    // A time step far above the advective limit is refused, not a NaN.
    let mut sim = Simulation::new(body, stroke, coarse(stroke, 40.0)).unwrap();
    let err = sim.run_until(stroke.period()).unwrap_err();
    assert!(matches!(err, Ns2dError::CourantExceeded { .. }), "{err}");
    // A motion that turns non-finite.
    let broken = |t: f64| BodyState {
        angle: if t > 0.05 { f64::NAN } else { 0.0 },
        ..BodyState::default()
    };
    let mut sim = Simulation::new(body, broken, coarse(stroke, 1600.0)).unwrap();
    assert!(matches!(
        sim.run_until(1.0),
        Err(Ns2dError::NonFiniteMotion { .. })
    ));
    // An initial field after the start.
    let mut sim = Simulation::new(body, stroke, coarse(stroke, 1600.0)).unwrap();
    sim.step().unwrap();
    assert!(matches!(
        sim.set_vorticity(|_, _| 0.0),
        Err(Ns2dError::AlreadyStarted { .. })
    ));
}
