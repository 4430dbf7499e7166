//! Conversions to and from the units MAV builders quote. Everything else in
//! the crate is SI: N, W, N·m, Hz, rad.

/// Standard gravity, m/s² (defines the gram-force and kilogram-force).
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// Newtons in one gram-force.
pub const NEWTONS_PER_GRAM_FORCE: f64 = STANDARD_GRAVITY * 1e-3;
/// Newton-metres in one kilogram-force centimetre (`kg·cm`, the paper's torque unit).
pub const NEWTON_METRES_PER_KG_CM: f64 = STANDARD_GRAVITY * 1e-2;

/// Gram-force to newtons.
#[must_use]
pub fn gram_force_to_newtons(gram_force: f64) -> f64 {
    gram_force * NEWTONS_PER_GRAM_FORCE
}

/// Newtons to gram-force.
#[must_use]
pub fn newtons_to_gram_force(newtons: f64) -> f64 {
    newtons / NEWTONS_PER_GRAM_FORCE
}

/// Kilogram-force centimetres to newton-metres.
#[must_use]
pub fn kg_cm_to_newton_metres(kg_cm: f64) -> f64 {
    kg_cm * NEWTON_METRES_PER_KG_CM
}

/// Newton-metres to kilogram-force centimetres.
#[must_use]
pub fn newton_metres_to_kg_cm(newton_metres: f64) -> f64 {
    newton_metres / NEWTON_METRES_PER_KG_CM
}

/// Milliwatts to watts.
#[must_use]
pub fn milliwatts_to_watts(milliwatts: f64) -> f64 {
    milliwatts * 1e-3
}

/// Watts to milliwatts.
#[must_use]
pub fn watts_to_milliwatts(watts: f64) -> f64 {
    watts * 1e3
}

/// Frequency in Hz to angular frequency in rad/s (`2π f`, the crank speed).
#[must_use]
pub fn hertz_to_rad_per_second(hertz: f64) -> f64 {
    hertz * core::f64::consts::TAU
}

/// Angular frequency in rad/s to Hz.
#[must_use]
pub fn rad_per_second_to_hertz(rad_per_second: f64) -> f64 {
    rad_per_second / core::f64::consts::TAU
}

/// Crank speed in revolutions per minute to flapping frequency in Hz.
#[must_use]
pub fn rpm_to_hertz(rpm: f64) -> f64 {
    rpm / 60.0
}

/// Flapping frequency in Hz to crank speed in revolutions per minute.
#[must_use]
pub fn hertz_to_rpm(hertz: f64) -> f64 {
    hertz * 60.0
}
