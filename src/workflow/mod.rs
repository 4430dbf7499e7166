//! The paper's full workflow for one topology (paper §Optimization
//! constraints and parameters, §Results), resumable stage by stage:
//!
//! 1. evaluate the reconstructed baseline;
//! 2. maximize FTI_cr from the baseline under the kinematic constraints
//!    (pattern search) to get feasible seeds;
//! 3. Pareto search (−L̄, P̄) at 15 Hz under all six constraints;
//! 4. rescale every design to the target lift (120 gf per wing): frequency,
//!    power, peak input torque, % power saving and % torque change;
//! 5. tolerance analysis of every Pareto design (Sobol samples, ±0.5 mm on a
//!    10 mm crank), kinematics only;
//! 6. the robust-selection rule: singularity cut, FTI and φ0 means, then an
//!    aerodynamic tolerance study of the shortlist scored by power saving
//!    against torque increase; re-check of the selected design at ±0.15 mm.
//!
//! Every stage writes its result under the run directory as soon as it is
//! done; the Pareto search checkpoints its full state every iteration and the
//! tolerance studies are journalled design by design, so a killed run
//! resumes without redoing finished work.

pub mod problems;
pub mod robust;

use argmin::core::{Executor, State};
use indicatif::{ProgressBar, ProgressStyle};
use moo_search::{Control, ParetoSearch, ParetoSearchConfig, PatternSearch};
use serde::{Deserialize, Serialize};
use uvlm2d::SolverConfig;
use wing_power::units;

use crate::baseline::Baseline;
use crate::error::FlapError;
use crate::evaluate::{AeroModel, DesignEvaluation, Evaluator, EvaluatorConfig};
use crate::output::RunDir;
use std::sync::Arc;

use crate::space::DesignSpace;
use crate::topology::{P2, Topology};
pub use problems::{ParetoProblem, SeedProblem, design_bounds};
pub use robust::{
    Reference, SelectionRule, ToleranceRecord, ToleranceSettings, ToleranceStats, tolerance_study,
};

/// Settings of a workflow run.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WorkflowConfig {
    /// Aerodynamic model used everywhere.
    pub aero: AeroModel,
    /// Seed of every random choice.
    pub seed: u64,
    /// FTI_cr maximization runs (each from a slightly perturbed baseline).
    pub seed_runs: usize,
    /// Evaluation budget of each seeding run.
    pub seed_evaluations: u64,
    /// Evaluation budget of the Pareto search.
    pub pareto_evaluations: u64,
    /// Target Pareto-set size (paper: 60).
    pub pareto_size: usize,
    /// FTI_min of the Pareto stage (paper: 0.65).
    pub fti_min: f64,
    /// Target lift per wing for the comparisons, gram-force (paper: 120).
    pub target_lift_gf: f64,
    /// Main tolerance study (paper: ±0.5 mm, 10 mm crank, 100 Sobol samples).
    pub tolerance: ToleranceSettings,
    /// Re-check tolerance of the selected design, mm (paper: ±0.15).
    pub recheck_mm: f64,
    /// The robust-selection rule.
    pub selection: SelectionRule,
    /// Show progress bars on stderr.
    pub progress: bool,
}

impl WorkflowConfig {
    /// The paper's settings, with budgets sized for a two-core machine.
    pub fn paper() -> Self {
        Self {
            aero: AeroModel::Uvlm(SolverConfig::default()),
            seed: 2026,
            seed_runs: 3,
            seed_evaluations: 1500,
            pareto_evaluations: 3000,
            pareto_size: 60,
            fti_min: 0.65,
            target_lift_gf: 120.0,
            tolerance: ToleranceSettings {
                tolerance_mm: 0.5,
                crank_mm: 10.0,
                samples: 100,
            },
            recheck_mm: 0.15,
            selection: SelectionRule::default(),
            progress: true,
        }
    }

    /// The same code path with small budgets and a coarse UVLM: a smoke run.
    pub fn quick() -> Self {
        let mut c = Self::paper();
        c.aero = AeroModel::Uvlm(
            SolverConfig::default()
                .with_panels(8)
                .with_time_divisor(1)
                .with_cycles(2.0),
        );
        c.seed_runs = 1;
        c.seed_evaluations = 200;
        c.pareto_evaluations = 120;
        c.pareto_size = 12;
        c.tolerance.samples = 16;
        c.selection.shortlist = 1;
        c.selection.min_keep = 2;
        c
    }
}

