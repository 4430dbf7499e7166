//! Validation and lowering of a [`Mechanism`] into index-based FEM data.

use crate::error::ModelError;
use crate::model::{Element, Mechanism, NodeId};

/// Lengths below this (normalized by the crank) are treated as zero.
const MIN_LENGTH: f64 = 1e-9;

/// Largest accepted coordinate magnitude (in crank lengths).
const MAX_COORDINATE: f64 = 1e6;

/// How a node is held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Support {
    /// Two translational DOFs.
    Free,
    /// Pinned to the ground.
    Ground,
    /// One DOF along this unit direction.
    Guide([f64; 2]),
}

/// A truss member between two node indices.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Truss {
    pub(crate) i: usize,
    pub(crate) j: usize,
    pub(crate) l0: f64,
}

/// Torsional spring holding the angle between members `v-a` and `v-b`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AngleSpring {
    pub(crate) v: usize,
    pub(crate) a: usize,
    pub(crate) b: usize,
    /// Rest value of angle(v→a) − angle(v→b).
    pub(crate) beta0: f64,
}

/// Index-based, validated mechanism.
#[derive(Debug, Clone)]
pub(crate) struct Compiled {
    pub(crate) ids: Vec<NodeId>,
    pub(crate) pos0: Vec<[f64; 2]>,
    pub(crate) support: Vec<Support>,
    /// Rigid trusses (axial stiffness G).
    pub(crate) trusses: Vec<Truss>,
    pub(crate) angles: Vec<AngleSpring>,
    pub(crate) crank: (usize, usize),
    pub(crate) output: (usize, usize),
    /// Rest length of the output member when it is a rigid truss (its axial
    /// force enters EFR); `None` for a sliding output.
    pub(crate) output_l0: Option<f64>,
    /// True when rest lengths differ from the initial coordinates.
    pub(crate) needs_assembly: bool,
    /// Largest distance between nodes' initial positions (scale for tolerances).
    pub(crate) length_scale: f64,
}

fn dist(p: [f64; 2], q: [f64; 2]) -> f64 {
    (q[0] - p[0]).hypot(q[1] - p[1])
}

fn angle(p: [f64; 2], q: [f64; 2]) -> f64 {
    (q[1] - p[1]).atan2(q[0] - p[0])
}

/// Wraps an angle difference into (−π, π].
///
/// Branch-only (no `fmod`): arguments are within a few turns of the range in
/// the hot loop; far-out finite values take the division path.
pub(crate) fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if !a.is_finite() {
        return a;
    }
    let mut w = a;
    if w.abs() > 8.0 * TAU {
        w = a - TAU * (a / TAU).round();
    }
    while w > PI {
        w -= TAU;
    }
    while w <= -PI {
        w += TAU;
    }
    w
}

fn find(f: &mut [usize], mut x: usize) -> usize {
    while f[x] != x {
        f[x] = f[f[x]];
        x = f[x];
    }
    x
}

