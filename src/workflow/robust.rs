//! Stage 5–6: tolerance analysis of designs and the robust-selection rule.

use linkage_fem::CycleOutcome as FemOutcome;
use serde::{Deserialize, Serialize};
use tolerance::{Component, ReportOptions, RobustnessStudy, SampleOutcome, Sampler, ToleranceBand};

use crate::error::FlapError;
use crate::evaluate::Evaluator;
use crate::topology::P2;
use crate::workflow::fidelity::Correction;

/// What is known about the reference (baseline) design at the target lift.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// Mean power at the target lift, W.
    pub power: f64,
    /// Peak input torque at the target lift, N·m.
    pub peak_torque: f64,
    /// Target lift per wing, N.
    pub target_lift: f64,
}

/// Summary statistics of one design in one tolerance band (one CSV row).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ToleranceStats {
    /// Index of the design in the Pareto set.
    pub design: usize,
    /// Tolerance ± in mm (crank = `crank_mm`).
    pub tolerance_mm: f64,
    /// Samples drawn.
    pub samples: usize,
    /// Singular share (FEM singular or not assemblable), %.
    pub singular_pct: f64,
    /// Defective share (output reverses more than twice), % of all samples.
    pub defective_pct: f64,
    /// Non-singular samples violating the amplitude constraint, %.
    pub amplitude_violation_pct: f64,
    /// Non-singular samples violating FTI_cr ≥ FTI_min, %.
    pub fti_violation_pct: f64,
    /// Non-singular samples outside the QRR band, %.
    pub qrr_violation_pct: f64,
    /// Non-singular samples violating Grashof (with offset), %.
    pub grashof_violation_pct: f64,
    /// Mean FTI_cr over non-singular samples (NaN when every sample is singular).
    #[serde(deserialize_with = "nan_from_null")]
    pub fti_mean: f64,
    /// Standard deviation of FTI_cr.
    #[serde(deserialize_with = "nan_from_null")]
    pub fti_sd: f64,
    /// Mean φ0 over non-singular samples, degrees.
    #[serde(deserialize_with = "nan_from_null")]
    pub phi0_mean_deg: f64,
    /// Standard deviation of φ0, degrees.
    #[serde(deserialize_with = "nan_from_null")]
    pub phi0_sd_deg: f64,
    /// Mean power saving vs the reference at the target lift, % (only when
    /// the aerodynamics were run).
    pub saving_mean_pct: Option<f64>,
    /// Standard deviation of the power saving, %.
    pub saving_sd_pct: Option<f64>,
    /// Mean peak-torque change vs the reference at the target lift, %.
    pub torque_change_mean_pct: Option<f64>,
    /// Standard deviation of the torque change, %.
    pub torque_change_sd_pct: Option<f64>,
}

/// JSON writes NaN as `null`; read it back as NaN so that a journal with an
/// all-singular design still resumes.
pub(crate) fn nan_from_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Robustness of one design in one tolerance band: the statistics and the
/// per-sample clouds the figures need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ToleranceRecord {
    /// Summary statistics.
    #[serde(flatten)]
    pub stats: ToleranceStats,
    /// Per-sample (power saving %, torque change %) of the non-singular samples.
    pub clouds: Vec<(f64, f64)>,
    /// Per-sample (FTI_cr, φ0 deg) of the non-singular samples.
    pub kinematic_cloud: Vec<(f64, f64)>,
    /// Per-sample (mean power W, mean lift N) at the design frequency of the
    /// samples that ran the aerodynamics (the paper's grey dots).
    #[serde(default)]
    pub lift_power_cloud: Vec<(f64, f64)>,
}

/// Settings of a tolerance study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ToleranceSettings {
    /// ± tolerance, mm.
    pub tolerance_mm: f64,
    /// Crank length, mm (the paper's 10 mm).
    pub crank_mm: f64,
    /// Samples (the paper's 100; 128 keeps the Sobol balance properties).
    pub samples: usize,
}

