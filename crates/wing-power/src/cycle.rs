//! One cycle of non-dimensional samples from an aerodynamic model, and the
//! flapping amplitude and frequency that give them dimensions.

use serde::{Deserialize, Serialize};

use crate::error::{Result, WingPowerError, in_range, positive};

/// Fewest samples accepted for one cycle.
pub const MIN_CYCLE_SAMPLES: usize = 3;

/// Relative tolerance on the uniformity of the time step: every step must be
/// within this fraction of the mean step. Loose enough for `t̃_k = k δt̃`
/// built by repeated addition, tight enough to catch a missing sample.
pub const UNIFORM_STEP_TOLERANCE: f64 = 1e-6;

/// Peak-to-peak amplitude and frequency of the flapping stroke.
///
/// Plain data; checked when used ([`Flapping::validate`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Flapping {
    /// Peak-to-peak stroke amplitude `φ0`, rad (the paper's 120° to 137°).
    pub amplitude: f64,
    /// Flapping frequency `f`, Hz (one crank turn per cycle).
    pub frequency: f64,
}

impl Flapping {
    /// Amplitude `φ0` in radians (peak-to-peak) and frequency `f` in Hz.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn new(amplitude: f64, frequency: f64) -> Result<Self> {
        let flapping = Self {
            amplitude,
            frequency,
        };
        flapping.validate()?;
        Ok(flapping)
    }

    /// Amplitude in degrees (peak-to-peak) and frequency in Hz.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn from_degrees(amplitude_deg: f64, frequency: f64) -> Result<Self> {
        Self::new(amplitude_deg.to_radians(), frequency)
    }

    /// The same amplitude at another frequency.
    ///
    /// # Errors
    /// See [`Flapping::validate`].
    pub fn at_frequency(self, frequency: f64) -> Result<Self> {
        Self::new(self.amplitude, frequency)
    }

    /// Checks `0 < φ0 ≤ 2π` and a positive finite frequency.
    ///
    /// # Errors
    /// [`WingPowerError::NotPositive`] or [`WingPowerError::OutOfRange`].
    pub fn validate(&self) -> Result<()> {
        positive("stroke amplitude", self.amplitude)?;
        in_range(
            "stroke amplitude",
            self.amplitude,
            0.0,
            core::f64::consts::TAU,
        )?;
        positive("flapping frequency", self.frequency)?;
        Ok(())
    }
}

/// One flapping cycle of non-dimensional samples, borrowed from the caller.
///
/// - `time`: `t̃ = t / T_ref`, strictly increasing and **uniformly spaced**
///   (the UVLM's steps are; a quasi-steady history on the same grid is too).
///   The samples cover exactly one period `T̃ = 2 φ0 r̂2 r_a`, either
///   *half-open* (`n` samples, `n δt̃ = T̃`, the next cycle's first sample left
///   out) or *closed* (`n` samples, `(n-1) δt̃ = T̃`, the last repeating the
///   first). Which one is decided against `T̃` when the cycle is evaluated;
///   for a closed cycle the repeated end sample is left out of the means.
/// - `sweep_rate`: `Ω̃ = Ω / Ω_ref`, `Ω_ref = 2 φ0 f`.
/// - `sweep_accel`: `Ω̃' = dΩ̃/dt̃` (see [`crate::periodic_derivative`] if you
///   only have `Ω̃`).
/// - `lift_coeff`, `horizontal_coeff`: `C_L` and `C_H` of the representative
///   chord, referred to `½ ρ U_ref² c̄`; `C_H` is along the positive sweep
///   direction (so it is negative while the wing moves forward).
///
/// The constructor checks lengths, finiteness and the time grid; it does not
/// copy the data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleSamples<'a> {
    pub(crate) time: &'a [f64],
    pub(crate) sweep_rate: &'a [f64],
    pub(crate) sweep_accel: &'a [f64],
    pub(crate) lift_coeff: &'a [f64],
    pub(crate) horizontal_coeff: &'a [f64],
    pub(crate) pitch_power: Option<&'a [f64]>,
    pub(crate) step: f64,
}

