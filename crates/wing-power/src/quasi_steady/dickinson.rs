//! Steady translational force coefficients of Dickinson, Lehmann & Sane (1999).
//!
//! Fits to the robofly's steady-translation data (Re ≈ 200), angle of attack
//! `α` in degrees, measured over 0° to 90°:
//! `C_L = 0.225 + 1.58 sin(2.13 α − 7.20°)`,
//! `C_D = 1.92 − 1.55 cos(2.04 α − 9.82°)` (REFERENCE §6).

/// Constant term of the lift fit.
pub const LIFT_OFFSET: f64 = 0.225;
/// Amplitude of the lift fit.
pub const LIFT_AMPLITUDE: f64 = 1.58;
/// Angle multiplier of the lift fit.
pub const LIFT_ANGLE_FACTOR: f64 = 2.13;
/// Phase of the lift fit, degrees.
pub const LIFT_PHASE_DEG: f64 = 7.20;
/// Constant term of the drag fit.
pub const DRAG_OFFSET: f64 = 1.92;
/// Amplitude of the drag fit.
pub const DRAG_AMPLITUDE: f64 = 1.55;
/// Angle multiplier of the drag fit.
pub const DRAG_ANGLE_FACTOR: f64 = 2.04;
/// Phase of the drag fit, degrees.
pub const DRAG_PHASE_DEG: f64 = 9.82;

/// Steady translational lift coefficient at angle of attack `aoa` (rad),
/// the fit as published (meaningful for 0 ≤ aoa ≤ π/2).
#[must_use]
pub fn translational_lift_coefficient(aoa: f64) -> f64 {
    LIFT_OFFSET + LIFT_AMPLITUDE * (LIFT_ANGLE_FACTOR * aoa - LIFT_PHASE_DEG.to_radians()).sin()
}

/// Steady translational drag coefficient at angle of attack `aoa` (rad),
/// the fit as published (meaningful for 0 ≤ aoa ≤ π/2).
#[must_use]
pub fn translational_drag_coefficient(aoa: f64) -> f64 {
    DRAG_OFFSET - DRAG_AMPLITUDE * (DRAG_ANGLE_FACTOR * aoa - DRAG_PHASE_DEG.to_radians()).cos()
}
