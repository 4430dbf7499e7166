//! Reconstruction of the "existing" baselines.
//!
//! The published link lengths of D, K and C are not available (REFERENCE §5),
//! so each baseline is synthesized the way the originals were designed: the
//! output follows a sinusoid of the paper's amplitude, with no quick return,
//! within r_max and Grashof, and with a usable transmission angle in every
//! loop. The result is data labelled "reconstructed baseline"; it is never
//! presented as the published design.

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::kinematics::{self, DyadCycle};
use crate::topology::Topology;
use crate::topology::geometry::{
    P2, add, bounding_rectangle, circle_circle_both, dist, rotate, scale, sub,
};

/// Initial crank angle used for every topology (radians from +x).
pub const CRANK_ANGLE: f64 = 0.0;

/// Grashof offset of the paper (normalized lengths).
pub const GRASHOF_OFFSET: f64 = 0.4;

/// Smallest transmission quality (|sin| of the transmission angle, or its
/// slider analogue) a reconstructed baseline may have anywhere in the cycle:
/// sin 30°. The originals were designed with transmission-angle limits; the
/// exact limits are not published, so this is a documented choice.
pub const MIN_TRANSMISSION: f64 = 0.5;

/// Crank steps used inside the synthesis loop.
const SYNTH_STEPS: usize = 180;

/// Kinematic summary of one revolution, computed from the dyad solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepSummary {
    /// Peak-to-peak output angle (the paper's φ0 for a two-reversal output), degrees.
    pub phi0_deg: f64,
    /// Quick-return ratio measured from the refined output reversals.
    pub qrr: f64,
    /// RMS distance of φ(θ) from its best-fitting first harmonic, degrees.
    pub sinusoid_rms_deg: f64,
    /// Smallest transmission quality over the cycle and over all loops.
    pub min_transmission: f64,
    /// Number of output reversals per crank turn (2 for a usable flapper).
    pub reversals: usize,
}

/// Sub-step location and value of an extremum at sample `k` by a parabola
/// through its neighbours.
fn refine(phi: &[f64], k: usize) -> f64 {
    let m = phi.len();
    let (a, b, c) = (phi[(k + m - 1) % m], phi[k], phi[(k + 1) % m]);
    let den = a - 2.0 * b + c;
    let off = if den.abs() > 1e-300 {
        0.5 * (a - c) / den
    } else {
        0.0
    };
    k as f64 + off.clamp(-0.5, 0.5)
}

