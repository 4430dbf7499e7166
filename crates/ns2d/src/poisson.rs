//! The stream function from the vorticity: ∂²_μψ + ∂²_θψ = −Sω.
//!
//! Second-order differences in both directions. Real FFTs along θ turn the
//! periodic difference operator into its eigenvalues λ_k = (2 − 2 cos kΔθ)/Δθ²,
//! leaving one tridiagonal system in μ per mode. The body row carries the
//! Dirichlet data; beyond the outer row the vorticity is taken to vanish,
//! where the discrete harmonic modes decay as ψ_{j+1} = ρ_k ψ_j with
//! ρ_k + 1/ρ_k = 2 + λ_k Δμ² (ρ_0 = 1: no circulation at infinity). That
//! last row is therefore exact for the difference equations, not a
//! truncation of the domain.

use crate::grid::Grid;
use crate::tridiag::Lanes;
use realfft::num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::Arc;

/// A factored Poisson solver for one grid.
pub(crate) struct Poisson {
    n_theta: usize,
    n_mu: usize,
    modes: usize,
    d_mu2: f64,
    decay: Vec<f64>,
    system: Lanes,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
    row: Vec<f64>,
    spectrum: Vec<Complex64>,
    wall: Vec<Complex64>,
    buffer: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// Mode 0's step from the last interior row to the outer row.
    outer_step: f64,
}

impl std::fmt::Debug for Poisson {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Poisson")
            .field("n_theta", &self.n_theta)
            .field("n_mu", &self.n_mu)
            .finish()
    }
}

impl Poisson {
    /// Factor the solver for `grid` (n_theta even, n_mu ≥ 3).
    pub(crate) fn new(grid: &Grid) -> Self {
        let (nt, nm) = (grid.n_theta, grid.n_mu);
        let modes = nt / 2 + 1;
        let d_mu2 = grid.d_mu * grid.d_mu;
        let sigma: Vec<f64> = (0..modes)
            .map(|k| {
                let kt = k as f64 * grid.d_theta;
                (2.0 - 2.0 * kt.cos()) / (grid.d_theta * grid.d_theta) * d_mu2
            })
            .collect();
        let decay: Vec<f64> = sigma
            .iter()
            .map(|s| {
                let b = 2.0 + s;
                // The smaller root of ρ² − bρ + 1 = 0, written to avoid cancellation.
                2.0 / (b + (b * b - 4.0).max(0.0).sqrt())
            })
            .collect();
        let rows = nm - 1;
        let system = Lanes::factor(rows, modes, |j, k| {
            let mut diag = -(2.0 + sigma[k]);
            if j == rows - 1 {
                diag += decay[k];
            }
            (1.0, diag, 1.0)
        });
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(nt);
        let inverse = planner.plan_fft_inverse(nt);
        let scratch_len = forward.get_scratch_len().max(inverse.get_scratch_len());
        Self {
            n_theta: nt,
            n_mu: nm,
            modes,
            d_mu2,
            decay,
            system,
            forward,
            inverse,
            row: vec![0.0; nt],
            spectrum: vec![Complex64::default(); rows * modes],
            wall: vec![Complex64::default(); modes],
            buffer: vec![Complex64::default(); modes],
            outer_step: 0.0,
            scratch: vec![Complex64::default(); scratch_len],
        }
    }

    /// Solve for ψ at every node given S·ω (`source`, all nodes; rows 0 and
    /// n_mu are not used), ψ on the body (`wall`, n_theta values) and the
    /// circulation Γ around the outer boundary (zero until vorticity leaves
    /// the grid: the mean of ∂ψ/∂μ there is −Γ/2π).
    pub(crate) fn solve(
        &mut self,
        source: &[f64],
        wall: &[f64],
        circulation: f64,
        psi: &mut [f64],
    ) {
        let (nt, nm, m) = (self.n_theta, self.n_mu, self.modes);
        self.row.copy_from_slice(wall);
        self.forward
            .process_with_scratch(&mut self.row, &mut self.wall, &mut self.scratch)
            .expect("FFT lengths are fixed at construction");
        for j in 1..nm {
            for (r, s) in self.row.iter_mut().zip(&source[j * nt..(j + 1) * nt]) {
                *r = -self.d_mu2 * s;
            }
            let out = &mut self.spectrum[(j - 1) * m..j * m];
            self.forward
                .process_with_scratch(&mut self.row, out, &mut self.scratch)
                .expect("FFT lengths are fixed at construction");
        }
        for k in 0..m {
            self.spectrum[k] -= self.wall[k];
        }
        // Mode 0 on the outer row: ψ_N = ψ_{N−1} + c (unnormalized).
        let c = -self.d_mu2.sqrt() * nt as f64 * circulation / std::f64::consts::TAU;
        self.spectrum[(nm - 2) * m] -= c;
        self.outer_step = c;
        self.system.solve(&mut self.spectrum);
        psi[..nt].copy_from_slice(wall);
        for j in 1..nm {
            self.inverse_row(j - 1, false, &mut psi[j * nt..(j + 1) * nt]);
        }
        self.inverse_row(nm - 2, true, &mut psi[nm * nt..(nm + 1) * nt]);
    }

