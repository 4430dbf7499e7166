//! A pitch profile with its translational angle, rotation duration and
//! rotation timing as parameters (the three kinematic levers of Dickinson,
//! Lehmann & Sane 1999 and Sane & Dickinson 2001).

use std::f64::consts::FRAC_PI_2;

use serde::{Deserialize, Serialize};

use super::hover::PitchProfile;
use crate::error::UvlmError;

/// Chord angle held at `midstroke` (the +X half-stroke) and `π − midstroke`
/// (the −X half-stroke) during translation, flipped through 90° at each
/// stroke reversal in a rotation of `duration` (fraction of the period)
/// centred `advance` (fraction of the period) before the reversal.
///
/// Writing α = 90° − ψ, the feathering angle ψ rises from −ψ_m to
/// ψ_m = 90° − α_m over a flip as ψ_m S(u), u = 2(p − p_c)/Δ ∈ [−1, 1], with
/// the odd quintic S(u) = (15u − 10u³ + 3u⁵)/8: S(±1) = ±1 and
/// S' = (15/8)(1 − u²)², so the angle, its rate and its acceleration are
/// continuous where a flip meets the translation (the rate peaks at
/// (15/4) ψ_m/Δ per period at the flip's centre).
///
/// ```
/// use uvlm2d::{PitchProfile, RotationPitch};
/// // 30° in translation, flips lasting a fifth of the period, 5 % early.
/// let p = RotationPitch::new(30f64.to_radians(), 0.2, 0.05)?;
/// assert!((p.pitch(0.25).0.to_degrees() - 30.0).abs() < 1e-12);
/// assert!((p.pitch(0.45).0.to_degrees() - 90.0).abs() < 1e-12); // 0.05 before ½
/// # Ok::<(), uvlm2d::UvlmError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RotationPitch {
    midstroke: f64,
    duration: f64,
    advance: f64,
    up: f64,
    down: f64,
}

/// The odd quintic ramp S(u) and S'(u) on [−1, 1].
fn ramp(u: f64) -> (f64, f64) {
    let u2 = u * u;
    (
        u * (15.0 - 10.0 * u2 + 3.0 * u2 * u2) / 8.0,
        15.0 / 8.0 * (1.0 - u2) * (1.0 - u2),
    )
}

/// `x` wrapped into [−½, ½).
fn centred(x: f64) -> f64 {
    (x + 0.5).rem_euclid(1.0) - 0.5
}

impl RotationPitch {
    /// Reversals at phases 0 (start of the +X half-stroke) and ½.
    ///
    /// # Errors
    /// As [`RotationPitch::with_reversals`].
    pub fn new(midstroke: f64, duration: f64, advance: f64) -> Result<Self, UvlmError> {
        Self::with_reversals(midstroke, duration, advance, 0.0, 0.5)
    }

    /// Flips tied to the reversal fractions `up` (Ω̃ turns positive) and
    /// `down` (Ω̃ turns negative), both in [0, 1).
    ///
    /// # Errors
    /// [`UvlmError::InvalidParameter`] for a mid-stroke angle outside
    /// (0, π/2), a duration outside (0, shorter half-stroke] or a
    /// non-finite advance; [`UvlmError::InvalidReversals`] for reversals
    /// outside [0, 1) or coinciding.
    pub fn with_reversals(
        midstroke: f64,
        duration: f64,
        advance: f64,
        up: f64,
        down: f64,
    ) -> Result<Self, UvlmError> {
        let delta = super::half_stroke_share(up, down)?;
        let bad = |name, value, reason| UvlmError::InvalidParameter {
            name,
            value,
            reason,
        };
        if !(midstroke.is_finite() && midstroke > 0.0 && midstroke < FRAC_PI_2) {
            return Err(bad("midstroke", midstroke, "must lie in (0, π/2)"));
        }
        // Two flips must not overlap: each fits in the shorter half-stroke.
        if !(duration.is_finite() && duration > 0.0 && duration <= delta.min(1.0 - delta)) {
            return Err(bad(
                "rotation duration",
                duration,
                "must lie in (0, the shorter half-stroke's share of the period]",
            ));
        }
        if !advance.is_finite() {
            return Err(bad("rotation advance", advance, "must be finite"));
        }
        Ok(Self {
            midstroke,
            duration,
            advance,
            up,
            down,
        })
    }