/// Runs the tolerance study of the design with layout `nominal`; with
/// `reference`, the non-singular samples also run the aerodynamics.
pub fn tolerance_study(
    evaluator: &Evaluator,
    design: usize,
    nominal: &[P2],
    settings: ToleranceSettings,
    reference: Option<Reference>,
) -> Result<ToleranceRecord, FlapError> {
    tolerance_study_with_progress(evaluator, design, nominal, settings, reference, &|| {})
}

/// [`tolerance_study`], calling `progress` once per finished sample (from
/// the worker threads).
pub fn tolerance_study_with_progress(
    evaluator: &Evaluator,
    design: usize,
    nominal: &[P2],
    settings: ToleranceSettings,
    reference: Option<Reference>,
    progress: &(dyn Fn() + Sync),
) -> Result<ToleranceRecord, FlapError> {
    study(
        evaluator,
        design,
        nominal,
        settings,
        reference.map(|r| (r, None)),
        progress,
    )
}

/// The aerodynamic tolerance study of a multi-fidelity run: `evaluator`
/// (a cheap model) evaluates every sample, and `correction` (measured on
/// the nominal design, [`Correction::between`]) carries each sample's
/// lift, power and torque to the full model's level before the rescaling
/// to the target lift.
pub fn tolerance_study_corrected(
    evaluator: &Evaluator,
    design: usize,
    nominal: &[P2],
    settings: ToleranceSettings,
    reference: Reference,
    correction: Correction,
    progress: &(dyn Fn() + Sync),
) -> Result<ToleranceRecord, FlapError> {
    study(
        evaluator,
        design,
        nominal,
        settings,
        Some((reference, Some(correction))),
        progress,
    )
}

