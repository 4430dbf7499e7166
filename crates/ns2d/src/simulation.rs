//! The time stepper: advection, diffusion, no-slip and the stream function.
//!
//! No-slip is enforced exactly at every step with an influence matrix: the
//! body row's vorticity at n + 1 is the unknown that makes the relative
//! tangential velocity on the body vanish after the diffusion step and the
//! Poisson solve. Because the grid moves with the body, the map from the
//! body's vorticity to that slip does not change, so it is computed and
//! inverted once (n_theta unit solves) and each step costs two ADI steps
//! and two Poisson solves.

use crate::body::Body;
use crate::config::SolverConfig;
use crate::error::Ns2dError;
use crate::forces::{self, Frame};
use crate::grid::Grid;
use crate::history::{ForceHistory, ForceSample};
use crate::motion::{BodyState, Motion};
use crate::operators::{Operators, advection};
use crate::poisson::Poisson;
use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use realfft::num_complex::Complex64;

/// A running simulation of one body in a prescribed motion.
pub struct Simulation<M: Motion> {
    body: Body,
    motion: M,
    config: SolverConfig,
    grid: Grid,
    poisson: Poisson,
    ops: Operators,
    /// The inverse of the no-slip influence matrix, row-major.
    influence: Vec<f64>,
    t: f64,
    steps: usize,
    state: BodyState,
    omega: Vec<f64>,
    psi: Vec<f64>,
    nonlinear: Vec<f64>,
    /// The advection terms of the last two steps (newest first).
    nonlinear_prev: [Vec<f64>; 2],
    /// How many of them are filled.
    history_len: usize,
    work: Work,
    history: ForceHistory,
    /// The circulation carried out through the outer boundary so far.
    lost_circulation: f64,
    /// The impulse at the last two steps, for its central difference.
    impulse: [Option<Complex64>; 2],
}

/// Scratch arrays, kept so that a step does not allocate.
struct Work {
    rhs: Vec<f64>,
    omega_next: Vec<f64>,
    source: Vec<f64>,
    wall_psi: Vec<f64>,
    wall: Vec<f64>,
    outer: Vec<f64>,
    slip: Vec<f64>,
    /// The far field's stream function −U·(y, −x) + Ω r²/2 at every node
    /// for the step's body state: both Poisson solves of a step use it.
    motion_psi: Vec<f64>,
    /// The wall pressure of the force integration.
    pressure: Vec<f64>,
}

impl<M: Motion> std::fmt::Debug for Simulation<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("body", &self.body)
            .field("config", &self.config)
            .field("t", &self.t)
            .finish_non_exhaustive()
    }
}

impl<M: Motion> Simulation<M> {
    /// A simulation of `body` moving as `motion` from rest at t = 0.
    pub fn new(body: Body, motion: M, config: SolverConfig) -> Result<Self, Ns2dError> {
        config.validate()?;
        let grid = Grid::new(
            &body,
            config.n_theta,
            config.n_mu,
            config.far_radius * body.length(),
        );
        let poisson = Poisson::new(&grid);
        let ops = Operators::new(&grid, config.viscosity, config.time_step);
        let n = grid.len();
        let nt = grid.n_theta;
        let state = motion.state(0.0);
        if !state.is_finite() {
            return Err(Ns2dError::NonFiniteMotion { t: 0.0 });
        }
        let work = Work {
            rhs: vec![0.0; n],
            omega_next: vec![0.0; n],
            source: vec![0.0; n],
            wall_psi: vec![0.0; nt],
            wall: vec![0.0; nt],
            outer: vec![0.0; nt],
            slip: vec![0.0; nt],
            motion_psi: vec![0.0; n],
            pressure: vec![0.0; nt],
        };
        let mut sim = Self {
            body,
            motion,
            config,
            grid,
            poisson,
            ops,
            influence: Vec::new(),
            t: 0.0,
            steps: 0,
            state,
            omega: vec![0.0; n],
            psi: vec![0.0; n],
            nonlinear: vec![0.0; n],
            nonlinear_prev: [vec![0.0; n], vec![0.0; n]],
            history_len: 0,
            work,
            history: ForceHistory::default(),
            impulse: [None, None],
            lost_circulation: 0.0,
        };
        sim.influence = sim.invert_influence()?;
        // The flow at rest but for the body's own motion: the potential
        // flow that slips along the body (the first step's vorticity
        // removes the slip).
        sim.set_motion(&state);
        sim.stream_function();
        Ok(sim)
    }

