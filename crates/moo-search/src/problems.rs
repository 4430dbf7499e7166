//! Standard test problems with known Pareto fronts (ZDT, DTLZ, BNH, TNK, OSY,
//! two paraboloids) and single-objective checks (Rosenbrock, a constrained
//! quadratic). All minimize. `true_front(n)` samples the analytic front where
//! one is known.

use std::f64::consts::PI;

use crate::problem::{EvalFailure, Evaluation, Problem};

fn box_bounds(n: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    vec![(lo, hi); n]
}

fn linspace(n: usize) -> impl Iterator<Item = f64> {
    let d = (n.max(2) - 1) as f64;
    (0..n.max(2)).map(move |i| i as f64 / d)
}

macro_rules! zdt {
    ($name:ident, $doc:literal) => {
        #[doc = $doc]
        #[derive(Debug, Clone, PartialEq)]
        pub struct $name {
            bounds: Vec<(f64, f64)>,
        }
    };
}

zdt!(
    Zdt1,
    "ZDT1: `n` variables in [0, 1] (standard 30), convex front `f2 = 1 - sqrt(f1)`."
);
zdt!(
    Zdt2,
    "ZDT2: `n` variables in [0, 1] (standard 30), concave front `f2 = 1 - f1^2`."
);
zdt!(
    Zdt3,
    "ZDT3: `n` variables in [0, 1] (standard 30), disconnected front."
);
zdt!(
    Zdt4,
    "ZDT4: `x1` in [0, 1], the others in [-5, 5] (standard n = 10); multimodal, front as ZDT1."
);
zdt!(
    Zdt6,
    "ZDT6: `n` variables in [0, 1] (standard 10), non-uniform concave front."
);

impl Zdt1 {
    /// ZDT1 with `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        Self {
            bounds: box_bounds(n.max(2), 0.0, 1.0),
        }
    }
    /// `n` points of the front.
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        linspace(n).map(|f1| vec![f1, 1.0 - f1.sqrt()]).collect()
    }
}
impl Zdt2 {
    /// ZDT2 with `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        Self {
            bounds: box_bounds(n.max(2), 0.0, 1.0),
        }
    }
    /// `n` points of the front.
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        linspace(n).map(|f1| vec![f1, 1.0 - f1 * f1]).collect()
    }
}
impl Zdt3 {
    /// ZDT3 with `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        Self {
            bounds: box_bounds(n.max(2), 0.0, 1.0),
        }
    }
}
impl Zdt4 {
    /// ZDT4 with `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        let mut bounds = box_bounds(n.max(2), -5.0, 5.0);
        bounds[0] = (0.0, 1.0);
        Self { bounds }
    }
}
impl Zdt6 {
    /// ZDT6 with `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        Self {
            bounds: box_bounds(n.max(2), 0.0, 1.0),
        }
    }
    /// `n` points of the front (`f1` from its minimum 0.2807753191 to 1).
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        let lo = 0.280_775_319_1;
        linspace(n)
            .map(|t| {
                let f1 = lo + t * (1.0 - lo);
                vec![f1, 1.0 - f1 * f1]
            })
            .collect()
    }
}

fn tail_mean(x: &[f64]) -> f64 {
    x[1..].iter().sum::<f64>() / (x.len() - 1) as f64
}

impl Problem for Zdt1 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let g = 1.0 + 9.0 * tail_mean(x);
        Ok(Evaluation::objectives(vec![
            x[0],
            g * (1.0 - (x[0] / g).sqrt()),
        ]))
    }
}
impl Problem for Zdt2 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let g = 1.0 + 9.0 * tail_mean(x);
        Ok(Evaluation::objectives(vec![
            x[0],
            g * (1.0 - (x[0] / g).powi(2)),
        ]))
    }
}
impl Problem for Zdt3 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let g = 1.0 + 9.0 * tail_mean(x);
        let r = x[0] / g;
        Ok(Evaluation::objectives(vec![
            x[0],
            g * (1.0 - r.sqrt() - r * (10.0 * PI * x[0]).sin()),
        ]))
    }
}
impl Problem for Zdt4 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let g = 1.0
            + 10.0 * (x.len() - 1) as f64
            + x[1..]
                .iter()
                .map(|v| v * v - 10.0 * (4.0 * PI * v).cos())
                .sum::<f64>();
        Ok(Evaluation::objectives(vec![
            x[0],
            g * (1.0 - (x[0] / g).sqrt()),
        ]))
    }
}
impl Problem for Zdt6 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let f1 = 1.0 - (-4.0 * x[0]).exp() * (6.0 * PI * x[0]).sin().powi(6);
        let g = 1.0 + 9.0 * tail_mean(x).powf(0.25);
        Ok(Evaluation::objectives(vec![
            f1,
            g * (1.0 - (f1 / g).powi(2)),
        ]))
    }
}

