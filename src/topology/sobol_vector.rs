//! The paper's tolerance vectors (Eq. vectorSobol): the link lengths and the
//! included angle ∠345 a manufacturer controls, and the rebuild of a layout
//! from a perturbed vector.

use super::Topology;
use super::geometry::{
    P2, circle_circle, circle_vertical, dist, included_angle_band, norm, rotate, scale, side,
    signed_angle, sub,
};

/// Why a perturbed linkage cannot be put together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum AssemblyFailure {
    /// Two links that must meet at a node are too short or too long to reach.
    LinksDoNotMeet {
        /// The node (1-based) that could not be placed.
        node: usize,
    },
    /// The vector has the wrong length or a non-finite entry.
    BadVector,
}

impl Topology {
    /// Names of the tolerance-vector entries, in order.
    pub fn tolerance_names(self) -> &'static [&'static str] {
        match self {
            Topology::D => &[
                "l12", "l23", "l34", "l41", "l45", "l56", "l67", "l74", "l71", "ang345",
            ],
            Topology::K => &[
                "l12", "l23", "x3", "x4", "l41", "l45", "l56", "l67", "l74", "l71", "ang345",
            ],
            Topology::C => &["l12", "l23", "l34", "l41", "l45", "l64", "l61", "ang345"],
        }
    }

    /// The tolerance vector of a layout (`nodes[i]` is node i+1). The angle is
    /// the signed angle at node 4 from 4→3 to 4→5, in radians.
    pub fn tolerance_vector(self, nodes: &[P2]) -> Vec<f64> {
        let n = |i: usize| nodes[i - 1];
        let l = |i: usize, j: usize| dist(n(i), n(j));
        let ang = signed_angle(sub(n(3), n(4)), sub(n(5), n(4)));
        match self {
            Topology::D => vec![
                l(1, 2),
                l(2, 3),
                l(3, 4),
                l(4, 1),
                l(4, 5),
                l(5, 6),
                l(6, 7),
                l(7, 4),
                l(7, 1),
                ang,
            ],
            Topology::K => vec![
                l(1, 2),
                l(2, 3),
                n(3)[0],
                n(4)[0],
                l(4, 1),
                l(4, 5),
                l(5, 6),
                l(6, 7),
                l(7, 4),
                l(7, 1),
                ang,
            ],
            Topology::C => vec![
                l(1, 2),
                l(2, 3),
                l(3, 4),
                l(4, 1),
                l(4, 5),
                l(6, 4),
                l(6, 1),
                ang,
            ],
        }
    }

    /// Half-widths of the tolerance band: `t` (crank units) on every length
    /// and coordinate, and on ∠345 the angle change that moves the third side
    /// 3–5 of triangle 3-4-5 by `t`: Δ∠ = t·l35 / (l34·l45·|sin ∠345|)
    /// (REFERENCE §4).
    pub fn tolerance_half_widths(self, nodes: &[P2], t: f64) -> Vec<f64> {
        let v = self.tolerance_vector(nodes);
        let n = |i: usize| nodes[i - 1];
        let (l34, l45) = (dist(n(3), n(4)), dist(n(4), n(5)));
        let ang = *v.last().unwrap_or(&0.0);
        let d_ang = included_angle_band(t, l34, l45, ang);
        let mut w = vec![t; v.len()];
        if let Some(last) = w.last_mut() {
            *last = d_ang;
        }
        w
    }

    /// Rebuilds a layout from a (perturbed) tolerance vector. Branches, the
    /// direction of ground link 1–4 and the crank angle are taken from
    /// `nominal`, so a small perturbation gives a nearby layout.
    pub fn layout_from_tolerance_vector(
        self,
        v: &[f64],
        nominal: &[P2],
    ) -> Result<Vec<P2>, AssemblyFailure> {
        if v.len() != self.tolerance_names().len()
            || nominal.len() != self.node_count()
            || v.iter().any(|x| !x.is_finite())
        {
            return Err(AssemblyFailure::BadVector);
        }
        let nom = |i: usize| nominal[i - 1];
        let fail = |node| AssemblyFailure::LinksDoNotMeet { node };
        let crank_dir = scale(nom(2), 1.0 / norm(nom(2)));
        let dir14 = scale(nom(4), 1.0 / norm(nom(4)));
        let p1 = [0.0, 0.0];
        let mut out = vec![[0.0; 2]; self.node_count()];
        match self {
            Topology::D => {
                let [l12, l23, l34, l41, l45, l56, l67, l74, l71, ang] =
                    <[f64; 10]>::try_from(v).map_err(|_| AssemblyFailure::BadVector)?;
                let p2 = scale(crank_dir, l12);
                let p4 = scale(dir14, l41);
                let p7 =
                    circle_circle(p1, l71, p4, l74, side(p1, nom(4), nom(7))).ok_or(fail(7))?;
                let p3 =
                    circle_circle(p2, l23, p4, l34, side(nom(2), nom(4), nom(3))).ok_or(fail(3))?;
                let u43 = scale(sub(p3, p4), 1.0 / l34);
                let p5 = super::geometry::add(p4, scale(rotate(u43, ang), l45));
                let p6 =
                    circle_circle(p5, l56, p7, l67, side(nom(5), nom(7), nom(6))).ok_or(fail(6))?;
                out.copy_from_slice(&[p1, p2, p3, p4, p5, p6, p7]);
            }
            Topology::K => {
                let [l12, l23, x3, x4, l41, l45, l56, l67, l74, l71, ang] =
                    <[f64; 11]>::try_from(v).map_err(|_| AssemblyFailure::BadVector)?;
                let p2 = scale(crank_dir, l12);
                let s3 = if nom(3)[1] >= nom(2)[1] { 1.0 } else { -1.0 };
                let p3 = circle_vertical(p2, l23, x3, s3).ok_or(fail(3))?;
                let h2 = l41 * l41 - x4 * x4;
                if h2 < 0.0 {
                    return Err(fail(4));
                }
                let s4 = if nom(4)[1] >= 0.0 { 1.0 } else { -1.0 };
                let p4 = [x4, s4 * h2.sqrt()];
                let p7 =
                    circle_circle(p1, l71, p4, l74, side(p1, nom(4), nom(7))).ok_or(fail(7))?;
                let d43 = dist(p3, p4);
                if !super::geometry::positive(d43) {
                    return Err(fail(5));
                }
                let u43 = scale(sub(p3, p4), 1.0 / d43);
                let p5 = super::geometry::add(p4, scale(rotate(u43, ang), l45));
                let p6 =
                    circle_circle(p5, l56, p7, l67, side(nom(5), nom(7), nom(6))).ok_or(fail(6))?;
                out.copy_from_slice(&[p1, p2, p3, p4, p5, p6, p7]);
            }
            Topology::C => {
                let [l12, l23, l34, l41, l45, l64, l61, ang] =
                    <[f64; 8]>::try_from(v).map_err(|_| AssemblyFailure::BadVector)?;
                let p2 = scale(crank_dir, l12);
                let p4 = scale(dir14, l41);
                let p3 =
                    circle_circle(p2, l23, p4, l34, side(nom(2), nom(4), nom(3))).ok_or(fail(3))?;
                let u43 = scale(sub(p3, p4), 1.0 / l34);
                let p5 = super::geometry::add(p4, scale(rotate(u43, ang), l45));
                let p6 =
                    circle_circle(p1, l61, p4, l64, side(p1, nom(4), nom(6))).ok_or(fail(6))?;
                out.copy_from_slice(&[p1, p2, p3, p4, p5, p6]);
            }
        }
        Ok(out)
    }
}
