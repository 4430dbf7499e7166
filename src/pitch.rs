//! How the wing pitches: the fruit fly's prescribed history (the paper), or
//! passively on a torsional hinge at the wing root (`uvlm2d::passive`).
//!
//! With a passive hinge the mechanism drives the sweep only: the wing
//! rotates at each reversal under its aerodynamic and inertial moments
//! against the hinge spring, and stops (a contact of stated stiffness and
//! restitution) hold the angle during translation. The drive still pays
//! for the pitch, through the pivot: the chord's centre of mass, behind
//! the pitch axis, couples the pitch into the sweep ([`crate::drive_power`]),
//! so a passive design is judged by the total power
//! (`wing_power::PowerAccounting::Total`), and flown for a target lift at
//! its own frequency with its stiffness in N·m/rad
//! ([`crate::evaluate::Evaluator::aero_for_lift`]).
//!
//! ```
//! use flapmech::pitch::PassiveHinge;
//! use flapmech::wing_power::WingModel;
//!
//! // A hinge at the leading edge with the membrane wing's inertia and
//! // stops at 40° from the stroke plane (α ∈ [40°, 140°]).
//! let hinge = PassiveHinge::membrane_wing(&WingModel::paper(), 0.02).with_stops(40.0);
//! assert!(hinge.validate().is_ok());
//! ```

use serde::{Deserialize, Serialize};
use uvlm2d::passive::{Hinge, PhysicalHinge, ReferenceScales, Stopper};

use crate::error::FlapError;

/// How the wing pitches.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PitchModel {
    /// The fruit fly's pitch history with the flip timing of
    /// `EvaluatorConfig::pitch`, tied to the sweep's reversals (the paper).
    #[default]
    Prescribed,
    /// A torsional hinge at the wing root; the 2-D UVLM integrates the
    /// pitch (`uvlm2d::solve_passive`). Only [`crate::evaluate::AeroModel::Uvlm`]
    /// supports it.
    Passive(PassiveHinge),
}

impl PitchModel {
    /// Whether this is the prescribed (paper) model.
    pub fn is_prescribed(&self) -> bool {
        matches!(self, Self::Prescribed)
    }
}

/// The passive hinge's stiffness as a design variable: the design vector's
/// last entry is log10 of the stiffness in N·m/rad, searched between
/// `min` and `max` (a logarithmic variable, because the stiffness that
/// matters spans decades while the search's mesh is absolute).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StiffnessVariable {
    /// Smallest stiffness, N·m/rad.
    pub min: f64,
    /// Largest stiffness, N·m/rad.
    pub max: f64,
}

impl StiffnessVariable {
    /// Bounds of the design entry, log10(N·m/rad).
    pub fn bounds(&self) -> (f64, f64) {
        (self.min.log10(), self.max.log10())
    }

    /// The design entry of a stiffness (clamped into the bounds).
    pub fn entry(&self, stiffness: f64) -> f64 {
        let (lo, hi) = self.bounds();
        stiffness.log10().clamp(lo, hi)
    }

    /// Checks the bounds.
    ///
    /// # Errors
    /// [`FlapError::Config`] unless 0 < min < max, both finite.
    pub fn validate(&self) -> Result<(), FlapError> {
        if self.min.is_finite() && self.max.is_finite() && self.min > 0.0 && self.min < self.max {
            Ok(())
        } else {
            Err(FlapError::Config(format!(
                "hinge stiffness bounds must satisfy 0 < min < max, got {} and {}",
                self.min, self.max
            )))
        }
    }
}

/// The passive hinge's stop angle as a design variable: the entry after the
/// geometry (and after the stiffness, when that is a design variable too)
/// is the angle from the stroke plane at which the stops hold the wing
/// during translation, in degrees, searched between `min_deg` and
/// `max_deg`. It sets the translational angle of attack, the quantity the
/// prescribed pitch fixes at the fruit fly's value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StopVariable {
    /// Smallest stop angle, degrees.
    pub min_deg: f64,
    /// Largest stop angle, degrees.
    pub max_deg: f64,
}

impl StopVariable {
    /// Bounds of the design entry, degrees.
    pub fn bounds(&self) -> (f64, f64) {
        (self.min_deg, self.max_deg)
    }

    /// The design entry of a stop angle (clamped into the bounds).
    pub fn entry(&self, deg: f64) -> f64 {
        deg.clamp(self.min_deg, self.max_deg)
    }

