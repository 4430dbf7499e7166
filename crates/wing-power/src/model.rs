//! The wing model: blade-element lift, torques and power over one cycle.

use serde::{Deserialize, Serialize};

use crate::cycle::{CycleSamples, Flapping};
use crate::error::{Result, WingPowerError, finite_result};
use crate::scaling::{FrequencyScaling, OperatingPoint};
use crate::{Fluid, WingGeometry, WingStructure};

/// Relative tolerance on the period spanned by the samples against
/// `T̃ = 2 φ0 r̂2 r_a` (1 %, several steps at the UVLM's ≈ 700 per cycle, far
/// below the factor 180/π of a degrees-for-radians slip).
pub const PERIOD_TOLERANCE: f64 = 0.01;

/// Largest admissible net sweep `|∫ Ω̃ dt̃|` as a fraction of the total sweep
/// `∫ |Ω̃| dt̃` for the cycle to count as closed.
pub const CLOSURE_TOLERANCE: f64 = 0.01;

/// Relative slack on the cycle mean of `|Ω̃|`, which is exactly 1 when the data
/// sweeps `2 φ0` per cycle and larger for a defective (multi-reversal) stroke.
pub const AMPLITUDE_TOLERANCE: f64 = 0.01;

/// Which cycle mean of `P_mech(t)` a design is judged by: how much of the
/// power the wing returns to the drive (negative `P_mech`) the drive
/// recovers.
///
/// With `P⁺ = max(P_mech, 0)` and `P⁻ = min(P_mech, 0)`, a drive that
/// recovers the fraction η of the returned power needs `⟨P⁺⟩ + η⟨P⁻⟩`:
/// η = 1 is [`PowerMean::Plain`], η = 0 [`PowerMean::PositivePart`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PowerMean {
    /// Plain cycle mean (η = 1): power returned by the wing is recovered
    /// in full. The paper's reading (REFERENCE §2 ruling), the default.
    #[default]
    Plain,
    /// Mean of `max(P_mech, 0)` (η = 0): a drive that cannot take energy
    /// back (a brushed DC motor behind a diode-protected driver, a
    /// non-backdrivable gear).
    PositivePart,
    /// A drive that recovers the fraction `recovery` ∈ [0, 1] of the power
    /// the wing returns (regenerative braking with a stated efficiency).
    Regenerative {
        /// Recovered fraction η of the returned power, 0 to 1.
        recovery: f64,
    },
}

impl PowerMean {
    /// The recovered fraction η: 1 for the plain mean, 0 for the positive
    /// part.
    #[must_use]
    pub fn recovery(&self) -> f64 {
        match self {
            Self::Plain => 1.0,
            Self::PositivePart => 0.0,
            Self::Regenerative { recovery } => *recovery,
        }
    }

    /// `⟨P⁺⟩ + η⟨P⁻⟩` from the plain mean and the mean positive part.
    #[must_use]
    pub fn of(&self, mean: f64, mean_positive: f64) -> f64 {
        match self {
            // Exact, not through η: the two classic means keep their bits.
            Self::Plain => mean,
            Self::PositivePart => mean_positive,
            Self::Regenerative { recovery } => mean_positive + recovery * (mean - mean_positive),
        }
    }

    /// Checks η ∈ [0, 1].
    ///
    /// # Errors
    /// [`WingPowerError::OutOfRange`] for a fraction outside [0, 1] or NaN.
    pub fn validate(&self) -> Result<()> {
        crate::error::in_range("power recovery fraction", self.recovery(), 0.0, 1.0).map(|_| ())
    }
}

/// Which parts of the power the drive delivers a design is judged by.
///
/// The sweep's power (aerodynamic and inertial, paper Eq. power) is always
/// counted. The pitch's power is what the drive pays to pitch the wing:
/// with a passive hinge the work it delivers through the pivot (the
/// chord's static moment couples the pitch to the sweep), with a prescribed
/// pitch also the work of the pitch actuation
/// ([`CycleSamples::with_pitch_power`]). The paper neglects it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PowerAccounting {
    /// The sweep's power only (the paper's Eq. power); the pitch's power,
    /// when given, is reported beside it ([`CycleSummary::mean_pitch_power`]).
    #[default]
    Sweep,
    /// Sweep and pitch: everything the drive delivers. Needs the pitch
    /// power series.
    Total,
}

