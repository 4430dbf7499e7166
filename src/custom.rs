//! User-defined topologies: a mechanism file (JSON or TOML) plus a
//! declaration of which node coordinates are design variables.
//!
//! ```toml
//! name = "my six-bar"
//! r_max = 6.0
//! design_nodes = [3, 4, 5, 6, 7]   # their (x, y) are the design vector
//! grashof_loop = [1, 2, 3, 4]      # optional: crank pivot, crank tip, coupler–rocker joint, rocker pivot
//! # box = [[-2.0, -2.0], [8.0, -2.0], [8.0, 6.0], [-2.0, 6.0]]   # optional polygon
//!
//! [mechanism]                      # the linkage-fem schema
//! # nodes, elements, input, output …
//! ```
//!
//! The mechanism is translated so that the crank pivot is at the origin and
//! scaled so that the crank has unit length. The tolerance vector holds the
//! length of every rigid member and the coordinates of every ground pivot
//! but the crank's; sampled linkages are re-assembled by the FEM from the
//! perturbed rest lengths.

use std::collections::BTreeSet;
use std::path::Path;

use linkage_fem::{
    AngleOverride, Element, LengthOverride, Mechanism, ModelError, NodeId, SimOptions, simulate,
};
use serde::{Deserialize, Serialize};

use crate::baseline::{BOX_MARGIN, GRASHOF_OFFSET};
use crate::error::FlapError;
use crate::space::{DesignSpace, Perturbed};
use crate::topology::geometry::{bounding_rectangle, included_angle_band};
use crate::topology::{AssemblyFailure, P2};

/// The file format.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CustomTopologyFile {
    /// Name used in reports.
    pub name: String,
    /// Largest allowed link/crank ratio.
    pub r_max: f64,
    /// Nodes whose initial (x, y) are design variables, in design-vector order.
    pub design_nodes: Vec<NodeId>,
    /// Optional crank-rocker input loop checked for Grashof (with offset).
    #[serde(default)]
    pub grashof_loop: Option<[NodeId; 4]>,
    /// Optional box polygon; default: the rectangle around the nominal
    /// design's workspace grown by one crank length.
    #[serde(default, rename = "box")]
    pub region: Option<Vec<P2>>,
    /// The mechanism (linkage-fem schema).
    pub mechanism: Mechanism,
}

/// A validated user-defined topology.
#[derive(Debug, Clone)]
pub struct CustomTopology {
    file: CustomTopologyFile,
    ids: Vec<NodeId>,
    nominal: Vec<P2>,
    design_idx: Vec<usize>,
    rigid: Vec<(usize, usize)>,
    slots: Vec<(usize, usize)>,
    /// Included angles held by angle springs, (vertex, a, b).
    angles: Vec<(usize, usize, usize)>,
    grounds: Vec<usize>,
    crank_pivot: usize,
    grashof_idx: Option<[usize; 4]>,
}

fn config_err(msg: impl Into<String>) -> FlapError {
    FlapError::Config(format!("mechanism file: {}", msg.into()))
}

