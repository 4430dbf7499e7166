//! Passive pitch about the pivot (and an optional plunge spring), coupled
//! with the UVLM.
//!
//! The pitch axis still follows the kinematics (sweep, stroke deviation,
//! free stream); their chord angle α and pitch rate are ignored. Instead α is
//! a state governed by the hinge equation (non-dimensional, see below)
//!
//!   Ĩ α̈ + c̃ α̇ + k̃ (α − α_rest) = C_M,aero + C_M,inertial + C_M,stop,
//!
//! * C_M,aero: the moment about the pivot of the solver's own load, i.e. the
//!   pressure moment ([`crate::History::c_m`]) plus that of the Polhamus
//!   (LEV) force when it is rotated normal to the chord, applied at the
//!   leading-edge panel vortex where the suction is evaluated (the attached,
//!   chordwise suction passes through the pivot); with
//!   [`crate::LeadingEdge::Shedding`] the shed vortices act through the
//!   pressure;
//! * C_M,inertial = S̃ (a_z cos α − a_x sin α): the chord's static moment
//!   S̃ = m x_cg (centre of mass x_cg behind the pivot, towards the trailing
//!   edge) under the pivot's acceleration (a_x, a_z) = (Ω̃', dw/dt̃ + z̈);
//! * C_M,stop: an optional [`Stopper`], a spring-dashpot contact beyond
//!   the angle limits ([`Stopper::with_restitution`] sets it from a
//!   physical stiffness and coefficient of restitution).
//!
//! With a [`Plunge`] spring the pivot gains a vertical degree of freedom z
//! on top of the kinematics (the typical section of aeroelasticity):
//!
//!   m̃ (z̈ + dw/dt̃) − S̃ (α̈ cos α − α̇² sin α) + c̃_h ż + k̃_h z = C_L.
//!
//! **Normalisation** (the solver's: chord c = 1, U_ref = 1, t̃ = t U_ref/c,
//! loads per unit span referred to ½ρU_ref²c and moments to ½ρU_ref²c²):
//! for a strip of span b, Ĩ = I/(½ρc⁴b), k̃ = k/(½ρU_ref²c²b),
//! c̃ = c_θ/(½ρU_ref c³b), S̃ = S/(½ρc³b), m̃ = m/(½ρc²b),
//! k̃_h = k_h/(½ρU_ref²b), c̃_h = c_h/(½ρU_ref c b); [`ReferenceScales`] does
//! the conversion from SI. With the typical-section parameters (semichord
//! b_s = c/2, μ = m/(πρb_s²), r_α, x_α, ω_h, ω_α): m̃ = πμ/2,
//! S̃ = πμx_α/4, Ĩ = πμr_α²/8, k̃ = Ĩ(ω_α c/U)², k̃_h = m̃(ω_h c/U)².
//!
//! **Time integration**: the trapezoidal rule (for a linear structure,
//! Newmark's average-acceleration rule: implicit, unconditionally stable,
//! no numerical damping) written as an impulse balance over each step,
//! M(α_mid)(v_k − v_{k−1})/δt̃ = ½(F_{k−1} + F_k) + F^u_k, v = (α̇, ż),
//! α_k = α_{k−1} + ½δt̃(α̇_{k−1} + α̇_k). F holds the structural loads and the
//! aerodynamic load without its dΓ/dt part, at both ends of the step; F^u is
//! the UVLM's dΓ/dt (added-mass) load, a backward difference, i.e. already
//! the mean over the step (its impulse is the impulse theorem's), so it is
//! taken once. Averaging it too would pair the added inertia with the
//! accelerations of two steps and leave an undamped sawtooth mode for light
//! wings. [`Coupling::Strong`] solves the step's balance, with the UVLM step
//! inside it, to a tolerance by a quasi-Newton iteration on the
//! end-of-step rates: its Jacobian is taken by finite differences of the
//! coupled residual, corrected by Broyden's secant update at every
//! iteration, carried from step to step and differenced afresh only when an
//! iteration contracts by less than 4×. The added-mass moment, which
//! destabilises a staggered scheme for light wings, is thus treated
//! implicitly (about three UVLM evaluations per step in hover). The leading-edge-suction regime (attached or
//! separated at α_c, and the side of the rotated suction) switches the
//! moment discontinuously; it is decided at each step's predictor state and
//! held through the step's iteration.
//! [`Coupling::Staggered`] advances the structure with the previous step's
//! aerodynamic loads and evaluates the UVLM once (for comparison: it is
//! unstable below an inertia of the order of the added inertia).
//!
//! ```
//! use uvlm2d::passive::{solve_passive, Hinge, PassiveConfig};
//! use uvlm2d::{ConstantPitch, Hover, SinusoidalSweep, SolverConfig};
//! use std::f64::consts::FRAC_PI_2;
//!
//! // The chord hangs from its leading edge, vertical at rest; the sweep
//! // pitches it passively (the kinematics' own pitch is ignored).
//! let kin = Hover::new(SinusoidalSweep::new(6.0), ConstantPitch(FRAC_PI_2));
//! let cfg = SolverConfig::default().with_panels(8).with_cycles(1.0).with_pivot(0.0);
//! let hinge = Hinge::new(0.5, 2.5).with_damping(0.2).with_rest_angle(FRAC_PI_2);
//! let sol = solve_passive(&kin, &cfg, &PassiveConfig::new(hinge))?;
//! let alpha = &sol.solution.history.alpha;
//! assert!(alpha.iter().any(|a| *a < 1.2)); // pitched well away from 90°
//! assert_eq!(sol.pitch.c_m_aero.len(), alpha.len());
//! # Ok::<(), uvlm2d::UvlmError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::config::SolverConfig;
use crate::error::UvlmError;
use crate::kinematics::{KinematicState, Kinematics};
use crate::output::Solution;
use crate::solver::{StepLoads, Stepper};

fn bad(name: &'static str, value: f64, reason: &'static str) -> UvlmError {
    UvlmError::InvalidParameter {
        name,
        value,
        reason,
    }
}

fn finite_ge0(name: &'static str, v: f64) -> Result<(), UvlmError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(bad(name, v, "must be finite and >= 0"))
    }
}

fn finite_gt0(name: &'static str, v: f64) -> Result<(), UvlmError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(name, v, "must be finite and > 0"))
    }
}

fn finite(name: &'static str, v: f64) -> Result<(), UvlmError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(bad(name, v, "must be finite"))
    }
}

/// Angle limits of the hinge with a contact law (non-dimensional, like
/// [`Hinge`]). Beyond a limit the stop exerts
/// C_M,stop = −k̃_s (α − α_lim) − c̃_s α̇, clipped so that it never pulls the
/// chord back into the stop (no adhesion while it leaves); inside the limits
/// it exerts nothing. It is conservative for c̃_s = 0; c̃_s sets the energy
/// lost per impact, as [`Stopper::with_restitution`]'s coefficient of
/// restitution does whatever the stiffness.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stopper {
    /// Lower angle limit (radians).
    pub min: f64,
    /// Upper angle limit (radians).
    pub max: f64,
    /// Penalty stiffness k̃_s (> 0).
    pub stiffness: f64,
    /// Contact damping c̃_s (>= 0), active only beyond a limit.
    pub damping: f64,
}