    /// Checks the bounds.
    ///
    /// # Errors
    /// [`FlapError::Config`] unless 0 < min < max < 90, both finite.
    pub fn validate(&self) -> Result<(), FlapError> {
        let ok = |v: f64| v.is_finite() && v > 0.0 && v < 90.0;
        if ok(self.min_deg) && ok(self.max_deg) && self.min_deg < self.max_deg {
            Ok(())
        } else {
            Err(FlapError::Config(format!(
                "stop angle bounds must satisfy 0° < min < max < 90°, got {} and {}",
                self.min_deg, self.max_deg
            )))
        }
    }
}

/// A passive pitch hinge in SI units, for the whole wing.
///
/// The 2-D section stands for the whole wing as in the blade-element
/// model: its moment coefficient is referred to ½ρU_ref²c̄²R (c̄ = S/R the
/// mean chord, R the wing length, U_ref the reference speed of the design
/// frequency), so the hinge's stiffness, damping, inertia and static
/// moment are those of the whole wing about its pitch axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassiveHinge {
    /// Torsional stiffness, N·m/rad.
    pub stiffness: f64,
    /// Torsional damping, N·m·s/rad.
    pub damping: f64,
    /// Moment of inertia of the wing about the pitch axis, kg·m².
    pub inertia: f64,
    /// Static moment m x_cg about the pitch axis, centre of mass aft of the
    /// axis positive, kg·m.
    pub static_moment: f64,
    /// Chordwise position of the pitch axis from the leading edge, in
    /// chords (0: the leading-edge spar of a membrane wing).
    pub pivot: f64,
    /// Angle from the stroke plane at which the stops hold the wing during
    /// translation, degrees: α ∈ [stop, 180° − stop] (`None`: no stops).
    pub stop_deg: Option<f64>,
    /// Contact stiffness of the stops, N·m/rad: a physical property of the
    /// stop (its bumper's compliance), not a penalty; with
    /// [`PassiveHinge::stop_restitution`] it sets the contact law
    /// (`uvlm2d::passive::Stopper::with_restitution`). Lift and mean power
    /// converge as it grows (the rigid stop); the peak torque does not, it
    /// grows with it (docs/validation.md, "Stop contact").
    pub stop_stiffness: f64,
    /// Coefficient of restitution of the stops' contact, (0, 1]: the share
    /// of its speed the wing keeps as it bounces off a stop.
    #[serde(default = "default_restitution")]
    pub stop_restitution: f64,
}

/// The stops' contact stiffness of [`PassiveHinge::membrane_wing`], N·m/rad:
/// stiff enough that the mean lift and power are within 1 % of the rigid
/// stop's (docs/validation.md, "Stop contact"), soft enough that an impact
/// lasts several of the UVLM's time steps at the paper's resolution.
pub const DEFAULT_STOP_STIFFNESS: f64 = 10.0;

/// The stops' coefficient of restitution of
/// [`PassiveHinge::membrane_wing`]: a stated assumption (no measurement of
/// a flapping wing's stop is available here); docs/validation.md gives the
/// results' sensitivity to it.
pub const DEFAULT_STOP_RESTITUTION: f64 = 0.5;

fn default_restitution() -> f64 {
    DEFAULT_STOP_RESTITUTION
}

impl PassiveHinge {
    /// A hinge of stiffness `stiffness` (N·m/rad) at the leading edge of a
    /// membrane wing whose mass (`WingModel::wing_mass`) is spread evenly
    /// over the chord: inertia m c̄²/3 and static moment m c̄/2 about the
    /// leading edge (an upper bound: the real wing's spar sits on the
    /// axis), no damping, no stops; when stops are added, their contact
    /// has [`DEFAULT_STOP_STIFFNESS`] and [`DEFAULT_STOP_RESTITUTION`].
    #[must_use]
    pub fn membrane_wing(wing: &wing_power::WingModel, stiffness: f64) -> Self {
        let m = wing.wing_mass();
        let c = wing.geometry().mean_chord();
        Self {
            stiffness,
            damping: 0.0,
            inertia: m * c * c / 3.0,
            static_moment: 0.5 * m * c,
            pivot: 0.0,
            stop_deg: None,
            stop_stiffness: DEFAULT_STOP_STIFFNESS,
            stop_restitution: DEFAULT_STOP_RESTITUTION,
        }
    }

    /// With stops at `deg` from the stroke plane (α ∈ [deg, 180° − deg]).
    #[must_use]
    pub fn with_stops(mut self, deg: f64) -> Self {
        self.stop_deg = Some(deg);
        self
    }

