//! A quasi-steady aerodynamic model: a second, far cheaper source of
//! `C_L(t̃)`, `C_H(t̃)` with the same inputs and outputs as the UVLM path.
//!
//! The representative chord (`c̄` at `r2`, the UVLM's chord) moves along the
//! stroke plane with `Ω̃(t̃)` and pitches with the chord angle `α(t̃)`. Its
//! force is the sum of three terms (Sane & Dickinson 2002 form), each referred
//! to `½ ρ U_ref² c̄`:
//!
//! - **translational**: `Ω̃² C_L,fit(a)` vertical and `−Ω̃|Ω̃| C_D,fit(a)`
//!   horizontal, from the steady fits of Dickinson, Lehmann & Sane 1999
//!   ([`translational_lift_coefficient`], [`translational_drag_coefficient`]),
//!   with `a` the angle of attack between the chord and the direction of motion;
//! - **rotational circulation**, normal to the chord:
//!   `C_F,rot = 2 C_rot |Ω̃| α̇`, `C_rot = π (3/4 − x̂0)` (Sane & Dickinson 2002;
//!   the quasi-steady limit of thin-airfoil theory), `x̂0` the pitch-axis
//!   position behind the leading edge in chords;
//! - **added mass**, normal to the chord:
//!   `C_F,am = (π/2) (Ω̃' sin α + Ω̃ α̇ cos α + (1/2 − x̂0) α̈)`, the normal
//!   force `−(ρπc²/4) dv_n/dt` of the accelerated fluid, `v_n` the normal
//!   velocity of the mid-chord.
//!
//! Outputs follow the UVLM convention (REFERENCE §4): `α` is the angle of the
//! leading-edge-pointing chord to the stroke plane, `0 ≤ α ≤ π`; a chord-normal
//! coefficient `C_F` contributes `C_L = C_F cos α` and `C_H = −C_F sin α`;
//! `C_H` is along the positive sweep direction. Under the mirrored stroke
//! (`Ω̃ → −Ω̃`, `α → π − α`, rates negated) `C_L` is unchanged and `C_H`
//! changes sign.
//!
//! Time is non-dimensional, `t̃ = t U_ref / c̄`, and `α̇ = dα/dt̃`, `α̈ = d²α/dt̃²`.

mod dickinson;

pub use dickinson::{
    DRAG_AMPLITUDE, DRAG_ANGLE_FACTOR, DRAG_OFFSET, DRAG_PHASE_DEG, LIFT_AMPLITUDE,
    LIFT_ANGLE_FACTOR, LIFT_OFFSET, LIFT_PHASE_DEG, translational_drag_coefficient,
    translational_lift_coefficient,
};

use core::f64::consts::{FRAC_PI_2, PI};

use serde::{Deserialize, Serialize};

use crate::cycle::{check_count, check_increasing, check_len, check_series};
use crate::derivative::derivative_at;
use crate::error::{Result, WingPowerError, finite_result, in_range};

/// Default pitch-axis position: the quarter chord behind the leading edge.
///
/// **Not given by the paper**; REFERENCE §4 rules the quarter chord as the
/// default (then `C_rot = π/2`).
pub const DEFAULT_PITCH_AXIS: f64 = 0.25;

/// Instantaneous kinematics of the representative chord (non-dimensional).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionKinematics {
    /// `Ω̃`, positive along the stroke direction `φ̂`.
    pub sweep_rate: f64,
    /// `Ω̃' = dΩ̃/dt̃`.
    pub sweep_accel: f64,
    /// Chord angle `α` to the stroke plane, rad, in `[0, π]`.
    pub pitch: f64,
    /// `α̇ = dα/dt̃`.
    pub pitch_rate: f64,
    /// `α̈ = d²α/dt̃²`.
    pub pitch_accel: f64,
}

/// The force coefficients of one instant, with their parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionForces {
    /// Total vertical coefficient `C_L`.
    pub lift_coeff: f64,
    /// Total horizontal coefficient `C_H` (along `φ̂`).
    pub horizontal_coeff: f64,
    /// Signed angle of attack of the translational term, rad, in `[−π/2, π/2]`
    /// (negative: trailing edge leading with the front edge down).
    pub angle_of_attack: f64,
    /// Translational part of `C_L`.
    pub translational_lift: f64,
    /// Translational part of `C_H`.
    pub translational_horizontal: f64,
    /// Rotational-circulation coefficient along the chord normal `(−sin α, cos α)`.
    pub rotational_normal: f64,
    /// Added-mass coefficient along the chord normal `(−sin α, cos α)`.
    pub added_mass_normal: f64,
}

