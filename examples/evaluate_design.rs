//! One design through the pipeline, no workflow: the D baseline's linkage
//! simulated over a crank turn, its sweep flown by the 2-D UVLM with the
//! fruit fly's pitch, and the result rescaled to 120 gf of lift per wing,
//! by the sweep's power and by the total the drive delivers.
//!
//! `cargo run --release --example evaluate_design`

use flapmech::prelude::*;

fn main() -> Result<(), FlapError> {
    let baseline = Baseline::shipped(Topology::D);
    for accounting in [
        wing_power::PowerAccounting::Sweep,
        wing_power::PowerAccounting::Total,
    ] {
        let mut config = EvaluatorConfig::paper(Topology::D, baseline.region());
        config.wing = WingModel::builder().power_accounting(accounting).build()?;
        let evaluator = Evaluator::new(Topology::D, config)?;
        let design = evaluator.evaluate_layout(&baseline.layout, true)?;
        let k = &design.kinematics;
        let aero = design.aero.expect("the baseline's cycle is regular");
        let op = aero.summary.at_lift(units::gram_force_to_newtons(120.0))?;
        let b = op.in_builder_units();
        println!(
            "{accounting:?}: φ0 {:.1}°, FTI_cr {:.2}, C̄_L {:.3}; at 120 gf: {:.2} Hz, {:.2} W, {:.2} kg·cm",
            k.phi0.to_degrees(),
            k.fti_cr,
            aero.summary.mean_lift_coefficient,
            b.frequency_hz,
            b.power_watts,
            b.peak_torque_kg_cm
        );
    }
    Ok(())
}
