//! The D study's designs under the viscous reference (docs/results.md,
//! "Under the viscous reference").
//!
//! `cargo run --release -p flapmech-validation -- ns2d_designs [--quick] [--out DIR] [--aero ns2d=<Re>]`
//!
//! Flies the prescribed-pitch designs of the committed levers table
//! (`docs/data/levers-D.json`: the baseline, the selected linkage with the
//! paper's fruit-fly pitch, and the pitch kinematics the search chose) at
//! 120 gf under ns2d, on two grids, and prints each design's total-power
//! saving against the reference next to the 2-D UVLM's recorded one.
//! ns2d runs at Re 75 by default: the designs' own Reynolds numbers
//! (about 10⁴) need grids far finer than these. Writes `ns2d_designs.md`.

use crate::pitch_levers::{Flown, LeversData, fly};
use flapmech::FlapError;
use flapmech::evaluate::AeroModel;
use flapmech::output::RunDir;
use flapmech::viscous::Ns2dModel;
use flapmech_app::cli::{AeroChoice, Command, RunArgs};
use std::fmt::Write as _;

pub(crate) fn main(args: Vec<std::ffi::OsString>) -> std::process::ExitCode {
    Command::new(
        "ns2d_designs",
        "The D study's prescribed-pitch designs (docs/data/levers-D.json) flown under the viscous reference ns2d on two grids, against the 2-D UVLM's savings.",
    )
    .allows_viscous()
    .without_fidelity()
    .invoked_as("cargo run --release -p flapmech-validation -- ns2d_designs")
    .main_from(args, study)
}

/// The Reynolds number used when `--aero ns2d=<Re>` does not give one.
///
/// Re 75, where ns2d meets the published hover histories and the hover
/// flow becomes periodic. At Re 200 the D designs' cycle means still move
/// by 20–40 % from one period to the next after three (measured), so one
/// period's power says nothing about a saving of a few per cent; at Re 500
/// the D sweep's flips drive the flow round the edges so fast that the
/// explicit advection's Courant limit is passed even at T/64000 on the
/// 192 × 128 grid.
const DEFAULT_RE: f64 = 75.0;

/// The mean C_L of each simulated period of one design at its design
/// frequency: how periodic its flow has become.
fn reference_cycles(
    levers: &LeversData,
    config: &flapmech::evaluate::EvaluatorConfig,
    layout: &[flapmech::topology::P2],
    model: Ns2dModel,
) -> Result<Vec<f64>, FlapError> {
    let ev = flapmech::evaluate::Evaluator::new(levers.topology(), config.clone())?;
    let (cycle, k) = ev.kinematics(layout)?;
    let kin = ev.hover_kinematics(&cycle, k.phi0)?;
    let re = model.reynolds.unwrap_or(DEFAULT_RE);
    Ok(flapmech::viscous::solve_cycle(&kin, re, &model)?.cycle_lift)
}

fn study(args: RunArgs) -> Result<(), FlapError> {
    let dir = RunDir::create(&args.out)?;
    let re = match args.aero {
        AeroChoice::Ns2d(Some(re)) => re,
        AeroChoice::Ns2d(None) | AeroChoice::Suction => DEFAULT_RE,
        other => {
            return Err(FlapError::Usage(format!(
                "ns2d_designs flies the designs under ns2d (--aero ns2d=<Re>), not {other:?}"
            )));
        }
    };
    let levers: LeversData =
        crate::results::read(&crate::results::data_dir().join("levers-D.json"))?;
    let grids: Vec<Ns2dModel> = if args.quick {
        vec![
            Ns2dModel::default()
                .with_grid(48, 40)
                .with_steps_per_period(1600)
                .with_cycles(1),
        ]
    } else {
        // Five periods from rest, the forces phase-averaged over the last
        // two (the reference design's cycle means are printed as well).
        vec![
            Ns2dModel::default()
                .with_grid(128, 96)
                .with_steps_per_period(4000)
                .with_cycles(5)
                .with_averaged_cycles(2),
            Ns2dModel::default()
                .with_grid(192, 128)
                .with_steps_per_period(6000)
                .with_cycles(5)
                .with_averaged_cycles(2),
        ]
    };
    let designs: Vec<_> = levers
        .designs()
        .filter(|d| d.1.pitch_model.is_prescribed())
        .collect();
    let designs = if args.quick {
        &designs[..2]
    } else {
        &designs[..]
    };
    let mut flown: Vec<Vec<Flown>> = Vec::new();
    let mut periodicity = Vec::new();
    let mut seconds = Vec::new();
    for g in &grids {
        let clock = std::time::Instant::now();
        let mut col = Vec::new();
        for (name, config, layout, _) in designs {
            let mut c = (*config).clone();
            c.aero = AeroModel::Ns2d(g.with_reynolds(re));
            let f = fly(levers.topology(), c, layout)?;
            eprintln!(
                "{name}: {}×{}: {:.3} W, C̄_L {:.3}",
                g.n_theta, g.n_mu, f.plain, f.c_l
            );
            col.push(f);
        }
        seconds.push(clock.elapsed().as_secs_f64());
        flown.push(col);
        periodicity.push(reference_cycles(
            &levers,
            designs[0].1,
            designs[0].2,
            g.with_reynolds(re),
        )?);
    }
    let mut md = format!(
        "## The D designs under the viscous reference (ns2d, Re {re})\n\nTotal power the drive delivers at 120 gf per wing, saving against the first row; ns2d: ellipse t/c 0.1, pivot at the quarter chord, {} periods from rest, forces phase-averaged over the last {}. The 2-D UVLM (suction) values are the recorded ones of docs/data/levers-D.json, at the designs' own Reynolds numbers.\n\n| design | UVLM suction: C̄_L | saving |",
        grids[0].cycles, grids[0].averaged_cycles
    );
    for g in &grids {
        let _ = write!(
            md,
            " ns2d {}×{}: C̄_L | saving | pitch share |",
            g.n_theta, g.n_mu
        );
    }
    md.push_str("\n|---|---|---|");
    for _ in &grids {
        md.push_str("---|---|---|");
    }
    md.push('\n');
    let base = designs[0].3.plain;
    for (k, (name, _, _, rec)) in designs.iter().enumerate() {
        let _ = write!(
            md,
            "| {name} | {:.3} | {:+.1} % |",
            rec.c_l,
            100.0 * (1.0 - rec.plain / base)
        );
        for col in &flown {
            let f = &col[k];
            let _ = write!(
                md,
                " {:.3} | {:+.1} % | {:.1} % |",
                f.c_l,
                100.0 * (1.0 - f.plain / col[0].plain),
                100.0 * f.pitch_share
            );
        }
        md.push('\n');
    }
    for (g, cycles) in grids.iter().zip(&periodicity) {
        let _ = writeln!(
            md,
            "\nThe reference design's C̄_L period by period on the {}×{} grid (at its design frequency): {}.",
            g.n_theta,
            g.n_mu,
            cycles
                .iter()
                .map(|c| format!("{c:.3}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(
        md,
        "\nWall time per grid: {}.",
        seconds
            .iter()
            .map(|s| format!("{s:.0} s"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    dir.write_text("ns2d_designs.md", &md)?;
    print!("{md}");
    Ok(())
}