/// DTLZ1 with `m` objectives and `m + k - 1` variables in [0, 1] (standard
/// k = 5); linear front `sum f_i = 0.5`.
#[derive(Debug, Clone, PartialEq)]
pub struct Dtlz1 {
    m: usize,
    bounds: Vec<(f64, f64)>,
}

/// DTLZ2 with `m` objectives and `m + k - 1` variables in [0, 1] (standard
/// k = 10); spherical front `sum f_i^2 = 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct Dtlz2 {
    m: usize,
    bounds: Vec<(f64, f64)>,
}

impl Dtlz1 {
    /// DTLZ1 with `m >= 2` objectives and `k >= 1` distance variables.
    #[must_use]
    pub fn new(m: usize, k: usize) -> Self {
        let m = m.max(2);
        Self {
            m,
            bounds: box_bounds(m + k.max(1) - 1, 0.0, 1.0),
        }
    }
}
impl Dtlz2 {
    /// DTLZ2 with `m >= 2` objectives and `k >= 1` distance variables.
    #[must_use]
    pub fn new(m: usize, k: usize) -> Self {
        let m = m.max(2);
        Self {
            m,
            bounds: box_bounds(m + k.max(1) - 1, 0.0, 1.0),
        }
    }
    /// Points of the 3-objective front on an `n x n` grid of the two angles.
    #[must_use]
    pub fn true_front_3d(n: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        for a in linspace(n) {
            for b in linspace(n) {
                let (t, p) = (a * PI / 2.0, b * PI / 2.0);
                out.push(vec![t.cos() * p.cos(), t.cos() * p.sin(), t.sin()]);
            }
        }
        out
    }
}

impl Problem for Dtlz1 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        self.m
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let m = self.m;
        let xm = &x[m - 1..];
        let g = 100.0
            * (xm.len() as f64
                + xm.iter()
                    .map(|v| (v - 0.5).powi(2) - (20.0 * PI * (v - 0.5)).cos())
                    .sum::<f64>());
        let f = (0..m)
            .map(|i| {
                let mut v = 0.5 * (1.0 + g);
                for xj in &x[..m - 1 - i] {
                    v *= xj;
                }
                if i > 0 {
                    v *= 1.0 - x[m - 1 - i];
                }
                v
            })
            .collect();
        Ok(Evaluation::objectives(f))
    }
}
impl Problem for Dtlz2 {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        self.m
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let m = self.m;
        let g: f64 = x[m - 1..].iter().map(|v| (v - 0.5).powi(2)).sum();
        let f = (0..m)
            .map(|i| {
                let mut v = 1.0 + g;
                for xj in &x[..m - 1 - i] {
                    v *= (xj * PI / 2.0).cos();
                }
                if i > 0 {
                    v *= (x[m - 1 - i] * PI / 2.0).sin();
                }
                v
            })
            .collect();
        Ok(Evaluation::objectives(f))
    }
}