impl PowerAccounting {
    /// Whether this is the paper's sweep-only accounting.
    #[must_use]
    pub fn is_sweep(&self) -> bool {
        matches!(self, Self::Sweep)
    }
}

/// Dimensional reference scales of one operating point (paper App. A).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceScales {
    /// `Ω_ref = 2 φ0 f`, rad/s (mean sweep rate).
    pub angular_velocity: f64,
    /// `U_ref = Ω_ref r̂2 R`, m/s.
    pub velocity: f64,
    /// `L_ref = c̄`, m.
    pub length: f64,
    /// `T_ref = c̄ / U_ref`, s.
    pub time: f64,
    /// Non-dimensional period `T̃ = 1 / (f T_ref) = 2 φ0 r̂2 r_a`.
    pub nondimensional_period: f64,
    /// Reynolds number `U_ref c̄ / ν`.
    pub reynolds_number: f64,
}

/// Cycle means and peaks of one wing at one operating point, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CycleSummary {
    /// The operating point evaluated.
    pub flapping: Flapping,
    /// Reference scales at that point.
    pub scales: ReferenceScales,
    /// Which mean power the design is judged by (see [`CycleSummary::design_power`]).
    pub power_mean: PowerMean,
    /// Which parts of the power `P_mech` holds.
    #[serde(default)]
    pub power_accounting: PowerAccounting,
    /// Number of samples the means are taken over (one period, no repeat).
    pub samples_used: usize,
    /// Cycle mean `C̄_L`.
    pub mean_lift_coefficient: f64,
    /// Cycle mean of the drag coefficient `C_D = -sign(Ω̃) C_H`.
    pub mean_drag_coefficient: f64,
    /// Cycle mean of `|Ω̃|` (1 for a stroke of exactly the stated amplitude).
    pub mean_abs_sweep_rate: f64,
    /// Mean lift `L̄`, N.
    pub mean_lift: f64,
    /// Plain cycle mean of `P_mech`, W.
    pub mean_power: f64,
    /// Cycle mean of `max(P_mech, 0)`, W.
    pub mean_positive_power: f64,
    /// Cycle mean of the aerodynamic part `-τ_aero Ω`, W.
    pub mean_aerodynamic_power: f64,
    /// Cycle mean of the inertial part `I Ω̇ Ω`, W (≈ 0 for a closed cycle).
    pub mean_inertial_power: f64,
    /// Cycle mean of the pitch's power, W (in `P_mech` only with
    /// [`PowerAccounting::Total`]); NaN when the samples carry none.
    #[serde(default = "nan")]
    pub mean_pitch_power: f64,
    /// `max |P_mech|`, W.
    pub peak_power: f64,
    /// Peak input torque `τ0 = max |P_mech| / (2π f)` of a lossless
    /// mechanism driven at constant crank speed, N·m.
    pub peak_input_torque: f64,
}

impl CycleSummary {
    /// The mean power selected by [`CycleSummary::power_mean`], W.
    #[must_use]
    pub fn design_power(&self) -> f64 {
        self.power_mean
            .of(self.mean_power, self.mean_positive_power)
    }

    /// Frequency-scaling constants `L̄ = c f²`, `P̄ = d f³`, `τ0 = e f²`.
    #[must_use]
    pub fn scaling(&self) -> FrequencyScaling {
        FrequencyScaling::from_summary(self)
    }

    /// This operating point at the frequency that gives mean lift
    /// `target_lift` (N); see [`FrequencyScaling::at_lift`].
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] for a bad target,
    /// [`WingPowerError::NonPositiveLift`] if the design makes no lift.
    pub fn at_lift(&self, target_lift: f64) -> Result<OperatingPoint> {
        self.scaling().at_lift(target_lift)
    }

    /// This operating point rescaled to another frequency (Hz).
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] for a bad frequency.
    pub fn at_frequency(&self, frequency: f64) -> Result<OperatingPoint> {
        self.scaling().at_frequency(frequency)
    }
}