impl Stopper {
    /// Limits `min < max` (radians) with contact stiffness `stiffness`, no
    /// contact damping.
    #[must_use]
    pub fn new(min: f64, max: f64, stiffness: f64) -> Self {
        Self {
            min,
            max,
            stiffness,
            damping: 0.0,
        }
    }
    /// Sets the contact damping c̃_s.
    #[must_use]
    pub fn with_damping(mut self, damping: f64) -> Self {
        self.damping = damping;
        self
    }
    /// Limits `min < max` (radians) with a contact of stiffness
    /// `stiffness` and coefficient of restitution `restitution` ∈ (0, 1]
    /// for a chord of moment of inertia `inertia` about the pivot (include
    /// the fluid's added inertia: it moves with the chord into the stop).
    ///
    /// The contact is this stop's own law, a linear spring and dashpot
    /// that lets go when its moment reaches zero; its damping is
    /// c̃_s = 2ζ√(k̃_s Ĩ) with the ratio ζ of [`Stopper::damping_ratio`],
    /// so that a chord striking the stop in vacuo leaves it with
    /// `restitution` times its speed, whatever the stiffness. The stiffness
    /// then only sets how long an impact lasts (π√(Ĩ/k̃_s) for light
    /// damping): the rigid stop is its large-stiffness limit.
    ///
    /// # Errors
    /// [`UvlmError::InvalidParameter`] for a restitution outside (0, 1], a
    /// non-positive stiffness or inertia.
    pub fn with_restitution(
        min: f64,
        max: f64,
        stiffness: f64,
        restitution: f64,
        inertia: f64,
    ) -> Result<Self, UvlmError> {
        finite_gt0("stop.stiffness", stiffness)?;
        finite_gt0("stop inertia", inertia)?;
        let zeta = Self::damping_ratio(restitution)?;
        Ok(Self::new(min, max, stiffness).with_damping(2.0 * zeta * (stiffness * inertia).sqrt()))
    }
    /// The damping ratio ζ = c̃_s/(2√(k̃_s Ĩ)) of the contact whose
    /// coefficient of restitution is `restitution` ∈ (0, 1] (the inverse
    /// of [`Stopper::restitution`], by bisection to 1e-12).
    ///
    /// # Errors
    /// [`UvlmError::InvalidParameter`] outside (0, 1], or below the
    /// restitution of ζ = 50 (about 0.01: a stop more plastic than that
    /// needs another contact law).
    pub fn damping_ratio(restitution: f64) -> Result<f64, UvlmError> {
        const ZETA_MAX: f64 = 50.0;
        let e = restitution;
        if !(e.is_finite() && e > 0.0 && e <= 1.0) || e < Self::restitution(ZETA_MAX) {
            return Err(bad(
                "stop.restitution",
                e,
                "must lie in (0, 1] and above the restitution of damping ratio 50 (~0.01)",
            ));
        }
        // The restitution falls monotonically with ζ.
        let (mut lo, mut hi) = (0.0, ZETA_MAX);
        while hi - lo > 1e-12 {
            let mid = 0.5 * (lo + hi);
            if Self::restitution(mid) > e {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }
    /// The coefficient of restitution of this stop's contact law at
    /// damping ratio `zeta` ≥ 0: the speed ratio with which a chord leaves
    /// the stop, in vacuo, when the contact lets go (its moment
    /// k̃_s δ + c̃_s δ̇ back to zero, before the penetration δ does).
    ///
    /// In the contact's own time √(Ĩ/k̃_s), δ'' + 2ζδ' + δ = 0 from δ = 0,
    /// δ' = 1, solved in closed form (tested against a direct integration):
    /// below ζ = 1 the contact lets go at ω_d t = θ = atan2(2ζω_d, 2ζ² − 1),
    /// ω_d = √(1 − ζ²), with e = −e^{−ζθ/ω_d}(cos θ − ζ sin θ/ω_d); above
    /// it, with the roots r₁,₂ = −ζ ± s, s = √(ζ² − 1), at
    /// t = ln((1 + 2ζr₂)/(1 + 2ζr₁))/(2s).
    #[must_use]
    pub fn restitution(zeta: f64) -> f64 {
        if zeta.is_nan() || zeta <= 0.0 {
            return 1.0;
        }
        let z = zeta;
        if (z - 1.0).abs() < 1e-6 {
            // Critical damping, δ = t e^{−t}: the moment (2 − t)e^{−t}
            // vanishes at t = 2, δ' = −e^{−2} (both forms' limit; within
            // 1e-6 of ζ = 1 it is within 2e-7 of them).
            (-2.0_f64).exp()
        } else if z < 1.0 {
            let wd = (1.0 - z * z).sqrt();
            let theta = (2.0 * z * wd).atan2(2.0 * z * z - 1.0);
            -(-z * theta / wd).exp() * (theta.cos() - z * theta.sin() / wd)
        } else {
            let sq = (z * z - 1.0).sqrt();
            let (r1, r2) = (-z + sq, -z - sq);
            let t = ((1.0 + 2.0 * z * r2) / (1.0 + 2.0 * z * r1)).ln() / (2.0 * sq);
            -(r1 * (r1 * t).exp() - r2 * (r2 * t).exp()) / (2.0 * sq)
        }
    }
    /// The stop's moment at angle `alpha` and rate `rate`.
    #[must_use]
    pub fn moment(&self, alpha: f64, rate: f64) -> f64 {
        self.moment_on(self.side(alpha), alpha, rate)
    }
    /// Which limit `alpha` lies beyond.
    fn side(&self, alpha: f64) -> Side {
        if alpha > self.max {
            Side::Upper
        } else if alpha < self.min {
            Side::Lower
        } else {
            Side::Free
        }
    }
    /// The moment with the contact `side` given: continuous in the state
    /// (the contact's on/off switch, where a dashpot's moment jumps, is
    /// the caller's decision).
    fn moment_on(&self, side: Side, alpha: f64, rate: f64) -> f64 {
        match side {
            Side::Upper => (-self.stiffness * (alpha - self.max) - self.damping * rate).min(0.0),
            Side::Lower => (-self.stiffness * (alpha - self.min) - self.damping * rate).max(0.0),
            Side::Free => 0.0,
        }
    }
    fn validate(&self) -> Result<(), UvlmError> {
        if !(self.min.is_finite() && self.max.is_finite() && self.min < self.max) {
            return Err(UvlmError::InvalidStopper {
                min: self.min,
                max: self.max,
            });
        }
        finite_gt0("stop.stiffness", self.stiffness)?;
        finite_ge0("stop.damping", self.damping)
    }
}

/// Which angle limit of a [`Stopper`] the chord is beyond.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Free,
    Lower,
    Upper,
}

/// The pitch hinge, non-dimensional (see the module docs for the scales and
/// [`ReferenceScales::hinge`] for the conversion from SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Hinge {
    /// Moment of inertia about the pivot Ĩ = I/(½ρc⁴b) (> 0).
    pub inertia: f64,
    /// Torsional stiffness k̃ = k/(½ρU²c²b) (>= 0).
    pub stiffness: f64,
    /// Torsional damping c̃ = c_θ/(½ρUc³b) (>= 0).
    pub damping: f64,
    /// Angle at which the spring is relaxed (radians, the crate's α).
    pub rest_angle: f64,
    /// Static moment S̃ = m x_cg/(½ρc³b), centre of mass behind the pivot
    /// (towards the trailing edge) positive.
    pub static_moment: f64,
    /// Optional angle limits.
    pub stop: Option<Stopper>,
}

