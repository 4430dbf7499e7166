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

pub mod fidelity;
pub mod problems;
pub mod robust;

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use argmin::core::{Executor, State};
use moo_search::{Control, ParetoSearch, ParetoSearchConfig, PatternSearch};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use uvlm2d::SolverConfig;
use wing_power::units;

use crate::baseline::Baseline;
use crate::error::FlapError;
use crate::evaluate::{
    Aero, AeroModel, CONSTRAINT_NAMES, DesignEvaluation, Evaluator, EvaluatorConfig,
};
use crate::output::{Fingerprint, RunDir, Table, csv_float};
use crate::pitch::PitchModel;
use crate::prescribed::{PitchShape, ShapeVariables};
use crate::progress::{ProgressMode, Stage};
use std::sync::Arc;

use crate::space::DesignSpace;
use crate::topology::{P2, Topology};
pub use fidelity::{Correction, Fidelity, MultiFidelity};
pub use problems::{EvaluationCache, ParetoProblem, SeedProblem, design_bounds};
pub use robust::{
    Reference, SelectionRule, ToleranceRecord, ToleranceSettings, ToleranceStats, tolerance_study,
    tolerance_study_corrected, tolerance_study_with_progress,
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
    /// Main tolerance study (paper: ±0.5 mm, 100 Sobol samples). The
    /// workflow replaces `crank_mm` by the design space's real crank length
    /// ([`DesignSpace::crank_mm`]: the paper's 10 mm for D, K and C, the
    /// file's for user mechanisms), so the band is in real millimetres.
    pub tolerance: ToleranceSettings,
    /// Re-check tolerance of the selected design, mm (paper: ±0.15).
    pub recheck_mm: f64,
    /// The robust-selection rule.
    pub selection: SelectionRule,
    /// Show progress bars on stderr.
    pub progress: bool,
    /// Which evaluations may use cheaper models ([`fidelity`]); left out of
    /// the saved settings when full, so runs from before the option resume.
    #[serde(default, skip_serializing_if = "Fidelity::is_full")]
    pub fidelity: Fidelity,
    /// Prescribed (the paper) or passive pitch ([`crate::pitch`]); left out
    /// of the saved settings when prescribed.
    #[serde(default, skip_serializing_if = "PitchModel::is_prescribed")]
    pub pitch_model: PitchModel,
    /// With a passive pitch, the hinge stiffness as an extra design variable
    /// of the Pareto search (starting from `pitch_model`'s stiffness); left
    /// out of the saved settings when not set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_design: Option<crate::pitch::StiffnessVariable>,
    /// With a passive pitch with stops, the stop angle as an extra design
    /// variable (after the stiffness when that is one too; starting from
    /// `pitch_model`'s stops); left out of the saved settings when not set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_design: Option<crate::pitch::StopVariable>,
    /// Which cycle mean of the mechanical power designs are judged by (the
    /// plain mean by default, the paper's reading; docs/conventions.md);
    /// left out of the saved settings when plain.
    #[serde(default, skip_serializing_if = "is_plain_mean")]
    pub power_mean: wing_power::PowerMean,
    /// Which parts of the power the drive delivers designs are judged by:
    /// the paper's sweep only (default) or sweep and pitch. A passive pitch
    /// needs [`wing_power::PowerAccounting::Total`] (the drive pays the
    /// pitch through the pivot). Left out of the saved settings when the
    /// sweep's, so runs from before the option resume.
    #[serde(default, skip_serializing_if = "wing_power::PowerAccounting::is_sweep")]
    pub power_accounting: wing_power::PowerAccounting,
    /// The prescribed pitch's shape (the paper's fruit-fly profile by
    /// default; left out of the saved settings then).
    #[serde(default, skip_serializing_if = "PitchShape::is_fruit_fly")]
    pub pitch_shape: PitchShape,
    /// The prescribed pitch's levers searched beside the linkage (mid-stroke
    /// angle, rotation duration and advance); left out when not set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shape_design: Option<ShapeVariables>,
}