/// One design with everything the report needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignRecord {
    /// Index in the Pareto set (sorted by mean power); `None` for the baseline.
    pub index: Option<usize>,
    /// Design vector.
    pub x: Vec<f64>,
    /// Node layout at the initial crank angle.
    pub layout: Vec<P2>,
    /// Amplitude φ0, degrees.
    pub phi0_deg: f64,
    /// Critical FTI.
    pub fti_cr: f64,
    /// Measured quick-return ratio.
    pub qrr: f64,
    /// Constraint values g ≤ 0.
    pub constraints: [f64; 6],
    /// Mean lift coefficient.
    pub c_l: f64,
    /// Mean drag coefficient.
    pub c_d: f64,
    /// Mean lift at the design frequency, N (per wing).
    pub lift_n: f64,
    /// Mean power at the design frequency, W.
    pub power_w: f64,
    /// Peak input torque at the design frequency, N·m.
    pub peak_torque_nm: f64,
    /// Frequency for the target lift, Hz.
    pub target_frequency_hz: f64,
    /// Mean power at the target lift, W.
    pub target_power_w: f64,
    /// Peak input torque at the target lift, kg·cm.
    pub target_torque_kg_cm: f64,
    /// Power saving vs the baseline at equal lift, %.
    pub power_saving_pct: f64,
    /// Peak-torque change vs the baseline at equal lift, %.
    pub torque_change_pct: f64,
    /// Last-cycle sweep and forces (t̃, Ω̃, α, C_L) for the figures.
    pub history: Option<crate::evaluate::SweepHistory>,
}

fn record(
    index: Option<usize>,
    x: Vec<f64>,
    d: &DesignEvaluation,
    target_lift: f64,
    reference: Option<&Reference>,
) -> Result<DesignRecord, FlapError> {
    let a = d
        .aero
        .as_ref()
        .ok_or_else(|| FlapError::Evaluation("design has no aerodynamic result".into()))?;
    let s = &a.summary;
    let op = s.at_lift(target_lift)?;
    let b = op.in_builder_units();
    let (saving, torque) = match reference {
        Some(r) => (
            100.0 * (1.0 - op.mean_power / r.power),
            100.0 * (op.peak_input_torque / r.peak_torque - 1.0),
        ),
        None => (0.0, 0.0),
    };
    Ok(DesignRecord {
        index,
        x,
        layout: d.layout.clone(),
        phi0_deg: d.kinematics.phi0.to_degrees(),
        fti_cr: d.kinematics.fti_cr,
        qrr: d.kinematics.qrr,
        constraints: d.constraints.values,
        c_l: s.mean_lift_coefficient,
        c_d: s.mean_drag_coefficient,
        lift_n: s.mean_lift,
        power_w: s.design_power(),
        peak_torque_nm: s.peak_input_torque,
        target_frequency_hz: b.frequency_hz,
        target_power_w: b.power_watts,
        target_torque_kg_cm: b.peak_torque_kg_cm,
        power_saving_pct: saving,
        torque_change_pct: torque,
        history: Some(a.history.clone()),
    })
}

/// Everything a finished run produced.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WorkflowResult {
    /// Short label of the design space (e.g. "D").
    pub label: String,
    /// Its long title.
    pub title: String,
    /// Node pairs to draw.
    pub drawing_links: Vec<(usize, usize)>,
    /// What the baseline is ("reconstructed baseline", "reference design").
    pub baseline_label: String,
    /// The settings.
    pub config: WorkflowConfig,
    /// The reconstructed baseline.
    pub baseline: DesignRecord,
    /// Feasible seeds from stage 2 (design vectors) and their FTI_cr.
    pub seeds: Vec<(Vec<f64>, f64)>,
    /// The Pareto set, sorted by mean power.
    pub pareto: Vec<DesignRecord>,
    /// Kinematic tolerance study of each Pareto design.
    pub tolerance: Vec<ToleranceRecord>,
    /// Aerodynamic tolerance studies of the shortlist.
    pub shortlist: Vec<ToleranceRecord>,
    /// Index of the selected design in `pareto`.
    pub selected: Option<usize>,
    /// Re-check of the selected design at the tighter tolerance.
    pub recheck: Option<ToleranceRecord>,
    /// Wall time of each stage, seconds.
    pub timings: Vec<(String, f64)>,
}