fn study(
    evaluator: &Evaluator,
    design: usize,
    nominal: &[P2],
    settings: ToleranceSettings,
    aero: Option<(Reference, Option<Correction>)>,
    progress: &(dyn Fn() + Sync),
) -> Result<ToleranceRecord, FlapError> {
    let space = evaluator.space();
    let t = settings.tolerance_mm / settings.crank_mm;
    let v = space.tolerance_vector(nominal);
    let w = space.tolerance_half_widths(nominal, t);
    let names = space.tolerance_names(nominal);
    let comps: Vec<Component> = names
        .iter()
        .zip(v.iter().zip(&w))
        .map(|(n, (&x, &h))| {
            if n.starts_with("ang") {
                Component::angle(n.as_str(), x, h)
            } else {
                Component::length(n.as_str(), x, h)
            }
        })
        .collect();
    let band = ToleranceBand::new(comps).map_err(|e| FlapError::Evaluation(e.to_string()))?;
    let sample = |x: &[f64]| {
        let Ok(p) = space.perturbed(x, nominal) else {
            return SampleOutcome::failed("singular");
        };
        let Ok((cycle, k)) = evaluator.kinematics_of(&p.mechanism, &p.lengths, p.grashof) else {
            return SampleOutcome::failed("singular");
        };
        match k.outcome {
            FemOutcome::Singular { .. } | FemOutcome::CannotAssemble => {
                return SampleOutcome::failed("singular");
            }
            _ => {}
        }
        let defective = matches!(k.outcome, FemOutcome::Defective { .. });
        let g = evaluator.constraints(&k).values;
        let mut out = SampleOutcome::ok()
            .constraint("defective", !defective)
            .constraint("amplitude", g[3] <= 0.0)
            .constraint("fti", g[4] <= 0.0)
            .constraint("qrr", g[2] <= 0.0)
            .constraint("grashof", g[1] <= 0.0)
            .metric("fti_cr", k.fti_cr)
            .metric("phi0_deg", k.phi0.to_degrees());
        if let (Some((r, correction)), false) = (aero, defective)
            && let Ok(a) = evaluator.aero(&cycle, k.phi0)
        {
            let summary = match correction {
                Some(c) => c.apply(&a.summary),
                None => a.summary,
            };
            // A passive wing flies at its own frequency (the design
            // frequency's result is the iteration's first solve).
            let flown = match evaluator.aero_for_lift(&cycle, k.phi0, r.target_lift, a) {
                Ok(f) if !evaluator.config().pitch_model.is_prescribed() => f.summary,
                Ok(_) => summary,
                Err(_) => return out,
            };
            let Ok(op) = flown.at_lift(r.target_lift) else {
                return out;
            };
            let saving = 100.0 * (1.0 - op.mean_power / r.power);
            let torque = 100.0 * (op.peak_input_torque / r.peak_torque - 1.0);
            // The report rejects non-finite metrics; such a sample has no
            // aerodynamic result worth averaging.
            let (p15, l15) = (summary.design_power(), summary.mean_lift);
            if saving.is_finite() && torque.is_finite() && p15.is_finite() && l15.is_finite() {
                out = out
                    .metric("power_saving_pct", saving)
                    .metric("torque_change_pct", torque)
                    .metric("power_w", p15)
                    .metric("lift_n", l15);
            }
        }
        out
    };
    let run = RobustnessStudy::new(band)
        .samples(settings.samples)
        .sampler(Sampler::sobol())
        .run(|x| {
            let out = sample(x);
            progress();
            out
        })
        .map_err(|e| FlapError::Evaluation(e.to_string()))?;
    let report = run
        .report(&ReportOptions::default())
        .map_err(|e| FlapError::Evaluation(e.to_string()))?;
    let pct = |s: f64| 100.0 * s;
    let viol = |n: &str| report.violation_share(n).map(pct).unwrap_or(0.0);
    let m = |n: &str| report.metric(n).filter(|s| s.count > 0);
    let outcomes = &run.outcomes;
    let mut clouds = Vec::new();
    let mut kinematic_cloud = Vec::new();
    let mut lift_power_cloud = Vec::new();
    for o in outcomes {
        if let (Some(p), Some(l)) = (o.metric_value("power_w"), o.metric_value("lift_n")) {
            lift_power_cloud.push((p, l));
        }
        if let (Some(f), Some(p)) = (o.metric_value("fti_cr"), o.metric_value("phi0_deg")) {
            kinematic_cloud.push((f, p));
        }
        if let (Some(s), Some(tq)) = (
            o.metric_value("power_saving_pct"),
            o.metric_value("torque_change_pct"),
        ) {
            clouds.push((s, tq));
        }
    }
    let defective_pct = {
        let nonsing = outcomes.iter().filter(|o| !o.is_failed()).count() as f64;
        viol("defective") * nonsing / settings.samples.max(1) as f64
    };
    Ok(ToleranceRecord {
        stats: ToleranceStats {
            design,
            tolerance_mm: settings.tolerance_mm,
            samples: settings.samples,
            singular_pct: pct(report.failure_share("singular")),
            defective_pct,
            amplitude_violation_pct: viol("amplitude"),
            fti_violation_pct: viol("fti"),
            qrr_violation_pct: viol("qrr"),
            grashof_violation_pct: viol("grashof"),
            fti_mean: m("fti_cr").map_or(f64::NAN, |s| s.mean),
            fti_sd: m("fti_cr").map_or(f64::NAN, |s| s.std_dev),
            phi0_mean_deg: m("phi0_deg").map_or(f64::NAN, |s| s.mean),
            phi0_sd_deg: m("phi0_deg").map_or(f64::NAN, |s| s.std_dev),
            saving_mean_pct: m("power_saving_pct").map(|s| s.mean),
            saving_sd_pct: m("power_saving_pct").map(|s| s.std_dev),
            torque_change_mean_pct: m("torque_change_pct").map(|s| s.mean),
            torque_change_sd_pct: m("torque_change_pct").map(|s| s.std_dev),
        },
        clouds,
        kinematic_cloud,
        lift_power_cloud,
    })
}