    /// Start from a given vorticity field instead of rest: `vorticity(x, y)`
    /// at inertial position (x, y). Only before the first step. The field
    /// with the body's own 2Ω must carry no net circulation, since the
    /// outer boundary holds the circulation at infinity at zero.
    pub fn set_vorticity(&mut self, vorticity: impl Fn(f64, f64) -> f64) -> Result<(), Ns2dError> {
        if self.steps > 0 {
            return Err(Ns2dError::AlreadyStarted { t: self.t });
        }
        let centre = Complex64::new(self.state.position[0], self.state.position[1]);
        let rotate = Complex64::from_polar(1.0, self.state.angle);
        for (w, z) in self.omega.iter_mut().zip(&self.grid.z) {
            let x = centre + rotate * z;
            *w = vorticity(x.re, x.im);
        }
        let state = self.state;
        self.set_motion(&state);
        self.stream_function();
        Ok(())
    }

    /// The current time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The grid (node positions in the body frame, metric).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The body.
    pub fn body(&self) -> &Body {
        &self.body
    }

    /// The settings.
    pub fn config(&self) -> &SolverConfig {
        &self.config
    }

    /// The prescribed motion.
    pub fn motion(&self) -> &M {
        &self.motion
    }

    /// The body's current state.
    pub fn body_state(&self) -> BodyState {
        self.state
    }

    /// The absolute vorticity at every node (row-major, body row first).
    pub fn vorticity(&self) -> &[f64] {
        &self.omega
    }

    /// The stream function of the velocity relative to the body.
    pub fn stream_function_values(&self) -> &[f64] {
        &self.psi
    }

    /// Everything recorded so far.
    pub fn history(&self) -> &ForceHistory {
        &self.history
    }

    /// Advance until `t_end` (the last step may end up to one step past it).
    pub fn run_until(&mut self, t_end: f64) -> Result<(), Ns2dError> {
        while self.t < t_end - 0.5 * self.config.time_step {
            self.step()?;
        }
        Ok(())
    }

    /// Advance one time step.
    pub fn step(&mut self) -> Result<&ForceSample, Ns2dError> {
        let dt = self.config.time_step;
        let t_next = self.t + dt;
        let next = self.motion.state(t_next);
        if !next.is_finite() {
            return Err(Ns2dError::NonFiniteMotion { t: t_next });
        }
        let courant = advection(&self.grid, &self.psi, &self.omega, dt, &mut self.nonlinear);
        // From rest the vorticity is zero and advection does nothing: the
        // potential flow's speed at a thin edge does not limit the step.
        if self.steps > 0 && courant > self.config.courant_limit {
            return Err(Ns2dError::CourantExceeded {
                courant,
                limit: self.config.courant_limit,
                t: self.t,
            });
        }
        self.set_motion(&next);
        self.extrapolate_advection();
        self.lost_circulation += dt * self.outflux();
        self.outer_vorticity();
        // Provisional step with no vorticity on the body, then the body
        // vorticity that cancels its slip, then the real step.
        self.work.wall.fill(0.0);
        let mut provisional = std::mem::take(&mut self.work.omega_next);
        self.diffuse_into(&mut provisional);
        std::mem::swap(&mut self.omega, &mut provisional);
        self.stream_function();
        self.body_slip();
        std::mem::swap(&mut self.omega, &mut provisional);
        self.solve_wall_vorticity();
        self.diffuse_into(&mut provisional);
        std::mem::swap(&mut self.omega, &mut provisional);
        self.work.omega_next = provisional;
        self.stream_function();
        // Rotate: this step's term becomes the newest of the two kept.
        self.nonlinear_prev.swap(0, 1);
        std::mem::swap(&mut self.nonlinear, &mut self.nonlinear_prev[0]);
        self.history_len = (self.history_len + 1).min(2);
        self.t = t_next;
        self.steps += 1;
        self.state = next;
        if self.omega.iter().any(|w| !w.is_finite()) {
            return Err(Ns2dError::Diverged { t: self.t });
        }
        self.record(courant);
        Ok(self
            .history
            .samples
            .last()
            .expect("a sample was just recorded"))
    }