fn bar(show: bool, len: u64, what: &str) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{prefix:>14} [{bar:30}] {pos}/{len} {msg} ({elapsed})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    pb.set_prefix(what.to_string());
    pb
}

/// Runs (or resumes) the whole workflow for one of the paper's topologies,
/// starting from its shipped reconstructed baseline.
pub fn run(
    topology: Topology,
    config: &WorkflowConfig,
    dir: &RunDir,
) -> Result<WorkflowResult, FlapError> {
    let b = Baseline::shipped(topology);
    run_space(
        Arc::new(topology),
        &b.label,
        &b.layout,
        b.region(),
        config,
        dir,
    )
}

/// Runs (or resumes) the workflow for any design space, from the layout of
/// a reference design (the baseline every saving is measured against,
/// described by `baseline_label` in reports) and a box `region`.
pub fn run_space(
    space: Arc<dyn DesignSpace>,
    baseline_label: &str,
    baseline_layout: &[P2],
    region: Vec<P2>,
    config: &WorkflowConfig,
    dir: &RunDir,
) -> Result<WorkflowResult, FlapError> {
    dir.write_json("config.json", config)?;
    let mut timings = Vec::new();
    let mut clock = std::time::Instant::now();
    let mut lap = |name: &str, timings: &mut Vec<(String, f64)>| {
        timings.push((name.to_string(), clock.elapsed().as_secs_f64()));
        clock = std::time::Instant::now();
    };
    let target_lift = units::gram_force_to_newtons(config.target_lift_gf);
    let mut ecfg = EvaluatorConfig::with_r_max(space.r_max(), region);
    ecfg.aero = config.aero.clone();
    ecfg.fti_min = config.fti_min;
    let evaluator = Evaluator::for_space(space.clone(), ecfg)?;

    // 1. Baseline.
    let base: DesignRecord = match dir.read_json("baseline.json")? {
        Some(b) => b,
        None => {
            let d = evaluator.evaluate_layout(baseline_layout, true)?;
            let x = space.design_from_layout(baseline_layout);
            let r = record(None, x, &d, target_lift, None)?;
            dir.write_json("baseline.json", &r)?;
            dir.write_csv("baseline.csv", &[ParetoRow::from(&r)])?;
            r
        }
    };
    let reference = Reference {
        power: base.target_power_w,
        peak_torque: units::kg_cm_to_newton_metres(base.target_torque_kg_cm),
        target_lift,
    };
    lap("baseline", &mut timings);

    // 2. Feasible seeds: maximize FTI_cr under the kinematic constraints.
    let bounds = design_bounds(&evaluator);
    let seeds: Vec<(Vec<f64>, f64)> = match dir.read_json("seeds.json")? {
        Some(s) => s,
        None => {
            let sp = SeedProblem {
                evaluator: evaluator.clone(),
                bounds: bounds.clone(),
            };
            let pb = bar(config.progress, config.seed_runs as u64, "seeds (FTI)");
            let mut out = Vec::new();
            for run in 0..config.seed_runs {
                let mut x0 = base.x.clone();
                // Later runs start from a small deterministic perturbation.
                for (i, v) in x0.iter_mut().enumerate() {
                    *v += 0.05 * run as f64 * (((i * 7 + run * 13) % 5) as f64 - 2.0) / 2.0;
                }
                let solver = PatternSearch::new()
                    .with_mesh(0.05, 1e-4)?
                    .with_max_evaluations(config.seed_evaluations);
                let res = Executor::new(sp.clone(), solver)
                    .configure(|s| s.param(x0).max_iters(config.seed_evaluations))
                    .run()
                    .map_err(|e| FlapError::Evaluation(format!("seeding: {e}")))?;
                if let Some(p) = res.state().get_best_param() {
                    let pt = moo_search::Problem::evaluate(&sp, p);
                    if let Ok(ev) = pt {
                        let feasible = ev.constraints.iter().all(|g| *g <= 0.0);
                        let fti = ev.objectives.as_ref().map_or(0.0, |o| -o[0]);
                        if feasible {
                            out.push((p.clone(), fti));
                        }
                    }
                }
                pb.inc(1);
            }
            pb.finish_and_clear();
            dir.write_json("seeds.json", &out)?;
            let rows: Vec<SeedRow> = out
                .iter()
                .map(|(x, fti)| SeedRow {
                    fti_cr: *fti,
                    design: x
                        .iter()
                        .map(|v| format!("{v:.9}"))
                        .collect::<Vec<_>>()
                        .join(" "),
                })
                .collect();
            dir.write_csv("seeds.csv", &rows)?;
            out
        }
    };
    lap("seeds", &mut timings);

    // 3. Pareto search, checkpointed every iteration.
    let problem = ParetoProblem {
        evaluator: evaluator.clone(),
        bounds: bounds.clone(),
    };
    let pareto: Vec<DesignRecord> = match dir.read_json("pareto.json")? {
        Some(p) => p,
        None => {
            let mut solver: ParetoSearch = match dir.read_json("pareto_state.json")? {
                Some(s) => s,
                None => {
                    let pc = ParetoSearchConfig::default()
                        .max_evaluations(config.pareto_evaluations)
                        .target_size(config.pareto_size)
                        .mesh(0.1, 1e-4)
                        .seed(config.seed)
                        .reference_point(vec![0.0, 3.0 * base.power_w]);
                    let mut s = ParetoSearch::new(&problem, pc)?;
                    let mut sx: Vec<Vec<f64>> = seeds.iter().map(|s| s.0.clone()).collect();
                    sx.push(base.x.clone());
                    s = s.with_seeds(&sx)?;
                    s
                }
            };
            let pb = bar(config.progress, config.pareto_evaluations, "pareto");
            let mut write_err = None;
            let outcome = solver.run(&problem, |p, s| {
                pb.set_position(p.evaluations);
                pb.set_message(format!("front {}", p.front_size));
                if let Err(e) = dir.write_json("pareto_state.json", s) {
                    write_err = Some(e);
                    return Control::Stop;
                }
                Control::Continue
            })?;
            pb.finish_and_clear();
            if let Some(e) = write_err {
                return Err(e);
            }
            let mut front: Vec<_> = outcome
                .front
                .iter()
                .filter(|p| p.is_feasible() && p.objectives.is_some())
                .collect();
            front.sort_by(|a, b| {
                let pa = a.objectives.as_ref().map_or(0.0, |o| o[1]);
                let pb = b.objectives.as_ref().map_or(0.0, |o| o[1]);
                pa.total_cmp(&pb)
            });
            let pb = bar(config.progress, front.len() as u64, "front detail");
            let mut recs = Vec::with_capacity(front.len());
            for (i, p) in front.iter().enumerate() {
                let d = problem
                    .evaluate_design(&p.x)
                    .map_err(|e| FlapError::Evaluation(e.reason))?;
                recs.push(record(
                    Some(i),
                    p.x.clone(),
                    &d,
                    target_lift,
                    Some(&reference),
                )?);
                pb.inc(1);
            }
            pb.finish_and_clear();
            dir.write_json("pareto.json", &recs)?;
            let rows: Vec<ParetoRow> = recs.iter().map(ParetoRow::from).collect();
            dir.write_csv("pareto.csv", &rows)?;
            recs
        }
    };
    lap("pareto", &mut timings);

    // 5. Kinematic tolerance study of every Pareto design (journalled).
    let mut journal = dir.journal::<ToleranceRecord>("tolerance.jsonl")?;
    let pb = bar(config.progress, pareto.len() as u64, "tolerance");
    pb.set_position(journal.records().len() as u64);
    for d in pareto.iter().skip(journal.records().len()) {
        let r = tolerance_study(
            &evaluator,
            d.index.unwrap_or(0),
            &d.layout,
            config.tolerance,
            None,
        )?;
        journal.append(r)?;
        pb.inc(1);
    }
    pb.finish_and_clear();
    let tolerance = journal.records().to_vec();
    dir.write_csv(
        "tolerance.csv",
        &tolerance
            .iter()
            .map(|r| r.stats.clone())
            .collect::<Vec<_>>(),
    )?;
    lap("tolerance", &mut timings);

    // 6. Robust selection.
    let savings: Vec<f64> = pareto.iter().map(|d| d.power_saving_pct).collect();
    let short = config.selection.shortlist(
        &tolerance,
        &savings,
        config.fti_min,
        evaluator.config().phi_min.to_degrees(),
    );
    let mut sj = dir.journal::<ToleranceRecord>("shortlist.jsonl")?;
    let pb = bar(config.progress, short.len() as u64, "shortlist aero");
    pb.set_position(sj.records().len() as u64);
    for &i in short.iter().skip(sj.records().len()) {
        let r = tolerance_study(
            &evaluator,
            i,
            &pareto[i].layout,
            config.tolerance,
            Some(reference),
        )?;
        sj.append(r)?;
        pb.inc(1);
    }
    pb.finish_and_clear();
    let shortlist = sj.records().to_vec();
    dir.write_csv(
        "shortlist.csv",
        &shortlist
            .iter()
            .map(|r| r.stats.clone())
            .collect::<Vec<_>>(),
    )?;
    let selected = shortlist
        .iter()
        .max_by(|a, b| {
            config
                .selection
                .score(a)
                .total_cmp(&config.selection.score(b))
        })
        .map(|r| r.stats.design);
    lap("selection", &mut timings);
    let recheck = match selected {
        None => None,
        Some(i) => match dir.read_json::<ToleranceRecord>("recheck.json")? {
            Some(r) => Some(r),
            None => {
                let settings = ToleranceSettings {
                    tolerance_mm: config.recheck_mm,
                    ..config.tolerance
                };
                let r =
                    tolerance_study(&evaluator, i, &pareto[i].layout, settings, Some(reference))?;
                dir.write_json("recheck.json", &r)?;
                dir.write_csv("recheck.csv", std::slice::from_ref(&r.stats))?;
                Some(r)
            }
        },
    };
    lap("recheck", &mut timings);
    let result = WorkflowResult {
        label: space.label(),
        title: space.title(),
        drawing_links: space.drawing_links(),
        baseline_label: baseline_label.to_string(),
        config: config.clone(),
        baseline: base,
        seeds,
        pareto,
        tolerance,
        shortlist,
        selected,
        recheck,
        timings,
    };
    dir.write_json("result.json", &result)?;
    Ok(result)
}

