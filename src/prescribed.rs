//! The prescribed pitch's shape, and its three kinematic levers (the
//! translational angle of attack, the rotation's duration and its timing
//! against the stroke reversal) as design variables.
//!
//! The paper prescribes the fruit fly's profile at 40° for every design
//! ([`PitchShape::FruitFly`]); a designer choosing a wing's stops and hinge
//! chooses these too, and they move the power more than the linkage does
//! (docs/results.md).
//!
//! ```
//! use flapmech::prescribed::{Bounds, PitchShape, ShapeVariables};
//!
//! // Held 30° in translation, flips of a fifth of the period, 3 % early;
//! // the angle and the timing searched.
//! let shape = PitchShape::Rotation { midstroke_deg: 30.0, duration: 0.2, advance: 0.03 };
//! let vars = ShapeVariables {
//!     midstroke_deg: Some(Bounds { min: 15.0, max: 50.0 }),
//!     advance: Some(Bounds { min: -0.08, max: 0.12 }),
//!     ..ShapeVariables::default()
//! };
//! assert!(vars.validate(&shape).is_ok());
//! assert_eq!(vars.entries(&shape), vec![30.0, 0.03]);
//! ```

use serde::{Deserialize, Serialize};
use uvlm2d::{FruitFlyPitch, PitchProfile, PitchRotation, RotationPitch};

use crate::error::FlapError;

/// Name of the mid-stroke angle's design entry (degrees).
pub const PITCH_MIDSTROKE_NAME: &str = "pitch_midstroke_deg";
/// Name of the rotation duration's design entry (fraction of the period).
pub const PITCH_DURATION_NAME: &str = "pitch_rotation_duration";
/// Name of the rotation advance's design entry (fraction of the period).
pub const PITCH_ADVANCE_NAME: &str = "pitch_rotation_advance";

/// How a prescribed pitch varies over the cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PitchShape {
    /// The fruit fly's profile (Dickinson et al. 1999: 40° in
    /// translation), with the flip timing of `EvaluatorConfig::pitch`: the
    /// paper's.
    #[default]
    FruitFly,
    /// The fruit fly's profile scaled about 90° to another translational
    /// angle, degrees (its flip's timing and shape kept).
    ScaledFruitFly {
        /// Chord angle in translation, degrees, in (0, 90).
        midstroke_deg: f64,
    },
    /// A translational angle held constant, with smooth (C²) flips of a
    /// given duration centred a given advance before each reversal
    /// (`uvlm2d::RotationPitch`).
    Rotation {
        /// Chord angle in translation, degrees, in (0, 90).
        midstroke_deg: f64,
        /// The flip's duration, fraction of the period.
        duration: f64,
        /// How far the flip's centre precedes the reversal, fraction of
        /// the period (negative: delayed).
        advance: f64,
    },
}

impl PitchShape {
    /// Whether this is the paper's fruit-fly profile.
    pub fn is_fruit_fly(&self) -> bool {
        matches!(self, Self::FruitFly)
    }

    /// The profile for a stroke reversing at phases `up` and `down`.
    ///
    /// # Errors
    /// [`FlapError::Config`] for angles, durations or timings the profile
    /// refuses, with the solver's reason.
    pub fn profile(
        &self,
        rotation: PitchRotation,
        up: f64,
        down: f64,
    ) -> Result<PrescribedPitch, FlapError> {
        let cfg = |e: uvlm2d::UvlmError| FlapError::Config(format!("pitch shape: {e}"));
        Ok(match *self {
            Self::FruitFly => {
                PrescribedPitch::FruitFly(FruitFlyPitch::with_reversals(rotation, up, down)?)
            }
            Self::ScaledFruitFly { midstroke_deg } => PrescribedPitch::FruitFly(
                FruitFlyPitch::with_reversals(rotation, up, down)?
                    .with_midstroke(midstroke_deg.to_radians())
                    .map_err(cfg)?,
            ),
            Self::Rotation {
                midstroke_deg,
                duration,
                advance,
            } => PrescribedPitch::Rotation(
                RotationPitch::with_reversals(
                    midstroke_deg.to_radians(),
                    duration,
                    advance,
                    up,
                    down,
                )
                .map_err(cfg)?,
            ),
        })
    }

    /// Checks the values on a symmetric stroke.
    ///
    /// # Errors
    /// As [`PitchShape::profile`].
    pub fn validate(&self) -> Result<(), FlapError> {
        self.profile(PitchRotation::Symmetric, 0.0, 0.5).map(|_| ())
    }
}

/// A prescribed pitch profile of any [`PitchShape`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PrescribedPitch {
    /// The fruit fly's (possibly scaled) profile.
    FruitFly(FruitFlyPitch),
    /// A held angle with smooth flips.
    Rotation(RotationPitch),
}

impl PitchProfile for PrescribedPitch {
    fn pitch(&self, phase: f64) -> (f64, f64) {
        match self {
            Self::FruitFly(p) => p.pitch(phase),
            Self::Rotation(p) => p.pitch(phase),
        }
    }
}

/// Bounds of one design entry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bounds {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Bounds {
    fn check(&self, what: &str, lo: f64, hi: f64) -> Result<(), FlapError> {
        let ok = self.min.is_finite() && self.max.is_finite() && self.min < self.max;
        if ok && self.min >= lo && self.max <= hi {
            Ok(())
        } else {
            Err(FlapError::Config(format!(
                "{what} bounds must satisfy {lo} ≤ min < max ≤ {hi}, got {} and {}",
                self.min, self.max
            )))
        }
    }
}

