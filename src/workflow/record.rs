//! One design's record (what the report, the CSV tables and the JSON
//! checkpoints hold) and the checks that decide whether its aerodynamics can
//! stand in a comparison.

use serde::{Deserialize, Serialize};

use super::robust::{Reference, nan_from_null};
use crate::error::FlapError;
use crate::evaluate::{Aero, CONSTRAINT_NAMES, DesignEvaluation, Evaluator};
use crate::output::{Table, csv_float};
use crate::topology::P2;

/// One design with everything the report needs. A value that is NaN (no
/// aerodynamics, a lift that cannot be rescaled) is written `null` in JSON
/// and read back as NaN, so such a record survives a resume.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignRecord {
    /// Index in the Pareto set (sorted by mean power); `None` for the baseline.
    pub index: Option<usize>,
    /// Design vector.
    pub x: Vec<f64>,
    /// Node layout at the initial crank angle.
    pub layout: Vec<P2>,
    /// Amplitude φ0, degrees.
    #[serde(deserialize_with = "nan_from_null")]
    pub phi0_deg: f64,
    /// Critical FTI.
    #[serde(deserialize_with = "nan_from_null")]
    pub fti_cr: f64,
    /// Measured quick-return ratio.
    #[serde(deserialize_with = "nan_from_null")]
    pub qrr: f64,
    /// Constraint values g ≤ 0.
    pub constraints: [f64; 6],
    /// Mean lift coefficient.
    #[serde(deserialize_with = "nan_from_null")]
    pub c_l: f64,
    /// Mean drag coefficient.
    #[serde(deserialize_with = "nan_from_null")]
    pub c_d: f64,
    /// Mean lift at the design frequency, N (per wing).
    #[serde(deserialize_with = "nan_from_null")]
    pub lift_n: f64,
    /// Mean power at the design frequency, W.
    #[serde(deserialize_with = "nan_from_null")]
    pub power_w: f64,
    /// Peak input torque at the design frequency, N·m.
    #[serde(deserialize_with = "nan_from_null")]
    pub peak_torque_nm: f64,
    /// Frequency for the target lift, Hz.
    #[serde(deserialize_with = "nan_from_null")]
    pub target_frequency_hz: f64,
    /// Mean power at the target lift, W.
    #[serde(deserialize_with = "nan_from_null")]
    pub target_power_w: f64,
    /// Peak input torque at the target lift, kg·cm.
    #[serde(deserialize_with = "nan_from_null")]
    pub target_torque_kg_cm: f64,
    /// Power saving vs the baseline at equal lift, %.
    #[serde(deserialize_with = "nan_from_null")]
    pub power_saving_pct: f64,
    /// Peak-torque change vs the baseline at equal lift, %.
    #[serde(deserialize_with = "nan_from_null")]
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
pub(crate) fn flown(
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

pub(crate) fn record(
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

/// The CSV column names of a design vector's entries, each with its unit:
/// the space's `geometric` coordinates in crank lengths (`x3_crank`), the
/// hinge stiffness as log₁₀ of N·m/rad, the rotation's duration and
/// advance in periods; angles already end in `_deg`.
pub fn csv_columns(names: &[String], geometric: usize) -> Vec<String> {
    use crate::evaluate::HINGE_STIFFNESS_NAME;
    use crate::prescribed::{PITCH_ADVANCE_NAME, PITCH_DURATION_NAME};
    names
        .iter()
        .enumerate()
        .map(|(i, n)| match n.as_str() {
            _ if i < geometric => format!("{n}_crank"),
            HINGE_STIFFNESS_NAME => format!("{n}_nm_per_rad"),
            PITCH_DURATION_NAME | PITCH_ADVANCE_NAME => format!("{n}_period"),
            _ => n.clone(),
        })
        .collect()
}

/// The CSV table of designs: summary columns, then one column per design
/// variable (named as in the design vector) and per constraint value
/// (`g_<name>`, ≤ 0 satisfied). The baseline's index is `baseline`.
/// `names` are the columns of the design variables, with their units
/// ([`csv_columns`]).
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_without_aerodynamics_survives_json() {
        let nan = f64::NAN;
        let r = DesignRecord {
            index: None,
            x: vec![1.0, 2.5],
            layout: vec![[0.0, 1.0]],
            phi0_deg: 120.0,
            fti_cr: 0.7,
            qrr: 1.0,
            constraints: [0.0, -1.0, 0.0, 0.5, -0.1, 0.0],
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
            aero_error: Some("no regular cycle".into()),
        };
        let text = serde_json::to_string(&r).unwrap();
        assert!(text.contains("\"c_l\":null"), "{text}");
        let back: DesignRecord = serde_json::from_str(&text).unwrap();
        assert!(back.c_l.is_nan() && back.torque_change_pct.is_nan());
        assert_eq!((back.phi0_deg, back.x.clone()), (120.0, r.x.clone()));
        assert_eq!(back.aero_error, r.aero_error);
    }
}
