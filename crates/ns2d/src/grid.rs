//! The O-grid: nodes uniform in (μ, θ), so the physical spacing grows
//! exponentially away from the body, and the metric S = |dz/dζ|² at each.
//!
//! Arrays are stored row by row: node (j, i) at `j * n_theta + i`, with
//! j = 0 on the body and j = n_mu on the outer boundary.

use crate::body::Body;
use realfft::num_complex::Complex64;

/// The grid's nodes, metric and body-frame coordinates.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Nodes around the body (the periodic direction).
    pub n_theta: usize,
    /// Intervals from the body to the outer boundary (n_mu + 1 rows).
    pub n_mu: usize,
    /// μ of the body's outline.
    pub mu0: f64,
    /// Spacing in μ.
    pub d_mu: f64,
    /// Spacing in θ (2π / n_theta).
    pub d_theta: f64,
    /// S = |dz/dζ|² at every node.
    pub(crate) metric: Vec<f64>,
    /// Body-frame position of every node.
    pub(crate) z: Vec<Complex64>,
    /// dz/dζ on the body (row 0).
    pub(crate) wall_derivative: Vec<Complex64>,
}

impl Grid {
    /// The grid around `body` out to `far_radius` from its centre.
    pub(crate) fn new(body: &Body, n_theta: usize, n_mu: usize, far_radius: f64) -> Self {
        let mu0 = body.mu0();
        let d_mu = (body.mu_at_radius(far_radius) - mu0) / n_mu as f64;
        let d_theta = std::f64::consts::TAU / n_theta as f64;
        let rows = n_mu + 1;
        let mut metric = Vec::with_capacity(rows * n_theta);
        let mut z = Vec::with_capacity(rows * n_theta);
        for j in 0..rows {
            let mu = mu0 + j as f64 * d_mu;
            for i in 0..n_theta {
                let theta = i as f64 * d_theta;
                metric.push(body.derivative(mu, theta).norm_sqr());
                z.push(body.map(mu, theta));
            }
        }
        let wall_derivative = (0..n_theta)
            .map(|i| body.derivative(mu0, i as f64 * d_theta))
            .collect();
        Self {
            n_theta,
            n_mu,
            mu0,
            d_mu,
            d_theta,
            metric,
            z,
            wall_derivative,
        }
    }

    /// Number of nodes, n_theta × (n_mu + 1).
    pub fn len(&self) -> usize {
        self.n_theta * (self.n_mu + 1)
    }

    /// Whether the grid has no nodes (never, for a built grid).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of node (j, i).
    #[inline]
    pub fn at(&self, j: usize, i: usize) -> usize {
        j * self.n_theta + i
    }

    /// Body-frame position of node (j, i).
    pub fn position(&self, j: usize, i: usize) -> [f64; 2] {
        let z = self.z[self.at(j, i)];
        [z.re, z.im]
    }

    /// The metric S at node (j, i).
    pub fn metric(&self, j: usize, i: usize) -> f64 {
        self.metric[self.at(j, i)]
    }

    /// Quadrature weight of node (j, i) for ∫ f dA: S Δμ Δθ on the rows the
    /// Poisson solve sees (1 to n_mu − 1), zero on the body and outer rows.
    /// These are the weights under which the discrete stream function's
    /// circulation is the enclosed vorticity exactly, so Kelvin's theorem
    /// holds to round-off; trapezoidal weights would count half the body
    /// row's vorticity, which after an impulsive start is large and
    /// belongs to no cell the Poisson solve sees.
    #[inline]
    pub(crate) fn area_weight(&self, j: usize, i: usize) -> f64 {
        let w = if j == 0 || j == self.n_mu { 0.0 } else { 1.0 };
        w * self.metric[self.at(j, i)] * self.d_mu * self.d_theta
    }
}