/// Which of the prescribed pitch's levers are design variables, with their
/// bounds. Their entries follow the geometry's in the design vector, in the
/// order mid-stroke angle, duration, advance (those that are set); their
/// starting values are the configured [`PitchShape`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ShapeVariables {
    /// The translational chord angle, degrees (needs a scaled fruit-fly or
    /// rotation shape).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub midstroke_deg: Option<Bounds>,
    /// The rotation's duration, fraction of the period (rotation shape).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<Bounds>,
    /// The rotation's advance, fraction of the period (rotation shape).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub advance: Option<Bounds>,
}

impl ShapeVariables {
    /// All three free within the ranges of Dickinson et al. 1999 and Sane &
    /// Dickinson 2001's robofly studies: 10°–60°, rotations lasting 8 %–40 %
    /// of the period, from 12 % early to 12 % late.
    pub fn all() -> Self {
        Self {
            midstroke_deg: Some(Bounds {
                min: 10.0,
                max: 60.0,
            }),
            duration: Some(Bounds {
                min: 0.08,
                max: 0.4,
            }),
            advance: Some(Bounds {
                min: -0.12,
                max: 0.12,
            }),
        }
    }

    /// Number of design entries.
    pub fn len(&self) -> usize {
        self.slots().iter().filter(|b| b.is_some()).count()
    }

    /// Whether no lever is a design variable.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn slots(&self) -> [Option<Bounds>; 3] {
        [self.midstroke_deg, self.duration, self.advance]
    }

    /// Bounds of the design entries, in order.
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        self.slots()
            .iter()
            .flatten()
            .map(|b| (b.min, b.max))
            .collect()
    }

    /// Names of the design entries.
    pub fn names(&self) -> Vec<String> {
        [
            PITCH_MIDSTROKE_NAME,
            PITCH_DURATION_NAME,
            PITCH_ADVANCE_NAME,
        ]
        .iter()
        .zip(self.slots())
        .filter(|(_, b)| b.is_some())
        .map(|(n, _)| (*n).to_string())
        .collect()
    }

    /// Checks the bounds and that `shape` has the levers they vary.
    ///
    /// # Errors
    /// [`FlapError::Config`] for bad bounds, a mid-stroke variable on the
    /// plain fruit-fly shape, or a duration or advance variable on a shape
    /// without them.
    pub fn validate(&self, shape: &PitchShape) -> Result<(), FlapError> {
        if let Some(b) = &self.midstroke_deg {
            b.check("mid-stroke angle", 1.0, 89.0)?;
            if shape.is_fruit_fly() {
                return Err(FlapError::Config(
                    "the mid-stroke angle is a design variable of a scaled fruit-fly or a rotation pitch shape, not of the paper's fixed profile".into(),
                ));
            }
        }
        if let Some(b) = &self.duration {
            b.check("rotation duration", 0.01, 0.5)?;
        }
        if let Some(b) = &self.advance {
            b.check("rotation advance", -0.5, 0.5)?;
        }
        let timing = self.duration.is_some() || self.advance.is_some();
        if timing && !matches!(shape, PitchShape::Rotation { .. }) {
            return Err(FlapError::Config(
                "the rotation's duration and advance are design variables of the rotation pitch shape".into(),
            ));
        }
        Ok(())
    }

    /// Checks a configuration's shape and its optional design variables for
    /// the pitch model they go with: the shape's values, the variables'
    /// bounds, and no shape variables with a passive pitch (its pitch
    /// follows from its hinge and stops).
    ///
    /// # Errors
    /// [`FlapError::Config`] saying what is wrong.
    pub fn check_config(
        vars: Option<&Self>,
        shape: &PitchShape,
        pitch: &crate::pitch::PitchModel,
    ) -> Result<(), FlapError> {
        shape.validate()?;
        let Some(v) = vars else { return Ok(()) };
        if !pitch.is_prescribed() {
            return Err(FlapError::Config(
                "the prescribed pitch's shape is a design variable only with a prescribed pitch (a passive wing's pitch follows from its hinge and stops)".into(),
            ));
        }
        v.validate(shape)
    }

    /// The design entries of `shape` (clamped into the bounds).
    pub fn entries(&self, shape: &PitchShape) -> Vec<f64> {
        let (m, d, a) = match *shape {
            PitchShape::FruitFly => (40.0, 0.0, 0.0),
            PitchShape::ScaledFruitFly { midstroke_deg } => (midstroke_deg, 0.0, 0.0),
            PitchShape::Rotation {
                midstroke_deg,
                duration,
                advance,
            } => (midstroke_deg, duration, advance),
        };
        self.slots()
            .iter()
            .zip([m, d, a])
            .filter_map(|(b, v)| b.map(|b| v.clamp(b.min, b.max)))
            .collect()
    }

    /// `shape` with the levers of `x` (this variable set's entries, in
    /// order; clamped into the bounds).
    pub fn apply(&self, shape: &PitchShape, x: &[f64]) -> PitchShape {
        let mut it = x.iter().copied();
        let mut take = |b: Option<Bounds>, v: f64| match b {
            Some(b) => it.next().map_or(v, |x| x.clamp(b.min, b.max)),
            None => v,
        };
        match *shape {
            PitchShape::FruitFly => PitchShape::FruitFly,
            PitchShape::ScaledFruitFly { midstroke_deg } => PitchShape::ScaledFruitFly {
                midstroke_deg: take(self.midstroke_deg, midstroke_deg),
            },
            PitchShape::Rotation {
                midstroke_deg,
                duration,
                advance,
            } => PitchShape::Rotation {
                midstroke_deg: take(self.midstroke_deg, midstroke_deg),
                duration: take(self.duration, duration),
                advance: take(self.advance, advance),
            },
        }
    }
}
