//! An exact unsteady Navier–Stokes solution around a rotating cylinder.
//!
//! The zero-circulation Taylor vortex, v_θ = K r τ⁻² e^{−r²/4ντ} (τ = t + τ₀),
//! solves the full equations everywhere. Outside a cylinder of radius R
//! that turns at Ω(t) = v_θ(R, t)/R it is the flow, so the solver started
//! from it must follow it: this checks diffusion, the no-slip influence
//! matrix, the rotating frame's stream function and the wall shear.

use ns2d::{Body, BodyState, Simulation, SolverConfig};

const NU: f64 = 0.05;
const TAU0: f64 = 2.0;
const R: f64 = 0.5;

fn speed(r: f64, tau: f64) -> f64 {
    r / (tau * tau) * (-r * r / (4.0 * NU * tau)).exp()
}

fn vorticity(r: f64, tau: f64) -> f64 {
    (2.0 - r * r / (2.0 * NU * tau)) / (tau * tau) * (-r * r / (4.0 * NU * tau)).exp()
}

fn rate(t: f64) -> f64 {
    speed(R, t + TAU0) / R
}

fn motion(t: f64) -> BodyState {
    let h = 1e-5;
    // The angle by Simpson's rule (it only orients the output).
    let n = 64;
    let angle = (0..n).fold(0.0, |a, k| {
        let (t0, t1) = (t * k as f64 / n as f64, t * (k + 1) as f64 / n as f64);
        a + (t1 - t0) / 6.0 * (rate(t0) + 4.0 * rate(0.5 * (t0 + t1)) + rate(t1))
    });
    BodyState {
        angle,
        angular_velocity: rate(t),
        angular_acceleration: (rate(t + h) - rate((t - h).max(0.0))) / (t + h - (t - h).max(0.0)),
        ..BodyState::default()
    }
}

/// Largest vorticity error over the field (relative to the field's
/// largest value) and relative torque error, at t = 1.
fn errors(n_mu: usize, steps: usize) -> (f64, f64) {
    let t_end = 1.0;
    let cfg = SolverConfig::new(NU, t_end / steps as f64)
        .with_grid(16, n_mu)
        .with_far_radius(8.0);
    let mut sim = Simulation::new(Body::circle(2.0 * R).unwrap(), motion, cfg).unwrap();
    sim.set_vorticity(|x, y| vorticity(x.hypot(y), TAU0))
        .unwrap();
    sim.run_until(t_end).unwrap();
    let tau = sim.time() + TAU0;
    let grid = sim.grid();
    let (mut worst, mut scale): (f64, f64) = (0.0, 0.0);
    for j in 0..=grid.n_mu {
        for i in 0..grid.n_theta {
            let p = grid.position(j, i);
            let exact = vorticity(p[0].hypot(p[1]), tau);
            worst = worst.max((sim.vorticity()[grid.at(j, i)] - exact).abs());
            scale = scale.max(exact.abs());
        }
    }
    // Torque of the wall shear μ r ∂(v/r)/∂r over the circumference.
    let shear = -NU * R * R / (2.0 * NU * tau.powi(3)) * (-R * R / (4.0 * NU * tau)).exp();
    let torque = std::f64::consts::TAU * R * R * shear;
    let moment = sim.history().samples.last().unwrap().moment;
    (worst / scale, (moment - torque).abs() / torque.abs())
}

/// Second order in space and first in time (the body's vorticity is
/// implicit Euler): refining the grid 2× with the time step 4× cuts the
/// error 4×.
#[test]
fn follows_the_taylor_vortex_at_second_order_in_space() {
    let (w1, m1) = errors(48, 200);
    let (w2, m2) = errors(96, 800);
    assert!(
        w1 < 3e-3 && m1 < 3e-3,
        "coarse errors: vorticity {w1}, torque {m1}"
    );
    let (ow, om) = ((w1 / w2).log2(), (m1 / m2).log2());
    assert!(ow > 1.8, "vorticity order {ow} ({w1} → {w2})");
    assert!(om > 1.8, "torque order {om} ({m1} → {m2})");
}