    /// One diffusion step of the current ω with the advection in
    /// `work.rhs` and the body and outer values in `work`, into `out`.
    fn diffuse_into(&mut self, out: &mut [f64]) {
        let w = &self.work;
        self.ops
            .diffuse(&self.omega, &w.rhs, &w.wall, &w.outer, out);
    }

    /// The advection term to step with, in `work.rhs`: Adams–Bashforth 3
    /// (Euler, then AB2, on the first two steps). AB3's stability region
    /// holds a stretch of the imaginary axis (|λΔt| < 0.72), where central
    /// advection's eigenvalues lie; AB2's holds none, and under-resolved
    /// flow at Re of a few hundred grew without bound with it at any step
    /// (seen at Re 500, 256 × 160, T/32000).
    fn extrapolate_advection(&mut self) {
        let [b, c] = &self.nonlinear_prev;
        let a = &self.nonlinear;
        match self.history_len {
            0 => self.work.rhs.copy_from_slice(a),
            1 => {
                for ((r, a), b) in self.work.rhs.iter_mut().zip(a).zip(b) {
                    *r = 1.5 * a - 0.5 * b;
                }
            }
            _ => {
                for (((r, a), b), c) in self.work.rhs.iter_mut().zip(a).zip(b).zip(c) {
                    *r = (23.0 * a - 16.0 * b + 5.0 * c) / 12.0;
                }
            }
        }
    }

    /// The outer row's vorticity at n + 1: carried out where the flow leaves
    /// the grid, zero where it enters.
    fn outer_vorticity(&mut self) {
        let (nt, nm) = (self.grid.n_theta, self.grid.n_mu);
        for i in 0..nt {
            let (im, ip) = ((i + nt - 1) % nt, (i + 1) % nt);
            let k = nm * nt;
            let outward = self.psi[k + ip] - self.psi[k + im] > 0.0;
            self.work.outer[i] = if outward { self.omega[k - nt + i] } else { 0.0 };
        }
    }

    /// The vorticity flux out through the outer boundary, ∮ u_μ ω h dθ =
    /// Σ ∂ψ/∂θ ω Δθ (relative velocity: the grid moves with the body).
    fn outflux(&self) -> f64 {
        let (nt, nm) = (self.grid.n_theta, self.grid.n_mu);
        let k = nm * nt;
        (0..nt)
            .map(|i| {
                let (im, ip) = ((i + nt - 1) % nt, (i + 1) % nt);
                0.5 * (self.psi[k + ip] - self.psi[k + im]) * self.omega[k + i]
            })
            .sum()
    }

    /// The far field's stream function for body state `state`, at every
    /// node, into `work.motion_psi`.
    fn set_motion(&mut self, state: &BodyState) {
        let frame = Frame::new(state);
        for (m, z) in self.work.motion_psi.iter_mut().zip(&self.grid.z) {
            *m = frame.motion_stream(*z);
        }
    }

    /// ψ (relative to the body) from the current ω and the body state of
    /// the last [`Self::set_motion`].
    fn stream_function(&mut self) {
        let nt = self.grid.n_theta;
        for ((s, w), m) in self
            .work
            .source
            .iter_mut()
            .zip(&self.omega)
            .zip(&self.grid.metric)
        {
            *s = w * m;
        }
        for (w, m) in self
            .work
            .wall_psi
            .iter_mut()
            .zip(&self.work.motion_psi[..nt])
        {
            *w = -m;
        }
        // The vorticity that has left the grid has taken its circulation
        // with it: what remains inside, and so the circulation round the
        // outer boundary, is minus that (Kelvin). Holding the latter at
        // zero would make the body shed the departed circulation again.
        self.poisson.solve(
            &self.work.source,
            &self.work.wall_psi,
            -self.lost_circulation,
            &mut self.psi,
        );
        for (p, m) in self.psi.iter_mut().zip(&self.work.motion_psi) {
            *p += m;
        }
    }

