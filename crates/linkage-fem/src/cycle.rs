//! The simulated revolution and the quantities derived from it.

use serde::{Deserialize, Serialize};

use crate::criteria::polygon_violation;
use crate::model::NodeId;
use crate::options::CrankDirection;
use crate::spectral;

/// Why a cycle was classified singular.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum SingularReason {
    /// Newton–Raphson did not reach the residual floor within the iteration cap.
    NewtonDivergence,
    /// A pivot of the tangent stiffness vanished (dead point, lost constraint).
    SingularTangent,
    /// The force transmissivity index fell below `SimOptions::min_fti`.
    FtiVanishes,
    /// A rigid link length or ternary angle drifted beyond `SimOptions::max_length_drift`.
    LengthDrift,
    /// The configuration jumped to another assembly branch (or did not close after a turn).
    BranchJump,
    /// The crank could not follow its spring (the loop cannot close further).
    CrankStall,
}

/// Classification of a simulated revolution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Outcome {
    /// A full, regular revolution with exactly two output reversals.
    Ok,
    /// The simulation stopped at `at_step` (data hold the steps before it).
    Singular {
        /// Step index (0-based) where the problem occurred.
        at_step: usize,
        /// What went wrong.
        reason: SingularReason,
    },
    /// The output does not oscillate once per turn: it reverses `reversals`
    /// times (more than two, or zero for a rotating output).
    Defective {
        /// Number of output reversals per crank turn.
        reversals: usize,
    },
    /// The mechanism cannot be assembled with its rest lengths.
    CannotAssemble,
}

impl Outcome {
    /// True for [`Outcome::Ok`].
    #[must_use]
    pub fn is_ok(&self) -> bool {
        matches!(self, Outcome::Ok)
    }
}

/// An output stroke reversal (extremum of φ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reversal {
    /// Fractional step index where dφ/dθ = 0 (in `0..M`).
    pub step: f64,
    /// Nominal crank angle there (rad).
    pub crank_angle: f64,
    /// Output angle there (rad).
    pub output_angle: f64,
}

/// Spectral derivatives of φ(θ) on the uniform crank grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Derivatives {
    /// dφ/dθ at each step.
    pub dphi: Vec<f64>,
    /// d²φ/dθ² at each step.
    pub d2phi: Vec<f64>,
}

/// One simulated crank revolution (M steps, step k at θ₀ + kΔθ).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cycle {
    /// Classification.
    pub outcome: Outcome,
    /// Node ids, in the order of each step's block in `positions`.
    pub node_ids: Vec<NodeId>,
    /// Crank direction.
    pub direction: CrankDirection,
    /// Signed crank step Δθ = ±2π/M.
    pub crank_step: f64,
    /// Nominal (uniform) crank angle per step, unwrapped (rad).
    pub crank_angle: Vec<f64>,
    /// Crank angle actually reached per step, from node positions (rad).
    pub crank_angle_actual: Vec<f64>,
    /// Output angle φ re-sampled at the nominal crank angles, unwrapped (rad).
    pub output_angle: Vec<f64>,
    /// Output angle at the actual crank angles, unwrapped (rad).
    pub output_angle_raw: Vec<f64>,
    /// Signed mechanical advantage τ_out/τ_in = dθ/dφ per step (at the actual
    /// crank angle; ±∞ on a sample that falls exactly on a reversal).
    pub ma: Vec<f64>,
    /// Effective force ratio sin γ at the output per step.
    pub efr: Vec<f64>,
    /// Force transmissivity index |MA · EFR| per step.
    pub fti: Vec<f64>,
    /// Node positions, step-major: `positions[k * n + i]` is node `node_ids[i]`
    /// at step k (the converged configuration, i.e. at `crank_angle_actual[k]`).
    pub positions: Vec<[f64; 2]>,
    /// Output angle after the full turn (equals `output_angle_raw[0]` + 2π·winding).
    pub closure_output_angle: f64,
    /// Total Newton iterations.
    pub newton_iterations: usize,
    /// Largest relative rigid-length / ternary-angle drift seen.
    pub max_length_drift: f64,
    /// Largest crank lag |θ_actual − θ_nominal| seen (rad).
    pub max_crank_lag: f64,
}

/// Hysteresis below which output wiggles are not counted as reversals (rad).
const REVERSAL_HYSTERESIS: f64 = 1e-7;

