//! From a layout to a `linkage_fem::Mechanism`.

use linkage_fem::{Guide, Mechanism, ModelError};

use super::Topology;
use super::geometry::P2;

impl Topology {
    /// The FEM model of a layout (`nodes[i]` is node i+1, ids 1…n).
    ///
    /// D's ternary rocker is all-revolute, so it is modelled as three trusses
    /// (Rai et al.); C's ternary carries no slider either. K's node 3 slides on
    /// a vertical ground guide and along the ternary link 3-4-5 (the paper's
    /// slider-on-oscillating-ternary element); C's node 5 slides along the
    /// output link 6-5 (zero-axial-stiffness member).
    pub fn mechanism(self, layout: &[P2]) -> Result<Mechanism, ModelError> {
        let mut b = Mechanism::builder();
        for (i, p) in layout.iter().enumerate() {
            b = b.node(i as u32 + 1, p[0], p[1]);
        }
        b = b.ground(1).crank(1, 2).binary(2, 3);
        b = match self {
            Topology::D => b
                .ground(4)
                .ground(7)
                .ternary_truss(3, 4, 5)
                .binary(5, 6)
                .binary(6, 7)
                .output(7, 6),
            Topology::K => b
                .ground(4)
                .ground(7)
                .ground_slider(3, Guide::Vertical)
                .slider_on_ternary(4, 3, 5)
                .binary(5, 6)
                .binary(6, 7)
                .output(7, 6),
            Topology::C => b
                .ground(4)
                .ground(6)
                .ternary_truss(3, 4, 5)
                .slider_on_binary(6, 5)
                .output(6, 5),
        };
        b.build()
    }
}