impl Hinge {
    /// A hinge of inertia `inertia` and stiffness `stiffness`, undamped,
    /// relaxed at α = 0, centre of mass on the pivot, no stop.
    #[must_use]
    pub fn new(inertia: f64, stiffness: f64) -> Self {
        Self {
            inertia,
            stiffness,
            damping: 0.0,
            rest_angle: 0.0,
            static_moment: 0.0,
            stop: None,
        }
    }
    /// Sets the damping c̃.
    #[must_use]
    pub fn with_damping(mut self, damping: f64) -> Self {
        self.damping = damping;
        self
    }
    /// Sets the rest angle (radians).
    #[must_use]
    pub fn with_rest_angle(mut self, alpha: f64) -> Self {
        self.rest_angle = alpha;
        self
    }
    /// Sets the static moment S̃ (centre of mass aft of the pivot positive).
    #[must_use]
    pub fn with_static_moment(mut self, s: f64) -> Self {
        self.static_moment = s;
        self
    }
    /// Adds angle limits.
    #[must_use]
    pub fn with_stop(mut self, stop: Stopper) -> Self {
        self.stop = Some(stop);
        self
    }
    /// Checks every field.
    pub fn validate(&self) -> Result<(), UvlmError> {
        finite_gt0("hinge.inertia", self.inertia)?;
        finite_ge0("hinge.stiffness", self.stiffness)?;
        finite_ge0("hinge.damping", self.damping)?;
        finite("hinge.rest_angle", self.rest_angle)?;
        finite("hinge.static_moment", self.static_moment)?;
        if let Some(stop) = &self.stop {
            stop.validate()?;
        }
        Ok(())
    }
    /// Moment of the stop (0 without one), with the contact `held` for the
    /// step or (`None`) decided by `alpha`.
    fn stop_moment(&self, alpha: f64, rate: f64, held: Option<Side>) -> f64 {
        self.stop.map_or(0.0, |s| {
            s.moment_on(held.unwrap_or_else(|| s.side(alpha)), alpha, rate)
        })
    }
    /// The contact to hold through a step whose predicted end angle is
    /// `alpha`: a damped stop's moment jumps by c̃_s α̇ as the chord meets
    /// it, and a discontinuous residual need not have a root, so the
    /// contact is decided at the predictor (as the leading-edge-suction
    /// regime is) and switches between steps. An undamped stop's moment is
    /// continuous; it is decided by each iterate, as before.
    fn held_contact(&self, alpha: f64) -> Option<Side> {
        self.stop.filter(|s| s.damping > 0.0).map(|s| s.side(alpha))
    }
}

/// A vertical spring on the pivot (the plunge degree of freedom of the
/// typical section), non-dimensional: m̃ = m/(½ρc²b), k̃_h = k_h/(½ρU²b),
/// c̃_h = c_h/(½ρUcb).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Plunge {
    /// Mass of the section m̃ (> 0; with the hinge's Ĩ and S̃, m̃Ĩ > S̃²).
    pub mass: f64,
    /// Spring stiffness k̃_h (>= 0).
    pub stiffness: f64,
    /// Damping c̃_h (>= 0).
    pub damping: f64,
}

impl Plunge {
    /// An undamped plunge spring.
    #[must_use]
    pub fn new(mass: f64, stiffness: f64) -> Self {
        Self {
            mass,
            stiffness,
            damping: 0.0,
        }
    }
    /// Sets the damping c̃_h.
    #[must_use]
    pub fn with_damping(mut self, damping: f64) -> Self {
        self.damping = damping;
        self
    }
}

/// How the structure and the UVLM are coupled within a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Coupling {
    /// Strong coupling: per step, iterate the UVLM evaluation and the
    /// structural update until the correction of every structural rate (α̇,
    /// ż) is below `tolerance` (in U_ref/c and U_ref).
    Strong {
        /// Convergence tolerance on the rate corrections (> 0).
        tolerance: f64,
        /// Iterations allowed per step (>= 1).
        max_iterations: usize,
    },
    /// Staggered (loose) coupling: the structure is advanced with the
    /// previous step's aerodynamic loads, then the UVLM is evaluated once.
    /// Cheap, but unstable for light wings (added-mass instability); kept to
    /// show that limit.
    Staggered,
}

impl Default for Coupling {
    fn default() -> Self {
        Self::Strong {
            tolerance: 1e-10,
            max_iterations: 50,
        }
    }
}

/// Passive degrees of freedom and their initial state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassiveConfig {
    /// The pitch hinge.
    pub hinge: Hinge,
    /// Optional plunge spring.
    pub plunge: Option<Plunge>,
    /// Coupling scheme.
    pub coupling: Coupling,
    /// α at t̃ = 0 (default: the hinge's rest angle).
    pub initial_alpha: f64,
    /// α̇ at t̃ = 0.
    pub initial_rate: f64,
    /// Plunge displacement z at t̃ = 0 (chords, up).
    pub initial_plunge: f64,
    /// ż at t̃ = 0.
    pub initial_plunge_rate: f64,
}