/// One CSV row of the Pareto set.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ParetoRow {
    /// Index.
    pub index: usize,
    /// φ0, degrees.
    pub phi0_deg: f64,
    /// FTI_cr.
    pub fti_cr: f64,
    /// QRR.
    pub qrr: f64,
    /// C̄_L.
    pub c_l: f64,
    /// L̄ at 15 Hz, N.
    pub lift_n: f64,
    /// P̄ at 15 Hz, W.
    pub power_w: f64,
    /// Frequency for the target lift, Hz.
    pub target_frequency_hz: f64,
    /// Power at the target lift, W.
    pub target_power_w: f64,
    /// Peak torque at the target lift, kg·cm.
    pub target_torque_kg_cm: f64,
    /// Power saving vs baseline, %.
    pub power_saving_pct: f64,
    /// Torque change vs baseline, %.
    pub torque_change_pct: f64,
}

impl From<&DesignRecord> for ParetoRow {
    fn from(d: &DesignRecord) -> Self {
        Self {
            index: d.index.unwrap_or(0),
            phi0_deg: d.phi0_deg,
            fti_cr: d.fti_cr,
            qrr: d.qrr,
            c_l: d.c_l,
            lift_n: d.lift_n,
            power_w: d.power_w,
            target_frequency_hz: d.target_frequency_hz,
            target_power_w: d.target_power_w,
            target_torque_kg_cm: d.target_torque_kg_cm,
            power_saving_pct: d.power_saving_pct,
            torque_change_pct: d.torque_change_pct,
        }
    }
}

/// One CSV row of the seeding stage.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SeedRow {
    /// FTI_cr reached.
    pub fti_cr: f64,
    /// The design vector, space-separated.
    pub design: String,
}
