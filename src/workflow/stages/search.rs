//! Stages 3–4: the Pareto search (−L̄, P̄) at the design frequency under all
//! six constraints, and the front's records at the target lift.

use std::sync::Arc;

use moo_search::{Control, ParetoSearch, ParetoSearchConfig, Point};
use rayon::prelude::*;

use super::{Context, Plan, WorkflowStage};
use crate::error::FlapError;
use crate::evaluate::DesignEvaluation;
use crate::observe::Stage;
use crate::workflow::problems::{self, EvaluationCache, ParetoProblem, design_bounds};
use crate::workflow::record::{DesignRecord, design_table, flown, record};
use crate::workflow::rejections::RejectionTally;
use crate::workflow::robust::Reference;

/// The Pareto search from the seeds and the baseline, its whole state
/// saved in `pareto_state.json` (and the rejection counts in
/// `pareto_rejections.json`) after every iteration, so a killed search
/// resumes where it stopped.
#[derive(Debug, Clone)]
pub struct SearchStage<'a> {
    /// The baseline (a start point, and the hypervolume's scale).
    pub base: &'a DesignRecord,
    /// The feasible seeds (geometric vectors).
    pub seeds: &'a [(Vec<f64>, f64)],
    /// The rejection counters, resumed from the saved counts.
    pub tally: Arc<RejectionTally>,
}

/// What the search found: its feasible front sorted by mean power, and the
/// evaluations it kept (a full-fidelity search's, so the front's details
/// need no second solve).
#[derive(Debug)]
pub struct SearchFront {
    /// Feasible points with objectives, by increasing mean power.
    pub points: Vec<Point>,
    /// The kept evaluations, by design vector.
    pub cache: Option<Arc<EvaluationCache>>,
}

impl WorkflowStage for SearchStage<'_> {
    type Output = SearchFront;
    const NAME: &'static str = "pareto";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<SearchFront, FlapError> {
        let config = &plan.config;
        let problem = ParetoProblem {
            evaluator: plan
                .search_evaluator
                .clone()
                .unwrap_or_else(|| plan.evaluator.clone()),
            bounds: design_bounds(&plan.evaluator),
            tally: self.tally.clone(),
            // A full-fidelity search has already solved every front design.
            cache: plan
                .multi
                .is_none()
                .then(|| Arc::new(EvaluationCache::default())),
        };
        let mut solver: ParetoSearch = match ctx.dir.read_json("pareto_state.json")? {
            Some(s) => s,
            None => self.new_search(plan, &problem)?,
        };
        let st = Stage::start(ctx.observer, "pareto", config.pareto_evaluations);
        let mut write_err = None;
        let dir = ctx.dir;
        let outcome = solver.run(&problem, |p, s| {
            st.set_position(p.evaluations);
            st.set_message(format!("front {}", p.front_size));
            let saved = dir
                .write_json("pareto_state.json", s)
                .and_then(|()| dir.write_json("pareto_rejections.json", &self.tally.snapshot()))
                .and_then(|()| ctx.charge(Self::NAME));
            if let Err(e) = saved {
                write_err = Some(e);
                return Control::Stop;
            }
            Control::Continue
        })?;
        st.finish();
        if let Some(e) = write_err {
            return Err(e);
        }
        let mut points: Vec<Point> = outcome
            .front
            .into_iter()
            .filter(|p| p.is_feasible() && p.objectives.is_some())
            .collect();
        points.sort_by(|a, b| power_of(a).total_cmp(&power_of(b)));
        Ok(SearchFront {
            points,
            cache: problem.cache,
        })
    }
}

fn power_of(p: &Point) -> f64 {
    p.objectives.as_ref().map_or(0.0, |o| o[1])
}

impl SearchStage<'_> {
    /// A fresh search seeded with the seeds and the baseline.
    fn new_search(&self, plan: &Plan, problem: &ParetoProblem) -> Result<ParetoSearch, FlapError> {
        let config = &plan.config;
        let size = match &plan.multi {
            Some(m) => (config.pareto_size as f64 * m.screen_front).ceil() as usize,
            None => config.pareto_size,
        };
        let mut pc = ParetoSearchConfig::default()
            .max_evaluations(config.pareto_evaluations)
            .target_size(size)
            .mesh(0.1, 1e-4)
            .seed(config.seed);
        // Without a baseline power (its aerodynamics failed) the
        // hypervolume has no natural scale; it is only reported.
        let base = self.base;
        if base.power_w.is_finite() && base.power_w > 0.0 {
            pc = pc.reference_point(vec![0.0, 3.0 * base.power_w]);
        }
        let s = ParetoSearch::new(problem, pc)?;
        let mut sx: Vec<Vec<f64>> = self.seeds.iter().map(|s| plan.with_pitch(&s.0)).collect();
        sx.push(base.x.clone());
        Ok(s.with_seeds(&sx)?)
    }
}