fn is_plain_mean(p: &wing_power::PowerMean) -> bool {
    *p == wing_power::PowerMean::Plain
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
            fidelity: Fidelity::Full,
            pitch_model: PitchModel::Prescribed,
            pitch_design: None,
            stop_design: None,
            power_mean: wing_power::PowerMean::Plain,
            power_accounting: wing_power::PowerAccounting::Sweep,
            pitch_shape: PitchShape::FruitFly,
            shape_design: None,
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

    /// Checks the settings no run can use, before anything is written
    /// ([`run_space`] calls it before claiming its directory, the command
    /// line before making one): a passive pitch with a model that cannot
    /// integrate it (in any stage of a multi-fidelity run), or a hinge or
    /// stiffness bounds outside the physical range at the design frequency
    /// ([`crate::evaluate::check_pitch`]).
    ///
    /// # Errors
    /// [`FlapError::Config`] saying what is wrong.
    pub fn validate(&self) -> Result<(), FlapError> {
        let check = |aero: &AeroModel| {
            crate::evaluate::check_pitch(
                aero,
                &self.pitch_model,
                self.pitch_design.as_ref(),
                crate::evaluate::DESIGN_FREQUENCY_HZ,
            )
        };
        check(&self.aero)?;
        if let Fidelity::Multi(m) = &self.fidelity {
            m.validate()?;
            if check(&m.screen).and(check(&m.samples)).is_err() {
                return Err(FlapError::Config(
                    "a passive pitch needs the 2-D UVLM in every stage; the multi-fidelity run screens with the quasi-steady model, so run it with --fidelity full".into(),
                ));
            }
        }
        if let Some(v) = &self.stop_design {
            v.validate()?;
        }
        if !self.pitch_model.is_prescribed() && self.power_accounting.is_sweep() {
            // The saved settings must say what the numbers are: a passive
            // run is judged by the total power, and a run directory from
            // before that accounting (which said nothing) must not resume
            // into it.
            return Err(FlapError::Config(
                "a passive pitch is judged by the total power (the drive pays the pitch through the pivot): set power_accounting to Total (--power total)".into(),
            ));
        }
        crate::evaluate::check_total_power(&self.aero, self.power_accounting)?;
        self.power_mean.validate()?;
        ShapeVariables::check_config(
            self.shape_design.as_ref(),
            &self.pitch_shape,
            &self.pitch_model,
        )?;
        Ok(())
    }

    /// The coarse 3-D UVLM of a quick run with `--aero uvlm3d`: 4 × 6
    /// panels, 40 steps per cycle, two cycles (the paper's 9 × 15, 100
    /// steps and three cycles are [`uvlm3d::SolverConfig::default`]).
    pub fn quick_uvlm3d() -> uvlm3d::SolverConfig {
        uvlm3d::SolverConfig::default()
            .with_lattice(4, 6)
            .with_steps_per_cycle(40)
            .with_cycles(2.0)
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
    /// Why the aerodynamic values are NaN, when they are (a baseline whose
    /// sweep the aerodynamic models reject, a lift that cannot be rescaled).
    #[serde(default)]
    pub aero_error: Option<String>,
}

impl DesignRecord {
    /// The constraints this design violates, as (name, value > 0).
    pub fn violations(&self) -> Vec<(&'static str, f64)> {
        CONSTRAINT_NAMES
            .iter()
            .zip(self.constraints)
            .filter(|(_, g)| *g > 0.0)
            .map(|(n, g)| (*n, g))
            .collect()
    }
}

/// The aerodynamics of design `x` flown for `target_lift`
/// ([`Evaluator::aero_for_lift`]): `None` with a prescribed pitch (the
/// design-frequency result rescales), else the passive wing solved at its
/// own frequency; a failure is kept as the design's aerodynamic error.
fn flown(
    evaluator: &Evaluator,
    x: &[f64],
    d: &DesignEvaluation,
    target_lift: f64,
) -> Result<Option<Aero>, String> {
    if evaluator.config().pitch_model.is_prescribed() {
        return Ok(None);
    }
    let Some(a) = &d.aero else { return Ok(None) };
    let e = evaluator.for_design(x).map_err(|e| e.to_string())?;
    let (cycle, k) = e.kinematics(&d.layout).map_err(|e| e.to_string())?;
    e.aero_for_lift(&cycle, k.phi0, target_lift, a.clone())
        .map(Some)
        .map_err(|e| e.to_string())
}

/// The smallest mean lift coefficient that counts as lift: below it a
/// design makes none. A wing held across the stroke (α = 90°) gives
/// C̄_L ≈ 10⁻¹⁶ of round-off, which the rescaling to the target lift would
/// turn into 10⁹ Hz and 10²⁵ W; at 10⁻⁶ (a millionth of a hovering wing's
/// C̄_L ~ 1) the target would already need a thousand times the design
/// frequency, far outside the constant-coefficient scaling.
pub const MIN_LIFT_COEFFICIENT: f64 = 1e-6;

/// Checks that an evaluated design's aerodynamics can stand in the
/// comparisons: a finite lift coefficient above [`MIN_LIFT_COEFFICIENT`],
/// a finite positive power (over a periodic cycle a wing in still air can
/// only give energy to the air; a negative mean says the pitch never
/// settled, e.g. a wing tumbling through its stops) and a finite peak
/// torque. A design that fails is infeasible: never a front member, never
/// a reference the others are rescaled against.
///
/// # Errors
/// [`FlapError::Evaluation`] saying which value is unusable.
pub fn check_usable(s: &wing_power::CycleSummary) -> Result<(), FlapError> {
    let bad = |what: String| Err(FlapError::Evaluation(what));
    let c_l = s.mean_lift_coefficient;
    if !(c_l.is_finite() && s.mean_lift.is_finite() && c_l > MIN_LIFT_COEFFICIENT) {
        return bad(format!(
            "the design makes no usable lift (C̄_L = {c_l:.3e}, L̄ = {:.3e} N; at least C̄_L = {MIN_LIFT_COEFFICIENT:e} is needed to rescale it to the target lift)",
            s.mean_lift
        ));
    }
    let p = s.design_power();
    if !(p.is_finite() && p > 0.0 && s.mean_power.is_finite()) {
        return bad(format!(
            "the design's mean power {p:.3e} W is not finite and positive (a negative mean says the pitch did not settle into a cycle)"
        ));
    }
    if !s.peak_input_torque.is_finite() {
        return bad(format!(
            "the design's peak input torque {:.3e} N·m is not finite",
            s.peak_input_torque
        ));
    }
    Ok(())
}

fn record(
    index: Option<usize>,
    x: Vec<f64>,
    d: &DesignEvaluation,
    flown: Result<Option<Aero>, String>,
    target_lift: f64,
    reference: Option<&Reference>,
) -> DesignRecord {
    let nan = f64::NAN;
    let mut r = DesignRecord {
        index,
        x,
        layout: d.layout.clone(),
        phi0_deg: d.kinematics.phi0.to_degrees(),
        fti_cr: d.kinematics.fti_cr,
        qrr: d.kinematics.qrr,
        constraints: d.constraints.values,
        c_l: nan,
        c_d: nan,
        lift_n: nan,
        power_w: nan,
        peak_torque_nm: nan,
        target_frequency_hz: nan,
        target_power_w: nan,
        target_torque_kg_cm: nan,
        power_saving_pct: nan,
        torque_change_pct: nan,
        history: None,
        aero_error: None,
    };
    let a = match (&d.aero, &d.aero_error) {
        (Some(a), _) => a,
        (None, e) => {
            r.aero_error = Some(
                e.clone()
                    .unwrap_or_else(|| "the cycle is not regular, so no aerodynamics ran".into()),
            );
            return r;
        }
    };
    let s = &a.summary;
    r.c_l = s.mean_lift_coefficient;
    r.c_d = s.mean_drag_coefficient;
    r.lift_n = s.mean_lift;
    r.power_w = s.design_power();
    r.peak_torque_nm = s.peak_input_torque;
    r.history = Some(a.history.clone());
    // Never rescaled: the values above stay for the report to show.
    if let Err(e) = check_usable(s) {
        // The reason alone: the record's readers add their own context.
        r.aero_error = Some(match e {
            FlapError::Evaluation(m) => m,
            other => other.to_string(),
        });
        return r;
    }
    let flown = match flown {
        Ok(f) => f,
        Err(e) => {
            r.aero_error = Some(format!("cannot fly it for the target lift: {e}"));
            return r;
        }
    };
    // A passive wing's target values come from its own frequency.
    let s = flown.as_ref().map_or(s, |f| &f.summary);
    if let Err(e) = check_usable(s) {
        r.aero_error = Some(format!("flown for the target lift: {e}"));
        return r;
    }
    match s.at_lift(target_lift) {
        Ok(op) => {
            let b = op.in_builder_units();
            r.target_frequency_hz = b.frequency_hz;
            r.target_power_w = b.power_watts;
            r.target_torque_kg_cm = b.peak_torque_kg_cm;
            (r.power_saving_pct, r.torque_change_pct) = match reference {
                Some(rf) => (
                    100.0 * (1.0 - op.mean_power / rf.power),
                    100.0 * (op.peak_input_torque / rf.peak_torque - 1.0),
                ),
                None => (0.0, 0.0),
            };
        }
        Err(e) => r.aero_error = Some(format!("cannot rescale to the target lift: {e}")),
    }
    r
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
fn evaluate_baseline(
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
fn solve_failed(e: &FlapError) -> bool {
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

/// Everything a finished run produced.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WorkflowResult {
    /// Short label of the design space (e.g. "D").
    pub label: String,
    /// Its long title.
    pub title: String,
    /// Node pairs to draw.
    pub drawing_links: Vec<(usize, usize)>,
    /// Indices of the ground pivots (for drawings).
    #[serde(default)]
    pub ground_nodes: Vec<usize>,
    /// What the baseline is ("reconstructed baseline", "reference design").
    pub baseline_label: String,
    /// The settings.
    pub config: WorkflowConfig,
    /// The crank length the tolerance bands were applied on, mm.
    #[serde(default)]
    pub crank_mm: f64,
    /// Why the crank length is an assumption, when it is.
    #[serde(default)]
    pub crank_note: Option<String>,
    /// Names of the design variables.
    #[serde(default)]
    pub design_names: Vec<String>,
    /// The reconstructed baseline.
    pub baseline: DesignRecord,
    /// Feasible seeds from stage 2 (design vectors) and their FTI_cr.
    pub seeds: Vec<(Vec<f64>, f64)>,
    /// The Pareto set, sorted by mean power.
    pub pareto: Vec<DesignRecord>,
    /// What the constraints rejected during the Pareto search.
    #[serde(default)]
    pub rejections: Rejections,
    /// Kinematic tolerance study of each Pareto design.
    pub tolerance: Vec<ToleranceRecord>,
    /// Aerodynamic tolerance studies of the shortlist.
    pub shortlist: Vec<ToleranceRecord>,
    /// Index of the selected design in `pareto`.
    pub selected: Option<usize>,
    /// Re-check of the selected design at the tighter tolerance.
    pub recheck: Option<ToleranceRecord>,
    /// Wall time of each stage, seconds, summed over resumed sessions.
    pub timings: Vec<(String, f64)>,
}

/// Why the Pareto search found what it found: how many evaluations each
/// constraint rejected (an evaluation can violate several).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Rejections {
    /// Evaluations made.
    pub evaluations: u64,
    /// Evaluations whose simulation or aerodynamics failed outright, or
    /// whose aerodynamics [`check_usable`] refused.
    pub failed: u64,
    /// Evaluations that met every constraint.
    pub feasible: u64,
    /// Per constraint (in [`CONSTRAINT_NAMES`] order), evaluations violating it.
    pub violated: [u64; 6],
}

impl Rejections {
    /// One sentence: what rejected how many candidates.
    pub fn summary(&self) -> String {
        let mut parts: Vec<String> = CONSTRAINT_NAMES
            .iter()
            .zip(self.violated)
            .filter(|(_, n)| *n > 0)
            .map(|(name, n)| format!("{name} {n}"))
            .collect();
        if self.failed > 0 {
            parts.push(format!(
                "failed to simulate or evaluate, or gave unusable aerodynamics {}",
                self.failed
            ));
        }
        format!(
            "{} of {} evaluations were feasible; rejected by: {}",
            self.feasible,
            self.evaluations,
            if parts.is_empty() {
                "nothing".to_string()
            } else {
                parts.join(", ")
            }
        )
    }
}

/// Thread-safe counters behind [`Rejections`], shared by the clones of a
/// [`ParetoProblem`].
#[derive(Debug, Default)]
pub struct RejectionTally {
    evaluations: AtomicU64,
    failed: AtomicU64,
    feasible: AtomicU64,
    violated: [AtomicU64; 6],
}

impl RejectionTally {
    /// Counters starting from `r` (a resumed run).
    pub fn from_rejections(r: &Rejections) -> Self {
        let t = Self::default();
        t.evaluations.store(r.evaluations, Ordering::Relaxed);
        t.failed.store(r.failed, Ordering::Relaxed);
        t.feasible.store(r.feasible, Ordering::Relaxed);
        for (c, v) in t.violated.iter().zip(r.violated) {
            c.store(v, Ordering::Relaxed);
        }
        t
    }

    /// Counts one evaluation: `None` when it failed, else its constraints.
    pub fn count(&self, constraints: Option<&[f64]>) {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        match constraints {
            None => {
                self.failed.fetch_add(1, Ordering::Relaxed);
            }
            Some(g) => {
                let mut ok = true;
                for (c, v) in self.violated.iter().zip(g) {
                    if *v > 0.0 {
                        c.fetch_add(1, Ordering::Relaxed);
                        ok = false;
                    }
                }
                if ok {
                    self.feasible.fetch_add(1, Ordering::Relaxed);
                }
            }
        }
    }

    /// The counts so far.
    pub fn snapshot(&self) -> Rejections {
        let mut violated = [0; 6];
        for (v, c) in violated.iter_mut().zip(&self.violated) {
            *v = c.load(Ordering::Relaxed);
        }
        Rejections {
            evaluations: self.evaluations.load(Ordering::Relaxed),
            failed: self.failed.load(Ordering::Relaxed),
            feasible: self.feasible.load(Ordering::Relaxed),
            violated,
        }
    }
}

/// Wall time per stage, accumulated over every session of a resumed run and
/// saved in `timings.json` as it grows, so a report after a resume shows
/// what each stage really took.
struct StageClock<'a> {
    dir: &'a RunDir,
    totals: Vec<(String, f64)>,
    last: Instant,
}

impl<'a> StageClock<'a> {
    fn load(dir: &'a RunDir) -> Result<Self, FlapError> {
        Ok(Self {
            dir,
            totals: dir.read_json("timings.json")?.unwrap_or_default(),
            last: Instant::now(),
        })
    }

    /// Adds the time since the last charge to `stage` and saves the totals.
    fn charge(&mut self, stage: &str) -> Result<(), FlapError> {
        let dt = self.last.elapsed().as_secs_f64();
        self.last = Instant::now();
        match self.totals.iter_mut().find(|(n, _)| n == stage) {
            Some(e) => e.1 += dt,
            None => self.totals.push((stage.to_string(), dt)),
        }
        self.dir.write_json("timings.json", &self.totals)
    }
}

/// Everything that determines a run's results (REFERENCE-level settings,
/// the design space as the evaluator sees it, the reference design and the
/// crate version); a run directory holding another is refused.
pub fn fingerprint(
    space: &dyn DesignSpace,
    baseline_label: &str,
    baseline_layout: &[P2],
    region: &[P2],
    config: &WorkflowConfig,
) -> Fingerprint {
    let mut cfg = serde_json::to_value(config).unwrap_or(serde_json::Value::Null);
    if let Some(o) = cfg.as_object_mut() {
        // How progress is shown changes no result.
        o.remove("progress");
    }
    let mechanism = space
        .mechanism(baseline_layout)
        .ok()
        .and_then(|m| serde_json::to_value(m).ok());
    Fingerprint::new()
        .with("flapmech_version", env!("CARGO_PKG_VERSION"))
        .with("config", cfg)
        .with(
            "design_space",
            serde_json::json!({
                "label": space.label(),
                "title": space.title(),
                "design_len": space.design_len(),
                "r_max": space.r_max(),
                "crank_mm": space.crank_mm(),
                "tolerance_names": space.tolerance_names(baseline_layout),
                "mechanism": mechanism,
            }),
        )
        .with(
            "baseline",
            serde_json::json!({ "label": baseline_label, "layout": baseline_layout }),
        )
        .with("box", region)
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
///
/// The directory must be empty, or hold a run of the same
/// [`fingerprint`] (which is then resumed); see [`RunDir::claim`].
pub fn run_space(
    space: Arc<dyn DesignSpace>,
    baseline_label: &str,
    baseline_layout: &[P2],
    region: Vec<P2>,
    config: &WorkflowConfig,
    dir: &RunDir,
) -> Result<WorkflowResult, FlapError> {
    // Settings no run can use are refused before the directory is claimed:
    // no fingerprint or config file for a run that never starts.
    config.validate()?;
    let fp = fingerprint(
        space.as_ref(),
        baseline_label,
        baseline_layout,
        &region,
        config,
    );
    let target_lift = units::gram_force_to_newtons(config.target_lift_gf);
    // Bands are given in mm; the space knows how long its crank really is.
    let tolerance = ToleranceSettings {
        crank_mm: space.crank_mm(),
        ..config.tolerance
    };
    let mut ecfg = EvaluatorConfig::with_r_max(space.r_max(), region);
    ecfg.aero = config.aero.clone();
    ecfg.fti_min = config.fti_min;
    ecfg.pitch_model = config.pitch_model.clone();
    ecfg.pitch_design = config.pitch_design;
    ecfg.stop_design = config.stop_design;
    ecfg.pitch_shape = config.pitch_shape;
    ecfg.shape_design = config.shape_design;
    if !is_plain_mean(&config.power_mean) || !config.power_accounting.is_sweep() {
        ecfg.wing = wing_power::WingModel::builder()
            .power_mean(config.power_mean)
            .power_accounting(config.power_accounting)
            .build()?;
    }
    let evaluator = Evaluator::for_space(space.clone(), ecfg)?;
    // `config.validate` checked the stages' models.
    let multi = match &config.fidelity {
        Fidelity::Full => None,
        Fidelity::Multi(m) => Some(m.as_ref().clone()),
    };
    let with_model = |aero: &AeroModel| {
        let mut c = evaluator.config().clone();
        c.aero = aero.clone();
        Evaluator::for_space(space.clone(), c)
    };
    let (search_evaluator, sample_evaluator) = match &multi {
        Some(m) => (Some(with_model(&m.screen)?), Some(with_model(&m.samples)?)),
        None => (None, None),
    };
    // Every evaluator is made (and so checked) before the claim.
    dir.claim(&fp)?;
    dir.write_json("config.json", config)?;
    let mode = ProgressMode::from_flag(config.progress);
    let mut clock = StageClock::load(dir)?;
    let names = evaluator.design_names();
    // The hinge stiffness entry (if any) every geometric vector gets.
    let pitch_x = evaluator.pitch_entries();
    let with_pitch = |x: &[f64]| -> Vec<f64> {
        let mut v = x.to_vec();
        v.extend_from_slice(&pitch_x);
        v
    };

    // 1. Baseline: a result to report even outside the constraints, or
    // without aerodynamics (`evaluate_baseline` says when it stops the run).
    let base: DesignRecord = match dir.read_json("baseline.json")? {
        Some(b) => b,
        None => {
            let d = evaluate_baseline(&evaluator, baseline_layout, baseline_label)?;
            let x = with_pitch(&space.design_from_layout(baseline_layout));
            let f = flown(&evaluator, &x, &d, target_lift);
            let r = record(None, x, &d, f, target_lift, None);
            dir.write_json("baseline.json", &r)?;
            dir.write_table(
                "baseline.csv",
                &design_table(&names, std::slice::from_ref(&r)),
            )?;
            r
        }
    };
    let reference = Reference {
        power: base.target_power_w,
        peak_torque: units::kg_cm_to_newton_metres(base.target_torque_kg_cm),
        target_lift,
    };
    clock.charge("baseline")?;

    // 2. Feasible seeds: maximize FTI_cr under the kinematic constraints.
    let bounds = design_bounds(&evaluator);
    let n_geo = space.design_len();
    let seeds: Vec<(Vec<f64>, f64)> = match dir.read_json("seeds.json")? {
        Some(s) => s,
        None => {
            let budget = config.seed_runs as u64 * config.seed_evaluations;
            let st = Stage::start(mode, "seeds (FTI)", budget);
            let sp = SeedProblem {
                evaluator: evaluator.clone(),
                // The seeds are kinematic: the geometry only.
                bounds: bounds[..n_geo].to_vec(),
                progress: st.clone(),
            };
            let mut out = Vec::new();
            for run in 0..config.seed_runs {
                let mut x0 = base.x[..n_geo].to_vec();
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
                // A run may stop early: count it as its whole budget.
                st.set_position((run as u64 + 1) * config.seed_evaluations);
            }
            st.finish();
            dir.write_json("seeds.json", &out)?;
            let mut t = Table {
                header: vec!["fti_cr".into()],
                rows: Vec::new(),
            };
            t.header.extend(names[..n_geo].iter().cloned());
            for (x, fti) in &out {
                let mut row = vec![csv_float(*fti)];
                row.extend(x.iter().map(|v| csv_float(*v)));
                t.rows.push(row);
            }
            dir.write_table("seeds.csv", &t)?;
            out
        }
    };
    clock.charge("seeds")?;

    // 3. Pareto search, checkpointed every iteration.
    let tally = Arc::new(RejectionTally::from_rejections(
        &dir.read_json::<Rejections>("pareto_rejections.json")?
            .unwrap_or_default(),
    ));
    let problem = ParetoProblem {
        evaluator: search_evaluator
            .clone()
            .unwrap_or_else(|| evaluator.clone()),
        bounds: bounds.clone(),
        tally: tally.clone(),
        // A full-fidelity search has already solved every front design.
        cache: multi
            .is_none()
            .then(|| Arc::new(EvaluationCache::default())),
    };
    let pareto: Vec<DesignRecord> = match dir.read_json("pareto.json")? {
        Some(p) => p,
        None => {
            let mut solver: ParetoSearch = match dir.read_json("pareto_state.json")? {
                Some(s) => s,
                None => {
                    let size = match &multi {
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
                    if base.power_w.is_finite() && base.power_w > 0.0 {
                        pc = pc.reference_point(vec![0.0, 3.0 * base.power_w]);
                    }
                    let mut s = ParetoSearch::new(&problem, pc)?;
                    let mut sx: Vec<Vec<f64>> = seeds.iter().map(|s| with_pitch(&s.0)).collect();
                    sx.push(base.x.clone());
                    s = s.with_seeds(&sx)?;
                    s
                }
            };
            let st = Stage::start(mode, "pareto", config.pareto_evaluations);
            let mut write_err = None;
            let outcome = solver.run(&problem, |p, s| {
                st.set_position(p.evaluations);
                st.set_message(format!("front {}", p.front_size));
                let saved = dir
                    .write_json("pareto_state.json", s)
                    .and_then(|()| dir.write_json("pareto_rejections.json", &tally.snapshot()))
                    .and_then(|()| clock.charge("pareto"));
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
            clock.charge("pareto")?;
            // The front's details (histories; in a multi-fidelity run every
            // value) come from the full model, one design per worker.
            let st = Stage::start(mode, "front detail", front.len() as u64);
            let details: Vec<Result<DesignEvaluation, FlapError>> = front
                .par_iter()
                .map(|p| {
                    // Kept from the search (not after a resume), or solved.
                    let kept = problem.cache.as_ref().and_then(|c| c.take(&p.x));
                    let d = kept.map_or_else(|| evaluator.evaluate(&p.x, false), Ok);
                    st.inc(1);
                    d
                })
                .collect();
            st.finish();
            let mut kept: Vec<(Vec<f64>, DesignEvaluation)> = Vec::with_capacity(front.len());
            for (i, (p, d)) in front.iter().zip(details).enumerate() {
                match d {
                    Ok(d) => kept.push((p.x.clone(), d)),
                    // The search evaluated it; a failure now would be a bug
                    // worth seeing, but not a reason to lose the run.
                    Err(e) => eprintln!("front design {i}: re-evaluation failed: {e}"),
                }
            }
            if multi.is_some() {
                kept = full_fidelity_front(kept, config.pareto_size);
            }
            // A passive wing is solved again at its own frequency: in
            // parallel, order-preserving, so deterministic.
            let flights: Vec<_> = kept
                .par_iter()
                .map(|(x, d)| flown(&evaluator, x, d, target_lift))
                .collect();
            // A design whose values cannot be rescaled is no front member
            // (the search already refuses unusable ones; this catches the
            // rescaling's own failures), and the indices stay contiguous.
            let mut recs: Vec<DesignRecord> = Vec::with_capacity(kept.len());
            for ((x, d), f) in kept.into_iter().zip(flights) {
                let r = record(Some(recs.len()), x, &d, f, target_lift, Some(&reference));
                match &r.aero_error {
                    None => recs.push(r),
                    Some(e) => eprintln!("a front design was left out: {e}"),
                }
            }
            dir.write_json("pareto.json", &recs)?;
            dir.write_table("pareto.csv", &design_table(&names, &recs))?;
            recs
        }
    };
    let rejections = tally.snapshot();
    clock.charge("front")?;

    // 5. Kinematic tolerance study of every Pareto design (journalled).
    let per = tolerance.samples as u64;
    let designs: Vec<usize> = (0..pareto.len()).collect();
    let study = Studies {
        evaluator: &evaluator,
        samples: sample_evaluator.as_ref(),
        pareto: &pareto,
        settings: tolerance,
        mode,
    };
    let tolerance_records = study.run(dir, &mut clock, "tolerance", &designs, None)?;

    // 6. Robust selection.
    let savings: Vec<f64> = pareto.iter().map(|d| d.power_saving_pct).collect();
    let short = config.selection.shortlist(
        &tolerance_records,
        &savings,
        config.fti_min,
        evaluator.config().phi_min.to_degrees(),
    );
    let shortlist = study.run(dir, &mut clock, "shortlist", &short, Some(reference))?;
    let selected = shortlist
        .iter()
        .max_by(|a, b| {
            config
                .selection
                .score(a)
                .total_cmp(&config.selection.score(b))
        })
        .map(|r| r.stats.design);
    clock.charge("selection")?;
    let recheck = match selected {
        None => None,
        Some(i) => match dir.read_json::<ToleranceRecord>("recheck.json")? {
            Some(r) => Some(r),
            None => {
                let settings = ToleranceSettings {
                    tolerance_mm: config.recheck_mm,
                    ..tolerance
                };
                let st = Stage::start(mode, "recheck", per);
                let r = study.aero_study(&pareto[i], i, settings, reference, &|| st.inc(1))?;
                st.finish();
                dir.write_json("recheck.json", &r)?;
                dir.write_csv("recheck.csv", std::slice::from_ref(&r.stats))?;
                Some(r)
            }
        },
    };
    clock.charge("recheck")?;
    let result = WorkflowResult {
        label: space.label(),
        title: space.title(),
        drawing_links: space.drawing_links(),
        ground_nodes: ground_nodes(space.as_ref(), baseline_layout),
        baseline_label: baseline_label.to_string(),
        config: config.clone(),
        crank_mm: space.crank_mm(),
        crank_note: space.crank_length_note(),
        design_names: names,
        baseline: base,
        seeds,
        pareto,
        rejections,
        tolerance: tolerance_records,
        shortlist,
        selected,
        recheck,
        timings: clock.totals.clone(),
    };
    dir.write_json("result.json", &result)?;
    Ok(result)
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
    mode: ProgressMode,
}

impl Studies<'_> {
    fn run(
        &self,
        dir: &RunDir,
        clock: &mut StageClock<'_>,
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
        let mut journal = dir.journal::<ToleranceRecord>(&format!("{name}.jsonl"))?;
        let per = self.settings.samples as u64;
        let st = Stage::start(self.mode, &label, per * designs.len() as u64);
        st.set_position(per * journal.records().len() as u64);
        for &i in designs.iter().skip(journal.records().len()) {
            let d = &self.pareto[i];
            let progress = || st.inc(1);
            let r = match reference {
                Some(rf) => self.aero_study(d, i, self.settings, rf, &progress)?,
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
            clock.charge(stage)?;
        }
        st.finish();
        let records = journal.records().to_vec();
        let stats: Vec<ToleranceStats> = records.iter().map(|r| r.stats.clone()).collect();
        dir.write_csv(&format!("{name}.csv"), &stats)?;
        clock.charge(stage)?;
        Ok(records)
    }

    /// The aerodynamic tolerance study of Pareto design `d` (index `i`):
    /// full fidelity, or in a multi-fidelity run the cheap samples carried
    /// to the full model's level by the nominal design's [`Correction`].
    /// A design the correction cannot carry (the cheap model gives it no
    /// positive lift, power or torque) is studied at full fidelity.
    fn aero_study(
        &self,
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
                Some(Err(e)) => eprintln!("design {design}: studied at full fidelity: {e}"),
                None => eprintln!("design {design}: studied at full fidelity (no cheap nominal)"),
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

/// The designs of a screened front that no other one dominates at full
/// fidelity, thinned by crowding to `size`, sorted by mean power.
fn full_fidelity_front(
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

/// Hypervolume of a set of designs in the search's objectives (−L̄, P̄) at
/// the design frequency against `reference` = (−L̄, P̄) of the reference
/// point; designs without finite aerodynamics are left out.
///
/// # Errors
/// [`FlapError::Evaluation`] for a non-finite reference point.
pub fn front_hypervolume(designs: &[DesignRecord], reference: [f64; 2]) -> Result<f64, FlapError> {
    let points: Vec<Vec<f64>> = designs
        .iter()
        .filter(|d| d.lift_n.is_finite() && d.power_w.is_finite())
        .map(|d| vec![-d.lift_n, d.power_w])
        .collect();
    moo_search::indicators::hypervolume(&points, &reference)
        .map_err(|e| FlapError::Evaluation(e.to_string()))
}

/// Indices (in layout order) of the ground pivots of a design space.
fn ground_nodes(space: &dyn DesignSpace, layout: &[P2]) -> Vec<usize> {
    let Ok(m) = space.mechanism(layout) else {
        return Vec::new();
    };
    m.elements
        .iter()
        .filter_map(|e| match *e {
            linkage_fem::Element::GroundPivot { node } => m.nodes.iter().position(|n| n.id == node),
            _ => None,
        })
        .collect()
}

/// The CSV table of designs: summary columns, then one column per design
/// variable (named as in the design vector) and per constraint value
/// (`g_<name>`, ≤ 0 satisfied). The baseline's index is `baseline`.
pub fn design_table(names: &[String], designs: &[DesignRecord]) -> Table {
    let mut header: Vec<String> = [
        "index",
        "phi0_deg",
        "fti_cr",
        "qrr",
        "c_l",
        "c_d",
        "lift_n",
        "power_w",
        "peak_torque_nm",
        "target_frequency_hz",
        "target_power_w",
        "target_torque_kg_cm",
        "power_saving_pct",
        "torque_change_pct",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    header.extend(names.iter().cloned());
    header.extend(CONSTRAINT_NAMES.iter().map(|c| format!("g_{c}")));
    let rows = designs
        .iter()
        .map(|d| {
            let mut r = vec![
                d.index
                    .map_or_else(|| "baseline".to_string(), |i| i.to_string()),
            ];
            r.extend(
                [
                    d.phi0_deg,
                    d.fti_cr,
                    d.qrr,
                    d.c_l,
                    d.c_d,
                    d.lift_n,
                    d.power_w,
                    d.peak_torque_nm,
                    d.target_frequency_hz,
                    d.target_power_w,
                    d.target_torque_kg_cm,
                    d.power_saving_pct,
                    d.torque_change_pct,
                ]
                .map(csv_float),
            );
            r.extend(d.x.iter().map(|v| csv_float(*v)));
            r.extend(d.constraints.iter().map(|v| csv_float(*v)));
            r
        })
        .collect();
    Table { header, rows }
}