/// Quasi-steady force model of a pitching and sweeping chord.
///
/// ```
/// use wing_power::quasi_steady::{QuasiSteadyModel, SectionKinematics, translational_lift_coefficient};
/// let qs = QuasiSteadyModel::default();
/// // Steady translation at 40°: the Dickinson fit, exactly.
/// let a = 40f64.to_radians();
/// let f = qs.section(&SectionKinematics { sweep_rate: 1.0, sweep_accel: 0.0, pitch: a, pitch_rate: 0.0, pitch_accel: 0.0 })?;
/// assert_eq!(f.lift_coeff, translational_lift_coefficient(a));
/// # Ok::<(), wing_power::WingPowerError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct QuasiSteadyModel {
    /// Pitch-axis position behind the leading edge, chords, in `[0, 1]`.
    pub pitch_axis: f64,
    /// Include the rotational-circulation term.
    pub rotational: bool,
    /// Include the added-mass term.
    pub added_mass: bool,
}

impl Default for QuasiSteadyModel {
    fn default() -> Self {
        Self {
            pitch_axis: DEFAULT_PITCH_AXIS,
            rotational: true,
            added_mass: true,
        }
    }
}

/// One history of pitch and sweep samples, borrowed from the caller.
///
/// Time `t̃` must increase strictly; it need not be uniform. `α̈` is taken from
/// the caller if given, else from a three-point difference of `α̇` (one-sided
/// at the ends, so no periodicity is assumed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchSweepSamples<'a> {
    time: &'a [f64],
    sweep_rate: &'a [f64],
    sweep_accel: &'a [f64],
    pitch: &'a [f64],
    pitch_rate: &'a [f64],
    pitch_accel: Option<&'a [f64]>,
}

impl<'a> PitchSweepSamples<'a> {
    /// Checks and wraps the samples.
    ///
    /// # Errors
    /// [`WingPowerError::TooFewSamples`] (fewer than 3),
    /// [`WingPowerError::LengthMismatch`], [`WingPowerError::NonFinite`],
    /// [`WingPowerError::NonIncreasingTime`], or [`WingPowerError::OutOfRange`]
    /// for a pitch angle outside `[0, π]`.
    pub fn new(
        time: &'a [f64],
        sweep_rate: &'a [f64],
        sweep_accel: &'a [f64],
        pitch: &'a [f64],
        pitch_rate: &'a [f64],
    ) -> Result<Self> {
        let n = time.len();
        check_count("time", n, 3)?;
        let series: [(&'static str, &[f64]); 5] = [
            ("time", time),
            ("sweep_rate", sweep_rate),
            ("sweep_accel", sweep_accel),
            ("pitch", pitch),
            ("pitch_rate", pitch_rate),
        ];
        for (name, values) in series {
            check_series(name, values, n)?;
        }
        check_increasing(time)?;
        for &a in pitch {
            in_range("pitch angle", a, 0.0, PI)?;
        }
        Ok(Self {
            time,
            sweep_rate,
            sweep_accel,
            pitch,
            pitch_rate,
            pitch_accel: None,
        })
    }

    /// Supplies `α̈` instead of differencing `α̇`.
    ///
    /// # Errors
    /// [`WingPowerError::LengthMismatch`] or [`WingPowerError::NonFinite`].
    pub fn with_pitch_accel(mut self, pitch_accel: &'a [f64]) -> Result<Self> {
        check_series("pitch_accel", pitch_accel, self.time.len())?;
        self.pitch_accel = Some(pitch_accel);
        Ok(self)
    }

    /// Number of samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Always `false` (at least 3 samples).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Kinematics at sample `i` (`i < len`).
    fn at(&self, i: usize) -> SectionKinematics {
        SectionKinematics {
            sweep_rate: self.sweep_rate[i],
            sweep_accel: self.sweep_accel[i],
            pitch: self.pitch[i],
            pitch_rate: self.pitch_rate[i],
            pitch_accel: match self.pitch_accel {
                Some(acc) => acc[i],
                None => derivative_at(self.time, self.pitch_rate, i),
            },
        }
    }
}

/// Coefficient histories from [`QuasiSteadyModel::coefficients`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct QuasiSteadyHistory {
    /// `C_L(t̃)`.
    pub lift_coeff: Vec<f64>,
    /// `C_H(t̃)`.
    pub horizontal_coeff: Vec<f64>,
}

/// Signed angle of attack of a chord at angle `pitch` moving with `sweep_rate`.
///
/// The angle from the direction of motion to the leading-edge-pointing chord is
/// `a = α` (forward stroke) or `π − α` (backward stroke). Beyond `π/2` the
/// trailing edge leads; a flat plate is then taken as fore-aft symmetric, at
/// angle `a − π` (front edge down).
#[must_use]
pub fn signed_angle_of_attack(pitch: f64, sweep_rate: f64) -> f64 {
    let a = if sweep_rate >= 0.0 { pitch } else { PI - pitch };
    if a <= FRAC_PI_2 { a } else { a - PI }
}

impl QuasiSteadyModel {
    /// Sets the pitch-axis position (chords behind the leading edge).
    #[must_use]
    pub fn with_pitch_axis(mut self, pitch_axis: f64) -> Self {
        self.pitch_axis = pitch_axis;
        self
    }

    /// Switches the rotational-circulation term on or off.
    #[must_use]
    pub fn with_rotational(mut self, on: bool) -> Self {
        self.rotational = on;
        self
    }