    /// The translational chord angle of the +X half-stroke (radians).
    #[must_use]
    pub fn midstroke(&self) -> f64 {
        self.midstroke
    }

    /// The rotation's duration, as a fraction of the period.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// How far the flip's centre precedes the reversal, as a fraction of
    /// the period (negative: delayed).
    #[must_use]
    pub fn advance(&self) -> f64 {
        self.advance
    }
}

impl PitchProfile for RotationPitch {
    fn pitch(&self, phase: f64) -> (f64, f64) {
        let psi_m = FRAC_PI_2 - self.midstroke;
        let half = 0.5 * self.duration;
        let (c_up, c_down) = (self.up - self.advance, self.down - self.advance);
        let (d_up, d_down) = (centred(phase - c_up), centred(phase - c_down));
        let (psi, dpsi) = if d_up.abs() < half {
            // ψ rises through 0 into the +X half-stroke.
            let (s, ds) = ramp(d_up / half);
            (psi_m * s, psi_m * ds / half)
        } else if d_down.abs() < half {
            let (s, ds) = ramp(d_down / half);
            (-psi_m * s, -psi_m * ds / half)
        } else if (phase - c_up).rem_euclid(1.0) < (c_down - c_up).rem_euclid(1.0) {
            (psi_m, 0.0)
        } else {
            (-psi_m, 0.0)
        };
        (FRAC_PI_2 - psi, -dpsi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn translation_holds_the_angle_and_flips_pass_ninety_degrees_at_their_centre() {
        let a = 25f64.to_radians();
        let p = RotationPitch::with_reversals(a, 0.3, -0.04, 0.1, 0.55).unwrap();
        // Mid-translation of each half-stroke (reversals at 0.1 and 0.55).
        assert!((p.pitch(0.33).0 - a).abs() < 1e-12);
        assert!((p.pitch(0.8).0 - (std::f64::consts::PI - a)).abs() < 1e-12);
        // Delayed: the flips' centres lie 0.04 after the reversals.
        assert!((p.pitch(0.14).0 - FRAC_PI_2).abs() < 1e-12);
        assert!((p.pitch(0.59).0 - FRAC_PI_2).abs() < 1e-12);
        // The rotation lasts 0.3: at 0.14 ± 0.15 the angle has just settled.
        assert!((p.pitch(0.14 + 0.15 + 1e-9).0 - a).abs() < 1e-12);
        assert!((p.pitch(0.14 - 0.15 - 1e-9).0 - (std::f64::consts::PI - a)).abs() < 1e-12);
    }

    #[test]
    fn the_rate_is_the_angles_derivative_and_both_are_continuous() {
        let p = RotationPitch::new(35f64.to_radians(), 0.25, 0.06).unwrap();
        let h = 1e-6;
        for k in 0..400 {
            let ph = k as f64 / 400.0 + 1e-4;
            let fd = (p.pitch(ph + h).0 - p.pitch(ph - h).0) / (2.0 * h);
            assert!((fd - p.pitch(ph).1).abs() < 1e-5 * (1.0 + fd.abs()), "{ph}");
            // The rate is continuous (C²: no jump at the flip's ends).
            let (r0, r1) = (p.pitch(ph - 1e-7).1, p.pitch(ph + 1e-7).1);
            assert!((r0 - r1).abs() < 1e-4, "rate jumps at {ph}");
        }
        // Peak rate at the flip's centre: (15/4) ψ_m / Δ per period.
        let psi_m = FRAC_PI_2 - 35f64.to_radians();
        let peak = p.pitch(0.5 - 0.06).1;
        assert!((peak.abs() - 3.75 * psi_m / 0.25).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert!(RotationPitch::new(0.0, 0.2, 0.0).is_err());
        assert!(RotationPitch::new(FRAC_PI_2, 0.2, 0.0).is_err());
        assert!(RotationPitch::new(0.5, 0.0, 0.0).is_err());
        assert!(RotationPitch::new(0.5, 0.51, 0.0).is_err());
        assert!(RotationPitch::new(0.5, 0.2, f64::NAN).is_err());
        // The duration must fit the shorter half-stroke.
        assert!(RotationPitch::with_reversals(0.5, 0.45, 0.0, 0.0, 0.4).is_err());
        assert!(RotationPitch::with_reversals(0.5, 0.2, 0.0, 0.3, 0.3).is_err());
    }
}