/// Summarizes a dyad cycle of `topology` (transmission measured per loop).
pub fn summarize(topology: Topology, cyc: &DyadCycle) -> SweepSummary {
    let phi = &cyc.phi;
    let m = phi.len();
    let (mut kmax, mut kmin) = (0, 0);
    for k in 0..m {
        if phi[k] > phi[kmax] {
            kmax = k;
        }
        if phi[k] < phi[kmin] {
            kmin = k;
        }
    }
    let reversals = (0..m)
        .filter(|&k| {
            let d0 = phi[k] - phi[(k + m - 1) % m];
            let d1 = phi[(k + 1) % m] - phi[k];
            d0 * d1 < 0.0
        })
        .count();
    let t_max = refine(phi, kmax);
    let t_min = refine(phi, kmin);
    let frac = (t_min - t_max).rem_euclid(m as f64) / m as f64;
    let qrr = frac / (1.0 - frac);
    let mean = phi.iter().sum::<f64>() / m as f64;
    let (mut a1, mut b1) = (0.0, 0.0);
    for (k, p) in phi.iter().enumerate() {
        let w = std::f64::consts::TAU * k as f64 / m as f64;
        a1 += 2.0 / m as f64 * (p - mean) * w.cos();
        b1 += 2.0 / m as f64 * (p - mean) * w.sin();
    }
    let rms = (phi
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let w = std::f64::consts::TAU * k as f64 / m as f64;
            let r = p - mean - a1 * w.cos() - b1 * w.sin();
            r * r
        })
        .sum::<f64>()
        / m as f64)
        .sqrt();
    let mut q = f64::INFINITY;
    for p in &cyc.nodes {
        let n = |i: usize| p[i - 1];
        let sin_at = |v: usize, a: usize, b: usize| {
            let (u, w) = (sub(n(a), n(v)), sub(n(b), n(v)));
            (u[0] * w[1] - u[1] * w[0]).abs() / (dist(n(a), n(v)) * dist(n(b), n(v)))
        };
        let cos_at = |v: usize, a: usize, b: usize| {
            let (u, w) = (sub(n(a), n(v)), sub(n(b), n(v)));
            (u[0] * w[0] + u[1] * w[1]).abs() / (dist(n(a), n(v)) * dist(n(b), n(v)))
        };
        let here = match topology {
            // Coupler-rocker angles of the two four-bars.
            Topology::D => sin_at(3, 2, 4).min(sin_at(6, 5, 7)),
            // Crank-rocker angle, and the slot: the normal force on the slot
            // drives node 5 best when the slot is along 4→5.
            Topology::C => sin_at(3, 2, 4).min(cos_at(5, 4, 6)),
            // Rod against the vertical guide, the slot against the guide, and
            // the output four-bar.
            Topology::K => {
                let rod = sub(n(3), n(2));
                let slot = sub(n(3), n(4));
                let rod_q = rod[1].abs() / dist(n(3), n(2));
                let slot_q = slot[0].abs() / dist(n(3), n(4));
                rod_q.min(slot_q).min(sin_at(6, 5, 7))
            }
        };
        q = q.min(here);
    }
    SweepSummary {
        phi0_deg: (phi[kmax] - phi[kmin]).to_degrees(),
        qrr,
        sinusoid_rms_deg: rms.to_degrees(),
        min_transmission: q,
        reversals,
    }
}

/// Every fixed-length link and ground distance the link-ratio constraint covers.
pub fn constrained_lengths(topology: Topology, layout: &[P2]) -> Vec<f64> {
    let n = |i: usize| layout[i - 1];
    let pairs: &[(usize, usize)] = match topology {
        Topology::D => &[
            (1, 2),
            (2, 3),
            (3, 4),
            (4, 1),
            (4, 5),
            (3, 5),
            (5, 6),
            (6, 7),
            (7, 4),
            (7, 1),
        ],
        Topology::K => &[
            (1, 2),
            (2, 3),
            (4, 1),
            (4, 5),
            (5, 6),
            (6, 7),
            (7, 4),
            (7, 1),
        ],
        Topology::C => &[
            (1, 2),
            (2, 3),
            (3, 4),
            (4, 1),
            (4, 5),
            (3, 5),
            (6, 4),
            (6, 1),
        ],
    };
    pairs.iter().map(|&(i, j)| dist(n(i), n(j))).collect()
}

/// The paper's Grashof margin for the crank-rocker input (D, C), read
/// strictly: l12 + 2·max{l23, l34, l41} + offset ≤ l23 + l34 + l41. Positive
/// is a violation. For the crank-slider K the crank must turn fully:
/// l12 + |x3| + offset ≤ l23.
pub fn grashof_violation(topology: Topology, layout: &[P2]) -> f64 {
    let n = |i: usize| layout[i - 1];
    let l12 = dist(n(1), n(2));
    let l23 = dist(n(2), n(3));
    match topology {
        Topology::K => l12 + n(3)[0].abs() + GRASHOF_OFFSET - l23,
        _ => {
            let (l34, l41) = (dist(n(3), n(4)), dist(n(4), n(1)));
            l12 + 2.0 * l23.max(l34).max(l41) + GRASHOF_OFFSET - (l23 + l34 + l41)
        }
    }
}

struct Synthesis {
    topology: Topology,
    target: f64,
}