/// The robust-selection rule (documented in docs/conventions.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SelectionRule {
    /// Keep at least this many designs after the singularity cut.
    pub min_keep: usize,
    /// Singularity cut-off: keep designs whose singular share is at most
    /// this quantile of the front's singular shares.
    pub singular_quantile: f64,
    /// Discard designs whose mean FTI_cr is more than this below FTI_min.
    pub fti_slack: f64,
    /// Discard designs whose mean φ0 is more than this below φ_min (degrees).
    pub phi0_slack_deg: f64,
    /// How many survivors get the aerodynamic tolerance study.
    pub shortlist: usize,
    /// Weight of the torque increase against the power saving in the final score.
    pub torque_weight: f64,
}

impl Default for SelectionRule {
    fn default() -> Self {
        Self {
            min_keep: 5,
            singular_quantile: 1.0 / 3.0,
            fti_slack: 0.05,
            phi0_slack_deg: 2.0,
            shortlist: 3,
            torque_weight: 0.1,
        }
    }
}

impl SelectionRule {
    /// Steps 1–2 of the rule: the singularity cut, then the FTI and φ0 means.
    /// `savings[i]` is design i's nominal power saving (%), used to order the
    /// shortlist. Returns the shortlisted design indices, best saving first.
    pub fn shortlist(
        &self,
        records: &[ToleranceRecord],
        savings: &[f64],
        fti_min: f64,
        phi_min_deg: f64,
    ) -> Vec<usize> {
        if records.is_empty() {
            return Vec::new();
        }
        let mut sing: Vec<f64> = records.iter().map(|r| r.stats.singular_pct).collect();
        sing.sort_by(f64::total_cmp);
        let q = ((sing.len() - 1) as f64 * self.singular_quantile).round() as usize;
        let cut = sing[q];
        let mut by_sing: Vec<&ToleranceRecord> = records.iter().collect();
        by_sing.sort_by(|a, b| a.stats.singular_pct.total_cmp(&b.stats.singular_pct));
        let mut kept: Vec<&ToleranceRecord> = by_sing
            .iter()
            .copied()
            .filter(|r| r.stats.singular_pct <= cut)
            .collect();
        if kept.len() < self.min_keep {
            kept = by_sing.iter().copied().take(self.min_keep).collect();
        }
        let ok = |r: &&ToleranceRecord| {
            r.stats.fti_mean >= fti_min - self.fti_slack
                && r.stats.phi0_mean_deg >= phi_min_deg - self.phi0_slack_deg
        };
        let mut good: Vec<&ToleranceRecord> = kept.iter().copied().filter(ok).collect();
        if good.is_empty() {
            // Nothing passes: keep the ones closest to the limits.
            let mut k = kept.clone();
            k.sort_by(|a, b| {
                let s = |r: &ToleranceRecord| {
                    (r.stats.fti_mean - fti_min).min(0.0)
                        + (r.stats.phi0_mean_deg - phi_min_deg).min(0.0) / 10.0
                };
                s(b).total_cmp(&s(a))
            });
            good = k.into_iter().take(self.shortlist.max(1)).collect();
        }
        let saving = |r: &ToleranceRecord| {
            savings
                .get(r.stats.design)
                .copied()
                .unwrap_or(f64::NEG_INFINITY)
        };
        good.sort_by(|a, b| saving(b).total_cmp(&saving(a)));
        good.iter()
            .take(self.shortlist.max(1))
            .map(|r| r.stats.design)
            .collect()
    }

