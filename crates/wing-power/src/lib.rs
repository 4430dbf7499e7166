//! Blade-element lift, inertial and aerodynamic power, input torque and
//! frequency scaling of flapping wings, plus a quasi-steady aerodynamic model.
//!
//! The crate takes plain data: one cycle of the non-dimensional history an
//! aerodynamic model produces for the wing's representative chord
//! (`t̃, Ω̃, Ω̃', C_L, C_H`, see [`CycleSamples`]) together with the stroke
//! amplitude `φ0` and frequency `f` ([`Flapping`]), and turns it into the
//! numbers a micro-air-vehicle builder sizes motors and batteries with (all
//! per wing, SI units inside; [`units`] converts to gf, kg·cm):
//!
//! - lift `L = C_L (ρ/2) Ω_ref² r̂2² R² S` and its mean (paper Eq. lift);
//! - aerodynamic torque `C_H (ρ/2) Ω_ref² r̂3³ R³ S`, inertial torque `I Ω̇`,
//!   mechanism torque and power
//!   `P_mech = ρ Ω_ref³ R³ S ((ρ_w/ρ) t̃_w r̂2³ Ω̃' − (C_H/2) r̂3³) Ω̃` (Eq. power);
//! - the plain cycle mean of `P_mech` (default) or of its positive part
//!   ([`PowerMean`]), the peak input torque `τ0 = max|P_mech| / (2π f)` of a
//!   lossless mechanism, the Reynolds number;
//! - frequency scaling `L̄ = c f²`, `P̄ = d f³`, `τ0 ∝ f²` ([`FrequencyScaling`]):
//!   the frequency, power and torque for a target lift, and the equal-lift
//!   power ratio `P/P_r = (d/d_r)(c_r/c)^{3/2}` of two designs.
//!
//! The coefficient history can come from a UVLM, from the
//! [`quasi_steady`] model in this crate, or from measurements.
//!
//! Reference scales (paper App. A): `Ω_ref = 2 φ0 f` with `φ0` the
//! *peak-to-peak* amplitude in radians, `U_ref = Ω_ref r̂2 R`, `c̄ = R/r_a`,
//! `T_ref = c̄/U_ref`, so one cycle lasts `T̃ = 2 φ0 r̂2 r_a` in `t̃`.
//!
//! # Example
//!
//! A sinusoidal sweep with a sinusoidal pitch, its forces from the
//! quasi-steady model, evaluated at 15 Hz and rescaled to 120 gf of lift:
//!
//! ```
//! use std::f64::consts::{FRAC_PI_2, TAU};
//! use wing_power::quasi_steady::{PitchSweepSamples, QuasiSteadyModel};
//! use wing_power::{CycleSamples, Flapping, WingModel, units};
//!
//! let wing = WingModel::paper(); // 22 cm fruit-fly wing, mylar + carbon rods, air
//! let flapping = Flapping::from_degrees(125.0, 15.0)?;
//! let period = wing.geometry().nondimensional_period(flapping.amplitude); // T̃ ≈ 11.2
//!
//! // One half-open cycle of 700 uniform samples.
//! let n = 700;
//! let w = TAU / period;
//! let t: Vec<f64> = (0..n).map(|i| i as f64 * period / n as f64).collect();
//! let sweep: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * (w * t).sin()).collect();
//! let accel: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * w * (w * t).cos()).collect();
//! let amp = 50f64.to_radians(); // chord at 40° on the downstroke, 140° on the upstroke
//! let pitch: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 - amp * (w * t).sin()).collect();
//! let pitch_rate: Vec<f64> = t.iter().map(|&t| -amp * w * (w * t).cos()).collect();
//!
//! let kinematics = PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &pitch_rate)?;
//! let forces = QuasiSteadyModel::default().coefficients(&kinematics)?;
//!
//! let cycle = CycleSamples::new(&t, &sweep, &accel, &forces.lift_coeff, &forces.horizontal_coeff)?;
//! let at_15_hz = wing.evaluate(&cycle, flapping)?;
//! let design = at_15_hz.at_lift(units::gram_force_to_newtons(120.0))?;
//!
//! let b = design.in_builder_units();
//! assert!((b.lift_gram_force - 120.0).abs() < 1e-9);
//! println!("{:.1} Hz, {:.1} W, peak torque {:.2} kg·cm", b.frequency_hz, b.power_watts, b.peak_torque_kg_cm);
//! assert!(b.frequency_hz > 10.0 && b.frequency_hz < 25.0);
//! assert!(b.power_watts > 0.0 && b.peak_torque_kg_cm > 0.0);
//! # Ok::<(), wing_power::WingPowerError>(())
//! ```
//!
//! # Limits
//!
//! - Blade-element scaling of one representative chord: the force
//!   coefficients are taken equal along the span (no tip loss, no spanwise
//!   flow), as in the paper.
//! - The frequency-scaling laws hold the non-dimensional history fixed, so
//!   they ignore how the aerodynamics change with the Reynolds number.
//! - The mechanism's own inertia and friction are not included (paper
//!   §Comments on choices); `τ_in` assumes a lossless mechanism at constant
//!   crank speed.

mod cycle;
mod derivative;
mod error;
mod fluid;
mod geometry;
mod model;
pub mod quasi_steady;
mod scaling;
mod structure;
pub mod units;

pub use cycle::{CycleSamples, Flapping, MIN_CYCLE_SAMPLES, UNIFORM_STEP_TOLERANCE};
pub use derivative::{derivative, periodic_derivative};
pub use error::{Result, WingPowerError};
pub use fluid::{AIR_DENSITY, AIR_KINEMATIC_VISCOSITY, Fluid};
pub use geometry::{
    FRUIT_FLY_ASPECT_RATIO, FRUIT_FLY_R2_HAT_SQUARED, FRUIT_FLY_R3_HAT_CUBED, PAPER_WING_LENGTH,
    WingGeometry,
};
pub use model::{
    AMPLITUDE_TOLERANCE, CLOSURE_TOLERANCE, CycleHistory, CycleSummary, PERIOD_TOLERANCE,
    PowerAccounting, PowerMean, ReferenceScales, WingModel, WingModelBuilder,
};
pub use scaling::{BuilderUnits, EqualLiftComparison, FrequencyScaling, OperatingPoint};
pub use structure::{
    CARBON_ROD_DENSITY, MYLAR_DENSITY, PAPER_CROSS_ROD_CHORD_FRACTION, PAPER_CROSS_RODS,
    PAPER_MEMBRANE_THICKNESS, PAPER_ROD_DIAMETER, PAPER_SPAR_RODS, WingStructure,
};