impl PassiveConfig {
    /// The hinge alone, at rest at its rest angle, strongly coupled.
    #[must_use]
    pub fn new(hinge: Hinge) -> Self {
        Self {
            hinge,
            plunge: None,
            coupling: Coupling::default(),
            initial_alpha: hinge.rest_angle,
            initial_rate: 0.0,
            initial_plunge: 0.0,
            initial_plunge_rate: 0.0,
        }
    }
    /// Adds the plunge spring.
    #[must_use]
    pub fn with_plunge(mut self, plunge: Plunge) -> Self {
        self.plunge = Some(plunge);
        self
    }
    /// Sets the coupling scheme.
    #[must_use]
    pub fn with_coupling(mut self, coupling: Coupling) -> Self {
        self.coupling = coupling;
        self
    }
    /// Sets α and α̇ at t̃ = 0.
    #[must_use]
    pub fn with_initial_pitch(mut self, alpha: f64, rate: f64) -> Self {
        self.initial_alpha = alpha;
        self.initial_rate = rate;
        self
    }
    /// Sets z and ż at t̃ = 0 (needs a plunge spring to matter).
    #[must_use]
    pub fn with_initial_plunge(mut self, z: f64, rate: f64) -> Self {
        self.initial_plunge = z;
        self.initial_plunge_rate = rate;
        self
    }
    /// Checks every field.
    pub fn validate(&self) -> Result<(), UvlmError> {
        self.hinge.validate()?;
        if let Some(p) = &self.plunge {
            finite_gt0("plunge.mass", p.mass)?;
            finite_ge0("plunge.stiffness", p.stiffness)?;
            finite_ge0("plunge.damping", p.damping)?;
            let s = self.hinge.static_moment;
            if p.mass * self.hinge.inertia <= s * s {
                return Err(UvlmError::IndefiniteMassMatrix {
                    mass: p.mass,
                    inertia: self.hinge.inertia,
                    static_moment: s,
                });
            }
        }
        match self.coupling {
            Coupling::Strong {
                tolerance,
                max_iterations,
            } => {
                finite_gt0("coupling.tolerance", tolerance)?;
                if max_iterations == 0 {
                    return Err(bad("coupling.max_iterations", 0.0, "must be >= 1"));
                }
            }
            Coupling::Staggered => {}
        }
        finite("initial_alpha", self.initial_alpha)?;
        finite("initial_rate", self.initial_rate)?;
        finite("initial_plunge", self.initial_plunge)?;
        finite("initial_plunge_rate", self.initial_plunge_rate)
    }
}

/// SI reference scales of a blade strip, for converting physical hinge and
/// plunge parameters to the solver's non-dimensional ones (module docs).
///
/// ```
/// use uvlm2d::passive::{PhysicalHinge, ReferenceScales};
/// // A 1 cm chord, 1 cm strip in air at 5 m/s.
/// let scales = ReferenceScales { chord: 0.01, span: 0.01, density: 1.225, speed: 5.0 };
/// let h = scales.hinge(&PhysicalHinge {
///     inertia: 1e-10, stiffness: 2e-5, damping: 0.0, static_moment: 0.0, rest_angle: 0.0,
/// })?;
/// assert!((h.inertia - 1e-10 / (0.5 * 1.225 * 1e-8 * 0.01)).abs() < 1e-9);
/// assert!((h.stiffness - 2e-5 / (0.5 * 1.225 * 25.0 * 1e-4 * 0.01)).abs() < 1e-9);
/// # Ok::<(), uvlm2d::UvlmError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceScales {
    /// Chord c (m).
    pub chord: f64,
    /// Span b of the strip the hinge acts on (m).
    pub span: f64,
    /// Fluid density ρ (kg/m³).
    pub density: f64,
    /// Reference speed U_ref (m/s): the solver's unit of speed (hover:
    /// Ω_ref r2, paper App. A).
    pub speed: f64,
}

/// Pitch-hinge parameters in SI units (for the whole strip of span b).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhysicalHinge {
    /// Moment of inertia about the pivot (kg·m²).
    pub inertia: f64,
    /// Torsional stiffness (N·m/rad).
    pub stiffness: f64,
    /// Torsional damping (N·m·s/rad).
    pub damping: f64,
    /// Static moment m x_cg about the pivot, centre of mass aft positive
    /// (kg·m).
    pub static_moment: f64,
    /// Rest angle (rad).
    pub rest_angle: f64,
}

/// Plunge-spring parameters in SI units (whole strip).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhysicalPlunge {
    /// Mass (kg).
    pub mass: f64,
    /// Stiffness (N/m).
    pub stiffness: f64,
    /// Damping (N·s/m).
    pub damping: f64,
}

impl ReferenceScales {
    fn validate(&self) -> Result<(), UvlmError> {
        finite_gt0("chord", self.chord)?;
        finite_gt0("span", self.span)?;
        finite_gt0("density", self.density)?;
        finite_gt0("speed", self.speed)
    }
    /// ½ρU²c b: the force unit (N).
    #[must_use]
    pub fn force(&self) -> f64 {
        0.5 * self.density * self.speed * self.speed * self.chord * self.span
    }
    /// ½ρU²c²b: the moment unit (N·m).
    #[must_use]
    pub fn moment(&self) -> f64 {
        self.force() * self.chord
    }
    /// c/U: the time unit (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.chord / self.speed
    }
    /// The non-dimensional hinge (no stop; add one with [`Hinge::with_stop`]).
    ///
    /// # Errors
    /// Non-positive or non-finite scales, or a hinge that fails
    /// [`Hinge::validate`].
    pub fn hinge(&self, h: &PhysicalHinge) -> Result<Hinge, UvlmError> {
        self.validate()?;
        let (c, t) = (self.chord, self.time());
        let m0 = self.moment();
        let hinge = Hinge {
            inertia: h.inertia / (m0 * t * t),
            stiffness: h.stiffness / m0,
            damping: h.damping / (m0 * t),
            rest_angle: h.rest_angle,
            static_moment: h.static_moment * c / (m0 * t * t),
            stop: None,
        };
        hinge.validate()?;
        Ok(hinge)
    }
    /// The non-dimensional plunge spring.
    ///
    /// # Errors
    /// Non-positive or non-finite scales or parameters.
    pub fn plunge(&self, p: &PhysicalPlunge) -> Result<Plunge, UvlmError> {
        self.validate()?;
        let (c, t) = (self.chord, self.time());
        let f0 = self.force();
        let out = Plunge {
            mass: p.mass * c / (f0 * t * t),
            stiffness: p.stiffness * c / f0,
            damping: p.damping * c / (f0 * t),
        };
        finite_gt0("plunge.mass", out.mass)?;
        finite_ge0("plunge.stiffness", out.stiffness)?;
        finite_ge0("plunge.damping", out.damping)?;
        Ok(out)
    }
}