/// Time histories of one wing over one cycle, SI units, one entry per input
/// sample (a repeated end sample included).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CycleHistory {
    /// Dimensional time `t = t̃ T_ref`, s.
    pub time: Vec<f64>,
    /// Sweep rate `Ω = Ω̃ Ω_ref`, rad/s.
    pub sweep_rate: Vec<f64>,
    /// Lift `L`, N.
    pub lift: Vec<f64>,
    /// Aerodynamic torque about the stroke axis along the sweep, N·m.
    pub aerodynamic_torque: Vec<f64>,
    /// Inertial torque `I Ω̇`, N·m.
    pub inertial_torque: Vec<f64>,
    /// Torque the mechanism applies, `τ_mech = τ_inertial - τ_aero`, N·m.
    pub mechanism_torque: Vec<f64>,
    /// The pitch's power, W (zeros when the samples carry none).
    pub pitch_power: Vec<f64>,
    /// Power `P_mech = τ_mech Ω` (plus the pitch's power with
    /// [`PowerAccounting::Total`]), W.
    pub power: Vec<f64>,
    /// Input torque of a lossless mechanism `τ_in = P_mech / (2π f)`, N·m.
    pub input_torque: Vec<f64>,
}

impl CycleHistory {
    fn clear(&mut self) {
        for v in self.columns_mut() {
            v.clear();
        }
    }

    fn columns_mut(&mut self) -> [&mut Vec<f64>; 9] {
        [
            &mut self.time,
            &mut self.sweep_rate,
            &mut self.lift,
            &mut self.aerodynamic_torque,
            &mut self.inertial_torque,
            &mut self.mechanism_torque,
            &mut self.pitch_power,
            &mut self.power,
            &mut self.input_torque,
        ]
    }
}

/// Builder of a [`WingModel`]; every field defaults to the paper's wing
/// (22 cm fruit-fly planform, mylar and carbon rods, air, plain mean power).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WingModelBuilder {
    /// Planform.
    pub geometry: WingGeometry,
    /// Structure.
    pub structure: WingStructure,
    /// Fluid.
    pub fluid: Fluid,
    /// Mean power the design is judged by.
    pub power_mean: PowerMean,
    /// Which parts of the power the design is judged by; left out of the
    /// serialized form when the paper's sweep-only one, so older saved
    /// models read back unchanged.
    #[serde(default, skip_serializing_if = "PowerAccounting::is_sweep")]
    pub power_accounting: PowerAccounting,
}

impl WingModelBuilder {
    /// Sets the planform.
    #[must_use]
    pub fn geometry(mut self, geometry: WingGeometry) -> Self {
        self.geometry = geometry;
        self
    }

    /// Sets the structure.
    #[must_use]
    pub fn structure(mut self, structure: WingStructure) -> Self {
        self.structure = structure;
        self
    }

    /// Sets the fluid.
    #[must_use]
    pub fn fluid(mut self, fluid: Fluid) -> Self {
        self.fluid = fluid;
        self
    }

    /// Sets which mean power designs are judged by.
    #[must_use]
    pub fn power_mean(mut self, power_mean: PowerMean) -> Self {
        self.power_mean = power_mean;
        self
    }

    /// Sets which parts of the power designs are judged by.
    #[must_use]
    pub fn power_accounting(mut self, power_accounting: PowerAccounting) -> Self {
        self.power_accounting = power_accounting;
        self
    }
    /// Validates the parts and builds the model.
    ///
    /// # Errors
    /// Whatever [`WingGeometry::validate`], [`WingStructure::validate`],
    /// [`Fluid::validate`] or [`PowerMean::validate`] reports.
    pub fn build(self) -> Result<WingModel> {
        self.geometry.validate()?;
        self.structure.validate()?;
        self.fluid.validate()?;
        self.power_mean.validate()?;
        Ok(WingModel::from_valid_parts(self))
    }
}