impl Cycle {
    pub(crate) fn with_capacity(ids: &[NodeId], m: usize, direction: CrankDirection) -> Self {
        let v = || Vec::with_capacity(m);
        Cycle {
            outcome: Outcome::Ok,
            node_ids: ids.to_vec(),
            direction,
            crank_step: 0.0,
            crank_angle: v(),
            crank_angle_actual: v(),
            output_angle: v(),
            output_angle_raw: v(),
            ma: v(),
            efr: v(),
            fti: v(),
            positions: Vec::with_capacity(m * ids.len()),
            closure_output_angle: f64::NAN,
            newton_iterations: 0,
            max_length_drift: 0.0,
            max_crank_lag: 0.0,
        }
    }

    /// Number of completed steps.
    #[must_use]
    pub fn len(&self) -> usize {
        self.crank_angle.len()
    }

    /// True when no step completed.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.crank_angle.is_empty()
    }

    /// Positions of all nodes at step `k`.
    #[must_use]
    pub fn positions_at(&self, k: usize) -> Option<&[[f64; 2]]> {
        let n = self.node_ids.len();
        self.positions.get(k * n..(k + 1) * n)
    }

    /// Position of node `id` at step `k`.
    #[must_use]
    pub fn node_position(&self, id: NodeId, k: usize) -> Option<[f64; 2]> {
        let i = self.node_ids.iter().position(|&x| x == id)?;
        self.positions_at(k).map(|p| p[i])
    }

    /// Critical (minimum) FTI over the cycle; `None` when empty.
    #[must_use]
    pub fn fti_cr(&self) -> Option<f64> {
        self.fti.iter().copied().reduce(f64::min)
    }

    /// Sample indices of output extrema, counted with a small hysteresis over the periodic sequence.
    #[must_use]
    pub fn extremum_steps(&self) -> Vec<usize> {
        let phi = &self.output_angle;
        let m = phi.len();
        if m < 3 {
            return Vec::new();
        }
        // A rotating output never reverses.
        let winding = self.closure_output_angle - self.output_angle_raw[0];
        if winding.abs() > std::f64::consts::PI {
            return Vec::new();
        }
        let start = (0..m)
            .reduce(|a, b| if phi[b] > phi[a] { b } else { a })
            .unwrap_or(0);
        let mut out = vec![start];
        let mut rising = false;
        let mut ext = start;
        for s in 1..=m {
            let i = (start + s) % m;
            if rising {
                if phi[i] > phi[ext] {
                    ext = i;
                } else if phi[ext] - phi[i] > REVERSAL_HYSTERESIS {
                    out.push(ext);
                    rising = false;
                    ext = i;
                }
            } else if phi[i] < phi[ext] {
                ext = i;
            } else if phi[i] - phi[ext] > REVERSAL_HYSTERESIS {
                out.push(ext);
                rising = true;
                ext = i;
            }
        }
        // The walk ends back at the global maximum, already listed.
        if out.len() > 1 && out.last() == Some(&start) {
            out.pop();
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Number of output reversals per revolution.
    #[must_use]
    pub fn reversal_count(&self) -> usize {
        self.extremum_steps().len()
    }

    pub(crate) fn classify(&mut self) {
        let r = self.reversal_count();
        if r != 2 {
            self.outcome = Outcome::Defective { reversals: r };
        }
    }

    /// Stroke reversals in step order, refined between samples by cubic
    /// Hermite interpolation with the exact slope dφ/dθ = 1/MA.
    #[must_use]
    pub fn reversals(&self) -> Vec<Reversal> {
        let m = self.len();
        let h = self.crank_step;
        let slope = |k: usize| {
            let ma = self.ma[k % m];
            if ma.is_finite() && ma != 0.0 {
                h / ma
            } else {
                0.0
            }
        };
        let phi = |k: usize| {
            let w = (k / m) as f64 * (self.closure_output_angle - self.output_angle_raw[0]);
            self.output_angle[k % m] + w
        };
        let mut out = Vec::new();
        for e in self.extremum_steps() {
            let mut best = Reversal {
                step: e as f64,
                crank_angle: self.crank_angle[0] + h * e as f64,
                output_angle: self.output_angle[e],
            };
            for a in [e + m - 1, e + m] {
                let (y0, y1, d0, d1) = (phi(a), phi(a + 1), slope(a), slope(a + 1));
                if d0 * d1 > 0.0 || (d0 == 0.0 && d1 == 0.0) {
                    continue;
                }
                // Hermite derivative is quadratic in t: solve H'(t) = 0 on [0, 1].
                let qa = 6.0 * (y0 - y1) + 3.0 * (d0 + d1);
                let qb = 6.0 * (y1 - y0) - 4.0 * d0 - 2.0 * d1;
                let qc = d0;
                let t = solve_unit_quadratic(qa, qb, qc);
                if let Some(t) = t {
                    let (t2, t3) = (t * t, t * t * t);
                    let y = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
                        + (t3 - 2.0 * t2 + t) * d0
                        + (-2.0 * t3 + 3.0 * t2) * y1
                        + (t3 - t2) * d1;
                    let step = (a as f64 - m as f64 + t).rem_euclid(m as f64);
                    best = Reversal {
                        step,
                        crank_angle: self.crank_angle[0] + h * step,
                        output_angle: y,
                    };
                    break;
                }
            }
            out.push(best);
        }
        out.sort_by(|a, b| a.step.total_cmp(&b.step));
        out
    }

    /// Amplitude φ₀ (rad): the smaller of the sweeps of the first two
    /// half-cycles, the first (the downstroke) starting at the first reversal
    /// at or after the start of the cycle. `None` with fewer than two reversals.
    #[must_use]
    pub fn amplitude(&self) -> Option<f64> {
        let r = self.reversals();
        if r.len() < 2 {
            return None;
        }
        let s1 = (r[1].output_angle - r[0].output_angle).abs();
        let s2 = (r[2 % r.len()].output_angle - r[1].output_angle).abs();
        Some(s1.min(s2))
    }

    /// Quick-return ratio measured from the simulated reversals: crank angle
    /// of the downstroke over that of the upstroke. `None` unless exactly two reversals.
    #[must_use]
    pub fn qrr(&self) -> Option<f64> {
        let r = self.reversals();
        if r.len() != 2 {
            return None;
        }
        let down = (r[1].step - r[0].step) * self.crank_step.abs();
        Some(down / (std::f64::consts::TAU - down))
    }

    /// dφ/dθ and d²φ/dθ² at every step by periodic spectral differentiation
    /// of the uniform-grid output angle (a rotating output's linear part is
    /// handled exactly). `None` unless the cycle is complete.
    #[must_use]
    pub fn derivatives(&self) -> Option<Derivatives> {
        let m = self.len();
        if m < 4 || !self.closure_output_angle.is_finite() {
            return None;
        }
        let trend = (self.closure_output_angle - self.output_angle_raw[0]) / m as f64;
        let f: Vec<f64> = self
            .output_angle
            .iter()
            .enumerate()
            .map(|(k, v)| v - trend * k as f64)
            .collect();
        let (d1, d2) = spectral::periodic_derivatives(&f);
        let h = self.crank_step;
        Some(Derivatives {
            dphi: d1.iter().map(|v| (v + trend) / h).collect(),
            d2phi: d2.iter().map(|v| v / (h * h)).collect(),
        })
    }

    /// Largest distance by which any node leaves the polygon over the cycle
    /// (0 when all stay inside or on the boundary).
    #[must_use]
    pub fn box_violation(&self, polygon: &[[f64; 2]]) -> f64 {
        polygon_violation(polygon, &self.positions)
    }
}

/// Root of `a t² + b t + c` in [0, 1] (the one nearest the middle if two).
fn solve_unit_quadratic(a: f64, b: f64, c: f64) -> Option<f64> {
    let inside = |t: f64| (-1e-12..=1.0 + 1e-12).contains(&t);
    if a.abs() < 1e-14 * (b.abs() + c.abs()) {
        if b == 0.0 {
            return None;
        }
        let t = -c / b;
        return inside(t).then_some(t.clamp(0.0, 1.0));
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let q = -0.5 * (b + b.signum() * sq);
    let mut roots = [q / a, if q != 0.0 { c / q } else { f64::NAN }];
    roots.sort_by(|x, y| (x - 0.5).abs().total_cmp(&(y - 0.5).abs()));
    roots
        .into_iter()
        .find(|t| inside(*t))
        .map(|t| t.clamp(0.0, 1.0))
}