impl CustomTopology {
    /// Reads a `.toml` or `.json` file.
    pub fn load(path: &Path) -> Result<Self, FlapError> {
        let text = std::fs::read_to_string(path).map_err(|e| FlapError::io(path, e))?;
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => Self::from_json(&text),
            _ => Self::from_toml(&text),
        }
    }

    /// Parses and validates TOML.
    pub fn from_toml(text: &str) -> Result<Self, FlapError> {
        let f: CustomTopologyFile = toml::from_str(text).map_err(|e| config_err(e.to_string()))?;
        Self::new(f)
    }

    /// Parses and validates JSON.
    pub fn from_json(text: &str) -> Result<Self, FlapError> {
        let f: CustomTopologyFile =
            serde_json::from_str(text).map_err(|e| config_err(e.to_string()))?;
        Self::new(f)
    }

    /// Validates a parsed file: the mechanism itself, the design nodes, the
    /// Grashof loop, r_max, and that the nominal design completes a regular
    /// revolution.
    pub fn new(mut file: CustomTopologyFile) -> Result<Self, FlapError> {
        file.mechanism
            .validate()
            .map_err(|e| config_err(format!("invalid mechanism: {e}")))?;
        if !(file.r_max.is_finite() && file.r_max > 1.0) {
            return Err(config_err(format!("r_max must be > 1, got {}", file.r_max)));
        }
        // Normalize: crank pivot at the origin, crank of unit length.
        let m = &file.mechanism;
        let pos = |id: NodeId| {
            m.node_position(id)
                .ok_or_else(|| config_err(format!("unknown node {id}")))
        };
        let g = pos(m.input.ground)?;
        let c = pos(m.input.node)?;
        let crank = (c[0] - g[0]).hypot(c[1] - g[1]);
        let nodes: Vec<(NodeId, P2)> = m
            .nodes
            .iter()
            .map(|n| (n.id, [(n.x - g[0]) / crank, (n.y - g[1]) / crank]))
            .collect();
        for (id, p) in &nodes {
            file.mechanism.set_node_position(*id, p[0], p[1]);
        }
        if let Some(r) = &mut file.region {
            for p in r.iter_mut() {
                *p = [(p[0] - g[0]) / crank, (p[1] - g[1]) / crank];
            }
        }
        let m = &file.mechanism;
        let ids: Vec<NodeId> = m.nodes.iter().map(|n| n.id).collect();
        let idx = |id: NodeId| ids.iter().position(|&i| i == id);
        let mut seen = BTreeSet::new();
        let mut design_idx = Vec::new();
        for &d in &file.design_nodes {
            let i = idx(d).ok_or_else(|| {
                config_err(format!("design node {d} is not a node of the mechanism"))
            })?;
            if !seen.insert(d) {
                return Err(config_err(format!("design node {d} is listed twice")));
            }
            if d == m.input.ground || d == m.input.node {
                return Err(config_err(format!(
                    "design node {d} belongs to the crank, whose pivot and unit length are fixed"
                )));
            }
            design_idx.push(i);
        }
        if design_idx.is_empty() {
            return Err(config_err("design_nodes is empty"));
        }
        let mut rigid = Vec::new();
        let mut slots = Vec::new();
        let mut angles = Vec::new();
        let mut grounds = Vec::new();
        let ix = |id: NodeId| idx(id).unwrap_or(0);
        rigid.push((ix(m.input.ground), ix(m.input.node)));
        for e in &m.elements {
            match *e {
                Element::Binary { a, b } => rigid.push((ix(a), ix(b))),
                Element::Ternary { vertex, a, b } => {
                    rigid.push((ix(vertex), ix(a)));
                    rigid.push((ix(vertex), ix(b)));
                    angles.push((ix(vertex), ix(a), ix(b)));
                }
                Element::TernaryTruss { a, b, c } => {
                    rigid.push((ix(a), ix(b)));
                    rigid.push((ix(b), ix(c)));
                    rigid.push((ix(a), ix(c)));
                }
                Element::GroundPivot { node } => grounds.push(ix(node)),
                Element::SliderOnBinary { pivot, slider } => slots.push((ix(pivot), ix(slider))),
                Element::SliderOnTernary {
                    vertex,
                    slider,
                    other,
                } => {
                    slots.push((ix(vertex), ix(slider)));
                    rigid.push((ix(vertex), ix(other)));
                    angles.push((ix(vertex), ix(slider), ix(other)));
                }
                _ => {}
            }
        }
        rigid.sort_unstable();
        rigid.dedup();
        let grashof_idx = match file.grashof_loop {
            None => None,
            Some(l) => {
                let mut o = [0; 4];
                for (k, id) in l.iter().enumerate() {
                    o[k] = idx(*id).ok_or_else(|| {
                        config_err(format!("grashof_loop node {id} is not a node"))
                    })?;
                }
                Some(o)
            }
        };
        let nominal: Vec<P2> = nodes.iter().map(|n| n.1).collect();
        let t = Self {
            crank_pivot: ix(m.input.ground),
            file,
            ids,
            nominal,
            design_idx,
            rigid,
            slots,
            angles,
            grounds,
            grashof_idx,
        };
        let cyc = simulate(&t.file.mechanism, &SimOptions::default())
            .map_err(|e| config_err(format!("cannot simulate: {e}")))?;
        if !cyc.outcome.is_ok() {
            return Err(config_err(format!(
                "the nominal mechanism does not complete a regular revolution: {:?}",
                cyc.outcome
            )));
        }
        Ok(t)
    }

    /// The nominal (reference) layout, normalized.
    pub fn nominal_layout(&self) -> Vec<P2> {
        self.nominal.clone()
    }

    /// The box: the file's polygon, or the nominal workspace's rectangle
    /// grown by one crank length.
    pub fn region(&self) -> Vec<P2> {
        if let Some(r) = &self.file.region {
            return r.clone();
        }
        let swept = simulate(&self.file.mechanism, &SimOptions::default())
            .map(|c| c.positions)
            .unwrap_or_default();
        bounding_rectangle(self.nominal.iter().copied().chain(swept), BOX_MARGIN)
    }

    fn dist(p: &[P2], i: usize, j: usize) -> f64 {
        (p[i][0] - p[j][0]).hypot(p[i][1] - p[j][1])
    }

    fn grashof_of(&self, l: impl Fn(usize, usize) -> f64) -> f64 {
        match self.grashof_idx {
            None => -1.0,
            Some([a, b, c, d]) => {
                let (l1, l2, l3, l4) = (l(a, b), l(b, c), l(c, d), l(d, a));
                l1 + 2.0 * l2.max(l3).max(l4) + GRASHOF_OFFSET - (l2 + l3 + l4)
            }
        }
    }

    fn ground_pairs(&self, p: &[P2]) -> Vec<f64> {
        let mut v = Vec::new();
        for (k, &i) in self.grounds.iter().enumerate() {
            for &j in &self.grounds[k + 1..] {
                v.push(Self::dist(p, i, j));
            }
        }
        v
    }

    /// Included angle ∠(a, v, b) in [0, π].
    fn included_angle(p: &[P2], v: usize, a: usize, b: usize) -> f64 {
        let (u, w) = (
            [p[a][0] - p[v][0], p[a][1] - p[v][1]],
            [p[b][0] - p[v][0], p[b][1] - p[v][1]],
        );
        (u[0] * w[1] - u[1] * w[0])
            .abs()
            .atan2(u[0] * w[0] + u[1] * w[1])
    }

    /// Entries of the tolerance vector before the angles: rigid lengths and
    /// the coordinates of the moving ground pivots.
    fn linear_entries(&self) -> usize {
        self.rigid.len() + 2 * self.moving_grounds().count()
    }

    fn moving_grounds(&self) -> impl Iterator<Item = usize> + '_ {
        self.grounds
            .iter()
            .copied()
            .filter(move |&g| g != self.crank_pivot)
    }
}

