//! The paper's three mechanism topologies (REFERENCE §5) and their design
//! vectors.
//!
//! Node numbers follow the paper (node 1 is the crank pivot at the origin,
//! node 2 the crank tip at unit distance); in code, `nodes[i]` is node `i+1`.

pub mod geometry;
mod mechanism;
mod sobol_vector;

pub use geometry::P2;
pub use sobol_vector::AssemblyFailure;

use serde::{Deserialize, Serialize};

/// A mechanism topology from the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Topology {
    /// Deng et al. 2021 six-bar: crank 1-2, coupler 2-3, ternary rocker 3-4-5
    /// about ground 4, coupler 5-6, output rocker 6-7 about ground 7.
    D,
    /// Karásek et al. 2014 (Colibri): crank 1-2 and rod 2-3 drive node 3 on a
    /// vertical ground guide; node 3 also slides on the ternary link 3-4-5
    /// oscillating about ground 4; coupler 5-6, output 6-7 about ground 7.
    K,
    /// Coleman et al. 2017: crank-rocker 1-2-3-4 with ternary rocker 3-4-5
    /// about ground 4; node 5 slides on the oscillating output link 5-6
    /// pivoted at ground 6.
    C,
}

impl Topology {
    /// All three, in the paper's order.
    pub const ALL: [Topology; 3] = [Topology::D, Topology::K, Topology::C];

    /// Short name ("D", "K", "C").
    pub fn label(self) -> &'static str {
        match self {
            Topology::D => "D",
            Topology::K => "K",
            Topology::C => "C",
        }
    }

    /// Long name with the source.
    pub fn title(self) -> &'static str {
        match self {
            Topology::D => "D (Deng et al. 2021 six-bar)",
            Topology::K => "K (Karásek et al. 2014 crank-slider)",
            Topology::C => "C (Coleman et al. 2017 slotted six-bar)",
        }
    }

    /// Number of revolute nodes n.
    pub fn node_count(self) -> usize {
        match self {
            Topology::D | Topology::K => 7,
            Topology::C => 6,
        }
    }

    /// Number of design variables: 2n−4, or 2n−5 for the crank-slider K
    /// (node 3 is held on the guide x = 0).
    pub fn design_len(self) -> usize {
        match self {
            Topology::K => 2 * self.node_count() - 5,
            _ => 2 * self.node_count() - 4,
        }
    }

    /// Largest allowed link/crank ratio r_max (paper §Optimization constraints).
    pub fn r_max(self) -> f64 {
        match self {
            Topology::D => 5.0,
            Topology::K => 7.0,
            Topology::C => 12.0,
        }
    }

    /// The amplitude the existing design produces (paper): 125°, 120°, 121°.
    pub fn phi0_target_deg(self) -> f64 {
        match self {
            Topology::D => 125.0,
            Topology::K => 120.0,
            Topology::C => 121.0,
        }
    }

    /// Node pairs to draw as links (including the slots' guide members).
    pub fn drawing_links(self) -> Vec<(usize, usize)> {
        let v: &[(usize, usize)] = match self {
            Topology::D => &[(1, 2), (2, 3), (3, 4), (4, 5), (3, 5), (5, 6), (6, 7)],
            Topology::K => &[(1, 2), (2, 3), (3, 4), (4, 5), (5, 6), (6, 7)],
            Topology::C => &[(1, 2), (2, 3), (3, 4), (4, 5), (3, 5), (5, 6)],
        };
        v.iter().map(|&(a, b)| (a - 1, b - 1)).collect()
    }

    /// The design vector of a layout: coordinates of nodes 3…n (for K only
    /// y3 of node 3, since x3 = x1 = 0).
    pub fn design_from_layout(self, nodes: &[P2]) -> Vec<f64> {
        let mut x = Vec::with_capacity(self.design_len());
        for (i, p) in nodes.iter().enumerate().skip(2) {
            if self == Topology::K && i == 2 {
                x.push(p[1]);
            } else {
                x.extend_from_slice(p);
            }
        }
        x
    }

    /// The layout of a design vector, with the unit crank at `crank_angle`
    /// (radians from +x).
    pub fn layout_from_design(self, x: &[f64], crank_angle: f64) -> Vec<P2> {
        let mut nodes = Vec::with_capacity(self.node_count());
        nodes.push([0.0, 0.0]);
        nodes.push([crank_angle.cos(), crank_angle.sin()]);
        let mut rest = x;
        if self == Topology::K {
            nodes.push([0.0, x[0]]);
            rest = &x[1..];
        }
        for c in rest.chunks_exact(2) {
            nodes.push([c[0], c[1]]);
        }
        nodes
    }
}