impl Synthesis {
    fn cost_of(&self, x: &[f64]) -> f64 {
        let t = self.topology;
        let layout = t.layout_from_design(x, CRANK_ANGLE);
        let Some(cyc) = kinematics::solve(t, &layout, SYNTH_STEPS) else {
            return 1e3;
        };
        let s = summarize(t, &cyc);
        let r = t.r_max();
        let mut pen = 0.0;
        for l in constrained_lengths(t, &layout) {
            pen += (1.0 - l).max(0.0).powi(2) + (l - r).max(0.0).powi(2);
        }
        pen += grashof_violation(t, &layout).max(0.0).powi(2);
        pen += (MIN_TRANSMISSION - s.min_transmission).max(0.0).powi(2);
        let amp = (s.phi0_deg - self.target) / self.target;
        let rev = (s.reversals as f64 - 2.0).max(0.0);
        10.0 * amp * amp
            + 50.0 * (s.qrr - 1.0).powi(2)
            + (s.sinusoid_rms_deg / self.target).powi(2)
            + 10.0 * pen
            + rev
    }
}

impl CostFunction for Synthesis {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Self::Param) -> Result<f64, argmin::core::Error> {
        Ok(self.cost_of(x))
    }
}

/// A reconstructed baseline: the layout and what it does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Baseline {
    /// Always "reconstructed baseline" — these are not the published designs.
    pub label: String,
    /// The topology.
    pub topology: Topology,
    /// Initial crank angle (radians).
    pub crank_angle: f64,
    /// Node coordinates at the initial crank angle (crank length 1).
    pub layout: Vec<P2>,
    /// Kinematic summary from the dyad solution.
    pub summary: SweepSummary,
    /// RNG seed of the synthesis that produced it.
    pub seed: u64,
}

/// A random layout built dyad by dyad so that it usually assembles.
fn random_layout(t: Topology, rng: &mut ChaCha8Rng) -> Option<Vec<P2>> {
    let r = t.r_max().min(8.0);
    let p1 = [0.0, 0.0];
    let p2 = [CRANK_ANGLE.cos(), CRANK_ANGLE.sin()];
    let dir = |rng: &mut ChaCha8Rng| {
        let a: f64 = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        [a.cos(), a.sin()]
    };
    let pick = |c: [P2; 2], rng: &mut ChaCha8Rng| if rng.random_bool(0.5) { c[0] } else { c[1] };
    let ternary = |p4: P2, p3: P2, rng: &mut ChaCha8Rng| {
        let ang: f64 = rng.random_range(0.3..2.8) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let l45: f64 = rng.random_range(1.0..r);
        let u = scale(sub(p3, p4), 1.0 / dist(p3, p4));
        add(p4, scale(rotate(u, ang), l45))
    };
    let mut out = Vec::with_capacity(t.node_count());
    match t {
        Topology::D | Topology::C => {
            let d: f64 = rng.random_range(1.5..r);
            let c: f64 = rng.random_range(1.0..r);
            let b2 = 1.0 + d * d - c * c;
            if b2 < 1.0 {
                return None;
            }
            let p4 = scale(dir(rng), d);
            let p3 = pick(circle_circle_both(p2, b2.sqrt(), p4, c)?, rng);
            let p5 = ternary(p4, p3, rng);
            out.extend_from_slice(&[p1, p2, p3, p4, p5]);
            if t == Topology::D {
                let p7 = add(p5, scale(dir(rng), rng.random_range(1.0..r)));
                let l56: f64 = rng.random_range(1.0..r);
                let l67: f64 = rng.random_range(1.0..r);
                let p6 = pick(circle_circle_both(p5, l56, p7, l67)?, rng);
                out.extend_from_slice(&[p6, p7]);
            } else {
                let p6 = add(p5, scale(dir(rng), rng.random_range(1.0..r)));
                out.push(p6);
            }
        }
        Topology::K => {
            let l23: f64 = rng.random_range(1.5..r);
            let h = (l23 * l23 - p2[0] * p2[0]).max(0.0).sqrt();
            let p3 = [0.0, p2[1] + if rng.random_bool(0.5) { h } else { -h }];
            let p4 = add(p3, scale(dir(rng), rng.random_range(1.0..r)));
            let p5 = ternary(p4, p3, rng);
            let p7 = add(p5, scale(dir(rng), rng.random_range(1.0..r)));
            let l56: f64 = rng.random_range(1.0..r);
            let l67: f64 = rng.random_range(1.0..r);
            let p6 = pick(circle_circle_both(p5, l56, p7, l67)?, rng);
            out.extend_from_slice(&[p1, p2, p3, p4, p5, p6, p7]);
        }
    }
    Some(out)
}

