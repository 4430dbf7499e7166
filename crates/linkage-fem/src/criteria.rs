//! Kinematic criteria used as optimization constraints (paper §Mechanism optimization).

use serde::{Deserialize, Serialize};

use crate::compile::{Compiled, Support};
use crate::error::ModelError;
use crate::model::{Mechanism, NodeId};

/// Grashof margin with offset for the input four-bar 1-2-3-4 (crank l12):
/// `(l23 + l34 + l41 − offset) − (l12 + 2 max{l23, l34, l41})`.
///
/// Non-negative means a crank-rocker that satisfies Grashof with the margin.
/// The paper prints the offset on the right-hand side with a plus sign but
/// says it enforces the criterion *strictly*; only subtracting it does that,
/// so this crate subtracts it (see docs/conventions.md).
#[must_use]
pub fn grashof_margin(l12: f64, l23: f64, l34: f64, l41: f64, offset: f64) -> f64 {
    let lmax = l23.max(l34).max(l41);
    (l23 + l34 + l41 - offset) - (l12 + 2.0 * lmax)
}

fn qrr_from(theta1: f64, theta2: f64) -> f64 {
    let d = theta2 - theta1;
    d / (std::f64::consts::TAU - d)
}

fn acos_checked(x: f64) -> Option<f64> {
    (x.is_finite() && (-1.0..=1.0).contains(&x)).then(|| x.acos())
}

/// Paper closed-form quick-return ratio of a crank-rocker input
/// (crank l12, coupler l23, rocker l34, ground l41). `None` if the dead
/// centres do not exist (the linkage is not a crank-rocker).
#[must_use]
pub fn qrr_crank_rocker(l12: f64, l23: f64, l34: f64, l41: f64) -> Option<f64> {
    if l23 <= l12 || l41 <= 0.0 {
        return None;
    }
    let t2 =
        acos_checked((l34 * l34 - (l41 * l41 + (l23 - l12).powi(2))) / (2.0 * l41 * (l23 - l12)))?
            + std::f64::consts::PI;
    let t1 =
        acos_checked((l34 * l34 - (l41 * l41 + (l23 + l12).powi(2))) / (2.0 * l41 * (l23 + l12)))?;
    Some(qrr_from(t1, t2))
}

/// Paper closed-form quick-return ratio of a crank-slider input (crank l12,
/// rod l23, guide offset x3 from the crank pivot, measured perpendicular to
/// the guide). `None` if the rod cannot reach the guide.
#[must_use]
pub fn qrr_crank_slider(l12: f64, l23: f64, x3: f64) -> Option<f64> {
    if l23 <= l12 {
        return None;
    }
    let t2 = acos_checked(x3 / (l23 - l12))? + std::f64::consts::PI;
    let t1 = acos_checked(x3 / (l23 + l12))?;
    Some(qrr_from(t1, t2))
}

/// Extreme link-length ratios l_ij / l_crank of a mechanism.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinkRatios {
    /// Crank length.
    pub crank: f64,
    /// Smallest ratio and the link that has it.
    pub min: (f64, NodeId, NodeId),
    /// Largest ratio and the link that has it.
    pub max: (f64, NodeId, NodeId),
}

impl LinkRatios {
    /// Paper constraint #1: `1 ≤ l_ij / l_crank ≤ r_max` for every link.
    #[must_use]
    pub fn satisfies(&self, r_max: f64) -> bool {
        self.min.0 >= 1.0 - 1e-12 && self.max.0 <= r_max
    }
}

/// Ratios of every rigid member (binary links, ternary members) and of every
/// distance between two ground pivots (the ground links) to the crank length.
/// Sliding members have no fixed length and are left out.
///
/// # Errors
/// Any validation error of the mechanism.
pub fn link_ratios(m: &Mechanism) -> Result<LinkRatios, ModelError> {
    let c = Compiled::new(m)?;
    let (g, k) = c.crank;
    let crank = c
        .trusses
        .iter()
        .find(|t| (t.i, t.j) == (g, k) || (t.i, t.j) == (k, g))
        .map_or(1.0, |t| t.l0);
    let mut lo = (f64::INFINITY, 0, 0);
    let mut hi = (f64::NEG_INFINITY, 0, 0);
    let mut see = |l: f64, i: usize, j: usize| {
        let r = l / crank;
        if r < lo.0 {
            lo = (r, c.ids[i], c.ids[j]);
        }
        if r > hi.0 {
            hi = (r, c.ids[i], c.ids[j]);
        }
    };
    for t in &c.trusses {
        see(t.l0, t.i, t.j);
    }
    let grounds: Vec<usize> = (0..c.ids.len())
        .filter(|&i| c.support[i] == Support::Ground)
        .collect();
    for (a, &i) in grounds.iter().enumerate() {
        for &j in &grounds[a + 1..] {
            let (p, q) = (c.pos0[i], c.pos0[j]);
            see((q[0] - p[0]).hypot(q[1] - p[1]), i, j);
        }
    }
    Ok(LinkRatios {
        crank,
        min: lo,
        max: hi,
    })
}

/// Whether `p` lies inside or on the boundary of the simple polygon.
#[must_use]
pub fn point_in_polygon(polygon: &[[f64; 2]], p: [f64; 2]) -> bool {
    distance_outside(polygon, p) == 0.0
}

fn seg_dist(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Distance from `p` to the polygon if outside, else 0 (crossing-number test).
fn distance_outside(polygon: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = polygon.len();
    if n < 3 {
        return f64::INFINITY;
    }
    let mut inside = false;
    let mut dmin = f64::INFINITY;
    for i in 0..n {
        let a = polygon[i];
        let b = polygon[(i + 1) % n];
        dmin = dmin.min(seg_dist(a, b, p));
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    if inside || dmin <= 1e-12 { 0.0 } else { dmin }
}

/// Largest distance by which any of `points` lies outside the polygon
/// (0 if all are inside; +∞ for a polygon of fewer than three vertices).
#[must_use]
pub fn polygon_violation(polygon: &[[f64; 2]], points: &[[f64; 2]]) -> f64 {
    points
        .iter()
        .map(|&p| distance_outside(polygon, p))
        .fold(0.0, f64::max)
}

/// Axis-aligned rectangle as a polygon (counter-clockwise).
#[must_use]
pub fn rectangle(x_min: f64, y_min: f64, x_max: f64, y_max: f64) -> Vec<[f64; 2]> {
    vec![
        [x_min, y_min],
        [x_max, y_min],
        [x_max, y_max],
        [x_min, y_max],
    ]
}
