//! The fruit-fly pitch profile of Dickinson, Lehmann & Sane (1999).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use serde::{Deserialize, Serialize};

use super::hover::PitchProfile;
use crate::error::UvlmError;

/// Feathering-angle Fourier sine coefficients b_n (degrees, odd n = 1..21),
/// the public digitization of Dickinson et al. 1999 (REFERENCE §6).
const B: [f64; 11] = [
    48.230_942_856_110_71,
    10.224_154_661_301_371,
    2.162_376_304_672_639_6,
    0.050_493_944_241_780_93,
    -0.175_509_426_230_714_94,
    -0.066_341_937_482_048_52,
    -0.008_925_020_495_896_451,
    0.001_129_256_794_214_940_7,
    6.471_071_566_666_472e-4,
    1.001_875_779_583_496_4e-4,
    3.010_555_021_631_252_4e-6,
];
/// Scale from the digitized 40° to the robofly's 50° mid-stroke feathering.
const SCALE: f64 = 50.0 / 40.0;

/// Timing of the flip relative to stroke reversal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PitchRotation {
    /// Flip 8 % of the period before reversal (t_adv = +0.08).
    Advanced,
    /// Flip centred on reversal (t_adv = 0).
    Symmetric,
    /// Flip 8 % of the period after reversal (t_adv = −0.08).
    Delayed,
    /// Any advance, as a fraction of the period.
    Custom(f64),
}

impl PitchRotation {
    /// The advance t_adv as a fraction of the period.
    #[must_use]
    pub fn advance(self) -> f64 {
        match self {
            Self::Advanced => 0.08,
            Self::Symmetric => 0.0,
            Self::Delayed => -0.08,
            Self::Custom(a) => a,
        }
    }
}

/// Chord angle α(p) = 90° − ψ(q(p) + t_adv), ψ the fruit-fly feathering
/// angle (translational AoA 40°, flip ≈ 0.2 T wide), where the phase map q
/// places the two flips on given stroke-reversal fractions.
///
/// In its plain form ([`FruitFlyPitch::new`]) the reversals are at phases 0
/// (start of the +X half-stroke) and ½, as for [`super::SinusoidalSweep`], and
/// q(p) = p. With [`FruitFlyPitch::with_reversals`] the map is
/// q(p) = (p − p_up) + B(1 − cos 2π(p − p_up)), smooth and periodic, with B
/// chosen so that q(p_down) − q(p_up) = ½; the flip shape is not stretched at
/// the reversals (q' = 1 there) and only the translational phases are.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FruitFlyPitch {
    advance: f64,
    up: f64,
    stretch: f64,
    /// Factor on the digitized feathering angle (whose mid-stroke value is
    /// 40°): [`SCALE`] for the robofly's 50°, i.e. α = 40° in translation.
    #[serde(default = "robofly_scale")]
    scale: f64,
}

fn robofly_scale() -> f64 {
    SCALE
}

impl FruitFlyPitch {
    /// Plain profile for reversals at phases 0 and ½.
    #[must_use]
    pub fn new(rotation: PitchRotation) -> Self {
        Self {
            advance: rotation.advance(),
            up: 0.0,
            stretch: 0.0,
            scale: SCALE,
        }
    }

    /// The same profile scaled about 90° so that its translational chord
    /// angle is `midstroke` (radians, in (0, π/2)) instead of 40°: the
    /// feathering angle ψ = 90° − α is multiplied by (90° − α_m)/50°, so
    /// the flip keeps its timing and shape and only its amplitude changes.
    ///
    /// # Errors
    /// [`UvlmError::InvalidParameter`] outside (0, π/2).
    pub fn with_midstroke(mut self, midstroke: f64) -> Result<Self, UvlmError> {
        if !(midstroke.is_finite() && midstroke > 0.0 && midstroke < FRAC_PI_2) {
            return Err(UvlmError::InvalidParameter {
                name: "midstroke",
                value: midstroke,
                reason: "must lie in (0, π/2)",
            });
        }
        self.scale = SCALE * (FRAC_PI_2 - midstroke) / (50f64.to_radians());
        Ok(self)
    }

    /// Profile whose flips are tied to the reversal fractions `up` (Ω̃ turns
    /// positive: start of the +X half-stroke) and `down` (Ω̃ turns negative),
    /// both in [0, 1). Errors when the half-strokes are so unequal that the
    /// phase map would not be monotonic (|½ − Δ| must stay below
    /// (1 − cos 2πΔ)/2π, Δ = fraction of the period spent moving in +X).
    pub fn with_reversals(rotation: PitchRotation, up: f64, down: f64) -> Result<Self, UvlmError> {
        let err = |reason| UvlmError::InvalidReversals { up, down, reason };
        let delta = super::half_stroke_share(up, down)?;
        let denom = 1.0 - (TAU * delta).cos();
        let stretch = (0.5 - delta) / denom;
        // q'(p) = 1 + 2πB sin(2π(p − up)) must stay positive.
        if stretch.is_nan() || TAU * stretch.abs() >= 0.95 {
            return Err(err("half-strokes too unequal for a monotonic phase map"));
        }
        Ok(Self {
            advance: rotation.advance(),
            up,
            stretch,
            scale: SCALE,
        })
    }

