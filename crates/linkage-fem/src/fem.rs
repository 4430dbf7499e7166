//! Element residuals and tangent stiffness (paper §One-DOF planar linkage
//! simulator) and their assembly into the reduced (free-DOF) system.
//!
//! Every two-node term is written in the member vector `u = p_j − p_i`; the
//! paper's 4×4 forms follow with `y = (−u, u)`, `z = (n, −n)…` and
//! `∂/∂p_i = −∂/∂u`. The coefficients are the paper's `a, b, c, d, e`
//! (Eq. coeffs_a_b) and, for the ternary coupling, `b', d', e'` and the
//! off-diagonal block `−K_tern/(l₁² l₂²) z⁽¹⁾ z⁽²⁾ᵀ` (Eqs. tern_K11, tern_K12).

use crate::compile::{Compiled, Support, wrap};

type V2 = [f64; 2];
type M2 = [[f64; 2]; 2];

/// Reduced DOFs of one node: up to two (index, basis direction) pairs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeDofs {
    pub(crate) count: usize,
    /// Two DOFs with identity basis (x, y).
    pub(crate) free: bool,
    pub(crate) idx: [usize; 2],
    pub(crate) basis: [V2; 2],
}

/// Maps node displacements onto the reduced unknowns.
#[derive(Debug, Clone)]
pub(crate) struct DofMap {
    pub(crate) nodes: Vec<NodeDofs>,
    pub(crate) n: usize,
}

impl DofMap {
    /// `fixed` marks an extra node held in place (the crank tip during assembly).
    pub(crate) fn new(c: &Compiled, fixed: Option<usize>) -> Self {
        let mut n = 0;
        let nodes = c
            .support
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let mut d = NodeDofs {
                    count: 0,
                    free: false,
                    idx: [0; 2],
                    basis: [[0.0; 2]; 2],
                };
                if Some(i) == fixed {
                    return d;
                }
                match *s {
                    Support::Ground => {}
                    Support::Free => {
                        d.count = 2;
                        d.free = true;
                        d.idx = [n, n + 1];
                        d.basis = [[1.0, 0.0], [0.0, 1.0]];
                        n += 2;
                    }
                    Support::Guide(dir) => {
                        d.count = 1;
                        d.idx = [n, 0];
                        d.basis = [dir, [0.0; 2]];
                        n += 1;
                    }
                }
                d
            })
            .collect();
        DofMap { nodes, n }
    }
}

/// Reduced residual vector and tangent matrix being assembled.
pub(crate) struct System<'a> {
    pub(crate) map: &'a DofMap,
    pub(crate) k: &'a mut [f64],
    pub(crate) r: &'a mut [f64],
}

impl System<'_> {
    pub(crate) fn clear(&mut self) {
        self.k.fill(0.0);
        self.r.fill(0.0);
    }

    #[inline]
    fn force(&mut self, node: usize, f: V2) {
        let d = self.map.nodes[node];
        for a in 0..d.count {
            let e = d.basis[a];
            self.r[d.idx[a]] += e[0] * f[0] + e[1] * f[1];
        }
    }

    #[inline]
    fn block(&mut self, ni: usize, nj: usize, h: M2, sign: f64) {
        let di = self.map.nodes[ni];
        let dj = self.map.nodes[nj];
        let n = self.map.n;
        if di.count == 0 || dj.count == 0 {
            return;
        }
        if di.free && dj.free {
            // Identity bases (the common case): add the 2×2 block directly.
            let (r, c) = (di.idx[0], dj.idx[0]);
            let row0 = &mut self.k[r * n + c..r * n + c + 2];
            row0[0] += sign * h[0][0];
            row0[1] += sign * h[0][1];
            let row1 = &mut self.k[(r + 1) * n + c..(r + 1) * n + c + 2];
            row1[0] += sign * h[1][0];
            row1[1] += sign * h[1][1];
            return;
        }
        for a in 0..di.count {
            let ei = di.basis[a];
            let hi = [
                ei[0] * h[0][0] + ei[1] * h[1][0],
                ei[0] * h[0][1] + ei[1] * h[1][1],
            ];
            for b in 0..dj.count {
                let ej = dj.basis[b];
                self.k[di.idx[a] * n + dj.idx[b]] += sign * (hi[0] * ej[0] + hi[1] * ej[1]);
            }
        }
    }

    /// Adds a two-node term given its gradient `g` and Hessian `h` in `u = p_j − p_i`.
    #[inline]
    fn member(&mut self, i: usize, j: usize, g: V2, h: M2) {
        self.force(j, g);
        self.force(i, [-g[0], -g[1]]);
        self.block(j, j, h, 1.0);
        self.block(i, i, h, 1.0);
        self.block(i, j, h, -1.0);
        self.block(j, i, h, -1.0);
    }
}

#[inline]
fn sub(a: V2, b: V2) -> V2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// Hessian of the member angle θ(u) = atan2(u_y, u_x), times l⁴.
#[inline]
fn angle_hess_l4(u: V2) -> M2 {
    let (x, y) = (u[0], u[1]);
    [[2.0 * x * y, y * y - x * x], [y * y - x * x, -2.0 * x * y]]
}