/// Binh and Korn (BNH): two variables, two constraints.
#[derive(Debug, Clone, PartialEq)]
pub struct Bnh {
    bounds: [(f64, f64); 2],
}
impl Default for Bnh {
    fn default() -> Self {
        Self {
            bounds: [(0.0, 5.0), (0.0, 3.0)],
        }
    }
}
impl Bnh {
    /// `n` points of the front: `x1 = x2` in [0, 3], then `x2 = 3`, `x1` in [3, 5].
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        let f = |x1: f64, x2: f64| {
            vec![
                4.0 * x1 * x1 + 4.0 * x2 * x2,
                (x1 - 5.0).powi(2) + (x2 - 5.0).powi(2),
            ]
        };
        let mut out: Vec<Vec<f64>> = linspace(n).map(|t| f(3.0 * t, 3.0 * t)).collect();
        out.extend(linspace(n).skip(1).map(|t| f(3.0 + 2.0 * t, 3.0)));
        out
    }
}
impl Problem for Bnh {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let (a, b) = (x[0], x[1]);
        Ok(Evaluation::constrained(
            vec![
                4.0 * a * a + 4.0 * b * b,
                (a - 5.0).powi(2) + (b - 5.0).powi(2),
            ],
            vec![
                (a - 5.0).powi(2) + b * b - 25.0,
                7.7 - (a - 8.0).powi(2) - (b + 3.0).powi(2),
            ],
        ))
    }
}

/// Tanaka (TNK): `f = x`, two constraints, a disconnected front on the curve
/// `x1^2 + x2^2 = 1 + 0.1 cos(16 atan(x1/x2))`.
#[derive(Debug, Clone, PartialEq)]
pub struct Tnk {
    bounds: [(f64, f64); 2],
}
impl Default for Tnk {
    fn default() -> Self {
        Self {
            bounds: [(0.0, PI), (0.0, PI)],
        }
    }
}
impl Tnk {
    /// Samples the front: points of the boundary curve `g1 = 0` that satisfy
    /// `g2 <= 0` and are non-dominated among the samples.
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        let cand: Vec<Vec<f64>> = linspace(n)
            .map(|t| {
                let th = t * PI / 2.0;
                let r = (1.0 + 0.1 * (16.0 * th).cos()).sqrt();
                vec![r * th.sin(), r * th.cos()]
            })
            .filter(|p| (p[0] - 0.5).powi(2) + (p[1] - 0.5).powi(2) <= 0.5)
            .collect();
        let keep = crate::indicators::non_dominated_indices(&cand);
        keep.into_iter().map(|i| cand[i].clone()).collect()
    }
}
impl Problem for Tnk {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let (a, b) = (x[0], x[1]);
        // atan(x1/x2) with x2 = 0 is pi/2 (both bounds are non-negative).
        let th = a.atan2(b);
        Ok(Evaluation::constrained(
            vec![a, b],
            vec![
                -a * a - b * b + 1.0 + 0.1 * (16.0 * th).cos(),
                (a - 0.5).powi(2) + (b - 0.5).powi(2) - 0.5,
            ],
        ))
    }
}

/// Osyczka and Kundu (OSY): six variables, six constraints.
#[derive(Debug, Clone, PartialEq)]
pub struct Osy {
    bounds: [(f64, f64); 6],
}
impl Default for Osy {
    fn default() -> Self {
        Self {
            bounds: [
                (0.0, 10.0),
                (0.0, 10.0),
                (1.0, 5.0),
                (0.0, 6.0),
                (1.0, 5.0),
                (0.0, 10.0),
            ],
        }
    }
}
impl Osy {
    /// Samples the front from its five known segments (Deb 2001, OSY):
    /// `x4 = x6 = 0` throughout and
    /// (5, 1, t, 0, 5, 0), (5, 1, t, 0, 1, 0) for t in [1, 5];
    /// (x1, (x1 - 2)/3, 1, 0, 1, 0) for x1 in [4.056, 5];
    /// (0, 2, t, 0, 1, 0) for t in [1, 3.732]; (x1, 2 - x1, 1, 0, 1, 0) for
    /// x1 in [0, 1]. The union is filtered to its non-dominated part.
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        let p = Self::default();
        let mut xs: Vec<[f64; 6]> = Vec::new();
        for t in linspace(n) {
            let a = 1.0 + 4.0 * t;
            xs.push([5.0, 1.0, a, 0.0, 5.0, 0.0]);
            xs.push([5.0, 1.0, a, 0.0, 1.0, 0.0]);
            let x1 = 4.056 + (5.0 - 4.056) * t;
            xs.push([x1, (x1 - 2.0) / 3.0, 1.0, 0.0, 1.0, 0.0]);
            xs.push([0.0, 2.0, 1.0 + 2.732 * t, 0.0, 1.0, 0.0]);
            xs.push([t, 2.0 - t, 1.0, 0.0, 1.0, 0.0]);
        }
        let cand: Vec<Vec<f64>> = xs
            .iter()
            .filter_map(|x| p.evaluate(x).ok()?.objectives)
            .collect();
        let keep = crate::indicators::non_dominated_indices(&cand);
        keep.into_iter().map(|i| cand[i].clone()).collect()
    }
}