impl std::fmt::Display for Topology {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

impl std::str::FromStr for Topology {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim().to_ascii_uppercase().as_str() {
            "D" => Ok(Topology::D),
            "K" => Ok(Topology::K),
            "C" => Ok(Topology::C),
            other => Err(format!("unknown topology `{other}` (expected D, K or C)")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::geometry::dist;
    use super::*;

    fn sample(t: Topology) -> Vec<P2> {
        match t {
            Topology::D => vec![
                [0.0, 0.0],
                [0.0, 1.0],
                [2.2, 1.9],
                [3.0, 0.0],
                [4.4, 1.2],
                [5.6, 2.6],
                [6.2, 1.0],
            ],
            Topology::K => vec![
                [0.0, 0.0],
                [0.0, 1.0],
                [0.0, 3.5],
                [2.0, 4.0],
                [3.2, 5.5],
                [4.5, 4.6],
                [4.0, 3.0],
            ],
            Topology::C => vec![
                [0.0, 0.0],
                [0.0, 1.0],
                [2.2, 1.9],
                [3.0, 0.0],
                [4.0, 2.0],
                [6.0, 1.0],
            ],
        }
    }

    #[test]
    fn design_vector_round_trip() {
        for t in Topology::ALL {
            let nodes = sample(t);
            let x = t.design_from_layout(&nodes);
            assert_eq!(x.len(), t.design_len());
            let back = t.layout_from_design(&x, std::f64::consts::FRAC_PI_2);
            for (a, b) in nodes.iter().zip(&back) {
                assert!(dist(*a, *b) < 1e-12, "{t}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn tolerance_vector_rebuilds_the_nominal_layout() {
        for t in Topology::ALL {
            let nodes = sample(t);
            let v = t.tolerance_vector(&nodes);
            assert_eq!(v.len(), t.tolerance_names().len());
            let back = t.layout_from_tolerance_vector(&v, &nodes).unwrap();
            for (a, b) in nodes.iter().zip(&back) {
                assert!(dist(*a, *b) < 1e-9, "{t}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn perturbed_vectors_keep_the_perturbed_lengths() {
        let t = Topology::D;
        let nodes = sample(t);
        let mut v = t.tolerance_vector(&nodes);
        v[1] += 0.05; // l23
        v[5] -= 0.05; // l56
        let p = t.layout_from_tolerance_vector(&v, &nodes).unwrap();
        assert!((dist(p[1], p[2]) - v[1]).abs() < 1e-12);
        assert!((dist(p[4], p[5]) - v[5]).abs() < 1e-12);
        let w = t.tolerance_vector(&p);
        for (a, b) in v.iter().zip(&w) {
            assert!((a - b).abs() < 1e-9);
        }
    }

    #[test]
    fn impossible_vectors_are_classified() {
        let t = Topology::C;
        let nodes = sample(t);
        let mut v = t.tolerance_vector(&nodes);
        v[1] = 0.01; // coupler far too short to reach the rocker
        assert_eq!(
            t.layout_from_tolerance_vector(&v, &nodes),
            Err(AssemblyFailure::LinksDoNotMeet { node: 3 })
        );
        assert_eq!(
            t.layout_from_tolerance_vector(&v[..3], &nodes),
            Err(AssemblyFailure::BadVector)
        );
    }

    #[test]
    fn angle_band_follows_the_third_side_rule() {
        let t = Topology::D;
        let nodes = sample(t);
        let w = t.tolerance_half_widths(&nodes, 0.05);
        let v = t.tolerance_vector(&nodes);
        // Moving ∠345 by the band changes l35 by ≈ t to first order.
        let mut vp = v.clone();
        let last = v.len() - 1;
        vp[last] += w[last];
        let p = t.layout_from_tolerance_vector(&vp, &nodes).unwrap();
        let d35 = dist(p[2], p[4]) - dist(nodes[2], nodes[4]);
        assert!((d35.abs() - 0.05).abs() < 0.005, "Δl35 = {d35}");
    }
}