    /// The relative tangential velocity on the body, as ∂ψ/∂μ there, into
    /// `work.slip`.
    fn body_slip(&mut self) {
        let nt = self.grid.n_theta;
        for i in 0..nt {
            self.work.slip[i] = wall_slope(&self.psi, nt, i, self.grid.d_mu);
        }
    }

    /// The body's vorticity that cancels `work.slip`, into `work.wall`.
    fn solve_wall_vorticity(&mut self) {
        let nt = self.grid.n_theta;
        for (i, w) in self.work.wall.iter_mut().enumerate() {
            let row = &self.influence[i * nt..(i + 1) * nt];
            *w = -row
                .iter()
                .zip(&self.work.slip)
                .map(|(a, b)| a * b)
                .sum::<f64>();
        }
    }

    /// Build and invert the map from the body's vorticity to its slip.
    fn invert_influence(&mut self) -> Result<Vec<f64>, Ns2dError> {
        let nt = self.grid.n_theta;
        let n = self.grid.len();
        let zeros = vec![0.0; n];
        let mut out = vec![0.0; n];
        let mut psi = vec![0.0; n];
        let mut source = vec![0.0; n];
        let wall_psi = vec![0.0; nt];
        let outer = vec![0.0; nt];
        let mut wall = vec![0.0; nt];
        let mut m = Mat::<f64>::zeros(nt, nt);
        for col in 0..nt {
            wall.fill(0.0);
            wall[col] = 1.0;
            self.ops.diffuse(&zeros, &zeros, &wall, &outer, &mut out);
            for ((s, w), g) in source.iter_mut().zip(&out).zip(&self.grid.metric) {
                *s = w * g;
            }
            self.poisson.solve(&source, &wall_psi, 0.0, &mut psi);
            for i in 0..nt {
                m[(i, col)] = wall_slope(&psi, nt, i, self.grid.d_mu);
            }
        }
        let inverse = m.partial_piv_lu().inverse();
        let mut flat = Vec::with_capacity(nt * nt);
        for i in 0..nt {
            for j in 0..nt {
                flat.push(inverse[(i, j)]);
            }
        }
        if flat.iter().any(|v| !v.is_finite()) {
            return Err(Ns2dError::SingularInfluence);
        }
        Ok(flat)
    }

    fn record(&mut self, courant: f64) {
        let rho = self.config.density;
        let loads = forces::surface(
            &self.grid,
            &self.omega,
            &self.state,
            self.config.viscosity,
            rho,
            &mut self.work.pressure,
        );
        let impulse = forces::impulse(&self.grid, &self.omega, &self.state, self.body.area());
        let dt = self.config.time_step;
        if let (Some(prev), Some(last)) = (self.impulse[0], self.history.samples.last_mut()) {
            // The previous sample's impulse force, by a central difference.
            let d = (impulse.value - prev) / (2.0 * dt);
            let a = last_accel(&self.motion, last.t);
            let f = -rho * d + rho * self.body.area() * a;
            last.impulse_force = Some([f.re, f.im]);
        }
        self.impulse = [self.impulse[1], Some(impulse.value)];
        self.history.samples.push(ForceSample {
            t: self.t,
            force: loads.force,
            pressure_force: loads.pressure_force,
            moment: loads.moment,
            impulse_force: None,
            circulation: impulse.circulation + self.lost_circulation,
            courant,
        });
    }
}

/// ∂ψ/∂μ on the body at column i, one-sided and third order: the slip it
/// cancels is then O(Δμ³), which makes the body's vorticity second-order
/// accurate (a second-order slope leaves it first order, as Thom's
/// formula does).
fn wall_slope(psi: &[f64], nt: usize, i: usize, d_mu: f64) -> f64 {
    let p = |j: usize| psi[j * nt + i];
    (-11.0 * p(0) + 18.0 * p(1) - 9.0 * p(2) + 2.0 * p(3)) / (6.0 * d_mu)
}

fn last_accel<M: Motion>(motion: &M, t: f64) -> Complex64 {
    let a = motion.state(t).acceleration;
    Complex64::new(a[0], a[1])
}