impl Problem for Osy {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        6
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let f1 = -(25.0 * (x[0] - 2.0).powi(2)
            + (x[1] - 2.0).powi(2)
            + (x[2] - 1.0).powi(2)
            + (x[3] - 4.0).powi(2)
            + (x[4] - 1.0).powi(2));
        let f2: f64 = x.iter().map(|v| v * v).sum();
        Ok(Evaluation::constrained(
            vec![f1, f2],
            vec![
                2.0 - x[0] - x[1],
                x[0] + x[1] - 6.0,
                x[1] - x[0] - 2.0,
                x[0] - 3.0 * x[1] - 2.0,
                (x[2] - 3.0).powi(2) + x[3] - 4.0,
                4.0 - (x[4] - 3.0).powi(2) - x[5],
            ],
        ))
    }
}

/// Two paraboloids in the plane: `f = (|x - (1,2)|^2, |x + (2,1)|^2)` on
/// `[-5, 5]^2`. The Pareto set is the segment between the two minima, so the
/// front satisfies `sqrt(f1) + sqrt(f2) = sqrt(18)`.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoParaboloids {
    bounds: [(f64, f64); 2],
}
impl Default for TwoParaboloids {
    fn default() -> Self {
        Self {
            bounds: [(-5.0, 5.0), (-5.0, 5.0)],
        }
    }
}
impl TwoParaboloids {
    /// `n` points of the front.
    #[must_use]
    pub fn true_front(n: usize) -> Vec<Vec<f64>> {
        let d = 18f64.sqrt();
        linspace(n)
            .map(|t| vec![(t * d).powi(2), ((1.0 - t) * d).powi(2)])
            .collect()
    }
}
impl Problem for TwoParaboloids {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        Ok(Evaluation::objectives(vec![
            (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2),
            (x[0] + 2.0).powi(2) + (x[1] + 1.0).powi(2),
        ]))
    }
}

/// The Rosenbrock function `sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2` on
/// `[-5, 5]^n`; minimum 0 at `(1, ..., 1)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rosenbrock {
    bounds: Vec<(f64, f64)>,
}
impl Rosenbrock {
    /// Rosenbrock in `n >= 2` variables.
    #[must_use]
    pub fn new(n: usize) -> Self {
        Self {
            bounds: box_bounds(n.max(2), -5.0, 5.0),
        }
    }
}
impl Problem for Rosenbrock {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let f = x
            .windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum();
        Ok(Evaluation::objectives(vec![f]))
    }
}

/// Minimize `(x1 - 2)^2 + (x2 - 1)^2` subject to `x1^2 - x2 <= 0` and
/// `x1 + x2 <= 2` on `[-4, 4]^2`. Both constraints are active at the optimum
/// `(1, 1)` (KKT multipliers 2/3 and 2/3), where `f = 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstrainedQuadratic {
    bounds: [(f64, f64); 2],
}
impl Default for ConstrainedQuadratic {
    fn default() -> Self {
        Self {
            bounds: [(-4.0, 4.0), (-4.0, 4.0)],
        }
    }
}
impl Problem for ConstrainedQuadratic {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn n_constraints(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let g = vec![x[0] * x[0] - x[1], x[0] + x[1] - 2.0];
        if g.iter().any(|&v| v > 0.0) {
            // Like the facade: skip the objective at infeasible points.
            return Ok(Evaluation::infeasible(g));
        }
        Ok(Evaluation::constrained(
            vec![(x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2)],
            g,
        ))
    }
}
