//! Independent geometric solvers used as oracles (no FEM code shared).
#![allow(dead_code, unreachable_pub)]

use linkage_fem::{Cycle, Mechanism};

pub type P = [f64; 2];
/// Oracle result: output angle and node positions (None if the loop cannot close).
pub type Pose = Option<(f64, Vec<(u32, P)>)>;

pub fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}
pub fn cross(a: P, b: P) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
pub fn norm(a: P) -> f64 {
    a[0].hypot(a[1])
}
pub fn ang(from: P, to: P) -> f64 {
    (to[1] - from[1]).atan2(to[0] - from[0])
}
pub fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    a - t * (a / t).round()
}

/// Intersection of circles (c1, r1) and (c2, r2) on the side `sign` of the
/// line c1→c2 (sign of cross(c2 − c1, X − c1)).
pub fn circles(c1: P, r1: f64, c2: P, r2: f64, sign: f64) -> Option<P> {
    let d = norm(sub(c2, c1));
    let a = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let h2 = r1 * r1 - a * a;
    if h2 < 0.0 {
        return None;
    }
    let h = h2.sqrt();
    let e = [(c2[0] - c1[0]) / d, (c2[1] - c1[1]) / d];
    let m = [c1[0] + a * e[0], c1[1] + a * e[1]];
    let n = [-e[1], e[0]];
    let s = sign.signum();
    Some([m[0] + s * h * n[0], m[1] + s * h * n[1]])
}

pub fn branch(c1: P, c2: P, x: P) -> f64 {
    cross(sub(c2, c1), sub(x, c1)).signum()
}

/// Intersection of the circle (c, r) with the line p + t d (unit d), root with
/// t nearest `t_ref`.
pub fn circle_line(c: P, r: f64, p: P, d: P, t_ref: f64) -> Option<f64> {
    let w = sub(p, c);
    let b = w[0] * d[0] + w[1] * d[1];
    let cc = w[0] * w[0] + w[1] * w[1] - r * r;
    let disc = b * b - cc;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    let (t1, t2) = (-b - s, -b + s);
    Some(if (t1 - t_ref).abs() < (t2 - t_ref).abs() {
        t1
    } else {
        t2
    })
}

pub fn four_bar(p2: P, p3: P, p4: P) -> Mechanism {
    Mechanism::builder()
        .node(1, 0.0, 0.0)
        .node(2, p2[0], p2[1])
        .node(3, p3[0], p3[1])
        .node(4, p4[0], p4[1])
        .ground(1)
        .ground(4)
        .crank(1, 2)
        .binary(2, 3)
        .binary(4, 3)
        .output(4, 3)
        .build()
        .expect("valid four-bar")
}

/// Max relative drift of the distance between nodes a and b over the cycle.
pub fn length_drift(c: &Cycle, a: u32, b: u32) -> f64 {
    let l0 = norm(sub(
        c.node_position(a, 0).unwrap(),
        c.node_position(b, 0).unwrap(),
    ));
    (0..c.len())
        .map(|k| {
            let l = norm(sub(
                c.node_position(a, k).unwrap(),
                c.node_position(b, k).unwrap(),
            ));
            ((l - l0) / l0).abs()
        })
        .fold(0.0, f64::max)
}

/// Errors of a simulated cycle against an oracle θ ↦ (φ, node positions):
/// (max |Δφ|, max node position error, max |1/MA − dφ/dθ|).
pub fn compare<F>(c: &Cycle, oracle: F) -> (f64, f64, f64)
where
    F: Fn(f64) -> Pose,
{
    let (mut e_phi, mut e_pos, mut e_ma) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..c.len() {
        let th = c.crank_angle[k];
        let (phi, _) = oracle(th).expect("oracle assembles");
        e_phi = e_phi.max(wrap(c.output_angle[k] - phi).abs());
        let (_, nodes) = oracle(c.crank_angle_actual[k]).unwrap();
        for (id, p) in nodes {
            let q = c.node_position(id, k).unwrap();
            e_pos = e_pos.max(norm(sub(p, q)));
        }
        let h = 1e-5;
        let dphi = wrap(oracle(th + h).unwrap().0 - oracle(th - h).unwrap().0) / (2.0 * h);
        e_ma = e_ma.max((1.0 / c.ma[k] - dphi).abs());
    }
    (e_phi, e_pos, e_ma)
}

/// Rotates `p` about `c` by `a`.
pub fn rot(c: P, p: P, a: f64) -> P {
    let (s, co) = a.sin_cos();
    let d = sub(p, c);
    [c[0] + co * d[0] - s * d[1], c[1] + s * d[0] + co * d[1]]
}
