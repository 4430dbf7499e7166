//! Sizing a wing with the quasi-steady model: a sinusoidal sweep with the
//! Dickinson et al. (1999) fruit-fly pitch profile (REFERENCE §6), evaluated at
//! 15 Hz and rescaled to 120 gf of lift per wing.
//!
//! Run with `cargo run -p wing-power --example fruit_fly_sizing --release`.

use std::f64::consts::{FRAC_PI_2, TAU};

use wing_power::quasi_steady::{PitchSweepSamples, QuasiSteadyModel};
use wing_power::{CycleSamples, Flapping, WingModel, WingPowerError, units};

/// Odd-harmonic sine coefficients of the feathering angle (deg), REFERENCE §6.
const PITCH_COEFFS: [f64; 11] = [
    48.23094285611071,
    10.224154661301371,
    2.1623763046726396,
    0.05049394424178093,
    -0.17550942623071494,
    -0.06634193748204852,
    -0.008925020495896451,
    0.0011292567942149407,
    6.471071566666472e-4,
    1.0018757795834964e-4,
    3.0105550216312524e-6,
];

/// Chord angle α (rad) and dα/dt̂ (rad per cycle) at cycle fraction `s`.
fn fruit_fly_pitch(s: f64, advance: f64) -> (f64, f64) {
    let (mut psi, mut dpsi) = (0.0, 0.0);
    for (k, b) in PITCH_COEFFS.iter().enumerate() {
        let n = (2 * k + 1) as f64;
        let arg = TAU * n * (s + advance);
        psi += b * arg.sin();
        dpsi += b * TAU * n * arg.cos();
    }
    let scale = 50.0 / 40.0;
    (
        FRAC_PI_2 - (scale * psi).to_radians(),
        -(scale * dpsi).to_radians(),
    )
}

fn main() -> Result<(), WingPowerError> {
    let wing = WingModel::paper();
    let qs = QuasiSteadyModel::default();
    let target = units::gram_force_to_newtons(120.0);
    println!(
        "| phi0 | rotation | mean C_L | mean C_D | f @120 gf (Hz) | P (W) | P+ (W) | tau0 (kg cm) | Re |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for phi0 in [120.0, 125.0, 132.0] {
        for (name, advance) in [("advanced", 0.08), ("symmetric", 0.0), ("delayed", -0.08)] {
            let flapping = Flapping::from_degrees(phi0, 15.0)?;
            let period = wing.geometry().nondimensional_period(flapping.amplitude);
            let n = 700;
            let w = TAU / period;
            let t: Vec<f64> = (0..n).map(|i| i as f64 * period / n as f64).collect();
            let sweep: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * (w * t).sin()).collect();
            let accel: Vec<f64> = t.iter().map(|&t| FRAC_PI_2 * w * (w * t).cos()).collect();
            let (pitch, rate): (Vec<f64>, Vec<f64>) = t
                .iter()
                .map(|&t| {
                    let (a, da) = fruit_fly_pitch(t / period, advance);
                    (a, da / period)
                })
                .unzip();
            let kin = PitchSweepSamples::new(&t, &sweep, &accel, &pitch, &rate)?;
            let forces = qs.coefficients(&kin)?;
            let cycle = CycleSamples::new(
                &t,
                &sweep,
                &accel,
                &forces.lift_coeff,
                &forces.horizontal_coeff,
            )?;
            let summary = wing.evaluate(&cycle, flapping)?;
            let plus = summary.mean_positive_power / summary.mean_power;
            let point = summary.at_lift(target)?;
            let b = point.in_builder_units();
            println!(
                "| {phi0} | {name} | {:.3} | {:.3} | {:.2} | {:.1} | {:.1} | {:.2} | {:.0} |",
                summary.mean_lift_coefficient,
                summary.mean_drag_coefficient,
                b.frequency_hz,
                b.power_watts,
                b.power_watts * plus,
                b.peak_torque_kg_cm,
                point.reynolds_number
            );
        }
    }
    Ok(())
}