/// One wing with its fluid: turns a cycle of non-dimensional force
/// coefficients into lift, torques and power (paper Eqs. lift and power).
///
/// Everything is per wing. Construction validates the parameters once;
/// evaluation is a single allocation-free pass over the samples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "WingModelBuilder", into = "WingModelBuilder")]
pub struct WingModel {
    parts: WingModelBuilder,
    /// `I Ω_ref² r̂2 R / c̄` divided by `Ω_ref²`: inertial torque per unit `Ω̃'`
    /// is this times `Ω_ref²`.
    inertial_torque_factor: f64,
    /// `(ρ/2) r̂3³ R³ S`: aerodynamic torque per unit `C_H`, times `Ω_ref²`.
    aero_torque_factor: f64,
    /// `(ρ/2) r̂2² R² S`: lift per unit `C_L`, times `Ω_ref²`.
    lift_factor: f64,
}

impl TryFrom<WingModelBuilder> for WingModel {
    type Error = WingPowerError;
    fn try_from(parts: WingModelBuilder) -> Result<Self> {
        parts.build()
    }
}

impl From<WingModel> for WingModelBuilder {
    fn from(model: WingModel) -> Self {
        model.parts
    }
}

impl Default for WingModel {
    fn default() -> Self {
        Self::paper()
    }
}

fn nan() -> f64 {
    f64::NAN
}