/// Axial truss: residual `a y`, tangent `c y yᵀ + a BᵀB` with
/// `a = G (l − l₀)/(l l₀)`, `c = G / l³`.
pub(crate) fn add_truss(sys: &mut System<'_>, p: &[V2], i: usize, j: usize, l0: f64, g: f64) {
    let u = sub(p[j], p[i]);
    let l2 = u[0] * u[0] + u[1] * u[1];
    let l = l2.sqrt();
    let a = g * (l - l0) / (l * l0);
    let c = g / (l2 * l);
    let h = [
        [c * u[0] * u[0] + a, c * u[0] * u[1]],
        [c * u[1] * u[0], c * u[1] * u[1] + a],
    ];
    sys.member(i, j, [a * u[0], a * u[1]], h);
}

/// Grounded torsional spring on member `i→j` with rest angle `theta0`:
/// residual `b z`, tangent `b BᵀC − e z yᵀ + d z zᵀ` with
/// `b = K (θ − θ₀)/l²`, `d = K/l⁴`, `e = 2b/l²`.
pub(crate) fn add_rot_spring(
    sys: &mut System<'_>,
    p: &[V2],
    i: usize,
    j: usize,
    theta0: f64,
    k: f64,
) {
    let u = sub(p[j], p[i]);
    let l2 = u[0] * u[0] + u[1] * u[1];
    let l4 = l2 * l2;
    let dth = wrap(u[1].atan2(u[0]) - theta0);
    let nrm = [-u[1], u[0]];
    let hs = angle_hess_l4(u);
    let b = k * dth / l2;
    let h = [
        [
            (k * nrm[0] * nrm[0] + k * dth * hs[0][0]) / l4,
            (k * nrm[0] * nrm[1] + k * dth * hs[0][1]) / l4,
        ],
        [
            (k * nrm[1] * nrm[0] + k * dth * hs[1][0]) / l4,
            (k * nrm[1] * nrm[1] + k * dth * hs[1][1]) / l4,
        ],
    ];
    sys.member(i, j, [b * nrm[0], b * nrm[1]], h);
}

/// Ternary coupling spring between members `v→a` (1) and `v→b` (2):
/// `b'⁽¹⁾ = K (Δθ⁽¹⁾ − Δθ⁽²⁾)/l₁²`, `d'⁽¹⁾ = K/l₁⁴`, cross block
/// `−K/(l₁² l₂²) z⁽¹⁾ z⁽²⁾ᵀ`. Returns the angle error Δθ⁽¹⁾ − Δθ⁽²⁾.
pub(crate) fn add_angle_spring(
    sys: &mut System<'_>,
    p: &[V2],
    v: usize,
    a: usize,
    b: usize,
    beta0: f64,
    k: f64,
) -> f64 {
    let ua = sub(p[a], p[v]);
    let ub = sub(p[b], p[v]);
    let la2 = ua[0] * ua[0] + ua[1] * ua[1];
    let lb2 = ub[0] * ub[0] + ub[1] * ub[1];
    let delta = wrap(ua[1].atan2(ua[0]) - ub[1].atan2(ub[0]) - beta0);
    let na = [-ua[1], ua[0]];
    let nb = [-ub[1], ub[0]];
    let ga = [k * delta * na[0] / la2, k * delta * na[1] / la2];
    let gb = [-k * delta * nb[0] / lb2, -k * delta * nb[1] / lb2];
    let ha_s = angle_hess_l4(ua);
    let hb_s = angle_hess_l4(ub);
    let (la4, lb4, lab) = (la2 * la2, lb2 * lb2, la2 * lb2);
    let mut haa = [[0.0; 2]; 2];
    let mut hbb = [[0.0; 2]; 2];
    let mut hab = [[0.0; 2]; 2];
    let mut hba = [[0.0; 2]; 2];
    for r in 0..2 {
        for c in 0..2 {
            haa[r][c] = (k * na[r] * na[c] + k * delta * ha_s[r][c]) / la4;
            hbb[r][c] = (k * nb[r] * nb[c] - k * delta * hb_s[r][c]) / lb4;
            hab[r][c] = -k * na[r] * nb[c] / lab;
            hba[c][r] = hab[r][c];
        }
    }
    sys.force(a, ga);
    sys.force(b, gb);
    sys.force(v, [-ga[0] - gb[0], -ga[1] - gb[1]]);
    let add = |x: M2, y: M2| {
        [
            [x[0][0] + y[0][0], x[0][1] + y[0][1]],
            [x[1][0] + y[1][0], x[1][1] + y[1][1]],
        ]
    };
    sys.block(a, a, haa, 1.0);
    sys.block(b, b, hbb, 1.0);
    sys.block(a, b, hab, 1.0);
    sys.block(b, a, hba, 1.0);
    sys.block(v, v, add(add(haa, hbb), add(hab, hba)), 1.0);
    sys.block(a, v, add(haa, hab), -1.0);
    sys.block(v, a, add(haa, hba), -1.0);
    sys.block(b, v, add(hba, hbb), -1.0);
    sys.block(v, b, add(hab, hbb), -1.0);
    delta
}

/// Gradient of a member angle with respect to the reduced DOFs:
/// `δθ = zᵀ δx / l²` (paper Eq. delta_theta), written into `out`.
pub(crate) fn angle_gradient(map: &DofMap, p: &[V2], i: usize, j: usize, out: &mut [f64]) {
    out.fill(0.0);
    let u = sub(p[j], p[i]);
    let l2 = u[0] * u[0] + u[1] * u[1];
    let g = [-u[1] / l2, u[0] / l2];
    for (node, s) in [(j, 1.0), (i, -1.0)] {
        let d = map.nodes[node];
        for a in 0..d.count {
            let e = d.basis[a];
            out[d.idx[a]] += s * (e[0] * g[0] + e[1] * g[1]);
        }
    }
}