/// Budget of a synthesis run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct SynthesisBudget {
    /// Random layouts tried.
    pub samples: usize,
    /// How many of the best are polished.
    pub polish: usize,
    /// Nelder–Mead iterations per polish.
    pub iters: u64,
}

impl Default for SynthesisBudget {
    fn default() -> Self {
        Self {
            samples: 20_000,
            polish: 12,
            iters: 4000,
        }
    }
}

/// Synthesizes a baseline for `topology` (deterministic for a seed).
pub fn synthesize(topology: Topology, seed: u64, budget: SynthesisBudget) -> Option<Baseline> {
    let prob = Synthesis {
        topology,
        target: topology.phi0_target_deg(),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut pool: Vec<(f64, Vec<f64>)> = Vec::new();
    for _ in 0..budget.samples {
        if let Some(layout) = random_layout(topology, &mut rng) {
            let x = topology.design_from_layout(&layout);
            let c = prob.cost_of(&x);
            if c < 1e3 {
                pool.push((c, x));
            }
        }
    }
    pool.sort_by(|a, b| a.0.total_cmp(&b.0));
    pool.truncate(budget.polish.max(1));
    let mut best: Option<(f64, Vec<f64>)> = None;
    for (_, x0) in pool {
        let mut simplex = vec![x0.clone()];
        for i in 0..x0.len() {
            let mut v = x0.clone();
            v[i] += 0.2;
            simplex.push(v);
        }
        let mut x = x0;
        // Restarted Nelder–Mead: a fresh simplex escapes early collapse.
        for _ in 0..3 {
            let solver = NelderMead::new(simplex.clone())
                .with_sd_tolerance(1e-12)
                .ok()?;
            let res = Executor::new(
                Synthesis {
                    topology,
                    target: prob.target,
                },
                solver,
            )
            .configure(|s| s.max_iters(budget.iters))
            .run()
            .ok()?;
            if let Some(p) = res.state().get_best_param() {
                x = p.clone();
            }
            simplex = vec![x.clone()];
            for i in 0..x.len() {
                let mut v = x.clone();
                v[i] += 0.05;
                simplex.push(v);
            }
        }
        let c = prob.cost_of(&x);
        if best.as_ref().is_none_or(|b| c < b.0) {
            best = Some((c, x));
        }
    }
    let (_, x) = best?;
    let layout = topology.layout_from_design(&x, CRANK_ANGLE);
    let cyc = kinematics::solve(topology, &layout, 720)?;
    Some(Baseline {
        label: "reconstructed baseline".into(),
        topology,
        crank_angle: CRANK_ANGLE,
        layout,
        summary: summarize(topology, &cyc),
        seed,
    })
}

/// Margin (crank lengths) by which the box exceeds the baseline's workspace.
pub const BOX_MARGIN: f64 = 1.0;

impl Baseline {
    /// The box constraint of the topology: the rectangle enclosing every node
    /// of this baseline over its cycle, grown by [`BOX_MARGIN`] on each side
    /// (paper: "a rectangular boundary that encloses the workspace and the
    /// mechanism with the existing dimensions").
    pub fn region(&self) -> Vec<P2> {
        let cyc = kinematics::solve(self.topology, &self.layout, 360);
        let swept = cyc.into_iter().flat_map(|c| c.nodes).flatten();
        bounding_rectangle(self.layout.iter().copied().chain(swept), BOX_MARGIN)
    }

    /// Loads the shipped baseline of a topology (`data/baselines/<T>.json`,
    /// compiled into the library).
    pub fn shipped(topology: Topology) -> Self {
        let text = match topology {
            Topology::D => include_str!("../data/baselines/D.json"),
            Topology::K => include_str!("../data/baselines/K.json"),
            Topology::C => include_str!("../data/baselines/C.json"),
        };
        serde_json::from_str(text).unwrap_or_else(|e| {
            // The files are part of the crate; a parse failure is a build defect.
            panic!("shipped baseline {topology} is malformed: {e}")
        })
    }
}
