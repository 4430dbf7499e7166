//! The passive hinge's stops: how the D baseline's lift, total power and
//! peak torque depend on the stops' contact stiffness and restitution, and
//! on the time step (docs/validation.md, "Stop contact").
//!
//! `cargo run --release -p flapmech-validation -- stop_convergence [--quick] [--out DIR]`
//! writes `stop_convergence.md` and `.csv`.

use flapmech::FlapError;
use flapmech::baseline::Baseline;
use flapmech::evaluate::{AeroModel, Evaluator, EvaluatorConfig};
use flapmech::output::RunDir;
use flapmech::pitch::{DEFAULT_STOP_RESTITUTION, DEFAULT_STOP_STIFFNESS, PassiveHinge, PitchModel};
use flapmech::topology::Topology;
use flapmech::uvlm2d::SolverConfig;
use flapmech::wing_power::{CycleSummary, WingModel};
use flapmech_app::cli::{Command, DEFAULT_HINGE_STIFFNESS, RunArgs};
use std::fmt::Write as _;

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "stop_convergence",
        "The D baseline with a passive hinge: lift, total power and peak torque against the stops' contact stiffness, restitution and the time step.",
    )
    .without_aero()
    .invoked_as("cargo run --release -p flapmech-validation -- stop_convergence")
    .main_from(args, study)
}

/// One line of `stop_convergence.csv`.
#[derive(serde::Serialize)]
struct CsvRow {
    stop_deg: f64,
    stop_stiffness_nm_per_rad: f64,
    restitution: f64,
    time_divisor: usize,
    c_l: f64,
    power_w: f64,
    positive_power_w: f64,
    pitch_power_w: f64,
    peak_torque_nm: f64,
}

/// One evaluated case.
struct Row {
    stop_deg: f64,
    stiffness: f64,
    restitution: f64,
    divisor: usize,
    s: CycleSummary,
}

fn evaluate(
    aero: SolverConfig,
    stop_deg: f64,
    stiffness: f64,
    restitution: f64,
) -> Result<CycleSummary, FlapError> {
    let b = Baseline::shipped(Topology::D);
    let mut c = EvaluatorConfig::paper(Topology::D, b.region());
    c.aero = AeroModel::Uvlm(aero);
    let hinge = PassiveHinge::membrane_wing(&WingModel::paper(), DEFAULT_HINGE_STIFFNESS)
        .with_stops(stop_deg)
        .with_stop_contact(stiffness, restitution);
    c.pitch_model = PitchModel::Passive(hinge);
    let d = Evaluator::new(Topology::D, c)?.evaluate_layout(&b.layout, true)?;
    d.aero
        .map(|a| a.summary)
        .ok_or_else(|| FlapError::Evaluation("the baseline has no aerodynamics".into()))
}

fn study(args: RunArgs) -> Result<(), FlapError> {
    let dir = RunDir::create(&args.out)?;
    let (panels, base_divisor, cycles) = if args.quick {
        (8, 1, 2.0)
    } else {
        (20, 2, 3.0)
    };
    let solver = |divisor: usize| {
        SolverConfig::default()
            .with_panels(panels)
            .with_time_divisor(divisor)
            .with_cycles(cycles)
    };
    let stiffnesses: &[f64] = if args.quick {
        &[3.0, 10.0]
    } else {
        &[1.0, 3.0, 10.0, 30.0, 100.0, 300.0]
    };
    let restitutions: &[f64] = if args.quick { &[0.5] } else { &[0.2, 0.5, 0.8] };
    let mut rows = Vec::new();
    for stop_deg in [40.0, 24.0] {
        for &e in restitutions {
            for &k in stiffnesses {
                let s = evaluate(solver(base_divisor), stop_deg, k, e)?;
                rows.push(Row {
                    stop_deg,
                    stiffness: k,
                    restitution: e,
                    divisor: base_divisor,
                    s,
                });
            }
        }
        // The time step, at the default contact and a stiff one.
        for k in [DEFAULT_STOP_STIFFNESS, 10.0 * DEFAULT_STOP_STIFFNESS] {
            let divisor = 2 * base_divisor;
            let s = evaluate(solver(divisor), stop_deg, k, DEFAULT_STOP_RESTITUTION)?;
            rows.push(Row {
                stop_deg,
                stiffness: k,
                restitution: DEFAULT_STOP_RESTITUTION,
                divisor,
                s,
            });
        }
    }
    let mut md = String::from(
        "| stop | k_s (N·m/rad) | e | N_t | C̄_L | P̄ total (W) | P̄⁺ (W) | pitch share | τ0 (N·m) |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &rows {
        let s = &r.s;
        let _ = writeln!(
            md,
            "| {}° | {} | {} | {} | {:.4} | {:.3} | {:.3} | {:.1} % | {:.4} |",
            r.stop_deg,
            r.stiffness,
            r.restitution,
            r.divisor,
            s.mean_lift_coefficient,
            s.mean_power,
            s.mean_positive_power,
            100.0 * s.mean_pitch_power / s.mean_power,
            s.peak_input_torque
        );
    }
    println!("{md}");
    dir.write_text("stop_convergence.md", &md)?;
    let csv: Vec<CsvRow> = rows
        .iter()
        .map(|r| CsvRow {
            stop_deg: r.stop_deg,
            stop_stiffness_nm_per_rad: r.stiffness,
            restitution: r.restitution,
            time_divisor: r.divisor,
            c_l: r.s.mean_lift_coefficient,
            power_w: r.s.mean_power,
            positive_power_w: r.s.mean_positive_power,
            pitch_power_w: r.s.mean_pitch_power,
            peak_torque_nm: r.s.peak_input_torque,
        })
        .collect();
    dir.write_csv("stop_convergence.csv", &csv)?;
    println!("wrote {}", dir.path().display());
    Ok(())
}