    /// Switches the added-mass term on or off.
    #[must_use]
    pub fn with_added_mass(mut self, on: bool) -> Self {
        self.added_mass = on;
        self
    }

    /// Checks `0 ≤ x̂0 ≤ 1`.
    ///
    /// # Errors
    /// [`WingPowerError::OutOfRange`].
    pub fn validate(&self) -> Result<()> {
        in_range("pitch axis", self.pitch_axis, 0.0, 1.0)?;
        Ok(())
    }

    /// Rotational coefficient `C_rot = π (3/4 − x̂0)`.
    #[must_use]
    pub fn rotational_coefficient(&self) -> f64 {
        PI * (0.75 - self.pitch_axis)
    }

    /// Forces at one instant.
    ///
    /// # Errors
    /// [`WingPowerError::OutOfRange`] for a bad pitch axis or a pitch angle
    /// outside `[0, π]`, [`WingPowerError::NonFinite`] for a non-finite input,
    /// [`WingPowerError::NonFiniteResult`] if extreme inputs overflow.
    pub fn section(&self, k: &SectionKinematics) -> Result<SectionForces> {
        self.validate()?;
        let values = [
            ("sweep_rate", k.sweep_rate),
            ("sweep_accel", k.sweep_accel),
            ("pitch", k.pitch),
            ("pitch_rate", k.pitch_rate),
            ("pitch_accel", k.pitch_accel),
        ];
        for (name, value) in values {
            if !value.is_finite() {
                return Err(WingPowerError::NonFinite {
                    name,
                    index: 0,
                    value,
                });
            }
        }
        in_range("pitch angle", k.pitch, 0.0, PI)?;
        let f = self.section_unchecked(k);
        finite_result("lift coefficient", f.lift_coeff)?;
        finite_result("horizontal coefficient", f.horizontal_coeff)?;
        Ok(f)
    }

    #[inline]
    fn section_unchecked(&self, k: &SectionKinematics) -> SectionForces {
        let u = k.sweep_rate;
        let aoa = signed_angle_of_attack(k.pitch, u);
        let magnitude = aoa.abs();
        let translational_lift = u * u * translational_lift_coefficient(magnitude) * aoa.signum();
        let translational_horizontal = -u * u.abs() * translational_drag_coefficient(magnitude);
        let (sin_a, cos_a) = k.pitch.sin_cos();
        let rotational_normal = if self.rotational {
            2.0 * self.rotational_coefficient() * u.abs() * k.pitch_rate
        } else {
            0.0
        };
        let added_mass_normal = if self.added_mass {
            FRAC_PI_2
                * (k.sweep_accel * sin_a
                    + u * k.pitch_rate * cos_a
                    + (0.5 - self.pitch_axis) * k.pitch_accel)
        } else {
            0.0
        };
        let normal = rotational_normal + added_mass_normal;
        SectionForces {
            lift_coeff: translational_lift + normal * cos_a,
            horizontal_coeff: translational_horizontal - normal * sin_a,
            angle_of_attack: aoa,
            translational_lift,
            translational_horizontal,
            rotational_normal,
            added_mass_normal,
        }
    }

    /// `C_L`, `C_H` for every sample, written into `lift_coeff` and
    /// `horizontal_coeff`. Allocation-free.
    ///
    /// # Errors
    /// [`WingPowerError::OutOfRange`] for a bad pitch axis,
    /// [`WingPowerError::LengthMismatch`] for output buffers of the wrong length,
    /// [`WingPowerError::NonFiniteResult`] if extreme inputs overflow.
    pub fn coefficients_into(
        &self,
        samples: &PitchSweepSamples<'_>,
        lift_coeff: &mut [f64],
        horizontal_coeff: &mut [f64],
    ) -> Result<()> {
        self.validate()?;
        let n = samples.len();
        for (name, len) in [
            ("lift_coeff", lift_coeff.len()),
            ("horizontal_coeff", horizontal_coeff.len()),
        ] {
            check_len(name, len, n)?;
        }
        for (i, (cl, ch)) in lift_coeff
            .iter_mut()
            .zip(horizontal_coeff.iter_mut())
            .enumerate()
        {
            let f = self.section_unchecked(&samples.at(i));
            *cl = finite_result("lift coefficient", f.lift_coeff)?;
            *ch = finite_result("horizontal coefficient", f.horizontal_coeff)?;
        }
        Ok(())
    }

    /// `C_L`, `C_H` for every sample, in new vectors.
    ///
    /// # Errors
    /// As [`QuasiSteadyModel::coefficients_into`].
    pub fn coefficients(&self, samples: &PitchSweepSamples<'_>) -> Result<QuasiSteadyHistory> {
        let n = samples.len();
        let mut history = QuasiSteadyHistory {
            lift_coeff: vec![0.0; n],
            horizontal_coeff: vec![0.0; n],
        };
        self.coefficients_into(
            samples,
            &mut history.lift_coeff,
            &mut history.horizontal_coeff,
        )?;
        Ok(history)
    }
}