    /// Feathering angle ψ (radians) and dψ/dq at phase `q` of the digitized
    /// profile.
    fn psi(scale: f64, q: f64) -> (f64, f64) {
        let mut v = 0.0;
        let mut d = 0.0;
        for (i, b) in B.iter().enumerate() {
            let n = (2 * i + 1) as f64;
            let (s, c) = (TAU * n * q).sin_cos();
            v += b * s;
            d += b * TAU * n * c;
        }
        let deg = PI / 180.0;
        (scale * v * deg, scale * d * deg)
    }
}

impl PitchProfile for FruitFlyPitch {
    fn pitch(&self, phase: f64) -> (f64, f64) {
        let s = phase - self.up;
        let (sn, cs) = (TAU * s).sin_cos();
        let q = s + self.stretch * (1.0 - cs);
        let dq = 1.0 + self.stretch * TAU * sn;
        let (psi, dpsi) = Self::psi(self.scale, q + self.advance);
        (FRAC_PI_2 - psi, -dpsi * dq)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn translational_angle_is_forty_degrees_and_flips_at_reversal() {
        let p = FruitFlyPitch::new(PitchRotation::Symmetric);
        let (a, _) = p.pitch(0.25);
        assert!((a.to_degrees() - 40.0).abs() < 0.05, "{}", a.to_degrees());
        let (a, _) = p.pitch(0.75);
        assert!((a.to_degrees() - 140.0).abs() < 0.05);
        assert!((p.pitch(0.0).0.to_degrees() - 90.0).abs() < 1e-9);
        assert!((p.pitch(0.5).0.to_degrees() - 90.0).abs() < 1e-9);
        // Advanced: α = 90° 0.08 T before reversal.
        let adv = FruitFlyPitch::new(PitchRotation::Advanced);
        assert!((adv.pitch(0.42).0.to_degrees() - 90.0).abs() < 1e-9);
    }

    #[test]
    fn derivative_matches_finite_difference_with_reversals() {
        let p = FruitFlyPitch::with_reversals(PitchRotation::Advanced, 0.1, 0.58).unwrap();
        // Flips land on the given reversals.
        let sym = FruitFlyPitch::with_reversals(PitchRotation::Symmetric, 0.1, 0.58).unwrap();
        assert!((sym.pitch(0.1).0.to_degrees() - 90.0).abs() < 1e-9);
        assert!((sym.pitch(0.58).0.to_degrees() - 90.0).abs() < 1e-9);
        for k in 0..50 {
            let ph = k as f64 / 50.0;
            let h = 1e-6;
            let fd = (p.pitch(ph + h).0 - p.pitch(ph - h).0) / (2.0 * h);
            assert!((fd - p.pitch(ph).1).abs() < 1e-5 * (1.0 + fd.abs()));
        }
    }

    #[test]
    fn the_profile_scales_about_ninety_degrees() {
        let p = FruitFlyPitch::new(PitchRotation::Symmetric)
            .with_midstroke(24f64.to_radians())
            .unwrap();
        let (a, _) = p.pitch(0.25);
        assert!((a.to_degrees() - 24.0).abs() < 0.08, "{}", a.to_degrees());
        assert!((p.pitch(0.0).0.to_degrees() - 90.0).abs() < 1e-9);
        let plain = FruitFlyPitch::new(PitchRotation::Symmetric);
        // ψ is scaled by (90 − 24)/50 throughout.
        for ph in [0.05, 0.13, 0.61] {
            let (psi, psi0) = (
                90.0 - p.pitch(ph).0.to_degrees(),
                90.0 - plain.pitch(ph).0.to_degrees(),
            );
            assert!((psi - psi0 * 66.0 / 50.0).abs() < 1e-9);
        }
        assert!(plain.with_midstroke(0.0).is_err());
    }

    #[test]
    fn rejects_degenerate_reversals() {
        assert!(FruitFlyPitch::with_reversals(PitchRotation::Symmetric, 0.2, 0.2).is_err());
        assert!(FruitFlyPitch::with_reversals(PitchRotation::Symmetric, 0.0, 0.05).is_err());
        assert!(FruitFlyPitch::with_reversals(PitchRotation::Symmetric, 1.5, 0.5).is_err());
    }
}