    /// With the stops' contact stiffness (N·m/rad) and coefficient of
    /// restitution.
    #[must_use]
    pub fn with_stop_contact(mut self, stiffness: f64, restitution: f64) -> Self {
        self.stop_stiffness = stiffness;
        self.stop_restitution = restitution;
        self
    }

    /// With torsional damping, N·m·s/rad.
    #[must_use]
    pub fn with_damping(mut self, damping: f64) -> Self {
        self.damping = damping;
        self
    }

    /// Checks the values.
    ///
    /// # Errors
    /// [`FlapError::Config`] for a non-positive stiffness or inertia, a
    /// negative damping, a non-finite value, a pivot off the chord, or stops
    /// outside (0°, 90°).
    pub fn validate(&self) -> Result<(), FlapError> {
        let bad = |what: &str, v: f64| {
            Err(FlapError::Config(format!(
                "passive hinge: {what} (got {v})"
            )))
        };
        if !(self.stiffness.is_finite() && self.stiffness > 0.0) {
            return bad("the stiffness must be > 0 N·m/rad", self.stiffness);
        }
        if !(self.inertia.is_finite() && self.inertia > 0.0) {
            return bad("the pitch inertia must be > 0 kg·m²", self.inertia);
        }
        if !(self.damping.is_finite() && self.damping >= 0.0) {
            return bad("the damping must be ≥ 0 N·m·s/rad", self.damping);
        }
        if !self.static_moment.is_finite() {
            return bad("the static moment must be finite", self.static_moment);
        }
        if !(self.pivot.is_finite() && (0.0..=1.0).contains(&self.pivot)) {
            return bad("the pivot must lie on the chord, 0 to 1", self.pivot);
        }
        if let Some(s) = self.stop_deg {
            if !(s.is_finite() && s > 0.0 && s < 90.0) {
                return bad("the stop angle must lie between 0° and 90°", s);
            }
            if !(self.stop_stiffness.is_finite() && self.stop_stiffness > 0.0) {
                return bad(
                    "the stop stiffness must be > 0 N·m/rad",
                    self.stop_stiffness,
                );
            }
            if uvlm2d::passive::Stopper::damping_ratio(self.stop_restitution).is_err() {
                return bad(
                    "the stop's coefficient of restitution must lie in (0.01, 1]",
                    self.stop_restitution,
                );
            }
        }
        Ok(())
    }

    /// The solver's non-dimensional hinge at reference speed `speed` (m/s)
    /// for a wing of mean chord `chord` and length `length` (m) in a fluid
    /// of density `density`: rest angle 90° (the chord across the stroke
    /// plane, the flip's midpoint).
    ///
    /// # Errors
    /// As [`PassiveHinge::validate`], and the solver's conversion errors.
    pub fn to_solver(
        &self,
        chord: f64,
        length: f64,
        density: f64,
        speed: f64,
    ) -> Result<Hinge, FlapError> {
        self.validate()?;
        let scales = ReferenceScales {
            chord,
            span: length,
            density,
            speed,
        };
        let mut h = scales.hinge(&PhysicalHinge {
            inertia: self.inertia,
            stiffness: self.stiffness,
            damping: self.damping,
            static_moment: self.static_moment,
            rest_angle: std::f64::consts::FRAC_PI_2,
        })?;
        if let Some(s) = self.stop_deg {
            let lo = s.to_radians();
            let k = self.stop_stiffness / scales.moment();
            // The fluid's added inertia strikes the stop with the chord.
            let inertia = h.inertia + uvlm2d::pitch_analysis::plate_added_inertia(self.pivot);
            let stop = Stopper::with_restitution(
                lo,
                std::f64::consts::PI - lo,
                k,
                self.stop_restitution,
                inertia,
            )?;
            h = h.with_stop(stop);
        }
        h.validate()?;
        Ok(h)
    }
}

