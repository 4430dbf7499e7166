//! Stage 2: feasible seeds, by maximizing FTI_cr under the kinematic
//! constraints.

use argmin::core::{Executor, State};
use moo_search::PatternSearch;

use super::{Context, Plan, WorkflowStage};
use crate::error::FlapError;
use crate::observe::Stage;
use crate::output::{Table, csv_float};
use crate::workflow::problems::{SeedProblem, design_bounds};
use crate::workflow::record::DesignRecord;

/// Maximizes FTI_cr by pattern search from the baseline and from small
/// deterministic perturbations of it (`seed_runs` runs of
/// `seed_evaluations` each); keeps the feasible optima (checkpoint
/// `seeds.json`, and `seeds.csv`; each finished run in `seeds.jsonl`).
#[derive(Debug, Clone, Copy)]
pub struct SeedStage<'a> {
    /// The baseline the runs start from.
    pub base: &'a DesignRecord,
}

/// Feasible seeds: geometric design vectors and their FTI_cr.
pub type Seeds = Vec<(Vec<f64>, f64)>;

impl WorkflowStage for SeedStage<'_> {
    type Output = Seeds;
    const NAME: &'static str = "seeds";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<Seeds, FlapError> {
        if let Some(s) = ctx.dir.read_json("seeds.json")? {
            return Ok(s);
        }
        let config = &plan.config;
        let n_geo = plan.space.design_len();
        let budget = config.seed_runs as u64 * config.seed_evaluations;
        let st = Stage::start(ctx.observer, "seeds (FTI)", budget);
        let sp = SeedProblem {
            evaluator: plan.evaluator.clone(),
            // The seeds are kinematic: the geometry only.
            bounds: design_bounds(&plan.evaluator)[..n_geo].to_vec(),
            progress: st.clone(),
        };
        // One journal line per run (its feasible optimum, or none), so a
        // kill loses at most the run under way.
        let mut journal = ctx.dir.journal::<Option<(Vec<f64>, f64)>>("seeds.jsonl")?;
        let done = journal.records().len();
        st.set_position(done as u64 * config.seed_evaluations);
        for run in done..config.seed_runs {
            let x0 = perturbed(&self.base.x[..n_geo], run);
            journal.append(best_feasible(&sp, x0, config.seed_evaluations)?)?;
            // A run may stop early: count it as its whole budget.
            st.set_position((run as u64 + 1) * config.seed_evaluations);
        }
        st.finish();
        let out: Seeds = journal.records().iter().flatten().cloned().collect();
        ctx.dir.write_json("seeds.json", &out)?;
        ctx.dir
            .write_table("seeds.csv", &seed_table(&plan.columns[..n_geo], &out))?;
        Ok(out)
    }
}

/// The start of seeding run `run`: the baseline, then small deterministic
/// perturbations of it.
fn perturbed(x: &[f64], run: usize) -> Vec<f64> {
    let mut x0 = x.to_vec();
    for (i, v) in x0.iter_mut().enumerate() {
        *v += 0.05 * run as f64 * (((i * 7 + run * 13) % 5) as f64 - 2.0) / 2.0;
    }
    x0
}

/// One pattern-search run from `x0`: its optimum and FTI_cr when feasible.
fn best_feasible(
    sp: &SeedProblem,
    x0: Vec<f64>,
    evaluations: u64,
) -> Result<Option<(Vec<f64>, f64)>, FlapError> {
    let solver = PatternSearch::new()
        .with_mesh(0.05, 1e-4)?
        .with_max_evaluations(evaluations);
    let res = Executor::new(sp.clone(), solver)
        .configure(|s| s.param(x0).max_iters(evaluations))
        .run()
        .map_err(|e| FlapError::Evaluation(format!("seeding: {e}")))?;
    let Some(p) = res.state().get_best_param() else {
        return Ok(None);
    };
    let Ok(ev) = moo_search::Problem::evaluate(sp, p) else {
        return Ok(None);
    };
    let feasible = ev.constraints.iter().all(|g| *g <= 0.0);
    let fti = ev.objectives.as_ref().map_or(0.0, |o| -o[0]);
    Ok(feasible.then(|| (p.clone(), fti)))
}

fn seed_table(names: &[String], seeds: &[(Vec<f64>, f64)]) -> Table {
    let mut t = Table {
        header: vec!["fti_cr".into()],
        rows: Vec::new(),
    };
    t.header.extend(names.iter().cloned());
    for (x, fti) in seeds {
        let mut row = vec![csv_float(*fti)];
        row.extend(x.iter().map(|v| csv_float(*v)));
        t.rows.push(row);
    }
    t
}