/// Per-step histories of the passive degrees of freedom, at the instants of
/// [`crate::History::t`] (α itself is [`crate::History::alpha`]). Moments
/// are coefficients about the pivot (½ρU²c²), energies and works are in
/// ½ρU²c² (per unit span), works accumulated from t̃ = 0 over each step's
/// increment of α (and z) with the quadrature the time integration
/// balances exactly: the trapezoidal rule, except for the dΓ/dt part of the
/// aerodynamic load, which multiplies the increment as it is.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PitchHistory {
    /// Pitch rate α̇.
    pub alpha_dot: Vec<f64>,
    /// Pitch acceleration α̈, the mean over the step (α̇_k − α̇_{k−1})/δt̃.
    pub alpha_ddot: Vec<f64>,
    /// Aerodynamic moment about the pivot (pressure + LEV force).
    pub c_m_aero: Vec<f64>,
    /// Its dΓ/dt (added-mass and wake-lag) part: the step's mean, with
    /// which the time integration takes it (module docs).
    pub c_m_aero_unsteady: Vec<f64>,
    /// Inertial moment of the static moment under the pivot's acceleration.
    pub c_m_inertial: Vec<f64>,
    /// Moment of the stop.
    pub c_m_stop: Vec<f64>,
    /// Torque of the hinge (spring and damper) on the chord,
    /// −k̃(α − α_rest) − c̃ α̇.
    pub c_m_hinge: Vec<f64>,
    /// Plunge displacement z (empty without a plunge spring).
    pub plunge: Vec<f64>,
    /// Plunge rate ż (empty without a plunge spring).
    pub plunge_rate: Vec<f64>,
    /// Kinetic energy of the passive motion relative to the prescribed
    /// one, ½Ĩα̇² (+ ½m̃ż² − S̃ ż α̇ cos α with plunge).
    pub kinetic_energy: Vec<f64>,
    /// Spring energy ½k̃(α − α_rest)² (+ ½k̃_h z²).
    pub potential_energy: Vec<f64>,
    /// Energy dissipated by the hinge (and plunge) dampers.
    pub dissipated: Vec<f64>,
    /// Work of the aerodynamic moment (and lift on the plunge).
    pub aero_work: Vec<f64>,
    /// Work of the inertial moment (and force) of the prescribed pivot
    /// acceleration.
    pub inertial_work: Vec<f64>,
    /// Work of the stop.
    pub stop_work: Vec<f64>,
    /// UVLM evaluations used by the step.
    pub evaluations: Vec<u32>,
    /// Kinetic energy at t̃ = 0.
    pub initial_kinetic_energy: f64,
    /// Spring energy at t̃ = 0.
    pub initial_potential_energy: f64,
}

impl PitchHistory {
    fn with_capacity(n: usize, plunge: bool) -> Self {
        let v = || Vec::with_capacity(n);
        let p = || Vec::with_capacity(if plunge { n } else { 0 });
        Self {
            alpha_dot: v(),
            alpha_ddot: v(),
            c_m_aero: v(),
            c_m_aero_unsteady: v(),
            c_m_inertial: v(),
            c_m_stop: v(),
            c_m_hinge: v(),
            plunge: p(),
            plunge_rate: p(),
            kinetic_energy: v(),
            potential_energy: v(),
            dissipated: v(),
            aero_work: v(),
            inertial_work: v(),
            stop_work: v(),
            evaluations: Vec::with_capacity(n),
            initial_kinetic_energy: 0.0,
            initial_potential_energy: 0.0,
        }
    }
}

/// The result of a passive solve: the UVLM solution (with the passive α in
/// its history) and the passive degrees of freedom.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PassiveSolution {
    /// The aerodynamic solution.
    pub solution: Solution,
    /// Pitch (and plunge) histories and energies.
    pub pitch: PitchHistory,
}

/// Structural state: generalized displacement and rate of (α, z).
#[derive(Clone, Copy, Debug, Default)]
struct Dofs {
    q: [f64; 2],
    v: [f64; 2],
}

/// Generalized loads on (α, z) at one instant, split by origin.
#[derive(Clone, Copy, Debug, Default)]
struct Loads {
    /// Aerodynamic load without its dΓ/dt part (moment, lift).
    aero_qs: [f64; 2],
    /// The dΓ/dt part of the aerodynamic load.
    aero_unsteady: [f64; 2],
    /// Inertial loads of the prescribed pivot acceleration.
    inertial: [f64; 2],
    /// Centripetal reaction of the chord's rotation on the plunge.
    centripetal: f64,
    stop: f64,
    /// Springs (hinge torque, plunge spring force).
    elastic: [f64; 2],
    /// Dampers.
    damper: [f64; 2],
}

impl Loads {
    /// Everything but the aerodynamics: evaluated at both ends of a step.
    fn structural(&self, i: usize) -> f64 {
        let extra = if i == 0 { self.stop } else { self.centripetal };
        self.inertial[i] + self.elastic[i] + self.damper[i] + extra
    }
}

/// The structural model with the prescribed pivot acceleration of an
/// instant.
struct Structure<'a> {
    p: &'a PassiveConfig,
    ax: f64,
    az: f64,
    /// The stop's contact held through the step ([`Hinge::held_contact`]).
    contact: Option<Side>,
}

impl Structure<'_> {
    /// Loads for the state `x` and the aerodynamic loads (quasi-steady and
    /// dΓ/dt parts).
    fn loads(&self, x: &Dofs, aero_qs: [f64; 2], aero_unsteady: [f64; 2]) -> Loads {
        let h = &self.p.hinge;
        let (sa, ca) = x.q[0].sin_cos();
        let s = h.static_moment;
        let mut l = Loads {
            aero_qs,
            aero_unsteady,
            stop: h.stop_moment(x.q[0], x.v[0], self.contact),
            ..Loads::default()
        };
        l.elastic[0] = -h.stiffness * (x.q[0] - h.rest_angle);
        l.damper[0] = -h.damping * x.v[0];
        l.inertial[0] = s * (self.az * ca - self.ax * sa);
        if let Some(pl) = &self.p.plunge {
            l.elastic[1] = -pl.stiffness * x.q[1];
            l.damper[1] = -pl.damping * x.v[1];
            l.inertial[1] = -pl.mass * self.az;
            l.centripetal = -s * x.v[0] * x.v[0] * sa;
        }
        l
    }
}

/// Mass matrix at chord angle `alpha`: [[Ĩ, −S̃ cos α], [−S̃ cos α, m̃]]
/// (pitch only: [[Ĩ]]).
fn mass_matrix(p: &PassiveConfig, alpha: f64) -> [[f64; 2]; 2] {
    match &p.plunge {
        Some(pl) => {
            let c = -p.hinge.static_moment * alpha.cos();
            [[p.hinge.inertia, c], [c, pl.mass]]
        }
        None => [[p.hinge.inertia, 0.0], [0.0, 1.0]],
    }
}

/// The end-of-step state for end-of-step rates `v`: trapezoidal rule.
fn advance(x0: &Dofs, v: [f64; 2], dt: f64) -> Dofs {
    Dofs {
        q: std::array::from_fn(|i| x0.q[i] + 0.5 * dt * (x0.v[i] + v[i])),
        v,
    }
}

/// Residual of the step's impulse balance,
/// M(α_mid)(v₁ − v₀)/δt̃ − ½(F₀ + F₁) − F_unsteady,1, with F the structural
/// and quasi-steady aerodynamic loads at both ends of the step and the
/// UVLM's dΓ/dt load, already the mean over the step, taken once.
fn residual(p: &PassiveConfig, x0: &Dofs, l0: &Loads, x1: &Dofs, l1: &Loads, dt: f64) -> [f64; 2] {
    let m = mass_matrix(p, 0.5 * (x0.q[0] + x1.q[0]));
    let acc: [f64; 2] = std::array::from_fn(|i| (x1.v[i] - x0.v[i]) / dt);
    let dof = if p.plunge.is_some() { 2 } else { 1 };
    let mut r = [0.0; 2];
    for (i, ri) in r.iter_mut().enumerate().take(dof) {
        let inertia = m[i][0] * acc[0] + if dof == 2 { m[i][1] * acc[1] } else { 0.0 };
        let mean = 0.5 * (l0.structural(i) + l1.structural(i) + l0.aero_qs[i] + l1.aero_qs[i]);
        *ri = inertia - mean - l1.aero_unsteady[i];
    }
    r
}