/// The range of a passive hinge's natural frequency in vacuo, √(k/I)/2π,
/// in multiples of the flapping frequency, outside which a stiffness is
/// refused (docs/conventions.md, "Passive pitch in the facade").
///
/// The ratio r = f_n/f compares the spring's moment kΔα with the wing's own
/// inertial moment I(2πf)²Δα over a cycle; for the paper's membrane wing
/// on the D baseline I(2πf)² is 0.28 of the aerodynamic moment unit
/// ½ρU²c̄²R, so r² also measures the spring against the air, within a
/// factor of four. Above r = 100 the spring outweighs both by 10⁴: the wing is a rigid
/// plate held across the stroke (α = 90° within 0.1°, C̄_L below 0.004 for
/// the D baseline, and a solve that goes non-finite for larger values such
/// as 10³⁰ N·m/rad). Below r = 0.01 it holds 10⁻⁴ of them: the hinge is a
/// free pivot, and on soft stops the wing tumbles through them. The stiffness matters between
/// r ≈ 0.1 and r ≈ 10 (the D baseline's scan in the conventions); the range
/// leaves a decade either side, so that it refuses slips of units or
/// exponents, not designs.
pub const HINGE_FREQUENCY_RATIO: (f64, f64) = (1e-2, 1e2);

impl PassiveHinge {
    /// The hinge's natural frequency in vacuo √(k/I)/2π, Hz: the spring
    /// against the wing's own pitch inertia, without the air's added
    /// inertia (a property of the hinge alone, known before any solve).
    pub fn natural_frequency_hz(&self) -> f64 {
        (self.stiffness / self.inertia).sqrt() / std::f64::consts::TAU
    }

    /// The stiffnesses this hinge's inertia allows at flapping frequency
    /// `frequency` (Hz), N·m/rad: I (2π r f)² at the two ends r of
    /// [`HINGE_FREQUENCY_RATIO`].
    pub fn stiffness_range(&self, frequency: f64) -> (f64, f64) {
        let k = |r: f64| self.inertia * (std::f64::consts::TAU * r * frequency).powi(2);
        (k(HINGE_FREQUENCY_RATIO.0), k(HINGE_FREQUENCY_RATIO.1))
    }

    /// Checks that the stiffness lies in
    /// [`PassiveHinge::stiffness_range`] at flapping frequency `frequency`.
    ///
    /// # Errors
    /// [`FlapError::Config`] for a stiffness outside the range (saying
    /// what the range is and why), or a non-positive inertia or frequency.
    pub fn check_stiffness_range(&self, frequency: f64) -> Result<(), FlapError> {
        self.check_stiffness(self.stiffness, frequency)
    }

    /// Checks stiffness `k` (N·m/rad) on this hinge's inertia.
    fn check_stiffness(&self, k: f64, frequency: f64) -> Result<(), FlapError> {
        if !(self.inertia.is_finite() && self.inertia > 0.0) {
            return Err(FlapError::Config(format!(
                "passive hinge: the pitch inertia must be > 0 kg·m² (got {})",
                self.inertia
            )));
        }
        if !(frequency.is_finite() && frequency > 0.0) {
            return Err(FlapError::Config(format!(
                "passive hinge: the flapping frequency must be > 0 Hz (got {frequency})"
            )));
        }
        let (lo, hi) = self.stiffness_range(frequency);
        // Written so that NaN fails too.
        if k >= lo && k <= hi {
            return Ok(());
        }
        let (r_lo, r_hi) = HINGE_FREQUENCY_RATIO;
        let f_n = (k / self.inertia).sqrt() / std::f64::consts::TAU;
        Err(FlapError::Config(format!(
            "passive hinge: the stiffness {k:e} N·m/rad is outside the physical range \
             {lo:.2e} to {hi:.2e} N·m/rad of this wing at {frequency} Hz: its natural \
             frequency in vacuo √(k/I)/2π (I = {:.3e} kg·m²) would be {f_n:.3e} Hz, \
             {:.2e} times the flapping frequency, where {r_lo}–{r_hi} times makes a \
             hinge (below, a free pivot; above, a rigid wing held across the stroke \
             that makes no lift); see docs/conventions.md",
            self.inertia,
            f_n / frequency,
        )))
    }
}

impl StiffnessVariable {
    /// Checks that both bounds lie in `hinge`'s
    /// [`PassiveHinge::stiffness_range`] at flapping frequency `frequency`
    /// (the variable changes only the stiffness of `hinge`).
    ///
    /// # Errors
    /// As [`StiffnessVariable::validate`], and [`FlapError::Config`] for a
    /// bound outside the range.
    pub fn check_range(&self, hinge: &PassiveHinge, frequency: f64) -> Result<(), FlapError> {
        self.validate()?;
        for k in [self.min, self.max] {
            hinge.check_stiffness(k, frequency).map_err(|e| match e {
                FlapError::Config(m) => FlapError::Config(format!("hinge stiffness bounds: {m}")),
                other => other,
            })?;
        }
        Ok(())
    }
}
