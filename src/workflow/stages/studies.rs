//! Stages 5–7: the kinematic tolerance study of the whole front, the
//! robust selection from an aerodynamic study of its shortlist, and the
//! selected design's re-check in the tighter band.

use super::{Context, Plan, WorkflowStage};
use crate::error::FlapError;
use crate::evaluate::Evaluator;
use crate::observe::Stage;
use crate::workflow::fidelity::Correction;
use crate::workflow::record::DesignRecord;
use crate::workflow::robust::{
    Reference, ToleranceRecord, ToleranceSettings, ToleranceStats, tolerance_study_corrected,
    tolerance_study_with_progress,
};

/// The kinematic tolerance study (Sobol samples in the main band) of every
/// Pareto design, journalled design by design in `tolerance.jsonl`, with
/// the statistics in `tolerance.csv`.
#[derive(Debug, Clone, Copy)]
pub struct ToleranceStage<'a> {
    /// The Pareto set.
    pub pareto: &'a [DesignRecord],
}

impl WorkflowStage for ToleranceStage<'_> {
    type Output = Vec<ToleranceRecord>;
    const NAME: &'static str = "tolerance";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<Vec<ToleranceRecord>, FlapError> {
        let designs: Vec<usize> = (0..self.pareto.len()).collect();
        Studies::new(plan, self.pareto).run(ctx, "tolerance", &designs, None)
    }
}

/// The robust-selection rule ([`crate::workflow::SelectionRule`]): the
/// shortlist from the kinematic studies, its aerodynamic tolerance studies
/// (journalled in `shortlist.jsonl`, statistics in `shortlist.csv`), and
/// the best-scoring design.
#[derive(Debug, Clone, Copy)]
pub struct SelectionStage<'a> {
    /// The Pareto set.
    pub pareto: &'a [DesignRecord],
    /// Its kinematic tolerance studies.
    pub tolerance: &'a [ToleranceRecord],
    /// The reference the savings are measured against.
    pub reference: Reference,
}

/// The selection's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    /// The shortlist's aerodynamic tolerance studies.
    pub shortlist: Vec<ToleranceRecord>,
    /// The selected design's index in the Pareto set.
    pub selected: Option<usize>,
}

impl WorkflowStage for SelectionStage<'_> {
    type Output = Selection;
    const NAME: &'static str = "selection";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<Selection, FlapError> {
        let rule = &plan.config.selection;
        let savings: Vec<f64> = self.pareto.iter().map(|d| d.power_saving_pct).collect();
        let short = rule.shortlist(
            self.tolerance,
            &savings,
            plan.config.fti_min,
            plan.evaluator.config().phi_min.to_degrees(),
        );
        let shortlist =
            Studies::new(plan, self.pareto).run(ctx, "shortlist", &short, Some(self.reference))?;
        let selected = shortlist
            .iter()
            .max_by(|a, b| rule.score(a).total_cmp(&rule.score(b)))
            .map(|r| r.stats.design);
        Ok(Selection {
            shortlist,
            selected,
        })
    }
}

/// The selected design's aerodynamic tolerance study in the re-check band
/// (checkpoint `recheck.json`, and `recheck.csv`); `None` without a
/// selected design.
#[derive(Debug, Clone, Copy)]
pub struct RecheckStage<'a> {
    /// The Pareto set.
    pub pareto: &'a [DesignRecord],
    /// The selected design's index in it.
    pub selected: Option<usize>,
    /// The reference the savings are measured against.
    pub reference: Reference,
}

impl WorkflowStage for RecheckStage<'_> {
    type Output = Option<ToleranceRecord>;
    const NAME: &'static str = "recheck";

    fn run(self, plan: &Plan, ctx: &mut Context<'_>) -> Result<Option<ToleranceRecord>, FlapError> {
        let Some(i) = self.selected else {
            return Ok(None);
        };
        if let Some(r) = ctx.dir.read_json::<ToleranceRecord>("recheck.json")? {
            return Ok(Some(r));
        }
        let settings = ToleranceSettings {
            tolerance_mm: plan.config.recheck_mm,
            ..plan.tolerance
        };
        let st = Stage::start(ctx.observer, "recheck", settings.samples as u64);
        let studies = Studies::new(plan, self.pareto);
        let r = studies.aero_study(ctx, &self.pareto[i], i, settings, self.reference, &|| {
            st.inc(1)
        })?;
        st.finish();
        ctx.dir.write_json("recheck.json", &r)?;
        ctx.dir
            .write_csv("recheck.csv", std::slice::from_ref(&r.stats))?;
        Ok(Some(r))
    }
}