/// Solves `j x = b` for the leading `dof`×`dof` block.
fn solve_small(j: &[[f64; 2]; 2], b: [f64; 2], dof: usize) -> Option<[f64; 2]> {
    if dof == 1 {
        let x = b[0] / j[0][0];
        return x.is_finite().then_some([x, 0.0]);
    }
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    let x = [
        (b[0] * j[1][1] - j[0][1] * b[1]) / det,
        (j[0][0] * b[1] - j[1][0] * b[0]) / det,
    ];
    (x[0].is_finite() && x[1].is_finite()).then_some(x)
}

/// The chord state handed to the UVLM: the kinematics' pivot motion plus
/// the plunge, with the passive α and α̇.
fn chord_state(base: &KinematicState, x: &Dofs) -> KinematicState {
    let mut s = *base;
    s.alpha = x.q[0];
    s.alpha_dot = x.v[0];
    s.z += x.q[1];
    s.w += x.v[1];
    s
}

/// Aerodynamic loads on (α, z) of a UVLM step: (quasi-steady, dΓ/dt) parts
/// of the moment about the pivot and of the vertical force.
fn aero_of(l: &StepLoads, alpha: f64) -> ([f64; 2], [f64; 2]) {
    let unsteady = [l.cm_unsteady, l.cf_unsteady * alpha.cos()];
    ([l.cm_aero - unsteady[0], l.cz - unsteady[1]], unsteady)
}

/// Runs the UVLM with a passive pitch hinge (and optional plunge spring):
/// the kinematics give the pivot motion, the hinge equation gives α.
///
/// Allocates everything before the time loop, like [`crate::solve`]; with
/// strong coupling a step costs one UVLM evaluation per iteration (plus
/// one per degree of freedom when the Jacobian is refreshed) and one wake
/// update.
///
/// # Errors
/// Invalid configuration, kinematics or passive parameters (see
/// [`UvlmError`]), a strong coupling that does not converge within its
/// iteration limit, or a solution that becomes non-finite.
pub fn solve_passive<K: Kinematics + ?Sized>(
    kin: &K,
    cfg: &SolverConfig,
    passive: &PassiveConfig,
) -> Result<PassiveSolution, UvlmError> {
    passive.validate()?;
    let mut stepper = Stepper::new(kin, cfg)?;
    let dt = stepper.dt();
    let steps = stepper.plan.steps;
    let dof = if passive.plunge.is_some() { 2 } else { 1 };
    let mut out = PitchHistory::with_capacity(steps, dof == 2);

    // Initial state: the fluid at rest, so no aerodynamic load at t̃ = 0
    // (the wing is at rest before t̃ = 0, as in the prescribed solver).
    let s0 = kin.state(0.0);
    let az0 = kin.vertical_acceleration(0.0);
    if !(s0.is_finite() && az0.is_finite()) {
        return Err(UvlmError::NonFiniteKinematics { t: 0.0 });
    }
    // Without a plunge spring the second degree of freedom stays at zero.
    let on = if dof == 2 { 1.0 } else { 0.0 };
    let mut x = Dofs {
        q: [passive.initial_alpha, on * passive.initial_plunge],
        v: [passive.initial_rate, on * passive.initial_plunge_rate],
    };
    let st0 = Structure {
        p: passive,
        ax: s0.du,
        az: az0,
        contact: None,
    };
    let mut prev_loads = st0.loads(&x, [0.0; 2], [0.0; 2]);
    out.initial_kinetic_energy = kinetic(passive, &x);
    out.initial_potential_energy = potential(passive, &x);
    let mut work = Work::default();

    let mut jac: Option<[[f64; 2]; 2]> = None;
    let mut v_prev2 = x.v;
    let (tol, max_iter) = match passive.coupling {
        Coupling::Strong {
            tolerance,
            max_iterations,
        } => (tolerance, max_iterations),
        // The structure-only iteration of the staggered scheme.
        Coupling::Staggered => (1e-13, 50),
    };
    let staggered = passive.coupling == Coupling::Staggered;
    // The staggered scheme's lagged aerodynamic load.
    let mut lagged = [0.0; 2];

    for step in 0..steps {
        let t = (step + 1) as f64 * dt;
        let base = kin.state(t);
        let az = kin.vertical_acceleration(t);
        if !(base.is_finite() && az.is_finite()) {
            return Err(UvlmError::NonFiniteKinematics { t });
        }
        let x0 = x;
        let l0 = prev_loads;
        // Predictor: linear extrapolation of the rates.
        let mut v: [f64; 2] = std::array::from_fn(|i| 2.0 * x0.v[i] - v_prev2[i]);
        let st = Structure {
            p: passive,
            ax: base.du,
            az,
            contact: passive.hinge.held_contact(advance(&x0, v, dt).q[0]),
        };
        let mut evals = 0u32;
        let mut state;
        let mut loads;
        // The leading-edge-suction regime (attached or separated, and the
        // side the rotated suction acts on) is decided at the predictor and
        // held for the step: it switches the moment discontinuously, and a
        // discontinuous residual need not have a root.
        let mut regime: Option<f64> = None;
        // The residual at end-of-step rates `v` (evaluating the UVLM unless
        // staggered), with the end state and the UVLM loads.
        let eval = |v: [f64; 2],
                    stepper: &mut Stepper<'_>,
                    evals: &mut u32,
                    regime: &mut Option<f64>|
         -> Result<([f64; 2], Dofs, Option<StepLoads>), UvlmError> {
            let xs = advance(&x0, v, dt);
            if !(xs.q.iter().chain(&xs.v).all(|v| v.is_finite())) {
                return Err(UvlmError::Diverged { step, t });
            }
            let (l1, sl) = if staggered {
                // The whole previous load, as the unsteady (step-mean) part.
                (st.loads(&xs, [0.0; 2], lagged), None)
            } else {
                *evals += 1;
                let sl = stepper.evaluate_with(step, t, &chord_state(&base, &xs), *regime)?;
                regime.get_or_insert(sl.les_regime);
                let (qs, unst) = aero_of(&sl, xs.q[0]);
                (st.loads(&xs, qs, unst), Some(sl))
            };
            Ok((residual(passive, &x0, &l0, &xs, &l1, dt), xs, sl))
        };
        let mut iter = 0;
        let mut last_corr = f64::INFINITY;
        let mut last: Option<([f64; 2], [f64; 2])> = None;
        loop {
            let (r, xs, sl) = eval(v, &mut stepper, &mut evals, &mut regime)?;
            state = xs;
            loads = sl;
            // Broyden's (secant) update of the Jacobian from the last
            // iterate: exact along the step just taken, so a Jacobian that
            // has drifted since it was last differenced is corrected.
            if let (Some(j), Some((v_old, r_old))) = (jac.as_mut(), last) {
                let dv: [f64; 2] = std::array::from_fn(|i| v[i] - v_old[i]);
                let norm2: f64 = dv[..dof].iter().map(|d| d * d).sum();
                if norm2 > 0.0 {
                    for rr in 0..dof {
                        let jdv: f64 = (0..dof).map(|c| j[rr][c] * dv[c]).sum();
                        let miss = (r[rr] - r_old[rr]) - jdv;
                        for c in 0..dof {
                            j[rr][c] += miss * dv[c] / norm2;
                        }
                    }
                }
            }
            last = Some((v, r));
            let j = match jac {
                Some(j) => j,
                None => {
                    let mut j = [[0.0; 2]; 2];
                    for c in 0..dof {
                        let dv = 1e-7 * (1.0 + v[c].abs());
                        let mut vp = v;
                        vp[c] += dv;
                        let (rp, _, _) = eval(vp, &mut stepper, &mut evals, &mut regime)?;
                        for (rr, row) in j.iter_mut().enumerate().take(dof) {
                            row[c] = (rp[rr] - r[rr]) / dv;
                        }
                    }
                    // The UVLM scratch now holds the perturbed state.
                    loads = None;
                    jac = Some(j);
                    j
                }
            };
            let corr =
                solve_small(&j, [-r[0], -r[1]], dof).ok_or(UvlmError::Diverged { step, t })?;
            let size = corr.iter().map(|c| c.abs()).fold(0.0, f64::max);
            if size <= tol && (staggered || loads.is_some()) {
                break;
            }
            iter += 1;
            if iter >= max_iter {
                return Err(UvlmError::CouplingNotConverged {
                    step,
                    t,
                    correction: size,
                });
            }
            for (vi, ci) in v.iter_mut().zip(corr) {
                *vi += ci;
            }
            // Refresh the Jacobian when the iteration contracts slowly.
            if size > 0.25 * last_corr {
                jac = None;
            }
            last_corr = size;
        }
        let sl = match loads {
            Some(sl) => sl,
            None => {
                evals += 1;
                stepper.evaluate_with(step, t, &chord_state(&base, &state), regime)?
            }
        };
        let s = chord_state(&base, &state);
        stepper.commit(step, t, &s, &sl)?;

        // Record the loads at the committed state with its UVLM loads (for
        // the staggered scheme these differ from the lagged ones it used).
        let (qs, unst) = aero_of(&sl, state.q[0]);
        if staggered {
            lagged = std::array::from_fn(|i| qs[i] + unst[i]);
        }
        let l = st.loads(&state, qs, unst);
        work.add(&l0, &l, &x0, &state, dof);
        prev_loads = l;
        let acc: [f64; 2] = std::array::from_fn(|i| (state.v[i] - x0.v[i]) / dt);
        out.alpha_dot.push(state.v[0]);
        out.alpha_ddot.push(acc[0]);
        out.c_m_aero.push(qs[0] + unst[0]);
        out.c_m_aero_unsteady.push(unst[0]);
        let coupling = if dof == 2 {
            passive.hinge.static_moment * (0.5 * (x0.q[0] + state.q[0])).cos() * acc[1]
        } else {
            0.0
        };
        out.c_m_inertial.push(l.inertial[0] + coupling);
        out.c_m_stop.push(l.stop);
        out.c_m_hinge.push(l.elastic[0] + l.damper[0]);
        if dof == 2 {
            out.plunge.push(state.q[1]);
            out.plunge_rate.push(state.v[1]);
        }
        out.kinetic_energy.push(kinetic(passive, &state));
        out.potential_energy.push(potential(passive, &state));
        out.dissipated.push(work.dissipated);
        out.aero_work.push(work.aero);
        out.inertial_work.push(work.inertial);
        out.stop_work.push(work.stop);
        out.evaluations.push(evals);
        v_prev2 = x0.v;
        x = state;
    }
    Ok(PassiveSolution {
        solution: stepper.finish(),
        pitch: out,
    })
}