impl DesignSpace for CustomTopology {
    fn label(&self) -> String {
        self.file.name.replace(char::is_whitespace, "_")
    }
    fn title(&self) -> String {
        format!("{} (user mechanism)", self.file.name)
    }
    fn design_len(&self) -> usize {
        2 * self.design_idx.len()
    }
    fn layout_from_design(&self, x: &[f64]) -> Vec<P2> {
        let mut p = self.nominal.clone();
        for (k, &i) in self.design_idx.iter().enumerate() {
            if let (Some(&a), Some(&b)) = (x.get(2 * k), x.get(2 * k + 1)) {
                p[i] = [a, b];
            }
        }
        p
    }
    fn design_from_layout(&self, layout: &[P2]) -> Vec<f64> {
        self.design_idx.iter().flat_map(|&i| layout[i]).collect()
    }
    fn mechanism(&self, layout: &[P2]) -> Result<Mechanism, ModelError> {
        let mut m = self.file.mechanism.clone();
        for (id, p) in self.ids.iter().zip(layout) {
            m.set_node_position(*id, p[0], p[1]);
        }
        Ok(m)
    }
    fn lengths(&self, layout: &[P2]) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .rigid
            .iter()
            .map(|&(i, j)| Self::dist(layout, i, j))
            .collect();
        v.extend(self.ground_pairs(layout));
        v
    }
    fn grashof(&self, layout: &[P2]) -> f64 {
        self.grashof_of(|i, j| Self::dist(layout, i, j))
    }
    fn r_max(&self) -> f64 {
        self.file.r_max
    }
    fn drawing_links(&self) -> Vec<(usize, usize)> {
        self.rigid.iter().chain(&self.slots).copied().collect()
    }
    fn tolerance_names(&self, _layout: &[P2]) -> Vec<String> {
        let mut n: Vec<String> = self
            .rigid
            .iter()
            .map(|&(i, j)| format!("l{}-{}", self.ids[i], self.ids[j]))
            .collect();
        for g in self.moving_grounds() {
            n.push(format!("x{}", self.ids[g]));
            n.push(format!("y{}", self.ids[g]));
        }
        for &(v, a, b) in &self.angles {
            n.push(format!(
                "ang{}-{}-{}",
                self.ids[a], self.ids[v], self.ids[b]
            ));
        }
        n
    }
    fn tolerance_vector(&self, layout: &[P2]) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .rigid
            .iter()
            .map(|&(i, j)| Self::dist(layout, i, j))
            .collect();
        for g in self.moving_grounds() {
            v.extend(layout[g]);
        }
        for &(c, a, b) in &self.angles {
            v.push(Self::included_angle(layout, c, a, b));
        }
        v
    }
    /// `t` on every length and coordinate; on an included angle the change
    /// that moves the third side of its triangle by `t` (REFERENCE §4, as
    /// for the built-in topologies).
    fn tolerance_half_widths(&self, layout: &[P2], t: f64) -> Vec<f64> {
        let mut w = vec![t; self.linear_entries()];
        for &(c, a, b) in &self.angles {
            let ang = Self::included_angle(layout, c, a, b);
            let (la, lb) = (Self::dist(layout, c, a), Self::dist(layout, c, b));
            w.push(included_angle_band(t, la, lb, ang));
        }
        w
    }
    fn perturbed(&self, v: &[f64], nominal: &[P2]) -> Result<Perturbed, AssemblyFailure> {
        if v.len() != self.linear_entries() + self.angles.len() || v.iter().any(|x| !x.is_finite())
        {
            return Err(AssemblyFailure::BadVector);
        }
        let mut layout = nominal.to_vec();
        let nr = self.rigid.len();
        let mut na = nr;
        for (k, g) in self.moving_grounds().enumerate() {
            layout[g] = [v[nr + 2 * k], v[nr + 2 * k + 1]];
            na = nr + 2 * k + 2;
        }
        let mut m = self
            .mechanism(&layout)
            .map_err(|_| AssemblyFailure::BadVector)?;
        m.length_overrides = self
            .rigid
            .iter()
            .zip(v)
            .map(|(&(i, j), &l)| LengthOverride {
                a: self.ids[i],
                b: self.ids[j],
                length: l,
            })
            .collect();
        m.angle_overrides = self
            .angles
            .iter()
            .zip(&v[na..])
            .map(|(&(c, a, b), &angle)| AngleOverride {
                vertex: self.ids[c],
                a: self.ids[a],
                b: self.ids[b],
                angle,
            })
            .collect();
        let rest = |i: usize, j: usize| {
            self.rigid
                .iter()
                .position(|&p| p == (i, j) || p == (j, i))
                .map_or_else(|| Self::dist(&layout, i, j), |k| v[k])
        };
        let mut lengths: Vec<f64> = v[..nr].to_vec();
        lengths.extend(self.ground_pairs(&layout));
        Ok(Perturbed {
            grashof: self.grashof_of(rest),
            mechanism: m,
            lengths,
        })
    }
}