/// The journalled tolerance studies of a list of Pareto designs, one record
/// per design in `<name>.jsonl`, resumed where the journal ends, with
/// per-sample progress; the statistics go to `<name>.csv`.
struct Studies<'a> {
    evaluator: &'a Evaluator,
    /// The cheap model of a multi-fidelity run's aerodynamic samples.
    samples: Option<&'a Evaluator>,
    pareto: &'a [DesignRecord],
    settings: ToleranceSettings,
}

impl<'a> Studies<'a> {
    fn new(plan: &'a Plan, pareto: &'a [DesignRecord]) -> Self {
        Self {
            evaluator: &plan.evaluator,
            samples: plan.sample_evaluator.as_ref(),
            pareto,
            settings: plan.tolerance,
        }
    }

    fn run(
        &self,
        ctx: &mut Context<'_>,
        name: &str,
        designs: &[usize],
        reference: Option<Reference>,
    ) -> Result<Vec<ToleranceRecord>, FlapError> {
        // The shortlist's time belongs to the selection stage.
        let stage = if reference.is_some() {
            "selection"
        } else {
            name
        };
        let label = if reference.is_some() {
            format!("{name} aero")
        } else {
            name.to_string()
        };
        let mut journal = ctx
            .dir
            .journal::<ToleranceRecord>(&format!("{name}.jsonl"))?;
        let per = self.settings.samples as u64;
        let st = Stage::start(ctx.observer, &label, per * designs.len() as u64);
        st.set_position(per * journal.records().len() as u64);
        for &i in designs.iter().skip(journal.records().len()) {
            let d = &self.pareto[i];
            let progress = || st.inc(1);
            let r = match reference {
                Some(rf) => self.aero_study(ctx, d, i, self.settings, rf, &progress)?,
                None => tolerance_study_with_progress(
                    &*self.evaluator.for_design(&d.x)?,
                    d.index.unwrap_or(i),
                    &d.layout,
                    self.settings,
                    None,
                    &progress,
                )?,
            };
            journal.append(r)?;
            ctx.charge(stage)?;
        }
        st.finish();
        let records = journal.records().to_vec();
        let stats: Vec<ToleranceStats> = records.iter().map(|r| r.stats.clone()).collect();
        ctx.dir.write_csv(&format!("{name}.csv"), &stats)?;
        ctx.charge(stage)?;
        Ok(records)
    }

    /// The aerodynamic tolerance study of Pareto design `d` (index `i`):
    /// full fidelity, or in a multi-fidelity run the cheap samples carried
    /// to the full model's level by the nominal design's [`Correction`].
    /// A design the correction cannot carry (the cheap model gives it no
    /// positive lift, power or torque) is studied at full fidelity.
    fn aero_study(
        &self,
        ctx: &Context<'_>,
        d: &DesignRecord,
        i: usize,
        settings: ToleranceSettings,
        reference: Reference,
        progress: &(dyn Fn() + Sync),
    ) -> Result<ToleranceRecord, FlapError> {
        let design = d.index.unwrap_or(i);
        if let Some(cheap) = self.samples {
            let cheap = cheap.for_design(&d.x)?;
            let full = [d.lift_n, d.power_w, d.peak_torque_nm];
            let nominal = cheap.evaluate_layout(&d.layout, true)?;
            match nominal
                .aero
                .as_ref()
                .map(|a| Correction::between(full, &a.summary))
            {
                Some(Ok(c)) => {
                    return tolerance_study_corrected(
                        &cheap, design, &d.layout, settings, reference, c, progress,
                    );
                }
                Some(Err(e)) => ctx
                    .observer
                    .note(&format!("design {design}: studied at full fidelity: {e}")),
                None => ctx.observer.note(&format!(
                    "design {design}: studied at full fidelity (no cheap nominal)"
                )),
            }
        }
        // The design's own hinge, when its stiffness is a design variable.
        tolerance_study_with_progress(
            &*self.evaluator.for_design(&d.x)?,
            design,
            &d.layout,
            settings,
            Some(reference),
            progress,
        )
    }
}