/// Accumulated works over the steps: the trapezoidal rule for the loads
/// evaluated at both ends of a step, the UVLM's dΓ/dt load (the step mean)
/// times the step's increment.
#[derive(Default)]
struct Work {
    aero: f64,
    inertial: f64,
    stop: f64,
    dissipated: f64,
}

impl Work {
    fn add(&mut self, l0: &Loads, l1: &Loads, x0: &Dofs, x1: &Dofs, dof: usize) {
        for i in 0..dof {
            let dq = x1.q[i] - x0.q[i];
            self.aero += (0.5 * (l0.aero_qs[i] + l1.aero_qs[i]) + l1.aero_unsteady[i]) * dq;
            self.inertial += 0.5 * (l0.inertial[i] + l1.inertial[i]) * dq;
            self.dissipated -= 0.5 * (l0.damper[i] + l1.damper[i]) * dq;
        }
        self.stop += 0.5 * (l0.stop + l1.stop) * (x1.q[0] - x0.q[0]);
    }
}

fn kinetic(p: &PassiveConfig, x: &Dofs) -> f64 {
    let mut e = 0.5 * p.hinge.inertia * x.v[0] * x.v[0];
    if let Some(pl) = &p.plunge {
        e += 0.5 * pl.mass * x.v[1] * x.v[1]
            - p.hinge.static_moment * x.q[0].cos() * x.v[0] * x.v[1];
    }
    e
}

