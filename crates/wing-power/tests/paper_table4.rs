//! Paper Tab. 4 ("reasonsComparison"): for each row's (C̄_L, φ0), the frequency
//! giving 120 gf of lift on one wing must match the table's `f` within 1 %
//! (REFERENCE §2 shows the table is consistent with the lift equation).

mod common;

use common::{harmonic, rel};
use wing_power::{CycleSamples, Flapping, WingModel, units};

/// (label, C̄_L, φ0 in degrees, f in Hz) as printed in the paper.
const ROWS: [(&str, f64, f64, f64); 6] = [
    ("D existing", 1.61, 125.0, 14.6),
    ("K existing", 1.57, 120.0, 15.4),
    ("C existing", 1.84, 121.0, 14.1),
    ("D best", 2.48, 132.0, 11.1),
    ("K best", 2.79, 137.0, 10.1),
    ("C best", 2.58, 125.0, 11.5),
];

#[test]
fn frequency_for_120_gf_matches_table_4() {
    let wing = WingModel::paper();
    let target = units::gram_force_to_newtons(120.0);
    let mut worst: f64 = 0.0;
    for (label, mean_cl, phi0_deg, f_table) in ROWS {
        let flapping = Flapping::from_degrees(phi0_deg, 15.0).unwrap();
        let period = wing.geometry().nondimensional_period(flapping.amplitude);
        let n = 700;
        let h = harmonic(period, n, 0.0);
        // A lift history whose cycle mean is the table's C̄_L; the second
        // harmonic averages out exactly on a uniform grid.
        let cl: Vec<f64> =
            h.t.iter()
                .map(|&t| mean_cl + 0.8 * (2.0 * std::f64::consts::TAU * t / period).cos())
                .collect();
        let ch: Vec<f64> = h.sweep.iter().map(|&w| -2.0 * w * w.abs()).collect();
        let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap();
        let summary = wing.evaluate(&cycle, flapping).unwrap();
        assert!((summary.mean_lift_coefficient - mean_cl).abs() < 1e-12);
        let point = summary.at_lift(target).unwrap();
        let err = rel(point.frequency, f_table);
        worst = worst.max(err);
        println!(
            "{label}: f(120 gf) = {:.4} Hz vs table {f_table} Hz ({:+.3} %)",
            point.frequency,
            100.0 * (point.frequency / f_table - 1.0)
        );
        assert!(
            err < 0.01,
            "{label}: f = {:.3} Hz for 120 gf, table {f_table} Hz (error {:.2} %)",
            point.frequency,
            100.0 * err
        );
    }
    println!("Tab. 4 worst frequency error: {:.3} %", 100.0 * worst);
}

#[test]
fn table_4_lift_at_table_frequency_is_120_gf_per_wing() {
    // REFERENCE §2 figures: D existing 1.182 N, D best 1.174 N.
    let wing = WingModel::paper();
    for (mean_cl, phi0_deg, f, expected) in [(1.61, 125.0, 14.6, 1.182), (2.48, 132.0, 11.1, 1.174)]
    {
        let flapping = Flapping::from_degrees(phi0_deg, f).unwrap();
        let period = wing.geometry().nondimensional_period(flapping.amplitude);
        let h = harmonic(period, 400, 0.0);
        let cl = vec![mean_cl; h.t.len()];
        let ch = vec![0.0; h.t.len()];
        let cycle = CycleSamples::new(&h.t, &h.sweep, &h.accel, &cl, &ch).unwrap();
        let lift = wing.evaluate(&cycle, flapping).unwrap().mean_lift;
        assert!(
            (lift - expected).abs() < 1.5e-3,
            "lift {lift} N, expected {expected} N"
        );
    }
}
