//! Prescribed chord motion: the [`Kinematics`] trait and the stock profiles.
//!
//! All quantities are non-dimensional (chord 1, reference speed 1). The
//! inertial frame has X along the stroke (horizontal) and Z up (every height
//! and vertical velocity here, [`HarmonicPlungePitch`]'s plunge included, is
//! positive up; Theodorsen's plunge `h` is positive down); α is the angle
//! of the chord to +X measured counter-clockwise, with the unit vector
//! `(cos α, sin α)` pointing from the pitch axis towards the leading edge. A
//! wing moving in +X with 0 < α < π/2 therefore leads with its leading edge
//! and produces positive lift.

mod fruitfly;
mod harmonic;
mod hover;
mod impulsive;
mod ramp;
mod rotation;
mod spline;

use serde::{Deserialize, Serialize};

pub use fruitfly::{FruitFlyPitch, PitchRotation};
pub use harmonic::HarmonicPlungePitch;
pub use hover::{ConstantPitch, Hover, PitchProfile, SampledSweep, SinusoidalSweep, SweepProfile};
pub use impulsive::ImpulsiveStart;
pub use ramp::PitchRamp;
pub use rotation::RotationPitch;
pub use spline::PeriodicSpline;

/// The share Δ of the period spent moving in +X between the reversal
/// fractions `up` (Ω̃ turns positive) and `down` (Ω̃ turns negative), after
/// checking both lie in [0, 1) and differ: the pitch profiles tied to a
/// sampled sweep's reversals share this check.
pub(crate) fn half_stroke_share(up: f64, down: f64) -> Result<f64, crate::UvlmError> {
    let err = |reason| crate::UvlmError::InvalidReversals { up, down, reason };
    if !((0.0..1.0).contains(&up) && (0.0..1.0).contains(&down)) {
        return Err(err("fractions must lie in [0, 1)"));
    }
    let delta = (down - up).rem_euclid(1.0);
    if delta == 0.0 {
        return Err(err("the two reversals coincide"));
    }
    Ok(delta)
}

/// State of the chord at one instant, all in the inertial frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct KinematicState {
    /// Horizontal position of the pitch axis.
    pub x: f64,
    /// Vertical position of the pitch axis.
    pub z: f64,
    /// Horizontal velocity of the pitch axis (the sweep velocity Ω̃).
    pub u: f64,
    /// Vertical velocity of the pitch axis (stroke deviation).
    pub w: f64,
    /// Horizontal acceleration of the pitch axis (Ω̃'), reported for the
    /// power model; the aerodynamics do not use it.
    pub du: f64,
    /// Chord angle α (radians, counter-clockwise from +X, LE side).
    pub alpha: f64,
    /// Pitch rate dα/dt̃.
    pub alpha_dot: f64,
}

impl KinematicState {
    /// True when every field is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        [
            self.x,
            self.z,
            self.u,
            self.w,
            self.du,
            self.alpha,
            self.alpha_dot,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

/// A prescribed rigid motion of the chord. Implement it to drive the solver
/// with your own kinematics.
///
/// Positions must be consistent with the velocities (`x' = u`, `z' = w`,
/// `α' = α̇`): the solver takes positions for the geometry and velocities for
/// the boundary condition.
pub trait Kinematics {
    /// The state at non-dimensional time `t ≥ 0`.
    fn state(&self, t: f64) -> KinematicState;
    /// The reference speed Ω̃_max that sets the time step
    /// `δt̃ = (d̃/Ω̃_max)/N_t`; must be finite and positive.
    fn reference_speed(&self) -> f64;
    /// The period, if the motion is periodic (then cycle means are taken over
    /// whole periods and wake truncation by cycles applies).
    fn period(&self) -> Option<f64>;
    /// Vertical acceleration of the pitch axis, dw/dt̃ at `t`. Only the
    /// passive-pitch solver uses it (the inertial moment of the chord's mass
    /// offset, [`crate::passive`]). The default differentiates
    /// [`KinematicState::w`] numerically (second-order differences, step
    /// 1e-4/Ω̃_max, one-sided near t = 0); the stock profiles override it with
    /// the exact value.
    fn vertical_acceleration(&self, t: f64) -> f64 {
        let vref = self.reference_speed();
        let h = if vref.is_finite() && vref > 0.0 {
            1e-4 / vref
        } else {
            1e-4
        };
        if t >= h {
            (self.state(t + h).w - self.state(t - h).w) / (2.0 * h)
        } else {
            let (w0, w1, w2) = (
                self.state(t).w,
                self.state(t + h).w,
                self.state(t + 2.0 * h).w,
            );
            (-3.0 * w0 + 4.0 * w1 - w2) / (2.0 * h)
        }
    }
}

impl<K: Kinematics + ?Sized> Kinematics for &K {
    fn state(&self, t: f64) -> KinematicState {
        (**self).state(t)
    }
    fn reference_speed(&self) -> f64 {
        (**self).reference_speed()
    }
    fn period(&self) -> Option<f64> {
        (**self).period()
    }
    fn vertical_acceleration(&self, t: f64) -> f64 {
        (**self).vertical_acceleration(t)
    }
}

/// Wraps kinematics and shifts the inertial frame by a constant offset; the
/// aerodynamics must not change (a test of translation invariance).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Shifted<K> {
    /// The wrapped kinematics.
    pub inner: K,
    /// Horizontal offset of the frame.
    pub dx: f64,
    /// Vertical offset of the frame.
    pub dz: f64,
}

impl<K: Kinematics> Kinematics for Shifted<K> {
    fn state(&self, t: f64) -> KinematicState {
        let mut s = self.inner.state(t);
        s.x += self.dx;
        s.z += self.dz;
        s
    }
    fn reference_speed(&self) -> f64 {
        self.inner.reference_speed()
    }
    fn period(&self) -> Option<f64> {
        self.inner.period()
    }
    fn vertical_acceleration(&self, t: f64) -> f64 {
        self.inner.vertical_acceleration(t)
    }
}