fn potential(p: &PassiveConfig, x: &Dofs) -> f64 {
    let da = x.q[0] - p.hinge.rest_angle;
    let mut e = 0.5 * p.hinge.stiffness * da * da;
    if let Some(pl) = &p.plunge {
        e += 0.5 * pl.stiffness * x.q[1] * x.q[1];
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::HarmonicPlungePitch;

    /// The inertial moment against d'Alembert's force −m a_O at the centre
    /// of mass, r_G × F with r_G = −x_cg (cos α, sin α) from the pivot.
    #[test]
    fn inertial_moment_is_dalemberts_force_at_the_centre_of_mass() {
        let (m, x_cg) = (0.7, 0.3);
        let hinge = Hinge::new(1.0, 0.0).with_static_moment(m * x_cg);
        let p = PassiveConfig::new(hinge);
        for (alpha, ax, az) in [(0.3, 1.2, 0.0), (2.0, -0.4, 0.9), (-0.7, 0.0, -1.5)] {
            let st = Structure {
                p: &p,
                ax,
                az,
                contact: None,
            };
            let x = Dofs {
                q: [alpha, 0.0],
                v: [0.0; 2],
            };
            let l = st.loads(&x, [0.0; 2], [0.0; 2]);
            let (rx, rz) = (-x_cg * f64::cos(alpha), -x_cg * f64::sin(alpha));
            let (fx, fz) = (-m * ax, -m * az);
            let dalembert = rx * fz - rz * fx;
            assert!((l.inertial[0] - dalembert).abs() < 1e-14);
        }
        // A pivot accelerating in +X with the chord at a small positive
        // angle: the centre of mass lags behind, nose down.
        let st = Structure {
            p: &p,
            ax: 1.0,
            az: 0.0,
            contact: None,
        };
        let x = Dofs {
            q: [0.2, 0.0],
            v: [0.0; 2],
        };
        assert!(st.loads(&x, [0.0; 2], [0.0; 2]).inertial[0] < 0.0);
    }

    /// Kinematics that keep the trait's default vertical acceleration.
    struct Plain(HarmonicPlungePitch);

    impl Kinematics for Plain {
        fn state(&self, t: f64) -> KinematicState {
            self.0.state(t)
        }
        fn reference_speed(&self) -> f64 {
            self.0.reference_speed()
        }
        fn period(&self) -> Option<f64> {
            self.0.period()
        }
    }

    #[test]
    fn default_vertical_acceleration_matches_the_exact_one() {
        let kin = HarmonicPlungePitch::with_reduced_frequency(0.8).plunge(0.3);
        let plain = Plain(kin);
        for t in [0.0, 1e-5, 0.7, 3.1] {
            let exact = kin.vertical_acceleration(t);
            let fd = plain.vertical_acceleration(t);
            assert!((exact - fd).abs() < 1e-6, "t {t}: {exact} vs {fd}");
        }
        assert!(kin.vertical_acceleration(0.0) < 0.0);
    }

    #[test]
    fn the_stop_pushes_back_but_never_pulls() {
        let s = Stopper::new(-0.5, 0.5, 10.0).with_damping(4.0);
        assert_eq!(s.moment(0.2, 3.0), 0.0);
        assert!((s.moment(0.6, 0.0) + 1.0).abs() < 1e-12);
        assert!((s.moment(-0.6, 0.0) - 1.0).abs() < 1e-12);
        // Entering: spring and damper both resist.
        assert!((s.moment(0.6, 0.5) + 3.0).abs() < 1e-12);
        // Leaving fast: the damper would pull the chord back in; clipped.
        assert_eq!(s.moment(0.6, -1.0), 0.0);
        assert_eq!(s.moment(-0.6, 1.0), 0.0);
    }

    /// Restitution of the stop's contact by direct integration (classical
    /// Runge–Kutta, 2·10⁴ steps per unit time), independent of the closed
    /// forms: run until the contact's moment δ + 2ζδ' crosses zero.
    fn integrated_restitution(zeta: f64) -> f64 {
        let f = |d: f64, v: f64| (v, -d - 2.0 * zeta * v);
        let h = 5e-5;
        let (mut d, mut v) = (0.0_f64, 1.0_f64);
        loop {
            let (k1d, k1v) = f(d, v);
            let (k2d, k2v) = f(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
            let (k3d, k3v) = f(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
            let (k4d, k4v) = f(d + h * k3d, v + h * k3v);
            let nd = d + h / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
            let nv = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            let (m0, m1) = (d + 2.0 * zeta * v, nd + 2.0 * zeta * nv);
            if m0 > 0.0 && m1 <= 0.0 {
                let s = m0 / (m0 - m1);
                return -(v + s * (nv - v));
            }
            (d, v) = (nd, nv);
        }
    }

    #[test]
    fn the_stop_contact_restitution_matches_a_direct_integration() {
        for zeta in [
            1e-3,
            0.05,
            0.2,
            0.5,
            std::f64::consts::FRAC_1_SQRT_2,
            0.9,
            0.999,
            1.0,
            1.2,
            3.0,
            10.0,
        ] {
            let (closed, direct) = (Stopper::restitution(zeta), integrated_restitution(zeta));
            assert!(
                (closed - direct).abs() < 1e-8,
                "ζ {zeta}: closed {closed} vs direct {direct}"
            );
        }
        // Undamped: elastic. Light damping: close to the free oscillator's
        // exp(−πζ) (the contact lets go a little before δ returns to 0).
        assert_eq!(Stopper::restitution(0.0), 1.0);
        let z = 0.01;
        assert!((Stopper::restitution(z) - (-std::f64::consts::PI * z).exp()).abs() < 2e-3);
        for e in [0.05, 0.2, 0.5, 0.8, 0.99] {
            let zeta = Stopper::damping_ratio(e).unwrap();
            assert!((Stopper::restitution(zeta) - e).abs() < 1e-9, "e {e}");
        }
        // The damping follows from the restitution, whatever the stiffness.
        let inertia = 1.3;
        for k in [10.0, 1000.0] {
            let s = Stopper::with_restitution(0.5, 2.5, k, 0.5, inertia).unwrap();
            let zeta = s.damping / (2.0 * (k * inertia).sqrt());
            assert!((Stopper::restitution(zeta) - 0.5).abs() < 1e-9);
        }
        for bad in [0.0, -0.1, 1.01, f64::NAN, 1e-6] {
            assert!(Stopper::damping_ratio(bad).is_err(), "{bad}");
        }
        assert!(Stopper::with_restitution(0.5, 2.5, 0.0, 0.5, 1.0).is_err());
        assert!(Stopper::with_restitution(0.5, 2.5, 1.0, 0.5, -1.0).is_err());
    }

    #[test]
    fn a_heavy_chord_leaves_a_damped_stop_with_the_stated_restitution() {
        // A chord a thousand times heavier than its added inertia, spinning
        // towards the upper stop while it translates: the flow's moment is
        // negligible, so the rebound must follow the contact law's
        // restitution, held contact and all. The contact lasts π√(Ĩ/k̃) =
        // π, 25 of the solver's steps.
        let kin = crate::ImpulsiveStart::new(0.2);
        let cfg = SolverConfig::default().with_panels(8).with_duration(8.0);
        let inertia = 1000.0;
        for e in [0.3, 0.7] {
            let stop = Stopper::with_restitution(0.5, 2.0, inertia, e, inertia).unwrap();
            let hinge = Hinge::new(inertia, 0.0).with_stop(stop);
            let p = PassiveConfig::new(hinge).with_initial_pitch(1.5, 0.5);
            let sol = solve_passive(&kin, &cfg, &p).unwrap();
            let rate = &sol.pitch.alpha_dot;
            let after = *rate.last().unwrap();
            let before = rate[0];
            assert!(
                sol.pitch.c_m_stop.iter().any(|m| *m < 0.0),
                "the chord must reach the stop"
            );
            let measured = -after / before;
            assert!(
                (measured - e).abs() < 0.02,
                "restitution {e}: measured {measured}"
            );
        }
    }
}