    /// ψ of one row from its modes; `outer`: the outer row, whose modes are
    /// the last interior row's times the decay ratios (plus mode 0's step).
    fn inverse_row(&mut self, row: usize, outer: bool, out: &mut [f64]) {
        let m = self.modes;
        let spec = &self.spectrum[row * m..(row + 1) * m];
        self.buffer.copy_from_slice(spec);
        if outer {
            for (b, d) in self.buffer.iter_mut().zip(&self.decay) {
                *b *= *d;
            }
            self.buffer[0] += self.outer_step;
        }
        // The real transform's end modes have no imaginary part.
        self.buffer[0].im = 0.0;
        self.buffer[m - 1].im = 0.0;
        self.inverse
            .process_with_scratch(&mut self.buffer, out, &mut self.scratch)
            .expect("FFT lengths are fixed at construction");
        let norm = 1.0 / self.n_theta as f64;
        for v in out.iter_mut() {
            *v *= norm;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::Body;

    /// Largest error of the solver against ψ = g(μ) cos 3θ, g = (μ−μ₀)² e^{−4(μ−μ₀)²}
    /// plus 0.3 on the body and a decaying harmonic e^{−2(μ−μ₀)} sin 2θ.
    fn error(nt: usize, nm: usize) -> f64 {
        let body = Body::ellipse(1.0, 0.1).unwrap();
        let grid = Grid::new(&body, nt, nm, 10.0);
        let exact = |mu: f64, th: f64| {
            let s = mu - grid.mu0;
            s * s * (-4.0 * s * s).exp() * (3.0 * th).cos()
                + 0.3 * (-2.0 * s).exp() * (2.0 * th).sin()
        };
        // −(ψ_μμ + ψ_θθ) of the exact field (the harmonic part contributes nothing).
        let source = |mu: f64, th: f64| {
            let s = mu - grid.mu0;
            let e = (-4.0 * s * s).exp();
            let g = s * s * e;
            let g2 = e * (2.0 - 40.0 * s * s + 64.0 * s.powi(4));
            -(g2 - 9.0 * g) * (3.0 * th).cos()
        };
        let mut src = vec![0.0; grid.len()];
        let mut wall = vec![0.0; nt];
        for j in 0..=nm {
            for i in 0..nt {
                let (mu, th) = (grid.mu0 + j as f64 * grid.d_mu, i as f64 * grid.d_theta);
                src[grid.at(j, i)] = source(mu, th);
                if j == 0 {
                    wall[i] = exact(mu, th);
                }
            }
        }
        let mut psi = vec![0.0; grid.len()];
        Poisson::new(&grid).solve(&src, &wall, 0.0, &mut psi);
        let mut worst: f64 = 0.0;
        for j in 0..=nm {
            for i in 0..nt {
                let (mu, th) = (grid.mu0 + j as f64 * grid.d_mu, i as f64 * grid.d_theta);
                worst = worst.max((psi[grid.at(j, i)] - exact(mu, th)).abs());
            }
        }
        worst
    }

    #[test]
    fn poisson_converges_at_second_order_to_a_manufactured_solution() {
        let (coarse, fine) = (error(32, 32), error(64, 64));
        assert!(coarse < 2e-2, "coarse error {coarse}");
        let order = (coarse / fine).log2();
        assert!(
            (1.8..2.3).contains(&order),
            "order {order}, errors {coarse} {fine}"
        );
    }
}