impl Compiled {
    pub(crate) fn new(m: &Mechanism) -> Result<Self, ModelError> {
        if m.nodes.is_empty() || m.elements.is_empty() {
            return Err(ModelError::Empty);
        }
        let n = m.nodes.len();
        let mut ids = Vec::with_capacity(n);
        let mut pos0 = Vec::with_capacity(n);
        for node in &m.nodes {
            if ids.contains(&node.id) {
                return Err(ModelError::DuplicateNode(node.id));
            }
            if !node.x.is_finite() || !node.y.is_finite() {
                return Err(ModelError::NonFiniteCoordinate(node.id));
            }
            if node.x.abs() > MAX_COORDINATE || node.y.abs() > MAX_COORDINATE {
                return Err(ModelError::CoordinateOutOfRange(node.id));
            }
            ids.push(node.id);
            pos0.push([node.x, node.y]);
        }
        let idx = |id: NodeId| -> Result<usize, ModelError> {
            ids.iter()
                .position(|&k| k == id)
                .ok_or(ModelError::UnknownNode(id))
        };
        let mut length_scale: f64 = 0.0;
        for p in &pos0 {
            for q in &pos0 {
                length_scale = length_scale.max(dist(*p, *q));
            }
        }
        let mut support = vec![Support::Free; n];
        let mut trusses = Vec::new();
        let mut angles = Vec::new();
        // Pairs joined by a member of any kind, used to identify the output link.
        let mut rigid_pairs: Vec<(usize, usize)> = Vec::new();
        let mut slider_pairs: Vec<(usize, usize)> = Vec::new();
        let mut uf: Vec<usize> = (0..=n).collect(); // index n is the ground
        let join = |uf: &mut Vec<usize>, a: usize, b: usize| {
            let ra = find(uf, a);
            let rb = find(uf, b);
            uf[ra] = rb;
        };
        let mut used = vec![false; n];
        let member = |i: usize, j: usize| -> Result<Truss, ModelError> {
            let l0 = dist(pos0[i], pos0[j]);
            if l0.is_nan() || l0 <= MIN_LENGTH {
                return Err(ModelError::BadLength(ids[i], ids[j]));
            }
            Ok(Truss { i, j, l0 })
        };
        let distinct = |list: &[NodeId]| -> Result<(), ModelError> {
            for (k, a) in list.iter().enumerate() {
                if list[k + 1..].contains(a) {
                    return Err(ModelError::RepeatedNode(*a));
                }
            }
            Ok(())
        };
        for e in &m.elements {
            match *e {
                Element::Binary { a, b } => {
                    distinct(&[a, b])?;
                    let (i, j) = (idx(a)?, idx(b)?);
                    trusses.push(member(i, j)?);
                    rigid_pairs.push((i, j));
                    join(&mut uf, i, j);
                    used[i] = true;
                    used[j] = true;
                }
                Element::Ternary { vertex, a, b } => {
                    distinct(&[vertex, a, b])?;
                    let (v, i, j) = (idx(vertex)?, idx(a)?, idx(b)?);
                    trusses.push(member(v, i)?);
                    trusses.push(member(v, j)?);
                    angles.push(AngleSpring {
                        v,
                        a: i,
                        b: j,
                        beta0: wrap(angle(pos0[v], pos0[i]) - angle(pos0[v], pos0[j])),
                    });
                    rigid_pairs.extend([(v, i), (v, j)]);
                    join(&mut uf, v, i);
                    join(&mut uf, v, j);
                    for k in [v, i, j] {
                        used[k] = true;
                    }
                }
                Element::TernaryTruss { a, b, c } => {
                    distinct(&[a, b, c])?;
                    let (i, j, k) = (idx(a)?, idx(b)?, idx(c)?);
                    let (pa, pb, pc) = (pos0[i], pos0[j], pos0[k]);
                    let cross =
                        (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
                    let (ab, ac) = (dist(pa, pb), dist(pa, pc));
                    trusses.push(member(i, j)?);
                    trusses.push(member(j, k)?);
                    trusses.push(member(i, k)?);
                    if cross.abs() <= 1e-9 * ab * ac {
                        return Err(ModelError::DegenerateTernary(a));
                    }
                    rigid_pairs.extend([(i, j), (j, k), (i, k)]);
                    join(&mut uf, i, j);
                    join(&mut uf, j, k);
                    for q in [i, j, k] {
                        used[q] = true;
                    }
                }
                Element::GroundPivot { node } => {
                    let i = idx(node)?;
                    if support[i] != Support::Free {
                        return Err(ModelError::ConflictingSupport(node));
                    }
                    support[i] = Support::Ground;
                    join(&mut uf, i, n);
                    used[i] = true;
                }
                Element::GroundSlider { node, guide } => {
                    let i = idx(node)?;
                    let d = guide.direction().ok_or(ModelError::UndefinedGuide(node))?;
                    if support[i] != Support::Free {
                        return Err(ModelError::ConflictingSupport(node));
                    }
                    support[i] = Support::Guide(d);
                    join(&mut uf, i, n);
                    used[i] = true;
                }
                Element::SliderOnBinary { pivot, slider } => {
                    distinct(&[pivot, slider])?;
                    let (p, s) = (idx(pivot)?, idx(slider)?);
                    if member(p, s).is_err() {
                        return Err(ModelError::UndefinedGuide(slider));
                    }
                    slider_pairs.push((p, s));
                    // Carries no force: connects nothing kinematically, so not joined.
                    used[p] = true;
                    used[s] = true;
                }
                Element::SliderOnTernary {
                    vertex,
                    slider,
                    other,
                } => {
                    distinct(&[vertex, slider, other])?;
                    let (v, s, o) = (idx(vertex)?, idx(slider)?, idx(other)?);
                    if member(v, s).is_err() {
                        return Err(ModelError::UndefinedGuide(slider));
                    }
                    trusses.push(member(v, o)?);
                    angles.push(AngleSpring {
                        v,
                        a: s,
                        b: o,
                        beta0: wrap(angle(pos0[v], pos0[s]) - angle(pos0[v], pos0[o])),
                    });
                    slider_pairs.push((v, s));
                    rigid_pairs.push((v, o));
                    join(&mut uf, v, s);
                    join(&mut uf, v, o);
                    for k in [v, s, o] {
                        used[k] = true;
                    }
                }
            }
        }
        // Rest-length overrides.
        let mut needs_assembly = false;
        for o in &m.length_overrides {
            let (i, j) = (idx(o.a)?, idx(o.b)?);
            if !(o.length.is_finite() && o.length > MIN_LENGTH) {
                return Err(ModelError::BadLength(o.a, o.b));
            }
            let mut hit = false;
            for t in trusses.iter_mut() {
                if (t.i, t.j) == (i, j) || (t.i, t.j) == (j, i) {
                    hit = true;
                    if (t.l0 - o.length).abs() > 0.0 {
                        needs_assembly = true;
                    }
                    t.l0 = o.length;
                }
            }
            if !hit {
                return Err(ModelError::BadLength(o.a, o.b));
            }
        }
        // Included-angle overrides: the magnitude is given, the link keeps
        // the orientation (sign of β₀) of its initial coordinates.
        for o in &m.angle_overrides {
            let bad = ModelError::BadAngle(o.vertex, o.a, o.b);
            let (v, i, j) = (idx(o.vertex)?, idx(o.a)?, idx(o.b)?);
            if !(o.angle.is_finite() && o.angle > 0.0 && o.angle < std::f64::consts::PI) {
                return Err(bad);
            }
            let spring = angles
                .iter_mut()
                .find(|s| s.v == v && ((s.a, s.b) == (i, j) || (s.a, s.b) == (j, i)))
                .ok_or(bad)?;
            let beta0 = if spring.beta0 < 0.0 {
                -o.angle
            } else {
                o.angle
            };
            if (beta0 - spring.beta0).abs() > 0.0 {
                needs_assembly = true;
            }
            spring.beta0 = beta0;
        }
        // Connectivity to the ground.
        for i in 0..n {
            if !used[i] || find(&mut uf, i) != find(&mut uf, n) {
                return Err(ModelError::Disconnected(ids[i]));
            }
        }
        // Input crank.
        let (g, c) = (m.input.ground, m.input.node);
        let bad_in = ModelError::BadInput(g, c);
        let (gi, ci) = (idx(g)?, idx(c)?);
        let is_crank_link = m.elements.iter().any(
            |e| matches!(*e, Element::Binary { a, b } if (a, b) == (g, c) || (a, b) == (c, g)),
        );
        if gi == ci || support[gi] != Support::Ground || support[ci] == Support::Ground {
            return Err(bad_in);
        }
        if !is_crank_link {
            return Err(bad_in);
        }
        // Output link.
        let (op, on) = (m.output.pivot, m.output.node);
        let (pi, ni) = (idx(op)?, idx(on)?);
        if (pi, ni) == (gi, ci) || (pi, ni) == (ci, gi) {
            return Err(ModelError::InputIsOutput);
        }
        let same = |p: &(usize, usize)| *p == (pi, ni) || *p == (ni, pi);
        let output_rigid = rigid_pairs.iter().any(same);
        let output_slider = slider_pairs.iter().any(same);
        if pi == ni || support[pi] != Support::Ground || !(output_rigid || output_slider) {
            return Err(ModelError::BadOutput(op, on));
        }
        // Grübler–Kutzbach count in node form: each free node has 2 DOFs, each
        // guided node 1; each rigid truss and each angle spring removes one.
        let dofs: i64 = support
            .iter()
            .map(|s| match s {
                Support::Free => 2,
                Support::Guide(_) => 1,
                Support::Ground => 0,
            })
            .sum();
        let mobility = dofs - trusses.len() as i64 - angles.len() as i64;
        if mobility != 1 {
            return Err(ModelError::Mobility(mobility));
        }
        let output_l0 = trusses
            .iter()
            .find(|t| output_rigid && ((t.i, t.j) == (pi, ni) || (t.i, t.j) == (ni, pi)))
            .map(|t| t.l0);
        Ok(Compiled {
            ids,
            pos0,
            support,
            trusses,
            angles,
            crank: (gi, ci),
            output: (pi, ni),
            output_l0,
            needs_assembly,
            length_scale: length_scale.max(1.0),
        })
    }
}
