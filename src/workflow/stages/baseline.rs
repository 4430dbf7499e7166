//! Stage 1: the reference design, evaluated as leniently as a comparison
//! allows.

use super::{Context, Plan, WorkflowStage};
use crate::error::FlapError;
use crate::evaluate::{DesignEvaluation, Evaluator};
use crate::topology::P2;
use crate::workflow::record::{DesignRecord, check_usable, flown, record};

/// Evaluates the reference design (checkpoint `baseline.json`, and
/// `baseline.csv`): a result to report even outside the constraints, or
/// without aerodynamics; it stops the run only when the aerodynamic model
/// itself failed (a solve that diverged or a setting the solver refuses, which would fail every design alike).
#[derive(Debug, Clone, Copy, Default)]
pub struct BaselineStage;

impl WorkflowStage for BaselineStage {
    type Output = DesignRecord;
    const NAME: &'static str = "baseline";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<DesignRecord, FlapError> {
        if let Some(b) = ctx.dir.read_json("baseline.json")? {
            return Ok(b);
        }
        let layout = &plan.baseline_layout;
        let d = evaluate_baseline(&plan.evaluator, layout, &plan.baseline_label)?;
        let x = plan.with_pitch(&plan.space.design_from_layout(layout));
        let f = flown(&plan.evaluator, &x, &d, plan.target_lift);
        let r = record(None, x, &d, f, plan.target_lift, None);
        ctx.dir.write_json("baseline.json", &r)?;
        ctx.dir.write_table(
            "baseline.csv",
            &crate::workflow::design_table(&plan.columns, std::slice::from_ref(&r)),
        )?;
        Ok(r)
    }
}

/// The reference design's evaluation, as lenient as a comparison allows.
///
/// A reference that violates constraints, whose mechanism does not complete
/// a regular cycle (no aerodynamics run), or whose sweep a model's input
/// check refuses (the sweep is this design's own) is a result: the reason
/// is kept in [`DesignEvaluation::aero_error`], every saving is NaN, and the
/// search still starts from it. Aerodynamics that ran and came out
/// unusable ([`check_usable`]), or a solve that failed (diverged, did not
/// converge, or a solver setting it refuses), stop the run with
/// [`FlapError::Evaluation`]: every design shares the model and pitch that
/// failed here, so the search could only collect failures, and there would
/// be no reference to rescale the others against.
pub(crate) fn evaluate_baseline(
    evaluator: &Evaluator,
    layout: &[P2],
    label: &str,
) -> Result<DesignEvaluation, FlapError> {
    let stop = |why: String| {
        FlapError::Evaluation(format!(
            "the {label}'s aerodynamics failed ({why}); every design is evaluated with the same aerodynamic model and pitch, so the run stops before the search: check the model and pitch settings (--aero, --pitch)"
        ))
    };
    let d = evaluator.evaluate_layout_keeping(layout, |e| {
        if solve_failed(&e) {
            Err(stop(e.to_string()))
        } else {
            Ok(e.to_string())
        }
    })?;
    if let Some(a) = &d.aero
        && let Err(e) = check_usable(&a.summary)
    {
        return Err(stop(match e {
            FlapError::Evaluation(m) => m,
            other => other.to_string(),
        }));
    }
    Ok(d)
}

/// Whether an aerodynamic error is the solve failing (a solution that
/// became non-finite, a passive coupling that did not converge, a lattice
/// or setting the solver refuses) rather than an input check refusing one
/// design's sweep: the former would fail every design alike.
pub(crate) fn solve_failed(e: &FlapError) -> bool {
    use uvlm2d::UvlmError as U2;
    use uvlm3d::Uvlm3dError as U3;
    matches!(
        e,
        FlapError::Uvlm(
            U2::Diverged { .. }
                | U2::CouplingNotConverged { .. }
                | U2::IndefiniteMassMatrix { .. }
                | U2::ZeroPanels
                | U2::ZeroTimeDivisor
                | U2::InvalidParameter { .. }
                | U2::InvalidStopper { .. }
        ) | FlapError::Uvlm3d(
            U3::Diverged { .. }
                | U3::SingularLattice
                | U3::EmptyLattice { .. }
                | U3::InvalidParameter { .. }
                | U3::InvalidPlanform(_)
        ) | FlapError::WingPower(wing_power::WingPowerError::NonFiniteResult { .. })
    )
}
