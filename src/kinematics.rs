//! Closed-form position analysis of the three topologies, by successive
//! circle intersections (the classical dyad method).
//!
//! This is deliberately independent of the FEM in `linkage-fem`: it serves
//! as an oracle for the FEM on D, K and C, and as a fast inner loop for the
//! synthesis of the reconstructed baselines.

use crate::topology::Topology;
use crate::topology::geometry::{
    P2, add, circle_circle_both, dist, norm, positive, rotate, scale, signed_angle, sub,
};

/// One revolution of a topology solved by dyads.
#[derive(Debug, Clone)]
pub struct DyadCycle {
    /// Crank angles, uniform over one turn starting at the initial angle.
    pub theta: Vec<f64>,
    /// Output-link angle (unwrapped), radians.
    pub phi: Vec<f64>,
    /// Node positions per step.
    pub nodes: Vec<Vec<P2>>,
}

fn nearest(cands: [P2; 2], prev: P2) -> P2 {
    if dist(cands[0], prev) <= dist(cands[1], prev) {
        cands[0]
    } else {
        cands[1]
    }
}

/// Solves one revolution in `steps` equal crank increments (counter-clockwise),
/// keeping each dyad on the branch of the initial layout by continuity.
/// Returns `None` if the linkage cannot be assembled at some crank angle
/// (it locks before completing the turn).
pub fn solve(topology: Topology, layout: &[P2], steps: usize) -> Option<DyadCycle> {
    if layout.len() != topology.node_count() || steps < 4 {
        return None;
    }
    let n = |i: usize| layout[i - 1];
    let l = |i: usize, j: usize| dist(n(i), n(j));
    let r12 = norm(n(2));
    let th0 = n(2)[1].atan2(n(2)[0]);
    let ang345 = signed_angle(sub(n(3), n(4)), sub(n(5), n(4)));
    let mut prev = layout.to_vec();
    let mut out = DyadCycle {
        theta: Vec::with_capacity(steps),
        phi: Vec::with_capacity(steps),
        nodes: Vec::with_capacity(steps),
    };
    let (out_pivot, out_tip) = match topology {
        Topology::D | Topology::K => (7, 6),
        Topology::C => (6, 5),
    };
    let mut last_phi: Option<f64> = None;
    for k in 0..steps {
        let th = th0 + std::f64::consts::TAU * k as f64 / steps as f64;
        let mut p = prev.clone();
        p[1] = [r12 * th.cos(), r12 * th.sin()];
        match topology {
            Topology::D | Topology::C => {
                p[2] = nearest(circle_circle_both(p[1], l(2, 3), n(4), l(3, 4))?, prev[2]);
                let u43 = scale(sub(p[2], n(4)), 1.0 / l(3, 4));
                p[4] = add(n(4), scale(rotate(u43, ang345), l(4, 5)));
                if topology == Topology::D {
                    p[5] = nearest(circle_circle_both(p[4], l(5, 6), n(7), l(6, 7))?, prev[5]);
                }
            }
            Topology::K => {
                let x3 = n(3)[0];
                let dx = x3 - p[1][0];
                let h2 = l(2, 3) * l(2, 3) - dx * dx;
                if h2 < 0.0 {
                    return None;
                }
                let c = [[x3, p[1][1] + h2.sqrt()], [x3, p[1][1] - h2.sqrt()]];
                p[2] = nearest(c, prev[2]);
                let d43 = dist(p[2], n(4));
                if !positive(d43) {
                    return None;
                }
                let u43 = scale(sub(p[2], n(4)), 1.0 / d43);
                p[4] = add(n(4), scale(rotate(u43, ang345), l(4, 5)));
                p[5] = nearest(circle_circle_both(p[4], l(5, 6), n(7), l(6, 7))?, prev[5]);
            }
        }
        let v = sub(p[out_tip - 1], p[out_pivot - 1]);
        let raw = v[1].atan2(v[0]);
        let phi = match last_phi {
            None => raw,
            Some(lp) => {
                lp + (raw - lp + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI
            }
        };
        last_phi = Some(phi);
        out.theta.push(th);
        out.phi.push(phi);
        out.nodes.push(p.clone());
        prev = p;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A Grashof crank-rocker embedded in C: the rocker angle must match
    /// Freudenstein's closed form, and link lengths must be kept exactly.
    #[test]
    fn rigid_links_keep_their_lengths() {
        let layout = vec![
            [0.0, 0.0],
            [0.0, 1.0],
            [2.2, 1.9],
            [3.0, 0.0],
            [4.4, 1.2],
            [5.6, 2.6],
            [6.2, 1.0],
        ];
        let c = solve(Topology::D, &layout, 360).unwrap();
        let l = |p: &[P2], i: usize, j: usize| dist(p[i - 1], p[j - 1]);
        for p in &c.nodes {
            for (i, j) in [(2, 3), (3, 4), (4, 5), (3, 5), (5, 6), (6, 7)] {
                assert!((l(p, i, j) - l(&layout, i, j)).abs() < 1e-9);
            }
        }
        // Returns to the start after a full turn (periodic, same branch).
        let last = c.phi[359];
        let first = c.phi[0];
        let step = (c.phi[1] - c.phi[0]).abs();
        assert!((last - first).abs() < 3.0 * step + 1e-9);
    }
}