    /// Step 3: the score of a shortlisted design from its aerodynamic
    /// tolerance study: (mean − sd) of the power saving minus `torque_weight`
    /// times (mean + sd) of any torque increase. Higher is better.
    pub fn score(&self, r: &ToleranceRecord) -> f64 {
        match (
            r.stats.saving_mean_pct,
            r.stats.saving_sd_pct,
            r.stats.torque_change_mean_pct,
            r.stats.torque_change_sd_pct,
        ) {
            (Some(sm), Some(ss), Some(tm), Some(ts)) => {
                sm - ss - self.torque_weight * (tm + ts).max(0.0)
            }
            _ => f64::NEG_INFINITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(design: usize, sing: f64, fti: f64, phi0: f64) -> ToleranceRecord {
        ToleranceRecord {
            stats: ToleranceStats {
                design,
                tolerance_mm: 0.5,
                samples: 100,
                singular_pct: sing,
                defective_pct: 0.0,
                amplitude_violation_pct: 0.0,
                fti_violation_pct: 0.0,
                qrr_violation_pct: 0.0,
                grashof_violation_pct: 0.0,
                fti_mean: fti,
                fti_sd: 0.0,
                phi0_mean_deg: phi0,
                phi0_sd_deg: 0.0,
                saving_mean_pct: None,
                saving_sd_pct: None,
                torque_change_mean_pct: None,
                torque_change_sd_pct: None,
            },
            clouds: vec![],
            kinematic_cloud: vec![],
            lift_power_cloud: vec![],
        }
    }

    #[test]
    fn shortlist_applies_the_cuts_in_order() {
        let rule = SelectionRule {
            min_keep: 3,
            shortlist: 2,
            ..SelectionRule::default()
        };
        // Six designs; the singular tercile keeps 0, 1, 2 (≤ 10 %).
        let recs = vec![
            rec(0, 0.0, 0.70, 125.0),
            rec(1, 5.0, 0.50, 125.0), // FTI mean far below 0.65: out
            rec(2, 10.0, 0.66, 130.0),
            rec(3, 40.0, 0.80, 140.0),
            rec(4, 50.0, 0.80, 140.0),
            rec(5, 60.0, 0.80, 140.0),
        ];
        let savings = [10.0, 50.0, 20.0, 90.0, 90.0, 90.0];
        let s = rule.shortlist(&recs, &savings, 0.65, 120.0);
        assert_eq!(s, vec![2, 0]);
    }

    #[test]
    fn an_all_singular_record_survives_a_json_round_trip() {
        // No non-singular sample: the means are NaN, which JSON writes as null.
        let mut r = rec(7, 100.0, f64::NAN, f64::NAN);
        r.stats.fti_sd = f64::NAN;
        r.stats.phi0_sd_deg = f64::NAN;
        let text = serde_json::to_string(&r).unwrap();
        assert!(text.contains("\"fti_mean\":null"), "{text}");
        let back: ToleranceRecord = serde_json::from_str(&text).unwrap();
        assert!(back.stats.fti_mean.is_nan() && back.stats.phi0_mean_deg.is_nan());
        assert_eq!(back.stats.design, 7);
        assert_eq!(back.stats.singular_pct, 100.0);
        // The flattened record and a plain statistics row share their keys.
        let row: ToleranceStats = serde_json::from_str(&text).unwrap();
        assert_eq!(row.design, 7);
    }

    #[test]
    fn score_prefers_saving_and_penalizes_torque() {
        let rule = SelectionRule::default();
        let mut a = rec(0, 0.0, 0.7, 125.0);
        a.stats.saving_mean_pct = Some(30.0);
        a.stats.saving_sd_pct = Some(3.0);
        a.stats.torque_change_mean_pct = Some(50.0);
        a.stats.torque_change_sd_pct = Some(10.0);
        let mut b = a.clone();
        b.stats.torque_change_mean_pct = Some(-10.0);
        assert!((rule.score(&a) - (27.0 - 6.0)).abs() < 1e-12);
        assert!((rule.score(&b) - 27.0).abs() < 1e-12);
        assert!(rule.score(&rec(0, 0.0, 0.7, 125.0)).is_infinite());
    }
}
