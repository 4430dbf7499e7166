//! Forces on the body, two independent ways.
//!
//! **Surface integration.** On a no-slip wall the momentum equation gives
//! the pressure's tangential gradient, ∂p/∂s = −ρ a·ŝ + μ ∂ω/∂n (a is the
//! wall's acceleration), and the shear traction is μ ω_rel (ẑ × n̂), with
//! ω_rel = ω − 2Ω the vorticity relative to the body's rotation. With
//! n̂ ds = dz/dζ dθ this is F' = ∮ (−p + iμω_rel) (dz/dζ) dθ in the body
//! frame.
//!
//! **Impulse.** The fluid's momentum, with the body filled by fluid moving
//! rigidly (vorticity 2Ω), is ρ∫ x × ω dA = −iρ∫ zω dA, so the force on the
//! body is F = −ρ dI/dt + ρ A dU/dt (A the body's area, U its centre's
//! velocity). It uses the whole vorticity field and no wall derivative, so
//! agreement of the two checks the wall treatment and the time stepping.

use crate::grid::Grid;
use crate::motion::BodyState;
use realfft::num_complex::Complex64;

/// Body-frame quantities of a body state.
pub(crate) struct Frame {
    /// e^{−iα}: inertial vectors into the body frame.
    to_body: Complex64,
    /// The centre's velocity in the body frame.
    velocity: Complex64,
    rate: f64,
}

impl Frame {
    pub(crate) fn new(state: &BodyState) -> Self {
        let to_body = Complex64::from_polar(1.0, -state.angle);
        let velocity = to_body * Complex64::new(state.velocity[0], state.velocity[1]);
        Self {
            to_body,
            velocity,
            rate: state.angular_velocity,
        }
    }

    /// The stream function, at body-frame point z, of the far fluid's
    /// velocity relative to the body, −U − Ω ẑ × z.
    pub(crate) fn motion_stream(&self, z: Complex64) -> f64 {
        -self.velocity.re * z.im + self.velocity.im * z.re + 0.5 * self.rate * z.norm_sqr()
    }
}

/// Surface-integrated loads (inertial axes).
pub(crate) struct Loads {
    pub(crate) force: [f64; 2],
    pub(crate) pressure_force: [f64; 2],
    pub(crate) moment: f64,
}

/// Pressure and shear integrated over the body; `p` receives the wall
/// pressure (up to a constant).
pub(crate) fn surface(
    grid: &Grid,
    omega: &[f64],
    state: &BodyState,
    viscosity: f64,
    rho: f64,
    p: &mut [f64],
) -> Loads {
    let nt = grid.n_theta;
    let frame = Frame::new(state);
    let accel = frame.to_body * Complex64::new(state.acceleration[0], state.acceleration[1]);
    let (w, dw) = (state.angular_velocity, state.angular_acceleration);
    let mu = rho * viscosity;
    // ∂p/∂θ at each body node.
    let gradient = |i: usize| {
        let z = grid.z[i];
        let a = accel + Complex64::new(0.0, dw) * z - w * w * z;
        let tangent = Complex64::new(0.0, 1.0) * grid.wall_derivative[i];
        let flux = (-3.0 * omega[i] + 4.0 * omega[nt + i] - omega[2 * nt + i]) / (2.0 * grid.d_mu);
        -rho * (a.conj() * tangent).re + mu * flux
    };
    // p by the trapezoidal rule around the body; the closing mismatch (zero
    // for the exact solution) is spread evenly. `p` is the caller's
    // scratch row (n_theta values), so that a step allocates nothing.
    p[0] = 0.0;
    let g0 = gradient(0);
    let mut prev = g0;
    for i in 1..nt {
        let g = gradient(i);
        p[i] = p[i - 1] + 0.5 * grid.d_theta * (prev + g);
        prev = g;
    }
    let drift = p[nt - 1] + 0.5 * grid.d_theta * (prev + g0);
    let mut force = Complex64::default();
    let mut pressure = Complex64::default();
    let mut moment = 0.0;
    for i in 0..nt {
        let pi = p[i] - drift * i as f64 / nt as f64;
        let f = grid.wall_derivative[i] * grid.d_theta;
        let dp = -pi * f;
        let df = dp + Complex64::new(0.0, mu * (omega[i] - 2.0 * w)) * f;
        pressure += dp;
        force += df;
        moment += (grid.z[i].conj() * df).im;
    }
    let back = frame.to_body.conj();
    let (force, pressure) = (back * force, back * pressure);
    Loads {
        force: [force.re, force.im],
        pressure_force: [pressure.re, pressure.im],
        moment,
    }
}

/// The vorticity's impulse and the total circulation.
pub(crate) struct Impulse {
    pub(crate) value: Complex64,
    pub(crate) circulation: f64,
}

/// I = −i ∫ z ω dA over the fluid and the body (inertial z), with the total
/// circulation Γ (fluid and body's 2ΩA).
pub(crate) fn impulse(grid: &Grid, omega: &[f64], state: &BodyState, area: f64) -> Impulse {
    let nt = grid.n_theta;
    let mut gamma = 0.0;
    let mut moment = Complex64::default();
    for j in 0..=grid.n_mu {
        for i in 0..nt {
            let k = j * nt + i;
            let dw = omega[k] * grid.area_weight(j, i);
            gamma += dw;
            moment += grid.z[k] * dw;
        }
    }
    let total = gamma + 2.0 * state.angular_velocity * area;
    let centre = Complex64::new(state.position[0], state.position[1]);
    let rotate = Complex64::from_polar(1.0, state.angle);
    let value = Complex64::new(0.0, -1.0) * (centre * total + rotate * moment);
    Impulse {
        value,
        circulation: total,
    }
}