/// The front's records at the target lift (checkpoint `pareto.json`, and
/// `pareto.csv`): every design's details from the full model (in a
/// multi-fidelity run the screened front is re-ranked there), a passive
/// wing flown at its own frequency, savings against the reference.
#[derive(Debug)]
pub struct FrontStage {
    /// What the search found.
    pub found: SearchFront,
    /// The reference the savings are measured against.
    pub reference: Reference,
}

impl FrontStage {
    /// The saved front, when the stage has run.
    ///
    /// # Errors
    /// A `pareto.json` that cannot be read.
    pub fn saved(ctx: &Context<'_>) -> Result<Option<Vec<DesignRecord>>, FlapError> {
        ctx.dir.read_json("pareto.json")
    }
}

impl WorkflowStage for FrontStage {
    type Output = Vec<DesignRecord>;
    const NAME: &'static str = "front";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<Vec<DesignRecord>, FlapError> {
        if let Some(p) = Self::saved(ctx)? {
            return Ok(p);
        }
        let mut kept = details(plan, ctx, &self.found);
        if plan.multi.is_some() {
            kept = full_fidelity_front(kept, plan.config.pareto_size);
        }
        // A passive wing is solved again at its own frequency: in
        // parallel, order-preserving, so deterministic.
        let flights: Vec<_> = kept
            .par_iter()
            .map(|(x, d)| flown(&plan.evaluator, x, d, plan.target_lift))
            .collect();
        // A design whose values cannot be rescaled is no front member
        // (the search already refuses unusable ones; this catches the
        // rescaling's own failures), and the indices stay contiguous.
        let mut recs: Vec<DesignRecord> = Vec::with_capacity(kept.len());
        for ((x, d), f) in kept.into_iter().zip(flights) {
            let r = record(
                Some(recs.len()),
                x,
                &d,
                f,
                plan.target_lift,
                Some(&self.reference),
            );
            match &r.aero_error {
                None => recs.push(r),
                Some(e) => ctx
                    .observer
                    .note(&format!("a front design was left out: {e}")),
            }
        }
        ctx.dir.write_json("pareto.json", &recs)?;
        ctx.dir
            .write_table("pareto.csv", &design_table(&plan.names, &recs))?;
        Ok(recs)
    }
}

/// The front's evaluations from the full model, one design per worker:
/// kept from the search (not after a resume), or solved.
fn details(
    plan: &Plan,
    ctx: &Context<'_>,
    found: &SearchFront,
) -> Vec<(Vec<f64>, DesignEvaluation)> {
    let front = &found.points;
    let st = Stage::start(ctx.observer, "front detail", front.len() as u64);
    let details: Vec<Result<DesignEvaluation, FlapError>> = front
        .par_iter()
        .map(|p| {
            let kept = found.cache.as_ref().and_then(|c| c.take(&p.x));
            let d = kept.map_or_else(|| plan.evaluator.evaluate(&p.x, false), Ok);
            st.inc(1);
            d
        })
        .collect();
    st.finish();
    let mut kept = Vec::with_capacity(front.len());
    for (i, (p, d)) in front.iter().zip(details).enumerate() {
        match d {
            Ok(d) => kept.push((p.x.clone(), d)),
            // The search evaluated it; a failure now would be a bug
            // worth seeing, but not a reason to lose the run.
            Err(e) => ctx
                .observer
                .note(&format!("front design {i}: re-evaluation failed: {e}")),
        }
    }
    kept
}

/// The designs of a screened front that no other one dominates at full
/// fidelity, thinned by crowding to `size`, sorted by mean power.
pub(crate) fn full_fidelity_front(
    designs: Vec<(Vec<f64>, DesignEvaluation)>,
    size: usize,
) -> Vec<(Vec<f64>, DesignEvaluation)> {
    let mut archive = moo_search::ParetoArchive::new(designs.len().max(1));
    for (x, d) in &designs {
        let outcome = match problems::pareto_objectives(d) {
            Some(o) if d.constraints.feasible() => Ok(moo_search::Evaluation::constrained(
                o,
                d.constraints.values.to_vec(),
            )),
            _ => Err(moo_search::EvalFailure::new(
                "no full-fidelity aerodynamics",
            )),
        };
        archive.insert(&moo_search::Point::from_outcome(x.clone(), outcome, 2, 6));
    }
    let kept = archive.reduced(size);
    let mut out: Vec<(Vec<f64>, DesignEvaluation)> = designs
        .into_iter()
        .filter(|(x, _)| kept.iter().any(|k| k.x == *x))
        .collect();
    out.sort_by(|a, b| {
        let power = |d: &DesignEvaluation| d.aero.as_ref().map_or(0.0, |a| a.summary.mean_power);
        power(&a.1).total_cmp(&power(&b.1))
    });
    out
}