impl<'a> CycleSamples<'a> {
    /// Checks and wraps one cycle of samples.
    ///
    /// # Errors
    /// [`WingPowerError::TooFewSamples`] (fewer than [`MIN_CYCLE_SAMPLES`]),
    /// [`WingPowerError::LengthMismatch`], [`WingPowerError::NonFinite`],
    /// [`WingPowerError::NonIncreasingTime`] or [`WingPowerError::NonUniformTime`].
    pub fn new(
        time: &'a [f64],
        sweep_rate: &'a [f64],
        sweep_accel: &'a [f64],
        lift_coeff: &'a [f64],
        horizontal_coeff: &'a [f64],
    ) -> Result<Self> {
        let n = time.len();
        check_count("time", n, MIN_CYCLE_SAMPLES)?;
        let series: [(&'static str, &[f64]); 5] = [
            ("time", time),
            ("sweep_rate", sweep_rate),
            ("sweep_accel", sweep_accel),
            ("lift_coeff", lift_coeff),
            ("horizontal_coeff", horizontal_coeff),
        ];
        for (name, values) in series {
            check_series(name, values, n)?;
        }
        let step = uniform_step(time)?;
        Ok(Self {
            time,
            sweep_rate,
            sweep_accel,
            lift_coeff,
            horizontal_coeff,
            pitch_power: None,
            step,
        })
    }

    /// Adds the pitch's power `p̃ = P_pitch / (½ ρ U_ref³ S)` at each sample
    /// (S = R c̄ the wing area; [`crate::WingModel::section_power_unit`]):
    /// the power the drive delivers to pitch the wing, computed by the
    /// aerodynamic model's caller from the pitch dynamics of the
    /// representative chord. Counted in `P_mech` only with
    /// [`crate::PowerAccounting::Total`], reported in either accounting.
    ///
    /// # Errors
    /// [`WingPowerError::LengthMismatch`] or [`WingPowerError::NonFinite`].
    pub fn with_pitch_power(mut self, pitch_power: &'a [f64]) -> Result<Self> {
        check_series("pitch_power", pitch_power, self.time.len())?;
        self.pitch_power = Some(pitch_power);
        Ok(self)
    }

    /// The pitch's power series, when given.
    #[must_use]
    pub fn pitch_power(&self) -> Option<&'a [f64]> {
        self.pitch_power
    }

    /// Number of samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Always `false`: a cycle has at least [`MIN_CYCLE_SAMPLES`] samples.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The uniform time step `δt̃`.
    #[must_use]
    pub fn step(&self) -> f64 {
        self.step
    }

    /// Non-dimensional times `t̃`.
    #[must_use]
    pub fn time(&self) -> &'a [f64] {
        self.time
    }

    /// Sweep rates `Ω̃`.
    #[must_use]
    pub fn sweep_rate(&self) -> &'a [f64] {
        self.sweep_rate
    }

    /// Sweep accelerations `Ω̃'`.
    #[must_use]
    pub fn sweep_accel(&self) -> &'a [f64] {
        self.sweep_accel
    }

    /// Lift coefficients `C_L`.
    #[must_use]
    pub fn lift_coeff(&self) -> &'a [f64] {
        self.lift_coeff
    }

    /// Horizontal force coefficients `C_H`.
    #[must_use]
    pub fn horizontal_coeff(&self) -> &'a [f64] {
        self.horizontal_coeff
    }
}

/// At least `needed` samples in the series `name`.
pub(crate) fn check_count(name: &'static str, found: usize, needed: usize) -> Result<()> {
    if found < needed {
        return Err(WingPowerError::TooFewSamples {
            name,
            needed,
            found,
        });
    }
    Ok(())
}

/// A buffer or series `name` of length `found` where `expected` are needed.
pub(crate) fn check_len(name: &'static str, found: usize, expected: usize) -> Result<()> {
    if found != expected {
        return Err(WingPowerError::LengthMismatch {
            name,
            expected,
            found,
        });
    }
    Ok(())
}

/// Length and finiteness of one series.
pub(crate) fn check_series(name: &'static str, values: &[f64], expected: usize) -> Result<()> {
    check_len(name, values.len(), expected)?;
    if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(WingPowerError::NonFinite { name, index, value });
    }
    Ok(())
}

/// Strictly increasing check; returns nothing.
pub(crate) fn check_increasing(time: &[f64]) -> Result<()> {
    match time.windows(2).position(|w| w[1] <= w[0]) {
        Some(i) => Err(WingPowerError::NonIncreasingTime { index: i + 1 }),
        None => Ok(()),
    }
}

/// The mean step of a strictly increasing, uniformly spaced grid.
fn uniform_step(time: &[f64]) -> Result<f64> {
    check_increasing(time)?;
    let n = time.len();
    let step = (time[n - 1] - time[0]) / (n - 1) as f64;
    if !(step.is_finite() && step > 0.0) {
        return Err(WingPowerError::NotPositive {
            name: "time step",
            value: step,
        });
    }
    let slack = UNIFORM_STEP_TOLERANCE * step;
    if let Some(index) = time
        .windows(2)
        .position(|w| ((w[1] - w[0]) - step).abs() > slack)
    {
        return Err(WingPowerError::NonUniformTime {
            index,
            step: time[index + 1] - time[index],
            expected: step,
        });
    }
    Ok(step)
}
