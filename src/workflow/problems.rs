//! The optimization problems of the workflow, as `moo_search::Problem`s.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use moo_search::{EvalFailure, Evaluation, Problem};

use super::RejectionTally;
use crate::evaluate::{DesignEvaluation, Evaluator};
use crate::observe::Stage;
use crate::topology::P2;

/// Variable bounds of a topology's design vector: every coordinate inside
/// the box's bounding rectangle, then the hinge stiffness and stop-angle
/// entries' when they are design variables.
pub fn design_bounds(evaluator: &Evaluator) -> Vec<(f64, f64)> {
    let region = &evaluator.config().region;
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in region {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    // Tell x from y components by probing the layout map with a unit shift.
    let space = evaluator.space();
    let n = space.design_len();
    let zero = space.layout_from_design(&vec![0.0; n]);
    (0..n)
        .map(|i| {
            let mut e = vec![0.0; n];
            e[i] = 1.0;
            let moved = space.layout_from_design(&e);
            let is_y = moved
                .iter()
                .zip(&zero)
                .any(|(a, b)| (a[1] - b[1]).abs() > 0.5);
            if is_y { (y0, y1) } else { (x0, x1) }
        })
        .chain(evaluator.config().pitch_design.map(|v| v.bounds()))
        .chain(evaluator.config().stop_design.map(|v| v.bounds()))
        .chain(
            evaluator
                .config()
                .shape_design
                .map_or_else(Vec::new, |v| v.bounds()),
        )
        .collect()
}

/// Stage 2: maximize FTI_cr under the kinematic constraints (link ratio,
/// Grashof, QRR, amplitude, box); no aerodynamics.
#[derive(Debug, Clone)]
pub struct SeedProblem {
    /// The evaluator (its FTI constraint is not used here).
    pub evaluator: Evaluator,
    /// Variable bounds.
    pub bounds: Vec<(f64, f64)>,
    /// Counts evaluations for the progress display.
    pub progress: Stage,
}

impl Problem for SeedProblem {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn n_constraints(&self) -> usize {
        5
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        self.progress.inc(1);
        let layout: Vec<P2> = self.evaluator.space().layout_from_design(x);
        let (_, k) = self
            .evaluator
            .kinematics(&layout)
            .map_err(|e| EvalFailure::new(e.to_string()))?;
        let g = self.evaluator.constraints(&k).values;
        Ok(Evaluation::constrained(
            vec![-k.fti_cr],
            vec![g[0], g[1], g[2], g[3], g[5]],
        ))
    }
}

/// The Pareto objectives of an evaluated design, (−L̄, P̄) at the design
/// frequency; `None` without aerodynamics, or with aerodynamics that
/// [`super::check_usable`] refuses.
pub(crate) fn pareto_objectives(d: &DesignEvaluation) -> Option<Vec<f64>> {
    d.aero
        .as_ref()
        .filter(|a| super::check_usable(&a.summary).is_ok())
        .map(|a| vec![-a.summary.mean_lift, a.summary.mean_power])
}

/// Stage 3: minimize (−L̄, P̄) at the design frequency under all six constraints.
#[derive(Debug, Clone)]
pub struct ParetoProblem {
    /// The evaluator.
    pub evaluator: Evaluator,
    /// Variable bounds.
    pub bounds: Vec<(f64, f64)>,
    /// Counts what the constraints reject (for the report).
    pub tally: Arc<RejectionTally>,
    /// Keeps the feasible evaluations, so that the front's details need
    /// no second solve (`None`: keep nothing).
    pub cache: Option<Arc<EvaluationCache>>,
}

/// The feasible evaluations of a search, by design vector (bit for bit):
/// the evaluator is a pure function of the design, so a kept evaluation is
/// exactly what evaluating again would give.
#[derive(Debug, Default)]
pub struct EvaluationCache {
    kept: Mutex<HashMap<Vec<u64>, DesignEvaluation>>,
}

impl EvaluationCache {
    fn key(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    /// Keeps `d` as the evaluation of `x`.
    pub fn insert(&self, x: &[f64], d: DesignEvaluation) {
        if let Ok(mut m) = self.kept.lock() {
            m.insert(Self::key(x), d);
        }
    }

    /// Removes and returns the evaluation of `x`, if kept.
    pub fn take(&self, x: &[f64]) -> Option<DesignEvaluation> {
        self.kept.lock().ok()?.remove(&Self::key(x))
    }

    /// Number of evaluations kept.
    pub fn len(&self) -> usize {
        self.kept.lock().map_or(0, |m| m.len())
    }

    /// Whether nothing is kept.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl ParetoProblem {
    /// Full evaluation of a design (used again for the final front).
    pub fn evaluate_design(&self, x: &[f64]) -> Result<DesignEvaluation, EvalFailure> {
        self.evaluator
            .evaluate(x, false)
            .map_err(|e| EvalFailure::new(e.to_string()))
    }
}

impl Problem for ParetoProblem {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        6
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalFailure> {
        let d = match self.evaluate_design(x) {
            Ok(d) => d,
            Err(e) => {
                self.tally.count(None);
                return Err(e);
            }
        };
        // Aerodynamics that ran but make no usable lift (or power) are a
        // failed evaluation, not a point of the front: with them the
        // near-zero-lift end of the front would be round-off.
        if let Some(a) = &d.aero
            && let Err(e) = super::check_usable(&a.summary)
        {
            self.tally.count(None);
            return Err(EvalFailure::new(e.to_string()));
        }
        self.tally.count(Some(&d.constraints.values));
        let g = d.constraints.values.to_vec();
        Ok(match pareto_objectives(&d) {
            Some(o) => {
                if let Some(c) = &self.cache {
                    c.insert(x, d);
                }
                Evaluation::constrained(o, g)
            }
            None => Evaluation::infeasible(g),
        })
    }
}