/// `sign(x)` with `sign(0) = 0`.
fn sign0(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl WingModel {
    /// A builder starting from the paper's wing.
    #[must_use]
    pub fn builder() -> WingModelBuilder {
        WingModelBuilder::default()
    }

    /// The paper's wing in air (all defaults).
    #[must_use]
    pub fn paper() -> Self {
        // The defaults are constants checked by the test suite.
        Self::from_valid_parts(WingModelBuilder::default())
    }

    fn from_valid_parts(parts: WingModelBuilder) -> Self {
        let g = &parts.geometry;
        let rho = parts.fluid.density;
        let s = g.area();
        let r = g.length;
        let inertia = parts.structure.moment_of_inertia(g);
        Self {
            inertial_torque_factor: inertia * g.r2_hat() * r / g.mean_chord(),
            aero_torque_factor: 0.5 * rho * g.r3_hat_cubed * r * r * r * s,
            lift_factor: 0.5 * rho * g.r2_hat_squared * r * r * s,
            parts,
        }
    }

    /// The planform.
    #[must_use]
    pub fn geometry(&self) -> &WingGeometry {
        &self.parts.geometry
    }

    /// The structure.
    #[must_use]
    pub fn structure(&self) -> &WingStructure {
        &self.parts.structure
    }

    /// The fluid.
    #[must_use]
    pub fn fluid(&self) -> &Fluid {
        &self.parts.fluid
    }

    /// The mean power designs are judged by.
    #[must_use]
    pub fn power_mean(&self) -> PowerMean {
        self.parts.power_mean
    }
    /// Which parts of the power designs are judged by.
    #[must_use]
    pub fn power_accounting(&self) -> PowerAccounting {
        self.parts.power_accounting
    }
    /// `½ ρ U_ref³ S`, W: the unit of [`CycleSamples::with_pitch_power`]'s
    /// series at an operating point.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn section_power_unit(&self, flapping: Flapping) -> Result<f64> {
        let u = self.reference_scales(flapping)?.velocity;
        Ok(0.5 * self.parts.fluid.density * u * u * u * self.parts.geometry.area())
    }

    /// Moment of inertia of the wing about the stroke axis, kg·m².
    #[must_use]
    pub fn moment_of_inertia(&self) -> f64 {
        self.parts.structure.moment_of_inertia(&self.parts.geometry)
    }

    /// Wing mass, kg.
    #[must_use]
    pub fn wing_mass(&self) -> f64 {
        self.parts.structure.wing_mass(&self.parts.geometry)
    }

    /// Inertia parameter of Eq. power, `(ρ_w/ρ) t̃_w r̂2³`, `t̃_w = t_w / c̄`.
    #[must_use]
    pub fn inertia_parameter(&self) -> f64 {
        let g = &self.parts.geometry;
        let st = &self.parts.structure;
        st.wing_density(g) / self.parts.fluid.density * st.membrane_thickness / g.mean_chord()
            * g.r2_hat_squared
            * g.r2_hat()
    }

    /// Reynolds number `Re = 2 φ0 f R² r̂2 / (r_a ν)`.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn reynolds_number(&self, flapping: Flapping) -> Result<f64> {
        Ok(self.reference_scales(flapping)?.reynolds_number)
    }

    /// Reference scales at an operating point.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn reference_scales(&self, flapping: Flapping) -> Result<ReferenceScales> {
        flapping.validate()?;
        let g = &self.parts.geometry;
        let angular_velocity = 2.0 * flapping.amplitude * flapping.frequency;
        let velocity = angular_velocity * g.r2();
        let length = g.mean_chord();
        Ok(ReferenceScales {
            angular_velocity,
            velocity,
            length,
            time: length / velocity,
            nondimensional_period: g.nondimensional_period(flapping.amplitude),
            reynolds_number: velocity * length / self.parts.fluid.kinematic_viscosity,
        })
    }

    /// Number of samples forming one period without repetition, after
    /// checking the span against `T̃`.
    fn samples_per_period(&self, cycle: &CycleSamples<'_>, period: f64) -> Result<usize> {
        let n = cycle.len();
        let open = n as f64 * cycle.step;
        let closed = (n - 1) as f64 * cycle.step;
        let (m, span) = if (open - period).abs() <= (closed - period).abs() {
            (n, open)
        } else {
            (n - 1, closed)
        };
        if (span - period).abs() > PERIOD_TOLERANCE * period {
            return Err(WingPowerError::PeriodMismatch {
                expected: period,
                found: span,
            });
        }
        Ok(m)
    }

    /// Cycle means and peaks of lift, power and input torque.
    ///
    /// Allocation-free. The cycle must span one period `T̃ = 2 φ0 r̂2 r_a`
    /// (half-open or closed, see [`CycleSamples`]), close (`|∫Ω̃| ≤ 1 %` of
    /// `∫|Ω̃|`) and sweep at least `2 φ0` (cycle mean `|Ω̃| ≥ 0.99`).
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] / [`WingPowerError::OutOfRange`] for
    /// the amplitude or frequency, [`WingPowerError::PeriodMismatch`],
    /// [`WingPowerError::CycleNotClosed`], [`WingPowerError::SweepBelowAmplitude`],
    /// or [`WingPowerError::NonFiniteResult`] if extreme inputs overflow.
    pub fn evaluate(&self, cycle: &CycleSamples<'_>, flapping: Flapping) -> Result<CycleSummary> {
        self.run(cycle, flapping, None)
    }

    /// Like [`WingModel::evaluate`], and also returns the time histories.
    ///
    /// # Errors
    /// As [`WingModel::evaluate`].
    pub fn evaluate_history(
        &self,
        cycle: &CycleSamples<'_>,
        flapping: Flapping,
    ) -> Result<(CycleSummary, CycleHistory)> {
        let mut history = CycleHistory::default();
        let summary = self.evaluate_history_into(cycle, flapping, &mut history)?;
        Ok((summary, history))
    }

    /// Like [`WingModel::evaluate_history`], writing into `history` (its
    /// buffers are cleared and reused, so repeated calls do not allocate once
    /// they are large enough). On error `history` is left empty.
    ///
    /// # Errors
    /// As [`WingModel::evaluate`].
    pub fn evaluate_history_into(
        &self,
        cycle: &CycleSamples<'_>,
        flapping: Flapping,
        history: &mut CycleHistory,
    ) -> Result<CycleSummary> {
        history.clear();
        let result = self.run(cycle, flapping, Some(history));
        if result.is_err() {
            history.clear();
        }
        result
    }

    fn run(
        &self,
        cycle: &CycleSamples<'_>,
        flapping: Flapping,
        mut history: Option<&mut CycleHistory>,
    ) -> Result<CycleSummary> {
        let scales = self.reference_scales(flapping)?;
        let m = self.samples_per_period(cycle, scales.nondimensional_period)?;

        let w_ref = scales.angular_velocity;
        let w_ref_sq = w_ref * w_ref;
        let lift_k = self.lift_factor * w_ref_sq;
        let aero_k = self.aero_torque_factor * w_ref_sq;
        let inertial_k = self.inertial_torque_factor * w_ref_sq;
        let to_input_torque = 1.0 / (core::f64::consts::TAU * flapping.frequency);
        let accounting = self.parts.power_accounting;
        let pitch_k = match (cycle.pitch_power, accounting) {
            (Some(_), _) => self.section_power_unit(flapping)?,
            (None, PowerAccounting::Total) => return Err(WingPowerError::MissingPitchPower),
            (None, PowerAccounting::Sweep) => 0.0,
        };
        let total = matches!(accounting, PowerAccounting::Total);
        let mut sum_pitch = 0.0;

        let mut sum_cl = 0.0;
        let mut sum_cd = 0.0;
        let mut sum_net = 0.0;
        let mut sum_abs = 0.0;
        let mut sum_power = 0.0;
        let mut sum_positive = 0.0;
        let mut sum_aero = 0.0;
        let mut sum_inertial = 0.0;
        let mut peak: f64 = 0.0;

        let n = cycle.len();
        for i in 0..n {
            let w_nd = cycle.sweep_rate[i];
            let ch = cycle.horizontal_coeff[i];
            let omega = w_nd * w_ref;
            let tau_aero = ch * aero_k;
            let tau_inertial = cycle.sweep_accel[i] * inertial_k;
            let tau_mech = tau_inertial - tau_aero;
            let pitch = cycle.pitch_power.map_or(0.0, |p| p[i] * pitch_k);
            let power = if total {
                tau_mech * omega + pitch
            } else {
                tau_mech * omega
            };
            if let Some(h) = history.as_deref_mut() {
                h.time.push(cycle.time[i] * scales.time);
                h.sweep_rate.push(omega);
                h.lift.push(cycle.lift_coeff[i] * lift_k);
                h.aerodynamic_torque.push(tau_aero);
                h.inertial_torque.push(tau_inertial);
                h.mechanism_torque.push(tau_mech);
                h.pitch_power.push(pitch);
                h.power.push(power);
                h.input_torque.push(power * to_input_torque);
            }
            if i >= m {
                continue;
            }
            sum_cl += cycle.lift_coeff[i];
            sum_cd -= sign0(w_nd) * ch;
            sum_net += w_nd;
            sum_abs += w_nd.abs();
            sum_power += power;
            sum_positive += power.max(0.0);
            sum_aero -= tau_aero * omega;
            sum_inertial += tau_inertial * omega;
            sum_pitch += pitch;
            peak = peak.max(power.abs());
        }

        let inv = 1.0 / m as f64;
        // The sums are finite: every input was checked when the samples were built.
        if sum_net.abs() > CLOSURE_TOLERANCE * sum_abs {
            return Err(WingPowerError::CycleNotClosed {
                net_sweep: sum_net * cycle.step,
                total_sweep: sum_abs * cycle.step,
            });
        }
        let mean_abs = sum_abs * inv;
        if mean_abs < 1.0 - AMPLITUDE_TOLERANCE {
            return Err(WingPowerError::SweepBelowAmplitude {
                mean_abs_sweep_rate: mean_abs,
            });
        }
        let mean_cl = sum_cl * inv;
        for (quantity, value) in [
            ("mean lift coefficient", mean_cl),
            ("mean drag coefficient", sum_cd),
            ("mean power", sum_power),
            ("mean positive power", sum_positive),
            ("mean aerodynamic power", sum_aero),
            ("mean inertial power", sum_inertial),
            ("mean pitch power", sum_pitch),
            ("mean lift", mean_cl * lift_k),
            ("peak power", peak),
        ] {
            finite_result(quantity, value)?;
        }
        Ok(CycleSummary {
            flapping,
            scales,
            power_mean: self.parts.power_mean,
            power_accounting: accounting,
            samples_used: m,
            mean_lift_coefficient: mean_cl,
            mean_drag_coefficient: sum_cd * inv,
            mean_abs_sweep_rate: mean_abs,
            mean_lift: mean_cl * lift_k,
            mean_power: sum_power * inv,
            mean_positive_power: sum_positive * inv,
            mean_aerodynamic_power: sum_aero * inv,
            mean_inertial_power: sum_inertial * inv,
            mean_pitch_power: if cycle.pitch_power.is_some() {
                sum_pitch * inv
            } else {
                f64::NAN
            },
            peak_power: peak,
            peak_input_torque: peak * to_input_torque,
        })
    }
}
