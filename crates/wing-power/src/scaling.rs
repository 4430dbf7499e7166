//! Frequency scaling at constant force coefficients (paper §Discussion):
//! `L̄ = c f²`, `P̄ = d f³`, `τ0 = e f²`.
//!
//! With the non-dimensional history fixed (the coefficients barely change
//! between 10 and 20 Hz, paper Tab. S2), every dimensional force scales with
//! `Ω_ref² ∝ f²` and every power with `f³`, so these laws are exact for the
//! model; only the Reynolds-number dependence of the aerodynamics is ignored.

use serde::{Deserialize, Serialize};

use crate::error::{Result, WingPowerError, finite_result, positive};
use crate::model::CycleSummary;
use crate::units;

/// The constants of the frequency-scaling laws of one design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrequencyScaling {
    /// `c = L̄ / f²`, N·s².
    pub lift: f64,
    /// `d = P̄ / f³`, W·s³ (the mean chosen by the model's `PowerMean`).
    pub power: f64,
    /// `e = τ0 / f²`, N·m·s².
    pub peak_torque: f64,
    /// `Re / f`, s (the Reynolds number grows linearly with `f`).
    pub reynolds: f64,
}

/// A design at one frequency, SI units (per wing).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OperatingPoint {
    /// Flapping frequency, Hz.
    pub frequency: f64,
    /// Mean lift, N.
    pub mean_lift: f64,
    /// Mean power, W.
    pub mean_power: f64,
    /// Peak input torque, N·m.
    pub peak_input_torque: f64,
    /// Reynolds number.
    pub reynolds_number: f64,
}

/// An [`OperatingPoint`] in the units MAV builders quote.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BuilderUnits {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Mean lift, gram-force.
    pub lift_gram_force: f64,
    /// Mean power, W.
    pub power_watts: f64,
    /// Peak input torque, kg·cm.
    pub peak_torque_kg_cm: f64,
}

impl OperatingPoint {
    /// The same point in gf, W, kg·cm and Hz.
    #[must_use]
    pub fn in_builder_units(&self) -> BuilderUnits {
        BuilderUnits {
            frequency_hz: self.frequency,
            lift_gram_force: units::newtons_to_gram_force(self.mean_lift),
            power_watts: self.mean_power,
            peak_torque_kg_cm: units::newton_metres_to_kg_cm(self.peak_input_torque),
        }
    }
}

/// One design against a reference at equal mean lift.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EqualLiftComparison {
    /// `P / P_r = (d/d_r)(c_r/c)^{3/2}`, the same at every lift.
    pub power_ratio: f64,
    /// `100 (1 - P/P_r)`: percentage of power saved.
    pub power_saving_percent: f64,
    /// `τ0 / τ0_r = (e/e_r)(c_r/c)`, the same at every lift.
    pub peak_torque_ratio: f64,
    /// `100 (τ0/τ0_r - 1)`: percentage change in peak input torque.
    pub peak_torque_change_percent: f64,
    /// `f / f_r = √(c_r/c)`.
    pub frequency_ratio: f64,
}

impl FrequencyScaling {
    /// The constants of an evaluated cycle.
    #[must_use]
    pub fn from_summary(summary: &CycleSummary) -> Self {
        let f = summary.flapping.frequency;
        let f2 = f * f;
        Self {
            lift: summary.mean_lift / f2,
            power: summary.design_power() / (f2 * f),
            peak_torque: summary.peak_input_torque / f2,
            reynolds: summary.scales.reynolds_number / f,
        }
    }

    /// The design at frequency `frequency` (Hz).
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] unless `frequency` is positive and finite,
    /// [`WingPowerError::NonFiniteResult`] if a result overflows.
    pub fn at_frequency(&self, frequency: f64) -> Result<OperatingPoint> {
        let f = positive("flapping frequency", frequency)?;
        Ok(OperatingPoint {
            frequency: f,
            mean_lift: finite_result("mean lift", self.lift * f * f)?,
            mean_power: finite_result("mean power", self.power * f * f * f)?,
            peak_input_torque: finite_result("peak input torque", self.peak_torque * f * f)?,
            reynolds_number: finite_result("Reynolds number", self.reynolds * f)?,
        })
    }

    /// Frequency `f* = √(L*/c)` giving mean lift `target_lift` (N).
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] for a bad target,
    /// [`WingPowerError::NonPositiveLift`] if `c ≤ 0`.
    pub fn frequency_for_lift(&self, target_lift: f64) -> Result<f64> {
        let target = positive("target lift", target_lift)?;
        if !(self.lift.is_finite() && self.lift > 0.0) {
            return Err(WingPowerError::NonPositiveLift {
                mean_lift: self.lift,
            });
        }
        Ok((target / self.lift).sqrt())
    }

    /// The design at the frequency giving mean lift `target_lift` (N).
    ///
    /// # Errors
    /// As [`FrequencyScaling::frequency_for_lift`].
    pub fn at_lift(&self, target_lift: f64) -> Result<OperatingPoint> {
        let f = self.frequency_for_lift(target_lift)?;
        let mut point = self.at_frequency(f)?;
        // Exactly the target, not c f*² with its last-bit rounding.
        point.mean_lift = target_lift;
        Ok(point)
    }

    /// This design against `reference`, both at the same mean lift (any lift:
    /// the ratios do not depend on it).
    ///
    /// # Errors
    /// [`WingPowerError::NonPositiveLift`] if either design makes no lift,
    /// [`WingPowerError::NotPositive`] if the reference's power or torque
    /// constant is not positive.
    pub fn compare_at_equal_lift(&self, reference: &Self) -> Result<EqualLiftComparison> {
        for c in [self.lift, reference.lift] {
            if !(c.is_finite() && c > 0.0) {
                return Err(WingPowerError::NonPositiveLift { mean_lift: c });
            }
        }
        positive("reference mean power", reference.power)?;
        positive("reference peak torque", reference.peak_torque)?;
        let lift_ratio = reference.lift / self.lift;
        let power_ratio = finite_result(
            "power ratio",
            self.power / reference.power * lift_ratio.powf(1.5),
        )?;
        let peak_torque_ratio = finite_result(
            "peak torque ratio",
            self.peak_torque / reference.peak_torque * lift_ratio,
        )?;
        Ok(EqualLiftComparison {
            power_ratio,
            power_saving_percent: 100.0 * (1.0 - power_ratio),
            peak_torque_ratio,
            peak_torque_change_percent: 100.0 * (peak_torque_ratio - 1.0),
            frequency_ratio: lift_ratio.sqrt(),
        })
    }
}
